"""Monte-Carlo cross-validation as the paper runs it, with a result cache.

The paper shuffles the 5456 samples, holds out 546 (10 %) for testing, fits
on the other 4910, scores accuracy, and repeats 50 times. Here the splits
are a pure function of ``(n_samples, n_iterations, test_size, random_state)``
and every model is scored on the same splits (a paired design), so that
models can be compared split by split.

Examples
--------
>>> splits = monte_carlo_splits(5456, n_iterations=3, random_state=0)
>>> [(len(train), len(test)) for train, test in splits]
[(4910, 546), (4910, 546), (4910, 546)]
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import time
from pathlib import Path

import numpy as np
import pandas as pd
from joblib import Parallel, delayed
from sklearn.base import clone
from sklearn.model_selection import BaseCrossValidator

from wallfollow import datasets
from wallfollow.models import make_model

__all__ = [
    "BlockedKFold",
    "DEFAULT_TEST_SIZE",
    "LeaveOneRoundOut",
    "MonteCarloSplit",
    "default_cache_dir",
    "evaluate",
    "monte_carlo_splits",
    "pooled_confusion_matrix",
    "summarize",
]

#: The paper's test-set size: 546 of 5456 samples (10 %, a 9:1 ratio of
#: training to test samples, which the paper calls 10:1).
DEFAULT_TEST_SIZE = 546

#: Bump when a change to this module changes what a cached result means.
_CACHE_SCHEMA = 1


def _resolve_test_size(n_samples, test_size):
    if isinstance(test_size, float):
        if not 0.0 < test_size < 1.0:
            raise ValueError(f"test_size={test_size!r}: a fraction must lie strictly between 0 and 1")
        test_size = math.ceil(test_size * n_samples)
    if not isinstance(test_size, (int, np.integer)) or not 0 < test_size < n_samples:
        raise ValueError(f"test_size={test_size!r}: must be a whole number from 1 to "
                         f"{n_samples - 1} or a fraction")
    return int(test_size)


def monte_carlo_splits(n_samples, n_iterations=50, test_size=DEFAULT_TEST_SIZE, random_state=0):
    """Random train/test splits of ``range(n_samples)``, one per iteration.

    Split ``i`` depends only on ``(n_samples, test_size, random_state, i)``,
    so the first 50 splits of a 1000-iteration run are the 50 splits of a
    50-iteration run with the same seed.

    Parameters
    ----------
    n_samples : int
    n_iterations : int, default 50
    test_size : int or float, default 546
        Number of test samples, or a fraction of ``n_samples`` (rounded up,
        as scikit-learn's ``ShuffleSplit`` does).
    random_state : int, default 0

    Returns
    -------
    list of (train, test)
        Sorted, disjoint integer index arrays that together cover every sample.

    Examples
    --------
    >>> (train, test), = monte_carlo_splits(10, n_iterations=1, test_size=3, random_state=1)
    >>> len(train), len(test), sorted(set(train) | set(test)) == list(range(10))
    (7, 3, True)
    """
    if not isinstance(n_iterations, (int, np.integer)) or n_iterations < 1:
        raise ValueError(f"n_iterations={n_iterations!r}: must be a positive whole number")
    test_size = _resolve_test_size(n_samples, test_size)
    splits = []
    for iteration in range(int(n_iterations)):
        rng = np.random.default_rng(np.random.SeedSequence([int(random_state), iteration]))
        order = rng.permutation(n_samples)
        splits.append((np.sort(order[test_size:]), np.sort(order[:test_size])))
    return splits


class MonteCarloSplit(BaseCrossValidator):
    """Monte-Carlo cross-validator: repeated random train/test splits.

    A scikit-learn cross-validator over :func:`monte_carlo_splits`, usable
    wherever ``cv=`` is accepted.

    Parameters
    ----------
    n_splits : int, default 50
    test_size : int or float, default 546
    random_state : int, default 0

    Examples
    --------
    >>> from sklearn.model_selection import cross_val_score
    >>> from sklearn.tree import DecisionTreeClassifier
    >>> X, y = datasets.load(2)
    >>> scores = cross_val_score(DecisionTreeClassifier(random_state=0), X, y,
    ...                          cv=MonteCarloSplit(n_splits=3))
    >>> scores.round(3).tolist()
    [1.0, 1.0, 1.0]
    """

    def __init__(self, n_splits=50, test_size=DEFAULT_TEST_SIZE, random_state=0):
        self.n_splits = n_splits
        self.test_size = test_size
        self.random_state = random_state

    def split(self, X, y=None, groups=None):
        yield from monte_carlo_splits(len(X), self.n_splits, self.test_size, self.random_state)

    def get_n_splits(self, X=None, y=None, groups=None):
        return self.n_splits


def _check_gap(gap):
    if not isinstance(gap, (int, np.integer)) or gap < 0:
        raise ValueError(f"gap={gap!r}: must be a whole number of samples, 0 or more")
    return int(gap)


def _blocked_split(n_samples, starts, gap):
    """Test on each block ``[starts[k], starts[k + 1])``; train on the rest, less ``gap``
    samples on each side of the test block."""
    edges = list(starts) + [n_samples]
    every = np.arange(n_samples)
    for first, stop in zip(edges[:-1], edges[1:]):
        keep = (every < first - gap) | (every >= stop + gap)
        yield every[keep], every[first:stop]


class BlockedKFold(BaseCrossValidator):
    """K-fold over contiguous blocks of a time series, never shuffled.

    Fold ``k`` tests on the ``k``-th block of consecutive samples and trains on
    the others, so a test sample's neighbours in time are in the training set
    only at the block edges; ``gap`` removes those too.

    Parameters
    ----------
    n_splits : int, default 11
        Number of blocks. 11 blocks of the 5456 samples are 496 each, a 10:1
        ratio of training to test samples like the paper's Monte-Carlo splits.
    gap : int, default 0
        Samples left out of the training set on each side of the test block
        (at 9 Hz, 45 samples are 5 seconds).

    Examples
    --------
    >>> [(train.tolist(), test.tolist()) for train, test in BlockedKFold(3).split(range(6))]
    [([2, 3, 4, 5], [0, 1]), ([0, 1, 4, 5], [2, 3]), ([0, 1, 2, 3], [4, 5])]
    >>> [train.tolist() for train, _ in BlockedKFold(3, gap=1).split(range(6))]
    [[3, 4, 5], [0, 5], [0, 1, 2]]
    """

    def __init__(self, n_splits=11, gap=0):
        self.n_splits = n_splits
        self.gap = gap

    def split(self, X, y=None, groups=None):
        n_samples = len(X)
        if not isinstance(self.n_splits, (int, np.integer)) or not 2 <= self.n_splits <= n_samples:
            raise ValueError(f"n_splits={self.n_splits!r}: must be a whole number from 2 to "
                             f"{n_samples} (the number of samples)")
        gap = _check_gap(self.gap)
        sizes = np.full(self.n_splits, n_samples // self.n_splits)
        sizes[:n_samples % self.n_splits] += 1
        starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        yield from _blocked_split(n_samples, starts, gap)

    def get_n_splits(self, X=None, y=None, groups=None):
        return self.n_splits


class LeaveOneRoundOut(BaseCrossValidator):
    """Test on one round of the room at a time, train on the other rounds.

    Parameters
    ----------
    boundaries : sequence of int
        First sample of every round after the first, increasing, as
        :func:`wallfollow.datasets.find_rounds` returns them.
    gap : int, default 0
        Samples left out of the training set on each side of the test round.

    Examples
    --------
    >>> splitter = LeaveOneRoundOut(boundaries=[2, 5])
    >>> [test.tolist() for _, test in splitter.split(range(7))]
    [[0, 1], [2, 3, 4], [5, 6]]
    """

    def __init__(self, boundaries, gap=0):
        self.boundaries = boundaries
        self.gap = gap

    def _starts(self, n_samples):
        starts = [0] + [int(b) for b in self.boundaries]
        if any(b <= a for a, b in zip(starts, starts[1:])) or starts[-1] >= n_samples:
            raise ValueError(f"boundaries={list(self.boundaries)!r}: must increase strictly, "
                             f"from above 0 to below {n_samples} (the number of samples)")
        return starts

    def split(self, X, y=None, groups=None):
        yield from _blocked_split(len(X), self._starts(len(X)), _check_gap(self.gap))

    def get_n_splits(self, X=None, y=None, groups=None):
        return len(self.boundaries) + 1


def default_cache_dir():
    """Folder of cached evaluation results.

    ``$WALLFOLLOW_CACHE`` if set; else ``.cache/results`` in a source checkout
    (git-ignored); else ``results`` in the user's cache folder.

    Examples
    --------
    >>> from pathlib import Path
    >>> isinstance(default_cache_dir(), Path)
    True
    """
    if os.environ.get("WALLFOLLOW_CACHE"):
        return Path(os.environ["WALLFOLLOW_CACHE"])
    checkout = Path(__file__).resolve().parent.parent
    if (checkout / "pyproject.toml").is_file():
        return checkout / ".cache" / "results"
    import pooch

    return Path(pooch.os_cache("wallfollow")) / "results"


def _versions(estimator):
    import sklearn

    versions = {"numpy": np.__version__, "scikit-learn": sklearn.__version__,
                "schema": _CACHE_SCHEMA}
    if type(estimator).__module__.startswith("wallfollow.deep"):
        import jax
        import optax

        versions.update(jax=jax.__version__, optax=optax.__version__,
                        backend=jax.default_backend())
    module = __import__(type(estimator).__module__, fromlist=["_"])
    if type(estimator).__module__.startswith("wallfollow") and getattr(module, "__file__", None):
        # the package's own estimators: a change to their code is a change of result
        versions["source_sha256"] = _code_fingerprint(module.__file__)
    return versions


def _code_fingerprint(path):
    """SHA-256 of a module's code without its docstrings and comments, so that editing the
    documentation does not throw away results while any change to the code does."""
    import ast

    tree = ast.parse(Path(path).read_text())
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if (isinstance(body, list) and body and isinstance(body[0], ast.Expr)
                and isinstance(getattr(body[0], "value", None), ast.Constant)
                and isinstance(body[0].value.value, str)):
            node.body = body[1:] or [ast.Pass()]
    return hashlib.sha256(ast.dump(tree).encode()).hexdigest()


def _describe_cv(cv, splits):
    """What identifies a cross-validator's splits in a cache key: its class, its
    parameters and a checksum of the index arrays themselves."""
    digest = hashlib.sha256()
    for train, test in splits:
        digest.update(np.asarray(train, dtype=np.int64).tobytes() + b"|")
        digest.update(np.asarray(test, dtype=np.int64).tobytes() + b"/")
    params = cv.get_params() if hasattr(cv, "get_params") else {}
    return {"class": f"{type(cv).__module__}.{type(cv).__qualname__}",
            "params": {k: repr(v) for k, v in sorted(params.items())},
            "splits_sha256": digest.hexdigest()}


def _cache_key(estimator, n_sensors, data_sha, n_iterations, test_size, random_state, cv=None):
    """What determines a result (not the model's display name: one estimator under two
    names is computed once)."""
    params = estimator.get_params(deep=True)
    key = {
        "estimator": f"{type(estimator).__module__}.{type(estimator).__qualname__}",
        "params": {k: repr(v) for k, v in sorted(params.items())},
        "data_sha256": data_sha,
        "n_sensors": n_sensors,
        "n_iterations": int(n_iterations),
        "test_size": int(test_size),
        "random_state": int(random_state),
        "versions": _versions(estimator),
    }
    if cv is not None:  # Monte-Carlo keys stay as they were, so their results stay valid
        key["cv"] = cv
    digest = hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()
    return key, digest


def _fit_predict(estimator, X, y, train, test):
    model = clone(estimator)
    start = time.perf_counter()
    model.fit(X[train], y[train])
    fitted = time.perf_counter()
    predicted = model.predict(X[test])
    done = time.perf_counter()
    return np.asarray(predicted, dtype=np.int8), fitted - start, done - fitted


def _progress_enabled(progress):
    if progress is None:
        return not os.environ.get("WALLFOLLOW_NO_PROGRESS")
    return bool(progress)


def _as_stored(predictions, fit_seconds, predict_seconds, extras):
    """Arrays for the cache: predictions as one row per split when every test set has the
    same size, else concatenated with the test sizes beside them."""
    rows = [np.asarray(row, dtype=np.int8) for row in predictions]
    if len({len(row) for row in rows}) == 1:
        stored = {"predictions": np.stack(rows)}
    else:
        stored = {"predictions": np.concatenate(rows),
                  "test_sizes": np.array([len(row) for row in rows])}
    return {**stored, "fit_seconds": np.asarray(fit_seconds, dtype=float),
            "predict_seconds": np.asarray(predict_seconds, dtype=float),
            **{f"extra_{k}": np.asarray(v) for k, v in extras.items()}}


def _split_predictions(stored):
    """The stored predictions, one array per split."""
    if "test_sizes" in stored:
        return np.split(stored["predictions"], np.cumsum(stored["test_sizes"])[:-1])
    return list(stored["predictions"])


def _backend(backend):
    """joblib's configuration for a named backend (external ones such as "dask" are
    registered by ``parallel_config``), or nothing for joblib's default."""
    import contextlib

    from joblib import parallel_config

    return parallel_config(backend=backend) if backend else contextlib.nullcontext()


