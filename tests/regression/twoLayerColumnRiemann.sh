#!/bin/bash
# Regression: the still two-layer column of twoLayerColumn.sh (0.6 m water under 0.4 m air in
# a closed 1 m x 1 m tank, dx = 0.05, 2 s, chi = 1000 Pa, alpha 0.1 unswitched, no MLS) with
# the Riemann water-air interface (`phaseInterface { type Rezavand2020; }`,
# RiemannInterface_Rezavand2020.H) and the air at the water's sound speed (c0 = 140 m/s:
# B_air = rho c^2 / gamma = 14,000 Pa, Rezavand et al.'s choice of one sound speed), so each
# particle steps on 140 m/s: the single-phase step.
#
# Asserted: everything twoLayerColumn.sh asserts, with its tolerances (no air below the
# interface, the interface rows within dx/2, spurious speeds below 2 % of sqrt(g H_w),
# the interface one line across the tank, the bottom pressure within 2 % of the two-layer
# formula with the measured top pressure and within 15 % with p_top = chi), and at most 20,000
# steps (the paper's interface terms need 454,032; a step on the interface speed would fail).
# Also asserted, against the same column without the air (waterAloneColumn, the same schemes):
# the two-layer bottom pressure less the top pressure and the air's weight within 1 % of
# rho_w g H_w (59 Pa) of the water-alone bottom pressure: the issue's "bottom pressure within 1 %
# of the two-layer formula" for what the interface controls. Reason: the formula's 2 % criterion
# above also carries the wall's reading of the water column (the water alone reads -1.62 % of
# rho_w g H_w at dx 0.05 and -1.41 % at dx 0.025, measured 2026-12-17), which no interface can
# mend; what the interface must do is hand the water the air's pressure and weight, and that is
# this difference. Measured (2026-12-17, one thread): run 1 -25 Pa (-0.43 %), run 2 -20 Pa
# (-0.35 %); at dx 0.025 (run 2's schemes, not in the test) -26 Pa: an offset that does not
# shrink with dx, not yet explained (26 Pa is c^2 x 0.13 % of the soft air's density).
# Run 1, the air's density by continuity, without XSPH: with XSPH epsilon 0.5 the soft air
# develops a circulation after 1 s (0.18 m/s at 1.5 s, 0.35 at 2 s; the same at maxCo 0.1, with
# density diffusion, or with alpha 0.3: 0.053 at 2 s), without it the air stays below 0.05 m/s.
# Run 2, the air's density by summation (densityReinitialisation lightPhaseSummation, MLS every
# 20 steps for the water) with the paper's XSPH 0.5: the same assertions. Measured (2026-12-17,
# one thread): air 0.028 / 0.0045 / 0.0061 / 0.0076 m/s, the bottom air row 1 cm (dx/5) closer
# to the water (the count includes the water below), bottom pressure -1.62 %.
# Not asserted, measured: with the tutorial -riemann's physical air (c0 343 m/s, B 84,000 Pa)
# and summation the still air reaches 0.18 m/s (lattice noise: the summed density varies by
# 0.3 %, which is c^2 x 0.003 = 350 Pa at 343 m/s, 60 Pa at 140 m/s) and the bottom pressure is
# -2.0 %.
# Not asserted, measured (2026-12-17, run 2 written every 0.05 s): a start transient, the air
# at 0.2-0.67 m/s up to 0.45 s (0.076 at 0.4 s), from the corners where water, air and the
# side walls meet (the air's density 0.5 % off rho0 there), decayed by 0.5 s. With `fused yes`
# (the count in the pair loop) it decays about 0.05 s later: 0.051 m/s at 0.5 s, identical to
# run 2 from 1 s on.
# The CFL sweep of this column (tests/benchmark/cflSweep, no XSPH, fixed dt = Co h / 140 m/s,
# to 0.5 s; README "Accuracy"): at rest up to Co 0.3 like the water alone, the paper's terms only
# at 0.02.
# Measured (2026-12-17): 14,378 steps, 13.7 s on one thread; air 0.026 / 0.041 / 0.0045 / 0.012 m/s
# at 0.5 / 1 / 1.5 / 2 s, interface rows within 1.3 mm, bottom pressure -1.75 % (formula with
# the top pressure), -1.5 % with p_top = chi (the soft air settles only 15 Pa above chi).
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
. "$2/tests/lib/twoLayerColumn"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir -p "$work/continuity" "$work/summation"
riemann="phaseInterface { type Rezavand2020; }"
summation="$riemann
densityReinitialisation { type lightPhaseSummation; }"
waterAloneColumn "$work/continuity/water" "$riemann" 0
twoLayerColumn "$work/continuity" "$riemann" 14000 0 20000 "$work/continuity/water"
waterAloneColumn "$work/summation/water" "$summation" 0.5
twoLayerColumn "$work/summation" "$summation" 14000 0.5 20000 "$work/summation/water"
