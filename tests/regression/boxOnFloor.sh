#!/bin/bash
# Regression: a closed box obstacle standing on the tank floor (issue 15 item 5). The hydrostatic
# tank (1 m x 1 m, still water 0.6 m deep, dx = 0.02, 2 s) with a box 0.2 m x 0.2 m on the floor at
# x = 0.4-0.6 m, drawn as a user draws it: its own closed outline (fluidSide outside) whose bottom
# face lies on the tank's floor (tests/data/geometry/tankWithBox.geo). Before 2026-12-24 that
# face got normals pointing into the floor and pushed fluid under it; makeBoundaryParticles now
# gives the buried candidates the nearest exposed wall point as foot or drops them.
# Asserted, with the guard on (default) and off (boundary { minWallDistance 0; }):
# - no fluid particle inside the box or below the floor in any written state (every 0.25 s):
#   exact;
# - the forces function object on the fixed patch box: the water presses on its top only (its
#   bottom is on the floor, its sides cancel), F = (0, -rho g (D - Hb) B) = (0, -784.8) N/m,
#   within 2 % over t = 1-2 s (the hydrostatic test's bottom-pressure tolerance; measured
#   2026-12-24: -0.06 %), |F_x| below 1 % of it, and the moment about the box's foot centre
#   (0.5, 0) below 1 % of F B / 2 (symmetry).
# Reported: the guard's corrections (measured 2,752 in 9,100 steps, at the box's convex top
# corners; the plain tank has none).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

for guard in on off; do
    c="$work/$guard"
    prepareCase hydrostatic/tank "$c"
    cp "$SRC/tests/data/geometry/tankWithBox.geo" "$c/constant/geometry/"
    sed -i 's|hydrostaticTank\.geo|tankWithBox.geo|' "$c/system/seedDict" "$c/system/boundaryDict"
    sed -i 's|^\( *\)tank { curves (walls); type wall; fluidSide inside; }|&\n\1box  { curves (box); type wall; fluidSide outside; }|' \
        "$c/system/boundaryDict"
    grep -q 'box  { curves (box)' "$c/system/boundaryDict" || { echo "FAIL: could not add the box patch"; exit 1; }
    cat >>"$c/system/functions" <<'DICT'
boxForces { type forces; patches (box); CofR (0.5 0); executeControl adjustableRunTime; executeInterval 0.01; }
DICT
    if [ "$guard" = on ]; then
        variant "$c" sphSchemes "particleSpacing 0.02;"
    else
        variant "$c" sphSchemes "particleSpacing 0.02; boundary { minWallDistance 0; }"
    fi
    variant "$c" controlDict "endTime 2; writeInterval 0.25; writeVTK no;"
    runCase "$c"
done

"$PY" - "$work" <<'PYEOF'
import sys, os, glob, h5py, numpy as np
work = sys.argv[1]
RHO, G, D, HB, B, X0 = 1000.0, 9.81, 0.6, 0.2, 0.2, 0.4
F0 = RHO * G * (D - HB) * B
ok = True
for guard in ("on", "off"):
    c = os.path.join(work, guard)
    bad, times = [], 0
    for d in sorted(glob.glob(os.path.join(c, "[0-9]*")), key=lambda p: float(os.path.basename(p))):
        with h5py.File(os.path.join(d, "particles.h5"), "r") as f:
            x, y, k = (f["particles/" + q][:] for q in ("x", "y", "kind"))
        fl = k == 0
        x, y = x[fl], y[fl]
        n = int(((x > X0) & (x < X0 + B) & (y < HB)).sum() + (y < 0).sum())
        times += 1
        if n: bad.append((os.path.basename(d), n))
    load = lambda name: np.array([[float(v) for v in l.split()] for l in
                                  open(os.path.join(c, "postProcessing/boxForces/0", name)) if not l.startswith("#")])
    F, M = load("forces.dat"), load("moment.dat")
    late = F[:, 0] >= 1.0
    fx, fy, mz = F[late, 1].mean(), F[late, 2].mean(), M[late, 3].mean()
    log = open(os.path.join(c, "log.twoPhaseSph")).read()
    guardLine = [l for l in log.splitlines() if "penetration guard" in l]
    print(f"guard {guard}: {times} states, fluid inside the box or below the floor: {bad or 'none'}; box force "
          f"({fx:+.2f}, {fy:+.2f}) N/m = (0, {fy / F0:+.4f} x -rho g (D - Hb) B), moment {mz:+.3f} N m/m; "
          + (guardLine[-1].strip() if guardLine else "guard off"))
    if bad or times < 8:
        print("  FAIL: fluid inside the obstacle or under the floor (or states missing)"); ok = False
    if abs(-fy / F0 - 1) > 0.02 or abs(fx) > 0.01 * F0:
        print("  FAIL: the box's load is not the water's pressure on its top within 2 %"); ok = False
    if abs(mz) > 0.01 * F0 * B / 2:
        print("  FAIL: a moment about the box's foot centre"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
