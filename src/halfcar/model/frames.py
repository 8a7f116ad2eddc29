"""Generated tables on disk, read back: CSV for the tables people read, NumPy's ``.npz`` for the large intermediates.

The closed-loop PSDs (``data/derived/spectra/``, 19 MB as CSV) are kept as ``.npz``: one array per column, in
the table's column order, at full double precision. A CSV takes a second to write and half a second to read at
this size; an ``.npz`` a few hundredths. The glue writes both kinds (:mod:`halfcar.glue.io`, atomically and with
deterministic bytes); every reader goes through :func:`read_table`.
"""

from __future__ import annotations

from pathlib import Path

NPZ = ".npz"


def read_table(path: str | Path):
    """The table at ``path`` as a DataFrame: an ``.npz`` of one array per column (in order), or a CSV file."""
    import numpy as np
    import pandas as pd

    if Path(path).suffix == NPZ:
        with np.load(path, allow_pickle=False) as columns:
            return pd.DataFrame({name: columns[name] for name in columns.files})
    return pd.read_csv(path)
