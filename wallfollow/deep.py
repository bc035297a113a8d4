"""The paper's five deep networks, in JAX and Optax, as scikit-learn classifiers.

``DFNN-WS``
    The paper's weight-sharing deep feed-forward network (its Fig. 5): an
    input layer of *n* neurons, neuron *i* applying one scalar weight
    :math:`w_i` and bias :math:`b_i` to the whole *n*-vector, so that the
    layer outputs the *n* x *n* matrix :math:`w_i x + b_i`; flattened into
    dense layers of 16, 8 and 4 units and a 4-way softmax.
``DFNN``
    The same three hidden layers without the weight-sharing layer.
``FNN``
    One hidden layer of 16 units.
``GRU``, ``LSTM``
    One recurrent layer of 16 units over the sample read as a sequence
    (by default a sequence of one step holding all *n* readings), then the softmax.

Every layer's output is batch-normalised and followed by 10 % dropout; the
inputs are standardised with statistics of the training data; training is
Adadelta on categorical cross-entropy, batch size 32, 200 epochs, as the
paper states. What the paper leaves open is a parameter here (see
:class:`DeepClassifier`).

The evaluator trains all Monte-Carlo splits of a network at once:
:meth:`DeepClassifier.fit_predict_splits` ``jax.vmap``-s one training program
over the splits, with ``lax.scan`` over batches and epochs, and gives the same
predictions as fitting the estimator on each split alone.

Examples
--------
>>> from wallfollow import datasets
>>> X, y = datasets.load(2)
>>> net = DeepClassifier("FNN", epochs=5, random_state=0).fit(X, y)
>>> net.predict_proba(X[:3]).shape
(3, 4)
>>> bool(net.score(X, y) > 0.8)
True
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from functools import lru_cache, partial

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin

__all__ = ["ARCHITECTURES", "DeepClassifier", "layer_sizes", "make_network", "multiply_adds",
           "weight_sharing"]

#: Hidden layers of each network: ("ws", None) is the weight-sharing layer,
#: ("dense", k) a dense layer of k units, ("gru", k) / ("lstm", k) a recurrent one.
ARCHITECTURES = {
    "DFNN-WS": (("ws", None), ("dense", 16), ("dense", 8), ("dense", 4)),
    "DFNN": (("dense", 16), ("dense", 8), ("dense", 4)),
    "FNN": (("dense", 16),),
    "GRU": (("gru", 16),),
    "LSTM": (("lstm", 16),),
}

N_CLASSES = 4
_BN_MOMENTUM = 0.99  # Keras' BatchNormalization defaults
_BN_EPSILON = 1e-3


def make_network(name, **params):
    """A :class:`DeepClassifier` for one of the paper's networks.

    Examples
    --------
    >>> make_network("GRU").architecture
    'GRU'
    """
    if name not in ARCHITECTURES:
        raise ValueError(f"unknown network {name!r}; allowed: {', '.join(ARCHITECTURES)}")
    return DeepClassifier(architecture=name, **params)


def layer_sizes(architecture, n_features, sequence="single-step"):
    """The layers of a network for ``n_features`` inputs, as (name, output shape) pairs.

    This is what Fig. 5 of the paper draws; the book's diagram is generated from it.

    Examples
    --------
    >>> layer_sizes("DFNN-WS", 24)
    [('input', (24,)), ('weight sharing', (24, 24)), ('flatten', (576,)), ('dense', (16,)), ('dense', (8,)), ('dense', (4,)), ('softmax', (4,))]
    """
    layers = [("input", (n_features,))]
    width = n_features
    for kind, units in ARCHITECTURES[architecture]:
        if kind == "ws":
            layers += [("weight sharing", (n_features, n_features)), ("flatten", (n_features ** 2,))]
            width = n_features ** 2
        elif kind == "dense":
            layers.append(("dense", (units,)))
            width = units
        else:
            steps, per_step = _sequence_shape(n_features, sequence)
            layers += [("sequence", (steps, per_step)), (kind.upper(), (units,))]
            width = units
    layers.append(("softmax", (N_CLASSES,)))
    return layers


def multiply_adds(architecture, n_features, sequence="single-step"):
    """Multiply-adds of one sample's forward pass through the network's weights.

    A rough measure of a network's training cost per sample, used to share the
    vectorised trainings out among worker processes.

    Examples
    --------
    >>> multiply_adds("DFNN-WS", 24)  # 576 units, then 576 x 16 + 16 x 8 + 8 x 4 + 4 x 4
    9968
    >>> multiply_adds("FNN", 2)
    96
    """
    total, width = 0, n_features
    for kind, units in ARCHITECTURES[architecture]:
        if kind == "ws":
            width = n_features ** 2
            total += width
        elif kind == "dense":
            total += width * units
            width = units
        else:
            steps, per_step = _sequence_shape(n_features, sequence)
            gates = 3 if kind == "gru" else 4
            total += steps * (per_step + units) * gates * units
            width = units
    return total + width * N_CLASSES


def _sequence_shape(n_features, sequence):
    if sequence == "single-step":
        return 1, n_features
    if sequence == "per-sensor":
        return n_features, 1
    raise ValueError(f"sequence={sequence!r}; allowed: 'single-step', 'per-sensor'")


# --- the network as pure functions ----------------------------------------------------------

def _glorot(key, shape, fan_in, fan_out):
    import jax

    limit = math.sqrt(6.0 / (fan_in + fan_out))
    return jax.random.uniform(key, shape, minval=-limit, maxval=limit)


def _init(key, architecture, n_features, sequence):
    """Parameters and batch-norm state of one network."""
    import jax
    import jax.numpy as jnp

    params, state = [], []
    width = n_features
    keys = iter(jax.random.split(key, 16))
    for kind, units in ARCHITECTURES[architecture]:
        if kind == "ws":
            layer = {"w": _glorot(next(keys), (n_features,), 1, 1), "b": jnp.zeros(n_features)}
            width = n_features * n_features
        elif kind == "dense":
            layer = {"w": _glorot(next(keys), (width, units), width, units), "b": jnp.zeros(units)}
            width = units
        else:
            steps, per_step = _sequence_shape(n_features, sequence)
            gates = 3 if kind == "gru" else 4
            layer = {
                "w": _glorot(next(keys), (per_step, gates * units), per_step, gates * units),
                "u": jax.nn.initializers.orthogonal()(next(keys), (units, gates * units)),
                "b": jnp.zeros(gates * units),
            }
            if kind == "lstm":  # Keras' unit_forget_bias
                layer["b"] = layer["b"].at[units:2 * units].set(1.0)
            width = units
        layer["gamma"] = jnp.ones(width)
        layer["beta"] = jnp.zeros(width)
        params.append(layer)
        state.append({"mean": jnp.zeros(width), "var": jnp.ones(width)})
    params.append({"w": _glorot(next(keys), (width, N_CLASSES), width, N_CLASSES),
                   "b": jnp.zeros(N_CLASSES)})
    return params, state


def weight_sharing(w, b, x):
    """The paper's weight-sharing layer: neuron i maps the whole vector x to w_i * x + b_i.

    Parameters
    ----------
    w, b : array of shape (n,)
        One scalar weight and one bias per neuron.
    x : array of shape (batch, n)

    Returns
    -------
    array of shape (batch, n, n)
        ``out[s, i, j] = w[i] * x[s, j] + b[i]``.

    Examples
    --------
    >>> import jax.numpy as jnp
    >>> weight_sharing(jnp.array([1.0, 2.0]), jnp.array([0.0, 1.0]), jnp.array([[3.0, 4.0]])).tolist()
    [[[3.0, 4.0], [7.0, 9.0]]]
    """
    return w[None, :, None] * x[:, None, :] + b[None, :, None]


def _recurrent(kind, layer, sequence_input, units):
    """Run a GRU or LSTM (Keras' equations, reset gate after the matmul) over time."""
    import jax
    import jax.numpy as jnp

    batch = sequence_input.shape[0]
    projected = jnp.einsum("bti,ig->tbg", sequence_input, layer["w"]) + layer["b"]

    if kind == "gru":
        def step(h, x_t):
            recurrent = h @ layer["u"]
            z = jax.nn.sigmoid(x_t[:, :units] + recurrent[:, :units])
            r = jax.nn.sigmoid(x_t[:, units:2 * units] + recurrent[:, units:2 * units])
            candidate = jnp.tanh(x_t[:, 2 * units:] + r * recurrent[:, 2 * units:])
            h = z * h + (1 - z) * candidate
            return h, None

        h, _ = jax.lax.scan(step, jnp.zeros((batch, units)), projected)
        return h

    def step(carry, x_t):
        h, c = carry
        gates = x_t + h @ layer["u"]
        i = jax.nn.sigmoid(gates[:, :units])
        f = jax.nn.sigmoid(gates[:, units:2 * units])
        g = jnp.tanh(gates[:, 2 * units:3 * units])
        o = jax.nn.sigmoid(gates[:, 3 * units:])
        c = f * c + i * g
        return (o * jnp.tanh(c), c), None

    (h, _), _ = jax.lax.scan(step, (jnp.zeros((batch, units)), jnp.zeros((batch, units))),
                             projected)
    return h


def _dropout_widths(architecture, n_features):
    """Number of units of each hidden layer, the layers that dropout follows."""
    widths = []
    for kind, units in ARCHITECTURES[architecture]:
        widths.append(n_features ** 2 if kind == "ws" else units)
    return widths


def _apply(params, state, x, *, architecture, sequence, dropout, batch_norm, train, keep):
    """Forward pass; returns (logits, new batch-norm state).

    ``keep``: in training with dropout, a boolean array (batch, sum of the hidden widths)
    of the units that dropout keeps, the hidden layers' masks side by side; else None.
    """
    import jax
    import jax.numpy as jnp

    new_state = []
    h = x
    n_features = x.shape[-1]
    offsets = np.cumsum([0] + _dropout_widths(architecture, n_features))
    dropped = train and dropout > 0

    def drop(h, index):  # inverted dropout with this layer's slice of the masks
        mask = keep[:, offsets[index]:offsets[index + 1]].reshape(h.shape)
        return jnp.where(mask, h / (1 - dropout), 0.0)

    for index, ((kind, units), layer, stats) in enumerate(
            zip(ARCHITECTURES[architecture], params, state)):
        if kind == "ws" and batch_norm and train:
            # The layer is affine in each input column, so its batch statistics follow from
            # the input's: mean_ij = w_i mu_j + b_i and var_ij = w_i^2 var_j. The normalised
            # output is then one scale per unit times the centred input,
            #   (w_i (x_j - mu_j)) / sqrt(w_i^2 var_j + eps) * gamma_ij + beta_ij,
            # the same batch normalisation in n + n reductions and one pass over the n x n
            # units (b_i cancels). The units stay an (n, n) array until the next layer's
            # product: flattened, XLA's fused loop indexes the input modulo n and runs
            # several times slower (this layer is the network's most expensive on 24 sensors).
            w, b = layer["w"], layer["b"]
            mu, var_x = h.mean(axis=0), h.var(axis=0)
            mean = (w[:, None] * mu[None, :] + b[:, None]).reshape(-1)
            var = (w[:, None] ** 2 * var_x[None, :]).reshape(-1)
            new_state.append({
                "mean": _BN_MOMENTUM * stats["mean"] + (1 - _BN_MOMENTUM) * mean,
                "var": _BN_MOMENTUM * stats["var"] + (1 - _BN_MOMENTUM) * var})
            square = (n_features, n_features)
            scale = w[:, None] * layer["gamma"].reshape(square) / jnp.sqrt(
                w[:, None] ** 2 * var_x[None, :] + _BN_EPSILON)
            h = (h - mu)[:, None, :] * scale[None] + layer["beta"].reshape(square)
            h = jax.nn.relu(h)
            if dropped:
                h = drop(h, index)
            continue
        if kind == "ws":
            h = weight_sharing(layer["w"], layer["b"], h).reshape(h.shape[0], n_features ** 2)
        elif kind == "dense" and h.ndim == 3:  # after the weight-sharing layer, in training
            h = jnp.einsum("sij,ijk->sk", h, layer["w"].reshape(h.shape[1], h.shape[2], -1))
            h = h + layer["b"]
        elif kind == "dense":
            h = h @ layer["w"] + layer["b"]
        else:
            steps, per_step = _sequence_shape(n_features, sequence)
            h = _recurrent(kind, layer, h.reshape(h.shape[0], steps, per_step), units)
        if batch_norm:
            if train:
                mean, var = h.mean(axis=0), h.var(axis=0)
                new_state.append({
                    "mean": _BN_MOMENTUM * stats["mean"] + (1 - _BN_MOMENTUM) * mean,
                    "var": _BN_MOMENTUM * stats["var"] + (1 - _BN_MOMENTUM) * var})
            else:
                mean, var = stats["mean"], stats["var"]
                new_state.append(stats)
            h = (h - mean) / jnp.sqrt(var + _BN_EPSILON) * layer["gamma"] + layer["beta"]
        else:
            new_state.append(stats)
        if kind in ("ws", "dense"):
            h = jax.nn.relu(h)
        if dropped:
            h = drop(h, index)
    out = params[-1]
    return h @ out["w"] + out["b"], new_state


@dataclass(frozen=True)
class _Config:
    architecture: str
    sequence: str
    dropout: float
    batch_norm: bool
    epochs: int
    batch_size: int
    learning_rate: float
    rho: float
    epsilon: float
    random_state: int


def _optimizer(config):
    import optax

    return optax.adadelta(learning_rate=config.learning_rate, rho=config.rho, eps=config.epsilon)


def _program_key(config):
    """The compiled programs do not depend on the number of epochs: share them."""
    from dataclasses import replace

    return replace(config, epochs=0)


@lru_cache(maxsize=64)
def _programs(config, n_features, n_train):
    """jit-compiled programs: init, train some epochs, evaluate; all vmapped over splits."""
    import jax
    import jax.numpy as jnp
    import optax

    forward = partial(_apply, architecture=config.architecture, sequence=config.sequence,
                      dropout=config.dropout, batch_norm=config.batch_norm)
    optimizer = _optimizer(config)
    n_batches = n_train // config.batch_size
    dropout_units = sum(_dropout_widths(config.architecture, n_features))
    base_key = jax.random.PRNGKey(config.random_state)

    # The parameters travel as one flat vector: the optimiser's update is then a
    # handful of operations per step instead of a handful per parameter array.
    from jax.flatten_util import ravel_pytree

    template, _ = _init(base_key, config.architecture, n_features, config.sequence)
    _, unravel = ravel_pytree(template)

    def init(_):
        params, state = _init(jax.random.fold_in(base_key, 0), config.architecture, n_features,
                              config.sequence)
        flat, _ = ravel_pytree(params)
        return flat, state, optimizer.init(flat)

    def loss_fn(flat, state, xb, yb, keep):
        logits, new_state = forward(unravel(flat), state, xb, train=True, keep=keep)
        loss = optax.softmax_cross_entropy_with_integer_labels(logits, yb).mean()
        correct = (logits.argmax(-1) == yb).mean()
        return loss, (new_state, correct)

    def run_epoch(carry, epoch, X, y):
        params, state, opt_state = carry
        epoch_key = jax.random.fold_in(jax.random.fold_in(base_key, 1), epoch)
        order = jax.random.permutation(jax.random.fold_in(epoch_key, 0), n_train)
        batches = order[: n_batches * config.batch_size].reshape(n_batches, config.batch_size)
        # The whole epoch's dropout masks in one draw (all batches, all hidden layers side
        # by side): one call of the random generator per epoch instead of two per layer
        # and batch.
        keep = None
        if config.dropout > 0:
            keep = jax.random.bernoulli(jax.random.fold_in(epoch_key, 1), 1 - config.dropout,
                                        (n_batches, config.batch_size, dropout_units))

        def step(inner, batch_and_keep):
            params, state, opt_state = inner
            batch, keep = batch_and_keep
            (loss, (state, correct)), grads = jax.value_and_grad(loss_fn, has_aux=True)(
                params, state, X[batch], y[batch], keep)
            updates, opt_state = optimizer.update(grads, opt_state, params)
            params = optax.apply_updates(params, updates)
            return (params, state, opt_state), (loss, correct)

        carry, (losses, correct) = jax.lax.scan(step, (params, state, opt_state),
                                                (batches, keep), unroll=_UNROLL)
        return carry, (losses.mean(), correct.mean())

    def train_chunk(carry, X, y, X_test, y_test, first_epoch, n_epochs):
        def body(carry, epoch):
            carry, (loss, accuracy) = run_epoch(carry, epoch, X, y)
            logits, _ = forward(unravel(carry[0]), carry[1], X_test, train=False, keep=None)
            test_loss = optax.softmax_cross_entropy_with_integer_labels(logits, y_test).mean()
            test_accuracy = (logits.argmax(-1) == y_test).mean()
            return carry, jnp.stack([loss, accuracy, test_loss, test_accuracy])

        return jax.lax.scan(body, carry, first_epoch + jnp.arange(n_epochs))

    def predict_logits(carry, X):
        logits, _ = forward(unravel(carry[0]), carry[1], X, train=False, keep=None)
        return logits

    vinit = jax.jit(jax.vmap(init))
    vtrain = jax.jit(jax.vmap(train_chunk, in_axes=(0, 0, 0, 0, 0, None, None)),
                     static_argnums=(6,))
    vpredict = jax.jit(jax.vmap(predict_logits))
    return vinit, vtrain, vpredict


def _standardise(X_train, X_other):
    """Standardise with the training data's statistics (per split)."""
    mean = X_train.mean(axis=-2, keepdims=True)
    std = X_train.std(axis=-2, keepdims=True)
    std = np.where(std > 0, std, 1.0)
    return (X_train - mean) / std, (X_other - mean) / std


_CHUNK_EPOCHS = 10
_UNROLL = 3  # batches per loop iteration (153 = 3 x 51): ~10 % faster on the CPU


def _train_many(config, X_train, y_train, X_test, y_test, progress=False, label=""):
    """Train one network per split, all at once; return (carry, history, seconds)."""
    import jax
    import jax.numpy as jnp

    n_splits, n_train, n_features = X_train.shape
    X_train, X_test = _standardise(X_train, X_test)
    vinit, vtrain, _ = _programs(_program_key(config), n_features, n_train)
    arrays = [jnp.asarray(a, dtype=jnp.float32) for a in (X_train, X_test)]
    labels = [jnp.asarray(a, dtype=jnp.int32) for a in (y_train, y_test)]
    start = time.perf_counter()
    carry = vinit(jnp.arange(n_splits))
    history = []
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=config.epochs, desc=label or config.architecture, unit="epoch",
                   leave=False)
    for first in range(0, config.epochs, _CHUNK_EPOCHS):
        count = min(_CHUNK_EPOCHS, config.epochs - first)
        carry, chunk = vtrain(carry, arrays[0], labels[0], arrays[1], labels[1],
                              jnp.int32(first), count)
        history.append(np.asarray(chunk))
        if bar is not None:
            bar.update(count)
    if bar is not None:
        bar.close()
    jax.block_until_ready(carry)
    seconds = time.perf_counter() - start
    return carry, np.concatenate(history, axis=1), seconds, (X_train, X_test)


