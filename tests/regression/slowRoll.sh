#!/bin/bash
# Regression: a very slowly rolled tank keeps the wall pressure hydrostatic in the
# tank frame. The Chen et al. (2013) roll tank of tutorials/sloshing/chen2013Roll (1 m x 1 m,
# water 0.3 m deep, roll about the bottom centre), dx = 0.02, with the tutorial's model
# (B = 1e5, alpha 0.01, XSPH 0.1, density diffusion 0.1), rolled by
# theta = r(t) theta0 sin(omega t), theta0 = 0.05 rad, omega = 0.6 rad/s (0.13 omega1), ramp
# r(t) over 2 s, for 8 s (theta goes 0 -> +0.05 -> -0.05 rad), both boundary treatments.
# Sensor: the tutorial's wall probe, left wall 0.2 m above the corner (it rolls with the tank).
#
# Asserted:
# - pressureInterpolation: the sensor pressure equals the quasi-static hydrostatic pressure at
#   the sensor (tank tilted by theta, water at rest, free surface horizontal through the tank-
#   frame point (0.5, 0.3): p_qs = rho g (0.3 cos theta - 0.2 cos theta + 0.5 sin theta),
#   736-1226 Pa here) within 3 % of that local p_qs: |<p> - <p_qs>| <= 0.03 <p_qs>, < > the
#   mean over windows of one natural sloshing period T1 = 1.3189 s (which averages out the
#   acoustic noise, period about 4 x 0.3 m / c0 = 0.05 s, and the free sloshing at T1 that the
#   start leaves), windows every T1/2 from t = 0 to 8 s. Budget of the 3 %: the wall probe's lattice bias of
#   about 0.1 rho g dx = 20 Pa (Probes.H), 1.6-2.7 % of p_qs; the dynamic response,
#   (omega/omega1)^2 = 1.6 % of the tilt part (at most 0.4 % of p_qs). Measured: within
#   -1.6 % .. +2.2 %. theta0 is 0.05 rad rather than 0.1 because the 20 Pa bias would be 4 %
#   of the 490 Pa that the sensor sees at theta = -0.1 (measured: up to +4.2 %).
# - dynamic: the same within 6 %: this boundary already reads high in the tank at rest, by
#   +3 % to +4 % at this sensor (measured, same settings, 0.5 s means over 8 s; the hydrostatic
#   tutorial's bottom probe reads +3.5 %), so 3 % is out of its reach at dx = 0.02 whatever the
#   roll does; 6 % is that offset plus the 3 %. Measured: -1.4 % .. +4.0 %.
# - no fluid particle outside the tank (tank frame) in any written state (once a second), both
#   treatments: exact.
# - the forces function object on the rolling patch tank, both treatments: force M g within 1 %,
#   roll moment about the axis within 5 % (pressureInterpolation) and 8 % (dynamic) of the
#   quasi-static amplitude after the first T1 window (see the script).
# Reported: the wall-penetration guard's corrections (log.twoPhaseSph).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

for bt in pressureInterpolation dynamic; do
    c="$work/$bt"
    prepareCase sloshing/chen2013Roll "$c"
    variant "$c" sphSchemes "particleSpacing 0.02; boundary { type $bt; }"
    variant "$c" controlDict "endTime 8; writeInterval 1; writeVTK no;"
    echo "motion { amplitude 0.05; omega 0.6; rampTime 2; }" > "$c/constant/motionProperties.variant"
    runCase "$c"
done

