"""Writing the workflow's tables: long form, deterministic text, atomic."""

import json

import numpy as np
import pandas as pd

from pipeline import atomic_output, record_sha256
from pipeline.read_array import read_array

#: Enough digits to tell any two different runs apart, few enough to stay readable.
FLOAT_FORMAT = "%.10g"


def write_table(rows, columns, path):
    """Write ``rows`` (dicts) as CSV with ``columns`` in that order; NaN is an empty cell."""
    frame = pd.DataFrame(list(rows), columns=columns)
    with atomic_output(path) as temporary:
        frame.to_csv(temporary, index=False, float_format=FLOAT_FORMAT)
    record_sha256(path)  # its readers refuse a table changed after this step (read_table)
    print(f"{len(frame)} rows -> {path}")
    return frame


def level_value(level):
    """The level of a row as a float (NaN for an undistorted reference)."""
    return np.nan if level in (None, "") else float(level)


def load_runs(path):
    """A ``(q, nf)`` runs array written by the estimate step, checked against the SHA-256 its
    info JSON (beside it) records."""
    runs = read_array(path)
    if runs.ndim != 2:
        raise ValueError(f"{path}: expected a (q, nf) array, got shape {runs.shape}")
    return runs


def load_json(path):
    """The object of a JSON file (an estimate or segmentation job's ``info``)."""
    try:
        with open(path) as handle:
            return json.load(handle)
    except ValueError as error:
        raise ValueError(f"{path}: not a readable JSON file ({error}); delete it and rerun "
                         "to compute it again") from None


def key_columns(row):
    """The ``mesh, distortion, level, method`` columns of the table row of a workflow row."""
    return {"mesh": row["mesh"], "distortion": row["distortion"],
            "level": level_value(row["level"]), "method": row["method"]}


def metric_columns(metric):
    """The ``value, left_out, facets`` columns of a :class:`metrics.result.Metric`."""
    return {"value": metric.global_value, "left_out": metric.left_out, "facets": metric.facets}


def tabulate(rows, columns, out, values):
    """Write a step's table: one row per workflow row, its key columns and ``values(row)``.

    Parameters
    ----------
    rows : iterable of dict
        The workflow rows, each with ``mesh, distortion, level, method`` (:func:`key_columns`).
    columns : list of str
        The table's columns, in order.
    out : str or Path
    values : callable
        ``values(row) -> dict``: the table row's other columns, computed from the row's files.

    Returns
    -------
    pandas.DataFrame
        The table as written.
    """
    return write_table(({**key_columns(row), **values(row)} for row in rows), columns, out)
