"""The plain command resumes a run killed with SIGKILL (profiles/default: rerun-incomplete, the
dead run's lock removed), and gives what an uninterrupted run gives."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
TARGETS = [f"results/runs/{m}/reference/{e}.npy" for m in ("sphere", "cigar") for e in ("sdf", "t")]


def _command(workdir):
    return [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
            str(workdir), "--cores", "2", "--configfile", str(REPO / "config/smoke.yaml"),
            "--", *TARGETS]


def test_a_run_killed_mid_job_resumes_with_the_plain_command(tmp_path):
    killed = subprocess.Popen(_command(tmp_path / "killed"), stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, start_new_session=True)
    incomplete = tmp_path / "killed" / ".snakemake" / "incomplete"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and not (incomplete.is_dir() and any(incomplete.iterdir())):
        assert killed.poll() is None, "the run ended before a job started"
        time.sleep(0.05)
    os.killpg(killed.pid, signal.SIGKILL)  # the whole run, as a power cut: nothing cleans up
    killed.wait()
    assert any((tmp_path / "killed" / ".snakemake" / "locks").iterdir())

    resumed = subprocess.run(_command(tmp_path / "killed"), capture_output=True, text=True,
                             check=False)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    assert "removed the lock left by run" in resumed.stderr
    whole = subprocess.run(_command(tmp_path / "whole"), capture_output=True, text=True,
                           check=False)
    assert whole.returncode == 0, whole.stderr[-3000:]
    for target in TARGETS:
        assert np.array_equal(np.load(tmp_path / "killed" / target),
                              np.load(tmp_path / "whole" / target), equal_nan=True), target