def _run_splits(name, estimator, X, y, splits, n_jobs, progress, backend):
    """Fit a clone of the estimator on every split, the splits in parallel."""
    tasks = (delayed(_fit_predict)(estimator, X, y, train, test) for train, test in splits)
    with _backend(backend):
        outputs = Parallel(n_jobs=n_jobs, return_as="generator")(tasks)
        if _progress_enabled(progress):
            from tqdm.auto import tqdm

            outputs = tqdm(outputs, total=len(splits), desc=name, leave=False)
        outputs = list(outputs)
    return _as_stored([o[0] for o in outputs], [o[1] for o in outputs],
                      [o[2] for o in outputs], {})


#: XLA on the CPU runs each vectorised training single-threaded, in a worker
#: process of its own: the same arithmetic whatever ``n_jobs``, and the cells
#: (network x format) run side by side on the cores.
_XLA_FLAGS = "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"


def _vectorised_worker(estimator, X, y, splits, progress):
    os.environ["XLA_FLAGS"] = _XLA_FLAGS
    return estimator.fit_predict_splits(X, y, splits, progress=progress)


def _shape_groups(splits):
    """Positions of the splits grouped by (training size, test size): a vectorised
    program trains one group of equally shaped splits."""
    groups = {}
    for i, (train, test) in enumerate(splits):
        groups.setdefault((len(train), len(test)), []).append(i)
    return list(groups.values())


