"""Figures for the book: each helper takes data and returns a figure.

Every figure colours the four actions with :data:`CLASS_COLORS`, so that an
action has one colour throughout the book.

Examples
--------
>>> from wallfollow import datasets
>>> X, y = datasets.load(2)
>>> fig = class_scatter_figure(X, y, "SD_front", "SD_left")
>>> [trace.name for trace in fig.data] == list(datasets.CLASSES)
True
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import plotly.graph_objects as go
import plotly.io as pio
from plotly.io._base_renderers import MimetypeRenderer

from wallfollow.datasets import CLASSES, FEATURE_NAMES, SAMPLING_RATE_HZ

__all__ = [
    "CLASS_COLORS",
    "SENSOR_COLORS",
    "accuracy_strip_figure",
    "class_counts_figure",
    "class_scatter_figure",
    "confusion_matrices_figure",
    "confusion_matrix_figure",
    "decision_region_figure",
    "evaluation_comparison_figure",
    "MODEL_COLORS",
    "NETWORK_COLORS",
    "robustness_figure",
    "rounds_figure",
    "run_animation_figure",
    "trajectory_figure",
    "sensor_layout_figure",
    "time_series_figure",
    "training_curves_figure",
    "timing_figure",
    "use_book_renderer",
]

#: One colour per action (colour-blind safe, from ColorBrewer's Dark2).
CLASS_COLORS = {
    "Move-Forward": "#1b9e77",
    "Slight-Right-Turn": "#7570b3",
    "Sharp-Right-Turn": "#d95f02",
    "Slight-Left-Turn": "#e7298a",
}

#: One colour per dataset format.
SENSOR_COLORS = {24: "#4c72b0", 4: "#dd8452", 2: "#55a868"}

_TEMPLATE = "plotly_white"


class _BookRenderer(MimetypeRenderer):
    """HTML without plotly.js: the book serves plotly.js from its own ``_static``."""

    def to_mimebundle(self, fig_dict):
        html = pio.to_html(fig_dict, full_html=False, include_plotlyjs=False,
                           include_mathjax=False, config={"responsive": True})
        return {"text/html": html}


def use_book_renderer(book=None):
    """Render plotly figures as HTML that loads nothing from other sites, in the book build.

    The built pages load plotly.js from the book's own ``_static`` folder, so
    a figure's output is only its ``<div>`` and data. Outside the build (a
    reader running a notebook in Jupyter) plotly's own renderer is kept, so
    figures display as usual.

    Parameters
    ----------
    book : bool, optional
        Force the book renderer on or off; default on when the environment
        variable ``WALLFOLLOW_BOOK_BUILD`` is set (``make book`` sets it).

    Examples
    --------
    >>> use_book_renderer(book=True)
    >>> import plotly.io as pio
    >>> pio.renderers.default
    'wallfollow'
    """
    import os

    pio.renderers["wallfollow"] = _BookRenderer()
    if book is None:
        book = bool(os.environ.get("WALLFOLLOW_BOOK_BUILD"))
    if book:
        pio.renderers.default = "wallfollow"


def _layout(fig, title, **kwargs):
    fig.update_layout(template=_TEMPLATE, title=title, legend_title_text="",
                      margin=dict(l=60, r=20, t=60, b=50), **kwargs)
    return fig


def sensor_layout_figure(arcs=None, documented_front="US1"):
    """Polar diagram of the 24 sensors, 15 degrees apart, with their numbers.

    Parameters
    ----------
    arcs : pandas.DataFrame, optional
        Output of :func:`wallfollow.datasets.find_simplified_arcs`; each
        simplified distance's sensors are drawn as a shaded arc.
    documented_front : str, default "US1"
        The sensor that the dataset's description calls the front (drawn at
        the top); numbers grow clockwise.

    Returns
    -------
    plotly.graph_objects.Figure

    Examples
    --------
    >>> fig = sensor_layout_figure()
    >>> fig.layout.polar is not None
    True
    """
    names = list(FEATURE_NAMES[24])
    start = names.index(documented_front)
    # plotly's polar axis: rotation=90 puts 0 degrees at the top, direction clockwise.
    angles = [((i - start) * 15) % 360 for i in range(24)]
    fig = go.Figure()
    palette = ["#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3"]
    if arcs is not None:
        for colour, (column, row) in zip(palette, arcs.iterrows()):
            theta = [angles[names.index(s)] for s in row["sensors"]]
            fig.add_trace(go.Barpolar(r=[1.0] * len(theta), theta=theta, width=[15] * len(theta),
                                      marker_color=colour, opacity=0.35, name=column,
                                      hovertemplate=f"{column}: %{{text}}<extra></extra>",
                                      text=list(row["sensors"])))
    fig.add_trace(go.Scatterpolar(
        r=[1.0] * 24, theta=angles, mode="markers+text", text=[n[2:] for n in names],
        textposition="middle center", marker=dict(size=22, color="white",
                                                  line=dict(color="#333", width=1.5)),
        name="sensor", hovertemplate="US%{text} at %{theta}°<extra></extra>", showlegend=False))
    fig.update_polars(radialaxis=dict(visible=False, range=[0, 1.15]),
                      angularaxis=dict(rotation=90, direction="clockwise", dtick=15,
                                       tickfont=dict(size=9)))
    return _layout(fig, f"The 24 ultrasound sensors ({documented_front} documented as the front, "
                        "numbers growing clockwise)", height=520)


def class_counts_figure(y):
    """Bar chart of how many samples each action has, with their shares.

    Examples
    --------
    >>> import pandas as pd
    >>> y = pd.Series(pd.Categorical(["Move-Forward"] * 3 + ["Slight-Left-Turn"],
    ...                              categories=list(CLASSES)))
    >>> class_counts_figure(y).data[0].y.tolist()
    [3, 0, 0, 1]
    """
    counts = y.value_counts().reindex(list(CLASSES), fill_value=0)
    shares = counts / counts.sum()
    fig = go.Figure(go.Bar(x=list(CLASSES), y=counts.to_numpy(),
                           marker_color=[CLASS_COLORS[c] for c in CLASSES],
                           text=[f"{n} ({s:.1%})" for n, s in zip(counts, shares)],
                           textposition="outside", hovertemplate="%{x}: %{y}<extra></extra>"))
    return _layout(fig, "Samples per action", yaxis_title="samples",
                   yaxis_range=[0, counts.max() * 1.15], height=400)


def time_series_figure(X, y, columns=None):
    """Interactive view of readings and action over the whole run.

    The top panel shows the chosen readings against time (seconds, from the
    9 Hz sample number); the bottom panel the action at each sample. A range
    slider zooms in on part of the run.

    Parameters
    ----------
    X : pandas.DataFrame
    y : pandas.Series
    columns : list of str, optional
        Readings to draw; default every column of ``X``.

    Examples
    --------
    >>> from wallfollow import datasets
    >>> X, y = datasets.load(2)
    >>> len(time_series_figure(X, y).data) > 0
    True
    """
    from plotly.subplots import make_subplots

    columns = list(X.columns) if columns is None else list(columns)
    seconds = X.index.to_numpy() / SAMPLING_RATE_HZ
    fig = make_subplots(rows=2, cols=1, shared_xaxes=True, row_heights=[0.75, 0.25],
                        vertical_spacing=0.04)
    for column in columns:
        fig.add_trace(go.Scatter(x=seconds, y=X[column].to_numpy(), mode="lines", name=column,
                                   line=dict(width=1)), row=1, col=1)
    codes = y.cat.codes.to_numpy()
    for code, label in enumerate(CLASSES):
        mask = codes == code
        fig.add_trace(go.Scatter(x=seconds[mask], y=np.full(mask.sum(), label), mode="markers",
                                   marker=dict(size=3, color=CLASS_COLORS[label]), name=label,
                                   legendgroup="action"), row=2, col=1)
    fig.update_yaxes(title_text="reading (m)", row=1, col=1)
    fig.update_yaxes(categoryorder="array", categoryarray=list(CLASSES)[::-1], row=2, col=1)
    fig.update_xaxes(title_text="time (s)", rangeslider=dict(visible=True, thickness=0.05),
                     row=2, col=1)
    return _layout(fig, "Readings and action over the run", height=650)


def class_scatter_figure(X, y, x_column, y_column, max_points=None):
    """Scatter of two readings, one colour per action.

    Parameters
    ----------
    X : pandas.DataFrame
    y : pandas.Series
    x_column, y_column : str
    max_points : int, optional
        Unused points are not drawn (for speed); default all.

    Examples
    --------
    >>> from wallfollow import datasets
    >>> X, y = datasets.load(2)
    >>> len(class_scatter_figure(X, y, "SD_front", "SD_left", max_points=500).data)
    4
    """
    fig = go.Figure()
    for label in CLASSES:
        mask = (y == label).to_numpy()
        fig.add_trace(go.Scatter(
            x=X.loc[mask, x_column].to_numpy()[:max_points],
            y=X.loc[mask, y_column].to_numpy()[:max_points], mode="markers", name=label,
            marker=dict(size=4, color=CLASS_COLORS[label], opacity=0.7),
            hovertemplate=f"{x_column}=%{{x:.3f}} m<br>{y_column}=%{{y:.3f}} m<extra>{label}</extra>"))
    return _layout(fig, f"{y_column} against {x_column}, by action",
                   xaxis_title=f"{x_column} (m)", yaxis_title=f"{y_column} (m)", height=520)


def accuracy_strip_figure(results, order=None):
    """Per-split accuracies: a box per model with the splits on top, a panel per format.

    Parameters
    ----------
    results : pandas.DataFrame
        Per-split results from :func:`wallfollow.evaluation.evaluate`.
    order : list of str, optional
        Model order; default as first seen.

    Examples
    --------
    >>> toy = pd.DataFrame({"model": ["A", "A", "B", "B"], "n_sensors": 2, "split": [0, 1, 0, 1],
    ...                     "accuracy": [0.9, 1.0, 0.8, 0.7]})
    >>> len(accuracy_strip_figure(toy).data)
    2
    """
    from plotly.subplots import make_subplots

    order = list(dict.fromkeys(results["model"])) if order is None else list(order)
    formats = list(dict.fromkeys(results["n_sensors"]))
    fig = make_subplots(rows=1, cols=len(formats), shared_yaxes=True,
                        subplot_titles=[f"{n} sensors" for n in formats])
    for column, n in enumerate(formats, start=1):
        part = results[results["n_sensors"] == n]
        for model in order:
            values = 100 * part.loc[part["model"] == model, "accuracy"].to_numpy()
            fig.add_trace(go.Box(y=values, name=model, boxpoints="all", jitter=0.5, pointpos=0,
                                 marker=dict(size=3, color=SENSOR_COLORS.get(n, "#555")),
                                 line=dict(width=1), showlegend=False,
                                 hovertemplate=f"{model}, {n} sensors: %{{y:.2f}}%<extra></extra>"),
                          row=1, col=column)
    fig.update_yaxes(title_text="test accuracy per split (%)", row=1, col=1)
    return _layout(fig, "Accuracy on each of the Monte-Carlo splits", height=480)


def _confusion_heatmap(matrix, visible=True):
    counts = matrix.to_numpy()
    shares = counts / np.maximum(counts.sum(axis=1, keepdims=True), 1)
    text = [[f"{c}<br>{s:.1%}" for c, s in zip(row_c, row_s)] for row_c, row_s in zip(counts, shares)]
    return go.Heatmap(z=shares, x=list(matrix.columns), y=list(matrix.index), text=text,
                      texttemplate="%{text}", colorscale="Blues", zmin=0, zmax=1, visible=visible,
                      colorbar=dict(title="row share"),
                      hovertemplate="true %{y}<br>predicted %{x}<br>%{text}<extra></extra>")


def confusion_matrix_figure(matrix, title="Confusion matrix"):
    """Heat map of a confusion matrix (rows true, columns predicted), with counts
    and each row's shares.

    Parameters
    ----------
    matrix : pandas.DataFrame
        As from :func:`wallfollow.evaluation.pooled_confusion_matrix`.
    title : str

    Examples
    --------
    >>> matrix = pd.DataFrame(np.eye(4, dtype=int), index=list(CLASSES), columns=list(CLASSES))
    >>> confusion_matrix_figure(matrix).data[0].type
    'heatmap'
    """
    fig = go.Figure(_confusion_heatmap(matrix))
    fig.update_yaxes(autorange="reversed", title_text="true action")
    fig.update_xaxes(title_text="predicted action")
    return _layout(fig, title, height=460)


def confusion_matrices_figure(matrices, title="Confusion matrix of"):
    """Several confusion matrices in one figure; a dropdown picks which one is shown.

    Parameters
    ----------
    matrices : dict
        ``{label: matrix}``, each as from :func:`wallfollow.evaluation.pooled_confusion_matrix`.
    title : str
        The label is appended.

    Examples
    --------
    >>> eye = pd.DataFrame(np.eye(4, dtype=int), index=list(CLASSES), columns=list(CLASSES))
    >>> fig = confusion_matrices_figure({"DT, 2 sensors": eye, "GNB, 2 sensors": 2 * eye})
    >>> [trace.visible for trace in fig.data], len(fig.layout.updatemenus[0].buttons)
    ([True, False], 2)
    """
    labels = list(matrices)
    fig = go.Figure([_confusion_heatmap(matrices[label], visible=k == 0)
                     for k, label in enumerate(labels)])
    buttons = [dict(label=label, method="update",
                    args=[{"visible": [j == k for j in range(len(labels))]},
                          {"title": f"{title} {label}"}]) for k, label in enumerate(labels)]
    fig.update_layout(updatemenus=[dict(buttons=buttons, x=1.0, xanchor="right", y=1.18,
                                        yanchor="top")])
    fig.update_yaxes(autorange="reversed", title_text="true action")
    fig.update_xaxes(title_text="predicted action")
    return _layout(fig, f"{title} {labels[0]}", height=480)


def timing_figure(summary):
    """Bar chart of the total fit time per model and format (log scale).

    Parameters
    ----------
    summary : pandas.DataFrame
        From :func:`wallfollow.evaluation.summarize`.

    Examples
    --------
    >>> from wallfollow.evaluation import evaluate, summarize
    >>> summary = summarize(evaluate(["DT", "GNB"], 2, n_iterations=2, cache=False, progress=False))
    >>> len(timing_figure(summary).data) >= 1
    True
    """
    table = summary.reset_index()
    fig = go.Figure()
    for n in dict.fromkeys(table["n_sensors"]):
        part = table[table["n_sensors"] == n]
        fig.add_trace(go.Bar(x=part["model"], y=part["fit_seconds"] + part["predict_seconds"],
                             name=f"{n} sensors", marker_color=SENSOR_COLORS.get(n),
                             hovertemplate="%{x}: %{y:.2f} s<extra>" + f"{n} sensors</extra>"))
    fig.update_yaxes(type="log", title_text="seconds (fit + predict, all splits)")
    return _layout(fig, "Time spent per model", barmode="group", height=420)



def decision_region_figure(model, X, y, x_column, y_column, resolution=300, segments=None,
                           title=None):
    """Decision regions of a fitted 2-input model, with every sample on top.

    Parameters
    ----------
    model : fitted classifier
        Predicts action names from a frame with columns ``x_column``, ``y_column``.
    X : pandas.DataFrame
    y : pandas.Series
    x_column, y_column : str
    resolution : int, default 300
        Grid points per axis.
    segments : list of ((x0, y0), (x1, y1), str), optional
        Line segments to mark (a tree's splits, from
        :func:`wallfollow.diagrams.tree_split_segments`), with their labels.
    title : str, optional

    Returns
    -------
    plotly.graph_objects.Figure

    Examples
    --------
    >>> from sklearn.tree import DecisionTreeClassifier
    >>> from wallfollow import datasets
    >>> X, y = datasets.load(2)
    >>> tree = DecisionTreeClassifier(random_state=0).fit(X, y)
    >>> fig = decision_region_figure(tree, X, y, "SD_front", "SD_left", resolution=50)
    >>> fig.data[0].type
    'heatmap'
    """
    xs = np.linspace(0, float(X[x_column].max()) * 1.02, resolution)
    ys = np.linspace(0, float(X[y_column].max()) * 1.02, resolution)
    grid_x, grid_y = np.meshgrid(xs, ys)
    grid = pd.DataFrame({x_column: grid_x.ravel(), y_column: grid_y.ravel()})
    predicted = pd.Categorical(model.predict(grid), categories=list(CLASSES)).codes
    n = len(CLASSES)
    scale = []
    for code, label in enumerate(CLASSES):
        scale += [(code / n, CLASS_COLORS[label]), ((code + 1) / n, CLASS_COLORS[label])]
    fig = go.Figure(go.Heatmap(
        x=xs, y=ys, z=predicted.reshape(grid_x.shape) + 0.5, zmin=0, zmax=n, colorscale=scale,
        opacity=0.25, showscale=False, hoverinfo="skip"))
    for label in CLASSES:
        mask = (y == label).to_numpy()
        fig.add_trace(go.Scatter(
            x=X.loc[mask, x_column], y=X.loc[mask, y_column], mode="markers", name=label,
            marker=dict(size=4, color=CLASS_COLORS[label], line=dict(width=0.3, color="white")),
            hovertemplate=f"{x_column}=%{{x:.3f}}<br>{y_column}=%{{y:.3f}}<extra>{label}</extra>"))
    for (x0, y0), (x1, y1), label in segments or []:
        fig.add_trace(go.Scatter(x=[x0, x1], y=[y0, y1], mode="lines+text",
                                 line=dict(color="#222", dash="dash", width=1.5),
                                 text=["", label], textposition="top left", showlegend=False,
                                 hoverinfo="skip"))
    return _layout(fig, title or f"Decision regions in the {x_column}-{y_column} plane",
                   xaxis_title=f"{x_column} (m)", yaxis_title=f"{y_column} (m)", height=560)


#: One colour per network.
NETWORK_COLORS = {"DFNN-WS": "#c44e52", "DFNN": "#dd8452", "FNN": "#937860", "GRU": "#4c72b0",
                  "LSTM": "#55a868"}


def _rgba(hex_colour, alpha):
    r, g, b = (int(hex_colour[i:i + 2], 16) for i in (1, 3, 5))
    return f"rgba({r},{g},{b},{alpha})"


def training_curves_figure(histories):
    """Training curves of the networks: mean over splits with a band from the lowest to the
    highest split, one format at a time (a dropdown picks it).

    Parameters
    ----------
    histories : dict
        ``{(network, n_sensors): array (n_splits, epochs, 4)}``, the ``history``
        extras of :func:`wallfollow.evaluation.evaluate`: per epoch the training
        loss and accuracy and the test loss and accuracy.

    Returns
    -------
    plotly.graph_objects.Figure
        Left the training loss, right the test accuracy (%), against epoch.

    Examples
    --------
    >>> history = np.random.default_rng(0).uniform(size=(3, 5, 4))  # 3 splits, 5 epochs
    >>> fig = training_curves_figure({("FNN", 2): history})
    >>> len(fig.data)  # a band and a mean line in each of the two panels
    4
    """
    from plotly.subplots import make_subplots

    formats = list(dict.fromkeys(n for _, n in histories))
    fig = make_subplots(rows=1, cols=2, subplot_titles=["training loss (with dropout)",
                                                        "test accuracy (%)"])
    visibility = []
    for n in formats:
        for (network, m), history in histories.items():
            if m != n:
                continue
            epochs = np.arange(1, history.shape[1] + 1)
            colour = NETWORK_COLORS.get(network, "#555555")
            for column, (index, scale) in enumerate([(0, 1.0), (3, 100.0)], start=1):
                values = scale * history[:, :, index]
                low, mean, high = values.min(axis=0), values.mean(axis=0), values.max(axis=0)
                fig.add_trace(go.Scatter(
                    x=np.concatenate([epochs, epochs[::-1]]), y=np.concatenate([high, low[::-1]]),
                    fill="toself", fillcolor=_rgba(colour, 0.15), line=dict(width=0),
                    hoverinfo="skip", showlegend=False, legendgroup=network,
                    visible=n == formats[0]), row=1, col=column)
                fig.add_trace(go.Scatter(
                    x=epochs, y=mean, mode="lines", name=network, line=dict(color=colour, width=2),
                    legendgroup=network, showlegend=column == 1, visible=n == formats[0],
                    hovertemplate=f"{network}, epoch %{{x}}: %{{y:.3f}}<extra>{n} sensors</extra>"),
                    row=1, col=column)
                visibility.append(n)
    buttons = [dict(label=f"{n} sensors", method="update",
                    args=[{"visible": [v == n for v in visibility]},
                          {"title": f"Training curves, {n} sensors (mean and range over splits)"}])
               for n in formats]
    fig.update_layout(updatemenus=[dict(buttons=buttons, direction="down", x=1.0, xanchor="right",
                                        y=1.18, yanchor="top")])
    fig.update_xaxes(title_text="epoch")
    return _layout(fig, f"Training curves, {formats[0]} sensors (mean and range over splits)",
                   height=460)


#: One colour per model: the classical models from ColorBrewer's Set1, the networks as
#: :data:`NETWORK_COLORS` (line figures draw the networks dashed, to tell them apart).
MODEL_COLORS = {"DT": "#e41a1c", "GBC": "#377eb8", "RFC": "#4daf4a", "LDA": "#984ea3",
                "SVM": "#ff7f00", "KNN": "#a65628", "GNB": "#f781bf", **NETWORK_COLORS}


def rounds_figure(matches, boundaries, X, anchor=None):
    """How the rounds were found: the matched lap length at every moment, and the cuts.

    Parameters
    ----------
    matches : pandas.DataFrame
        From :func:`wallfollow.timeseries.lap_matches` (``lap``, ``distance``).
    boundaries : list of int
        From :func:`wallfollow.timeseries.find_rounds`.
    X : pandas.DataFrame
        The 2-sensor readings (``SD_front``, ``SD_left``), drawn below for orientation.
    anchor : int, optional
        The chain's first sample, marked.

    Examples
    --------
    >>> from wallfollow import datasets, timeseries
    >>> raw, _ = datasets.load(24)
    >>> boundaries, matches, anchor = timeseries.find_rounds(raw, return_matches=True)
    >>> fig = rounds_figure(matches, boundaries, datasets.load(2)[0], anchor)
    >>> len(fig.layout.shapes) == 2 * (len(boundaries) + 1)  # each cut in both panels
    True
    """
    from plotly.subplots import make_subplots

    fig = make_subplots(rows=2, cols=1, shared_xaxes=True, vertical_spacing=0.08,
                        subplot_titles=["samples to the most alike moment one lap later",
                                        "simplified distances (m)"])
    seconds = np.arange(len(X)) / SAMPLING_RATE_HZ
    fig.add_trace(go.Scattergl(
        x=matches.index / SAMPLING_RATE_HZ, y=matches["lap"], mode="markers", name="best match",
        marker=dict(size=3, color=matches["distance"], colorscale="Viridis_r", showscale=True,
                    colorbar=dict(title="RMS<br>difference (m)", len=0.5, y=0.78)),
        hovertemplate="t = %{x:.1f} s: one lap = %{y} samples<extra></extra>"), row=1, col=1)
    for column, colour in zip(X.columns, ["#444444", "#999999"]):
        fig.add_trace(go.Scattergl(x=seconds, y=X[column], mode="lines", name=column,
                                   line=dict(width=1, color=colour)), row=2, col=1)
    chain = ([anchor] if anchor is not None else []) + list(boundaries)
    for k, sample in enumerate(chain):
        is_anchor = anchor is not None and k == 0
        fig.add_vline(x=sample / SAMPLING_RATE_HZ, line=dict(
            color="#d62728", width=1, dash="dot" if is_anchor else "solid"))
    fig.update_xaxes(title_text="time (s)", row=2, col=1)
    fig.update_yaxes(title_text="lap (samples)", row=1, col=1)
    fig.update_layout(legend=dict(orientation="h", x=0.0, y=-0.12))
    return _layout(fig, f"{len(boundaries) + 1} rounds: cut where the readings repeat "
                        "(red lines; dotted: the chain's start)", height=600)


def evaluation_comparison_figure(summary, order=None):
    """Accuracy under each evaluation, per model: one row per model, a marker per
    evaluation, a dropdown for the format.

    Parameters
    ----------
    summary : pandas.DataFrame
        Columns ``model``, ``n_sensors``, ``evaluation`` and ``accuracy``
        (a fraction; the mean over that evaluation's splits).
    order : list of str, optional
        Model order, top to bottom.

    Examples
    --------
    >>> summary = pd.DataFrame({"model": ["DT", "DT"], "n_sensors": 2,
    ...                         "evaluation": ["Monte-Carlo", "blocked"], "accuracy": [1.0, 0.99]})
    >>> [trace.name for trace in evaluation_comparison_figure(summary).data]
    ['Monte-Carlo', 'blocked']
    """
    order = list(dict.fromkeys(summary["model"])) if order is None else list(order)
    formats = list(dict.fromkeys(summary["n_sensors"]))
    evaluations = list(dict.fromkeys(summary["evaluation"]))
    symbols = ["circle", "diamond", "square", "x", "triangle-up"]
    colours = ["#4c72b0", "#dd8452", "#c44e52", "#55a868", "#8172b3"]
    fig = go.Figure()
    visibility = []
    for n in formats:
        part = summary[summary["n_sensors"] == n].set_index(["model", "evaluation"])["accuracy"]
        for k, evaluation in enumerate(evaluations):
            values = [100 * part.get((m, evaluation), np.nan) for m in order]
            fig.add_trace(go.Scatter(
                x=values, y=order, mode="markers", name=evaluation, visible=n == formats[0],
                marker=dict(symbol=symbols[k % 5], size=10, color=colours[k % 5]),
                hovertemplate=f"%{{y}}, {evaluation}: %{{x:.2f}}%<extra>{n} sensors</extra>"))
            visibility.append(n)
    buttons = [dict(label=f"{n} sensors", method="update",
                    args=[{"visible": [v == n for v in visibility]},
                          {"title": f"Accuracy by evaluation, {n} sensors"}]) for n in formats]
    fig.update_layout(updatemenus=[dict(buttons=buttons, x=1.0, xanchor="right", y=1.15,
                                        yanchor="top")])
    fig.update_yaxes(autorange="reversed")
    fig.update_xaxes(title_text="mean test accuracy (%)")
    return _layout(fig, f"Accuracy by evaluation, {formats[0]} sensors", height=480)


def robustness_figure(curves, order=None):
    """Accuracy against the size of a fault, a panel per format, a dropdown for the fault.

    Parameters
    ----------
    curves : pandas.DataFrame
        From :func:`wallfollow.robustness.robustness_curves`.
    order : list of str, optional
        Model order.

    Examples
    --------
    >>> curves = pd.DataFrame({"model": "DT", "n_sensors": 2, "corruption": "noise",
    ...                        "level": [0.0, 0.1], "draw": 0, "accuracy": [1.0, 0.8]})
    >>> robustness_figure(curves).data[0].y.tolist()
    [100.0, 80.0]
    """
    from plotly.subplots import make_subplots

    order = list(dict.fromkeys(curves["model"])) if order is None else list(order)
    formats = list(dict.fromkeys(curves["n_sensors"]))
    corruptions = list(dict.fromkeys(curves["corruption"]))
    axis_titles = {"noise": "noise standard deviation (m)", "failed-max": "failed sensors (read 5 m)",
                   "failed-zero": "failed sensors (read 0 m)"}
    mean = curves.groupby(["corruption", "n_sensors", "model", "level"])["accuracy"].mean()
    fig = make_subplots(rows=1, cols=len(formats), shared_yaxes=True,
                        subplot_titles=[f"{n} sensors" for n in formats])
    visibility = []
    for corruption in corruptions:
        for column, n in enumerate(formats, start=1):
            for model in order:
                if (corruption, n, model) not in mean.index:
                    continue
                line = mean.loc[corruption, n, model]
                fig.add_trace(go.Scatter(
                    x=line.index, y=100 * line.to_numpy(), mode="lines+markers", name=model,
                    legendgroup=model, showlegend=column == 1, visible=corruption == corruptions[0],
                    line=dict(color=MODEL_COLORS.get(model, "#555555"), width=2,
                              dash="dash" if model in NETWORK_COLORS else "solid"),
                    marker=dict(size=5),
                    hovertemplate=f"{model}, {n} sensors: %{{y:.1f}}% at %{{x}}<extra></extra>"),
                    row=1, col=column)
                visibility.append(corruption)
    buttons = [dict(label=corruption, method="update",
                    args=[{"visible": [v == corruption for v in visibility]},
                          {"title": f"Accuracy under {corruption}",
                           **{f"xaxis{'' if k == 1 else k}.title.text":
                              axis_titles.get(corruption, "") for k in range(1, len(formats) + 1)}}])
               for corruption in corruptions]
    fig.update_layout(updatemenus=[dict(buttons=buttons, x=1.0, xanchor="right", y=1.18,
                                        yanchor="top")])
    fig.update_yaxes(title_text="test accuracy (%)", row=1, col=1)
    fig.update_xaxes(title_text=axis_titles.get(corruptions[0], ""))
    return _layout(fig, f"Accuracy under {corruptions[0]}", height=480)


def _walls_trace(room):
    points = np.vstack([np.asarray(room.vertices, dtype=float), room.vertices[0]])
    return go.Scatter(x=points[:, 0], y=points[:, 1], mode="lines", name="walls",
                      line=dict(color="#333333", width=3), hoverinfo="skip", showlegend=False)


def trajectory_figure(runs, title="Where each controller drove"):
    """Paths of simulated runs, coloured by action; a dropdown picks the controller.

    Parameters
    ----------
    runs : dict
        ``{label: SimulationResult}`` from :func:`wallfollow.simulation.simulate`,
        all in one room.

    Examples
    --------
    >>> from wallfollow import simulation
    >>> run = simulation.simulate(lambda f: np.zeros(len(f), int), 2, seconds=2)
    >>> len(trajectory_figure({"straight on": run}).data)  # walls, 4 actions, contacts
    6
    """
    labels = list(runs)
    room = runs[labels[0]].room
    fig = go.Figure([_walls_trace(room)])
    visibility = [None]
    for label in labels:
        run = runs[label]
        x, y = run.poses[:-1, 0], run.poses[:-1, 1]
        seconds = np.arange(len(run.actions)) / SAMPLING_RATE_HZ
        for code, action in enumerate(CLASSES):
            chosen = run.actions == code
            fig.add_trace(go.Scattergl(
                x=x[chosen], y=y[chosen], mode="markers", name=action, legendgroup=action,
                marker=dict(size=4, color=CLASS_COLORS[action]), visible=label == labels[0],
                showlegend=True, customdata=seconds[chosen],
                hovertemplate=f"{label}: {action} at t = %{{customdata:.1f}} s<extra></extra>"))
            visibility.append(label)
        contact = run.contact if run.contact is not None else np.zeros(len(run.actions), bool)
        fig.add_trace(go.Scatter(x=x[contact], y=y[contact], mode="markers", name="wall contact",
                                 marker=dict(size=10, symbol="x", color="black"),
                                 visible=label == labels[0]))
        visibility.append(label)

    def summary(label):
        return f"{label}: {runs[label].laps} laps, {runs[label].collisions} collisions"

    buttons = [dict(label=summary(label), method="update",
                    args=[{"visible": [v is None or v == label for v in visibility]}])
               for label in labels]
    fig.update_layout(updatemenus=[dict(buttons=buttons, x=1.0, xanchor="right", y=1.15,
                                        yanchor="top")])
    fig.update_yaxes(scaleanchor="x", scaleratio=1, title_text="y (m)")
    fig.update_xaxes(title_text="x (m)")
    return _layout(fig, title, height=560)


def run_animation_figure(run, label="", frame_seconds=1.0, trail_seconds=10.0):
    """One simulated run as an animation: the robot, its heading and the last few
    seconds of its path, with play and a time slider.

    Parameters
    ----------
    run : SimulationResult
    label : str
    frame_seconds : float, default 1
        Time between frames (the slider's step).
    trail_seconds : float, default 10

    Examples
    --------
    >>> from wallfollow import simulation
    >>> run = simulation.simulate(lambda f: np.zeros(len(f), int), 2, seconds=5)
    >>> len(run_animation_figure(run, "straight on").frames)
    5
    """
    from wallfollow.simulation import ROBOT_RADIUS

    step = max(1, int(round(frame_seconds * SAMPLING_RATE_HZ)))
    trail = int(round(trail_seconds * SAMPLING_RATE_HZ))
    angles = np.linspace(0, 2 * np.pi, 25)

    def traces(i):
        x, y, heading = run.poses[i]
        action = CLASSES[run.actions[min(i, len(run.actions) - 1)]]
        start = max(0, i - trail)
        return [go.Scatter(x=run.poses[start:i + 1, 0], y=run.poses[start:i + 1, 1], mode="lines",
                           line=dict(color="#888888", width=2), name="last seconds"),
                go.Scatter(x=x + ROBOT_RADIUS * np.cos(angles), y=y + ROBOT_RADIUS * np.sin(angles),
                           mode="lines", fill="toself", line=dict(color=CLASS_COLORS[action]),
                           name=action),
                go.Scatter(x=[x, x + 2 * ROBOT_RADIUS * np.cos(heading)],
                           y=[y, y + 2 * ROBOT_RADIUS * np.sin(heading)], mode="lines",
                           line=dict(color="black", width=3), name="heading")]

    moments = list(range(0, len(run.poses) - 1, step))
    fig = go.Figure(data=[_walls_trace(run.room)] + traces(0),
                    frames=[go.Frame(data=traces(i), traces=[1, 2, 3], name=str(i)) for i in moments])
    slider = dict(active=0, currentvalue=dict(prefix="t = ", suffix=" s"), pad=dict(t=40),
                  x=0.16, len=0.84, y=0.0, yanchor="top",
                  steps=[dict(method="animate", label=f"{i / SAMPLING_RATE_HZ:.0f}",
                              args=[[str(i)], dict(mode="immediate", frame=dict(duration=0,
                                                                                redraw=False),
                                                   transition=dict(duration=0))])
                         for i in moments])
    play = dict(type="buttons", showactive=False, direction="left", x=0.0, xanchor="left",
                y=0.0, yanchor="top", pad=dict(t=75),
                buttons=[dict(label="play", method="animate",
                              args=[None, dict(frame=dict(duration=100, redraw=False),
                                               fromcurrent=True, transition=dict(duration=0))]),
                         dict(label="pause", method="animate",
                              args=[[None], dict(mode="immediate", frame=dict(duration=0))])])
    bounds = np.asarray(run.room.vertices, dtype=float)
    fig.update_layout(sliders=[slider], updatemenus=[play], showlegend=False)
    fig.update_xaxes(range=[bounds[:, 0].min() - 0.3, bounds[:, 0].max() + 0.3], title_text="x (m)")
    fig.update_yaxes(range=[bounds[:, 1].min() - 0.3, bounds[:, 1].max() + 0.3], scaleanchor="x",
                     scaleratio=1, title_text="y (m)")
    return _layout(fig, f"{label} driving (colour: the action it chose)", height=600)
