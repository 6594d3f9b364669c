#!/usr/bin/env bash
# CLI test of probeParticles: -help, bad command lines (exit 2), cases it
# cannot process (exit 1 with a message), and a small hydrostatic case whose
# state files are written with h5py in the StateFile layout (solver/io/
# StateFile.H): a 0.5 m x 0.3 m water lattice, dx = 0.01, h = 1.3 dx, on
# three wall layers, p = rho g (H - y) in fluid and walls, saved at t = 0
# and t = 0.1 (the second with 0.02 m more water).
# Checked values and tolerances:
#   -probe "(0.25 0.1)": rho g (H - 0.1) within 0.01 rho g dx = 0.98 Pa
#     (interior Shepard interpolation of a linear field on a full lattice;
#     lattice-aliasing residue measured below 0.004 rho g dx, ProbeTest.C)
#   -gauge 0.25: H within dx/4 (the documented accuracy of waveGauges)
#   probes in system/functions: files in postProcessing/<name>/0/
# Run by ctest as: bash probeParticles.sh <binDir> <sourceDir>; exit 0 = pass.
set -euo pipefail

binDir="$(cd "${1:?usage: probeParticles.sh <binDir> <sourceDir>}" && pwd -P)"
app="$binDir/probeParticles"
python=/usr/bin/python3

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

if [ ! -x "$app" ]; then
    echo "FAIL: $app not built" >&2
    exit 1
fi

#------------------------------------------------------------------------------
# Command line
run "$app" -help
check "-help exits 0" test "$status" -eq 0
check "-help prints the usage on stdout" contains "$out" "probeParticles [-case DIR]"
check "-help documents -probe" contains "$out" "-probe"
run "$app" -bogus
check "unknown option exits 2" test "$status" -eq 2
check "unknown option is named" contains "$err" "bogus"
run "$app" -probe
check "-probe without a value exits 2" test "$status" -eq 2
run "$app" -probe "(1 2" -case "$tmp"
check "malformed -probe point exits 2" test "$status" -eq 2
run "$app" -probe "(1 x)" -case "$tmp"
check "non-numeric -probe point exits 2" test "$status" -eq 2
run "$app" -gauge abc -case "$tmp"
check "non-numeric -gauge exits 2" test "$status" -eq 2
run "$app" -probe "(0 0)" -func p -case "$tmp"
check "-probe with -func exits 2" test "$status" -eq 2

#------------------------------------------------------------------------------
# The case
c="$tmp/case"
mkdir -p "$c/system" "$c/constant"
header() {
    printf 'FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object %s;\n}\n' "$1"
}
{ header sphSchemes; printf 'particleSpacing 0.01;\nhByDx 1.3;\nkernel cubicSpline;\n'; } > "$c/system/sphSchemes"
{ header phaseProperties; printf 'phases (water);\nwater\n{\n    rho0 1000;\n    c0 20;\n}\n'; } \
    > "$c/constant/phaseProperties"
{ header g; printf 'dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81);\n'; } > "$c/constant/g"

run "$app" -case "$c" -probe "(0.25 0.1)"
check "case without time directories exits 1" test "$status" -eq 1
check "case without time directories: message" contains "$err" "no time directory"

