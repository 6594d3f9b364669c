#!/bin/bash
# CLI test of seedParticles: -help, bad command lines, missing and broken
# dictionaries, and a small real case (1 m x 1 m tank, 0.6 m of water,
# dx = 0.02) checked with h5py: particle counts, the hydrostatic pressure
# of the bottom row, walls kept when the fluid is re-seeded.
# Usage: bash seedParticles.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1
src=$2
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

# --- -help and bad command lines
"$bin/seedParticles" -help >"$tmp/help" || fail "-help exited $?"
grep -q "seedParticles" "$tmp/help" || fail "-help does not name the application"
grep -q "system/seedDict" "$tmp/help" || fail "-help does not describe system/seedDict"
grep -q -- "-dx" "$tmp/help" || fail "-help does not list -dx"
expect 2 "noSuchOption" "$bin/seedParticles" -noSuchOption
expect 2 "dx" "$bin/seedParticles" -dx

# --- a case
c=$tmp/tank
mkdir -p "$c/system" "$c/constant/geometry"
cp "$src/tutorials/hydrostatic/tank/constant/geometry/hydrostaticTank.geo" "$c/constant/geometry/tank.geo"
cat >"$c/system/sphSchemes" <<'DICT'
particleSpacing 0.02;
hByDx 1.3;
DICT
cat >"$c/constant/phaseProperties" <<'DICT'
phases (water);
backgroundPressure 0;
water { rho0 1000; gamma 7; c0 30; }
DICT
echo 'value (0 -9.81);' >"$c/constant/g"

expect 1 "system/seedDict" "$bin/seedParticles" -case "$c"          # missing seedDict

# a geometry link that dangles (a case copied with cp -r from where links resolved) is named as such
printf 'geometry "constant/geometry/link.geo";\nregions { water { surface water; phase water; } }\n' >"$c/system/seedDict"
ln -s ../../../nowhere/tank.geo "$c/constant/geometry/link.geo"
expect 1 "seedDict:1: .*link.geo is a symbolic link to ../../../nowhere/tank.geo, which does not exist.*cp -rL" \
    "$bin/seedParticles" -case "$c"
rm "$c/constant/geometry/link.geo"

# a geometry script that would run a program or write a file when read (gmsh's SystemCall,
# Save, Printf > file), also in an Included file: refused naming the file and line, and the
# command never runs (before 2026-12-17 SystemCall ran while seedParticles read the case);
# comments and strings do not count; -allowGeoCommands lets a trusted file do it
mark=$tmp/geoCommandRan
printf 'geometry "constant/geometry/evil.geo";\nregions { water { surface water; phase water; } }\n' >"$c/system/seedDict"
cp "$c/constant/geometry/tank.geo" "$c/constant/geometry/evil.geo"
printf '// SystemCall "x"; in a comment\nPrintf("SystemCall in a string, 1 > 0");\nInclude "more.geo";\n' >>"$c/constant/geometry/evil.geo"
evilLines=$(wc -l <"$c/constant/geometry/evil.geo")
printf '\n\nSystemCall "touch %s";\n' "$mark" >"$c/constant/geometry/more.geo"
expect 1 "more.geo:3: SystemCall: a geometry script must not run programs or write files.*-allowGeoCommands" \
    "$bin/seedParticles" -case "$c"
[ ! -e "$mark" ] || fail "the SystemCall ran"
printf 'Printf("x") >> "%s";\n' "$mark" >"$c/constant/geometry/more.geo"
expect 1 "more.geo:1: Printf redirected to a file" "$bin/seedParticles" -case "$c"
printf 'Save "%s";\n' "$mark" >"$c/constant/geometry/more.geo"
expect 1 "more.geo:1: Save:" "$bin/seedParticles" -case "$c"
[ ! -e "$mark" ] || fail "a refused command ran"
printf 'SystemCall "touch %s";\n' "$mark" >"$c/constant/geometry/more.geo"
expect 0 "End" "$bin/seedParticles" -case "$c" -allowGeoCommands
[ -e "$mark" ] || fail "-allowGeoCommands did not let the trusted file run its SystemCall"
[ "$evilLines" -gt 3 ] || fail "evil.geo was not written"

cat >"$c/system/seedDict" <<'DICT'
geometry "constant/geometry/tank.geo";
regions
{
    water { surface water phase water; }
}
DICT
expect 1 "seedDict:4" "$bin/seedParticles" -case "$c"              # malformed (value with two words)

