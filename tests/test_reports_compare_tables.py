"""compare_tables: identical runs say so; every moved cell is found with its size."""

import numpy as np
import pandas as pd
import pytest

from reports.compare_tables import compare_tables, format_comparison, main


def _run(folder, accuracy, extra=None):
    tables = folder / "results" / "tables"
    tables.mkdir(parents=True)
    pd.DataFrame(accuracy).to_csv(tables / "accuracy.csv", index=False)
    pd.DataFrame({"mesh": ["x"], "seconds": [np.random.rand()]}).to_csv(tables / "runtime.csv", index=False)
    if extra is not None:
        pd.DataFrame(extra).to_csv(tables / "meshes.csv", index=False)
    return folder


ROWS = {"mesh": ["sphere", "figure", "figure"], "level": [np.nan, 40.0, 40.0],
        "method": ["t", "t", "t"], "value": [0.5, 0.118, 0.2], "facets": [1740, 4456, 4456]}


def test_identical_runs_are_identical_and_timings_are_not_compared(tmp_path):
    a, b = _run(tmp_path / "a", ROWS), _run(tmp_path / "b", ROWS)
    summary, changes = compare_tables(a, b)
    assert list(summary["table"]) == ["accuracy.csv"] and len(changes) == 0
    assert format_comparison(summary, changes) == "accuracy.csv: identical (3 rows)"


def test_each_changed_cell_with_its_row_and_relative_change(tmp_path):
    moved = dict(ROWS, value=[0.5, 0.119, 0.2], facets=[1740, 4502, 4456])
    a = _run(tmp_path / "a", ROWS)
    b = _run(tmp_path / "b", moved, extra={"mesh": ["figure"], "facets": [4502]})
    summary, changes = compare_tables(a, b / "results" / "tables")
    row = summary.set_index("table").loc["accuracy.csv"]
    # rows that repeat their identity are matched in order: the second figure row is "#1"
    assert row["rows_changed"] == 1 and row["cells_changed"] == 2
    assert set(changes["row"]) == {"figure/40.0/t"}
    facets = changes[changes["column"] == "facets"].iloc[0]
    assert facets["before"] == 4456 and facets["after"] == 4502
    assert facets["relative_change"] == pytest.approx(46 / 4502)
    value = changes[changes["column"] == "value"].iloc[0]
    assert value["relative_change"] == pytest.approx(0.001 / 0.119)
    text = format_comparison(summary, changes)
    assert "accuracy.csv: 1 of 3 rows change (2 cells), largest relative change 0.0102" in text
    assert "figure/40.0/t value: 0.118 -> 0.119" in text
    assert "meshes.csv: only in the second run" in text


def test_rows_present_in_one_run_only_and_a_value_that_vanished(tmp_path):
    fewer = {k: v[:2] for k, v in ROWS.items()}
    fewer["value"] = [0.5, np.nan]
    summary, _ = compare_tables(_run(tmp_path / "a", ROWS), _run(tmp_path / "b", fewer))
    row = summary.iloc[0]
    assert row["rows_only_before"] == 1 and row["rows_only_after"] == 0
    assert row["largest_relative_change"] == np.inf


def test_a_folder_without_tables_is_one_line(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main([str(tmp_path / "empty"), str(tmp_path / "empty")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "holds no CSV table" in err and "\n" not in err
