"""gig.load: a sweep's folder as pandas DataFrames.

    study = gig.load("out/paired")
    study.points     # sweep.csv: one row per point, axes and metrics as columns
    study.summary    # the statistics per group and metric (sweep.json, in full)
    study.paired     # the paired comparisons per comparison, group and metric
"""

import json
import pathlib

from . import sweep_csv


def _pandas():
    """pandas, imported only when a sweep is read (``import gig`` works without it)."""
    try:
        import pandas
    except ImportError as e:
        raise ImportError("gig.load needs pandas: install Debian's python3-pandas "
                          "(or `pip install pandas`)") from e
    return pandas


def _key(value):
    """A JSON value as a dict key (maps compare equal whatever their key order)."""
    return json.dumps(value, sort_keys=True)


class Study:
    """What gig.load (and gig.sweep) return: a sweep's folder as frames.

    ``points``: sweep.csv as a DataFrame, one row per point in point order,
    its columns those of sweep.csv (``index``, ``id``, one per axis named by
    its path, ``seed``, ``repeat``, ``status``, the metrics, ``error``):
    integer columns int64 (Int64 when a cell is empty), numbers float64 with
    exactly the doubles gig wrote, empty cells NaN, text as text (an axis of
    maps or lists holds the value's JSON text, as in sweep.csv).

    ``summary``: the statistics per group and metric (the group columns,
    ``metric``, ``n``, ``mean``, ``median``, ``std``, ``ci95_low``,
    ``ci95_high``, ``interval``), with full precision (summary.csv rounds
    to 6 digits).

    ``paired``: one row per comparison, group and metric of a sweep with
    ``pair_by`` (an empty frame without): ``side_a``, ``side_b`` (the
    names, else the values' text), the group columns, ``metric``,
    ``better``, ``n`` (pairs), ``mean``, ``median``, ``std``, ``ci95_low``,
    ``ci95_high`` (paired Student-t), ``median_ci95_low``,
    ``median_ci95_high`` (bootstrap), ``range_low``, ``range_high``,
    ``clipped``, ``a_better``, ``b_better``, ``ties``, ``incomplete``
    (pairs left out), ``wilcoxon_n``, ``wilcoxon_w``, ``wilcoxon_p``,
    ``wilcoxon`` (the method).

    ``names``: {axis: {cell text: name}} from ``compare.names``;
    ``pairing``: sweep.json's pairing (``pair_by``, ``axis``,
    ``comparisons``, the methods; None without); ``warnings``: sweep.json's warnings; ``sweep``: sweep.json as a dict;
    ``dir``: the folder.
    """

    def __init__(self, directory, points, summary, paired, document, texts):
        self.dir = directory
        self.points = points
        self.summary = summary
        self.paired = paired
        self.sweep = document
        self.warnings = list(document.get("warnings", []))
        self.pairing = document.get("pairing")
        self.names = _axis_names(document, texts)

    def to_csv(self, path=None):
        """``points`` as gig writes sweep.csv (the text; written to ``path``
        when given). Equal to the folder's sweep.csv when ``points`` is
        unchanged (a double cell may differ in its last digits where gig
        wrote a longer decimal of the same double)."""
        text = sweep_csv.frame_csv(_pandas(), self.points)
        if path is not None:
            pathlib.Path(path).write_text(text, encoding="utf-8")
        return text

    def __repr__(self):
        counts = self.sweep.get("counts", {})
        return (f"Study({str(self.dir)!r}, points={len(self.points)}, "
                f"finished={counts.get('finished')}, paired rows={len(self.paired)})")


def _axis_texts(document, points):
    """{axis: {key of a value: its sweep.csv text}}, from the points' rows."""
    texts = {}
    for axis in document.get("axes", []):
        name = axis["name"]
        if name not in points.columns:
            continue
        column = texts.setdefault(name, {})
        cells = dict(zip(points["index"], points[name]))
        for point in document.get("points", []):
            if point.get("index") in cells:
                column.setdefault(_key(point.get("axes", {}).get(name)), cells[point["index"]])
    return texts


def _text_of(texts, axis, value):
    """The sweep.csv text of one value of an axis (its JSON text when no point has it)."""
    found = texts.get(axis, {}).get(_key(value))
    if found is not None:
        return found
    return value if isinstance(value, str) else json.dumps(value, separators=(",", ":"), ensure_ascii=False)


def _axis_names(document, texts):
    """{compare axis: {cell text: name}} from the pairing's comparisons."""
    pairing = document.get("pairing") or {}
    axis = pairing.get("axis")
    if not axis:
        return {}
    names = {}
    for c in pairing.get("comparisons", []):
        for value, name in zip((c.get("a"), c.get("b")), c.get("names") or []):
            if name:
                names[_text_of(texts, axis, value)] = name
    return {axis: names}


def _axis_kinds(document, header):
    """Text for an axis with a value that is not a number (a string "1"
    stays "1"); the cells decide for the other columns."""
    kinds = {c: "text" for c in sweep_csv.TEXT_COLUMNS}
    for axis in document.get("axes", []):
        values = axis.get("values", [])
        if any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in values):
            kinds[axis["name"]] = "text"
    return {c: kinds[c] for c in header if c in kinds}