mkdir -p "$c/0.05"   # a time directory without a state: skipped with a warning
"$python" - "$c" <<'PY'
import sys, numpy as np, h5py
case = sys.argv[1]
dx, rho0, g = 0.01, 1000.0, 9.81
def state(time, step, H):
    nx, ny = 50, int(round(H / dx))
    fx, fy = np.meshgrid((np.arange(nx) + 0.5) * dx, (np.arange(ny) + 0.5) * dx)
    fx, fy = fx.ravel(), fy.ravel()
    wx, wy, layer = [], [], []
    for L in range(3):
        for i in range(-3, nx + 3):
            wx.append((i + 0.5) * dx); wy.append(-(L + 0.5) * dx); layer.append(L)
    wx, wy, layer = np.array(wx), np.array(wy), np.array(layer)
    nf, nw = fx.size, wx.size
    n = nf + nw
    x = np.concatenate([fx, wx]); y = np.concatenate([fy, wy])
    f = {k: np.zeros(n) for k in "x y u v rho p ax ay drho m nx ny wx wy".split()}
    f["x"], f["y"] = x, y
    f["rho"][:] = rho0
    f["m"][:] = rho0 * dx * dx
    f["p"] = rho0 * g * (H - y)
    f["ny"][nf:] = 1.0
    f["wx"][nf:] = wx
    kind = np.concatenate([np.zeros(nf), np.ones(nw)]).astype(np.uint8)
    lay = np.concatenate([-np.ones(nf), layer]).astype(np.int32)
    grp = np.concatenate([-np.ones(nf), np.zeros(nw)]).astype(np.int32)
    import os
    d = os.path.join(case, time)
    os.makedirs(d, exist_ok=True)
    with h5py.File(os.path.join(d, "particles.h5"), "w") as h:
        h.attrs["format"] = "twoPhaseSph particles 1"
        h.attrs["nParticles"] = np.int64(n)
        h.attrs["time"] = float(time)
        h.attrs["step"] = np.int64(step)
        h.attrs["dt"] = 1e-4
        h.attrs["dx"] = dx
        h.attrs["h"] = 1.3 * dx
        h.attrs.create("phaseNames", ["water"], dtype=h5py.string_dtype())
        h.attrs.create("groupNames", ["bottom"], dtype=h5py.string_dtype())
        p = h.create_group("particles")
        for k, a in f.items():
            p.create_dataset(k, data=a.astype(np.float64))
        p.create_dataset("phase", data=np.zeros(n, dtype=np.int32))
        p.create_dataset("layer", data=lay)
        p.create_dataset("group", data=grp)
        p.create_dataset("kind", data=kind)
        p.create_dataset("id", data=np.arange(n, dtype=np.int64))
state("0", 0, 0.3)
state("0.1", 1000, 0.32)
PY

run "$app" -case "$c" -probe "(0.25 0.1)"
check "-probe runs (exit 0)" test "$status" -eq 0
check "a time without particles.h5 is skipped with a warning" contains "$err" "0.05: no particles.h5, skipped"
check "the log ends with End" test "$(tail -n 1 <<< "$err")" = "End"
rows="$(grep -v '^#' <<< "$out" | grep -v '^$' || true)"
check "-probe: one row per saved time" test "$(wc -l <<< "$rows")" -eq 2
check "-probe: stdout holds only data (header lines start with #)" \
    bash -c "! grep -vE '^(#.*|[0-9.e+-]+ +([0-9.e+-]+|nan))?\$' <<< '$out'"
read -r t0 p0 <<< "$(sed -n 1p <<< "$rows")"
read -r t1 p1 <<< "$(sed -n 2p <<< "$rows")"
check "-probe: first time 0" near "$t0" 0 0
check "-probe: hydrostatic p at t=0 is 1962 Pa within 0.98 Pa (got $p0)" near "$p0" 1962 0.981
check "-probe: second time 0.1" near "$t1" 0.1 1e-12
check "-probe: hydrostatic p at t=0.1 is 2158.2 Pa within 0.98 Pa (got $p1)" near "$p1" 2158.2 0.981
check "-probe writes no postProcessing" test ! -e "$c/postProcessing"
run "$app" -case "$c" -probe "(100 0.1)"
check "a probe far outside every particle: exit 0 (it reads nan)" test "$status" -eq 0
check "... with a warning naming it" contains "$err" "probe/probeLocations: probe 0 (100 0.1) lies outside every particle"

