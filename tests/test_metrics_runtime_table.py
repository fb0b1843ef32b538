"""The runtime table: a refused mesh is a row without a time, not a failed table."""

import json

import numpy as np
import pandas as pd

from metrics.runtime_table import runtime_table


def test_a_refused_run_has_no_time_and_the_others_keep_theirs(tmp_path):
    rows = []
    for method, info in (("t", {"facets": 10, "q": 2, "n": 500, "seconds": [1.0, 3.0]}),
                         ("cgal_sdf", {"facets": 10, "q": 2, "n": None, "refused": "why"})):
        (tmp_path / f"{method}.json").write_text(json.dumps(info))
        (tmp_path / f"{method}.tsv").write_text("s\tmax_rss\n4.5\t120.0\n")
        rows.append({"mesh": "m", "distortion": "none", "level": "", "method": method,
                     "info": tmp_path / f"{method}.json", "benchmark": tmp_path / f"{method}.tsv"})
    runtime_table(rows, tmp_path / "runtime.csv")
    table = pd.read_csv(tmp_path / "runtime.csv").set_index("method")
    assert table.loc["t", "seconds_per_run"] == 2.0
    assert np.isnan(table.loc["cgal_sdf", "seconds_per_run"])
    assert table.loc["cgal_sdf", "job_seconds"] == 4.5