#: Networks with more multiply-adds per sample than this (the weight-sharing DFNN on 24
#: sensors) train each group of splits as two programs of half the splits, so that the
#: heaviest cell does not keep one core busy long after the other has run out of work.
#: The rule depends on the cell alone, never on ``n_jobs``: the same programs, the same
#: arithmetic, on any number of cores.
_HEAVY_MULTIPLY_ADDS = 4096


def _vectorised_tasks(cell, splits):
    """(positions, estimated cost) of the programs that train one cell's splits."""
    from .deep import multiply_adds

    estimator = cell["estimator"]
    try:
        work = multiply_adds(estimator.architecture, cell["n"], estimator.sequence)
    except (AttributeError, KeyError):  # another vectorised estimator: no estimate
        work = 1
    tasks = []
    for positions in _shape_groups(splits):
        pieces = 2 if work > _HEAVY_MULTIPLY_ADDS and len(positions) > 1 else 1
        for part in np.array_split(np.asarray(positions), pieces):
            tasks.append((part.tolist(), work * len(part)))
    return tasks


def _merge_groups(parts, n_splits):
    """Put the groups' outputs back in split order."""
    predictions, fit_seconds, predict_seconds = [None] * n_splits, np.zeros(n_splits), np.zeros(n_splits)
    extras = {}
    for positions, (predicted, fitted, predict_time, extra) in parts:
        for j, i in enumerate(positions):
            predictions[i], fit_seconds[i], predict_seconds[i] = predicted[j], fitted[j], predict_time[j]
        for k, v in extra.items():
            extras.setdefault(k, [None] * n_splits)
            for j, i in enumerate(positions):
                extras[k][i] = v[j]
    return _as_stored(predictions, fit_seconds, predict_seconds,
                      {k: np.stack(v) for k, v in extras.items()})


