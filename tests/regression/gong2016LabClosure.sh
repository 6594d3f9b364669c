#!/bin/bash
# Regression: the laboratory wedge drop's closing air cavity, the tutorial's ./Allrun -coarse
# with its default Riemann water-air interface (tutorials/wedgeEntry/gong2016Lab: dx =
# 0.01, the paper's tank, to t = 0.27 s; phaseInterface Rezavand2020, physical air c0 = 343 m/s
# (B = 84,000 Pa), the air's density by summation every step (densityReinitialisation
# lightPhaseSummation, MLS every 20 steps for the water), otherwise the paper's wedge model:
# alpha 0.1 with the switch, XSPH 0.5, water B = 7e5, chi = 1000 Pa, pressureInterpolation).
#
# Asserted: everything the paper's model's tests/long/gong2016LabClosurePaperModel.sh asserts,
# with its tolerances and reasons
# (tests/lib/gong2016LabClosure: the first closed cavity at 0.235 +- 0.015 s, closed in at
# least 90 % of the samples after it, the bubble on the wedge's back, its mean pressure 0.5-1.5
# x chi + rho_w g depth, its volume within 10 % of its first value, no fluid inside the wedge).
# Measured (2026-12-17, 2 threads): 24,452 steps (the paper's terms: 153,603 at the interface
# stiffness, 2214 m/s) in 194 s; closure at 0.2418 s (the paper's terms 0.2382 s), closed in
# 97.2 % of the samples after it, centroid 0.030-0.042 m above the wedge's top, |x| <= 3.7 mm,
# mean pressure 1.08 x (the paper's terms 0.85), volume 62.3 cm^2 (62) within 8.4 % (3.6 %),
# no fluid inside the wedge.
# ctest-timeout: 1800
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/gong2016LabClosure"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/gong2016Lab "$work" "-coarse"
case="$TUTORIAL"
grep -h "Schemes\|Phases\|Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" || true

checkGong2016LabClosure "$case"

checkAllclean
