"""Time the book build: from scratch (empty result cache, no _build) and unchanged rebuild.

Usage::

    python benchmarks/build.py [--keep]

Builds a fresh clone of the committed tree (HEAD) in a temporary folder, reusing this
checkout's virtual environment and an empty result cache, so nothing computed before is
reused. Issue 8's targets: from scratch at most 15 minutes on a 2-core machine, unchanged
rebuild at most 1 minute.
"""
import argparse
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def build(folder, environment):
    start = time.perf_counter()
    # -o: the shared environment counts as installed (the clone's files are all newer)
    subprocess.run(["make", "-o", ".venv/.installed", "book"], cwd=folder, env=environment,
                   check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", action="store_true", help="keep the temporary clone")
    args = parser.parse_args()
    folder = Path(tempfile.mkdtemp(prefix="wallfollow-build-"))
    try:
        clone = folder / "book"
        subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone)], check=True)
        (clone / ".venv").symlink_to(ROOT / ".venv")
        environment = {**os.environ, "WALLFOLLOW_CACHE": str(folder / "results"),
                       "PYTHONPATH": str(clone)}  # the clone's package, not this checkout's
        scratch = build(clone, environment)
        print(f"from scratch: {scratch:.0f} s ({scratch / 60:.1f} min; target 15 min)", flush=True)
        unchanged = build(clone, environment)
        print(f"unchanged rebuild: {unchanged:.0f} s (target 60 s)", flush=True)
    finally:
        if args.keep:
            print(f"kept {folder}")
        else:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
