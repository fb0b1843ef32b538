"""One pending re-evaluation timer in Snakemake's scheduler, where it starts one more per round.

Snakemake's job scheduler (9.x, ``snakemake/scheduling/job_scheduler.py``) ends every round
in which jobs were ready by starting a ``threading.Timer`` that wakes it again one timespan of
``--max-jobs-per-timespan`` later (1 s by default), so that a round held back by the rate
limit is retried. Each of those wake-ups runs a round, and the round starts another timer,
while each finished job wakes the scheduler once more: the timers never die out while jobs are
ready, and their number grows with every finished job (upstream: snakemake/snakemake#2967,
"the number of threads of the main process gradually increases"). In paper-scale runs, with
hundreds of jobs ready (471 after the first 190), the main process held 165 threads after 189
finished jobs and used 42 to 57% of a core (docs/results.md, "Snakemake's own scheduling").
One pending timer per delay is all the retry needs: a round that is still held back when it
fires starts the next.
"""

import threading

#: Guards each scheduler's set of pending delays, which its timers' threads also change.
_guard = threading.Lock()


def coalesce_reevaluation_timers():
    """Patch Snakemake's scheduler to keep at most one pending re-evaluation timer per delay.

    The timer is a daemon thread, so that it never holds the process at exit.

    Returns
    -------
    bool
        True when the scheduler was patched (now or before); False where this Snakemake has no
        such method (another series), which then schedules as it always did.
    """
    try:
        from snakemake.scheduling.job_scheduler import JobScheduler
    except ImportError:
        return False
    original = getattr(JobScheduler, "_schedule_reevalutation", None)
    if original is None:
        return False
    if getattr(original, "coalesced", False):
        return True

    def schedule_reevaluation(self, delay):
        with _guard:
            pending = self.__dict__.setdefault("_pending_reevaluations", set())
            if delay in pending:
                return
            pending.add(delay)

        def wake():
            with _guard:
                pending.discard(delay)
            self._open_jobs.release()

        timer = threading.Timer(delay, wake)
        timer.daemon = True
        timer.start()

    schedule_reevaluation.coalesced = True
    JobScheduler._schedule_reevalutation = schedule_reevaluation
    return True
