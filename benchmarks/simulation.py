"""Closed-loop simulation speed: simulated steps per second, per controller.

Usage::

    python benchmarks/simulation.py [--seconds 60]

Issue target: one simulated minute (540 steps at 9 Hz) of the 2-sensor tree in well
under a second of wall time.
"""
import argparse
import time

import wallfollow as wf
from wallfollow import datasets, simulation

CONTROLLERS = [("DT", 2), ("DT", 4), ("DT", 24), ("GBC", 24), ("LDA", 2), ("GNB", 2), ("SVM", 2),
               ("FNN", 2), ("GRU", 2)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0, help="simulated seconds per run")
    args = parser.parse_args()
    print(f"{'controller':<18}{'fit s':>8}{'wall s':>9}{'steps/s':>10}{'sim min in s':>14}")
    for name, n in CONTROLLERS:
        X, y = datasets.load(n)
        start = time.perf_counter()
        model = wf.make_model(name).fit(X.to_numpy(), y.cat.codes.to_numpy())
        fitted = time.perf_counter()
        simulation.simulate(model, n, seconds=1)  # warm-up (JAX compiles here)
        begin = time.perf_counter()
        run = simulation.simulate(model, n, seconds=args.seconds)
        wall = time.perf_counter() - begin
        steps = len(run.actions)
        print(f"{f'{name} ({n})':<18}{fitted - start:>8.1f}{wall:>9.2f}{steps / wall:>10.0f}"
              f"{wall * 60 / args.seconds:>14.2f}", flush=True)


if __name__ == "__main__":
    main()
