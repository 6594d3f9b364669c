#!/bin/bash
# Regression: still water stays hydrostatic (tutorials/hydrostatic/tank, dx = 0.04, 2 s).
# Tolerances:
# - pressureInterpolation: bottom-wall pressure within 2 % of rho g H after 2 s (the
#   acoustic transient of the start has decayed; measured -0.7 % at dx = 0.02, 5 s), and
#   the largest speed below 2 % of sqrt(g H) (spurious currents of a still column);
# - dynamic: the water stays in the tank (no particle in a wall) and the largest speed
#   below 5 % of sqrt(g H); its bottom pressure is reported, not asserted (the dynamic
#   boundary over-predicts it by ~10 %, the paper's point);
# - both: the forces function object on the fixed patch tank carries the water's weight M g
#   within 1 % over t = 1-2 s, with no moment about the bottom's centre (1 % of M g x 1 m).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

for bt in pressureInterpolation dynamic; do
    c="$work/$bt"
    prepareCase hydrostatic/tank "$c"
    variant "$c" sphSchemes "particleSpacing 0.04; boundary { type $bt; }"
    variant "$c" controlDict "endTime 2;"
    runCase "$c"
done

"$PY" - "$work" <<'PYEOF'
import sys, os, h5py, numpy as np
work = sys.argv[1]
H, RHO, G = 0.6, 1000.0, 9.81
ok = True
for bt in ("pressureInterpolation", "dynamic"):
    c = os.path.join(work, bt)
    f = h5py.File(os.path.join(c, "2", "particles.h5"), "r")
    P = {k: f["particles/" + k][:] for k in ("x", "y", "u", "v", "p", "kind")}
    fl = P["kind"] == 0
    vmax = np.hypot(P["u"][fl], P["v"][fl]).max() / np.sqrt(G * H)
    inside = np.all((P["x"][fl] > 0) & (P["x"][fl] < 1) & (P["y"][fl] > 0))
    # the forces function object on the fixed patch tank: at rest the walls carry the water's
    # weight, F = M g (momentum balance of the fluid; exact up to the fluid's mean acceleration,
    # averaged over the last second), and its moment about the bottom's centre is 0 (symmetry).
    # Tolerance 1 % of M g (and 1 % of M g x 1 m for the moment): a patch sum that missed a wall,
    # a layer or a sign would be off by a multiple of that.
    M = float(np.sum(f["particles/m"][:][fl]))
    F = np.array([[float(v) for v in l.split()] for l in open(os.path.join(c, "postProcessing/tankForces/0/forces.dat"))
                  if not l.startswith("#")])
    Mz = np.array([[float(v) for v in l.split()] for l in open(os.path.join(c, "postProcessing/tankForces/0/moment.dat"))
                   if not l.startswith("#")])
    late = F[:, 0] >= 1.0
    fx, fy, mz = F[late, 1].mean() / (M * G), F[late, 2].mean() / (M * G), Mz[late, 3].mean() / (M * G)
    print(f"{bt}: tank patch force / (M g) = ({fx:+.4f}, {fy:+.4f}), moment about (0.5 0) / (M g 1 m) = {mz:+.5f}")
    if abs(fy + 1) > 0.01 or abs(fx) > 0.01: print("  FAIL: the tank's load is not the water's weight within 1 %"); ok = False
    if abs(mz) > 0.01: print("  FAIL: the moment about the bottom's centre is not 0 within 1 %"); ok = False
    rows = [l.split() for l in open(os.path.join(c, "postProcessing/pressure/0/p")) if not l.startswith("#")]
    pb = float(rows[-1][1]) / (RHO * G * H)
    print(f"{bt}: t = {rows[-1][0]} s, bottom p / rho g H = {pb:.4f}, max speed / sqrt(gH) = {vmax:.4f}, all inside: {inside}")
    if not inside:
        print("  FAIL: a fluid particle is inside a wall"); ok = False
    if bt == "pressureInterpolation":
        if abs(pb - 1) > 0.02: print("  FAIL: bottom pressure off by more than 2 %"); ok = False
        if vmax > 0.02: print("  FAIL: spurious speed above 2 % of sqrt(gH)"); ok = False
    else:
        if vmax > 0.05: print("  FAIL: spurious speed above 5 % of sqrt(gH)"); ok = False
sys.exit(0 if ok else 1)
PYEOF
