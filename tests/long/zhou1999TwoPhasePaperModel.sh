#!/bin/bash
# Long check (label long, not in ./Allrun -test: ./Allrun -test -label long): the coarse
# two-phase Zhou dam break with the paper's model, the tutorial's ./Allrun -paperModel
# (tutorials/damBreak/zhou1999TwoPhase: dx = 0.04, 450 water + 3,150 air particles,
# phaseInterface ColagrossiLandrini2003, the paper's switched alpha 0.03, XSPH 0.5, B = 2.8e6 for
# both phases, chi = 1000 Pa, pressureInterpolation, no MLS; and the same case without the air in singlePhase/), to
# t sqrt(g/H) = 8 (t = 1.978 s), run in a copy of the tree with this build's binaries.
#
# Asserted:
# - the two-phase run reaches t* = 8: its last written time is 1.978 s (the solver stops with
#   an error naming the particle on a NaN, a particle leaving the domain box or a density out
#   of range, so reaching the end time means none of those happened);
# - at every written time (81, every 0.025 s) every fluid particle, water and air, has finite
#   values and lies strictly inside the tank 0 < x < 3.22 m, 0 < y < 1.8 m: no particle escaped
#   and no air particle is inside a wall (the wall-penetration guard keeps particles 0.25 dx
#   from a wall surface, so any particle outside is a defect; tolerance zero);
# - single- and two-phase gauges agree before the cavity could close (the paper: they agree
#   until t* ~ 6.1): the RMS difference of the two runs' gauges H1 and H2 over t* < 5.5
#   (validation.dat, h1SingleTwoRms / h2SingleTwoRms) below 2 dx / H = 0.133 H. Reason for the
#   tolerance: a wave gauge reads the surface of a particle layer, so each run's gauge is
#   uncertain by about one particle spacing (dx / H = 0.067 at dx = 0.04, 15 particles over
#   the column's height); two runs agree at this resolution when they differ by less than two.
#   Measured (2026-12-14, one thread): H1 0.094 H, H2 0.051 H; the paper's "no difference
#   before closure" is not reproduced closer than that at dx = 0.04. Also measured: 81 written
#   times, none with a particle outside; the two-phase run 563,136 steps in 1490 s (1.66e6
#   particle-steps/s, 161,455 wall-guard corrections), single phase 20,515 steps in 9 s; gauge
#   RMS vs Zhou et al. H1 0.059 / H2 0.062 H (two-phase), 0.155 / 0.109 H (single phase).
# - the two-phase gauges against Zhou et al. (RMS over the paper's windows, validation.dat) within
#   the same 2 dx / H (measured 0.059 / 0.062 H), and at most 600,000 steps (measured 563,136:
#   the interface-stiffness step; more means the step law changed).
# Reported: the largest air speed and the wall-guard corrections.
# About 25 minutes on one thread, most of it the two-phase run's 560,000 steps at the
# interface-stiffness time step: 12 x the default's (tests/regression/zhou1999TwoPhase.sh), which
# is why it left the suite (2026-12-17); the paper's terms stay in the suite through
# twoLayerColumn.sh and gong2016LabTutorialPaperModel.sh:
# ctest-timeout: 3600
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/zhou1999TwoPhase"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

runTutorial damBreak/zhou1999TwoPhase "$work" "-paperModel"
case="$TUTORIAL"
grep -h "Wall penetration guard\|Run summary" "$case/log.twoPhaseSph" "$case/singlePhase/log.twoPhaseSph" || true

checkZhou1999TwoPhase "$case" 600000 0.133

checkAllclean