def _run_vectorised(cells, data, n_jobs, progress, backend):
    """Train the vectorised cells, each group of equally shaped splits in a worker
    process, ``n_jobs`` at a time; yield (cell, stored result) as each cell finishes.

    The accelerator (if JAX has one) is used in-process instead: there the
    work is not limited by CPU cores.
    """
    if not cells:
        return
    import jax

    tasks = [(c, positions, cost) for c, cell in enumerate(cells)
             for positions, cost in _vectorised_tasks(cell, data[cell["n"]][2])]
    parts = {c: [] for c in range(len(cells))}

    def finished(c, positions, output):
        parts[c].append((positions, output))
        if sum(len(p) for p, _ in parts[c]) == len(data[cells[c]["n"]][2]):
            return cells[c], _merge_groups(parts[c], len(data[cells[c]["n"]][2]))
        return None

    if jax.default_backend() != "cpu":
        for c, positions, _ in tasks:
            X, y, splits = data[cells[c]["n"]]
            output = cells[c]["estimator"].fit_predict_splits(
                X, y, [splits[i] for i in positions], progress=_progress_enabled(progress))
            done = finished(c, positions, output)
            if done:
                yield done
        return
    from joblib import cpu_count

    workers = min(len(tasks), cpu_count() if n_jobs in (None, -1) else max(1, n_jobs))
    # heaviest first, so that the workers finish together (longest processing time first)
    tasks.sort(key=lambda task: -task[2])
    jobs = [delayed(_vectorised_worker)(cells[c]["estimator"], data[cells[c]["n"]][0],
                                        data[cells[c]["n"]][1],
                                        [data[cells[c]["n"]][2][i] for i in positions],
                                        _progress_enabled(progress) and workers == 1)
            for c, positions, _ in tasks]
    with _backend(backend or "loky"):
        outputs = Parallel(n_jobs=workers, return_as="generator")(jobs)
        if _progress_enabled(progress) and workers > 1:
            from tqdm.auto import tqdm

            outputs = tqdm(outputs, total=len(jobs), desc="networks", leave=False)
        for (c, positions, _), output in zip(tasks, outputs):
            done = finished(c, positions, output)
            if done:
                yield done


