"""Fingerprint of a package's source, so that the workflow reruns what a code change affects."""

import hashlib
from pathlib import Path


def source_hash(*folders):
    """Short SHA-256 of the ``*.py`` files in ``folders`` (names and contents, sorted).

    Snakemake does not rerun a job when a package it imports changes; the workflow passes
    this hash as a ``params`` entry of the jobs that use the package, and Snakemake reruns
    a job whose params changed. Only file contents count (not modification times), so a
    fresh clone and an old checkout with the same code agree.

    Parameters
    ----------
    *folders : str or Path

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    digest = hashlib.sha256()
    for folder in folders:
        folder = Path(folder)
        for path in sorted(folder.glob("*.py")):
            digest.update(f"{folder.name}/{path.name}\0".encode())
            digest.update(path.read_bytes())
            digest.update(b"\0")
    return digest.hexdigest()[:16]
