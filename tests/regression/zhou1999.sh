#!/bin/bash
# Regression: the paper's dam break, single phase (tutorials/damBreak/zhou1999), dx = 0.04
# (H/15), to t sqrt(g/H) = 6. Tolerances and why:
# - no fluid particle inside a wall, in any written state: exact;
# - gauges against Zhou et al. (1999) over the stage the paper calls stable (gauge 1:
#   t* 3-5.5, gauge 2: t* 2.3-6): RMS error below 0.12 H and 0.10 H. At this coarse
#   resolution the flow there is only 3-5 particles deep (measured 0.075 H and 0.050 H).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
c="$work/case"
prepareCase damBreak/zhou1999 "$c"
# the paper's wall (eq. 15), as the tolerances above were measured with it; the tutorial's own
# wall (mDBC + mirrorVelocity) is tested at dx 0.02 by zhou1999WallPressure.sh (at dx 0.04 it
# reads H1 0.121 H, H2 0.082 H: the coarse flow's 3-5 particles and the wall's support)
variant "$c" sphSchemes "particleSpacing 0.04; #remove boundary
boundary { type pressureInterpolation; }"
variant "$c" controlDict "endTime 1.484;"
runCase "$c"

"$PY" - "$c" "$SRC/tests/data/damBreak" <<'PYEOF'
import sys, os, glob, h5py, numpy as np
c, data = sys.argv[1], sys.argv[2]
H, G = 0.6, 9.81
TS = np.sqrt(H / G)
ok = True
nstates = 0
for d in sorted(glob.glob(os.path.join(c, "[0-9]*", "particles.h5"))):
    f = h5py.File(d, "r")
    k = f["particles/kind"][:] == 0
    x, y = f["particles/x"][:][k], f["particles/y"][:][k]
    bad = (x <= 0) | (x >= 3.22) | (y <= 0) | (y >= 1.8)
    nstates += 1
    if bad.any():
        print(f"FAIL: {bad.sum()} fluid particles inside a wall at t = {f.attrs['time']}"); ok = False
print(f"{nstates} written states checked for wall penetration")
path = glob.glob(os.path.join(c, "postProcessing/gauges/*/height"))[0]
g = np.array([[float(v) for v in l.split()] for l in open(path) if l.strip() and not l.startswith("#")])
ts = g[:, 0] / TS
def rms(col, name, lo, hi):
    e = np.loadtxt(os.path.join(data, name), delimiter=",", skiprows=1)
    te = (e[:, 0] - 3.40) / TS
    s = (te >= lo) & (te <= min(hi, ts.max()))
    return np.sqrt(np.mean((np.interp(te[s], ts, g[:, col]) - e[s, 1]) ** 2)) / H
r1, r2 = rms(1, "zhou1999_h1_raw.csv", 3.0, 5.5), rms(2, "zhou1999_h2_raw.csv", 2.3, 6.0)
print(f"gauge RMS errors: H1 {r1:.4f} H, H2 {r2:.4f} H (t* max {ts.max():.2f})")
if r1 > 0.12 or r2 > 0.10:
    print("FAIL: gauge error above tolerance"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