def _as_estimators(models, random_state):
    if isinstance(models, str):
        models = [m.strip() for m in models.split(",") if m.strip()]
    if isinstance(models, dict):
        return dict(models)
    return {name: make_model(name, random_state=random_state) for name in models}


def evaluate(models, n_sensors=datasets.SENSOR_FORMATS, *, cv=None, n_iterations=50,
             test_size=DEFAULT_TEST_SIZE, random_state=0, n_jobs=1, backend=None, cache=True,
             refresh=False, cache_dir=None, progress=None, data_home=None, return_predictions=False):
    """Score models on the same splits for all: Monte-Carlo, as the paper does, by default.

    Parameters
    ----------
    models : str, list of str, or dict
        Registered short names (see :data:`wallfollow.models.MODEL_NAMES`),
        as a list or a comma-separated string, or a ``{name: estimator}`` dict.
        Named models are built with ``make_model(name, random_state)``.
    n_sensors : int or iterable of int, default (24, 4, 2)
        Dataset formats.
    cv : cross-validator, optional
        Any object with scikit-learn's ``split(X)`` (for example
        :class:`BlockedKFold` or :class:`LeaveOneRoundOut`). Default: the
        paper's Monte-Carlo splits, set by the next three parameters.
    n_iterations : int, default 50
    test_size : int or float, default 546
    random_state : int, default 0
        Seeds the Monte-Carlo splits and every estimator.
    n_jobs : int, default 1
        Splits fitted in parallel (joblib); results do not depend on it.
    backend : str, optional
        joblib backend, for example ``"dask"`` inside a ``dask.distributed``
        client's context (see the scaling chapter). Default: joblib's (loky).
    cache : bool, default True
        Read and write results in ``cache_dir``, keyed by everything that
        determines them (model and parameters, data checksum, the splits,
        library versions).
    refresh : bool, default False
        Recompute even when a cached result exists, and overwrite it.
    cache_dir : str or Path, optional
        Default :func:`default_cache_dir`.
    progress : bool, optional
        Show a tqdm progress bar; default on unless ``$WALLFOLLOW_NO_PROGRESS``
        is set.
    data_home : optional
        Passed to :func:`wallfollow.datasets.load`.
    return_predictions : bool, default False
        Also return ``{(model, n_sensors): predictions}`` of class codes
        (positions in :data:`wallfollow.datasets.CLASSES`): an
        ``(n_splits, test_size)`` array when every test set has the same
        size, else a list of one array per split. And the extras (for
        example training curves) that a model's vectorised path returns.

    Returns
    -------
    results : pandas.DataFrame
        One row per (model, n_sensors, split): ``model``, ``n_sensors``,
        ``split``, ``accuracy`` (a fraction), ``test_size``, ``fit_seconds``,
        ``predict_seconds``.
    predictions, extras : dict
        Only with ``return_predictions=True``.

    Examples
    --------
    >>> results = evaluate(["DT", "GNB"], n_sensors=2, n_iterations=3, cache=False,
    ...                    progress=False)
    >>> results.groupby("model").accuracy.mean().round(3).to_dict()
    {'DT': 1.0, 'GNB': 0.913}
    >>> blocked = evaluate("GNB", n_sensors=2, cv=BlockedKFold(4), cache=False, progress=False)
    >>> blocked.test_size.tolist()
    [1364, 1364, 1364, 1364]
    """
    estimators = _as_estimators(models, random_state)
    formats = [n_sensors] if isinstance(n_sensors, (int, np.integer)) else list(n_sensors)
    cache_dir = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    data, cells = {}, []
    for n in formats:
        X, y = datasets.load(n, data_home=data_home)
        X_values, y_codes = X.to_numpy(), y.cat.codes.to_numpy().astype(np.int64)
        if cv is None:
            test_count = _resolve_test_size(len(X), test_size)
            splits = monte_carlo_splits(len(X), n_iterations, test_count, random_state)
            described, split_count = None, n_iterations
        else:
            splits = [(np.asarray(train), np.asarray(test)) for train, test in cv.split(X_values)]
            if not splits:
                raise ValueError(f"cv={cv!r} gave no splits")
            described, split_count, test_count = _describe_cv(cv, splits), len(splits), 0
        data[n] = (X_values, y_codes, splits)
        data_sha = datasets.data_checksum(n, data_home=data_home)
        for name, estimator in estimators.items():
            key, digest = _cache_key(estimator, n, data_sha, split_count, test_count,
                                     random_state, described)
            cells.append({"name": name, "n": n, "estimator": estimator, "key": key,
                          "path": cache_dir / f"{n}-sensors-{digest[:24]}.npz", "stored": None})
    for cell in cells:
        if cache and not refresh and cell["path"].is_file():
            with np.load(cell["path"], allow_pickle=False) as archive:
                cell["stored"] = {k: archive[k] for k in archive.files}
    missing = [cell for cell in cells if cell["stored"] is None]
    vectorised = [cell for cell in missing if hasattr(cell["estimator"], "fit_predict_splits")]
    for cell, output in _run_vectorised(vectorised, data, n_jobs, progress, backend):
        cell["stored"] = output
        if cache:  # as each finishes, so that an interrupted run keeps what it did
            _store(cell["path"], output, cell["key"], cell["name"])
    for cell in missing:
        if cell["stored"] is None:
            X_values, y_codes, splits = data[cell["n"]]
            cell["stored"] = _run_splits(cell["name"], cell["estimator"], X_values, y_codes,
                                         splits, n_jobs, progress, backend)
            if cache:
                _store(cell["path"], cell["stored"], cell["key"], cell["name"])
    frames, predictions, extras = [], {}, {}
    for cell in cells:
        name, n, stored = cell["name"], cell["n"], cell["stored"]
        _, y_codes, splits = data[n]
        rows = _split_predictions(stored)
        accuracy = [float(np.mean(row == y_codes[test])) for row, (_, test) in zip(rows, splits)]
        frames.append(pd.DataFrame({
            "model": name, "n_sensors": n, "split": np.arange(len(splits)),
            "accuracy": accuracy, "test_size": [len(test) for _, test in splits],
            "fit_seconds": stored["fit_seconds"], "predict_seconds": stored["predict_seconds"]}))
        predictions[(name, n)] = stored["predictions"] if "test_sizes" not in stored else rows
        extras[(name, n)] = {k[len("extra_"):]: v for k, v in stored.items()
                             if k.startswith("extra_")}
    results = pd.concat(frames, ignore_index=True)
    if return_predictions:
        return results, predictions, extras
    return results


