#!/bin/bash
# Regression: forced small-amplitude surge of the Faltinsen et al. (2000) tank
# (tutorials/sloshing/faltinsen2000: L = 1.73 m, water 0.6 m deep, X = A cos(omega t),
# T = 1.3 s, gauge 0.05 m from the left wall in the tank frame), dx = 0.02, 4 forcing
# periods (5.2 s), with both boundary treatments, against the linear forced-surge solution
# (shared/reference/README.md; sphtools.linear_surge_elevation, 25 odd modes).
#
# Amplitude A = 0.01 m instead of the tutorial's 0.032 m, so that linear theory holds: over
# 4 periods its gauge elevation stays within +-0.049 m (0.08 of the depth, steepness
# k_1 zeta = 0.09), where the tutorial's 0.032 m reaches 0.16 m and the SPH crest 0.20 m
# (crest/trough asymmetry linear theory cannot give). Smaller A brings the signal down to
# the gauge's numerical offset (below): A = 0.005 m gives 0.025 m = 1.2 dx.
#
# Asserted, per boundary treatment:
#   - the correlation of the gauge elevation (tank-frame y minus 0.6 m) with linear theory
#     over t <= 4 T is above 0.9 (the acceptance threshold); a forcing with the wrong sign
#     gives about -1, a wrong phase or period far less, no motion the still-water drift
#     only (measured: -0.33);
#   - the RMS difference over the same window is below 0.4 of the largest linear elevation
#     there: correlation is blind to a wrong amplitude, and a gauge or forcing off by a
#     factor of 2 gives about 0.5 or more; 0.4 leaves room for the measured 0.28 of dynamic;
#   - the water's centre of mass (energy function object, momentum.dat, lab frame, mapped
#     into the tank frame by X(t) - X(0)) correlates with its linear value above 0.9: this
#     checks the forcing without the gauges.
# Also asserted: sphtools.linear_surge_modes agrees with a direct numerical integration of
# the mode equations (relative error < 1e-6; measured 4e-9; a wrong sign or factor: O(1)).
#
# Measured (2026-12-13, this script, one thread, about 40 s per treatment):
#   pressureInterpolation: gauge correlation 0.976, RMS 8.4 mm = 0.17 of the linear maximum
#       49.4 mm, centre of mass 0.985;  dynamic: 0.941, 13.6 mm = 0.28, centre of mass 0.953.
#   The SPH gauge reads high: in still water (A = 1e-6 m, pressureInterpolation) its mean
#   over each second of these 5.2 s is 3 to 12 mm, with excursions up to 23 mm, at
#   dx = 0.02 (the colour function of the disordering surface layer, checked by hand from
#   the particles; the centre of mass sinks by 4 mm meanwhile); dynamic walls add about
#   5 mm more. That offset is why
#   A = 0.005 m is too small here (measured: correlation 0.937 and 0.873).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

A=0.01
for bt in pressureInterpolation dynamic; do
    c="$work/$bt"
    prepareCase sloshing/faltinsen2000 "$c"
    rm -f "$c"/constant/*.variant
    variant "$c" sphSchemes "particleSpacing 0.02; boundary { type $bt; }"
    variant "$c" controlDict "endTime 5.2; writeInterval 5.2; writeVTK no;"
    # 1.73 m is 86.5 dx: centre the lattice, 0.75 dx from each side wall (as Allrun -test)
    variant "$c" seedDict "latticeOrigin (0.005 0);"
    printf 'motion { amplitude %s; }\n' "$A" > "$c/constant/motionProperties.variant"
    runCase "$c"
done

"$PY" - "$work" "$SRC" "$A" <<'PYEOF'
import os, sys
import numpy as np
work, src, A = sys.argv[1], sys.argv[2], float(sys.argv[3])
sys.path.insert(0, os.path.join(src, "tutorials", "resources", "python"))
import sphtools

L, D, XG, T = 1.73, 0.6, 0.05, 1.3
omega = 2 * np.pi / T
ok = True
err = sphtools.linear_surge_self_check(L, D, A, omega, "cos", t_end=4 * T)
print(f"linear theory vs numerical integration of the mode equations: max relative error {err:.2e}")
if not err < 1e-6:
    print("  FAIL: the closed-form mode amplitudes disagree with the ODE"); ok = False

for bt in ("pressureInterpolation", "dynamic"):
    c = os.path.join(work, bt)
    _, g = sphtools.postprocessing(c, "gauge", "height")
    t, zeta = g[:, 0], g[:, 1] - D
    w = t <= 4 * T + 1e-9
    lin = sphtools.linear_surge_elevation(XG, t[w], L, D, A, omega, "cos")
    corr = sphtools.correlation(zeta[w], lin)
    rms = float(np.sqrt(np.mean((zeta[w] - lin) ** 2)))
    rel = rms / float(np.abs(lin).max())
    _, m = sphtools.postprocessing(c, "energy", "momentum.dat")
    # momentum.dat: Time mass momentum_x momentum_y centre_x centre_y
    tm = m[:, 0]
    wm = tm <= 4 * T + 1e-9
    xc = m[wm, 4] - (A * np.cos(omega * tm[wm]) - A) - L / 2
    linc = sphtools.linear_surge_centroid(tm[wm], L, D, A, omega, "cos")
    corrc = sphtools.correlation(xc, linc)
    run = sphtools.run_summary(c)
    print(f"{bt}: gauge correlation {corr:.4f}, RMS {1000 * rms:.2f} mm ({rel:.3f} of the linear maximum "
          f"{1000 * np.abs(lin).max():.1f} mm), SPH max/min {1000 * zeta[w].max():.1f}/{1000 * zeta[w].min():.1f} mm "
          f"(linear {1000 * lin.max():.1f}/{1000 * lin.min():.1f}); centre-of-mass correlation {corrc:.4f}; "
          f"{run['particles']} particles, {run['steps']} steps, {run['wallTime']:.1f} s, "
          f"{run['particleStepsPerSecond']:.3g} particle-steps/s")
    if not corr > 0.9:
        print("  FAIL: gauge correlation with linear theory not above 0.9"); ok = False
    if not rel < 0.4:
        print("  FAIL: gauge RMS difference not below 0.4 of the linear maximum"); ok = False
    if not corrc > 0.9:
        print("  FAIL: centre-of-mass correlation with linear theory not above 0.9"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
