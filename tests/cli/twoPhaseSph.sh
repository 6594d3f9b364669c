#!/bin/bash
# CLI test of the solver twoPhaseSph: -help, an unknown option, a case
# without system/controlDict, malformed controlDicts (missing ';', a
# misspelled key), a case without 0/particles.h5, and a tiny real run of
# tutorials/hydrostatic/tank (dx = 0.05, 0.05 s) checked for: exit 0, empty
# stdout, log ending with End, the time directories, the VTK series, and the
# last fluid .vtu (meshio) against the last state file (h5py).
# Usage: bash twoPhaseSph.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1
src=$2
py=/usr/bin/python3          # Debian python with numpy, h5py, meshio (not pyenv's)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

# --- -help and bad command lines
expect 0 "" "$bin/twoPhaseSph" -help
grep -q "Usage" "$tmp/out" || fail "-help does not print the usage"
grep -q "twoPhaseSph" "$tmp/out" || fail "-help does not name the application"
expect 2 "noSuchOption" "$bin/twoPhaseSph" -noSuchOption
expect 2 "" "$bin/twoPhaseSph" -case             # option without its argument

# --- a case without system/controlDict
mkdir -p "$tmp/empty"
expect 1 "FATAL ERROR.*system/controlDict" "$bin/twoPhaseSph" -case "$tmp/empty"

