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
import signal
import sys
import time
import traceback

from .software_environment import environment_log_line

#: User mistakes (a bad mesh file, a level out of range, a failing estimate with a reason):
#: one line in the log, no traceback. Anything else is a bug and keeps its traceback.
#: ``meshes.MeshError``, a bad mesh, is a ``ValueError``.
EXPECTED = (ValueError, OSError)


def run_step(snakemake, main, *, end_process=True):
    """Call ``main(snakemake)`` with stdout and stderr appended to the job's log.

    The log's first line names the lock (its SHA-256) and the versions of the libraries that
    move the numbers. Exits with status 1 after writing ``error: <message>`` as the last line
    of the log when ``main`` raises one of :data:`EXPECTED`, or when the process computing it
    is killed (:func:`_watched`).

    With ``end_process`` (as in every job), the job's process then ends at once with
    ``os._exit``, its status the step's: ``main`` ran in a child that wrote and closed every
    output, and this process has closed the log and flushed its streams, so the interpreter's
    teardown of the modules the job imported has nothing left to do. It took 17 to 45 ms of
    every job (strace, and job scripts timed with and without), 13 to 22% of a small estimate
    job's fixed cost (docs/results.md, "A job's fixed
    cost"). Where there is no ``fork`` the step runs in this process, which then ends as any
    other.

    Parameters
    ----------
    snakemake : snakemake.script.Snakemake
        The object Snakemake injects into a ``script:``.
    main : callable
        Takes ``snakemake``; raises on failure.
    end_process : bool
        False to return (or raise ``SystemExit``) instead, as a test calling it in-process
        needs.
    """
    log = snakemake.log[0] if len(snakemake.log) else None
    threads = str(max(1, int(getattr(snakemake, "threads", 1) or 1)))
    os.environ["THICKNESS_THREADS"] = threads
    try:
        with (
            open(log, "w", buffering=1) if log else contextlib.nullcontext() as stream,
            contextlib.redirect_stdout(stream or sys.stdout),
            contextlib.redirect_stderr(stream or sys.stderr),
        ):
            # which lock and library versions computed this output (README "Reproducibility")
            print(environment_log_line())
            code = _watched(main, snakemake)
    except OSError as error:  # the log itself cannot be written (a full disk)
        print(f"error: cannot write the log {log}: {error.strerror or error}", file=sys.__stderr__)
        sys.exit(1)
    if code and log:
        # Snakemake shows the log path; also say the one line on the console.
        with open(log) as handle:
            lines = handle.read().strip().splitlines()
        print(lines[-1] if lines else "error", file=sys.stderr)
    if end_process and hasattr(os, "fork"):
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    if code:
        sys.exit(code)


def _compute(main, snakemake):
    """Run ``main`` and return the step's exit status, its outcome the log's last line."""
    began = time.perf_counter()
    try:
        main(snakemake)
        outcome, code = f"done in {time.perf_counter() - began:.2f} s", 0
    except EXPECTED as error:
        message = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        outcome, code = f"error: {message}", 1
    # Any other error is a bug: its traceback goes to the job's log (where Snakemake points),
    # its last line to the console, and the job fails with status 1.
    except Exception:  # noqa: BLE001 - every bug must end in the log, not only expected ones
        outcome, code = traceback.format_exc().rstrip(), 1
    _say(outcome)
    return code


def _say(line):
    """Print the step's last line to its log, or to the console if the log cannot take it."""
    try:
        print(line, flush=True)
    except OSError as error:  # a full disk: the job's own stderr still reaches Snakemake
        print(f"{line.splitlines()[-1]} (the log could not be written: {error.strerror})",
              file=sys.__stderr__, flush=True)


def _watched(main, snakemake):
    """Compute in a child process, so that a SIGKILL of the work (the OOM killer picks the
    process that grew) still leaves a last line in the log saying so; return its status."""
    if not hasattr(os, "fork"):
        return _compute(main, snakemake)
    sys.stdout.flush()
    sys.stderr.flush()
    began = time.perf_counter()
    child = os.fork()
    if child == 0:
        code = 1
        try:
            _die_with_parent()
            code = _compute(main, snakemake)
            sys.stdout.flush()
            sys.stderr.flush()
        finally:  # the child never returns into the parent's code
            os._exit(code)
    # Snakemake stops a job with SIGTERM (Ctrl-C, a failing sibling): pass it on.
    def forward(number, _frame):
        with contextlib.suppress(ProcessLookupError):  # the child may have ended already
            os.kill(child, number)

    for stop in (signal.SIGTERM, signal.SIGINT):
        signal.signal(stop, forward)
    _, status = os.waitpid(child, 0)
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        _say(f"error: the step was killed by {name} after {time.perf_counter() - began:.1f} s "
             "(the OOM killer, a user or the scheduler); the next run computes it again")
        return 1
    return os.WEXITSTATUS(status)


def _die_with_parent():
    """Have the kernel kill this child when the job's process dies, so no orphan writes on."""
    if not sys.platform.startswith("linux"):
        return
    import ctypes

    PR_SET_PDEATHSIG = 1
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
