#!/bin/bash
# Regression: a two-layer hydrostatic column at rest, water (0 <= y <= 0.6 m)
# under air (0.6 <= y <= 1 m) in a closed 1 m x 1 m tank (tests/data/geometry/rectangle.geo),
# dx = 0.05, 2 s, the paper's phases (rho 1000 / 1, gamma 7 / 1.4, one B = 2.8e6 for both,
# background pressure 1000 Pa), pressureInterpolation walls, started from the two-layer
# hydrostatic state of seedParticles.
#
# The scheme settings are the ones that keep this column at rest (measured at dx = 0.025,
# 0.3 s): artificial viscosity alpha 0.1 without the switch (with the paper's switched 0.03
# the air reaches 1 m/s: the switch turns the viscosity off in the still air) and no MLS
# re-initialisation (per-phase MLS strips the air's compressed interface layer every 20 steps
# and the air loses its whole background pressure within 0.2 s: bottom pressure -15 %).
#
# Asserted, at every written time (0.5 s apart) and tolerances:
# - no air particle below the interface (y < 0.6) and the interface rows (top water row at
#   0.575, bottom air row at 0.625) moved by at most dx/2;
# - spurious speeds below 2 % of sqrt(g H_w) = 0.049 m/s, H_w = 0.6 m, in both phases
#   (measured: air 0.041 m/s at 0.5 s falling to 0.010 at 2 s, water 0.004);
# - the interface function object's contour is one line across the tank: length 1 m within
#   2 dx at every written time (measured 0.975 m: it ends where the fluid ends, dx/2 from the
#   walls);
# - the bottom pressure (wall probe at the floor's centre, mean over 1.5-2 s) within 2 % of the
#   two-layer formula p = p_top + rho_a g 0.4 + rho_w g 0.6 (../shared/reference/README.md) with
#   p_top the pressure the top-wall probe reads over the same interval (the acceptance criterion; the
#   2 % is the weight of about one particle row of water, dx/H_w = 8 %, divided by four:
#   measured -1.0 %). p_top is the formula's parameter: in a closed tank the air's pressure level
#   is not fixed at chi but set by the compressible interface settling in the first 0.1 s
#   (the two interface rows close in by 2.4 mm and the whole air layer ends about 0.9 kPa above
#   chi = 1000 Pa at dx = 0.05, about rho_w g h with h = 0.065 m; +0.3 kPa at dx = 0.025);
# - that level bounded separately: the bottom pressure within 15 % of the formula with
#   p_top = chi (measured +11.5 %): it catches a seeding without the air's weight or a lost
#   background pressure (per-phase MLS: -15 %), not the O(h) settling.
# - at most 500,000 steps (10 % above the 454,032 measured at the interface-stiffness step).
# - against the same column without the air (waterAloneColumn, tests/lib/twoLayerColumn): the
#   bottom pressure less the top pressure and the air's weight within 1 % of rho_w g H_w of the
#   water-alone bottom pressure (the reasons in twoLayerColumnRiemann.sh: the wall's own reading
#   of the water column, -1.6 % at dx 0.05, cancels). Measured (2026-12-17): +21 Pa (+0.35 %).
# Measured (2026-12-14): 57 s with 2 threads (454,032 steps at the interface-stiffness time
# step, StableTimeStep_Gong2016.H).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/twoLayerColumn"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
# the paper's interface terms and shared B; its step is the interface speed's (454,032 steps)
waterAloneColumn "$work/water" "" 0.5
twoLayerColumn "$work" "" 2.8e6 0.5 500000 "$work/water"