run "$app" -case "$c" -latestTime -probe "(0.253 0)"
read -r _ pw <<< "$(grep -v '^#' <<< "$out" | head -n 1)"
check "-probe on the wall surface: rho g H = 3139.2 Pa within 0.25 rho g dx (got $pw)" near "$pw" 3139.2 24.5
check "-probe on the wall surface is reported as a wall probe" contains "$err" "is a wall probe"

run "$app" -case "$c" -gauge 0.25 -time 0.1
read -r _ hg <<< "$(grep -v '^#' <<< "$out" | head -n 1)"
check "-gauge exits 0" test "$status" -eq 0
check "-gauge: surface 0.32 within dx/4 (got $hg)" near "$hg" 0.32 0.0025
check "-time selects one time" test "$(grep -vc '^#' <<< "$(grep -v '^$' <<< "$out")")" -eq 1

run "$app" -case "$c"
check "no system/functions and no -probe: exit 1" test "$status" -eq 1
check "no system/functions: message" contains "$err" "system/functions: no such file"

#------------------------------------------------------------------------------
# system/functions
{ header functions; cat <<'EOF2'
wallPressure
{
    type            probes;
    fields          (p U);
    probeLocations  ((0.25 0.1) (0.253 0) (2 2));
    wallProbes      on;
}
gauges
{
    type            waveGauges;
    gaugeLocations  ((0.1 0 0.6) (0.4 0 0.6));
}
energy { type energy; }
front  { type extremes; executeControl timeStep; executeInterval 1; }
EOF2
} > "$c/system/functions"

run "$app" -case "$c"
check "system/functions runs (exit 0)" test "$status" -eq 0
check "without -stdout the log goes to stdout (it ends with End)" test "$(tail -n 1 <<< "$out")" = "End"
check "... and no sample block" lacks "$out" "# wallPressure p"
check "... and nothing on stderr" test -z "$err"
for f in wallPressure/0/p wallPressure/0/U gauges/0/height energy/0/energy.dat front/0/extremes.dat; do
    check "writes postProcessing/$f" test -s "$c/postProcessing/$f"
done
pFile="$c/postProcessing/wallPressure/0/p"
check "probe file header names the probes" grep -qx '# Probe 0 (0.25 0.1)' "$pFile"
check "probe file has the Time column line" grep -qE '^# Time +0 +1 +2$' "$pFile"
check "probe far from fluid is nan" bash -c "grep -v '^#' '$pFile' | awk '{ if (\$4 != \"nan\") exit 1 }'"
check "probe file: two rows" test "$(grep -vc '^#' "$pFile")" -eq 2
read -r _ ha hb <<< "$(grep -v '^#' "$c/postProcessing/gauges/0/height" | head -n 1)"
check "gauges at t=0: 0.3 within dx/4 ($ha $hb)" bash -c "$(declare -f near); near $ha 0.3 0.0025 && near $hb 0.3 0.0025"
read -r _ xMin xMax yMin yMax <<< "$(grep -v '^#' "$c/postProcessing/front/0/extremes.dat" | head -n 1)"
check "extremes exact: $xMin $xMax $yMin $yMax" test "$xMin $xMax $yMin $yMax" = "0.005 0.495 0.005 0.295"
check "its files' first line marks them as probeParticles'" test "$(head -n 1 "$pFile")" = "# written by probeParticles"
run "$app" -case "$c"
check "a second run replaces probeParticles' own files (exit 0)" test "$status" -eq 0
# a file of the same function object and start time that the solver wrote (its layout: no mark)
# is the user's run-time record: kept, with an error naming it (before, it was overwritten)
printf '# Probe 0 (0.25 0.1)\n# Time 0 1 2\n0 1 2 3\n' > "$pFile"
cp "$pFile" "$tmp/solverP"
run "$app" -case "$c"
check "a postProcessing file probeParticles did not write: exit 1" test "$status" -eq 1
check "... the error names the file" contains "$err" "$pFile: exists and was not written by probeParticles"
check "... and offers -stdout and -overwrite" bash -c "grep -q -- -stdout <<< \"\$1\" && grep -q -- -overwrite <<< \"\$1\"" _ "$err"
check "... the file is unchanged" cmp -s "$pFile" "$tmp/solverP"
run "$app" -case "$c" -overwrite
check "-overwrite replaces it (exit 0)" test "$status" -eq 0
check "-overwrite: the file is probeParticles' now" test "$(head -n 1 "$pFile")" = "# written by probeParticles"

