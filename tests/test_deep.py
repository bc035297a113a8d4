import numpy as np
import pytest
from sklearn.base import clone
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer

from wallfollow import datasets, deep, evaluation
from wallfollow.deep import DeepClassifier, layer_sizes, weight_sharing
from wallfollow.evaluation import monte_carlo_splits
from wallfollow.models import DEEP_MODELS, make_model


@pytest.fixture(scope="module")
def small():
    """600 samples of each format, every action present."""
    out = {}
    for n in (24, 4, 2):
        X, y = datasets.load(n)
        rows = np.random.default_rng(0).choice(len(X), 600, replace=False)
        out[n] = (X.iloc[rows], y.iloc[rows])
    return out


@pytest.mark.parametrize("name", DEEP_MODELS)
@pytest.mark.parametrize("n", [24, 4, 2])
def test_every_network_has_the_right_shapes(name, n, small):
    X, y = small[n]
    net = make_model(name, random_state=0).set_params(epochs=1)
    net.fit(X, y)
    probabilities = net.predict_proba(X.iloc[:7])
    assert probabilities.shape == (7, 4)
    assert np.allclose(probabilities.sum(axis=1), 1, atol=1e-5)
    assert set(net.predict(X.iloc[:7])) <= set(datasets.CLASSES)
    assert net.history_.shape == (1, 4)
    sizes = layer_sizes(name, n)
    assert sizes[0] == ("input", (n,)) and sizes[-1] == ("softmax", (4,))


def test_layer_sizes_of_the_weight_sharing_network():
    assert [shape for _, shape in layer_sizes("DFNN-WS", 4)] == [
        (4,), (4, 4), (16,), (16,), (8,), (4,), (4,)]
    assert layer_sizes("GRU", 24, sequence="per-sensor")[1] == ("sequence", (24, 1))


def test_weight_sharing_layer_by_hand():
    import jax.numpy as jnp

    w = jnp.array([2.0, -1.0, 0.5])
    b = jnp.array([1.0, 0.0, -2.0])
    x = jnp.array([[1.0, 2.0, 3.0], [0.0, -1.0, 4.0]])
    out = np.asarray(weight_sharing(w, b, x))
    assert out.shape == (2, 3, 3)
    for s in range(2):
        for i in range(3):
            assert np.allclose(out[s, i], np.asarray(w[i] * x[s] + b[i]))
    assert out[0, 0].tolist() == [3.0, 5.0, 7.0]


def test_clone_and_get_params_round_trip():
    net = DeepClassifier("GRU", learning_rate=0.001, epochs=7, random_state=3)
    copy = clone(net)
    assert copy.get_params() == net.get_params()
    copy.set_params(architecture="LSTM", dropout=0.2)
    assert copy.architecture == "LSTM" and net.architecture == "GRU"
    assert make_model("DFNN-WS", random_state=4).random_state == 4


def test_bad_parameters_are_named(small):
    X, y = small[2]
    with pytest.raises(ValueError, match="architecture='CNN'"):
        DeepClassifier("CNN").fit(X, y)
    with pytest.raises(ValueError, match="sequence='columns'"):
        DeepClassifier("GRU", sequence="columns").fit(X, y)


def test_works_in_a_pipeline(small):
    X, y = small[4]
    pipeline = make_pipeline(FunctionTransformer(np.log1p), DeepClassifier("FNN", epochs=2))
    assert pipeline.fit(X, y).predict(X.iloc[:3]).shape == (3,)


@pytest.mark.parametrize("name", ["DFNN-WS", "LSTM"])
def test_vectorised_training_equals_single_fits(name):
    X, y = datasets.load(4)
    X, y = X.to_numpy(), y.cat.codes.to_numpy()
    splits = monte_carlo_splits(len(X), n_iterations=3, test_size=300, random_state=5)
    net = DeepClassifier(name, epochs=3, random_state=1)
    predictions, fit_seconds, _, extras = net.fit_predict_splits(X, y, splits)
    assert predictions.shape == (3, 300) and extras["history"].shape == (3, 3, 4)
    for index in (0, 2):
        train, test = splits[index]
        single = clone(net).fit(X[train], y[train], X_test=X[test], y_test=y[test])
        assert np.array_equal(single.predict(X[test]), predictions[index])
        assert np.allclose(single.history_, extras["history"][index], atol=1e-4)