# --- the tutorial's inputs (-L: the geometry link becomes a file)
c=$tmp/tank
mkdir -p "$c"
cp -rL "$src/tutorials/hydrostatic/tank/system" "$src/tutorials/hydrostatic/tank/constant" "$c/"
rm -f "$c"/system/*.variant      # left by an Allrun in the source tree: tracked inputs only
if ! { [ -f "$c/constant/geometry/hydrostaticTank.geo" ] && [ ! -L "$c/constant/geometry/hydrostaticTank.geo" ]; }; then
    fail "the geometry was not copied as a file"
fi
cp "$c/system/controlDict" "$tmp/controlDict.orig"
grep -q '^endTime  *5;' "$tmp/controlDict.orig" || fail "tutorial controlDict has no 'endTime 5;' line to break"

# missing ';': the next line's words become part of the value
sed 's/^endTime  *5;/endTime         5/' "$tmp/controlDict.orig" >"$c/system/controlDict"
line=$(grep -n '^endTime' "$c/system/controlDict" | cut -d: -f1)
expect 1 "system/controlDict:$line: .*endTime.*;" "$bin/twoPhaseSph" -case "$c"

# missing ';' after the last entry of the file
cp "$tmp/controlDict.orig" "$c/system/controlDict"
echo 'maxDeltaT 1' >>"$c/system/controlDict"
line=$(wc -l <"$c/system/controlDict")
expect 1 "system/controlDict:$line: .*maxDeltaT.*';'" "$bin/twoPhaseSph" -case "$c"

# dictionaries a case must not be able to crash or hang the reader with (before 2026-12-17: 100,000
# nested sub-dictionaries overflowed the stack, #include "/dev/zero" read until memory ran out, and
# a 100,000-character key was echoed in full)
cp "$tmp/controlDict.orig" "$c/system/controlDict"
"$py" -c "import sys; sys.stdout.write('deep ' + '{ a '*100000 + '}'*100000 + '\n')" >>"$c/system/controlDict"
expect 1 "controlDict:[0-9]+: .*nested more than 100 deep" timeout 60 "$bin/twoPhaseSph" -case "$c"
cp "$tmp/controlDict.orig" "$c/system/controlDict"
echo '#include "/dev/zero"' >>"$c/system/controlDict"
expect 1 "/dev/zero: not a regular file" timeout 60 "$bin/twoPhaseSph" -case "$c"
cp "$tmp/controlDict.orig" "$c/system/controlDict"
"$py" -c "import sys; sys.stdout.write('k' * 100000 + ' 1;\n')" >>"$c/system/controlDict"
expect 1 "characters left out.*unknown key" "$bin/twoPhaseSph" -case "$c"
[ "$(wc -c <"$tmp/err")" -lt 3000 ] || fail "a 100,000-character key is echoed in full ($(wc -c <"$tmp/err") bytes)"

# OpenFOAM's functions inside controlDict: an error naming system/functions
cp "$tmp/controlDict.orig" "$c/system/controlDict"
printf 'functions\n{\n    p { type probes; fields (p); probeLocations ((0.5 0.1)); }\n}\n' >>"$c/system/controlDict"
line=$(grep -n '^functions' "$c/system/controlDict" | cut -d: -f1)
expect 1 "system/controlDict:$line: functions: function objects go in their own file here, system/functions" \
    "$bin/twoPhaseSph" -case "$c"

# misspelled key
sed 's/^endTime /endTme  /' "$tmp/controlDict.orig" >"$c/system/controlDict"
line=$(grep -n '^endTme' "$c/system/controlDict" | cut -d: -f1)
expect 1 "system/controlDict:$line: endTme: unknown key; did you mean 'endTime'\?" "$bin/twoPhaseSph" -case "$c"

# --- no 0/particles.h5 (nothing seeded yet)
cp "$tmp/controlDict.orig" "$c/system/controlDict"
echo 'startFrom startTime;' >"$c/system/controlDict.variant"
expect 1 "FATAL ERROR.*0/particles\.h5.*seedParticles" "$bin/twoPhaseSph" -case "$c"
rm "$c/system/controlDict.variant"            # the tutorial's startFrom latestTime
expect 1 "FATAL ERROR.*latestTime.*particles\.h5.*seedParticles" "$bin/twoPhaseSph" -case "$c"

# --- a tiny real case: dx = 0.05 (20 x 12 fluid particles), 0.05 s
echo 'particleSpacing 0.05;' >"$c/system/sphSchemes.variant"
echo 'endTime 0.05; writeInterval 0.025;' >"$c/system/controlDict.variant"
grep -q 'hydrostaticTank.geo' "$c/system/seedDict" || fail "seedDict does not use hydrostaticTank.geo"
expect 0 "End" "$bin/seedParticles" -case "$c"
expect 0 "End" "$bin/makeBoundaryParticles" -case "$c"
expect 0 "" "$bin/twoPhaseSph" -case "$c"
cp "$tmp/out" "$tmp/log.twoPhaseSph"   # the log goes to stdout (OpenFOAM's habit: twoPhaseSph > log)
[ ! -s "$tmp/err" ] || { head -5 "$tmp/err" >&2; fail "twoPhaseSph wrote to stderr on a good run (errors only)"; }
[ "$(tail -n 1 "$tmp/log.twoPhaseSph")" = "End" ] || { tail -5 "$tmp/log.twoPhaseSph" >&2; fail "the log does not end with End"; }
grep -q "FATAL\|WARNING" "$tmp/log.twoPhaseSph" && { cat "$tmp/log.twoPhaseSph" >&2; fail "the log has an error or warning"; }
for t in 0.025 0.05; do
    [ -f "$c/$t/particles.h5" ] || fail "time directory $t has no particles.h5"
done
for s in fluid walls; do
    [ -f "$c/VTK/$s.vtu.series" ] || fail "VTK/$s.vtu.series missing"
done

"$py" - "$c" <<'PY' || fail "VTK output and state file disagree"
import sys, os, json
import h5py, meshio, numpy as np
case = sys.argv[1]
for s in ("fluid", "walls"):
    ser = json.load(open(os.path.join(case, "VTK", s + ".vtu.series")))
    times = [e["time"] for e in ser["files"]]
    assert len(times) == 3, (s, times)
    assert np.allclose(times, [0, 0.025, 0.05], rtol=0, atol=1e-12), (s, times)
    for e in ser["files"]:
        assert os.path.isfile(os.path.join(case, "VTK", e["name"])), (s, e)

ser = json.load(open(os.path.join(case, "VTK", "fluid.vtu.series")))
mesh = meshio.read(os.path.join(case, "VTK", ser["files"][-1]["name"]))
with h5py.File(os.path.join(case, "0.05", "particles.h5"), "r") as f:
    assert abs(f.attrs["time"] - 0.05) < 1e-12, f.attrs["time"]
    P = f["particles"]
    kind, ids, p, x, y = (P[k][:] for k in ("kind", "id", "p", "x", "y"))
fluid = kind == 0
nFluid = int(fluid.sum())
assert nFluid == 240, nFluid                 # 20 x 12 seeded, none lost in 0.05 s
assert len(mesh.points) == nFluid, (len(mesh.points), nFluid)

vid = np.asarray(mesh.point_data["id"]).astype(np.int64).ravel()
vp = np.asarray(mesh.point_data["pressure"], dtype=np.float64).ravel()
assert len(np.unique(vid)) == nFluid, "duplicate ids in the .vtu"
order = {int(i): k for k, i in enumerate(ids)}
k = np.array([order[int(i)] for i in vid])
assert (kind[k] == 0).all(), "the fluid .vtu holds non-fluid particles"
hp = p[k]
assert np.all(np.isfinite(vp)), "non-finite pressure in the .vtu"
scale = np.maximum(np.abs(hp), 1e-300)
rel = np.max(np.abs(vp - hp) / scale)
assert rel <= 1e-12, "pressure: max relative difference %g" % rel
assert np.allclose(mesh.points[:, 0], x[k], rtol=0, atol=0) and np.allclose(mesh.points[:, 1], y[k], rtol=0, atol=0)
assert hp.max() > 1000, "no hydrostatic pressure at 0.05 s? max p %g" % hp.max()
PY

# --- a failed write (full disk; simulated by a file size limit with SIGXFSZ ignored, which makes
# write() fail with EFBIG as a full disk fails with ENOSPC): exit 1 with the file and the reason,
# never a signal, no temporary left, the earlier state intact (before 2026-12-24: the right
# message, then SIGSEGV in HDF5's exit handler, exit 139, in the solver and in seedParticles)
limited() {   # limited <KiB> command...: run with writes beyond KiB failing
    local kib=$1
    shift
    (trap '' XFSZ; ulimit -f "$kib"; exec "$@")
}
cp -r "$c" "$tmp/full"
echo 'endTime 0.075; writeInterval 0.025; startFrom latestTime;' >"$tmp/full/system/controlDict.variant"
sum0=$(md5sum <"$tmp/full/0.05/particles.h5")
expect 1 "FATAL ERROR: .*0.075/particles.h5: writing '.*0.075/particles.h5.tmp[^']*' failed: File too large" \
    limited 40 "$bin/twoPhaseSph" -case "$tmp/full"
[ ! -e "$tmp/full/0.075" ] || fail "a failed state write left its time directory or its temporary"
[ "$(md5sum <"$tmp/full/0.05/particles.h5")" = "$sum0" ] || fail "a failed write changed the earlier state"
expect 1 "FATAL ERROR: .*0/particles.h5: writing .*failed: File too large" limited 40 "$bin/seedParticles" -case "$tmp/full"
expect 1 "FATAL ERROR: .*VTK/fluid_[0-9.]+\.vtu: cannot write VTK file \(OutOfDiskSpaceError: disk full\?\)" \
    limited 2 "$bin/sphToVTK" -case "$tmp/full" -latestTime
[ "$(grep -c . "$tmp/err")" -le 3 ] || { cat "$tmp/err" >&2; fail "a failed VTK write printed VTK's pipeline dump"; }
# a link planted where a temporary might go is never written through (the temporary is a new file)
echo keep >"$tmp/victim"
mkdir -p "$tmp/full/0.075"
ln -s "$tmp/victim" "$tmp/full/0.075/particles.h5.tmp"
expect 0 "End" "$bin/twoPhaseSph" -case "$tmp/full"
[ "$(cat "$tmp/victim")" = keep ] || fail "the state was written through a planted link"
[ -f "$tmp/full/0.075/particles.h5" ] && [ ! -L "$tmp/full/0.075/particles.h5" ] || fail "no state written at 0.075"

# --- a re-run from the start over an earlier run's later times: a warning names them
cp -r "$c" "$tmp/stale"
echo 'endTime 0.025; writeInterval 0.025; startFrom startTime;' >"$tmp/stale/system/controlDict.variant"
expect 0 "WARNING: .*stale: 2 time directories after the start time 0 \\(0.025 0.05\\) from an earlier run" \
    "$bin/twoPhaseSph" -case "$tmp/stale"

# --- SIGTERM (a batch system's limit) and SIGINT (Ctrl-C): the step finishes, the state is written,
# exit 128 + signal, and startFrom latestTime continues from it (before 2026-12-17 nothing was written)
startRun() {   # a run to t = 100 in $s, in the background; waits for its time loop
    rm -rf "$s"; mkdir -p "$s"
    cp -r "$c/system" "$c/constant" "$c/0" "$s/"
    echo 'endTime 100; writeInterval 50; startFrom startTime;' >"$s/system/controlDict.variant"
    OMP_NUM_THREADS=1 "$bin/twoPhaseSph" -case "$s" >"$s/log" 2>&1 &
    pid=$!
    for _ in $(seq 1 100); do grep -q "Starting time loop" "$s/log" && break; sleep 0.1; done
}
for sig in TERM INT; do
    s=$tmp/sig$sig
    startRun
    sleep 0.5
    kill -"$sig" "$pid"
    rc=0; wait "$pid" || rc=$?
    want=$((128 + $(kill -l "$sig")))
    [ "$rc" -eq "$want" ] || { cat "$s/log" >&2; fail "SIG$sig: exit $rc, expected $want"; }
    grep -q "Stopped by SIG$sig at time" "$s/log" || { tail -5 "$s/log" >&2; fail "SIG$sig: the log does not say it stopped"; }
    last=$(find "$s" -mindepth 1 -maxdepth 1 -type d -name '[0-9]*' ! -name 0 -printf '%f\n' | sort -g | tail -n 1)
    [ -n "$last" ] && [ -f "$s/$last/particles.h5" ] || fail "SIG$sig: no state written at the stop"
    grep -q "state written to .*$last" "$s/log" || fail "SIG$sig: the log does not name the written state $last"
    echo "endTime $(awk -v t="$last" 'BEGIN { print t + 0.01 }'); writeInterval 1; startFrom latestTime;" >"$s/system/controlDict.variant"
    expect 0 "Reading .*$last/particles.h5" "$bin/twoPhaseSph" -case "$s"
done

# --- system/controlDict re-read while running (runTimeModifiable, default yes): stopAt writeNow,
# a broken edit (a warning, the run goes on), a shorter endTime, stopAt noWriteNow
s=$tmp/modify
waitRun() {   # waitRun <expected exit status> <what>
    local rc=0
    for _ in $(seq 1 300); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && { kill -9 "$pid"; fail "$2: the run did not stop"; }
    wait "$pid" || rc=$?
    [ "$rc" -eq "$1" ] || { tail -5 "$s/log" >&2; fail "$2: exit $rc, expected $1"; }
}
startRun
sleep 0.3
echo 'stopAt writeNow;' >>"$s/system/controlDict"
waitRun 0 "stopAt writeNow"
grep -q "Re-read system/controlDict at time" "$s/log" || fail "stopAt writeNow: no re-read in the log"
grep -q "Stopped by stopAt writeNow at time .*state written to" "$s/log" || { tail -3 "$s/log" >&2; fail "stopAt writeNow: not stopped with the state written"; }
[ "$(find "$s" -mindepth 1 -maxdepth 1 -type d -name '[0-9]*' | wc -l)" -eq 2 ] || fail "stopAt writeNow: not one state written"
startRun
sleep 0.3
echo 'endTime;' >>"$s/system/controlDict"        # broken: no value
sleep 1.5
kill -0 "$pid" 2>/dev/null || fail "a broken controlDict edit stopped the run"
grep -q "WARNING: .*controlDict.*not re-read: the run goes on" "$s/log" || { tail -3 "$s/log" >&2; fail "no warning for the broken edit"; }
sed -i '$d' "$s/system/controlDict"
echo 'stopAt noWriteNow;' >>"$s/system/controlDict"
waitRun 0 "stopAt noWriteNow"
grep -q "Stopped by stopAt noWriteNow at time .*nothing written" "$s/log" || fail "stopAt noWriteNow: not stopped"
[ "$(find "$s" -mindepth 1 -maxdepth 1 -type d -name '[0-9]*' | wc -l)" -eq 1 ] || fail "stopAt noWriteNow wrote a state"
startRun
sleep 0.3
echo 'endTime 20; writeInterval 10;' >>"$s/system/controlDict"   # far ahead of the run's time then (~0.3 s/s)
waitRun 0 "a shorter endTime"
[ -f "$s/20/particles.h5" ] || { ls "$s" >&2; tail -5 "$s/log" >&2; fail "a shorter endTime: not ended at 20"; }
grep -q "Re-read system/controlDict at time .*endTime 20" "$s/log" || fail "a shorter endTime: no re-read in the log"
[ "$(tail -n 1 "$s/log")" = "End" ] || fail "a shorter endTime: the log does not end with End"

# --- corrupted start states: each a clear error naming the file and the attribute or dataset,
# exit 1, nothing run (before 2026-12-17: a NaN time ran 0 steps and exited 0, 0 particles ran
# and wrote, duplicate ids and a phase name not in constant/phaseProperties passed, dx 0 / h NaN
# passed, a particle 1e6 m away ended in std::bad_alloc naming nothing)
b=$tmp/bad
mkdir -p "$b"
cp -r "$c/system" "$c/constant" "$b/"
echo 'endTime 0.05; writeInterval 0.025; startFrom startTime;' >"$b/system/controlDict.variant"
corrupt() {   # corrupt <python statements on the h5py File f and its group P>
    rm -rf "$b/0" "$b"/0.* "$b/VTK"
    mkdir -p "$b/0"
    cp "$c/0/particles.h5" "$b/0/"
    "$py" - "$b/0/particles.h5" "$1" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    P = f["particles"]
    def setds(name, values):
        del P[name]; P.create_dataset(name, data=values)
    exec(sys.argv[2])
PY
}
state="$b/0/particles.h5"
corrupt 'f.attrs["time"] = np.float64("nan")'
expect 1 "$state: attribute 'time' is nan" "$bin/twoPhaseSph" -case "$b"
[ ! -d "$b/0.025" ] || fail "a state with a NaN time was run"
# the log (stdout) and the error (stderr) in one file keep their order (runApplication's log.*)
"$bin/twoPhaseSph" -case "$b" >"$tmp/both" 2>&1 || true
[ "$(grep -v '^$' "$tmp/both" | tail -n 1 | cut -c1-16)" = "--> FATAL ERROR:" ] || { cat "$tmp/both" >&2; fail "the fatal error is not the last line of stdout+stderr"; }
grep -q "^Create time\|twoPhaseSph" "$tmp/both" || fail "no banner before the error"
corrupt 'f.attrs["h"] = np.float64("nan")'
expect 1 "$state: attribute 'h' is nan" "$bin/twoPhaseSph" -case "$b"
corrupt 'f.attrs["dx"] = np.float64(0)'
expect 0 "WARNING.*does not record its particle spacing \\(dx 0\\)" "$bin/twoPhaseSph" -case "$b"
corrupt 'f.attrs["dt"] = np.float64(-1)'
expect 1 "$state: attribute 'dt' is -1" "$bin/twoPhaseSph" -case "$b"
corrupt 'ids = P["id"][:]; ids[1] = ids[0]; setds("id", ids)'
expect 1 "$state: dataset /particles/id: id 0 appears more than once" "$bin/twoPhaseSph" -case "$b"
corrupt 'x = P["x"][:]; x[3] = np.inf; setds("x", x)'
expect 1 "$state: datasets /particles/x, y: particle 3 .* not a finite position" "$bin/twoPhaseSph" -case "$b"
corrupt 'rho = P["rho"][:]; rho[5] = 0; setds("rho", rho)'
expect 1 "$state: datasets /particles/m, rho: particle 5 .*rho 0" "$bin/twoPhaseSph" -case "$b"
corrupt 'f.attrs.modify("phaseNames", np.array([b"oil"], dtype=h5py.string_dtype()))'
expect 1 "$state: attribute 'phaseNames' \\(oil\\) is not constant/phaseProperties' phases \\(water\\)" "$bin/twoPhaseSph" -case "$b"
corrupt 'ph = P["phase"][:]; ph[0] = 3; setds("phase", ph)'
expect 1 "$state: dataset /particles/phase: particle 0 .*has phase 3" "$bin/twoPhaseSph" -case "$b"
corrupt 'x = P["x"][:]; y = P["y"][:]; k = int(np.argmax(P["kind"][:] == 0)); x[k] = 1e6; setds("x", x)'
expect 1 "$state: the particles span .* particle id [0-9]+ is at \\(1e\\+06, " "$bin/twoPhaseSph" -case "$b"
corrupt 'n = 0
for k in list(P.keys()):
    d = P[k][:0]; del P[k]; P.create_dataset(k, data=d)
f.attrs.modify("nParticles", np.int64(0))'
expect 1 "$state: attribute 'nParticles' is 0" "$bin/twoPhaseSph" -case "$b"

echo "twoPhaseSph CLI test passed"
