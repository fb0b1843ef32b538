"""A dead run's lock is removed by the next run; a live run's lock is left to refuse a second."""

import json
import socket
import subprocess
import sys

from pipeline.run_lock import record_run, release_stale_lock


def _locked(tmp_path, pid, host=None, boot_id=None):
    locks = tmp_path / "locks"
    locks.mkdir()
    (locks / "0.input.lock").write_text("results/x\n")
    record = tmp_path / "run.json"
    record_run(record)
    owner = json.loads(record.read_text())
    owner.update(pid=pid, host=host or owner["host"], boot_id=boot_id or owner["boot_id"])
    record.write_text(json.dumps(owner))
    return locks, record


def _dead_pid():
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


def test_the_lock_of_a_dead_run_is_removed_with_one_line(tmp_path):
    pid = _dead_pid()
    locks, record = _locked(tmp_path, pid)
    line = release_stale_lock(locks, record)
    assert line.startswith(f"removed the lock left by run {pid} which is no longer running")
    assert not any(locks.iterdir()) and not record.exists()


def test_the_lock_of_a_live_run_stays(tmp_path):
    # a process whose command line names snakemake, as a live run's does
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)", "snakemake"])
    try:
        locks, record = _locked(tmp_path, live.pid)
        assert release_stale_lock(locks, record) is None
        assert (locks / "0.input.lock").is_file() and record.is_file()
    finally:
        live.kill()
        live.wait()


def test_a_reused_pid_that_is_not_snakemake_counts_as_dead(tmp_path):
    other = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        locks, record = _locked(tmp_path, other.pid)
        assert release_stale_lock(locks, record) is not None
    finally:
        other.kill()
        other.wait()


def test_a_lock_from_before_a_restart_is_stale_and_another_hosts_is_not_touched(tmp_path):
    (tmp_path / "a").mkdir()
    locks, record = _locked(tmp_path / "a", 1, boot_id="a-boot-before-the-power-cut")
    assert "from before the machine restarted" in release_stale_lock(locks, record)
    (tmp_path / "b").mkdir()
    locks, record = _locked(tmp_path / "b", _dead_pid(), host=socket.gethostname() + "-other")
    assert release_stale_lock(locks, record) is None and (locks / "0.input.lock").is_file()


def test_no_record_no_lock_nothing_to_do(tmp_path):
    assert release_stale_lock(tmp_path / "locks", tmp_path / "run.json") is None
    (tmp_path / "locks").mkdir()
    (tmp_path / "locks" / "0.input.lock").write_text("x")
    assert release_stale_lock(tmp_path / "locks", tmp_path / "run.json") is None
