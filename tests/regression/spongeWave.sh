#!/bin/bash
# Regression: a sponge zone (system/sphSchemes `sponge`, SpongeLayers.H) absorbs a
# wave that a plain wall reflects.
# Case: a long shallow tank, L = 5 m, still depth d = 0.2 m (open top, walls 0.35 m high), dx =
# 0.02 (10 particle rows), the paper's sloshing model (alpha 0.01, XSPH 0.1, MLS every 20 steps,
# pressureInterpolation walls), c0 = 14.5 m/s (B 3e4) = 10 sqrt(g d). The water starts at rest with
# its surface in a zero-mean wave packet centred on the left wall,
#     eta(x) = A (cos(k x) - exp(-(k lam / 2)^2)) exp(-(x / lam)^2),
#     A = 0.08 m, k = 2 pi / 2 m (k d = 0.63), lam = 1.2 m,
# which (the wall being a mirror) runs to the right as one packet of half that amplitude (a
# leading crest of 0.04 m). The same tank is run twice: with a plain right wall, and with the
# sponge zone `right { box ((3 0) (5 0.5)); towards (1 0); strength 6; }` (width 2 m = one
# carrier wavelength; strength 6 1/s = 1.4 omega, omega = k sqrt(g d) = 4.4 rad/s, the best
# strength of the 1D linear shallow-water equations with the same damping, run for this tank,
# zone and packet, which return 0.6 % of the wall's reflected energy).
# Measured: a wave gauge at x = 0.1 m (at the left wall, so a reflected wave and its
# re-reflection there are one signal). Its elevation less its mean over the window, squared and
# integrated over the reflected window T1 = 3 m / sqrt(g d) = 2.14 s (the packet has left the
# left wall; a reflection from the zone's inner edge x = 3 m is back from about 2.6 s) to T2 =
# 9.5 s (the wall run's reflected crest and trough have passed by 9.3 s: 4e-5 of its energy
# comes after T2), is the reflected energy (linear waves: flux rho g c int eta^2 dt); the same
# integral over [0, T1] is that of the packet at its start.
# Asserted:
#  - before T1 both runs read the same elevation within 0.5 mm (dx/40): nothing outside the zone
#    is damped, and no wave from it has reached the gauge yet (measured 0.089 mm);
#  - without the sponge the reflected energy is above 0.1 of the start window's (measured 0.318;
#    the rest is lost on the 10 m path: a wave 2 dx high at 10 particle rows loses 20-30 % of its
#    energy per metre, measured with gauges along the tank; 0.1 of the start window is 40 times
#    the gauge's noise over the window, 6e-7 m^2 s per second in the wall run's calm 5-6 s), so
#    the wall's reflection is measured and the test can fail;
#  - with the sponge the reflected energy is below 0.12 of the wall run's (the zone absorbs at
#    least 88 % of what a wall returns, an amplitude reflection coefficient below 0.35; twice the
#    measured 0.059, amplitude 0.24). Other strengths (same case): 1.5: 0.094, 2: 0.074,
#    3: 0.042, 4: 0.058, 8: 0.064, 12: 0.077; no zone: 1. That the SPH figure is ten times the
#    linear model's: 0.050 of the 0.059 comes back between T1 and 6 s, from the zone's first
#    metre, with the incident packet's tail (the wall run holds 0.010 of its reflection between
#    T1 and 5 s, before its reflection arrives); the crest is nonlinear (a/d = 0.2, steeper and
#    shorter than the linear packet) and coarsely resolved, and the zone's entrance reflects
#    more of it.
# Reported: both ratios, and the reflected energy as a fraction of the start window's.
# Two runs of 3,371 particles and 19,700 steps each: 64 s on one thread (2.1e6 particle-steps/s).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

for run in wall sponge; do
    c="$work/$run"
    mkdir -p "$c/system" "$c/constant/geometry"
    cat > "$c/constant/geometry/packet.geo" <<'EOD'
