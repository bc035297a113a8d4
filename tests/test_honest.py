"""Blocked splitters, the rounds finder, and the corrected resampled t-test."""
import math

import numpy as np
import pandas as pd
import pytest
from scipy import stats
from sklearn.model_selection import cross_val_score
from sklearn.tree import DecisionTreeClassifier

from wallfollow import datasets
from wallfollow.evaluation import BlockedKFold, LeaveOneRoundOut, evaluate
from wallfollow.statistics import compare_models, corrected_resampled_ttest
from wallfollow.timeseries import find_rounds, lap_matches


# --- blocked splitters ---------------------------------------------------------------------

@pytest.mark.parametrize("n_samples, n_splits", [(5456, 11), (5456, 10), (17, 4)])
def test_blocked_folds_are_contiguous_disjoint_and_cover_everything(n_samples, n_splits):
    splits = list(BlockedKFold(n_splits).split(np.zeros(n_samples)))
    assert len(splits) == n_splits
    tests = [test for _, test in splits]
    assert np.array_equal(np.concatenate(tests), np.arange(n_samples))  # in order, each once
    for train, test in splits:
        assert np.all(np.diff(test) == 1)  # one contiguous block
        assert np.intersect1d(train, test).size == 0
        assert np.array_equal(np.union1d(train, test), np.arange(n_samples))
    sizes = [len(t) for t in tests]
    assert max(sizes) - min(sizes) <= 1


def test_eleven_blocks_of_the_data_are_the_papers_ten_to_one_ratio():
    splits = list(BlockedKFold(11).split(np.zeros(5456)))
    assert {(len(train), len(test)) for train, test in splits} == {(4960, 496)}


def test_gap_removes_exactly_the_neighbours_of_the_test_block():
    train, test = list(BlockedKFold(4, gap=3).split(np.zeros(40)))[1]
    assert test.tolist() == list(range(10, 20))
    assert set(range(7, 23)).isdisjoint(train)
    assert set(train) == set(range(0, 7)) | set(range(23, 40))


def test_leave_one_round_out_tests_each_round_once():
    splitter = LeaveOneRoundOut(boundaries=[3, 7])
    splits = list(splitter.split(np.zeros(10)))
    assert [t.tolist() for _, t in splits] == [[0, 1, 2], [3, 4, 5, 6], [7, 8, 9]]
    assert splitter.get_n_splits() == 3
    assert [tr.tolist() for tr, _ in splits][1] == [0, 1, 2, 7, 8, 9]


@pytest.mark.parametrize("boundaries", [[5, 3], [0, 4], [4, 10], [4, 4]])
def test_bad_round_boundaries_are_refused_with_the_values(boundaries):
    with pytest.raises(ValueError, match=r"boundaries=.*increase strictly"):
        list(LeaveOneRoundOut(boundaries).split(np.zeros(10)))


@pytest.mark.parametrize("splitter, message", [(BlockedKFold(1), "n_splits=1"),
                                               (BlockedKFold(3, gap=-1), "gap=-1")])
def test_bad_splitter_settings_are_refused(splitter, message):
    with pytest.raises(ValueError, match=message):
        list(splitter.split(np.zeros(10)))


def test_blocked_splitters_work_as_scikit_learn_cross_validators():
    X, y = datasets.load(2)
    scores = cross_val_score(DecisionTreeClassifier(random_state=0), X, y, cv=BlockedKFold(4))
    assert len(scores) == 4 and scores.min() > 0.95


def test_evaluate_with_a_blocked_splitter_is_cached_apart_from_monte_carlo(tmp_path):
    monte_carlo = evaluate("GNB", 2, n_iterations=3, cache_dir=tmp_path)
    blocked = evaluate("GNB", 2, cv=BlockedKFold(3), cache_dir=tmp_path)
    rounds = evaluate("GNB", 2, cv=LeaveOneRoundOut([1000, 3000]), cache_dir=tmp_path,
                      return_predictions=True)
    assert len(list(tmp_path.glob("*.npz"))) == 3
    assert blocked.test_size.tolist() == [1819, 1819, 1818]
    assert rounds[0].test_size.tolist() == [1000, 2000, 2456]
    assert [len(p) for p in rounds[1]["GNB", 2]] == [1000, 2000, 2456]  # ragged, one per round
    again = evaluate("GNB", 2, cv=LeaveOneRoundOut([1000, 3000]), cache_dir=tmp_path)
    assert again.accuracy.tolist() == rounds[0].accuracy.tolist()
    assert not np.allclose(monte_carlo.accuracy.mean(), blocked.accuracy.mean())


