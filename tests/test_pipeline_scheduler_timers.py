"""coalesce_reevaluation_timers: one pending wake-up per delay, never one per round."""

import threading

from snakemake.scheduling.job_scheduler import JobScheduler

from pipeline.scheduler_timers import coalesce_reevaluation_timers


class _Scheduler:
    """What the patched method touches of a JobScheduler: the semaphore its loop waits on."""

    def __init__(self):
        self._open_jobs = threading.Semaphore(0)


def _wake_ups(scheduler, expected, delay):
    """Wait for ``expected`` wake-ups (generously: the machine may be loaded), then check that
    no other comes within two more delays; return how many came."""
    count = sum(scheduler._open_jobs.acquire(timeout=30) for _ in range(expected))
    return count + scheduler._open_jobs.acquire(timeout=2 * delay)


def test_the_locked_snakemake_is_patched_and_a_second_call_is_harmless():
    assert coalesce_reevaluation_timers()
    assert coalesce_reevaluation_timers()
    assert JobScheduler._schedule_reevalutation.coalesced


def test_rounds_ending_together_leave_one_wake_up_then_the_next_round_starts_another():
    coalesce_reevaluation_timers()
    scheduler = _Scheduler()
    before = threading.active_count()
    for _ in range(200):  # 200 rounds ending within one delay: Snakemake's own starts 200
        JobScheduler._schedule_reevalutation(scheduler, 0.2)
    assert threading.active_count() - before == 1
    assert _wake_ups(scheduler, 1, 0.2) == 1
    JobScheduler._schedule_reevalutation(scheduler, 0.2)
    assert _wake_ups(scheduler, 1, 0.2) == 1


def test_each_delay_keeps_its_own_wake_up_and_no_timer_holds_the_process():
    coalesce_reevaluation_timers()
    scheduler = _Scheduler()
    JobScheduler._schedule_reevalutation(scheduler, 0.1)
    JobScheduler._schedule_reevalutation(scheduler, 0.3)
    JobScheduler._schedule_reevalutation(scheduler, 0.1)
    timers = [t for t in threading.enumerate() if isinstance(t, threading.Timer)]
    assert timers and all(t.daemon for t in timers)
    assert _wake_ups(scheduler, 2, 0.3) == 2
