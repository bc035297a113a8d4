"""Time the deep half of Table I: 5 networks x 3 formats x 50 splits x 200 epochs.

Targets (issue 4) on a 2-core CPU: the whole deep half in at most 10 minutes of wall time,
and the vectorised training (all splits in one program) at least 20x faster than fitting the
splits one after another.

    .venv/bin/python benchmarks/deep.py [--jobs 2] [--single-epochs 20]

1. Per network and format, in this process with single-threaded XLA (as the evaluator's
   workers run): the steady-state seconds per epoch of the vectorised training of all 50
   splits, and of one single fit on one split, each from the difference between a
   ``--short``- and a ``--long``-epoch run after a warm-up (so compiling is not counted),
   extrapolated to 200 epochs (and, for single fits, 50 splits one after another). The
   speed-up is their ratio.
2. The whole deep half as the book runs it: ``evaluate(DEEP_MODELS, n_jobs=2)``, without the
   cache (networks side by side in worker processes).
3. With ``--scaling``: what two worker processes deliver on this machine. The same vectorised
   training (``--scaling-cell``, default FNN on 24 sensors, 50 splits, ``--short`` epochs) runs
   alone, then twice at once in two processes; the ratio of the work done per second is the
   parallel speed-up available to part 2 (2.0 on two independent cores).
"""

import argparse
import os
import time

import numpy as np
import pandas as pd

from wallfollow import DEEP_MODELS, datasets, evaluate, make_model, monte_carlo_splits
from wallfollow.evaluation import _XLA_FLAGS  # the flags of the evaluator's workers

TARGET_SECONDS = 600
TARGET_SPEEDUP = 20


def seconds_per_epoch(run, short, long):
    """Steady-state seconds per epoch: (time of a long run - time of a short one) / difference."""
    run(short)  # compile (the programs do not depend on the number of epochs)
    times = []
    for epochs in (short, long):
        start = time.perf_counter()
        run(epochs)
        times.append(time.perf_counter() - start)
    return max(times[1] - times[0], 1e-9) / (long - short)


def _cell_data(n_sensors, n_iterations):
    """Features, class codes and Monte-Carlo splits of one format, as the evaluator uses them."""
    X, y = datasets.load(n_sensors)
    X, y = X.to_numpy(), y.cat.codes.to_numpy()
    return X, y, monte_carlo_splits(len(X), n_iterations)


def _train_cell(name, n_sensors, epochs):
    os.environ["XLA_FLAGS"] = _XLA_FLAGS
    X, y, splits = _cell_data(n_sensors, 50)
    make_model(name).set_params(epochs=epochs).fit_predict_splits(X, y, splits)  # compile
    start = time.perf_counter()
    make_model(name).set_params(epochs=epochs).fit_predict_splits(X, y, splits)
    return time.perf_counter() - start


def parallel_scaling(name, n_sensors, epochs):
    """Seconds of one training alone and of two at once; the parallel speed-up."""
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing

    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(1, mp_context=context) as pool:
        alone = pool.submit(_train_cell, name, n_sensors, epochs).result()
    with ProcessPoolExecutor(2, mp_context=context) as pool:
        both = [f.result() for f in
                [pool.submit(_train_cell, name, n_sensors, epochs) for _ in range(2)]]
    return alone, both, 2 * alone / max(both)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--iterations", type=int, default=50)
    parser.add_argument("--short", type=int, default=10)
    parser.add_argument("--long", type=int, default=30)
    parser.add_argument("--models", default=",".join(DEEP_MODELS))
    parser.add_argument("--skip-cells", action="store_true",
                        help="only time the whole deep half (part 2)")
    parser.add_argument("--skip-total", action="store_true",
                        help="only time the cells and the speed-up (part 1)")
    parser.add_argument("--scaling", action="store_true",
                        help="also measure what two worker processes deliver (part 3)")
    parser.add_argument("--scaling-cell", default="FNN/24",
                        help="the network/format that part 3 trains (default FNN/24)")
    arguments = parser.parse_args()
    if arguments.scaling:
        name, n_sensors = arguments.scaling_cell.split("/")
        alone, both, speedup = parallel_scaling(name, int(n_sensors), arguments.short)
        print(f"{arguments.scaling_cell}, {arguments.short} epochs x 50 splits: {alone:.1f} s "
              f"alone, {both[0]:.1f} s and {both[1]:.1f} s two at once: parallel speed-up "
              f"{speedup:.2f} of 2", flush=True)
    models = arguments.models.split(",")
    rows = []
    if not arguments.skip_cells:
        os.environ.setdefault("XLA_FLAGS", _XLA_FLAGS)
        for name in models:
            for n in (24, 4, 2):
                X, y, splits = _cell_data(n, arguments.iterations)
                train = splits[0][0]
                vectorised = seconds_per_epoch(
                    lambda e: make_model(name).set_params(epochs=e).fit_predict_splits(X, y, splits),
                    arguments.short, arguments.long) * 200
                single = seconds_per_epoch(
                    lambda e: make_model(name).set_params(epochs=e).fit(X[train], y[train]),
                    arguments.short, arguments.long) * 200 * arguments.iterations
                rows.append({"network": name, "n_sensors": n, "vectorised_s": vectorised,
                             "sequential_s": single, "speed-up": single / vectorised})
                print(f"{name:>7} {n:>2}: vectorised {vectorised:7.1f} s, sequential "
                      f"{single:8.1f} s, speed-up {single / vectorised:5.1f}x "
                      "(200 epochs, extrapolated)", flush=True)
        table = pd.DataFrame(rows).set_index(["network", "n_sensors"])
        print()
        print(f"seconds for 200 epochs x {arguments.iterations} splits, single-threaded XLA, "
              "compiling excluded:")
        print(table.round(1).to_string())
        print(f"\nspeed-up: min {table['speed-up'].min():.1f}x, median "
              f"{table['speed-up'].median():.1f}x (target {TARGET_SPEEDUP}x)")
        print(f"sum of the cells' vectorised runs: {table['vectorised_s'].sum():.1f} s")
    if arguments.skip_total:
        return
    start = time.perf_counter()
    evaluate(models, n_iterations=arguments.iterations, n_jobs=arguments.jobs, cache=False,
             progress=False)
    total = time.perf_counter() - start
    print(f"\nthe deep half as the book runs it (n_jobs={arguments.jobs}, {os.cpu_count()} cores): "
          f"{total:.1f} s (target {TARGET_SECONDS} s: {'met' if total <= TARGET_SECONDS else 'NOT met'})")


if __name__ == "__main__":
    main()