rm -rf "$c/postProcessing"
run "$app" -case "$c" -func wallPressure -stdout -time 0
check "-func -stdout exits 0" test "$status" -eq 0
check "-func -stdout writes no files" test ! -e "$c/postProcessing"
check "-stdout: block of p" contains "$out" "# wallPressure p"
check "-stdout: block of U" contains "$out" "# wallPressure U"
check "-stdout: only the selected function" bash -c "! grep -q gauges <<< '$out'"
pRow="$(awk '/^# wallPressure p/ { b = 1; next } b && !/^#/ { print; exit }' <<< "$out")"
read -r _ ps _ <<< "$pRow"
check "-stdout p matches -probe ($ps)" near "$ps" "$p0" 1e-6

# a function object's name is a directory under postProcessing/: a name that would leave the
# case (.., an absolute path, a slash) is refused before anything is written (before 2026-12-17
# "../../../x" wrote /x/<time>/, "/tmp/x" wrote /tmp/x/)
for bad in '"../../escaped"' '"/tmp/sphAbsoluteEscape'"$$"'"' '"sub/dir"' '".hidden"'; do
    printf '%s { type energy; }\n' "$bad" >"$tmp/badName"
    run "$app" -case "$c" -dict "$tmp/badName"
    check "function object name $bad: exit 1" test "$status" -eq 1
    check "... names the file, line and rule" contains "$err" "badName:1: "
    check "... says why" contains "$err" "names its directory postProcessing/<name>"
done
check "nothing was written outside the case" bash -c "[ ! -e '$tmp/escaped' ] && [ ! -e /tmp/sphAbsoluteEscape$$ ]"

run "$app" -case "$c" -func nothing
check "unknown -func exits 1" test "$status" -eq 1
check "unknown -func lists the functions" contains "$err" "wallPressure gauges energy front"

cp "$c/system/functions" "$tmp/functions.good"
sed -i 's/probeLocations /probeLocation /' "$c/system/functions"
run "$app" -case "$c"
check "unknown key exits 1" test "$status" -eq 1
check "unknown key: file, line and key in the message" contains "$err" "system/functions:12: wallPressure/probeLocation"
cp "$tmp/functions.good" "$c/system/functions"
sed -i 's/type            waveGauges;/type            waveGauge;/' "$c/system/functions"
run "$app" -case "$c"
check "unknown type exits 1" test "$status" -eq 1
check "unknown type lists the valid types" contains "$err" "probes"

# -dict: another file (relative to the case)
{ header moreProbes; printf 'front { type extremes; }\n'; } > "$c/system/moreProbes"
run "$app" -case "$c" -dict system/moreProbes -stdout -latestTime
check "-dict exits 0" test "$status" -eq 0
check "-dict: its function runs" contains "$out" "# front extremes.dat"
run "$app" -case "$c" -dict system/noSuchFile
check "-dict with a missing file exits 1" test "$status" -eq 1

# a broken state file
cp "$tmp/functions.good" "$c/system/functions"
echo "not hdf5" > "$c/0.1/particles.h5"
run "$app" -case "$c" -latestTime -probe "(0.25 0.1)"
check "broken state file exits 1" test "$status" -eq 1
check "broken state file is named" contains "$err" "0.1/particles.h5"

echo
if [ "$nFail" -ne 0 ]; then
    echo "probeParticles: $nFail check(s) FAILED" >&2
    exit 1
fi
echo "probeParticles: all checks passed"