cat >"$c/system/seedDict" <<'DICT'
geometry "constant/geometry/tank.geo";
regions
{
    water { surface water; phase water;
}
DICT
expect 1 "seedDict:[0-9]+" "$bin/seedParticles" -case "$c"         # unbalanced brace

cat >"$c/system/seedDict" <<'DICT'
geometry "constant/geometry/tank.geo";
regions
{
    water { surface watr; phase water; }
}
DICT
expect 1 "seedDict:4.*'watr'.*air.*water.*walls" "$bin/seedParticles" -case "$c"   # unknown surface lists names

cat >"$c/system/seedDict" <<'DICT'
geometry "constant/geometry/tank.geo";
regions
{
    water { surface water; phase water; }
    again { surface water; phase water; }
}
DICT
expect 1 "'water'.*'again'.*overlap|'again'.*'water'.*overlap" "$bin/seedParticles" -case "$c"

cat >"$c/system/seedDict" <<'DICT'
geometry "constant/geometry/noSuchFile.geo";
regions { water { surface water; phase water; } }
DICT
expect 1 "seedDict:1.*noSuchFile.geo" "$bin/seedParticles" -case "$c"

cat >"$c/system/seedDict" <<'DICT'
geometry    "constant/geometry/tank.geo";
regions
{
    water { surface water; phase water; }
}
hydrostatic on;
DICT
expect 2 "dx" "$bin/seedParticles" -case "$c" -dx -1
expect 0 "End" "$bin/seedParticles" -case "$c"
grep -q "1500" "$tmp/out" || fail "summary does not report 1500 particles"
[ ! -s "$tmp/err" ] || fail "seedParticles wrote to stderr on a good run (its log goes to stdout)"

# fluid only: 50 x 30 particles, hydrostatic bottom row p = rho0 g (0.6 - dx/2)
"$py" - "$c/0/particles.h5" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r"); P = f["particles"]
kind, y, p, rho, m = (P[k][:] for k in ("kind", "y", "p", "rho", "m"))
assert len(kind) == 1500 and (kind == 0).all(), len(kind)
assert (P["id"][:] == np.arange(1500)).all()
assert abs(f.attrs["dx"] - 0.02) < 1e-15 and abs(f.attrs["h"] - 0.026) < 1e-15
assert [str(s) for s in f.attrs["phaseNames"]] == ["water"], f.attrs["phaseNames"]
bottom = np.abs(y - 0.01) < 1e-9
assert bottom.sum() == 50, bottom.sum()
pb = 1000 * 9.81 * 0.59
assert np.allclose(p[bottom], pb, rtol=1e-12), p[bottom][:3]
B = 1000 * 30**2 / 7
assert np.allclose(rho[bottom], 1000 * (1 + pb / B)**(1 / 7), rtol=1e-12)
assert np.allclose(m, rho * 0.02**2, rtol=1e-14)
top = np.abs(y - 0.59) < 1e-9
assert np.allclose(p[top], 1000 * 9.81 * 0.01, rtol=1e-12)
PY

# walls, then re-seed: walls kept, fluid first, ids renumbered
cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tank.geo";
patches { tank { curves (walls); type wall; fluidSide inside; } }
DICT
expect 0 "End" "$bin/makeBoundaryParticles" -case "$c"
expect 0 "Keeping 636 wall" "$bin/seedParticles" -case "$c" -dx 0.02
"$py" - "$c/0/particles.h5" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r"); P = f["particles"]
kind = P["kind"][:]
assert (kind[:1500] == 0).all() and (kind[1500:] == 1).all() and len(kind) == 2136, np.bincount(kind)
assert (P["id"][:] == np.arange(2136)).all()
assert [str(s) for s in f.attrs["groupNames"]] == ["tank"]
PY

# -dx overrides particleSpacing: 20 x 12 particles
expect 0 "End" "$bin/seedParticles" -case "$c" -dx 0.05
"$py" -c "
import h5py; f = h5py.File('$c/0/particles.h5', 'r')
k = f['particles/kind'][:]; assert (k == 0).sum() == 240, (k == 0).sum(); assert f.attrs['dx'] == 0.05
"
# a bow-tie water outline (its loop crosses itself): an error naming the surface and the crossing
# (before 2026-12-24 its two lobes were seeded without a word)
cat >"$c/constant/geometry/bowtie.geo" <<'GEO'
Point(1) = {0, 0, 0}; Point(2) = {1, 1, 0}; Point(3) = {1, 0, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Surface("water") = {1};
GEO
printf 'geometry "constant/geometry/bowtie.geo";
regions { water { surface water; phase water; } }
' >"$c/system/seedDict"
expect 1 "seedDict:2: .*physical surface 'water' of .*bowtie.geo crosses itself at \(0.5 0.5\)" \
    "$bin/seedParticles" -case "$c"

echo "seedParticles CLI test passed"
