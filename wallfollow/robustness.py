"""Robustness of trained models to sensor noise and sensor failure.

Each model is trained on clean readings (the training part of the first
Monte-Carlo split) and tested on its test part after the *raw* 24 readings are
corrupted; the 4- and 2-sensor features are then recomputed from the corrupted
readings through :data:`wallfollow.datasets.SIMPLIFIED_ARCS`, so that every
format sees the same fault.

- noise: Gaussian, of standard deviation ``level`` metres, added to every
  reading, and the result kept within the sonar's range ``[0, MAX_RANGE]``;
- failure: ``level`` sensors, drawn at random, read their maximum range
  (``"failed-max"``, a sensor that hears no echo) or zero (``"failed-zero"``,
  a sensor stuck at contact).

Examples
--------
>>> import numpy as np
>>> readings = np.full((1, 24), 2.0)
>>> fail_sensors(readings, [0, 23], mode="zero")[0, [0, 1, 23]].tolist()
[0.0, 2.0, 0.0]
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pandas as pd
from joblib import Parallel, delayed
from sklearn.base import clone

from wallfollow import datasets

__all__ = ["FAILURE_MODES", "MAX_RANGE", "add_noise", "fail_sensors", "robustness_curves"]

#: The sonar's range in the data, metres: readings are capped at about 5 m.
MAX_RANGE = 5.0

#: What a failed sensor reads.
FAILURE_MODES = {"failed-max": MAX_RANGE, "failed-zero": 0.0}


def add_noise(raw, scale, random_state=0):
    """Readings with Gaussian noise of standard deviation ``scale`` metres, kept in range.

    Examples
    --------
    >>> noisy = add_noise(np.full((1000, 24), 1.0), 0.1, random_state=0)
    >>> round(float(noisy.std()), 2)
    0.1
    """
    readings = np.asarray(raw, dtype=float)
    if scale < 0:
        raise ValueError(f"scale={scale!r}: a standard deviation must be 0 or more")
    if scale == 0:
        return readings.copy()
    rng = np.random.default_rng(random_state)
    return np.clip(readings + rng.normal(0.0, scale, readings.shape), 0.0, MAX_RANGE)


def fail_sensors(raw, sensors, mode="max"):
    """Readings with the given sensors (positions 0 .. 23) failed for every sample.

    ``mode`` is ``"max"`` (the sensor reads :data:`MAX_RANGE`) or ``"zero"``.

    Examples
    --------
    >>> fail_sensors(np.full((1, 24), 2.0), [12], mode="max")[0, 12]
    np.float64(5.0)
    """
    value = {"max": MAX_RANGE, "zero": 0.0}.get(mode)
    if value is None:
        raise ValueError(f"mode={mode!r}; allowed values: 'max', 'zero'")
    readings = np.array(raw, dtype=float)
    readings[:, list(sensors)] = value
    return readings


def _corrupted_sets(raw_test, noise_levels, failed_counts, n_draws, random_state):
    """Every corrupted copy of the test readings, with its description."""
    sets = []
    for level in noise_levels:
        for draw in range(n_draws if level else 1):
            seed = np.random.SeedSequence([random_state, 1, draw, int(round(level * 1000))])
            sets.append((("noise", level, draw), add_noise(raw_test, level, seed)))
    for count in failed_counts:
        for draw in range(n_draws if count else 1):
            rng = np.random.default_rng(np.random.SeedSequence([random_state, 2, draw, count]))
            sensors = rng.choice(24, size=count, replace=False)
            for mode in ("max", "zero"):
                sets.append(((f"failed-{mode}", count, draw), fail_sensors(raw_test, sensors, mode)))
    return sets


def _one_model(estimator, n_sensors, train, test, settings, data_home):
    os.environ.setdefault("XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false "
                                       "intra_op_parallelism_threads=1")
    raw, y = datasets.load(24, data_home=data_home)
    raw, codes = raw.to_numpy(), y.cat.codes.to_numpy()
    model = clone(estimator).fit(datasets.simplify(raw[train], n_sensors), codes[train])
    sets = _corrupted_sets(raw[test], **settings)
    features = np.concatenate([datasets.simplify(readings, n_sensors) for _, readings in sets])
    predicted = np.asarray(model.predict(features)).reshape(len(sets), len(test))
    return [(*label, float(np.mean(row == codes[test]))) for (label, _), row in zip(sets, predicted)]


def robustness_curves(models, n_sensors=datasets.SENSOR_FORMATS, *,
                      noise_levels=(0.0, 0.05, 0.1, 0.2, 0.3, 0.5),
                      failed_counts=(0, 1, 2, 3, 4, 6, 8), n_draws=10, random_state=0,
                      n_jobs=1, cache=True, cache_dir=None, data_home=None):
    """Test accuracy of models trained on clean data, under noise and failed sensors.

    Parameters
    ----------
    models : list of str or dict
        Short names or ``{name: estimator}``, as for :func:`wallfollow.evaluate`.
    n_sensors : int or iterable of int, default (24, 4, 2)
    noise_levels : sequence of float
        Standard deviations of the noise, metres.
    failed_counts : sequence of int
        Numbers of failed sensors (of the 24).
    n_draws : int, default 10
        Random draws of the noise, and of which sensors fail, per level.
    random_state : int, default 0
        Seeds the split, the fits and the draws.
    n_jobs : int, default 1
        Models fitted in parallel.
    cache, cache_dir, data_home :
        As for :func:`wallfollow.evaluate`; results are keyed by the model,
        its parameters, the data, these settings and the code.

    Returns
    -------
    pandas.DataFrame
        One row per (model, n_sensors, corruption, level, draw): ``accuracy``.
        ``corruption`` is ``"noise"``, ``"failed-max"`` or ``"failed-zero"``.

    Examples
    --------
    >>> curves = robustness_curves(["DT"], 2, noise_levels=(0.0,), failed_counts=(0,),
    ...                            n_draws=1, cache=False)
    >>> curves[["corruption", "level", "accuracy"]].values.tolist()
    [['noise', 0.0, 1.0], ['failed-max', 0.0, 1.0], ['failed-zero', 0.0, 1.0]]
    """
    from wallfollow.evaluation import (_as_estimators, _code_fingerprint, _versions,
                                       default_cache_dir, monte_carlo_splits)

    estimators = _as_estimators(models, random_state)
    formats = [n_sensors] if isinstance(n_sensors, (int, np.integer)) else list(n_sensors)
    settings = {"noise_levels": tuple(float(v) for v in noise_levels),
                "failed_counts": tuple(int(v) for v in failed_counts),
                "n_draws": int(n_draws), "random_state": int(random_state)}
    raw, _ = datasets.load(24, data_home=data_home)
    (train, test), = monte_carlo_splits(len(raw), 1, random_state=random_state)
    cache_dir = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    jobs, frames = [], {}
    for n in formats:
        for name, estimator in estimators.items():
            key = {"kind": "robustness", "settings": settings, "n_sensors": n,
                   "estimator": f"{type(estimator).__module__}.{type(estimator).__qualname__}",
                   "params": {k: repr(v) for k, v in sorted(estimator.get_params().items())},
                   "data_sha256": datasets.data_checksum(24, data_home=data_home),
                   "versions": _versions(estimator), "code": _code_fingerprint(__file__)}
            digest = hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()
            path = cache_dir / f"robustness-{n}-sensors-{digest[:24]}.csv"
            if cache and path.is_file():
                frames[name, n] = pd.read_csv(path)
            else:
                jobs.append((name, n, estimator, path, key))
    outputs = Parallel(n_jobs=n_jobs)(
        delayed(_one_model)(estimator, n, train, test, settings, data_home)
        for _, n, estimator, _, _ in jobs)
    for (name, n, _, path, key), rows in zip(jobs, outputs):
        frame = pd.DataFrame(rows, columns=["corruption", "level", "draw", "accuracy"])
        if cache:
            path.parent.mkdir(parents=True, exist_ok=True)
            frame.to_csv(path.with_suffix(".tmp"), index=False)
            os.replace(path.with_suffix(".tmp"), path)
            path.with_suffix(".json").write_text(json.dumps({"name": name, "key": key}, indent=1))
        frames[name, n] = frame
    ordered = [frames[name, n].assign(model=name, n_sensors=n)
               for n in formats for name in estimators]
    columns = ["model", "n_sensors", "corruption", "level", "draw", "accuracy"]
    return pd.concat(ordered, ignore_index=True)[columns]