def _store(path, stored, key, name):
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_suffix(".tmp.npz")
    np.savez_compressed(temporary, **stored)
    os.replace(temporary, path)
    # beside it, for people: the key and the name it was first computed under
    path.with_suffix(".json").write_text(json.dumps({"name": name, "key": key}, indent=1,
                                                    sort_keys=True))


def summarize(results, confidence=0.95):
    """Mean, standard deviation and confidence interval of accuracy per model and format.

    The interval is Student's t over the splits, ``mean ± t * std / sqrt(n)``, clipped to
    [0, 1] (an accuracy cannot leave it).
    (Monte-Carlo training sets overlap, so this interval is narrower than an
    honest one; see the statistics chapter.)

    Parameters
    ----------
    results : pandas.DataFrame
        As returned by :func:`evaluate`.
    confidence : float, default 0.95

    Returns
    -------
    pandas.DataFrame
        Indexed by (model, n_sensors), in the order first seen: ``mean``,
        ``std``, ``ci_low``, ``ci_high``, ``n_splits``, ``fit_seconds``
        (total over splits), ``predict_seconds`` (total).

    Examples
    --------
    >>> toy = pd.DataFrame({"model": "A", "n_sensors": 2, "split": [0, 1, 2, 3],
    ...                     "accuracy": [0.9, 1.0, 0.8, 0.9],
    ...                     "fit_seconds": 1.0, "predict_seconds": 0.5})
    >>> summarize(toy).round(4).iloc[0][["mean", "std", "ci_low", "ci_high"]].tolist()
    [0.9, 0.0816, 0.7701, 1.0]
    """
    from scipy import stats

    rows = []
    for (model, n), group in results.groupby(["model", "n_sensors"], sort=False):
        accuracy = group["accuracy"].to_numpy(dtype=float)
        count = len(accuracy)
        mean = accuracy.mean()
        std = accuracy.std(ddof=1) if count > 1 else 0.0
        half = stats.t.ppf(0.5 + confidence / 2, count - 1) * std / math.sqrt(count) if count > 1 else 0.0
        rows.append({"model": model, "n_sensors": n, "mean": mean, "std": std,
                     "ci_low": max(mean - half, 0.0), "ci_high": min(mean + half, 1.0),
                     "n_splits": count,
                     "fit_seconds": group["fit_seconds"].sum(),
                     "predict_seconds": group["predict_seconds"].sum()})
    return pd.DataFrame(rows).set_index(["model", "n_sensors"])


