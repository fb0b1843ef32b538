"""Adding a distortion is one module and one line of registry: the DAG picks it up."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TOY = '''"""A toy distortion for the workflow test: moves every vertex by level along x."""

import numpy as np

ONE_TO_ONE = True
LEVEL_LABEL = "shift along x"


def apply(V, F, level, rng):
    return np.asarray(V, dtype=np.float64) + [float(level), 0.0, 0.0], np.array(F)
'''


def test_a_toy_distortion_appears_in_the_dry_run(tmp_path):
    copy = tmp_path / "repo"
    copy.mkdir()
    for name in ("Snakefile", "config", "pipeline", "meshes", "analytic", "distortions",
                 "thickness", "segmentation", "metrics", "reports"):
        source = REPO / name
        if source.is_dir():
            shutil.copytree(source, copy / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy(source, copy / name)
    (copy / "distortions" / "toy.py").write_text(TOY)
    init = copy / "distortions" / "__init__.py"
    text = init.read_text()
    assert '    "skeletal_pose",\n)' in text
    init.write_text(text.replace('    "skeletal_pose",\n)', '    "skeletal_pose",\n    "toy",\n)'))
    config = copy / "config" / "toy.yaml"
    config.write_text("distortions: {toy: {levels: [0.25, 2], meshes: [sphere, torus]}}\n")
    environment = dict(os.environ, PYTHONPATH=str(copy))
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(copy / "Snakefile"), "--directory",
         str(copy), "-n", "--configfile", str(config)],
        capture_output=True, text=True, env=environment, cwd=copy, check=False)
    assert done.returncode == 0, done.stderr[-3000:]
    out = done.stdout + done.stderr
    for mesh in ("sphere", "torus"):
        for level in ("0.25", "2"):
            assert f"results/meshes/{mesh}/toy/{level}.ply" in out
            assert f"results/runs/{mesh}/toy/{level}/t.npy" in out
    # no rule was edited: the copy's rules are the repository's
    for rules in ("distortions/rules.smk", "thickness/rules.smk", "segmentation/rules.smk",
                  "metrics/rules.smk", "reports/rules.smk", "Snakefile"):
        assert (copy / rules).read_text() == (REPO / rules).read_text()
