"""A result damaged or changed after its step wrote it is one line naming the file."""

import json

import numpy as np
import pandas as pd
import pytest

from metrics._table import load_runs, write_table
from pipeline import file_sha256
from pipeline.read_array import read_array
from pipeline.read_table import read_table


def _runs(tmp_path):
    runs = tmp_path / "t.npy"
    np.save(runs, np.arange(12.0).reshape(3, 4))
    (tmp_path / "t.json").write_text(json.dumps({"runs_sha256": file_sha256(runs)}))
    return runs


def test_intact_runs_read_back(tmp_path):
    assert load_runs(_runs(tmp_path)).shape == (3, 4)


def test_truncated_runs_are_one_line_naming_the_file(tmp_path):
    runs = _runs(tmp_path)
    runs.write_bytes(runs.read_bytes()[:100])
    with pytest.raises(ValueError, match="SHA-256 differs") as error:
        load_runs(runs)
    assert str(runs) in str(error.value) and len(str(error.value).splitlines()) == 1
    (tmp_path / "t.json").unlink()  # no record: the reader still names the file in one line
    with pytest.raises(ValueError, match="not a readable .npy array") as error:
        read_array(runs)
    assert str(runs) in str(error.value) and len(str(error.value).splitlines()) == 1


def test_runs_rewritten_with_other_values_are_refused(tmp_path):
    runs = _runs(tmp_path)
    np.save(runs, np.zeros((3, 4)))  # a valid .npy, not the one the estimate wrote
    with pytest.raises(ValueError, match="changed or damaged after the run"):
        load_runs(runs)


def test_a_hand_edited_table_is_refused(tmp_path):
    path = tmp_path / "accuracy.csv"
    write_table([{"mesh": "sphere", "value": 0.25}], ["mesh", "value"], path)
    assert read_table(path)["value"].tolist() == [0.25]
    path.write_text(path.read_text().replace("0.25", "0.05"))
    with pytest.raises(ValueError, match="accuracy.csv: its bytes are not those its step wrote"):
        read_table(path)


def test_a_table_without_a_needed_column_or_unreadable_is_one_line(tmp_path):
    path = tmp_path / "t.csv"
    pd.DataFrame({"mesh": ["a"]}).to_csv(path, index=False)
    with pytest.raises(ValueError, match="has no column value"):
        read_table(path, columns=["mesh", "value"])
    path.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(ValueError, match="not a readable CSV table"):
        read_table(path)


def test_a_full_disk_is_named_where_numpy_says_only_how_much_it_wrote(tmp_path, monkeypatch):
    import collections
    import errno
    import importlib

    from pipeline import atomic_output

    module = importlib.import_module("pipeline.atomic_output")

    full = collections.namedtuple("usage", "total used free")(100, 100, 0)
    monkeypatch.setattr(module.shutil, "disk_usage", lambda path: full)
    with pytest.raises(OSError) as error, atomic_output(tmp_path / "runs.npy"):
        raise OSError("6240 requested and 4592 written")  # numpy's words on a short write
    assert error.value.errno == errno.ENOSPC
    assert "No space left on device" in str(error.value) and "runs.npy" in str(error.value)
    assert list(tmp_path.iterdir()) == []  # nothing half-written left behind
