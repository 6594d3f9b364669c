#!/bin/bash
# Regression: the early stage of a wedge entering still water at constant speed.
# A 30 deg wedge of breadth 0.5 m (a rigid body of body particles, prescribed motion
# `constantVelocity` 6.15 m/s down: the paper's "Oger et al." entry speed) with its apex on the
# surface of 1 m deep water in a 2 m wide open tank (tests/data/geometry/wedgeTank.geo),
# dx = 0.01 (the paper's), B = 7e5 (the paper's: c0 = 70 m/s), alpha 0.1, XSPH 0.5, MLS every
# 20 steps, pressureInterpolation, single phase, to t = 15 ms: the chine wets at Wagner's
# penetration 0.25 tan(30 deg) / (pi/2) = 92 mm, t = 15 ms; sound returns from the tank's
# walls after 2 x 1 m / 70 m/s = 29 ms, so the tank is infinite for this test.
#
# Asserted (forces function object, every step):
# - the vertical force per unit length F / (rho V^3 t), averaged over 2 ms windows from
#   t = 2 ms (after the first contact's acoustic transient: the first 2 ms carry the
#   viscous impact of the surface row) to 14 ms, lies between von Karman's pi / tan^2(beta) =
#   9.42 and Wagner's pi^3 / (4 tan^2 beta) = 23.25 (../shared/reference/README.md: Wagner
#   over-predicts at moderate deadrise, so the two bound the early stage). Measured
#   (2026-12-14): 15.7, 15.1, 13.5, 11.9, 11.9, 10.8 (falling with t: the jets' root is
#   resolved by fewer particles than the wetted length grows);
# - the force grows with t (the last window's mean force over 2x the first's: measured 3.0x);
# - no fluid particle inside the wedge at any written time (every 2.5 ms; the wedge's triangle
#   moved by V t; tolerance zero: the wall-penetration guard keeps particles 0.25 dx outside).
#   Before the guard covered the end of each face (WallPenetrationGuard.H) one particle was
#   0.17 dx inside, 9 mm from the apex, at t = 10 ms: the check can fail;
# - the pressure part of the force is most of it (> 80 %, measured 93-95 %): the viscous
#   part is the artificial viscosity's, which must not carry the impact.
# Measured (2026-12-14): 4 s on one thread on a quiet machine (21,646 particles, 370 steps).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
c="$work/wedge"
mkdir -p "$c/system" "$c/constant/geometry"
cp "$SRC/tests/data/geometry/wedgeTank.geo" "$c/constant/geometry/"
cat > "$c/system/controlDict" <<EOD
application twoPhaseSph; startFrom startTime; startTime 0; endTime 0.015; deltaT 1e-5;
adjustTimeStep yes; maxCo 0.3; writeControl adjustableRunTime; writeInterval 0.0025; writeVTK no;
EOD
cat > "$c/system/sphSchemes" <<EOD
particleSpacing 0.01; hByDx 1.3; kernel cubicSpline;
artificialViscosity { alpha 0.1; switch off; }
XSPH { epsilon 0.5; }
densityReinitialisation { type MLS; interval 20; }
boundary { type pressureInterpolation; }
EOD
cat > "$c/system/seedDict" <<EOD
geometry "constant/geometry/wedgeTank.geo";
regions { water { surface water; phase water; } }
hydrostatic on;
EOD
cat > "$c/system/boundaryDict" <<EOD
geometry "constant/geometry/wedgeTank.geo";
patches
{
    tank  { curves (walls); type wall; fluidSide left; }
    wedge { curves (wedge); type body; fluidSide outside; }
}
EOD
cat > "$c/system/functions" <<EOD
wedge { type forces; body wedge; executeControl timeStep; executeInterval 1; }
EOD
cat > "$c/constant/phaseProperties" <<EOD
phases (water); backgroundPressure 0;
water { rho0 1000; gamma 7; B 7e5; }
EOD
cat > "$c/constant/motionProperties" <<EOD
bodies { wedge { patches (wedge); centreOfMass (1.0 1.1); motion { type constantVelocity; velocity (0 -6.15); } } }
EOD
echo 'value (0 -9.81);' > "$c/constant/g"
runCase "$c"

"$PY" - "$c" "$SRC" <<'PYEOF'
import os, sys
import numpy as np
import h5py
from matplotlib.path import Path
case, src = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools
rho, V, beta = 1000.0, 6.15, np.radians(30.0)
vk, wagner = np.pi / np.tan(beta) ** 2, np.pi ** 3 / (4 * np.tan(beta) ** 2)
_, f = sphtools.postprocessing(case, "wedge", "forces.dat")
t, F, Fp = f[:, 0], f[:, 2], f[:, 5]
ok = True
means = []
for a in np.arange(0.002, 0.0139, 0.002):
    s = (t > a) & (t <= a + 0.002)
    r = np.mean(F[s] / (rho * V ** 3 * t[s]))
    share = np.mean(Fp[s]) / np.mean(F[s])
    means.append(np.mean(F[s]))
    print(f"t {1e3 * a:4.1f}-{1e3 * (a + 0.002):4.1f} ms: F/(rho V^3 t) = {r:6.2f} (von Karman {vk:.2f}, "
          f"Wagner {wagner:.2f}), pressure part {100 * share:.0f} %")
    if not vk <= r <= wagner:
        print("  FAIL: outside the von Karman - Wagner bounds"); ok = False
    if share < 0.8:
        print("  FAIL: the viscous part carries more than 20 % of the force"); ok = False
print(f"mean force last / first window: {means[-1] / means[0]:.2f}")
if means[-1] < 2 * means[0]:
    print("  FAIL: the force does not grow with the wetted width"); ok = False
# fluid particles inside the wedge (its triangle moved by V t) and how deep
hw, dx = 0.25 * np.tan(beta), 0.01
deepest = 0.0
for tval, tdir in sphtools.saved_times(case):
    q = h5py.File(os.path.join(case, tdir, "particles.h5"), "r")["particles"]
    fl = q["kind"][:] == 0
    dy = -V * tval
    corners = np.array([(1.0, 1.0 + dy), (1.25, 1.0 + hw + dy), (0.75, 1.0 + hw + dy)])
    xy = np.column_stack([q["x"][:][fl], q["y"][:][fl]])
    inside = Path(corners).contains_points(xy)
    if inside.any():
        ok = False
    for p in xy[inside]:
        # depth: distance to the nearest of the three faces
        dist = []
        for i in range(3):
            a, b = corners[i], corners[(i + 1) % 3]
            e = (b - a) / np.linalg.norm(b - a)
            dist.append(abs((p[0] - a[0]) * e[1] - (p[1] - a[1]) * e[0]))
        depth = min(dist)
        deepest = max(deepest, depth)
        print(f"  t = {tdir} s: fluid particle at ({p[0]:.4f}, {p[1]:.4f}) {depth / dx:.2f} dx inside the wedge")
print(f"deepest fluid particle inside the wedge: {deepest / dx:.2f} dx (tolerance 0)")
if deepest > 0.0:
    print("  FAIL: a fluid particle entered the wedge"); ok = False
print(f"checked {len(sphtools.saved_times(case))} written times for fluid inside the wedge")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