def test_networks_train_vectorised_on_unequal_blocks():
    from wallfollow.models import make_model

    network = make_model("FNN").set_params(epochs=2)
    results, predictions, extras = evaluate(
        {"FNN": network}, 2, cv=BlockedKFold(3, gap=20), cache=False, return_predictions=True)
    assert results.test_size.tolist() == [1819, 1819, 1818]
    assert extras["FNN", 2]["history"].shape == (3, 2, 4)
    single = network.fit(*_block_data(0, gap=20)).predict(_block_data(0, gap=20, test=True))
    # The evaluator trains in a single-threaded worker and this fit runs in-process, so float
    # rounding may flip a rare prediction; a split put back in the wrong place would not agree.
    assert np.mean(np.asarray(single) == predictions["FNN", 2][0]) > 0.99


def _block_data(fold, gap, test=False):
    X, y = datasets.load(2)
    train, tested = list(BlockedKFold(3, gap=gap).split(X))[fold]
    if test:
        return X.to_numpy()[tested]
    return X.to_numpy()[train], y.cat.codes.to_numpy()[train]


# --- rounds --------------------------------------------------------------------------------

def test_rounds_are_found_from_the_repeating_readings():
    raw, _ = datasets.load(24)
    boundaries, matches, anchor = find_rounds(raw, return_matches=True)
    lengths = np.diff([0] + boundaries + [len(raw)])
    assert len(boundaries) + 1 == 6  # not the four of the description: see the chapter
    assert 0 <= anchor < 300
    # each link of the chain lands one matched lap later
    chain = [anchor] + boundaries
    assert all(b - a == matches.lap[a] for a, b in zip(chain, chain[1:]))
    assert lengths[1:-1].min() > 700 and lengths.max() < 1200


def test_lap_matches_find_a_planted_repetition():
    rng = np.random.default_rng(0)
    lap = rng.uniform(0.5, 5.0, size=(150, 24))
    readings = np.vstack([lap, lap, lap]) + rng.normal(0, 0.01, size=(450, 24))
    matches = lap_matches(readings, min_lap=100, max_lap=200, window=20, step=2)
    # every sample whose repetition is still in the recording finds it; later ones cannot
    reachable = len(readings) - 20 - 150
    assert (matches.lap[:reachable] == 150).all()
    assert matches.distance[:reachable].max() < 0.03


# --- corrected resampled t-test ------------------------------------------------------------

def test_corrected_test_on_a_worked_example():
    d = [0.01, 0.02, 0.03, 0.00, 0.04]
    # by hand: mean 0.02, variance 2.5e-4, factor 1/5 + 1/9
    expected_t = 0.02 / math.sqrt((1 / 5 + 1 / 9) * 2.5e-4)
    result = corrected_resampled_ttest(d, n_train=9, n_test=1)
    assert result.statistic == pytest.approx(expected_t) == pytest.approx(2.267787, abs=1e-6)
    assert result.pvalue == pytest.approx(2 * stats.t.sf(expected_t, 4))
    assert result.df == 4 and result.effect_size == pytest.approx(0.02 / math.sqrt(2.5e-4))
    naive = corrected_resampled_ttest(d, 9, 1, corrected=False)
    assert naive.pvalue == pytest.approx(stats.ttest_1samp(d, 0).pvalue)
    assert naive.pvalue < result.pvalue


def test_corrected_test_handles_constant_differences():
    assert corrected_resampled_ttest([0.0, 0.0, 0.0], 9, 1).pvalue == 1.0
    tied = corrected_resampled_ttest([0.01, 0.01], 9, 1)
    assert tied.pvalue == 0.0 and tied.statistic == math.inf
    with pytest.raises(ValueError, match="at least 2"):
        corrected_resampled_ttest([0.1], 9, 1)


def test_compare_models_refuses_unshared_splits():
    rows = pd.DataFrame({"model": ["A", "A", "B"], "n_sensors": 2, "split": [0, 1, 0],
                         "accuracy": [0.9, 0.8, 0.7], "test_size": 1})
    with pytest.raises(ValueError, match="same splits"):
        compare_models(rows, [(("A", 2), ("B", 2))], n_samples=10)
