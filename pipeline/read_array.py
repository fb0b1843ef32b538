"""Read a ``.npy`` result of the workflow, or fail with one line naming the file."""

import numpy as np

from .recorded_sha256 import check_sha256


def read_array(path, sha256=None):
    """The array in ``path``, checked against its recorded SHA-256.

    Parameters
    ----------
    path : str or Path
        A ``.npy`` file a step of the workflow wrote.
    sha256 : str, optional
        The digest its writer recorded (a run's info JSON holds its runs'); by default the
        record beside the file, if any (:func:`pipeline.recorded_sha256.check_sha256`).

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    ValueError
        A missing, truncated, damaged or changed file, in one line that names it.
    """
    check_sha256(path, sha256)
    try:
        return np.load(path, allow_pickle=False)
    except (OSError, ValueError, EOFError) as error:
        raise ValueError(
            f"{path}: not a readable .npy array ({str(error).splitlines()[0]}): it was damaged "
            "after its step wrote it; delete it and rerun to compute it again"
        ) from None
