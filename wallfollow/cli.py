"""Command line: ``python -m wallfollow evaluate|table1 ...``.

Examples
--------
::

    python -m wallfollow evaluate --models DT,GBC --sensors 24,4,2 --iterations 50 \\
        --seed 0 --jobs 2 --output results.csv
    python -m wallfollow table1 --models DT,GNB --sensors 2 --iterations 10
    python -m wallfollow fetch
    python -m wallfollow evaluate --models DT,GBC --iterations 1000 --backend dask \\
        --scheduler tcp://127.0.0.1:8786 --output results.csv
"""

from __future__ import annotations

import argparse
import sys

from wallfollow import datasets
from wallfollow.models import MODEL_NAMES

__all__ = ["main"]


def _models(text):
    names = [name.strip() for name in text.split(",") if name.strip()]
    unknown = [name for name in names if name not in MODEL_NAMES]
    if unknown or not names:
        raise argparse.ArgumentTypeError(
            f"unknown model {', '.join(map(repr, unknown)) or repr(text)}; "
            f"allowed models: {', '.join(MODEL_NAMES)}")
    return names


def _sensors(text):
    values = []
    for part in text.split(","):
        try:
            value = int(part)
        except ValueError:
            value = None
        if value not in datasets.SENSOR_FORMATS:
            raise argparse.ArgumentTypeError(
                f"invalid sensor count {part.strip()!r}; allowed values: "
                f"{', '.join(map(str, datasets.SENSOR_FORMATS))}")
        values.append(value)
    return values


def _positive(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"invalid iteration count {text!r}: must be a positive whole number")
    return value


def _parser():
    parser = argparse.ArgumentParser(
        prog="python -m wallfollow",
        description="Monte-Carlo cross-validation of the wall-following models "
                    "(Hammad, El-Sankary and Gu, ROBIO 2019).")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--models", type=_models, default=list(MODEL_NAMES[:7]),
                        help="comma-separated short names (default: the seven classical models); "
                             f"allowed: {', '.join(MODEL_NAMES)}")
    common.add_argument("--sensors", type=_sensors, default=list(datasets.SENSOR_FORMATS),
                        help="comma-separated dataset formats from 24, 4, 2 (default: all three)")
    common.add_argument("--iterations", type=_positive, default=50,
                        help="number of Monte-Carlo splits (default: 50, as in the paper)")
    common.add_argument("--test-size", type=int, default=546,
                        help="test samples per split (default: 546, as in the paper)")
    common.add_argument("--seed", type=int, default=0,
                        help="seeds every split and every fit (default: 0)")
    common.add_argument("--jobs", type=int, default=1,
                        help="splits fitted in parallel (default: 1; -1 uses every core)")
    common.add_argument("--no-cache", action="store_true",
                        help="recompute even when cached results exist (and overwrite them)")
    common.add_argument("--cache-dir", default=None,
                        help="folder of cached results (default: $WALLFOLLOW_CACHE, else "
                             ".cache/results in a checkout)")
    common.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    common.add_argument("--backend", choices=["loky", "dask"], default=None,
                        help="joblib backend for the splits (default: loky, local processes); "
                             "'dask' runs them on the Dask cluster given by --scheduler")
    common.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="Dask scheduler address, e.g. tcp://10.0.0.5:8786 (with --backend dask)")
    evaluate = commands.add_parser(
        "evaluate", parents=[common], help="write the per-split results as CSV",
        description="Score models on Monte-Carlo splits; write one row per "
                    "(model, n_sensors, split): model, n_sensors, split, accuracy (a fraction), "
                    "fit_seconds, predict_seconds.")
    evaluate.add_argument("--output", default="-",
                          help="CSV file to write (default: standard output)")
    commands.add_parser(
        "table1", parents=[common], help="print the summary beside the paper's Table I",
        description="Print mean accuracy, standard deviation and 95%% confidence interval "
                    "per model and format beside the paper's Table I.")
    commands.add_parser(
        "fetch", help="download (or find) and verify the three data files",
        description="Download the dataset from UCI into the cache (or read it from "
                    "$WALLFOLLOW_DATA) and verify every file.")
    return parser


def _run(arguments):
    import contextlib

    from wallfollow.evaluation import evaluate

    context = contextlib.nullcontext()
    if arguments.backend == "dask":
        from dask.distributed import Client

        context = Client(arguments.scheduler)
    with context:
        return evaluate(arguments.models, arguments.sensors, n_iterations=arguments.iterations,
                        test_size=arguments.test_size, random_state=arguments.seed,
                        n_jobs=-1 if arguments.backend == "dask" else arguments.jobs,
                        backend=arguments.backend, cache=True, refresh=arguments.no_cache,
                        cache_dir=arguments.cache_dir,
                        progress=False if arguments.no_progress else None)


def main(argv=None):
    """Run the command line; return the exit status."""
    parser = _parser()
    arguments = parser.parse_args(argv)
    if getattr(arguments, "backend", None) == "dask" and not arguments.scheduler:
        parser.error("--backend dask needs --scheduler ADDRESS (a running Dask scheduler)")
    if getattr(arguments, "scheduler", None) and getattr(arguments, "backend", None) != "dask":
        parser.error("--scheduler is only used with --backend dask")
    try:
        if arguments.command == "fetch":
            for n in datasets.SENSOR_FORMATS:
                X, _ = datasets.load(n)
                print(f"{datasets.fetch(n)}: {len(X)} rows, verified")
            return 0
        results = _run(arguments)
    except datasets.DataError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    if arguments.command == "evaluate":
        columns = ["model", "n_sensors", "split", "accuracy", "fit_seconds", "predict_seconds"]
        if arguments.output == "-":
            results[columns].to_csv(sys.stdout, index=False)
        else:
            results[columns].to_csv(arguments.output, index=False)
            print(f"wrote {len(results)} rows to {arguments.output}", file=sys.stderr)
        return 0
    from wallfollow.paper import compare_with_paper

    table = compare_with_paper(results)
    with_pct = table.copy()
    for column in ("mean", "std", "ci_low", "ci_high", "paper", "difference"):
        with_pct[column] = (100 * with_pct[column]).round(2)
    print(with_pct.to_string())
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
