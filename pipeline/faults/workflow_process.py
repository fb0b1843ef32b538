"""Start the workflow as a user would, kill it or one of its jobs, wait for it."""

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import psutil

REPO = Path(__file__).resolve().parents[2]


@dataclass
class Workflow:
    """The plain command of the docs, in one working directory, on a set of targets.

    Parameters
    ----------
    workdir : Path
    configfiles : list of Path
        Given after config/config.yaml (the smoke profile, for the campaign).
    targets : list of str
        What to build; empty for the whole DAG (``all``).
    """

    workdir: Path
    configfiles: list
    targets: list

    def command(self, *extra):
        configs = [str(c) for c in self.configfiles]
        return [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
                str(self.workdir), "--cores", "2", "--quiet", "progress",
                *(["--configfile", *configs] if configs else []), *extra, "--", *self.targets]

    def table_names(self):
        """The tables its targets name (``results/tables/NAME.csv``)."""
        return [Path(t).name for t in self.targets if t.startswith("results/tables/")]

    @property
    def console(self):
        """The file every start appends its console output to."""
        return self.workdir.parent / f"{self.workdir.name}.console.log"

    def console_size(self):
        return self.console.stat().st_size if self.console.is_file() else 0

    def console_since(self, offset):
        """What the runs printed after ``offset`` (a :meth:`console_size`)."""
        with open(self.console, errors="replace") as handle:
            handle.seek(offset)
            return handle.read()

    def start(self, *extra):
        """Start it in its own process group (a kill of the group is a power cut to it)."""
        self.workdir.mkdir(parents=True, exist_ok=True)
        with open(self.console, "a") as log:
            return subprocess.Popen(self.command(*extra), stdout=log, stderr=subprocess.STDOUT,
                                    start_new_session=True, cwd=REPO)

    def run(self, *extra, timeout=3600):
        """Run it to the end; return ``(exit status, console output of this run)``."""
        before = self.console_size()
        status = self.start(*extra).wait(timeout=timeout)
        return status, self.console_since(before)


def kill_group(process):
    """SIGKILL the whole run: Snakemake and every job, as a power cut or the OOM killer would."""
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait()


def step_worker(process, script, timeout):
    """The process computing a job of ``script`` (the child a step forks), once one runs."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and process.poll() is None:
        try:
            for job in psutil.Process(process.pid).children(recursive=True):
                with_script = any(script in part for part in job.cmdline())
                workers = job.children() if with_script else []
                if workers:
                    return workers[0]
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
        time.sleep(0.1)
    return None
