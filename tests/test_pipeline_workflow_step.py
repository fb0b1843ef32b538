"""A step's log ends in one line for every outcome: done, an expected error, a bug, a kill."""

import os
import signal
import subprocess
import sys
import types
from pathlib import Path

import pytest

from pipeline.workflow_step import run_step


def _job(tmp_path):
    return types.SimpleNamespace(log=[str(tmp_path / "step.log")], threads=1)


def _last_line(tmp_path):
    return (tmp_path / "step.log").read_text().strip().splitlines()[-1]


def test_a_step_that_finishes_says_done(tmp_path):
    run_step(_job(tmp_path), lambda job: print("working"), end_process=False)
    assert _last_line(tmp_path).startswith("done in ")


def test_an_expected_error_is_one_line_and_status_1(tmp_path):
    def fails(job):
        raise ValueError("results/x.npy: not a readable .npy array\nsecond line")

    with pytest.raises(SystemExit) as stopped:
        run_step(_job(tmp_path), fails, end_process=False)
    assert stopped.value.code == 1
    assert _last_line(tmp_path) == "error: results/x.npy: not a readable .npy array"


def test_a_step_killed_with_sigkill_says_so_in_its_log(tmp_path):
    def killed(job):  # as the OOM killer would: the process that computes, mid-way
        print("half-way", flush=True)
        os.kill(os.getpid(), signal.SIGKILL)

    parent = os.getpid()
    with pytest.raises(SystemExit) as stopped:
        run_step(_job(tmp_path), killed, end_process=False)
    assert os.getpid() == parent and stopped.value.code == 1
    log = (tmp_path / "step.log").read_text()
    assert "half-way" in log
    assert _last_line(tmp_path).startswith("error: the step was killed by SIGKILL after ")


def test_the_work_runs_in_a_child_that_writes_to_the_same_log(tmp_path):
    run_step(_job(tmp_path), lambda job: print(f"pid {os.getpid()}"), end_process=False)
    seen = [line for line in (tmp_path / "step.log").read_text().splitlines() if line.startswith("pid ")]
    assert seen and seen[0] != f"pid {os.getpid()}"


@pytest.mark.parametrize("fails", [False, True])
def test_a_job_ends_its_process_with_the_steps_status_and_a_complete_log(tmp_path, fails):
    # as a step module does at its end in a Snakemake job; nothing after run_step runs
    log = tmp_path / "step.log"
    script = f"""
import types
from pipeline.workflow_step import run_step

def main(job):
    print("working")
    if {fails}:
        raise ValueError("the mesh has no facets")

run_step(types.SimpleNamespace(log=[{str(log)!r}], threads=1), main)
print("after the step")
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          cwd=Path(__file__).resolve().parents[1], check=False)
    assert done.returncode == (1 if fails else 0)
    assert "after the step" not in done.stdout
    lines = log.read_text().strip().splitlines()
    assert lines[1] == "working"
    if fails:
        assert lines[-1] == "error: the mesh has no facets"
        assert done.stderr.strip().splitlines()[-1] == "error: the mesh has no facets"
    else:
        assert lines[-1].startswith("done in ")
