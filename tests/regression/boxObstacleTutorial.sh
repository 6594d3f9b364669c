#!/bin/bash
# Regression: the dam break hitting a box on the floor (tutorials/damBreak/boxObstacle,
# ./Allrun -test: dx = L/20, L = 0.146 m, to T = t sqrt(2g/L) = 4.4), run in a copy of the tree
# with this build's binaries. The box is a closed outline whose bottom face lies on the floor
# (issue 15 item 5); its load comes from the forces function object on the fixed patch box.
# Asserted (the tutorial's postProcessing/validation.dat):
# - no water particle inside the box or below the floor in any of the 20 written states: exact;
# - the front before the box against Koshizuka & Oka (1996)'s measured front of the same column:
#   max |Z - Z_KO| <= 0.25 L. SPH leads the experiment, whose gate release delays its front
#   (tests/regression/columnCollapse.sh: 0.23 a against Martin & Moyce at a/20); measured here
#   (2026-12-24) 0.12 at L/20, 0.16 at L/40;
# - the box is pushed downstream: peak F_x between 0.5 and 3 x the stagnation force of the
#   Ritter front on the box's face, rho u^2 Hb / 2 with u = 2 sqrt(2 g L) (275 N/m; the real
#   front is slower, the impact sharper), and a positive horizontal impulse. Measured 295 N/m
#   (1.07 x) at L/20, 260 N/m (0.94 x) at L/40. No measured load exists for this set-up; the sensor is validated at rest by
#   tests/regression/boxOnFloor.sh. A force of the wrong sign, a patch missing or summed twice
#   fails these bounds.
# - Allclean leaves the tutorial as it was.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
runTutorial damBreak/boxObstacle "$work"

"$PY" - "$TUTORIAL/postProcessing/validation.dat" <<'PYEOF'
import sys
keys, vals = [l.split() for l in open(sys.argv[1]) if l.strip()][-2:]
v = dict(zip(keys[1:], vals))
f = lambda k: float(v[k])
RHO, G, L, HB = 1000.0, 9.81, 0.146, 0.048
stag = 0.5 * RHO * (2 * (2 * G * L) ** 0.5) ** 2 * HB
print(f"states {v['statesChecked']}, water inside the box or under the floor {v['waterInsideBoxOrFloor']}, "
      f"front error {f('frontErrorMaxBy_L'):.3f} L, box reached at T = {f('THitBox'):.2f}, peak F_x "
      f"{f('peakFx'):.1f} N/m ({f('peakFx') / stag:.2f} x the Ritter front's stagnation force) at T = "
      f"{f('TPeakFx'):.2f}, impulse {f('impulseX'):.2f} N s/m")
ok = True
if int(v["waterInsideBoxOrFloor"]) != 0 or int(v["statesChecked"]) < 20:
    print("FAIL: water inside the box or under the floor (or states missing)"); ok = False
if not f("frontErrorMaxBy_L") <= 0.25:
    print("FAIL: the front before the box is off the experiment by more than 0.25 L"); ok = False
if not (0.5 * stag <= f("peakFx") <= 3 * stag) or not f("impulseX") > 0:
    print("FAIL: the box's load is not a downstream push of the expected size"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
checkAllclean
