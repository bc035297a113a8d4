"""The recording as a time series: where the robot's rounds of the room begin.

The 5456 samples are one continuous recording at 9 Hz of a robot going round
the same room again and again, so the readings repeat, roughly, once per lap.
:func:`lap_matches` finds, for every moment, the moment one lap later whose
readings (a window of a few seconds of all 24 sensors) look most alike;
:func:`find_rounds` chains those matches from one starting point into round
boundaries. Nothing assumes how many rounds there are or that they are of
equal length.

Examples
--------
>>> from wallfollow import datasets
>>> raw, _ = datasets.load(24)
>>> boundaries = find_rounds(raw)
>>> len(boundaries) + 1  # rounds
6
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["find_rounds", "lap_matches"]


def _windows(readings, window, step):
    n = len(readings)
    return np.stack([readings[i:n - window + i] for i in range(0, window, step)],
                    axis=1).reshape(n - window, -1)


def lap_matches(raw, min_lap=600, max_lap=1300, window=90, step=6):
    """For every sample, the most similar sample between ``min_lap`` and ``max_lap`` later.

    Similarity is the root-mean-square difference (in metres) of the two
    windows of ``window`` samples that start there (every ``step``-th sample
    of the 24 readings).

    Parameters
    ----------
    raw : DataFrame or ndarray of shape (n_samples, 24)
    min_lap, max_lap : int, default 600 and 1300
        The lap lengths considered, in samples (67 s to 144 s at 9 Hz).
    window, step : int, default 90 and 6
        A 10-second window, sampled every 2/3 s.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``sample``: ``lap`` (samples to the best match, the local
        lap length) and ``distance`` (its RMS difference, metres). Samples
        with no candidate ``min_lap`` later are left out.

    Examples
    --------
    >>> from wallfollow import datasets
    >>> matches = lap_matches(datasets.load(24)[0])
    >>> bool(850 < matches.lap.median() < 950)
    True
    """
    readings = np.asarray(raw, dtype=float)
    if not 0 < min_lap < max_lap:
        raise ValueError(f"min_lap={min_lap!r}, max_lap={max_lap!r}: need 0 < min_lap < max_lap")
    embedded = _windows(readings, window, step)
    count = len(embedded)
    laps, distances = [], []
    for t in range(count - min_lap):
        candidates = embedded[t + min_lap:min(count, t + max_lap)]
        difference = np.sqrt(((candidates - embedded[t]) ** 2).mean(axis=1))
        best = int(difference.argmin())
        laps.append(min_lap + best)
        distances.append(difference[best])
    return pd.DataFrame({"lap": laps, "distance": distances},
                        index=pd.RangeIndex(count - min_lap, name="sample"))


def _chain(laps, start):
    points = [start]
    while points[-1] in laps.index:
        points.append(points[-1] + int(laps[points[-1]]))
    return points


def find_rounds(raw, anchor_search=300, window=90, step=6, return_matches=False):
    """First sample of each round after the first.

    Two passes. First the typical lap length ``L`` is estimated, as the
    median of :func:`lap_matches` over laps of 600 to 1300 samples; then the
    matches are searched again between ``0.75 L`` and ``1.25 L``, so that a
    place that merely resembles another cannot make a lap of the wrong
    length. From the sample (among the first ``anchor_search``) whose chain of
    matches is most alike on average, follow the chain: each link lands on the
    same place in the room one lap later. The recording is cut there; the
    first round runs from sample 0 and the last to the end.

    Parameters
    ----------
    raw : DataFrame or ndarray of shape (n_samples, 24)
    anchor_search : int, default 300
    window, step : int, default 90 and 6
        Passed to :func:`lap_matches`.
    return_matches : bool, default False
        Also return the second pass's matches and the chain's starting sample.

    Returns
    -------
    boundaries : list of int
        Increasing sample numbers, for :class:`wallfollow.evaluation.LeaveOneRoundOut`.
    matches : pandas.DataFrame
        Only with ``return_matches``.
    anchor : int
        Only with ``return_matches``.

    Examples
    --------
    >>> from wallfollow import datasets
    >>> find_rounds(datasets.load(24)[0])
    [1053, 1958, 2944, 3781, 4698]
    """
    typical = float(lap_matches(raw, window=window, step=step)["lap"].median())
    matches = lap_matches(raw, int(0.75 * typical), int(1.25 * typical), window, step)
    laps, distances = matches["lap"], matches["distance"]
    best, best_score = None, np.inf
    for start in range(min(anchor_search, len(laps))):
        points = _chain(laps, start)
        score = distances[points[:-1]].mean()
        if score < best_score:
            best, best_score = points, score
    boundaries = [int(p) for p in best[1:]]
    if return_matches:
        return boundaries, matches, best[0]
    return boundaries
