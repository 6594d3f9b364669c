#!/bin/bash
# Long check (label long, not in ./Allrun -test: ./Allrun -test -label long): the laboratory
# wedge drop's closing air cavity with the paper's model, the tutorial's -paperModel -coarse run
# (tutorials/wedgeEntry/gong2016Lab, ./Allrun -paperModel -coarse): the paper's iron wedge (breadth 0.1 m,
# 30 deg, 11.48 kg/m) entering at 1.981 m/s water 0.6 m deep in the paper's closed 0.9 x 0.975 m
# tank, two phases, dx = 0.01 (10 particles across the wedge), the paper's model
# (phaseInterface ColagrossiLandrini2003, alpha 0.1 with the switch, XSPH 0.5, B = 7e5, chi = 1000 Pa, MLS every 20 steps, pressureInterpolation), to
# t = 0.27 s. The cavity the wedge opens behind it pinches off 0.1 m under the surface (deep
# closure) and leaves a bubble on the wedge's back; the paper reports the closure at 0.235 s.
#
# Asserted:
# - the run reaches t = 0.27 s;
# - the cavity function object (sampled every 0.2 ms) finds the first closed cavity at
#   0.235 +- 0.015 s. Reason: the paper's time (its experiment and its SPH agree on the closure);
#   our dx 0.01 and 0.005 (the tutorial's default) runs agree to 0.2 ms, so the tolerance is
#   for the paper's setting we do not know (its time origin: read as after the impact, see the
#   tutorial's Allrun) rather than for resolution. A cavity that never closes, or closes at the
#   release-time reading's 33 ms, fails. Measured (2026-12-14): 0.2382 s (dx 0.005: 0.2382 s);
# - after the closure a closed cavity is found in at least 90 % of the samples (measured 95.6 %:
#   a few samples see the bubble split below minParticles or touch the open air at the pinch);
# - the bubble sits on the wedge's back: its centroid within B/4 of the axis, above the wedge's
#   top and less than 0.1 m above it, below the still surface. Measured: |x| <= 0.0043 m,
#   0.034-0.042 m above the top;
# - it holds the water's pressure: its volume-weighted mean pressure, averaged over the samples
#   after the closure, is 0.5-1.5 x chi + rho_w g (depth of its centroid). Reason: the bubble
#   breathes (0.8-6.4 kPa at dx 0.01), so one sample says little, but on average it balances
#   the water around it; open air would read chi, 0.28 x. Measured: 0.85 (dx 0.005: 0.76);
# - its volume stays within 10 % of its first value. Reason: at B = 7e5 the air's bulk modulus
#   is about 1e6 Pa, so the pressure swings change the volume by under 1 %; what changes the
#   sum is particles at its edge joining or leaving the cluster (one particle is 1.6 % of the
#   bubble at dx 0.01), so 10 % is several particles: air gained or lost. Measured: 3.6 % (62 cm^2);
# - no fluid particle inside the wedge at the 20 written times (tolerance 0; sphtools.wedge_penetration,
#   whose control with the faces 1 dx further out must find fluid).
# Measured (2026-12-14): 9,891 particles, 153,603 steps, 14-17 minutes on one thread (25 beside
# another run): 6.3 x the steps of the default (tests/regression/gong2016LabClosure.sh), which is why
# it left the suite (2026-12-17).
# ctest-timeout: 2400
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/gong2016LabClosure"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/gong2016Lab "$work" "-paperModel -coarse"
case="$TUTORIAL"
grep -h "Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" || true

checkGong2016LabClosure "$case"

checkAllclean
