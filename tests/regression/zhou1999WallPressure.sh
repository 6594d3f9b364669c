#!/bin/bash
# Regression: the wall pressure of the tutorial's wall (tutorials/damBreak/zhou1999, ./Allrun:
# dx = 0.02, to t sqrt(g/H) = 8, mDBC + mirrorVelocity since 2026-12-24, its ghost values
# carried hydrostatically since 2026-12-25) against Zhou et al. (1999)'s sensor on the right
# wall, run in a copy of the tree with this build's binaries.
# Asserted (postProcessing/validation.dat), with the spread of three runs that differ only in
# their write interval (0.05 / 0.011 / 0.013 s, README "Accuracy", issue 13) as the measure
# (measured with the hydrostatic carry, 2026-12-25; with the gradient carry before it, in
# brackets):
# - time-mean pressure over t* 3-5.5 within 0.75-1.25 x the measured mean (measured 1.04 /
#   1.02 / 1.12 [0.85 / 1.16 / 0.89]; the paper's pressureInterpolation wall reads 0.48-0.51,
#   which fails);
# - filtered first impact peak within 0.7-1.6 x the measured 0.684 rho g H (0.85 / 1.07 / 1.89
#   [1.05 / 0.82 / 1.48]: this run, the first, is the one the band is for; pressureInterpolation
#   0.31-0.37 fails), the second peak (t* 5.5-6.5) within 0.5-1.5 x the measured 0.86 rho g H
#   (0.68 / 0.69 / 0.82 [0.77 / 0.95 / 0.55]; pressureInterpolation 0.41-0.43 fails);
# - the wall-penetration guard's corrections below 5e-4 of the fluid particles per step
#   (measured 1.8 / 2.9 / 1.4e-4 [1.9 / 1.9 / 2.1e-4]; pressureInterpolation 1.8-2.3e-3 fails);
# - the gauges within the paper's windows: H1 RMS below 0.15 H (0.038 / 0.055 / 0.035 [0.028 /
#   0.081 / 0.127]: the plunging jet crosses H1 earlier in some runs), H2 below 0.06 H (0.053 /
#   0.049 / 0.049 [0.053 / 0.045 / 0.050]).
# - Allclean leaves the tutorial as it was.
# About 50 s on one thread.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
runTutorial damBreak/zhou1999 "$work" ""

"$PY" - "$TUTORIAL/postProcessing/validation.dat" <<'PYEOF'
import sys
keys, vals = [l.split() for l in open(sys.argv[1]) if l.strip()][-2:]
v = dict(zip(keys[1:], vals))
f = lambda k: float(v[k])
print(f"dx {v['dx']}: mean wall pressure {f('pMeanRatio'):.3f} x measured, first peak {f('p1PeakRatio'):.3f} x, "
      f"second peak {f('p2PeakRatio'):.3f} x (MLS sensor {f('pMeanRatioMLS'):.3f}, {f('p1PeakRatioMLS'):.3f}, "
      f"{f('p2PeakRatioMLS'):.3f}); impact impulse {f('impactImpulseRatio'):.3f} x; guard {f('guardShare'):.2e} of the fluid per step; H1 {f('h1RmsError'):.4f} H, "
      f"H2 {f('h2RmsError'):.4f} H (to t* = 8: {f('h1RmsErrorTo8'):.3f}, {f('h2RmsErrorTo8'):.3f})")
ok = True
def check(cond, what):
    global ok
    if not cond:
        print("FAIL: " + what); ok = False
check(0.75 <= f("pMeanRatio") <= 1.25, "mean wall pressure outside 0.75-1.25 x the measured")
check(0.7 <= f("p1PeakRatio") <= 1.6, "first impact peak outside 0.7-1.6 x the measured")
check(0.5 <= f("p2PeakRatio") <= 1.5, "second peak outside 0.5-1.5 x the measured")
check(f("guardShare") < 5e-4, "the guard corrects more than 5e-4 of the fluid particles per step")
check(f("h1RmsError") < 0.15 and f("h2RmsError") < 0.06, "gauge RMS error above 0.15 H (H1) or 0.06 H (H2)")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
checkAllclean