class DeepClassifier(ClassifierMixin, BaseEstimator):
    """One of the paper's deep networks as a scikit-learn classifier.

    Parameters
    ----------
    architecture : {"DFNN-WS", "DFNN", "FNN", "GRU", "LSTM"}, default "DFNN-WS"
    sequence : {"single-step", "per-sensor"}, default "single-step"
        How the recurrent networks read a sample: one time step holding all
        readings, or one step per reading. (Ignored by the others.)
    dropout : float, default 0.1
        Dropout rate after every hidden layer.
    batch_norm : bool, default True
        Batch-normalise every hidden layer's output.
    epochs : int, default 200
    batch_size : int, default 32
        Each epoch draws a fresh permutation of the training samples and
        uses its first ``batch_size * (n_train // batch_size)`` samples (the
        incomplete last batch is left out, a different one each epoch).
    learning_rate : float, default 1.0
        Adadelta's learning rate. Keras' default was 1.0 until its
        TensorFlow-2 releases (late 2019), 0.001 since; see the book.
    rho, epsilon : float, default 0.95 and 1e-7
        Adadelta's decay rate and epsilon (Keras' defaults).
    random_state : int, default 0
        Seeds the weights, the batch order and dropout: the same for every
        split, as for the classical models.

    Attributes
    ----------
    classes_ : ndarray
    history_ : ndarray of shape (epochs, 4)
        Per epoch: training loss and accuracy (with dropout, averaged over the
        batches), and loss and accuracy on the data passed as ``X_test``/``y_test``
        to :meth:`fit` (NaN when none were given).

    Examples
    --------
    >>> from sklearn.base import clone
    >>> net = DeepClassifier("LSTM", epochs=5)
    >>> clone(net).get_params()["architecture"]
    'LSTM'
    """

    def __init__(self, architecture="DFNN-WS", sequence="single-step", dropout=0.1,
                 batch_norm=True, epochs=200, batch_size=32, learning_rate=1.0, rho=0.95,
                 epsilon=1e-7, random_state=0):
        self.architecture = architecture
        self.sequence = sequence
        self.dropout = dropout
        self.batch_norm = batch_norm
        self.epochs = epochs
        self.batch_size = batch_size
        self.learning_rate = learning_rate
        self.rho = rho
        self.epsilon = epsilon
        self.random_state = random_state

    def _config(self):
        if self.architecture not in ARCHITECTURES:
            raise ValueError(f"architecture={self.architecture!r}; allowed: "
                             f"{', '.join(ARCHITECTURES)}")
        _sequence_shape(1, self.sequence)
        return _Config(self.architecture, self.sequence, float(self.dropout),
                       bool(self.batch_norm), int(self.epochs), int(self.batch_size),
                       float(self.learning_rate), float(self.rho), float(self.epsilon),
                       int(self.random_state))

    def _codes(self, y):
        classes, codes = np.unique(np.asarray(y), return_inverse=True)
        if len(classes) > N_CLASSES:
            raise ValueError(f"found {len(classes)} classes; these networks predict {N_CLASSES}")
        return classes, codes

    def fit(self, X, y, X_test=None, y_test=None):
        """Train on ``(X, y)``; ``X_test, y_test`` (optional) are only scored each epoch."""
        config = self._config()
        X = np.asarray(X, dtype=np.float64)
        self.classes_, codes = self._codes(y)
        self.n_features_in_ = X.shape[1]
        if X_test is None:
            X_test_arr, test_codes = X[:1], codes[:1]
        else:
            X_test_arr = np.asarray(X_test, dtype=np.float64)
            lookup = {c: i for i, c in enumerate(self.classes_)}
            test_codes = np.array([lookup[v] for v in np.asarray(y_test)])
        carry, history, _, _ = _train_many(config, X[None], codes[None], X_test_arr[None],
                                           test_codes[None])
        self._carry = carry
        self._mean = X.mean(axis=0)
        std = X.std(axis=0)
        self._std = np.where(std > 0, std, 1.0)
        self.history_ = history[0]
        if X_test is None:
            self.history_[:, 2:] = np.nan
        return self

    def _logits(self, X):
        import jax.numpy as jnp

        X = (np.asarray(X, dtype=np.float64) - self._mean) / self._std
        _, _, vpredict = _programs(_program_key(self._config()), X.shape[1], 1)
        return np.asarray(vpredict(self._carry, jnp.asarray(X[None], dtype=jnp.float32))[0])

    def predict_proba(self, X):
        """Class probabilities (softmax outputs), columns in ``classes_`` order."""
        logits = self._logits(X)
        logits = logits - logits.max(axis=1, keepdims=True)
        probabilities = np.exp(logits)
        return probabilities / probabilities.sum(axis=1, keepdims=True)

    def predict(self, X):
        """The most probable class of each sample."""
        return self.classes_[self._logits(X).argmax(axis=1)]

    def fit_predict_splits(self, X, y, splits, progress=False):
        """Train one network per split in a single vectorised program; predict each test set.

        Parameters
        ----------
        X : ndarray of shape (n_samples, n_features)
        y : ndarray of shape (n_samples,)
            Integer class codes 0 .. 3.
        splits : list of (train, test)
            All trains of one size and all tests of one size.
        progress : bool

        Returns
        -------
        predictions : ndarray of shape (n_splits, n_test)
        fit_seconds, predict_seconds : ndarray of shape (n_splits,)
            The vectorised run's time, shared equally among the splits.
        extras : dict
            ``history``: array (n_splits, epochs, 4) as :attr:`history_`.
        """
        import jax.numpy as jnp

        config = self._config()
        X = np.asarray(X, dtype=np.float64)
        y = np.asarray(y)
        train_index = np.stack([train for train, _ in splits])
        test_index = np.stack([test for _, test in splits])
        carry, history, seconds, (_, X_test) = _train_many(
            config, X[train_index], y[train_index], X[test_index], y[test_index],
            progress=progress)
        _, _, vpredict = _programs(_program_key(config), X.shape[1], train_index.shape[1])
        start = time.perf_counter()
        logits = np.asarray(vpredict(carry, jnp.asarray(X_test, dtype=jnp.float32)))
        predict_seconds = time.perf_counter() - start
        n = len(splits)
        return (logits.argmax(axis=-1), np.full(n, seconds / n), np.full(n, predict_seconds / n),
                {"history": history})
