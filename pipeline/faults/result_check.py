"""What a fault may have lost: unreadable outputs, and tables unlike an uninterrupted run's."""

import json
from pathlib import Path

from pipeline.read_array import read_array
from pipeline.read_table import read_table

#: Tables whose bytes depend on the run itself (wall times), not on what it computes.
TIMED = {"runtime.csv"}


def _readable(path):
    suffix = path.suffix.lower()
    if suffix == ".npy":
        read_array(path)
    elif suffix == ".csv":
        read_table(path)
    elif suffix == ".json":
        json.loads(path.read_text())
    elif suffix == ".png":
        if not path.read_bytes().endswith(b"IEND\xaeB`\x82"):
            raise ValueError(f"{path}: a PNG without its end")
    elif suffix == ".pdf":
        if b"%%EOF" not in path.read_bytes()[-64:]:
            raise ValueError(f"{path}: a PDF without its end")
    elif suffix == ".ply":
        import trimesh

        mesh = trimesh.load(path, process=False, force="mesh")
        if len(mesh.faces) == 0:
            raise ValueError(f"{path}: a PLY without facets")


def damaged_outputs(results):
    """Every file of ``results`` that cannot be read whole, with why.

    Parameters
    ----------
    results : Path
        A ``results/`` folder.

    Returns
    -------
    list of str
        One line per damaged file; hidden files (temporaries, SHA-256 records) are skipped.
    """
    damaged = []
    for path in sorted(Path(results).rglob("*")):
        if not path.is_file() or any(part.startswith(".") for part in path.relative_to(results).parts):
            continue
        try:
            _readable(path)
        except Exception as error:  # noqa: BLE001 - any failure to read is damage to report
            damaged.append(f"{path}: {str(error).splitlines()[0] if str(error) else type(error).__name__}")
    return damaged


def differing_tables(results, reference, only=None):
    """The tables of ``results/tables`` whose bytes differ from (or are missing against) those
    of ``reference/tables``, the timed ones (:data:`TIMED`) left out; ``only`` names the
    tables to compare when the reference has more."""
    ours, theirs = Path(results) / "tables", Path(reference) / "tables"
    names = {p.name for p in theirs.glob("*.csv")} | {p.name for p in ours.glob("*.csv")}
    names = names & set(only) if only is not None else names
    if not names - TIMED:
        return ["no table to compare"]
    return sorted(name for name in names - TIMED
                  if not (ours / name).is_file() or not (theirs / name).is_file()
                  or (ours / name).read_bytes() != (theirs / name).read_bytes())
