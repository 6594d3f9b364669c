#!/bin/bash
# Regression: the laboratory wedge drop's closing air cavity, the tutorial's -coarse run
# (tutorials/wedgeEntry/gong2016Lab, ./Allrun -coarse): the paper's iron wedge (breadth 0.1 m,
# 30 deg, 11.48 kg/m) entering at 1.981 m/s water 0.6 m deep in the paper's closed 0.9 x 0.975 m
# tank, two phases, dx = 0.01 (10 particles across the wedge), the paper's model (alpha 0.1 with
# the switch, XSPH 0.5, B = 7e5, chi = 1000 Pa, MLS every 20 steps, pressureInterpolation), to
# t = 0.27 s. The cavity the wedge opens behind it pinches off 0.1 m under the surface (deep
# closure) and leaves a bubble on the wedge's back; the paper reports the closure at 0.235 s.
#
# Asserted:
# - the run reaches t = 0.27 s;
# - the cavity function object (sampled every 0.2 ms) finds the first closed cavity at
#   0.235 +- 0.015 s. Reason: the paper's time (its experiment and its SPH agree on the closure);
#   our dx 0.01 and 0.005 (the tutorial's default) runs agree to 0.2 ms, so the tolerance is
#   for the paper's setting we do not know (its time origin: read as after the impact, see the
#   tutorial's Allrun) rather than for resolution. A cavity that never closes, or closes at the
#   release-time reading's 33 ms, fails. Measured (2026-12-14): 0.2382 s (dx 0.005: 0.2382 s);
# - after the closure a closed cavity is found in at least 90 % of the samples (measured 95.6 %:
#   a few samples see the bubble split below minParticles or touch the open air at the pinch);
# - the bubble sits on the wedge's back: its centroid within B/4 of the axis, above the wedge's
#   top and less than 0.1 m above it, below the still surface. Measured: |x| <= 0.0043 m,
#   0.034-0.042 m above the top;
# - it holds the water's pressure: its volume-weighted mean pressure, averaged over the samples
#   after the closure, is 0.5-1.5 x chi + rho_w g (depth of its centroid). Reason: the bubble
#   breathes (0.8-6.4 kPa at dx 0.01), so one sample says little, but on average it balances
#   the water around it; open air would read chi, 0.28 x. Measured: 0.85 (dx 0.005: 0.76);
# - its volume stays within 10 % of its first value. Reason: at B = 7e5 the air's bulk modulus
#   is about 1e6 Pa, so the pressure swings change the volume by under 1 %; what changes the
#   sum is particles at its edge joining or leaving the cluster (one particle is 1.6 % of the
#   bubble at dx 0.01), so 10 % is several particles: air gained or lost. Measured: 3.6 % (62 cm^2);
# - no fluid particle inside the wedge at the 20 written times (tolerance 0; sphtools.wedge_penetration,
#   whose control with the faces 1 dx further out must find fluid).
# Measured (2026-12-14): 9,891 particles, 153,603 steps, 14-17 minutes on one thread (25 beside
# another run).
# ctest-timeout: 2400
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/gong2016Lab "$work" -coarse
case="$TUTORIAL"
grep -h "Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" || true

"$PY" - "$case" "$SRC" <<'PYEOF'
import os, sys
import numpy as np
case, src = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools
dx, tEnd, beta, B, rho, g, chi = 0.01, 0.27, 30.0, 0.1, 1000.0, 9.81, 1000.0
hw = 0.5 * B * np.tan(np.radians(beta))
ok = True
last = sphtools.saved_times(case)[-1][0]
if abs(last - tEnd) > 1e-9:
    print(f"FAIL: the last written time is {last} s, not {tEnd} s"); ok = False

names, c = sphtools.postprocessing(case, "cavity", "cavity.dat")
_, s = sphtools.postprocessing(case, "wedge", "bodyState.dat")
t, n = c[:, 0], c[:, 1]
col = {k: c[:, names.index(k)] for k in ("volume_1", "p_1", "x_1", "y_1")}
closed = np.nonzero(n > 0)[0]
if not len(closed):
    print("FAIL: no closed cavity up to t = 0.27 s (the paper: closed at 0.235 s)")
    sys.exit(1)
tc = t[closed[0]]
print(f"first closed cavity at t = {tc:.4f} s (the paper 0.235 s, tolerance 0.015 s)")
if abs(tc - 0.235) > 0.015:
    print("  FAIL: the closure time"); ok = False
after = t >= tc
frac = float((n[after] > 0).mean())
print(f"closed in {100 * frac:.1f} % of the {after.sum()} samples after it (tolerance >= 90 %)")
if frac < 0.9:
    print("  FAIL: the cavity does not stay closed"); ok = False
sel = closed
top = np.interp(t[sel], s[:, 0], s[:, 2]) - 2 * hw / 3 + hw      # the wedge's top (centroid 2/3 hw up)
x1, y1, p1, v1 = (col[k][sel] for k in ("x_1", "y_1", "p_1", "volume_1"))
print(f"centroid: |x| <= {np.abs(x1).max():.4f} m (tolerance {B / 4} m), {(y1 - top).min():.4f} .. "
      f"{(y1 - top).max():.4f} m above the wedge's top (tolerance 0 .. 0.1 m), y <= {y1.max():.4f} m")
if np.abs(x1).max() > B / 4 or (y1 - top).min() <= 0 or (y1 - top).max() >= 0.1 or y1.max() >= 0:
    print("  FAIL: the cavity is not the bubble on the wedge's back"); ok = False
ratio = float(p1.mean() / (chi + rho * g * (-y1)).mean())
print(f"mean pressure {p1.mean():.0f} Pa = {ratio:.3f} x chi + rho g depth (tolerance 0.5 .. 1.5); "
      f"range {p1.min():.0f} .. {p1.max():.0f} Pa")
if not 0.5 <= ratio <= 1.5:
    print("  FAIL: the bubble does not hold the water's pressure"); ok = False
dv = float(np.abs(v1 / v1[0] - 1).max())
print(f"volume {1e4 * v1[0]:.1f} cm^2, within {100 * dv:.1f} % of it after the closure (tolerance 10 %)")
if dv > 0.1:
    print("  FAIL: the bubble gains or loses air"); ok = False

good, lines = sphtools.wedge_penetration(case, B, beta, dx, min_times=15)
print("\n".join(lines))
ok = ok and good
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
