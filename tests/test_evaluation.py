import numpy as np
import pandas as pd
import pytest
from sklearn.model_selection import cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC
from sklearn.tree import DecisionTreeClassifier

from wallfollow import datasets, evaluation
from wallfollow.evaluation import MonteCarloSplit, evaluate, monte_carlo_splits, summarize
from wallfollow.models import CLASSICAL_MODELS, make_model


# --- splits --------------------------------------------------------------------------------

def test_splits_have_the_papers_sizes_and_are_disjoint():
    splits = monte_carlo_splits(5456, n_iterations=50, random_state=0)
    assert len(splits) == 50
    for train, test in splits:
        assert (len(train), len(test)) == (4910, 546)
        assert np.intersect1d(train, test).size == 0
        assert np.array_equal(np.union1d(train, test), np.arange(5456))


def test_splits_are_deterministic_and_differ_between_iterations_and_seeds():
    first = monte_carlo_splits(5456, 5, random_state=7)
    again = monte_carlo_splits(5456, 5, random_state=7)
    other = monte_carlo_splits(5456, 5, random_state=8)
    for (a_train, a_test), (b_train, b_test) in zip(first, again):
        assert np.array_equal(a_train, b_train) and np.array_equal(a_test, b_test)
    assert not np.array_equal(first[0][1], first[1][1])
    assert not np.array_equal(first[0][1], other[0][1])


def test_split_i_does_not_depend_on_the_number_of_iterations():
    short = monte_carlo_splits(5456, 3, random_state=0)
    long = monte_carlo_splits(5456, 20, random_state=0)
    for (a, b), (c, d) in zip(short, long):
        assert np.array_equal(a, c) and np.array_equal(b, d)


def test_fractional_test_size_rounds_up_like_shufflesplit():
    (train, test), = monte_carlo_splits(5456, 1, test_size=0.1)
    assert len(test) == 546


@pytest.mark.parametrize("kwargs, message", [
    (dict(n_iterations=0), "n_iterations=0"),
    (dict(test_size=0), "test_size=0"),
    (dict(test_size=5456), "test_size=5456"),
    (dict(test_size=1.5), "test_size=1.5"),
])
def test_bad_split_settings(kwargs, message):
    with pytest.raises(ValueError, match=message):
        monte_carlo_splits(5456, **{"n_iterations": 2, **kwargs})


def test_cross_validator_works_with_scikit_learn():
    X, y = datasets.load(2)
    cv = MonteCarloSplit(n_splits=4, random_state=3)
    assert cv.get_n_splits() == 4
    scores = cross_val_score(DecisionTreeClassifier(random_state=0), X, y, cv=cv)
    assert scores.shape == (4,) and (scores == 1.0).all()
    ours = [test for _, test in cv.split(X)]
    assert all(np.array_equal(a, b[1]) for a, b in zip(ours, monte_carlo_splits(5456, 4, random_state=3)))


# --- summary on a hand-made example --------------------------------------------------------

def test_summary_statistics_by_hand():
    toy = pd.DataFrame({
        "model": ["A"] * 4 + ["B"] * 2, "n_sensors": [2] * 4 + [4] * 2, "split": [0, 1, 2, 3, 0, 1],
        "accuracy": [0.6, 0.7, 0.5, 0.6, 0.5, 0.7],
        "fit_seconds": [1, 1, 1, 1, 2, 2], "predict_seconds": [0.5] * 6})
    summary = summarize(toy)
    a = summary.loc[("A", 2)]
    assert a["mean"] == pytest.approx(0.6)
    assert a["std"] == pytest.approx(np.sqrt(0.02 / 3))
    # t(0.975, 3) = 3.182446
    half = 3.182446305 * np.sqrt(0.02 / 3) / 2
    assert (a["ci_low"], a["ci_high"]) == pytest.approx((0.6 - half, 0.6 + half))
    assert a["n_splits"] == 4 and a["fit_seconds"] == 4 and a["predict_seconds"] == 2
    b = summary.loc[("B", 4)]
    # t(0.975, 1) = 12.7062: the interval 0.6 ± 1.27 is clipped to what an accuracy can be
    assert (b["ci_low"], b["ci_high"]) == (0.0, 1.0)


# --- evaluation on the real data -----------------------------------------------------------

def test_registry_holds_the_seven_classical_models():
    for name in CLASSICAL_MODELS:
        estimator = make_model(name, random_state=5)
        if "random_state" in estimator.get_params():
            assert estimator.get_params()["random_state"] == 5
    with pytest.raises(ValueError, match="unknown model 'XGB'; allowed models: DT, GBC"):
        make_model("XGB")


def test_evaluation_is_deterministic_whatever_n_jobs(tmp_path):
    kwargs = dict(n_sensors=[24, 2], n_iterations=4, random_state=1, cache=False)
    serial = evaluate(["DT", "GNB"], n_jobs=1, **kwargs)
    parallel = evaluate(["DT", "GNB"], n_jobs=2, **kwargs)
    assert list(serial.columns) == ["model", "n_sensors", "split", "accuracy", "test_size",
                                    "fit_seconds", "predict_seconds"]
    assert serial.test_size.eq(546).all()
    assert len(serial) == 2 * 2 * 4
    pd.testing.assert_series_equal(serial["accuracy"], parallel["accuracy"])
    assert serial.loc[serial.model.eq("DT") & serial.n_sensors.eq(2), "accuracy"].eq(1.0).all()
    gnb24 = serial.loc[serial.model.eq("GNB") & serial.n_sensors.eq(24), "accuracy"]
    assert gnb24.between(0.45, 0.6).all()


