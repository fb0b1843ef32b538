"""Tell a live run's lock from a dead one's, so a run killed with SIGKILL resumes by itself.

Snakemake locks the working directory for the length of a run (``.snakemake/locks``) and
removes the lock when the run ends, even on an error or Ctrl-C. Only a run that cannot clean
up (SIGKILL, the OOM killer, a power cut) leaves it behind, and then every later run refuses
with "Directory cannot be locked" until ``snakemake --unlock``. Each run here records its
process, host and boot (:func:`record_run`, at ``onstart``); the next run, while it parses the
Snakefile, removes a lock whose recorded process is gone (:func:`release_stale_lock`). A lock
of a run that is still alive, or that this module knows nothing of, is left to Snakemake,
which refuses the second run as before.
"""

import json
import os
import socket
from pathlib import Path

from .atomic_output import atomic_output

LOCKS = Path(".snakemake/locks")
RUN_RECORD = Path(".snakemake/thickness-bench/run.json")
BOOT_ID = Path("/proc/sys/kernel/random/boot_id")


def _boot_id():
    try:
        return BOOT_ID.read_text().strip()
    except OSError:
        return None


def record_run(record=RUN_RECORD):
    """Write which process holds the lock: its pid, host and boot (the lock's owner)."""
    with atomic_output(record) as temporary:
        temporary.write_text(json.dumps({"pid": os.getpid(), "host": socket.gethostname(),
                                         "boot_id": _boot_id()}))


def forget_run(record=RUN_RECORD):
    """Remove the record when the run ends and Snakemake removes its lock."""
    Path(record).unlink(missing_ok=True)


def _is_snakemake(pid):
    try:
        command = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return False
    return b"snakemake" in command


def release_stale_lock(locks=LOCKS, record=RUN_RECORD):
    """Remove the lock of a recorded run that no longer runs; return a line saying so, or None.

    Parameters
    ----------
    locks : Path
        Snakemake's lock folder of the working directory.
    record : Path
        What :func:`record_run` wrote for the run that took the lock.

    Returns
    -------
    str or None
        The line to print when a lock was removed.
    """
    locks, record = Path(locks), Path(record)
    if not locks.is_dir() or not any(locks.iterdir()):
        return None
    try:
        owner = json.loads(record.read_text())
    except (OSError, ValueError):
        return None  # a lock this module did not see taken: Snakemake's message stands
    if owner.get("host") != socket.gethostname():
        return None  # another machine's run (a shared file system): cannot tell it is dead
    same_boot = owner.get("boot_id") == _boot_id()
    if same_boot and _is_snakemake(owner.get("pid")):
        return None  # alive: Snakemake refuses this second run in the same directory
    for lock in locks.iterdir():
        lock.unlink(missing_ok=True)
    forget_run(record)
    why = "which is no longer running" if same_boot else "from before the machine restarted"
    return (f"removed the lock left by run {owner.get('pid')} {why} (killed or crashed); "
            "its unfinished jobs rerun (rerun-incomplete, profiles/default)")