"$PY" - "$work" "$SRC/tutorials/resources/python" <<'PYEOF'
import sys, os, numpy as np
work = sys.argv[1]
sys.path.insert(0, sys.argv[2])
import sphtools
THETA0, OMEGA, RAMP, T1 = 0.05, 0.6, 2.0, 1.3189
TOL = {"pressureInterpolation": 0.03, "dynamic": 0.06}
MTOL = {"pressureInterpolation": 0.05, "dynamic": 0.08}
ok = True
for bt in ("pressureInterpolation", "dynamic"):
    c = os.path.join(work, bt)
    _, d = sphtools.postprocessing(c, "wallPressure", "p")
    t, p = d[:, 0], d[:, 1]
    qs = sphtools.roll_quasistatic_pressure(sphtools.roll_angle(t, THETA0, OMEGA, RAMP), (0.0, 0.2), 0.3)
    errs = []
    for a in np.arange(0.0, t.max() - T1 + 1e-9, T1 / 2):
        s = (t >= a) & (t < a + T1)
        errs.append((a, float(p[s].mean() / qs[s].mean() - 1), float(qs[s].mean())))
    worst = max(errs, key=lambda e: abs(e[1]))
    inside = sphtools.particles_inside_tank(c, sphtools.roll_to_tank_frame((0.5, 0.0), THETA0, OMEGA, RAMP),
                                            0.0, 1.0, 0.0, 1.0)
    print(f"{bt}: window errors [%] " + " ".join(f"{100 * e[1]:+.1f}" for e in errs)
          + f"; worst {100 * worst[1]:+.2f} % at t = {worst[0]:.2f}-{worst[0] + T1:.2f} s (p_qs {worst[2]:.0f} Pa),"
          f" tolerance {100 * TOL[bt]:.0f} %")
    print(f"  {inside['times']} states: {inside['outside']} fluid particle-times outside the tank, closest to a"
          f" wall {inside['minWallGap'] / 0.02:.2f} dx; guard corrections {sphtools.guard_corrections(c)}")
    # the forces function object on the moving patch tank: quasi-statically the tank carries the
    # water's weight, F = (0, -M g) in the lab, and its moment about the roll axis (0.5, 0) is
    # that of the weight at the water's centroid: tilt by theta, free surface horizontal through
    # the tank-frame point (0.5, 0.3): centroid (-tan(theta)/3.6, 0.15 + tan(theta)^2/7.2) about
    # the axis in the tank frame, so M_z = M g (cos(theta) tan(theta)/3.6 + sin(theta)(0.15 +
    # tan(theta)^2/7.2)), about 0.43 M g theta (63 N m/m at theta0). Asserted on the same T1
    # windows: the force within 1 % of M g (the fluid's mean acceleration averages out); the
    # moment, on the windows after the first (which holds the start's settling while the tilt
    # is still near 0), within MTOL of the quasi-static amplitude M g 0.43 theta0: the dynamic
    # response (omega/omega1)^2 = 1.6 %, the fluid's angular momentum change (I theta'' about
    # 1 %), and the free sloshing the ramp leaves, which T1 windows cancel only as far as the
    # SPH period is T1. Measured (2026-12-24, dx 0.02): pressureInterpolation -2.5 .. +3.1 %,
    # dynamic -5.5 .. +6.1 % (the first window -5.7 and -6.2 %); a wrong CofR, sign or a
    # missing layer would be off by tens of per cent.
    M = 1000.0 * 0.3 * 1.0
    fd = np.array([[float(v) for v in l.split()] for l in open(os.path.join(c, "postProcessing/tankForces/0/forces.dat"))
                   if not l.startswith("#")])
    md = np.array([[float(v) for v in l.split()] for l in open(os.path.join(c, "postProcessing/tankForces/0/moment.dat"))
                   if not l.startswith("#")])
    tf = fd[:, 0]
    th = sphtools.roll_angle(tf, THETA0, OMEGA, RAMP)
    tn = np.tan(th)
    mqs = M * 9.81 * (np.cos(th) * tn / 3.6 + np.sin(th) * (0.15 + tn ** 2 / 7.2))
    amp = M * 9.81 * (np.tan(THETA0) / 3.6 + np.sin(THETA0) * 0.15)
    ferr, merr = [], []
    for a in np.arange(0.0, tf.max() - T1 + 1e-9, T1 / 2):
        s = (tf >= a) & (tf < a + T1)
        ferr.append(max(abs(fd[s, 1].mean()), abs(fd[s, 2].mean() + M * 9.81)) / (M * 9.81))
        if a >= T1 - 1e-9:
            merr.append((md[s, 3].mean() - mqs[s].mean()) / amp)
    print("  tank patch moment window errors [% of amplitude] " + " ".join(f"{100 * e:+.1f}" for e in merr))
    print(f"  tank patch: force off M g by at most {100 * max(ferr):.2f} %, moment off quasi-static by at most"
          f" {100 * max(map(abs, merr)):.2f} % of M g 0.43 theta0 ({amp:.1f} N m/m)")
    if max(ferr) > 0.01 or max(map(abs, merr)) > MTOL[bt]:
        print(f"  FAIL: the tank's load is not the quasi-static one (force 1 %, moment {100 * MTOL[bt]:.0f} %)")
        ok = False
    if abs(worst[1]) > TOL[bt]:
        print(f"  FAIL: sensor pressure off the quasi-static hydrostatic pressure by more than {100 * TOL[bt]:.0f} %")
        ok = False
    if inside["outside"] or inside["times"] < 8:
        print(f"  FAIL: particles outside the tank (first: {inside['first']}) or states missing")
        ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
