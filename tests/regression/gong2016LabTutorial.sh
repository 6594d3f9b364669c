#!/bin/bash
# Regression: the laboratory wedge-drop tutorial's -test run
# (tutorials/wedgeEntry/gong2016Lab, ./Allrun -test), run in a copy of the tree with this build's
# binaries: the paper's iron wedge (breadth 0.1 m, 30 deg, 11.48 kg/m) entering at 1.981 m/s (the
# 0.2 m drop), free in y, two phases in a closed 0.4 x 0.3 m tank (0.2 m water under 0.1 m air;
# the tutorial's 0.9 x 0.975 m cut down: the bottom's sound echo returns 5.7 ms after the impact),
# air also in the gaps under the wedge's faces, dx = 0.005 (20 particles across the wedge), the
# tutorial's default model (phaseInterface Rezavand2020, physical air c0 = 343 m/s, the air by
# summation and MLS every 20 steps for the water, alpha 0.1 with the switch, XSPH 0.5, water
# B = 7e5, chi = 1000 Pa, pressureInterpolation), to t = 15 ms (Wagner's chine wetting: 10.1 ms);
# and the same case without the air (runGong2016LabWaterOnly, tests/lib/gong2016LabTutorial).
#
# Asserted (tests/lib/gong2016LabTutorial):
# - the run reaches t = 0.015 s (the solver stops on a NaN, an escaped particle or a density out
#   of range);
# - no fluid particle (water or air) inside the wedge at any of the 7 written times (every
#   2.5 ms; tolerance 0, as tests/regression/zhao1996Tutorial.sh). The chines are 30 deg tips,
#   thinner than dx/2 over their last 0.87 dx, where no body particle fits: before the
#   wall-penetration guard reached into such a tip (WallPenetrationGuard.H) an air particle lay
#   0.01 dx inside the left chine at t = 5 ms. Control: the triangle with its faces 1 dx further
#   out holds fluid, so the check can see a crossing;
# - the falling speed lies between the free-fall von Karman (upper) and Wagner (lower) curves,
#   d/dt[(M + m_a) V] = M g, from the time the apex is one kernel support deep (2h / V_I =
#   6.6 ms) to Wagner's chine wetting (10.1 ms): shared/reference/README.md. Before that the
#   body's kernel reaches water its surface has not touched yet, and the impulsive start (the
#   wedge at full speed on the still surface) costs 0.4 % of V_I in the first 0.5 ms: the
#   water-only run of this case is 1.48 / 1.11 / 1.05 of the way to Wagner's curve at 2 / 3 /
#   4 ms, 0.94 at 5-6 ms (measured 2026-12-17). Until 2026-12-17 the window began at 2 ms, which
#   only the paper's air (below) passed. A force of the wrong sign, a wrong mass or a missing
#   gravity puts the wedge outside. Measured (2026-12-17): 0.51 .. 0.93; the speed at Wagner's
#   chine wetting 1.079 x Wagner's;
# - the two-phase wedge falls as the water-only one: the largest difference of their speeds up
#   to the chine wetting within 0.01 V_I. Reason: at 30 deg deadrise the air escapes freely from
#   under the faces (its pressure there ~ rho_air (V cot beta)^2 ~ 12 Pa against the water's
#   ~ rho_w V^2 ~ 4 kPa), so the air should change the fall by far less than the speed's drop
#   by the chine wetting (16 % of V_I); 0.01 V_I is 6 % of that drop. Measured (2026-12-17):
#   0.0034 V_I (RMS 0.0016). The paper's model differs by 0.042 V_I (its air, with the water's
#   B, holds the surface down: tests/regression/gong2016LabTutorialPaperModel.sh reports it), the
#   Riemann interface with the paper's air stiffness (B 7e5, c0 990 m/s) by 0.019 V_I.
# Measured (2026-12-17, one thread): 5,668 particles, 2,813 steps in 17 s (the paper's model
# 17,096 steps); the water-only run 4,132 particles, 577 steps, 2 s.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/gong2016LabTutorial"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial wedgeEntry/gong2016Lab "$work" -test
case="$TUTORIAL"
grep -h "Schemes\|Phases\|Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" || true
runGong2016LabWaterOnly "$case" "$work/waterOnly"

checkGong2016LabTutorial "$case" "$work/waterOnly" yes

checkAllclean
