"""The SHA-256 of a result file, recorded when its step writes it and checked when one reads it.

A result changed after its job wrote it (a truncated copy, a hand edit, a bad disk) is then an
error naming the file, instead of numbers computed from it.
"""

import hashlib
import json
from pathlib import Path

from .atomic_output import atomic_output


def file_sha256(path):
    """The hex SHA-256 of the bytes of ``path``."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def sha256_record(path):
    """The hidden file beside ``path`` that holds its recorded SHA-256 (``.NAME.sha256``)."""
    path = Path(path)
    return path.with_name(f".{path.name}.sha256")


def record_sha256(path):
    """Record the SHA-256 of ``path`` beside it (:func:`sha256_record`); return it."""
    digest = file_sha256(path)
    with atomic_output(sha256_record(path)) as temporary:
        temporary.write_text(digest + "\n")
    return digest


def check_sha256(path, expected=None):
    """Raise a ValueError naming ``path`` unless its bytes have the recorded SHA-256.

    Parameters
    ----------
    path : str or Path
    expected : str, optional
        The digest recorded elsewhere; by default the record beside the file, or for a runs
        array the ``runs_sha256`` of its info JSON (same name, ``.json``). A file with neither
        is not checked.
    """
    if expected is None:
        expected = _recorded(Path(path))
    if expected and file_sha256(path) != expected:
        raise ValueError(
            f"{path}: its bytes are not those its step wrote (SHA-256 differs from the record): "
            "it was changed or damaged after the run; delete it and rerun to compute it again"
        )


def _recorded(path):
    record = sha256_record(path)
    if record.is_file():
        return record.read_text().strip()
    info = path.with_suffix(".json")
    if path.suffix == ".npy" and info.is_file():
        try:
            return json.loads(info.read_text()).get("runs_sha256")
        except (ValueError, AttributeError):
            raise ValueError(f"{info}: not a readable JSON file; delete it and its .npy and "
                             "rerun to compute them again") from None
    return None
