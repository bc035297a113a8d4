"""The paper's reported numbers (Tables I and II), for comparison.

Hammad, El-Sankary and Gu, "A Comparative Study on Machine Learning
Algorithms for the Control of a Wall Following Robot", ROBIO 2019.

Examples
--------
>>> table1().loc[("GBC", 24), "paper_accuracy"]
np.float64(0.9982)
"""

from __future__ import annotations

from importlib import resources

import pandas as pd

from wallfollow.models import PAPER_NAMES

__all__ = ["CITATION", "compare_with_paper", "scoreboard", "table1", "table2", "uci_statistics"]

CITATION = ('I. Hammad, K. El-Sankary and J. Gu, "A Comparative Study on Machine Learning '
            'Algorithms for the Control of a Wall Following Robot", IEEE ROBIO 2019, '
            'pp. 2995-3000.')

_SHORT = {paper: short for short, paper in PAPER_NAMES.items()}
_SHORT["Gaussian Naive Bayes (GNB)"] = "GNB"


def _read(name):
    with resources.files("wallfollow").joinpath("paper_data", name).open() as handle:
        return pd.read_csv(handle)


def table1():
    """Table I in long form: one row per (model, n_sensors).

    Returns
    -------
    pandas.DataFrame
        Index (model short name, n_sensors); columns ``family``
        (``machine_learning`` or ``deep_learning``), ``paper_name``,
        ``paper_accuracy`` (a fraction).

    Examples
    --------
    >>> table1().loc[("GBC", 24), "paper_accuracy"]
    np.float64(0.9982)
    """
    wide = _read("table1.csv")
    rows = []
    for record in wide.itertuples(index=False):
        for n in (24, 4, 2):
            rows.append({"model": _SHORT[record.model], "n_sensors": n,
                         "family": record.family, "paper_name": record.model,
                         "paper_accuracy": round(getattr(record, f"acc_{n}") / 100, 6)})
    return pd.DataFrame(rows).set_index(["model", "n_sensors"])


def table2():
    """Table II as published: ``n_sensors``, ``reference``, ``model``,
    ``accuracy`` (text, as printed: one entry reads ``<80``) and
    ``train_test_split`` (whether that work scored on a held-out test set).

    Examples
    --------
    >>> table2().groupby("n_sensors").size().to_dict()
    {2: 5, 4: 4, 24: 5}
    """
    table = _read("table2.csv")
    table["accuracy"] = table["accuracy"].astype(str)
    table["train_test_split"] = table["train_test_split"].eq("yes")
    return table


def compare_with_paper(results, confidence=0.95):
    """Our Monte-Carlo summary beside the paper's Table I.

    Parameters
    ----------
    results : pandas.DataFrame
        Per-split results from :func:`wallfollow.evaluation.evaluate`.
    confidence : float, default 0.95

    Returns
    -------
    pandas.DataFrame
        Index (model, n_sensors); our ``mean``, ``std``, ``ci_low``,
        ``ci_high`` (fractions), the ``paper``'s value, ``difference``
        (ours minus the paper's) and ``paper_outside_ci`` (True where the
        paper's value lies outside our interval).

    Examples
    --------
    >>> from wallfollow.evaluation import evaluate
    >>> results = evaluate("DT", 2, n_iterations=3, cache=False, progress=False)
    >>> compare_with_paper(results)[["mean", "paper", "difference"]].round(4).values.tolist()
    [[1.0, 1.0, 0.0]]
    """
    from wallfollow.evaluation import summarize

    summary = summarize(results, confidence)
    paper = table1()["paper_accuracy"]
    table = summary[["mean", "std", "ci_low", "ci_high"]].copy()
    table["paper"] = [paper.get(index, float("nan")) for index in table.index]
    table["difference"] = table["mean"] - table["paper"]
    table["paper_outside_ci"] = ~((table["paper"] >= table["ci_low"] - 1e-12)
                                  & (table["paper"] <= table["ci_high"] + 1e-12))
    return table


def uci_statistics():
    """The per-column summary statistics published in UCI's description of the data.

    Returns
    -------
    pandas.DataFrame
        Index the column name (``US1`` .. ``US24``, ``SD_front`` .. ``SD_back``);
        columns ``min``, ``max``, ``mean``, ``std``.

    Examples
    --------
    >>> uci_statistics().loc["US1", ["min", "max"]].tolist()
    [0.4, 5.0]
    """
    return _read("uci_statistics.csv").set_index("column")[["min", "max", "mean", "std"]]