def test_evaluator_gives_the_same_results_whatever_n_jobs():
    kwargs = dict(n_sensors=[4, 2], n_iterations=2, cache=False, random_state=0)
    models = {"FNN": DeepClassifier("FNN", epochs=2), "GRU": DeepClassifier("GRU", epochs=2)}
    serial = evaluation.evaluate(models, n_jobs=1, **kwargs)
    parallel = evaluation.evaluate(models, n_jobs=2, **kwargs)
    assert serial["accuracy"].tolist() == parallel["accuracy"].tolist()


def test_a_short_real_training_run_beats_the_majority_class():
    results, _, extras = evaluation.evaluate(
        {"FNN": DeepClassifier("FNN", epochs=15)}, n_sensors=2, n_iterations=2, cache=False,
        return_predictions=True)
    _, y = datasets.load(2)
    majority = y.value_counts(normalize=True).max()
    assert results["accuracy"].min() > majority + 0.3
    history = extras["FNN", 2]["history"]
    assert history[:, -1, 0].mean() < history[:, 0, 0].mean()  # the training loss fell


def test_fast_batch_norm_of_the_weight_sharing_layer_equals_the_direct_one():
    """The weight-sharing layer's batch statistics are computed from the input's; check them
    against batch normalisation applied to the layer's output directly."""
    import jax
    import jax.numpy as jnp

    params, state = deep._init(jax.random.PRNGKey(0), "DFNN-WS", 5, "single-step")
    params[0]["gamma"] = jax.random.uniform(jax.random.PRNGKey(1), (25,), minval=0.5, maxval=2)
    params[0]["beta"] = jax.random.normal(jax.random.PRNGKey(2), (25,))
    params[0]["b"] = jnp.arange(5.0)
    x = jax.random.normal(jax.random.PRNGKey(3), (32, 5)) * 2 + 1
    _, new_state = deep._apply(params, state, x, architecture="DFNN-WS", sequence="single-step",
                               dropout=0.0, batch_norm=True, train=True, keep=None)
    layer = params[0]
    h = weight_sharing(layer["w"], layer["b"], x).reshape(32, 25)
    expected_mean = 0.01 * h.mean(axis=0)  # running mean starts at 0, momentum 0.99
    expected_var = 0.99 + 0.01 * h.var(axis=0)
    assert np.allclose(new_state[0]["mean"], expected_mean, atol=1e-5)
    assert np.allclose(new_state[0]["var"], expected_var, atol=1e-5)
    # and the first layer's normalised output, through the next layer's input
    direct = jax.nn.relu((h - h.mean(0)) / jnp.sqrt(h.var(0) + 1e-3) * layer["gamma"] + layer["beta"])
    second = params[1]
    z = direct @ second["w"] + second["b"]
    assert np.allclose(new_state[1]["mean"], 0.01 * z.mean(axis=0), atol=1e-4)


def test_the_heaviest_network_trains_its_splits_as_two_programs():
    """DFNN-WS on 24 sensors is split in two programs so that both cores share it; the
    programs depend on the cell alone, and the predictions are those of one program."""
    X, y = datasets.load(24)
    X, y = X.to_numpy(), y.cat.codes.to_numpy()
    splits = monte_carlo_splits(len(X), n_iterations=5)
    heavy = {"n": 24, "estimator": make_model("DFNN-WS")}
    tasks = evaluation._vectorised_tasks(heavy, splits)
    assert [positions for positions, _ in tasks] == [[0, 1, 2], [3, 4]]
    light = evaluation._vectorised_tasks({"n": 2, "estimator": make_model("DFNN-WS")}, splits)
    assert [positions for positions, _ in light] == [[0, 1, 2, 3, 4]]
    assert tasks[0][1] > light[0][1]  # the cost estimate orders the work

    net = make_model("DFNN-WS").set_params(epochs=1)
    _, predictions, _ = evaluation.evaluate({"DFNN-WS": net}, 24, n_iterations=5, cache=False,
                                            n_jobs=2, return_predictions=True)
    together = net.fit_predict_splits(X, y, splits)[0]
    # worker processes and this one may round differently: allow a rare flipped prediction
    assert np.mean(predictions["DFNN-WS", 24] == together) > 0.99
