#!/bin/bash
# Regression: no fluid particle crosses a moving wall in the roll tutorial's -test
# run (tutorials/sloshing/chen2013Roll, ./Allrun -test: dx = 0.02, omega = 3.09 rad/s,
# theta0 = 4 deg, 4 s, both boundary treatments), run in a copy of the tree (etc/ and the
# tutorial's resources/, links resolved) with the binaries of this build.
#
# Asserted, for this case (pressureInterpolation) and dynamic/:
#   - every fluid particle of every saved time (41: every 0.1 s from 0 to 4 s), mapped into
#     the tank frame by the prescribed roll (theta(t) = theta0 sin(omega t) about (0.5, 0),
#     read from the case's constant/motionProperties), lies inside the tank 0 <= x, y <= 1 m
#     (sphtools.particles_inside_tank). The wall-penetration guard keeps particles 0.25 dx
#     from a wall surface, so any crossing is a defect, and the tolerance is zero;
#   - the same check in the lab frame (no mapping) finds particles outside: the bottom
#     corners move by 0.5 sin(4 deg) = 35 mm, more than the 0.5 dx = 10 mm between the lowest
#     particles and the bottom, so the check sees a crossing when there is one (it can fail);
#   - the tutorial's pipeline (solver, chebyshevFilter, plot.py) ends with its validation.dat
#     (two lines, one per treatment) with a finite filtered-pressure amplitude.
# Reported: the smallest tank-frame distance of a fluid particle to the tank outline and the
# guard's corrections from the log.
# Measured (2026-12-13, one thread): 30 s in all; 0 particles outside with both treatments;
# guard corrections 66 (pressureInterpolation) and 2985 (dynamic).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial sloshing/chen2013Roll "$work"
case="$TUTORIAL"

motion() { "$BIN/sphDictionary" -case "$case" -entry "motion/$1" constant/motionProperties; }
"$PY" - "$case" "$SRC" "$(motion amplitude)" "$(motion omega)" "$(motion rampTime)" <<'PYEOF'
import os, sys
case, src, theta0, omega, ramp = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools

to_tank = sphtools.roll_to_tank_frame((0.5, 0.0), theta0, omega, ramp)
ok = True
for sub in (".", "dynamic"):
    c = os.path.join(case, sub)
    name = "pressureInterpolation" if sub == "." else sub
    ok = sphtools.check_no_crossing(c, name, to_tank, 0.0, 1.0, 0.0, 1.0, 40) and ok
lines = [l.split() for l in open(os.path.join(case, "postProcessing", "validation.dat")) if l.strip()]
keys, rows = lines[0][1:], lines[1:]
if len(rows) != 2:
    print(f"  FAIL: validation.dat has {len(rows)} lines, expected 2"); ok = False
for row in rows:
    v = dict(zip(keys, row))
    print(f"validation.dat: {v['boundary']}: filtered amplitude {v['pAmplitude']} Pa ({v['pAmplitudeRatio']} x "
          f"quasi-static), {v['particleStepsPerSecond']} particle-steps/s")
    if not float(v["pAmplitude"]) > 0:
        print("  FAIL: no filtered-pressure amplitude"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF

checkAllclean
