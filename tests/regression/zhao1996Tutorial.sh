#!/bin/bash
# Regression: the wedge-entry tutorial's -test run (tutorials/wedgeEntry/zhao1996,
# ./Allrun -test), run in a copy of the tree with this build's binaries: a 30 deg wedge of
# breadth 0.5 m whose apex touches still water at 6.15 m/s, in a 2 x 1 m open tank, dx = 0.02,
# the tutorial's default model (since 2026-12-17: phaseInterface Rezavand2020, physical air
# c0 = 343 m/s, the air by summation; otherwise the paper's: alpha 0.1 with the switch, XSPH
# 0.5, water B = 7e5, chi = 1000 Pa, MLS every 20 steps for the water, pressureInterpolation;
# before, the paper's terms with B = 7e5 for the air too), to t = 20 ms (the chine wets at Wagner's 16.7 ms); three
# runs: free fall (241 kg/m) with an air box around the wedge (two phases), the same without
# air (singlePhase/), and a constant 6.15 m/s without air (constantVelocity/).
#
# Asserted:
# - each run reaches t = 20 ms (the solver stops with an error on a NaN, an escaped particle or
#   a density out of range, so reaching the end means none happened);
# - no fluid particle (water or air) inside the wedge at any written time (every 2.5 ms, 9
#   times per run) of the three runs ("no fluid particle enters the wedge"): the
#   wedge's triangle placed from the forces function object's bodyState.dat (x, y, theta;
#   sphtools.fluid_inside_body); tolerance zero, as tests/regression/wedgeWagner.sh since the
#   wall-penetration guard covers the ends of the faces (before, it left a gap at the apex and
#   a particle 0.17 dx inside). Measured (2026-12-14): none in all three runs (the default
#   run's constant-speed case had one 0.05 dx inside at one of 17 times). Control: the same
#   check with the wedge's faces moved 1 dx outwards finds the water wetting them;
# - single and two phases fall alike before any cavity can close (the paper, Fig. 13: "almost
#   no difference" in the first 0.02 s): the largest difference of the two free-fall speeds over
#   0-20 ms is below 10 % of the speed the single-phase wedge loses by 20 ms. Reason: the air
#   (1/1000 of water's density) changes the force on a 30 deg wedge by about that ratio, so a
#   physical difference would be far smaller; what differs at dx = 0.02 is numerical (the air at
#   the jets' roots and the chines), and the loss is the signal the two runs must share.
#   Measured (2026-12-17, the default): 0.068 m/s of a 1.31 m/s loss (5.2 %). With the paper's
#   terms (2026-12-14): 0.098 m/s of a 1.31 m/s loss (7.5 %; 0.075 of 1.17 before the wall guard's
#   window was narrowed to particles that can just have crossed); with air also under the
#   wedge's faces (geometry airUnderWedge 1, at maxCo 0.2, with the old guard: Allrun header)
#   0.21 m/s (18 %): the test can fail;
# - the free-fall speed lies between the free-fall von Karman (the upper) and Wagner (the lower
#   bound) curves, d/dt[(M + m_a) V] = M g, from 4 ms to Wagner's chine wetting (16.7 ms), in
#   both free-fall runs: Wagner's added mass is an upper bound of the early stage and von
#   Karman's a lower one (shared/reference/README.md). Measured (2026-12-17): the speed lies
#   0.43-0.63 (single phase) and 0.36-0.61 (two phases) of the way from von Karman's curve to
#   Wagner's (the paper's terms, 2026-12-14: 0.27-0.63 and 0.20-0.74).
#   A force of the wrong sign, a wrong mass or a missing gravity puts the wedge outside;
# - the constant-speed force, F / (rho V^3 t) averaged from 2 ms to 0.9 x Wagner's chine
#   wetting (13.4 ms), lies between von Karman's 9.42 and Wagner's 23.25. Measured: 15.6.
# Measured (2026-12-17, 2 threads): two-phase run 6,671 particles, 1,021 steps, 4.5 s (the
# paper's terms, 2026-12-14, one thread: 5,747 steps, 17-24 s).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/zhao1996 "$work" -test
case="$TUTORIAL"
grep -h "Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" "$case/singlePhase/log.twoPhaseSph" \
    "$case/constantVelocity/log.twoPhaseSph" || true