def read_points(pd, directory, document):
    header, rows = sweep_csv.read_cells(directory / "sweep.csv")
    kinds = _axis_kinds(document, header)
    columns = {}
    for i, name in enumerate(header):
        cells = [row[i] for row in rows]
        columns[name] = sweep_csv.typed_column(pd, cells, kinds.get(name) or sweep_csv.column_kind(cells, name))
    return pd.DataFrame(columns, columns=header)


def _group_cells(texts, group_axes, group):
    return {a: _text_of(texts, a, group[a]) if a in group else None for a in group_axes}


NUMBERS = {"mean", "median", "std", "ci95_low", "ci95_high", "median_ci95_low", "median_ci95_high",
           "range_low", "range_high", "wilcoxon_w", "wilcoxon_p"}


def _frame(pd, records, columns, integers=()):
    """int64 for counts, float64 (NaN for null) for numbers, the rest as it is."""
    frame = pd.DataFrame(records, columns=columns)
    for c in columns:
        if c in integers:
            frame[c] = frame[c].astype("int64")
        elif c in NUMBERS:
            frame[c] = frame[c].astype("float64")
    return frame


STAT_COLUMNS = ["metric", "n", "mean", "median", "std", "ci95_low", "ci95_high", "interval"]


def summary_frame(pd, document, texts):
    stats = document.get("statistics", [])
    group_axes = list(document.get("group_by", []))
    records = []
    for s in stats:
        record = _group_cells(texts, group_axes, s.get("group", {}))
        record.update({c: s.get(c) for c in STAT_COLUMNS})
        records.append(record)
    return _frame(pd, records, group_axes + STAT_COLUMNS, integers={"n"})


PAIRED_COLUMNS = ["metric", "better", "n", "mean", "median", "std", "ci95_low", "ci95_high",
                  "median_ci95_low", "median_ci95_high", "range_low", "range_high", "clipped",
                  "a_better", "b_better", "ties", "incomplete", "wilcoxon_n", "wilcoxon_w",
                  "wilcoxon_p", "wilcoxon"]
PAIRED_INTEGERS = {"n", "a_better", "b_better", "ties", "incomplete", "wilcoxon_n"}


def _side(texts, axis, comparison, which, index):
    names = comparison.get("names") or []
    if index < len(names) and names[index]:
        return names[index]
    return _text_of(texts, axis, comparison.get(which))


def paired_frame(pd, document, texts):
    rows = document.get("paired_statistics", [])
    axis = (document.get("pairing") or {}).get("axis")
    group_axes = []
    for row in rows:
        for a in row.get("group", {}):
            if a not in group_axes:
                group_axes.append(a)
    records = []
    for row in rows:
        comparison = row.get("comparison", {})
        record = {"side_a": _side(texts, axis, comparison, "a", 0),
                  "side_b": _side(texts, axis, comparison, "b", 1)}
        record.update(_group_cells(texts, group_axes, row.get("group", {})))
        wilcoxon = row.get("wilcoxon", {})
        span = row.get("range") or [None, None]
        record.update({
            "metric": row.get("metric"), "better": row.get("better"), "n": row.get("pairs"),
            "mean": row.get("mean"), "median": row.get("median"), "std": row.get("std"),
            "ci95_low": row.get("ci95_low"), "ci95_high": row.get("ci95_high"),
            "median_ci95_low": row.get("median_ci95_low"), "median_ci95_high": row.get("median_ci95_high"),
            "range_low": span[0], "range_high": span[1], "clipped": ",".join(row.get("clipped", [])),
            "a_better": row.get("a_better"), "b_better": row.get("b_better"), "ties": row.get("ties"),
            "incomplete": len(row.get("incomplete", [])), "wilcoxon_n": wilcoxon.get("n"),
            "wilcoxon_w": wilcoxon.get("w_plus"), "wilcoxon_p": wilcoxon.get("p"),
            "wilcoxon": wilcoxon.get("method"),
        })
        records.append(record)
    return _frame(pd, records, ["side_a", "side_b"] + group_axes + PAIRED_COLUMNS, integers=PAIRED_INTEGERS)


def load(directory):
    """A sweep's folder (what ``gig sweep -o DIR`` wrote) as a gig.Study:
    ``points`` (sweep.csv), ``summary`` and ``paired`` (sweep.json's
    statistics, in full precision). Needs pandas."""
    pd = _pandas()
    directory = pathlib.Path(directory)
    for name in ("sweep.csv", "sweep.json"):
        if not (directory / name).is_file():
            raise FileNotFoundError(f"{directory}: no {name} (not a folder `gig sweep -o` wrote)")
    document = json.loads((directory / "sweep.json").read_text(encoding="utf-8"))
    if document.get("format") != "gig-sweep":
        raise ValueError(f"{directory / 'sweep.json'}: format is {document.get('format')!r}, not 'gig-sweep'")
    points = read_points(pd, directory, document)
    texts = _axis_texts(document, points)
    return Study(directory, points, summary_frame(pd, document, texts), paired_frame(pd, document, texts), document,
                 texts)
