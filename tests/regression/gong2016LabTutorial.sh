#!/bin/bash
# Regression: the laboratory wedge-drop tutorial's -test run
# (tutorials/wedgeEntry/gong2016Lab, ./Allrun -test), run in a copy of the tree with this build's
# binaries: the paper's iron wedge (breadth 0.1 m, 30 deg, 11.48 kg/m) entering at 1.981 m/s (the
# 0.2 m drop), free in y, two phases in a closed 0.4 x 0.3 m tank (0.2 m water under 0.1 m air;
# the tutorial's 0.9 x 0.975 m cut down: the bottom's sound echo returns 5.7 ms after the impact),
# air also in the gaps under the wedge's faces, dx = 0.005 (20 particles across the wedge), the
# paper's model (alpha 0.1 with the switch, XSPH 0.5, B = 7e5, chi = 1000 Pa, MLS every 20
# steps, pressureInterpolation), to t = 15 ms (Wagner's chine wetting: 10.1 ms).
#
# Asserted:
# - the run reaches t = 0.015 s (the solver stops on a NaN, an escaped particle or a density out
#   of range);
# - no fluid particle (water or air) inside the wedge at any of the 7 written times (every
#   2.5 ms; tolerance 0, as tests/regression/zhao1996Tutorial.sh). The chines are 30 deg tips,
#   thinner than dx/2 over their last 0.87 dx, where no body particle fits: before the
#   wall-penetration guard reached into such a tip (WallPenetrationGuard.H) an air particle lay
#   0.01 dx inside the left chine at t = 5 ms. Control: the triangle with its faces 1 dx further
#   out holds fluid, so the check can see a crossing;
# - the falling speed lies between the free-fall von Karman (upper) and Wagner (lower) curves,
#   d/dt[(M + m_a) V] = M g, from 2 ms to Wagner's chine wetting (10.1 ms):
#   shared/reference/README.md; the first 2 ms are the acoustic transient of the impact (the
#   wedge meets the air under its faces first). A force of the wrong sign, a wrong mass or a
#   missing gravity puts the wedge outside. Measured (2026-12-14): 0.35 .. 0.49 of the way from
#   von Karman's curve to Wagner's; the speed at Wagner's chine wetting is 1.097 x Wagner's.
# Measured (2026-12-14): the run 5,668 particles, 17,096 steps, 27 s with 2 threads, 60 s with one
# (beside another run).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/gong2016Lab "$work" -test
case="$TUTORIAL"
grep -h "Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" || true

"$PY" - "$case" "$SRC" <<'PYEOF'
import os, sys
import numpy as np
case, src = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools
dx, tEnd, M, beta, B, g = 0.005, 0.015, 11.48, 30.0, 0.1, 9.81
VI = np.sqrt(2 * g * 0.2)
hw = 0.5 * B * np.tan(np.radians(beta))
ok = True
last = sphtools.saved_times(case)[-1][0]
if abs(last - tEnd) > 1e-9:
    print(f"FAIL: the last written time is {last} s, not {tEnd} s"); ok = False
good, lines = sphtools.wedge_penetration(case, B, beta, dx, min_times=7)
print("\n".join(lines))
ok = ok and good

_, s = sphtools.postprocessing(case, "wedge", "bodyState.dat")
t, v = s[:, 0], -s[:, 5]
W = sphtools.wedge_entry_theory(t, VI, beta, B, 1000.0, M, g, "wagner")
K = sphtools.wedge_entry_theory(t, VI, beta, B, 1000.0, M, g, "vonKarman")
sel = (t >= 0.002) & (t <= W["tWet"])
frac = (K["V"][sel] - v[sel]) / (K["V"][sel] - W["V"][sel])
print(f"free fall 2-{1e3 * W['tWet']:.1f} ms: the speed from von Karman (0) to Wagner (1): "
      f"{frac.min():.2f} .. {frac.max():.2f} (tolerance: within 0 .. 1); at Wagner's chine wetting "
      f"{np.interp(W['tWet'], t, v) / W['VWet']:.3f} x Wagner's speed")
if not (frac.min() >= 0.0 and frac.max() <= 1.0):
    print("  FAIL: the falling speed leaves the von Karman - Wagner bounds"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
