"""How many threads the estimators compute on."""

import os


def thread_count():
    """Worker threads: the ``THICKNESS_THREADS`` environment variable, else every core.

    In a module of its own, without the ray caster, so that an estimator that only needs the
    count (CGAL's, which passes it to its tool) does not depend on the compiled core: a change
    to the core then reruns none of its jobs (``pipeline.job_fingerprint``).

    Returns
    -------
    int
        At least 1.
    """
    return max(1, int(os.environ.get("THICKNESS_THREADS", os.cpu_count() or 1)))
