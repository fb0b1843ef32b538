"""Which tables of two runs differ, and by how much: ``python -m reports.compare_tables A B``.

Two runs of the same config under the same lock give identical tables (``runtime.csv`` aside);
this names what moved when they do not: another library version (the drift check,
``.ci/drift-check``), another machine, or a change of code.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

#: Tables that hold timings or other facts of the machine, never compared.
NOT_COMPARED = ("runtime.csv",)


def compare_tables(before, after):
    """Cell-by-cell differences between the tables of two runs.

    Rows are matched by their text columns and ``level`` (the row's identity: mesh,
    distortion, level, method, ...), in order where those repeat; every other numeric column
    is a value.

    Parameters
    ----------
    before, after : str or Path
        A run's folder (holding ``results/tables``) or a tables folder itself.

    Returns
    -------
    summary : pandas.DataFrame
        One row per table of either run: ``table``, ``rows_before``, ``rows_after``,
        ``rows_only_before``, ``rows_only_after``, ``rows_changed``, ``cells_changed``,
        ``largest_relative_change`` (``|b - a| / max(|a|, |b|)``, 0 for identical tables).
    changes : pandas.DataFrame
        One row per changed numeric cell: ``table``, ``row`` (the identity, joined by ``/``),
        ``column``, ``before``, ``after``, ``relative_change``; largest first.

    Raises
    ------
    ValueError
        If either folder holds no CSV table.
    """
    before, after = _tables_folder(before), _tables_folder(after)
    names = sorted({p.name for p in before.glob("*.csv")} | {p.name for p in after.glob("*.csv")})
    summaries, changes = [], []
    for name in names:
        if name in NOT_COMPARED:
            continue
        a = _read(before / name)
        b = _read(after / name)
        summary, changed = _compare(name, a, b)
        summaries.append(summary)
        changes.append(changed)
    changes = pd.concat(changes, ignore_index=True) if changes else pd.DataFrame()
    if len(changes):
        changes = changes.sort_values("relative_change", ascending=False, kind="stable")
    return pd.DataFrame(summaries), changes.reset_index(drop=True)


def _tables_folder(folder):
    folder = Path(folder)
    if (folder / "results" / "tables").is_dir():
        folder = folder / "results" / "tables"
    if not any(folder.glob("*.csv")):
        raise ValueError(f"{folder} holds no CSV table: give a run's folder (with "
                         "results/tables) or a tables folder")
    return folder


def _read(path):
    return pd.read_csv(path) if path.is_file() else None


def _identity(frame):
    """Key columns (text, and the distortion level), and the values (every other number)."""
    keys = [c for c in frame.columns
            if c == "level" or not pd.api.types.is_numeric_dtype(frame[c])]
    values = [c for c in frame.columns if c not in keys and pd.api.types.is_numeric_dtype(frame[c])]
    return keys, values


def _keyed(frame, keys):
    text = frame[keys].apply(lambda column: column.map(lambda v: "" if pd.isna(v) else str(v)))
    labels = text.agg("/".join, axis=1) if keys else pd.Series([""] * len(frame), index=frame.index)
    occurrence = labels.groupby(labels).cumcount().astype(str)
    return frame.set_index(labels + np.where(occurrence == "0", "", "#" + occurrence))


def _compare(name, a, b):
    empty = pd.DataFrame(columns=["table", "row", "column", "before", "after", "relative_change"])
    summary = {"table": name, "rows_before": 0 if a is None else len(a),
               "rows_after": 0 if b is None else len(b), "rows_only_before": 0,
               "rows_only_after": 0, "rows_changed": 0, "cells_changed": 0,
               "largest_relative_change": 0.0}
    if a is None or b is None:
        summary["rows_only_before"], summary["rows_only_after"] = summary["rows_before"], summary["rows_after"]
        summary["largest_relative_change"] = np.nan
        return summary, empty
    keys, values = _identity(a)
    values = [c for c in values if c in b.columns]
    keys = [c for c in keys if c in b.columns]
    a, b = _keyed(a, keys), _keyed(b, keys)
    common = a.index.intersection(b.index, sort=False)
    summary["rows_only_before"] = len(a.index.difference(b.index))
    summary["rows_only_after"] = len(b.index.difference(a.index))
    x = a.loc[common, values].apply(pd.to_numeric, errors="coerce").to_numpy(float)
    y = b.loc[common, values].apply(pd.to_numeric, errors="coerce").to_numpy(float)
    both_nan = np.isnan(x) & np.isnan(y)
    differs = ~both_nan & ~(x == y)
    scale = np.maximum(np.abs(x), np.abs(y))
    with np.errstate(invalid="ignore", divide="ignore"):
        relative = np.where(differs, np.abs(y - x) / np.where(scale > 0, scale, 1.0), 0.0)
    relative = np.where(differs & np.isnan(relative), np.inf, relative)  # a value appeared or vanished
    rows, columns = np.nonzero(differs)
    summary["rows_changed"] = len(np.unique(rows))
    summary["cells_changed"] = len(rows)
    summary["largest_relative_change"] = float(relative.max()) if relative.size else 0.0
    changed = pd.DataFrame({"table": name, "row": common[rows], "column": np.asarray(values)[columns],
                            "before": x[rows, columns], "after": y[rows, columns],
                            "relative_change": relative[rows, columns]})
    return summary, changed if len(changed) else empty


def format_comparison(summary, changes, top=5):
    """The comparison as text: a line per table, then its ``top`` largest changes."""
    lines = []
    for row in summary.itertuples(index=False):
        if row.rows_before == 0 or row.rows_after == 0:
            lines.append(f"{row.table}: only in {'the second' if row.rows_after else 'the first'} run")
            continue
        extra = []
        if row.rows_only_before or row.rows_only_after:
            extra.append(f"{row.rows_only_before} rows only before, {row.rows_only_after} only after")
        if row.cells_changed == 0 and not extra:
            lines.append(f"{row.table}: identical ({row.rows_before} rows)")
            continue
        if row.cells_changed:
            extra.insert(0, f"{row.rows_changed} of {row.rows_before} rows change "
                            f"({row.cells_changed} cells), largest relative change "
                            f"{row.largest_relative_change:.3g}")
        lines.append(f"{row.table}: " + "; ".join(extra))
        for change in changes[changes["table"] == row.table].head(top).itertuples(index=False):
            lines.append(f"    {change.row} {change.column}: {change.before:.6g} -> "
                         f"{change.after:.6g} ({change.relative_change:.3g})")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m reports.compare_tables",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("before", help="a run's folder (with results/tables) or a tables folder")
    parser.add_argument("after", help="the same, for the other run")
    parser.add_argument("--top", type=int, default=5, help="changes listed per table (5)")
    args = parser.parse_args(argv)
    try:
        summary, changes = compare_tables(args.before, args.after)
    except (ValueError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(format_comparison(summary, changes, top=args.top))
    return 0


if __name__ == "__main__":
    sys.exit(main())
