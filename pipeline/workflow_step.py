"""Run one workflow step inside a Snakemake ``script:`` job: log, one clear line on failure.

Every step module of the workflow (``analytic/reference_mesh.py``,
``thickness/estimate_runs.py``, ...) ends with::

    if "snakemake" in globals():
        run_step(snakemake, _main)

so that the module is an ordinary importable module with one public function, and a
Snakemake job at the same time.
"""

import contextlib
import os
import sys
import time
import traceback

from .software_environment import environment_log_line

#: User mistakes (a bad mesh file, a level out of range, a failing estimate with a reason):
#: one line in the log, no traceback. Anything else is a bug and keeps its traceback.
#: ``meshes.MeshError``, a bad mesh, is a ``ValueError``.
EXPECTED = (ValueError, OSError)


def run_step(snakemake, main):
    """Call ``main(snakemake)`` with stdout and stderr appended to the job's log.

    The log's first line names the lock (its SHA-256) and the versions of the libraries that
    move the numbers. Exits with status 1 after writing ``error: <message>`` as the last line
    of the log when ``main`` raises one of :data:`EXPECTED`.

    Parameters
    ----------
    snakemake : snakemake.script.Snakemake
        The object Snakemake injects into a ``script:``.
    main : callable
        Takes ``snakemake``; raises on failure.
    """
    log = snakemake.log[0] if len(snakemake.log) else None
    threads = str(max(1, int(getattr(snakemake, "threads", 1) or 1)))
    os.environ["THICKNESS_THREADS"] = threads
    code = 0
    with (
        open(log, "w", buffering=1) if log else contextlib.nullcontext() as stream,
        contextlib.redirect_stdout(stream or sys.stdout),
        contextlib.redirect_stderr(stream or sys.stderr),
    ):
        # which lock and library versions computed this output (README "Reproducibility")
        print(environment_log_line())
        began = time.perf_counter()
        try:
            main(snakemake)
            print(f"done in {time.perf_counter() - began:.2f} s")
        except EXPECTED as error:
            message = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
            print(f"error: {message}")
            code = 1
        # Any other error is a bug: its traceback goes to the job's log (where Snakemake
        # points), its last line to the console, and the job fails with status 1.
        except Exception:  # noqa: BLE001 - every bug must end in the log, not only expected ones
            traceback.print_exc()
            code = 1
    if code:
        if log:
            # Snakemake shows the log path; also say the one line on the console.
            with open(log) as handle:
                lines = handle.read().strip().splitlines()
            print(lines[-1] if lines else "error", file=sys.stderr)
        sys.exit(code)
