"""Write a file all at once or not at all."""

import contextlib
import errno
import os
import shutil
import tempfile
from pathlib import Path


@contextlib.contextmanager
def atomic_output(path):
    """Yield a temporary path beside ``path``; move it onto ``path`` only if the block succeeds.

    A reader never sees a half-written file, and an interrupted or failing writer leaves
    nothing behind. The temporary name keeps the suffix, so writers that pick a format from
    it (trimesh, numpy, matplotlib) still do.

    Parameters
    ----------
    path : str or Path
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(
        prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent
    )
    os.close(handle)
    try:
        try:
            yield Path(temporary)
        except OSError as error:
            raise _named(error, path) from None
        # mkstemp makes the file private; give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def _named(error, path):
    """``error``, or ENOSPC named with ``path`` when the disk is full: numpy's short writes
    say only "6240 requested and 4592 written"."""
    if error.errno not in (None, errno.ENOSPC):
        return error
    if error.errno is None and shutil.disk_usage(path.parent).free > (1 << 20):
        return error
    return OSError(errno.ENOSPC, f"{os.strerror(errno.ENOSPC)}: {path} ({error}); free some "
                   "space, then run again")
