"""The ablation table: robustness, floor and accuracy rows from hand-made runs."""

import numpy as np
import pandas as pd
import pytest

from metrics.ablation_table import ablation_table


def _save(path, array):
    np.save(path, np.asarray(array, dtype=np.float64))
    return str(path)


def test_rows_of_every_experiment_carry_hand_computed_values(tmp_path):
    reference = _save(tmp_path / "ref.npy", [[2.0, 4.0], [2.0, 4.0]])     # mu = [2, 4]
    distorted = _save(tmp_path / "dist.npy", [[3.0, 2.0], [3.0, 2.0]])    # mu' = [3, 2]
    floor = _save(tmp_path / "floor.npy", [[2.2, 4.0], [2.2, 4.0]])       # mu'' = [2.2, 4]
    coarse = _save(tmp_path / "coarse.npy", [[1.0]])                      # one facet
    np.save(tmp_path / "map.npy", np.array([0, 0], dtype=np.int64))
    mapping = str(tmp_path / "map.npy")
    truth = _save(tmp_path / "truth.npy", [2.5, 5.0])
    rows = [
        {"mesh": "m", "distortion": "noise", "level": "0.01", "method": "t_v",
         "seeds": "independent", "reference": reference, "distorted": distorted, "mapping": None},
        {"mesh": "m", "distortion": "simplification", "level": "0.5", "method": "t",
         "seeds": "independent", "reference": reference, "distorted": coarse, "mapping": mapping},
        {"mesh": "m", "distortion": "floor", "level": "", "method": "t_v", "seeds": "independent",
         "reference": reference, "distorted": floor, "mapping": None},
        {"mesh": "m", "distortion": "none", "level": "", "method": "t_v", "seeds": "",
         "reference": reference, "truth": truth},
    ]
    out = tmp_path / "ablation.csv"
    ablation_table(rows, {"t": "t", "t_v": "t"}, out)
    table = pd.read_csv(out)
    assert list(table["experiment"]) == ["robustness", "robustness", "floor", "accuracy"]
    assert list(table["base"]) == ["t"] * 4
    # |3 - 2| / 2 = 0.5 and |2 - 4| / 4 = 0.5; via the mapping |1 - 2| / 2, |1 - 4| / 4
    np.testing.assert_allclose(table["value"], [0.5, (0.5 + 0.75) / 2, 0.05, 0.2], rtol=1e-12)
    assert table["level"].iloc[0] == pytest.approx(0.01) and np.isnan(table["level"].iloc[2])
    assert table["local_median"].iloc[1] == pytest.approx(0.625)
