"""Peak memory of a call beyond what the process held before it (Linux)."""

import gc
import resource
import sys
from pathlib import Path

_STATUS = Path("/proc/self/status")


def _status_kib(field):
    for line in _STATUS.read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1])
    raise OSError(f"{_STATUS} has no {field}")


def peak_memory(call):
    """Run ``call()`` and return ``(its result, peak bytes beyond the resident set before)``.

    The kernel's high-water mark of the resident set is reset before the call (writing 5 to
    ``/proc/self/clear_refs``), so the peak is the call's own, Embree's and the core's
    allocations included (which Python's ``tracemalloc`` does not see). Where that file
    cannot be written, the process's lifetime peak is used, an upper bound. A child process
    the call waits for (CGAL's tool) counts with its own peak when that is larger, and when
    it exceeds every earlier child's (the kernel keeps only the largest): exact in a fresh
    process, as the benchmark measures.
    """
    gc.collect()
    children_before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    try:
        Path("/proc/self/clear_refs").write_text("5")
        before = _status_kib("VmRSS")
        result = call()
        peak = _status_kib("VmHWM")
    except OSError:
        before = 0
        result = call()
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    child_peak = children if children > children_before else 0
    return result, max(peak - before, child_peak, 0) * 1024


def process_peak_bytes():
    """The process's peak resident set so far, in bytes.

    The kernel's ``VmHWM``, the high-water mark of this program's own memory. Not
    ``getrusage``'s ``ru_maxrss``: Linux carries that across ``exec`` from the process that
    was replaced, which for a program started by ``subprocess`` (vfork) is the parent's peak:
    a child of a 400 MB process read 427 MB there, where its own peak is 11 MB (the test).
    Where ``/proc`` has no such field (not Linux), ``ru_maxrss`` is used (KiB on Linux, bytes
    on macOS).
    """
    try:
        return _status_kib("VmHWM") * 1024
    except OSError:
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        return peak if sys.platform == "darwin" else peak * 1024
