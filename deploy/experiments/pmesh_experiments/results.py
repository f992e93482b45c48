"""Results of a sweep as files: the CSV (one row a run, each header naming its unit) and the
JSON summary (counts, failures with causes, and every metric aggregated over seeds)."""

import csv
import json
import math
from pathlib import Path


class Column:
    """One CSV column: a name, its unit ('' for none) and how to get it from a result."""

    def __init__(self, name, unit, get, doc=""):
        self.name, self.unit, self.get, self.doc = name, unit, get, doc

    @property
    def header(self):
        return f"{self.name} [{self.unit}]" if self.unit else self.name

    def value(self, result):
        try:
            v = self.get(result)
        except (KeyError, TypeError, IndexError):
            v = None
        if isinstance(v, float):
            return "" if not math.isfinite(v) else f"{v:.6g}"
        return "" if v is None else v


def metric(*path):
    def get(result):
        v = result["metrics"]
        for p in path:
            v = v[p]
        return v
    return get


def write_csv(path, columns, results):
    with Path(path).open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow([c.header for c in columns])
        for r in results:
            w.writerow([c.value(r) for c in columns])


def stats(values):
    """mean, min, max, n of the numbers among `values`."""
    xs = [float(v) for v in values if v is not None and v != ""]
    if not xs:
        return {"mean": None, "min": None, "max": None, "n": 0}
    return {"mean": sum(xs) / len(xs), "min": min(xs), "max": max(xs), "n": len(xs)}


def group(results, key):
    """Results grouped by key(result), in first-seen order."""
    groups = {}
    for r in results:
        groups.setdefault(key(r), []).append(r)
    return groups


def write_json(path, summary):
    Path(path).write_text(json.dumps(summary, indent=1, sort_keys=False) + "\n")
