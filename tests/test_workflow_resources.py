"""What each job asks a cluster for: memory and run time from the config and the mesh's size."""

import json
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
#: The smoke figure's facets, as the regression baseline records them (4,456 under the lock).
SMOKE_FIGURE_FACETS = json.loads((REPO / "tests/regression/test_accuracy_regression/"
                                  "figure_fingerprints.json").read_text())["figures"]["smoke"]["facets"]


def test_jobs_ask_for_memory_and_time_by_the_meshs_facets(tmp_path, warm_workflow_caches):
    warm_workflow_caches(tmp_path)
    config = tmp_path / "c.yaml"
    config.write_text("resources: {mem_mb: 500, mem_mb_per_kfacet: 100, runtime: 10, "
                      "estimate_runtime_per_kfacet: 2}\nestimate_threads: 2\n")
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
         str(tmp_path), "-n", "--configfile", str(REPO / "config/smoke.yaml"), str(config), "--",
         "results/runs/figure/reference/t.npy", "results/meshes/figure/noise/0.03.ply"],
        capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    jobs = {m.group(1): m.group(2) for m in re.finditer(
        r"rule (\w+):\n(?:.*\n)*?\s+resources: ([^\n]+)", done.stdout)}
    resources = {rule: dict(item.split("=", 1) for item in text.split(", ")) for rule, text in jobs.items()}
    # 4,456 facets: 500 + 100 x 4.456 = 945 MB; 10 + 2 x 4.456 x q/4 (q = 2) = 14 min
    kfacets = SMOKE_FIGURE_FACETS / 1000
    memory, runtime = str(int(500 + 100 * kfacets)), str(int(10 + 2 * kfacets * 2 / 4))
    estimate = resources["estimate_reference"]
    assert (estimate["mem_mb"], estimate["runtime"], estimate["cpus_per_task"]) == (memory, runtime, "2")
    assert (resources["distort"]["mem_mb"], resources["distort"]["runtime"]) == (memory, "10")
    assert "mem_mb" in resources["analytic_mesh"]
