#!/bin/bash
# Regression: free sloshing in the Faltinsen et al. (2000) tank, L = 1.73 m,
# depth 0.6 m, started from rest with the surface in the first linear mode,
# eta = a cos(pi x / L), a = 0.04 m: the tutorial sloshing/freeSloshing's default run
# (./Allrun: dx = 0.02, 8 s, about 5 periods, both boundary treatments), in a copy of the
# tree with this build's binaries.
# Asserted, from its postProcessing/validation.dat (plot.py): the period of the fluid's
# centre of mass (it follows the antisymmetric modes, mode 1 dominating, mode 3 at 1/9 of
# its amplitude) equals the linear first-mode period 1.6678 s within 2 % for each treatment
# (the acceptance tolerance: linear theory at a/L = 0.023), from at least 7 zero crossings;
# and the tutorial's Allclean leaves its inputs only. The period is the mean time between
# every other zero crossing after t = 0.5 s (the start from a flat hydrostatic pressure under
# a curved surface sheds a transient first); a sinusoid fit is biased by the mode-3 content
# (measured: crossings +1.1 %, plain fit +0.9 to +1.8 %, fit with a linear decay term -4 %).
# Reported, not asserted: the amplitude of successive swings of each treatment and the
# amplitude ratio per period of a log-linear fit to them (the paper claims
# pressureInterpolation damps less than dynamic). Measured (2026-12-24, this run, 2 threads,
# 57 s): period -0.94 % (pressureInterpolation, 8 crossings) and -1.19 % (dynamic, 9);
# swings [mm] 21.8 12.2 17.9 11.0 11.8 11.1 7.1 and 17.8 14.6 15.4 10.8 12.7 9.7 9.1 7.5: at
# dx = 0.02 over 5 periods the mode-3 beating dominates (fitted ratio per period 0.798 vs
# 0.807, i.e. pressureInterpolation decays slightly faster, from a larger first swing): the
# paper's claim is not confirmed at this resolution. (The same set-up written out in this
# script before 2026-12-24, saving only at the end, gave swings within 0.6 mm of these: the
# write times move the adjustable step.)
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial sloshing/freeSloshing "$work" ""
cat "$TUTORIAL/log.plot"

"$PY" - "$TUTORIAL/postProcessing/validation.dat" <<'PYEOF'
import sys
lines = [l.split() for l in open(sys.argv[1]) if l.strip()]
keys = lines[0][1:]
rows = [dict(zip(keys, l)) for l in lines[1:]]
ok = len(rows) == 2
if not ok:
    print(f"FAIL: {len(rows)} validation rows, expected 2 (pressureInterpolation, dynamic)")
for r in rows:
    err, n = float(r["periodError"]), int(r["crossings"])
    print(f"{r['boundary']}: dx {r['dx']}, period {float(r['period']):.4f} s ({100 * err:+.2f} %), {n} crossings, "
          f"swings {r['swingFirst']} .. {r['swingLast']} m, ratio per period {r['decayPerPeriod']}")
    if float(r["dx"]) != 0.02:
        print("  FAIL: not the tutorial's default dx 0.02"); ok = False
    if not abs(err) <= 0.02:
        print("  FAIL: period off by more than 2 %"); ok = False
    if n < 7:
        print("  FAIL: fewer than 7 zero crossings"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF

checkAllclean
