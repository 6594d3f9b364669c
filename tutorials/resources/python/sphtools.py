"""Shared helpers for the tutorials' plot and validation scripts.

Reads the OpenFOAM-style files the solver writes (postProcessing/<name>/<t0>/<file>,
log.twoPhaseSph) and writes postProcessing/validation.dat, the one-line summary
(resolution, particles, steps, wall time, particle-steps/s, error metrics) from
which speed-against-error tables are made.

Run with /usr/bin/python3 (Debian's numpy and matplotlib), as etc/RunFunctions does.
"""
import os
import re
import sys

import numpy as np

PROJECT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
REFERENCE = os.path.join(PROJECT, "tests", "data")


def read_probe_file(path):
    """Return (column names, 2-D array with time first) of a postProcessing file."""
    header = []
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if not rows:
                    header.append(s[1:].split())
                continue
            rows.append([float(v) for v in s.split()])
    names = header[-1] if header else []
    return names, np.array(rows, dtype=float).reshape(-1, len(rows[0]) if rows else 0)


def postprocessing(case, function, filename):
    """Concatenate the files of every start-time directory of a function object
    (a restarted run writes a new one), later starts overriding earlier times."""
    base = os.path.join(case, "postProcessing", function)
    if not os.path.isdir(base):
        sys.exit(f"{base}: no such function object output; did the run finish?")
    starts = sorted(os.listdir(base), key=float)
    names, data = None, None
    for s in starts:
        p = os.path.join(base, s, filename)
        if not os.path.exists(p):
            continue
        n, d = read_probe_file(p)
        if data is None or len(d) == 0:
            names, data = n, d
        else:
            data = np.vstack([data[data[:, 0] < d[0, 0]], d])
    if data is None:
        sys.exit(f"{base}/*/{filename}: not found")
    return names, data


def run_summary(case, app="twoPhaseSph"):
    """Parse the 'Run summary' line of log.<app>."""
    path = os.path.join(case, f"log.{app}")
    out = {"particles": float("nan"), "steps": float("nan"), "wallTime": float("nan"),
           "particleStepsPerSecond": float("nan"), "threads": float("nan")}
    if not os.path.exists(path):
        return out
    pat = re.compile(r"Run summary: (\d+) particles, (\d+) steps, ([0-9.eE+-]+) s wall, "
                     r"([0-9.eE+-]+) particle-steps/s, .*?(\d+) thread")
    with open(path) as f:
        for line in f:
            m = pat.search(line)
            if m:
                out = {"particles": int(m.group(1)), "steps": int(m.group(2)),
                       "wallTime": float(m.group(3)), "particleStepsPerSecond": float(m.group(4)),
                       "threads": int(m.group(5))}
    return out


def dictionary_value(case, relpath, key):
    """Value of a top-level 'key value;' entry of a case dictionary (simple files)."""
    with open(os.path.join(case, relpath)) as f:
        text = re.sub(r"/\*.*?\*/", "", f.read(), flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"(?m)^\s*" + re.escape(key) + r"\s+([^;]+);", text)
    return m.group(1).strip() if m else None


def write_validation(case, fields):
    """postProcessing/validation.dat: '# key ...' then 'value ...'."""
    path = os.path.join(case, "postProcessing", "validation.dat")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    keys = list(fields)

    def fmt(v):
        if isinstance(v, float):
            return f"{v:.6g}"
        return str(v)
    with open(path + ".tmp", "w") as f:
        f.write("# " + " ".join(keys) + "\n")
        f.write(" ".join(fmt(fields[k]) for k in keys) + "\n")
    os.replace(path + ".tmp", path)
    return path


def read_csv(name):
    """A reference CSV of tests/data (header line skipped)."""
    return np.loadtxt(os.path.join(REFERENCE, name), delimiter=",", skiprows=1)


def matplotlib_pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
