"""The fault trials: each returns a row (fault, trials, survived, data lost, note).

A trial survives when the run (or the command) answers as the docs say and, after the one
documented recovery (the plain command again), every output is readable and every table but
``runtime.csv`` is byte-identical to an uninterrupted run's.
"""

import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .hostile_meshes import write_hostile_meshes
from .result_check import damaged_outputs, differing_tables
from .workflow_process import REPO, Workflow, kill_group, step_worker


@dataclass
class Row:
    fault: str
    trials: int
    survived: int
    lost: str
    note: str = ""


def _lost(workflow, reference):
    """What the fault lost: damaged outputs, and the tables of the workflow's targets (every
    table for the whole DAG) unlike the reference's."""
    results = workflow.workdir / "results"
    damaged = damaged_outputs(results)
    tables = differing_tables(results, reference / "results", workflow.table_names() or None)
    return damaged, tables


def _verdict(damaged, tables):
    if not damaged and not tables:
        return "nothing"
    return "; ".join(damaged[:3] + [f"{t} differs" for t in tables])


def whole_run_kills(workflow, reference, kills, rng, wall):
    """SIGKILL the whole run ``kills`` times at seeded moments, the plain command after each.

    A run that ends before its kill (``wall`` guessed long for this machine) is emptied and
    started again with the moments drawn twice as early, so that every trial kills a run at
    work; kills that never landed (after ``4 * kills`` starts) are trials not survived.
    """
    applied, restarts = 0, 0
    before = workflow.console_size()
    for _ in range(4 * kills):
        if applied == kills:
            break
        process = workflow.start()
        delay = rng.uniform(0.05, 1.0) * wall / (kills + 1)
        try:
            process.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            kill_group(process)
            applied += 1
            continue
        # done before the kill came: nothing was interrupted, so from nothing again, sooner
        shutil.rmtree(workflow.workdir / "results", ignore_errors=True)
        restarts += 1
        wall /= 2
    status, _ = workflow.run()
    released = workflow.console_since(before).count("removed the lock left by run")
    damaged, tables = _lost(workflow, reference)
    ok = status == 0 and not damaged and not tables
    note = (f"{released} stale lock(s) removed by the resumes; exit {status}"
            + (f"; {restarts} run(s) ended before their kill and started over, sooner"
               if restarts else "")
            + (f"; only {applied} of {kills} kills landed" if applied < kills else ""))
    return Row("whole run SIGKILL (process group)", kills, applied if ok else 0,
               _verdict(damaged, tables), note)


def job_kills(workflow, reference, kills, rng):
    """SIGKILL the process computing one estimate job under --keep-going, then resume.

    The job is one of t's (seconds long, so that it is still computing when found)."""
    survived, notes = 0, []
    runs = sorted((workflow.workdir / "results" / "runs").glob("*/reference/t.npy"))
    for path in rng.choice(runs, size=min(kills, len(runs)), replace=False):
        # Snakemake does not remake a deleted intermediate file whose consumers are up to
        # date: the job is forced instead
        forced = str(path.relative_to(workflow.workdir))
        process = workflow.start("--keep-going", "--forcerun", forced)
        worker = step_worker(process, "estimate_runs", timeout=600)
        if worker is not None:
            worker.kill()
        status = process.wait()
        logs = workflow.workdir / "results" / "logs" / "estimate"
        said = [p for p in logs.rglob("*.log")
                if "error: the step was killed by SIGKILL" in p.read_text(errors="replace")]
        resumed, _ = workflow.run()
        damaged, tables = _lost(workflow, reference)
        if worker is not None and status != 0 and len(said) == 1 and resumed == 0 and not (
                damaged or tables):
            survived += 1
        else:
            notes.append(f"{path.parent.parent.name}/{path.stem}: exit {status}, "
                         f"{len(said)} log(s) saying so, resume {resumed}")
    damaged, tables = _lost(workflow, reference)
    return Row("one job's worker SIGKILL (--keep-going)", kills, survived,
               _verdict(damaged, tables), "; ".join(notes) or "its log's last line says so")


