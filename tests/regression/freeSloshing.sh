#!/bin/bash
# Regression: free sloshing in the Faltinsen et al. (2000) tank, L = 1.73 m,
# depth 0.6 m, started from rest with the surface in the first linear mode,
# eta = a cos(pi x / L), a = 0.04 m (tests/data/geometry/faltinsenFreeSloshing.geo),
# dx = 0.02, 8 s (about 5 periods), with both boundary treatments.
# Asserted: the period of the fluid's centre of mass (it follows the antisymmetric modes,
# mode 1 dominating, mode 3 at 1/9 of its amplitude) equals the linear first-mode period
# 1.6678 s within 2 % (the acceptance tolerance: linear theory at a/L = 0.023). The period is
# the mean time between every other zero crossing after t = 0.5 s (the start from a flat
# hydrostatic pressure under a curved surface sheds a transient first); a sinusoid fit is
# biased by the mode-3 content (measured: crossings +1.1 %, plain fit +0.9 to +1.8 %,
# fit with a linear decay term -4 %).
# Reported, not asserted: the amplitude of successive swings of each treatment and the
# amplitude ratio per period of a log-linear fit to them (the paper claims
# pressureInterpolation damps less than dynamic). Measured: swings [mm] 21.7 12.1 18.5 11.2
# 11.9 11.4 (pressureInterpolation) and 18.0 14.4 16.3 13.3 12.1 9.9 10.9 (dynamic): at
# dx = 0.02 over 5 periods the mode-3 beating dominates (first-to-sixth swing 0.53 vs 0.55;
# fitted ratio per period 0.807 vs 0.834, i.e. pressureInterpolation decays slightly faster,
# from a larger first swing): the paper's claim is not confirmed at this resolution.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

for bt in pressureInterpolation dynamic; do
    c="$work/$bt"
    mkdir -p "$c/system" "$c/constant/geometry"
    cp "$SRC/tests/data/geometry/faltinsenFreeSloshing.geo" "$c/constant/geometry/"
    cat > "$c/system/controlDict" <<EOD
application twoPhaseSph; startFrom startTime; startTime 0; endTime 8; deltaT 1e-4;
adjustTimeStep yes; maxCo 0.3; writeControl adjustableRunTime; writeInterval 8; writeVTK no;
EOD
    cat > "$c/system/sphSchemes" <<EOD
particleSpacing 0.02; hByDx 1.3; kernel cubicSpline;
artificialViscosity { alpha 0.01; switch on; }    // the paper's sloshing values
XSPH { epsilon 0.1; }
densityReinitialisation { type MLS; interval 20; }
boundary { type $bt; }
EOD
    cat > "$c/system/seedDict" <<EOD
geometry "constant/geometry/faltinsenFreeSloshing.geo";
regions { water { surface water; phase water; freeSurface 0.6; } }
EOD
    cat > "$c/system/boundaryDict" <<EOD
geometry "constant/geometry/faltinsenFreeSloshing.geo";
patches { tank { curves (walls); type wall; fluidSide inside; } }
EOD
    cat > "$c/system/functions" <<EOD
energy { type energy; executeControl adjustableRunTime; executeInterval 0.01; }
EOD
    echo 'phases (water); backgroundPressure 0; water { rho0 1000; gamma 7; B 1e5; }' > "$c/constant/phaseProperties"
    echo 'value (0 -9.81);' > "$c/constant/g"
    runCase "$c"
done

"$PY" - "$work" <<'PYEOF'
import sys, os, glob, numpy as np
work = sys.argv[1]
T1 = 1.6678
ok = True
for bt in ("pressureInterpolation", "dynamic"):
    path = glob.glob(os.path.join(work, bt, "postProcessing/energy/*/momentum.dat"))[0]
    d = np.array([[float(v) for v in l.split()] for l in open(path) if l.strip() and not l.startswith("#")])
    m = d[:, 0] >= 0.5
    t, x = d[m, 0], d[m, 4] - np.mean(d[m, 4])
    z = np.array([t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]) for i in range(len(x) - 1) if x[i] * x[i + 1] < 0])
    if len(z) < 5:
        print(f"{bt}: FAIL: only {len(z)} zero crossings"); ok = False; continue
    periods = z[2:] - z[:-2]
    T = float(np.mean(periods))
    swings = [float(np.abs(x[(t >= a) & (t < b)]).max()) for a, b in zip(z[:-1], z[1:])]
    err = T / T1 - 1
    # decay: log-linear fit of the complete swings (half periods) against their index
    full = np.array(swings[:-1])
    decay = float(np.exp(2 * np.polyfit(np.arange(len(full)), np.log(full), 1)[0]))
    print(f"{bt}: period {T:.4f} s ({100 * err:+.2f} % of {T1}; single periods {np.round(periods, 3)}), "
          f"centre-of-mass swings [mm] {np.round(1000 * np.array(swings), 2)}, "
          f"fitted amplitude ratio per period {decay:.3f}")
    if abs(err) > 0.02:
        print("  FAIL: period off by more than 2 %"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
