"""Are the differences between models real? Paired tests on shared splits.

Every model is scored on the same splits, so two models can be compared split
by split. The splits' training sets overlap (Monte-Carlo or K-fold), which
makes the per-split differences correlated and the ordinary paired t-test
far too confident. Nadeau and Bengio (2003) correct the variance for that
overlap with the ratio of test to training samples:

.. math::

    t = \\frac{\\bar d}{\\sqrt{\\left(\\frac{1}{J} + \\frac{n_\\text{test}}{n_\\text{train}}\\right) s_d^2}},
    \\qquad J - 1 \\text{ degrees of freedom}.

C. Nadeau and Y. Bengio, "Inference for the generalization error", Machine
Learning 52, 239-281 (2003).

Examples
--------
>>> result = corrected_resampled_ttest([0.01, 0.02, 0.03, 0.00, 0.04], n_train=9, n_test=1)
>>> round(result.statistic, 4), round(result.pvalue, 4)
(2.2678, 0.0859)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

__all__ = ["TTestResult", "compare_models", "corrected_resampled_ttest"]


@dataclass(frozen=True)
class TTestResult:
    """A paired test's result: ``statistic`` (t), two-sided ``pvalue``, ``df``,
    ``mean`` and ``std`` of the differences, ``effect_size`` (mean over std,
    Cohen's d for paired samples).

    Examples
    --------
    >>> corrected_resampled_ttest([0.01, 0.03], 9, 1).df
    1
    """

    statistic: float
    pvalue: float
    df: int
    mean: float
    std: float
    effect_size: float


def corrected_resampled_ttest(differences, n_train, n_test, corrected=True):
    """Nadeau and Bengio's corrected resampled t-test of paired differences.

    Parameters
    ----------
    differences : array-like of shape (n_splits,)
        Score of model A minus score of model B, one per shared split.
    n_train, n_test : int
        Training and test samples per split (their means, if they vary).
    corrected : bool, default True
        False gives the ordinary paired t-test, for comparison.

    Returns
    -------
    TTestResult
        When every difference is equal the variance is zero: t is 0 with p = 1
        if they are all zero, else infinite with p = 0.

    Examples
    --------
    >>> plain = corrected_resampled_ttest([0.01, 0.02, 0.03, 0.00, 0.04], 9, 1, corrected=False)
    >>> round(plain.statistic, 4)
    2.8284
    """
    from scipy import stats

    d = np.asarray(differences, dtype=float)
    if d.ndim != 1 or len(d) < 2:
        raise ValueError(f"differences of shape {d.shape}: need a 1-D array of at least 2 splits")
    if not (n_train > 0 and n_test > 0):
        raise ValueError(f"n_train={n_train!r}, n_test={n_test!r}: both must be positive")
    count, mean, std = len(d), float(d.mean()), float(d.std(ddof=1))
    df = count - 1
    if std == 0.0:
        statistic = 0.0 if mean == 0.0 else math.copysign(math.inf, mean)
        return TTestResult(statistic, 1.0 if mean == 0.0 else 0.0, df, mean, 0.0,
                           0.0 if mean == 0.0 else statistic)
    factor = 1.0 / count + (n_test / n_train if corrected else 0.0)
    statistic = mean / math.sqrt(factor * std ** 2)
    pvalue = float(2.0 * stats.t.sf(abs(statistic), df))
    return TTestResult(statistic, pvalue, df, mean, std, mean / std)


def compare_models(results, pairs, n_samples=5456):
    """Corrected paired tests for pairs of (model, n_sensors) on shared splits.

    Parameters
    ----------
    results : pandas.DataFrame
        From :func:`wallfollow.evaluation.evaluate` (columns ``model``,
        ``n_sensors``, ``split``, ``accuracy``, ``test_size``).
    pairs : list of ((model, n_sensors), (model, n_sensors))
        Each pair is tested as first minus second.
    n_samples : int, default 5456
        Samples in the data, for the training-set size (all samples not in the
        test set; splitters with a gap train on fewer, which this ignores, erring
        towards a wider interval).

    Returns
    -------
    pandas.DataFrame
        One row per pair: ``a``, ``b``, ``mean_difference`` (accuracy points),
        ``effect_size``, ``t``, ``p_corrected``, ``p_naive`` (the ordinary
        paired t-test), ``splits``.

    Examples
    --------
    >>> from wallfollow.evaluation import evaluate
    >>> results = evaluate(["DT", "GNB"], n_sensors=2, n_iterations=5, cache=False,
    ...                    progress=False)
    >>> table = compare_models(results, [(("DT", 2), ("GNB", 2))])
    >>> bool(table.p_corrected.iloc[0] > table.p_naive.iloc[0])
    True
    """
    indexed = results.set_index(["model", "n_sensors", "split"]).sort_index()
    rows = []
    for first, second in pairs:
        a = indexed.loc[first]
        b = indexed.loc[second]
        if not a.index.equals(b.index) or not (a.test_size == b.test_size).all():
            raise ValueError(f"{first} and {second} were not scored on the same splits")
        n_test = float(a.test_size.mean())
        d = (a.accuracy - b.accuracy).to_numpy()
        corrected = corrected_resampled_ttest(d, n_samples - n_test, n_test)
        naive = corrected_resampled_ttest(d, n_samples - n_test, n_test, corrected=False)
        rows.append({"a": f"{first[0]} ({first[1]})", "b": f"{second[0]} ({second[1]})",
                     "mean_difference": 100 * corrected.mean,
                     "effect_size": corrected.effect_size, "t": corrected.statistic,
                     "p_corrected": corrected.pvalue, "p_naive": naive.pvalue, "splits": len(d)})
    return pd.DataFrame(rows)