def test_models_are_scored_on_the_same_splits():
    results, predictions, _ = evaluate(["DT", "LDA"], 4, n_iterations=3, cache=False,
                                       return_predictions=True)
    _, y = datasets.load(4)
    truth = np.stack([y.cat.codes.to_numpy()[test] for _, test in monte_carlo_splits(5456, 3)])
    for name in ("DT", "LDA"):
        expected = (predictions[name, 4] == truth).mean(axis=1)
        assert np.allclose(results.loc[results.model.eq(name), "accuracy"], expected)


def test_preprocessing_is_fitted_inside_each_training_split(monkeypatch):
    fitted_on = []
    original = StandardScaler.fit

    def spy(self, X, y=None, **kw):
        fitted_on.append(len(X))
        return original(self, X, y, **kw)

    monkeypatch.setattr(StandardScaler, "fit", spy)
    pipeline = make_pipeline(StandardScaler(), SVC())
    evaluate({"scaled-SVM": pipeline}, 2, n_iterations=2, cache=False)
    assert fitted_on == [4910, 4910]


def test_cache_hits_on_rerun_and_misses_when_a_parameter_changes(tmp_path, monkeypatch):
    calls = []
    original = evaluation._fit_predict

    def counting(*args):
        calls.append(1)
        return original(*args)

    monkeypatch.setattr(evaluation, "_fit_predict", counting)
    kwargs = dict(n_iterations=3, cache_dir=tmp_path, n_jobs=1)
    first = evaluate({"DT": DecisionTreeClassifier(random_state=0)}, 2, **kwargs)
    assert len(calls) == 3 and len(list(tmp_path.glob("*.npz"))) == 1
    second = evaluate({"DT": DecisionTreeClassifier(random_state=0)}, 2, **kwargs)
    assert len(calls) == 3  # read from the cache
    pd.testing.assert_frame_equal(first, second)
    evaluate({"DT": DecisionTreeClassifier(random_state=0, max_depth=2)}, 2, **kwargs)
    assert len(calls) == 6  # a changed parameter is a new key
    evaluate({"DT": DecisionTreeClassifier(random_state=0)}, 2, n_iterations=3, cache_dir=tmp_path,
             random_state=1)
    assert len(calls) == 9  # so is a changed seed
    evaluate({"DT": DecisionTreeClassifier(random_state=0)}, 2, refresh=True, **kwargs)
    assert len(calls) == 12  # --no-cache recomputes
    assert len(list(tmp_path.glob("*.npz"))) == 3


def test_cache_key_covers_data_and_versions():
    estimator = DecisionTreeClassifier()
    key, digest = evaluation._cache_key(estimator, 2, "abc", 50, 546, 0)
    _, other_data = evaluation._cache_key(estimator, 2, "abd", 50, 546, 0)
    _, other_format = evaluation._cache_key(estimator, 4, "abc", 50, 546, 0)
    assert key["versions"]["scikit-learn"] and len({digest, other_data, other_format}) == 3


def test_one_estimator_under_two_names_is_computed_once(tmp_path, monkeypatch):
    calls = []
    original = evaluation._fit_predict
    monkeypatch.setattr(evaluation, "_fit_predict", lambda *a: calls.append(1) or original(*a))
    evaluate({"DT": DecisionTreeClassifier(random_state=0)}, 2, n_iterations=2, cache_dir=tmp_path)
    again = evaluate({"tree, again": DecisionTreeClassifier(random_state=0)}, 2, n_iterations=2,
                     cache_dir=tmp_path)
    assert len(calls) == 2 and again["model"].eq("tree, again").all()


def test_a_change_to_the_packages_own_model_code_is_a_new_key(monkeypatch, tmp_path):
    from wallfollow import deep

    net = deep.DeepClassifier("FNN", epochs=1)
    key, digest = evaluation._cache_key(net, 2, "abc", 2, 546, 0)
    assert key["versions"]["source_sha256"] and key["versions"]["jax"]
    source = open(deep.__file__).read()
    changed = tmp_path / "deep.py"
    changed.write_text(source.replace('"""The paper', '"""Edited documentation: the paper', 1)
                       + "\n# a comment\n")
    monkeypatch.setattr(deep, "__file__", str(changed))
    assert evaluation._cache_key(net, 2, "abc", 2, 546, 0)[1] == digest  # docs only
    changed.write_text(source.replace("_BN_MOMENTUM = 0.99", "_BN_MOMENTUM = 0.9"))
    assert evaluation._cache_key(net, 2, "abc", 2, 546, 0)[1] != digest  # code


def test_pooled_confusion_matrix_counts_every_test_sample():
    _, predictions, _ = evaluate("GNB", 2, n_iterations=3, cache=False, return_predictions=True)
    matrix = evaluation.pooled_confusion_matrix(predictions["GNB", 2], 2)
    assert matrix.to_numpy().sum() == 3 * 546
    assert list(matrix.index) == list(datasets.CLASSES)