def full_disk(workflow_at, reference, fractions):
    """``results/`` on a tmpfs too small for the run; then room is made and the run resumes.

    ``workflow_at`` and ``reference`` are for a part of the DAG (the short form's targets), so
    that each trial fills the disk part-way through a run of a few minutes."""
    need = sum(p.stat().st_size for p in (reference / "results").rglob("*") if p.is_file())
    survived, notes = 0, []
    for index, fraction in enumerate(fractions):
        workflow = workflow_at(f"enospc{index}")
        results = workflow.workdir / "results"
        results.mkdir(parents=True, exist_ok=True)
        size = max(64 * 1024, int(fraction * need))
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs",
                                  str(results)], capture_output=True, text=True, check=False)
        if mounted.returncode:
            return Row("disk full (ENOSPC)", 0, 0, "n/a",
                       f"not run: mounting a tmpfs needs root ({mounted.stderr.strip()})")
        try:
            status, console = workflow.run("--keep-going")
            named = "No space left on device" in console
            damaged = damaged_outputs(results)
            subprocess.run(["mount", "-o", f"remount,size={4 * need + (64 << 20)}", str(results)],
                           check=True)
            resumed, _ = workflow.run()
            damaged_after, tables = _lost(workflow, reference)
        finally:
            subprocess.run(["umount", "-l", str(results)], check=False)
        tracebacks = console.count("Traceback")
        if status != 0 and named and not damaged and resumed == 0 and not (damaged_after or tables):
            survived += 1
        notes.append(f"{fraction:.0%} of the room: exit {status}, ENOSPC named {named}, "
                     f"{len(damaged)} damaged, {tracebacks} traceback(s), resume {resumed}")
    return Row("disk full (ENOSPC, results/ on a small tmpfs)", len(fractions), survived,
               "nothing" if survived == len(fractions) else "see note", "; ".join(notes))


def _damage_cases(results):
    runs = min((results / "runs").glob("*/reference/*.npy"))
    table = results / "tables" / "accuracy.csv"

    def truncate():
        runs.write_bytes(runs.read_bytes()[: runs.stat().st_size // 2])
        return runs

    def rewrite():
        np.save(runs, np.zeros_like(np.load(runs)))
        return runs

    def hand_edit():
        text = table.read_text().splitlines()
        first = text[1].split(",")
        first[4] = "0.0"
        table.write_text("\n".join([text[0], ",".join(first), *text[2:]]) + "\n")
        return table

    return [("a truncated runs .npy", truncate), ("runs rewritten with zeros", rewrite),
            ("a hand-edited accuracy.csv", hand_edit)]


def damaged_files(workflow, reference):
    """Damage a finished run's files; the readers must fail naming them, and a rerun heal."""
    survived, notes = 0, []
    results = workflow.workdir / "results"
    for what, damage in _damage_cases(results):
        path = damage()
        time.sleep(1.1)  # a newer mtime, as an edit gives
        path.touch()
        status, console = workflow.run("--keep-going")
        named = any(str(path.relative_to(workflow.workdir)) in line and "error:" in line
                    for line in console.splitlines())
        path.unlink()
        if path.suffix == ".npy":
            path.with_suffix(".json").unlink(missing_ok=True)
        resumed, _ = workflow.run()
        damaged, tables = _lost(workflow, reference)
        if status != 0 and named and "Traceback" not in console and resumed == 0 and not (
                damaged or tables):
            survived += 1
        else:
            notes.append(f"{what}: exit {status}, named {named}, resume {resumed}, "
                         f"{_verdict(damaged, tables)}")
    return Row("damaged result (truncated, rewritten, hand-edited)", 3, survived, "nothing"
               if survived == 3 else "see note", "; ".join(notes) or
               "a reader names the file in one line; deleting it and rerunning heals the run")


def hostile_meshes(folder):
    """Every corpus file through ``thickness FILE``: one line, exit 2; or a value, exit 0."""
    cases = write_hostile_meshes(folder)
    survived, notes = 0, []
    for case in cases:
        done = subprocess.run([sys.executable, "-m", "thickness.cli", str(folder / case.name),
                               "--method", "sdf,trimesh_ray"], capture_output=True, text=True,
                              cwd=REPO, timeout=600, check=False)
        errors = [line for line in done.stderr.splitlines() if "error" in line or "Warning" in line
                  or "Traceback" in line]
        if case.expected == "error":
            good = done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1
        else:
            good = done.returncode == 0 and not errors
        survived += good
        if not good:
            notes.append(f"{case.name}: exit {done.returncode}, {done.stderr.strip()[-200:]}")
    shutil.rmtree(folder / "directory.obj", ignore_errors=True)
    return Row("hostile mesh files through the CLI", len(cases), survived, "n/a",
               "; ".join(notes) or f"{sum(c.expected == 'error' for c in cases)} one-line "
               "refusals (exit 2), the others values")


def workspace(root):
    """A fresh folder for the campaign's runs."""
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    return root


def workflow_in(root, configfiles, targets):
    """A factory of :class:`Workflow` in sub-folders of ``root``."""
    return lambda name: Workflow(Path(root) / name, list(configfiles), list(targets))