def pooled_confusion_matrix(predictions, n_sensors, *, n_iterations=None,
                            test_size=DEFAULT_TEST_SIZE, random_state=0, data_home=None):
    """Confusion matrix summed over every split's test set.

    Parameters
    ----------
    predictions : ndarray of shape (n_iterations, test_size)
        Class codes, one row per split, as :func:`evaluate` returns them.
    n_sensors : int
    n_iterations, test_size, random_state :
        The split settings the predictions were made with.

    Returns
    -------
    pandas.DataFrame
        Rows the true action, columns the predicted one, in
        :data:`wallfollow.datasets.CLASSES` order.

    Examples
    --------
    >>> _, predicted, _ = evaluate("DT", 2, n_iterations=2, cache=False, progress=False,
    ...                            return_predictions=True)
    >>> int(pooled_confusion_matrix(predicted["DT", 2], 2).to_numpy().trace())
    1092
    """
    from sklearn.metrics import confusion_matrix

    _, y = datasets.load(n_sensors, data_home=data_home)
    codes = y.cat.codes.to_numpy()
    n_iterations = len(predictions) if n_iterations is None else n_iterations
    splits = monte_carlo_splits(len(y), n_iterations, test_size, random_state)
    truth = np.concatenate([codes[test] for _, test in splits])
    matrix = confusion_matrix(truth, np.asarray(predictions).ravel(),
                              labels=range(len(datasets.CLASSES)))
    labels = pd.Index(datasets.CLASSES)
    return pd.DataFrame(matrix, index=labels.rename("true"), columns=labels.rename("predicted"))
