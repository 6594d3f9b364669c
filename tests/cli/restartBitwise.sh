#!/bin/bash
# Restart test of twoPhaseSph: tutorials/hydrostatic/tank at dx = 0.05 run
#   A: straight through to 0.1 s (writeInterval 0.05), and
#   B: to 0.05 s, then restarted (startFrom latestTime, the tutorial's
#      setting) with endTime 0.1,
# must give bitwise identical 0.1/particles.h5: every dataset under
# /particles (x y u v rho p ax ay drho m ... id) equal as raw arrays, and
# the root attributes time, step and dt equal; the VTK series indexes list the
# same files and times. For the tutorial's schemes and for a variant with the
# viscosity switch on and the dynamic boundary; each with 1 OpenMP thread and
# again with 2 threads (A and B with the same count: results are
# deterministic for a given thread count, DESIGN.md section 5).
# Usage: bash restartBitwise.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1
src=$2
py=/usr/bin/python3          # Debian python with numpy, h5py (not pyenv's)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Idle OpenMP threads sleep instead of spinning: the 2-thread runs share the
# 2 cores with other tests (ctest -j2); no effect on the results.
export OMP_WAIT_POLICY=passive

fail() { echo "FAIL: $*" >&2; exit 1; }
# run <log> <command...>: exit status 0, the log (stdout) ends with End, nothing on stderr
run() {
    local log=$1; shift
    local rc=0
    "$@" >"$log" 2>"$log.err" || rc=$?
    [ "$rc" -eq 0 ] || { tail -20 "$log" "$log.err" >&2; fail "'$*' exited $rc"; }
    [ ! -s "$log.err" ] || { cat "$log.err" >&2; fail "'$*' wrote to stderr on a good run"; }
    [ "$(tail -n 1 "$log")" = "End" ] || { tail -5 "$log" >&2; fail "'$*': log does not end with End"; }
}

