"""The resolution study: its rows, its resumption, and what it refuses."""

import csv

import pytest

from metrics.resolution_study import COLUMNS, resolution_study


def test_a_row_is_written_and_not_measured_again(shared_meshes, tmp_path):
    out = tmp_path / "resolution.csv"
    lines = []
    rows = resolution_study([0], out, q=1, variants=("sdf",), log=lines.append)
    assert len(rows) == 1 and len(lines) == 1 and "29,170 facets" in lines[0]
    with out.open() as handle:
        written = list(csv.DictReader(handle))
    assert tuple(written[0]) == COLUMNS and written[0]["facets"] == "29170"
    # With the reference's seeds the rays repeat, so only the noise moves δ_SDF: R is below
    # both the floor (another seed set, no noise) and R with independent seeds.
    row = written[0]
    assert 0 < float(row["r_shared"]) < float(row["r_floor"]) < float(row["r_independent"])
    again = resolution_study([0], out, q=1, variants=("sdf",), log=lines.append)
    assert len(again) == 1 and len(lines) == 1


def test_k_held_needs_the_t_row_of_the_first_level(shared_meshes, tmp_path):
    with pytest.raises(ValueError, match="needs the 't' row of level 0"):
        resolution_study([0], tmp_path / "r.csv", q=1, variants=("t, k held",))


def test_an_unknown_variant_is_refused(tmp_path):
    with pytest.raises(ValueError, match="unknown variants"):
        resolution_study([0], tmp_path / "r.csv", variants=("sdf", "median"))


@pytest.mark.parametrize("arguments", [["--q", "0"], ["--noise", "-1"], ["--levels", "2", "1"]])
def test_the_command_refuses_bad_arguments_in_one_line(arguments, tmp_path, capsys):
    from metrics.resolution_study import main

    with pytest.raises(SystemExit) as exit_:
        main([str(tmp_path / "r.csv"), *arguments])
    assert exit_.value.code == 2 and "error: --" in capsys.readouterr().err
    assert not (tmp_path / "r.csv").exists()
