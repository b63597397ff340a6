"""Reading literature tables (CSV with a unit in every column name and a source column).

Every loader in spine_mj goes through :func:`read_table`, which checks the columns once and names
the file, row and field of anything malformed.
"""

from __future__ import annotations

import csv
import math
from importlib import resources
from pathlib import Path

from spine_mj.errors import InputError

DATA_DIR = Path(str(resources.files("spine_mj") / "data"))
"""Folder of the built-in data tables."""


def data_path(name: str) -> Path:
    """Path of a built-in data table, e.g. ``data_path("cervical_placement.csv")``."""
    return DATA_DIR / name


def read_table(
    path: Path, *, text: tuple[str, ...], numbers: tuple[str, ...], optional: tuple[str, ...] = ()
) -> list[dict[str, str | float]]:
    """Reads a CSV table and converts its numeric columns.

    Args:
        path: the CSV file.
        text: columns kept as strings (besides ``source``, which every table must have).
        numbers: columns that must hold finite numbers.
        optional: numeric columns that may be empty (read as NaN).

    Returns:
        One dict per row, numbers as floats.

    Raises:
        InputError: naming the file, row (1-based, header excluded) and column of a missing column,
            an empty or non-numeric cell.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: data file not found")
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        missing = [c for c in (*text, *numbers, *optional, "source") if c not in header]
        if missing:
            raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
        rows = [_convert(path, i, row, numbers, optional) for i, row in enumerate(reader, 1)]
    if not rows:
        raise InputError(f"{path}: the table has no rows")
    return rows


def _convert(path, index, row, numbers, optional):
    out: dict[str, str | float] = {k: (v or "").strip() for k, v in row.items() if k is not None}
    if None in row:
        raise InputError(f"{path}: row {index}: more cells than columns")
    for col in (*numbers, *optional):
        cell = out[col]
        if cell == "" and col in optional:
            out[col] = math.nan
            continue
        try:
            value = float(cell)
        except ValueError:
            raise InputError(
                f"{path}: row {index}: column {col!r} must be a number, got {cell!r}"
            ) from None
        if not math.isfinite(value):
            raise InputError(f"{path}: row {index}: column {col!r} must be finite, got {cell!r}")
        out[col] = value
    return out


def require_positive(path: Path, rows: list[dict], columns: tuple[str, ...], key: str) -> None:
    """Raises InputError naming file, item and column of any value that is not > 0."""
    for i, row in enumerate(rows, 1):
        for col in columns:
            if not row[col] > 0:
                raise InputError(
                    f"{path}: row {i} ({row[key]}): column {col!r} must be > 0, got {row[col]}"
                )