# Two variants of the tutorial's inputs (-L: the geometry link becomes a file),
# each seeded once at dx = 0.05:
#   tutorial  as it is (pressureInterpolation boundary, constant viscosity)
#   switch    the viscosity switch of eq. (9) on (the default; its k is state
#             carried from step to step) and the dynamic boundary (wall
#             densities are integrated: state too)
#   fromDepth the water's c0 from the seeded depth (soundSpeed { type fromDepth; }):
#             the depth travels in the state file, so the restart has the same c0
variants=(tutorial switch fromDepth)
declare -A schemes=(
    [tutorial]=''
    [switch]='artificialViscosity { switch on; } boundary { type dynamic; }'
    [fromDepth]=''
)
for variant in "${variants[@]}"; do
    base=$tmp/$variant
    mkdir -p "$base"
    cp -rL "$src/tutorials/hydrostatic/tank/system" "$src/tutorials/hydrostatic/tank/constant" "$base/"
    rm -f "$base"/system/*.variant   # left by an Allrun in the source tree: tracked inputs only
    grep -q '^startFrom  *latestTime;' "$base/system/controlDict" \
        || fail "the tutorial controlDict does not restart from latestTime"
    printf 'particleSpacing 0.05;\n%s\n' "${schemes[$variant]}" >"$base/system/sphSchemes.variant"
    if [ "$variant" = fromDepth ]; then
        sed -i 's|^ *c0 .*|    soundSpeed { type fromDepth; coefficient 10; }|' "$base/constant/phaseProperties"
        grep -q "type fromDepth" "$base/constant/phaseProperties" || fail "fromDepth: the phaseProperties edit did not apply"
    fi
    run "$base.log.seed" "$bin/seedParticles" -case "$base"
    run "$base.log.walls" "$bin/makeBoundaryParticles" -case "$base"
done

for variant in "${variants[@]}"; do
for threads in 1 2; do
    base=$tmp/$variant
    A=$tmp/$variant.A$threads B=$tmp/$variant.B$threads
    what="$variant, $threads thread(s)"
    cp -r "$base" "$A"
    cp -r "$base" "$B"

    echo 'endTime 0.1; writeInterval 0.05;' >"$A/system/controlDict.variant"
    OMP_NUM_THREADS=$threads run "$A/log.twoPhaseSph" "$bin/twoPhaseSph" -case "$A"

    echo 'endTime 0.05; writeInterval 0.05;' >"$B/system/controlDict.variant"
    OMP_NUM_THREADS=$threads run "$B/log.twoPhaseSph.1" "$bin/twoPhaseSph" -case "$B"
    if ! { [ -f "$B/0.05/particles.h5" ] && [ ! -e "$B/0.1" ]; }; then
        fail "B ($what): the first part did not stop at 0.05"
    fi
    echo 'endTime 0.1; writeInterval 0.05;' >"$B/system/controlDict.variant"
    OMP_NUM_THREADS=$threads run "$B/log.twoPhaseSph.2" "$bin/twoPhaseSph" -case "$B"
    grep -q "Reading .*0\.05/particles\.h5" "$B/log.twoPhaseSph.2" \
        || { head -30 "$B/log.twoPhaseSph.2" >&2; fail "B ($what): the second run did not restart from 0.05"; }
    grep -q "Threads: *$threads\$" "$A/log.twoPhaseSph" || fail "A ($what) did not run with $threads thread(s)"
    if [ "$variant" = switch ]; then
        grep -q "boundary dynamic.*(switch)" "$A/log.twoPhaseSph" \
            || { grep "Schemes:" "$A/log.twoPhaseSph" >&2; fail "A ($what): the variant's schemes are not in effect"; }
    fi
    if [ "$variant" = fromDepth ]; then
        for log in "$A/log.twoPhaseSph" "$B/log.twoPhaseSph.2"; do
            grep -q "Sound speed of water: fromDepth, c0 = 10 sqrt(g H), H = 0.6 m (the seeded depth): c0 24.26" "$log" \
                || { grep -i "sound\|Phases" "$log" >&2; fail "$what: $log does not have c0 = 10 sqrt(g 0.6)"; }
        done
    fi

    for t in 0.05 0.1; do
        [ -f "$A/$t/particles.h5" ] || fail "A ($what): no $t/particles.h5"
        [ -f "$B/$t/particles.h5" ] || fail "B ($what): no $t/particles.h5"
    done

    "$py" - "$A/0.1/particles.h5" "$B/0.1/particles.h5" "$what" <<'PY' \
        || fail "restart is not bitwise identical ($what)"
import sys, h5py, numpy as np
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
what = sys.argv[3]
bad = []
for k in ("time", "step", "dt", "dx", "h", "nParticles", "liquidDepth"):
    va, vb = a.attrs[k], b.attrs[k]
    if not np.array_equal(np.asarray(va), np.asarray(vb)):
        bad.append("attribute %s: %r vs %r" % (k, va, vb))
assert abs(a.attrs["time"] - 0.1) < 1e-12, a.attrs["time"]
PA, PB = a["particles"], b["particles"]
if sorted(PA.keys()) != sorted(PB.keys()):
    bad.append("datasets differ: %s vs %s" % (sorted(PA.keys()), sorted(PB.keys())))
required = "x y u v rho p ax ay drho m nx ny wx wy phase layer group kind id".split()
missing = [k for k in required if k not in PA]
assert not missing, "datasets missing: %s" % missing
for k in sorted(PA.keys()):
    da, db = PA[k][:], PB[k][:]
    if da.dtype != db.dtype or da.shape != db.shape:
        bad.append("%s: %s%s vs %s%s" % (k, da.dtype, da.shape, db.dtype, db.shape))
        continue
    # raw bytes: NaN payloads and signed zeros count too
    if not np.array_equal(da.view(np.uint8), db.view(np.uint8)):
        n = int(np.sum(da != db))
        diff = np.max(np.abs(da.astype(np.float64) - db.astype(np.float64)))
        bad.append("%s: %d of %d values differ (max |diff| %g)" % (k, n, len(da), diff))
if bad:
    print("A (straight) vs B (restarted at 0.05), %s:\n  " % what + "\n  ".join(bad), file=sys.stderr)
    sys.exit(1)
print("restart bitwise identical (%s): %d particles, step %d"
      % (what, len(PA["x"]), int(a.attrs["step"])), file=sys.stderr)
PY
    # the restarted run continues the ParaView series: the same files and times as A
    for s in fluid walls; do
        cmp -s "$A/VTK/$s.vtu.series" "$B/VTK/$s.vtu.series" \
            || { diff "$A/VTK/$s.vtu.series" "$B/VTK/$s.vtu.series" >&2 || true;
                 fail "B ($what): VTK/$s.vtu.series differs from A's"; }
    done
done
done
echo "restartBitwise test passed"