#: How near our mean must be to a published accuracy to count as "close" when the
#: published value lies outside our interval: half a percentage point.
CLOSE = 0.005


def _number_claim(claim, comparison, cell):
    row = comparison.loc[cell]
    if not row["paper_outside_ci"]:
        verdict = "yes"
    elif abs(row["difference"]) <= CLOSE:
        verdict = "close"
    else:
        verdict = "no"
    return {"claim": claim, "paper": f"{100 * row['paper']:.2f} %",
            "ours": f"{100 * row['mean']:.2f} %",
            "95 % CI": f"[{100 * row['ci_low']:.2f}, {100 * row['ci_high']:.2f}]",
            "reproduced": verdict}


def scoreboard(results, confidence=0.95):
    """Each of the paper's claims, our number, and whether it reproduced.

    A published accuracy is reproduced ("yes") when it lies inside our confidence
    interval, "close" when our mean is within half a point of it, else "no". A claim
    about an order of models is reproduced when our means have the same order.

    Parameters
    ----------
    results : pandas.DataFrame
        Monte-Carlo results of all twelve models on the three formats, from
        :func:`wallfollow.evaluation.evaluate`.
    confidence : float, default 0.95

    Returns
    -------
    pandas.DataFrame
        One row per claim: ``claim``, ``paper``, ``ours``, ``95 % CI``, ``reproduced``.

    Examples
    --------
    >>> from wallfollow.evaluation import evaluate
    >>> results = evaluate("DT", (4, 2), n_iterations=2, cache=False, progress=False)
    >>> scoreboard(results)["reproduced"].tolist()
    ['yes', 'yes', '2 of 2']
    """
    from wallfollow.models import CLASSICAL_MODELS, DEEP_MODELS

    comparison = compare_with_paper(results, confidence)
    present = set(comparison.index)
    rows = []
    for n in (4, 2):
        if ("DT", n) in present:
            row = comparison.loc[("DT", n)]
            rows.append({"claim": f"The decision tree is perfect on {n} sensors",
                         "paper": "100 %", "ours": f"{100 * row['mean']:.2f} %",
                         "95 % CI": f"[{100 * row['ci_low']:.2f}, {100 * row['ci_high']:.2f}]",
                         "reproduced": "yes" if row["mean"] == 1.0 else "no"})
    if ("GBC", 24) in present:
        rows.append(_number_claim("Gradient boosting reaches 99.82 % on 24 sensors", comparison,
                                  ("GBC", 24)))
    on_24 = comparison.xs(24, level="n_sensors")["mean"] if 24 in comparison.index.levels[1] else None
    if on_24 is not None and set(CLASSICAL_MODELS + DEEP_MODELS) <= set(on_24.index):
        best = on_24.idxmax()
        rows.append({"claim": "Gradient boosting is the best model on 24 sensors", "paper": "GBC",
                     "ours": f"{best} ({100 * on_24[best]:.2f} %)", "95 % CI": "",
                     "reproduced": "yes" if best == "GBC" else "no"})
        rows.append(_number_claim("The weight-sharing DFNN reaches 98.1 % on 24 sensors",
                                  comparison, ("DFNN-WS", 24)))
        best_deep = on_24[list(DEEP_MODELS)].idxmax()
        rows.append({"claim": "The weight-sharing DFNN is the best deep network on 24 sensors",
                     "paper": "DFNN-WS", "ours": f"{best_deep} ({100 * on_24[best_deep]:.2f} %)",
                     "95 % CI": "", "reproduced": "yes" if best_deep == "DFNN-WS" else "no"})
        gaps = []
        for n in (24, 4, 2):
            means = comparison.xs(n, level="n_sensors")["mean"]
            gaps.append(means[list(CLASSICAL_MODELS)].max() - means[list(DEEP_MODELS)].max())
        rows.append({"claim": "The classical models beat the deep networks (best against best, "
                              "each format)", "paper": "yes",
                     "ours": ", ".join(f"{100 * g:+.2f}" for g in gaps) + " points (24, 4, 2)",
                     "95 % CI": "", "reproduced": "yes" if min(gaps) > 0 else "no"})
    inside = int((~comparison["paper_outside_ci"]).sum())
    close = int((comparison["paper_outside_ci"] & (comparison["difference"].abs() <= CLOSE)).sum())
    rows.append({"claim": "Every Table I cell", "paper": f"{len(comparison)} cells",
                 "ours": f"{inside} inside our interval, {close} more within half a point",
                 "95 % CI": "", "reproduced": f"{inside + close} of {len(comparison)}"})
    return pd.DataFrame(rows).set_index("claim")
