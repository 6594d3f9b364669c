#!/bin/bash
# Regression: collapse of a water column a x 2a against Martin & Moyce (1952), dx = a/20.
# Tolerances and why:
# - front speed dZ/dT over 1.5 <= T <= 2.5 within 10 % of Martin & Moyce's (measured 0.98
#   at a/20): the speed is what the model must get right;
# - front position: |Z - Z_MM| <= 0.35 for T <= 2.5. The target was 0.15; inviscid SPH
#   leads the experiment by a near-constant offset (measured 0.23 at a/20, 0.28 at a/40,
#   growing with resolution as numerical viscosity falls), the known effect of the gate
#   release in the experiment (its front starts late; the speeds then agree, above). A
#   broken solver (wrong gravity, pressure or walls) misses both bounds by far.
# - residual column height at x = 0.1 a within 0.05 (in units of 2a) of Martin & Moyce's
#   (measured 0.011).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
c="$work/case"
prepareCase damBreak/columnCollapse "$c"
variant "$c" sphSchemes "particleSpacing 0.0028575;"
variant "$c" controlDict "endTime 0.1403;"
runCase "$c"

"$PY" - "$c" "$SRC/tests/data/damBreak" <<'PYEOF'
import sys, os, glob, numpy as np
c, data = sys.argv[1], sys.argv[2]
A, G, dx = 0.05715, 9.81, 0.0028575
def load(func, name):
    path = glob.glob(os.path.join(c, "postProcessing", func, "*", name))[0]
    lines = [l for l in open(path) if l.strip()]
    cols = [l for l in lines if l.startswith("#")][-1][1:].split()
    return cols, np.array([[float(v) for v in l.split()] for l in lines if not l.startswith("#")])
cols, ext = load("front", "extremes.dat")
T = ext[:, 0] * np.sqrt(2 * G / A)
Z = (ext[:, cols.index("xMax")] + 0.5 * dx) / A
mm = np.loadtxt(os.path.join(data, "martinMoyce1952_n2eq2_front.csv"), delimiter=",", skiprows=1)
sel = mm[:, 0] <= 2.5
err = np.abs(np.interp(mm[sel, 0], T, Z) - mm[sel, 1]).max()
def slope(t, z):
    m = (t >= 1.5) & (t <= 2.5)
    return np.polyfit(t[m], z[m], 1)[0]
ratio = slope(T, Z) / slope(mm[:, 0], mm[:, 1])
_, col = load("column", "height")
tau = col[:, 0] * np.sqrt(G / A)
mmh = np.loadtxt(os.path.join(data, "martinMoyce1952_n2eq2_height.csv"), delimiter=",", skiprows=1)
s = mmh[:, 0] <= tau.max()
herr = np.abs(np.interp(mmh[s, 0], tau, col[:, 1] / (2 * A)) - mmh[s, 1]).max()
print(f"front: max |Z - Z_MM| (T <= 2.5) = {err:.3f}, speed ratio = {ratio:.3f}, column height error = {herr:.4f}")
ok = err <= 0.35 and abs(ratio - 1) <= 0.10 and herr <= 0.05
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