"$PY" - "$case" "$SRC" <<'PYEOF'
import os, sys
import numpy as np
case, src = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools
dx, tEnd, V0, M, beta, B = 0.02, 0.02, 6.15, 241.0, 30.0, 0.5
ok = True
runs = {"twoPhase": case, "singlePhase": os.path.join(case, "singlePhase"),
        "constantVelocity": os.path.join(case, "constantVelocity")}
speed = {}
for name, c in runs.items():
    last = sphtools.saved_times(c)[-1][0]
    _, s = sphtools.postprocessing(c, "wedge", "bodyState.dat")
    speed[name] = (s[:, 0], -s[:, 5])
    if abs(last - tEnd) > 1e-9:
        print(f"{name}: FAIL: the last written time is {last} s, not {tEnd} s"); ok = False
    # sphtools.wedge_penetration: tolerance 0, and the control with the faces 1 dx further out
    # (the triangle grown by 1.3 about its centroid) must hold the water wetting the faces
    good, lines = sphtools.wedge_penetration(c, B, beta, dx, min_times=9, label=f"{name}: ")
    print("\n".join(lines))
    ok = ok and good

# single vs two phases
(t1, v1), (t2, v2) = speed["singlePhase"], speed["twoPhase"]
grid = np.linspace(0.0, tEnd, 1001)
d = np.abs(np.interp(grid, t2, v2) - np.interp(grid, t1, v1))
loss = V0 - np.interp(tEnd, t1, v1)
print(f"free fall, single vs two phases over 0-{1e3 * tEnd:.0f} ms: largest speed difference {d.max():.3f} m/s "
      f"at {1e3 * grid[np.argmax(d)]:.1f} ms, {100 * d.max() / loss:.1f} % of the single-phase loss "
      f"{loss:.3f} m/s (tolerance 10 %)")
if d.max() > 0.1 * loss:
    print("  FAIL: the single- and two-phase wedges fall differently before any cavity"); ok = False

# free fall between the von Karman and Wagner free-fall curves
for name in ("singlePhase", "twoPhase"):
    t, v = speed[name]
    W = sphtools.wedge_entry_theory(t, V0, beta, B, 1000.0, M, 9.81, "wagner")
    K = sphtools.wedge_entry_theory(t, V0, beta, B, 1000.0, M, 9.81, "vonKarman")
    sel = (t >= 0.004) & (t <= W["tWet"])
    frac = (K["V"][sel] - v[sel]) / (K["V"][sel] - W["V"][sel])
    print(f"{name}: free fall 4-{1e3 * W['tWet']:.1f} ms: from von Karman (0) to Wagner (1): "
          f"{frac.min():.2f} .. {frac.max():.2f}")
    if not (frac.min() >= 0.0 and frac.max() <= 1.0):
        print("  FAIL: the falling speed leaves the von Karman - Wagner bounds"); ok = False

# constant speed: the force between the bounds
_, f = sphtools.postprocessing(runs["constantVelocity"], "wedge", "forces.dat")
tw = sphtools.wedge_entry_theory(np.array([0.0]), V0, beta, B)["tWet"]
sel = (f[:, 0] > 0.002) & (f[:, 0] < 0.9 * tw)
ratio = float(np.mean(f[sel, 2] / (1000.0 * V0 ** 3 * f[sel, 0])))
vk, wagner = np.pi / np.tan(np.radians(beta)) ** 2, np.pi ** 3 / (4 * np.tan(np.radians(beta)) ** 2)
print(f"constant 6.15 m/s: F / (rho V^3 t) over 2-{0.9e3 * tw:.1f} ms = {ratio:.2f} "
      f"(von Karman {vk:.2f}, Wagner {wagner:.2f})")
if not vk <= ratio <= wagner:
    print("  FAIL: outside the von Karman - Wagner bounds"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF

checkAllclean
