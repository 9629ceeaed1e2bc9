"""sweep.csv's cells as typed columns, and back as gig writes them.

gig writes a cell as the JSON text of its value (nlohmann::json's dump): a
string as it is, an integer in decimal, a double as a round-trip decimal
(json_number.py; always with a "." or an exponent, so that 2.0 is "2.0"),
null as an empty cell and NaN as "null". Read back with Python's float()
(correctly rounded), a double cell gives exactly the double gig wrote.
"""

import csv
import io
import math
import re

from .json_number import json_number_text

_INTEGER = re.compile(r"-?(0|[1-9][0-9]*)\Z")
_NUMBER = re.compile(r"-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?\Z")

# Text columns whatever their cells look like; gig's integer metrics (an
# integer column even when every cell is empty, e.g. while points are pending).
TEXT_COLUMNS = ("id", "status", "error")
INTEGER_COLUMNS = ("index", "steps", "solves", "solver_failures")


def read_cells(path):
    """The header and the rows of a CSV file, as gig writes them (RFC 4180)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty (no header line)")
    header, body = rows[0], rows[1:]
    for number, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}:{number}: {len(row)} cells, the header has {len(header)}")
    return header, body


def column_kind(cells, name=""):
    """"int" when every non-empty cell is an integer, "float" when every one
    is a number (or "null", a non-finite double), else "text". A column of
    empty cells is float (all NaN, as pandas reads one), or int for gig's
    integer metrics."""
    filled = [c for c in cells if c != ""]
    if all(_INTEGER.match(c) for c in filled) and (filled or name in INTEGER_COLUMNS):
        return "int"
    if all(c == "null" or _NUMBER.match(c) for c in filled):
        return "float"
    return "text"


def parse_float(cell):
    if cell in ("", "null"):
        return math.nan
    return float(cell)


def typed_column(pd, cells, kind):
    """A pandas Series of the cells: int64 (Int64 with <NA> where empty),
    float64 (NaN where empty) or object strings (NaN where empty)."""
    if kind == "int":
        values = [None if c == "" else int(c) for c in cells]
        if any(v is None for v in values):
            return pd.array(values, dtype="Int64")
        return pd.array(values, dtype="int64")
    if kind == "float":
        return pd.array([parse_float(c) for c in cells], dtype="float64")
    return pd.array([math.nan if c == "" else c for c in cells], dtype=object)


def cell_text(value, missing):
    """A frame's value as gig's cell: "" where ``missing(value)`` (NaN,
    <NA>, None), integers in decimal, doubles as json_number_text, strings
    as they are."""
    if hasattr(value, "dtype"):  # NumPy scalars
        value = value.item()
    if missing(value):
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return json_number_text(value)
    return str(value)


def csv_line(cells):
    """One line as gig's CsvLine writes it: quoted when a cell holds a comma,
    a quote, a line break, or starts or ends with a space."""
    out = []
    for c in cells:
        if any(ch in c for ch in ',"\r\n') or (c and (c[0] == " " or c[-1] == " ")):
            out.append('"' + c.replace('"', '""') + '"')
        else:
            out.append(c)
    return ",".join(out) + "\n"


def frame_csv(pd, frame):
    """The frame as gig writes sweep.csv: its columns in order, every cell
    as cell_text."""
    out = io.StringIO()
    out.write(csv_line([str(c) for c in frame.columns]))
    for row in frame.itertuples(index=False, name=None):
        out.write(csv_line([cell_text(v, pd.isna) for v in row]))
    return out.getvalue()
