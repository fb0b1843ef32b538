"""Fingerprint of a package's source, so that the workflow reruns what a code change affects."""

import hashlib
from pathlib import Path


def source_hash(*folders):
    """Short SHA-256 of the Python and Rust sources under ``folders`` (paths and contents).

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
        sources = [
            path for pattern in ("*.py", "*.rs", "Cargo.toml")
            for path in folder.rglob(pattern)
            if "target" not in path.relative_to(folder).parts  # cargo's build folder
        ]
        for path in sorted(sources):
            digest.update(f"{folder.name}/{path.relative_to(folder).as_posix()}\0".encode())
            digest.update(path.read_bytes())
            digest.update(b"\0")
    return digest.hexdigest()[:16]
