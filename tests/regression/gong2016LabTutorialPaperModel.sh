#!/bin/bash
# Regression: the laboratory wedge-drop tutorial's -test run with the paper's model
# (tutorials/wedgeEntry/gong2016Lab, ./Allrun -paperModel -test): the case of
# gong2016LabTutorial.sh with the paper's Colagrossi-Landrini terms across the interface
# (phaseInterface ColagrossiLandrini2003), one B = 7e5 for both phases (the air's c0 990 m/s),
# MLS every 20 steps for both, the time step on the interface stiffness sqrt(7 B / rho_air) =
# 2214 m/s. The paper's two-phase model's short check in the suite (its full-length checks:
# tests/long/*PaperModel.sh; the still column: twoLayerColumn.sh).
#
# Asserted (tests/lib/gong2016LabTutorial, with gong2016LabTutorial.sh's tolerances and reasons):
# - the run reaches t = 0.015 s; no fluid particle inside the wedge at the 7 written times;
# - the falling speed between the von Karman and Wagner curves from the apex one kernel support
#   deep (6.6 ms) to Wagner's chine wetting (10.1 ms). Measured (2026-12-17): 0.39 .. 0.49 (2-6.6
#   ms: 0.35 .. 0.44); at the chine wetting 1.097 x Wagner's speed.
# Reported, not asserted: the difference from the water-only run of the same case. Measured
# (2026-12-17): 0.042 V_I at 7 ms: the paper's air, as stiff as the water, holds the surface
# beside the wedge down, so the wedge is slowed less than without air (Riemann interface with
# physical air: 0.0034 V_I).
# Measured (2026-12-17, one thread): 5,668 particles, 17,096 steps in 85 s.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/gong2016LabTutorial"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/gong2016Lab "$work" "-paperModel -test"
case="$TUTORIAL"
grep -h "Schemes\|Phases\|Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" || true
runGong2016LabWaterOnly "$case" "$work/waterOnly"

checkGong2016LabTutorial "$case" "$work/waterOnly" no

checkAllclean
