"""Verified loaders for UCI's Wall-Following Robot Navigation data.

The data (UCI dataset 194, CC BY 4.0) are three comma-separated files of the
same 5456 time steps, recorded at 9 Hz while a SCITOS G5 robot followed the
walls of a room clockwise for four rounds:

``sensor_readings_24.data``
    the 24 ultrasound readings ``US1`` .. ``US24`` and the action;
``sensor_readings_4.data``
    four "simplified distances" ``SD_front``, ``SD_left``, ``SD_right``,
    ``SD_back`` and the action;
``sensor_readings_2.data``
    ``SD_front``, ``SD_left`` and the action.

Where the files are looked for, in this order: the ``data_home`` argument,
the ``WALLFOLLOW_DATA`` environment variable, and the download cache
(``data/`` in a source checkout, else the user's cache folder). Files that are
missing from the download cache are downloaded from UCI with :mod:`pooch`.
Every file is verified before it is used: the 24- and 4-sensor files by their
published SHA-256, the 2-sensor file (which has no published checksum) by
content against the 4-sensor file. Any problem raises :class:`DataError`.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = [
    "CLASSES",
    "DATA_FILES",
    "DataError",
    "FEATURE_NAMES",
    "SAMPLING_RATE_HZ",
    "SENSOR_FORMATS",
    "data_checksum",
    "default_data_home",
    "fetch",
    "SIMPLIFIED_ARCS",
    "find_simplified_arcs",
    "load",
    "simplify",
]

#: The four actions, in the fixed order used by every table and figure.
CLASSES = ("Move-Forward", "Slight-Right-Turn", "Sharp-Right-Turn", "Slight-Left-Turn")

#: The three formats of the dataset, by number of input columns.
SENSOR_FORMATS = (24, 4, 2)

#: Samples per second of the recording.
SAMPLING_RATE_HZ = 9

#: Column names of each format.
FEATURE_NAMES = {
    24: tuple(f"US{i}" for i in range(1, 25)),
    4: ("SD_front", "SD_left", "SD_right", "SD_back"),
    2: ("SD_front", "SD_left"),
}

#: File name and published SHA-256 (``None`` where none is published).
DATA_FILES = {
    24: ("sensor_readings_24.data",
         "6e9728dedef8b35e31ba0be11aea85aa53bd248ab33652777df81b95a4cc8c00"),
    4: ("sensor_readings_4.data",
        "3e2f8ec98af5cc66d31b120222f92c0fbfd5033bbc78e50f8edf74f2e236c9ee"),
    2: ("sensor_readings_2.data", None),
}

ARCHIVE_URL = ("https://archive.ics.uci.edu/static/public/194/"
               "wall+following+robot+navigation+data.zip")
FILE_BASE_URL = "https://archive.ics.uci.edu/ml/machine-learning-databases/00194/"

_ENV_VAR = "WALLFOLLOW_DATA"


class DataError(Exception):
    """A data file is missing, corrupted or malformed.

    The message names the file (and, for a malformed row, its line number),
    what was found and what was expected.

    Examples
    --------
    >>> isinstance(DataError("bad line"), Exception)
    True
    """


def _check_format(n_sensors):
    if n_sensors not in SENSOR_FORMATS:
        raise ValueError(
            f"n_sensors={n_sensors!r} is not a format of this dataset; "
            f"allowed values: {', '.join(map(str, SENSOR_FORMATS))}")


def default_data_home():
    """Return the download cache folder.

    ``data/`` beside the package in a source checkout (it is git-ignored
    there), else ``wallfollow`` in the user's cache folder.

    Examples
    --------
    >>> default_data_home().name in {"data", "wallfollow"}
    True
    """
    checkout = Path(__file__).resolve().parent.parent
    if (checkout / "pyproject.toml").is_file() and (checkout / "data").is_dir():
        return checkout / "data"
    import pooch

    return Path(pooch.os_cache("wallfollow"))


def _sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _verify_checksum(path, expected):
    actual = _sha256(path)
    if actual != expected:
        raise DataError(
            f"{path}: SHA-256 mismatch: expected {expected}, got {actual}. "
            "The file is corrupted or is not the official UCI file.")


def _parse(path, n_sensors):
    """Parse one data file strictly; return (values, labels)."""
    names = FEATURE_NAMES[n_sensors]
    n_fields = len(names) + 1
    try:
        text = Path(path).read_bytes().decode("ascii")
    except UnicodeDecodeError as error:
        raise DataError(f"{path}: not an ASCII text file ({error})") from None
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()  # the newline that ends the last row
    values = np.empty((len(lines), len(names)), dtype=np.float64)
    labels = []
    allowed = set(CLASSES)
    for number, line in enumerate(lines, start=1):
        fields = line.rstrip("\r").split(",")
        if len(fields) != n_fields:
            raise DataError(
                f"{path}, line {number}: expected {n_fields} comma-separated fields "
                f"({len(names)} readings and a class label), found {len(fields)}: {line!r}")
        for column, field in enumerate(fields[:-1]):
            try:
                value = float(field)
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                what = "missing value" if field.strip() in {"", "?", "nan", "NaN", "NA"} else "not a finite number"
                raise DataError(
                    f"{path}, line {number}, column {column + 1} ({names[column]}): "
                    f"{what}: {field!r}")
            values[number - 1, column] = value
        label = fields[-1].strip()
        if label not in allowed:
            raise DataError(
                f"{path}, line {number}: unknown class label {label!r}; "
                f"allowed labels: {', '.join(CLASSES)}")
        labels.append(label)
    if not labels:
        raise DataError(f"{path}: the file holds no rows")
    return values, labels


def _to_frame(values, labels, n_sensors):
    index = pd.RangeIndex(len(labels), name="sample")
    X = pd.DataFrame(values, columns=list(FEATURE_NAMES[n_sensors]), index=index)
    y = pd.Series(pd.Categorical(labels, categories=list(CLASSES)), index=index, name="action")
    return X, y


@dataclass
class _Attempt:
    source: str
    error: str


def _extract_by_name(bundle, names, folder, scratch):
    """Extract members of an open zip whose file name is in ``names`` into ``folder``.

    Members are looked up by file name, whatever folders the archive has;
    zips nested inside the archive are searched too. Returns the names found.
    """
    found = set()
    for info in bundle.infolist():
        name = Path(info.filename).name
        if info.is_dir():
            continue
        if name in names and name not in found:
            temporary = Path(scratch) / (name + ".part")
            with bundle.open(info) as source, open(temporary, "wb") as target:
                shutil.copyfileobj(source, target)
            os.replace(temporary, Path(folder) / name)
            found.add(name)
        elif name.endswith(".zip"):
            inner = Path(scratch) / f"nested-{len(found)}-{name}"
            with bundle.open(info) as source, open(inner, "wb") as target:
                shutil.copyfileobj(source, target)
            with zipfile.ZipFile(inner) as nested:
                found |= _extract_by_name(nested, set(names) - found, folder, scratch)
    return found


def _download_archive(folder, names, archive_url):
    """Download the archive and extract the named members into ``folder``.

    The archive has no published checksum: the callers verify each extracted
    file and delete it when it fails.
    """
    import pooch

    with tempfile.TemporaryDirectory(dir=folder, prefix=".download-") as scratch:
        archive = pooch.retrieve(archive_url, known_hash=None, fname="archive.zip",
                                 path=scratch, progressbar=False)
        try:
            with zipfile.ZipFile(archive) as bundle:
                _extract_by_name(bundle, set(names), folder, scratch)
        except (zipfile.BadZipFile, EOFError) as error:
            raise DataError(f"{archive_url}: the downloaded archive is not a readable zip "
                            f"file ({error}); it was deleted") from None


def _download_file(folder, name, expected, base_url):
    """Download one file by its per-file URL, verified by pooch when a hash is known."""
    import pooch

    with tempfile.TemporaryDirectory(dir=folder, prefix=".download-") as scratch:
        try:
            path = pooch.retrieve(base_url + name,
                                  known_hash=None if expected is None else f"sha256:{expected}",
                                  fname=name, path=scratch, progressbar=False)
        except ValueError as error:  # pooch's hash mismatch
            raise DataError(f"{base_url + name}: {error}") from None
        os.replace(path, folder / name)


def _check_against_four(path, values, labels, reference_path):
    """Check the 2-sensor file's rows against the 4-sensor file's first two columns."""
    reference, reference_labels = _parse(reference_path, 4)
    if len(labels) != len(reference_labels):
        raise DataError(f"{path}: {len(labels)} rows, but {reference_path} has "
                        f"{len(reference_labels)}; the files must hold the same time steps")
    differs = np.flatnonzero((values != reference[:, :2]).any(axis=1)
                             | (np.asarray(labels) != np.asarray(reference_labels)))
    if differs.size:
        line = int(differs[0])
        raise DataError(
            f"{path}, line {line + 1}: {values[line].tolist()} {labels[line]!r} differs from "
            f"SD_front, SD_left and class of {reference_path} at that line "
            f"({reference[line, :2].tolist()} {reference_labels[line]!r}); "
            f"{differs.size} rows differ in all")


def _verify_download(path, n_sensors, folder):
    """Verify a freshly downloaded file; delete it (and raise) when it fails."""
    name, expected = DATA_FILES[n_sensors]
    try:
        if expected is not None:
            _verify_checksum(path, expected)
        else:
            values, labels = _parse(path, n_sensors)
            _check_against_four(path, values, labels, fetch(4, data_home=folder))
    except DataError:
        path.unlink(missing_ok=True)
        raise


def fetch(n_sensors=24, *, data_home=None, archive_url=None, file_base_url=None):
    """Return the verified path of one format's data file, downloading it if needed.

    Parameters
    ----------
    n_sensors : {24, 4, 2}
        Which format.
    data_home : str or Path, optional
        Folder holding the files. Default: ``$WALLFOLLOW_DATA`` if set (such a
        folder is only read, never downloaded into), else
        :func:`default_data_home`.
    archive_url, file_base_url : str, optional
        Where to download from (UCI's archive, then its per-file URLs).

    Returns
    -------
    pathlib.Path

    Raises
    ------
    DataError
        The file is missing and cannot be downloaded, or fails verification.
        A file that fails verification after a download is deleted.

    Examples
    --------
    >>> fetch(4).name
    'sensor_readings_4.data'
    """
    _check_format(n_sensors)
    if n_sensors == 2:  # verified against the 4-sensor file, so that one comes first
        fetch(4, data_home=data_home, archive_url=archive_url, file_base_url=file_base_url)
    read_only = data_home is None and os.environ.get(_ENV_VAR)
    folder = Path(data_home if data_home is not None else (read_only or default_data_home()))
    name, expected = DATA_FILES[n_sensors]
    path = folder / name
    if path.is_file():
        if expected is not None:
            _verify_checksum(path, expected)
        return path
    if read_only:
        raise DataError(
            f"{path} does not exist: {_ENV_VAR}={read_only!r} must name a folder holding "
            f"{', '.join(f for f, _ in DATA_FILES.values())}")
    folder.mkdir(parents=True, exist_ok=True)
    attempts = []
    wanted = [DATA_FILES[n][0] for n in SENSOR_FORMATS]
    for source, download in (
            (archive_url or ARCHIVE_URL,
             lambda: _download_archive(folder, wanted, archive_url or ARCHIVE_URL)),
            ((file_base_url or FILE_BASE_URL) + name,
             lambda: _download_file(folder, name, expected, file_base_url or FILE_BASE_URL))):
        try:
            download()
            # the archive holds every format: verify all it brought, keep none that fails
            for other in SENSOR_FORMATS:
                other_path = folder / DATA_FILES[other][0]
                if other != n_sensors and other_path.is_file() and DATA_FILES[other][1]:
                    try:
                        _verify_download(other_path, other, folder)
                    except DataError:
                        pass
            if not path.is_file():
                raise DataError(f"{source}: no member named {name}")
            _verify_download(path, n_sensors, folder)
            return path
        except DataError as error:
            attempts.append(_Attempt(source, str(error)))
        except Exception as error:  # network errors from requests, HTTP errors
            attempts.append(_Attempt(source, f"{type(error).__name__}: {error}"))
    tried = "\n".join(f"  - {a.source}: {a.error}" for a in attempts)
    raise DataError(
        f"{name} is not in {folder} and could not be downloaded:\n{tried}\n"
        f"Without network access, set {_ENV_VAR} to a folder holding a copy of the files "
        f"(e.g. export {_ENV_VAR}=/path/to/wall-following).")


def data_checksum(n_sensors=24, *, data_home=None):
    """SHA-256 of a format's data file (after verification), for cache keys.

    Examples
    --------
    >>> data_checksum(24)[:12]
    '6e9728dedef8'
    """
    return _sha256(fetch(n_sensors, data_home=data_home))


def load(n_sensors=24, *, data_home=None):
    """Load one format of the dataset as ``(X, y)``.

    Parameters
    ----------
    n_sensors : {24, 4, 2}, default 24
        ``24``: the raw readings ``US1`` .. ``US24``; ``4``: ``SD_front``,
        ``SD_left``, ``SD_right``, ``SD_back``; ``2``: ``SD_front``, ``SD_left``.
    data_home : str or Path, optional
        Folder holding the files; see :func:`fetch`.

    Returns
    -------
    X : pandas.DataFrame
        One row per sample, in time order (index ``sample``, 0 .. 5455), readings in metres.
    y : pandas.Series
        The action, categorical with categories :data:`CLASSES` in that order.

    Raises
    ------
    DataError
        A file is missing, fails its checksum, has a malformed row (the
        message names file and line) or, for the 2-sensor file, differs from
        the 4-sensor file's front and left columns.

    Examples
    --------
    >>> X, y = load(2)
    >>> X.shape
    (5456, 2)
    >>> list(X.columns)
    ['SD_front', 'SD_left']
    >>> y.value_counts()["Move-Forward"]
    np.int64(2205)
    """
    _check_format(n_sensors)
    path = fetch(n_sensors, data_home=data_home)
    values, labels = _parse(path, n_sensors)
    if n_sensors == 2:
        # No checksum is published for this file: check it by content instead.
        _check_against_four(path, values, labels, fetch(4, data_home=data_home))
    return _to_frame(values, labels, n_sensors)


def find_simplified_arcs(raw, simplified, max_width=12):
    """Find which raw sensors' minimum reproduces each simplified distance.

    For every column of ``simplified`` and every arc of consecutive raw
    sensors (wrapping from ``US24`` to ``US1``) of 1 to ``max_width``
    sensors, compute the share of rows where the minimum over the arc equals
    the column exactly. Return, per column, the widest arc that matches every
    row (or the best-matching arc when none matches every row).

    Parameters
    ----------
    raw : pandas.DataFrame
        The 24-sensor readings (columns ``US1`` .. ``US24``).
    simplified : pandas.DataFrame
        The simplified distances, same rows.
    max_width : int, default 12

    Returns
    -------
    pandas.DataFrame
        One row per simplified column: ``sensors`` (tuple of column names),
        ``first``, ``last``, ``width``, ``match`` (fraction of equal rows),
        ``narrowest_exact_width``.

    Examples
    --------
    >>> raw, _ = load(24)
    >>> four, _ = load(4)
    >>> arcs = find_simplified_arcs(raw, four)
    >>> arcs.loc["SD_back", "match"]
    np.float64(1.0)
    """
    readings = raw.to_numpy()
    n = readings.shape[1]
    rows = []
    for column in simplified.columns:
        target = simplified[column].to_numpy()
        candidates = []
        for first in range(n):
            for width in range(1, max_width + 1):
                arc = [(first + k) % n for k in range(width)]
                share = float(np.mean(readings[:, arc].min(axis=1) == target))
                candidates.append((share, width, first, arc))
        best = max(candidates, key=lambda c: (c[0], c[1]))
        exact = [c for c in candidates if c[0] == 1.0]
        rows.append({
            "column": column,
            "sensors": tuple(raw.columns[i] for i in best[3]),
            "first": raw.columns[best[3][0]],
            "last": raw.columns[best[3][-1]],
            "width": best[1],
            "match": np.float64(best[0]),
            "narrowest_exact_width": min((c[1] for c in exact), default=None),
        })
    return pd.DataFrame(rows).set_index("column")


#: The raw sensors whose minimum is each simplified distance, as
#: :func:`find_simplified_arcs` finds them in the data (exact on every row).
SIMPLIFIED_ARCS = {
    "SD_front": ("US11", "US12", "US13", "US14", "US15"),
    "SD_left": ("US18", "US19", "US20"),
    "SD_right": ("US5", "US6", "US7", "US8", "US9"),
    "SD_back": ("US23", "US24"),
}


def simplify(raw, n_sensors):
    """The simplified distances of raw 24-sensor readings, through :data:`SIMPLIFIED_ARCS`.

    This is how the 4- and 2-sensor features of readings that the dataset does not
    contain (noisy, failed or simulated sensors) are made.

    Parameters
    ----------
    raw : array-like of shape (n_samples, 24)
        Readings in ``US1`` .. ``US24`` order (a DataFrame or an array).
    n_sensors : {24, 4, 2}
        The format wanted; 24 returns the readings unchanged.

    Returns
    -------
    ndarray of shape (n_samples, n_sensors)
        Columns in :data:`FEATURE_NAMES` ``[n_sensors]`` order.

    Examples
    --------
    >>> raw, _ = load(24)
    >>> four, _ = load(4)
    >>> bool((simplify(raw, 4) == four.to_numpy()).all())
    True
    """
    if n_sensors not in SENSOR_FORMATS:
        raise ValueError(f"n_sensors={n_sensors!r}; allowed values: "
                         f"{', '.join(map(str, SENSOR_FORMATS))}")
    readings = np.asarray(raw, dtype=float)
    if readings.ndim != 2 or readings.shape[1] != 24:
        raise ValueError(f"raw readings of shape {readings.shape}: expected (n_samples, 24), "
                         "columns US1 .. US24")
    if n_sensors == 24:
        return readings
    position = {name: i for i, name in enumerate(FEATURE_NAMES[24])}
    return np.column_stack([readings[:, [position[s] for s in SIMPLIFIED_ARCS[name]]].min(axis=1)
                            for name in FEATURE_NAMES[n_sensors]])