// open tank L x H, water under the packet eta(x) (points every 0.025 m)
L = 5.0; H = 0.35; D = 0.2; A = 0.08; lam = 1.2; k = 2 * Pi / 2.0; N = 200;
Point(1) = {0, 0, 0}; Point(2) = {L, 0, 0}; Point(3) = {L, H, 0}; Point(4) = {0, H, 0};
Line(4) = {4, 1}; Line(1) = {1, 2}; Line(2) = {2, 3};     // fluid on their left
Physical Curve("walls") = {4, 1, 2};
Point(10) = {0, 0, 0}; Point(11) = {L, 0, 0};
m = Exp(-(k * lam / 2)^2);                                 // makes the packet's volume zero
For i In {0:N}
    x = L * (N - i) / N;
    Point(100 + i) = {x, D + A * (Cos(k * x) - m) * Exp(-(x / lam)^2), 0};
EndFor
Line(10) = {10, 11}; Line(11) = {11, 100};
surf[] = {};
For i In {0:N-1}
    surf[] += newl;
    Line(newl) = {100 + i, 101 + i};
EndFor
Line(9) = {100 + N, 10};
Curve Loop(2) = {10, 11, surf[], 9};
Plane Surface(1) = {2};
Physical Surface("water") = {1};
EOD
    sponge=""
    [ "$run" = sponge ] && sponge="sponge { right { box ((3 0) (5 0.5)); towards (1 0); strength 6; } }"
    cat > "$c/system/controlDict" <<EOD
application twoPhaseSph; startFrom startTime; startTime 0; endTime 9.6; deltaT 1e-3;
adjustTimeStep yes; maxCo 0.3; writeControl adjustableRunTime; writeInterval 9.6; writeVTK no;
EOD
    cat > "$c/system/sphSchemes" <<EOD
particleSpacing 0.02; hByDx 1.3; kernel cubicSpline;
artificialViscosity { alpha 0.01; switch on; }    // the paper's sloshing values
XSPH { epsilon 0.1; }
densityReinitialisation { type MLS; interval 20; }
boundary { type pressureInterpolation; }
$sponge
EOD
    cat > "$c/system/seedDict" <<EOD
geometry "constant/geometry/packet.geo";
regions { water { surface water; phase water; } }    // hydrostatic under the curved surface
EOD
    cat > "$c/system/boundaryDict" <<EOD
geometry "constant/geometry/packet.geo";
patches { tank { curves (walls); type wall; fluidSide left; } }
EOD
    cat > "$c/system/functions" <<EOD
gauge { type waveGauges; x (0.1); yRange (0 0.35); executeControl adjustableRunTime; executeInterval 0.02; }
EOD
    echo 'phases (water); backgroundPressure 0; water { rho0 1000; gamma 7; B 3e4; }' > "$c/constant/phaseProperties"
    echo 'value (0 -9.81);' > "$c/constant/g"
    runCase "$c"
done

"$PY" - "$work" <<'PYEOF'
import sys, os, glob, numpy as np
work = sys.argv[1]
T1, T2 = 3.0 / np.sqrt(9.81 * 0.2), 9.5

def gauge(run):
    path = glob.glob(os.path.join(work, run, "postProcessing/gauge/*/height"))[0]
    d = np.array([[float(v) for v in l.split()] for l in open(path) if l.strip() and not l.startswith("#")])
    return d[:, 0], d[:, 1]

def energy(t, y, a, b):
    m = (t >= a) & (t < b)
    e = y[m] - np.mean(y[m])
    return float(np.trapz(e * e, t[m]))

tw, yw = gauge("wall")
ts, ys = gauge("sponge")
n = min(len(tw), len(ts))
early = tw[:n] < T1
diff = float(np.max(np.abs(yw[:n][early] - ys[:n][early])))
start = energy(tw, yw, 0.0, T1)
Ew, Es = energy(tw, yw, T1, T2), energy(ts, ys, T1, T2)
print(f"before T1 = {T1:.2f} s: runs differ by at most {1000 * diff:.4f} mm")
print(f"int eta^2 dt [m^2 s]: start window {start:.4e}, reflected: wall {Ew:.4e} ({Ew / start:.3f} of start), "
      f"sponge {Es:.4e} ({Es / start:.4f} of start, {Es / Ew:.4f} of the wall's)")
ok = True
if diff > 0.5e-3:
    print("FAIL: the sponge run differs from the wall run before any wave from the zone can reach the gauge"); ok = False
if not Ew / start > 0.1:
    print("FAIL: without the sponge the reflected energy is not above 0.1 of the start window's"); ok = False
if not Es / Ew < 0.12:
    print("FAIL: the sponge reflects 0.12 or more of the energy the wall reflects"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
