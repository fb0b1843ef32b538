"""Two revisions of the project timed in one run: ``python -m thickness.bench --compare REV``.

The machine's own speed moves by 15-40% between runs, so a time is only worth its ratio to
another taken in the same run. Each revision is checked out in a scratch worktree with its
own locked environment (``uv sync --locked``, which builds its compiled core). Then every
case runs ``rounds`` times on each side, A and B alternating (ABBA...), each in a fresh
process, timed inside it around the estimate alone. The table gives each side's minimum and
median, and B's median over A's.
"""

import json
import statistics
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
#: What one round runs in the revision's own interpreter: the mesh from an .npz, one estimate
#: through the public API (thickness.robust for t, else the function of the method's name:
#: thickness.sdf, thickness.inscribed_sphere, ...), its time.
ROUND = """
import json, sys, time
import numpy as np
import thickness
mesh = np.load(sys.argv[1])
estimate = getattr(thickness, {"t": "robust"}.get(sys.argv[2], sys.argv[2]))
began = time.perf_counter()
estimate(mesh["V"], mesh["F"], seed=0)
print(json.dumps({"seconds": time.perf_counter() - began}))
"""


@dataclass(frozen=True)
class Side:
    """One revision, ready to run: its commit, its environment's interpreter and its tree."""

    revision: str
    commit: str
    python: Path
    tree: Path


def _git(*args):
    return subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True,
                          check=True).stdout.strip()


def prepare(revision, scratch):
    """Check out ``revision`` under ``scratch`` and build its locked environment (once)."""
    if revision == "WORKTREE":  # the checkout this module runs from, as it is
        return Side("WORKTREE", _git("rev-parse", "--short", "HEAD") + "+", Path(sys.executable),
                    REPO)
    try:
        commit = _git("rev-parse", "--verify", f"{revision}^{{commit}}")
    except subprocess.CalledProcessError:
        raise ValueError(f"--compare: {revision!r} is not a commit of this repository") from None
    tree = Path(scratch) / commit[:12]
    if not (tree / ".venv" / "bin" / "python").is_file():
        if not tree.is_dir():
            _git("worktree", "add", "--detach", "--force", str(tree), commit)
        print(f"building {revision} ({commit[:10]}) in {tree}: uv sync --locked", flush=True)
        subprocess.run(["uv", "sync", "--locked", "--quiet"], cwd=tree, check=True)
    return Side(revision, commit[:10], tree / ".venv" / "bin" / "python", tree)


def bench_cases(shared):
    """``{name: (V, F)}``: the paper's sphere and, when ``shared`` has it, the 59,664-facet
    bunny_hr of ``db/`` (a real mesh of the size the issue names)."""
    import analytic
    from meshes.load_mesh import load_mesh

    cases = {"sphere, 1,740 facets": analytic.sphere()}
    bunny = Path(shared) / "db" / "bunny_hr.obj"
    if bunny.is_file():
        cases["bunny_hr, 59,664 facets"] = load_mesh(bunny)
    return cases


def _round(side, mesh_file, method, threads):
    env = {"THICKNESS_THREADS": str(threads), "PATH": "/usr/bin:/bin",
           "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
    done = subprocess.run([str(side.python), "-c", ROUND, str(mesh_file), method],
                          capture_output=True, text=True, env=env, cwd="/", check=False)
    if done.returncode:
        raise RuntimeError(f"{side.revision}: {method} failed: {done.stderr.strip()[-300:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])["seconds"]


def compare(a, b, cases, scratch, rounds=5, threads=2, methods=("sdf", "t")):
    """Time every (case, method) on sides ``a`` and ``b``, interleaved; return the rows."""
    rows = []
    for name, (V, F) in cases.items():
        mesh_file = Path(scratch) / f"{name.split(',')[0]}.npz"
        np.savez(mesh_file, V=np.asarray(V, np.float64), F=np.asarray(F, np.int64))
        for method in methods:
            times = ([], [])  # A's, B's (the same revision may be on both sides)
            for index in range(rounds):
                for side in ((0, 1) if index % 2 == 0 else (1, 0)):
                    times[side].append(_round((a, b)[side], mesh_file, method, threads))
            row = {"case": name, "method": method,
                   "a_min": min(times[0]), "a_median": statistics.median(times[0]),
                   "b_min": min(times[1]), "b_median": statistics.median(times[1])}
            row["ratio"] = row["b_median"] / row["a_median"]
            rows.append(row)
            print(format_row(row), flush=True)
    return rows


HEADER = (f"{'case':26} {'method':16} {'A min':>7} {'A median':>8} {'B min':>7} "
          f"{'B median':>8} {'B/A':>6}")


def format_row(row):
    return (f"{row['case']:26} {row['method']:16} {row['a_min']:7.2f} {row['a_median']:8.2f} "
            f"{row['b_min']:7.2f} {row['b_median']:8.2f} {row['ratio']:6.3f}")
