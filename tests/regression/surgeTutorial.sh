#!/bin/bash
# Regression: no fluid particle crosses a moving wall in the surge tutorial's
# -test run (tutorials/sloshing/faltinsen2000, ./Allrun -test: dx = 0.02, 3.9 s, both
# boundary treatments, A = 0.032 m, T = 1.3 s), run in a copy of the tree (etc/ and the
# tutorial's resources/, links resolved) with the binaries of this build.
#
# Asserted, for this case (pressureInterpolation) and dynamic/:
#   - every fluid particle of every saved time (40: every 0.1 s from 0 to 3.9 s), mapped
#     into the tank frame by the prescribed motion (walls moved by X(t) - X(0), read from
#     the case's constant/motionProperties), lies inside the tank 0 <= x <= 1.73 m,
#     0 <= y <= 1.05 m (sphtools.particles_inside_tank). The wall-penetration guard keeps
#     particles 0.25 dx from a wall surface, so any crossing is a defect: tolerance zero;
#   - the same check in the lab frame (no mapping) finds particles outside: the tank moves
#     by up to 2 A = 0.064 m, more than the 0.75 dx gap beside the left wall, so the check
#     sees a crossing when there is one (the test can fail);
#   - the tutorial's pipeline ends with its validation.dat (two lines, one per treatment).
# Reported: the smallest tank-frame distance of a fluid particle to the tank outline (the
# guard's 0.25 dx = 5 mm when it has acted) and the guard's corrections from the log.
# Measured (2026-12-13, one thread): 65-80 s in all; 0 particles outside with both treatments,
# nearest 5.00 mm; lab-frame control 1638 and 1553 particle-times outside.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial sloshing/faltinsen2000 "$work"
case="$TUTORIAL"

motion() { "$BIN/sphDictionary" -case "$case" -entry "motion/$1" constant/motionProperties; }
"$PY" - "$case" "$SRC" "$(motion amplitude)" "$(motion period)" "$(motion function)" <<'PYEOF'
import os, sys
import numpy as np
case, src, A, T, function = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools

L, H = 1.73, 1.05
to_tank = sphtools.surge_to_tank_frame(A, 2 * np.pi / T, function)
ok = True
for sub in (".", "dynamic"):
    c = os.path.join(case, sub)
    name = "pressureInterpolation" if sub == "." else sub
    ok = sphtools.check_no_crossing(c, name, to_tank, 0.0, L, 0.0, H, 30) and ok
rows = [l for l in open(os.path.join(case, "postProcessing", "validation.dat")) if l.strip() and not l.startswith("#")]
if len(rows) != 2:
    print(f"  FAIL: validation.dat has {len(rows)} lines, expected 2"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF

checkAllclean
