"""Read a CSV table of the workflow, or fail with one line naming the file."""

import pandas as pd

from .recorded_sha256 import check_sha256


def read_table(path, columns=(), **read_csv):
    """The table in ``path`` as a pandas frame, checked against its recorded SHA-256.

    Parameters
    ----------
    path : str or Path
        A CSV file a step of the workflow wrote (``metrics.write_table`` records its digest).
    columns : sequence of str
        Columns the reader needs; a table without one of them is an error.
    **read_csv
        Passed to :func:`pandas.read_csv`.

    Raises
    ------
    ValueError
        A missing, damaged, hand-edited or incomplete table, in one line that names it.
    """
    check_sha256(path)
    try:
        frame = pd.read_csv(path, **read_csv)
    except (OSError, ValueError, UnicodeDecodeError, pd.errors.ParserError) as error:
        raise ValueError(f"{path}: not a readable CSV table ({str(error).splitlines()[0]}); "
                         "delete it and rerun to compute it again") from None
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        raise ValueError(f"{path}: has no column {', '.join(missing)}; delete it and rerun "
                         "to compute it again")
    return frame
