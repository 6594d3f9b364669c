#!/bin/bash
# CLI test of makeBoundaryParticles: -help, bad command lines, missing and
# broken dictionaries, and a small real case (1 m x 1 m tank, dx = 0.02,
# 3 layers) checked with h5py: counts per layer (the fluid lattice continued
# through the walls, full corner blocks), unit normals into the tank, foot
# points on the walls, fluid kept, -removeOverlap.
# Usage: bash makeBoundaryParticles.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1
src=$2
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

"$bin/makeBoundaryParticles" -help >"$tmp/help" || fail "-help exited $?"
grep -q "makeBoundaryParticles" "$tmp/help" || fail "-help does not name the application"
grep -q "system/boundaryDict" "$tmp/help" || fail "-help does not describe system/boundaryDict"
grep -q -- "-removeOverlap" "$tmp/help" || fail "-help does not list -removeOverlap"
expect 2 "noSuchOption" "$bin/makeBoundaryParticles" -noSuchOption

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

expect 1 "system/boundaryDict" "$bin/makeBoundaryParticles" -case "$c"     # missing dictionary

cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tank.geo";
patches
{
    tank { curves (walls; type wall; fluidSide inside; }
}
DICT
expect 1 "boundaryDict:[0-9]+" "$bin/makeBoundaryParticles" -case "$c"    # malformed list

cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tank.geo";
patches
{
    tank { curves (wals); type wall; fluidSide inside; }
}
DICT
expect 1 "boundaryDict:4.*'wals'.*walls" "$bin/makeBoundaryParticles" -case "$c"   # unknown curve

cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tank.geo";
patches
{
    tank { curves (walls); type wall; fluidSide inward; }
}
DICT
expect 1 "boundaryDict:4.*fluidSide.*inside.*outside.*left.*right" "$bin/makeBoundaryParticles" -case "$c"

cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tank.geo";
patches
{
    tank { curves (walls); type wall; fluidSide inside; layers 0; }
}
DICT
expect 1 "boundaryDict:4.*layers" "$bin/makeBoundaryParticles" -case "$c"

# the real thing, before the fluid exists (order does not matter)
cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tank.geo";
patches
{
    tank { curves (walls); type wall; fluidSide inside; }   // layers: ceil(2 * 1.3) = 3
}
DICT
# a spacing larger than half the tank: the wall cannot be resolved (before 2026-12-17 it passed)
expect 1 "boundaryDict:[0-9]+: .*curves: the patch spans 1 x 1 m, less than 2 dx \\(dx 0.6 m\\)" \
    "$bin/makeBoundaryParticles" -case "$c" -dx 0.6
expect 0 "End" "$bin/makeBoundaryParticles" -case "$c"
grep -qE "tank +wall +inside +water +3 +636 +204 212 220" "$tmp/out" || { cat "$tmp/out"; fail "summary per layer"; }
[ ! -s "$tmp/err" ] || fail "makeBoundaryParticles wrote to stderr on a good run (its log goes to stdout)"

cat >"$c/system/seedDict" <<'DICT'
geometry "constant/geometry/tank.geo";
regions { water { surface water; phase water; } }
DICT
expect 0 "End" "$bin/seedParticles" -case "$c"
expect 0 "Keeping 1500 fluid" "$bin/makeBoundaryParticles" -case "$c"
if grep -q "closer than dx/2" "$tmp/out" "$tmp/err"; then fail "spurious overlap warning"; fi

"$py" - "$c/0/particles.h5" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r"); P = f["particles"]
kind = P["kind"][:]
assert len(kind) == 2136 and (kind[:1500] == 0).all() and (kind[1500:] == 1).all(), np.bincount(kind)
assert (P["id"][:] == np.arange(2136)).all()
assert [str(s) for s in f.attrs["groupNames"]] == ["tank"]
w = kind == 1
x, y, nx, ny, wx, wy = (P[k][:][w] for k in ("x", "y", "nx", "ny", "wx", "wy"))
layer, group = P["layer"][:][w], P["group"][:][w]
assert (group == 0).all()
assert list(np.bincount(layer)) == [204, 212, 220], np.bincount(layer)
assert (P["layer"][:][~w] == -1).all() and (P["group"][:][~w] == -1).all()
# lattice continued: every wall particle on the fluid lattice (i + 1/2) dx
for v in (x, y):
    i = v / 0.02 - 0.5
    assert np.allclose(i, np.round(i), atol=1e-9)
# outside the tank, normals unit and pointing in, feet on the tank outline
assert (~((x > 0) & (x < 1) & (y > 0) & (y < 1))).all()
assert np.allclose(np.hypot(nx, ny), 1.0, atol=1e-12)
assert ((0.5 - x) * nx + (0.5 - y) * ny > 0).all()
onWall = (np.isclose(wx, 0) | np.isclose(wx, 1) | np.isclose(wy, 0) | np.isclose(wy, 1))
assert onWall.all() and (wx >= -1e-12).all() and (wx <= 1 + 1e-12).all()
assert np.allclose(x + np.hypot(wx - x, wy - y) * nx, wx) and np.allclose(y + np.hypot(wx - x, wy - y) * ny, wy)
# wall particles start at rest with rho0 and m = rho0 dx^2
assert np.allclose(P["rho"][:][w], 1000) and np.allclose(P["m"][:][w], 1000 * 0.02**2)
PY

# -removeOverlap: water that reaches one column into the left wall
cat >"$c/constant/geometry/wide.geo" <<'GEO'
Point(1) = {-0.02, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0.6, 0}; Point(4) = {-0.02, 0.6, 0};
Point(5) = {0, 0, 0}; Point(6) = {0, 1, 0}; Point(7) = {1, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Line(5) = {5, 2}; Line(6) = {2, 7}; Line(7) = {7, 6}; Line(8) = {6, 5};
Physical Surface("water") = {1};
Physical Curve("walls") = {5, 6, 7, 8};
GEO
sed -i 's/tank.geo/wide.geo/' "$c/system/seedDict" "$c/system/boundaryDict"
expect 0 "End" "$bin/seedParticles" -case "$c"
expect 0 "30 fluid particles are closer than dx/2" "$bin/makeBoundaryParticles" -case "$c"
grep -q "30 fluid particles lie inside a wall's solid" "$tmp/out" "$tmp/err" || fail "fluid outside the closed tank not reported"
grep -q "1530 fluid" "$tmp/out" || fail "overlapping fluid was not kept without -removeOverlap"
expect 0 "Removed 30 fluid" "$bin/makeBoundaryParticles" -case "$c" -removeOverlap
"$py" -c "
import h5py; f = h5py.File('$c/0/particles.h5', 'r'); k = f['particles/kind'][:]
assert (k == 0).sum() == 1500 and (k == 1).sum() == 636, ((k == 0).sum(), (k == 1).sum())
"

# a case that starts at a later time (system/controlDict startTime, OpenFOAM's setFields
# habit): both utilities write <startTime>/particles.h5 at that time, and keep each other's
# particles there; only startTime is read (no endTime needed)
printf 'startTime 0.25;\n' >"$c/system/controlDict"
expect 0 "0.25/particles.h5" "$bin/seedParticles" -case "$c"
expect 0 "Keeping 1530 fluid" "$bin/makeBoundaryParticles" -case "$c" -removeOverlap
[ -f "$c/0.25/particles.h5" ] || fail "no 0.25/particles.h5 for startTime 0.25"
"$py" -c "
import h5py; f = h5py.File('$c/0.25/particles.h5', 'r'); k = f['particles/kind'][:]
assert abs(f.attrs['time'] - 0.25) < 1e-15, f.attrs['time']
assert (k == 0).sum() == 1500 and (k == 1).sum() == 636, ((k == 0).sum(), (k == 1).sum())
"
printf 'startTime -1;\n' >"$c/system/controlDict"
expect 1 "controlDict.*startTime" "$bin/seedParticles" -case "$c"
rm -rf "$c/system/controlDict" "$c/0.25"

# fluidSide inside needs a closed curve
cat >"$c/constant/geometry/open.geo" <<'GEO'
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Physical Curve("floor") = {1};
GEO
cat >"$c/system/boundaryDict" <<'DICT'
geometry "constant/geometry/open.geo";
patches
{
    floor { curves floor; type wall; fluidSide inside; }
}
DICT
expect 1 "boundaryDict:4.*fluidSide.*open.*left or right" "$bin/makeBoundaryParticles" -case "$c"
sed -i 's/fluidSide inside/fluidSide left/' "$c/system/boundaryDict"
expect 0 "floor +wall +left +water +3 +150" "$bin/makeBoundaryParticles" -case "$c"
# a closed box standing on the floor (tests/data/geometry/tankWithBox.geo): the buried faces
# (its bottom on the floor, the floor under it) are settled, and water drawn over the box
# (surface waterOver) is a warning naming the count and the way out, removed with -removeOverlap
newCase() {   # newCase DIR: a case with the tank case's sphSchemes, phaseProperties and g
    mkdir -p "$1/system" "$1/constant/geometry"
    cp "$c/system/sphSchemes" "$1/system/"
    cp "$c/constant/phaseProperties" "$c/constant/g" "$1/constant/"
}
b=$tmp/box
newCase "$b"
cp "$src/tests/data/geometry/tankWithBox.geo" "$b/constant/geometry/"
cat >"$b/system/boundaryDict" <<'DICT'
geometry "constant/geometry/tankWithBox.geo";
patches
{
    tank { curves (walls); type wall; fluidSide inside; }
    box  { curves (box); type wall; fluidSide outside; }
}
DICT
cat >"$b/system/seedDict" <<'DICT'
geometry "constant/geometry/tankWithBox.geo";
regions { water { surface water; phase water; } }
DICT
expect 0 "End" "$bin/seedParticles" -case "$b"
expect 0 "Buried candidates .*: 28 given the nearest exposed wall point as foot, 26 dropped" \
    "$bin/makeBoundaryParticles" -case "$b"
grep -qE "box +wall +outside +water +3 +72 " "$tmp/out" || { cat "$tmp/out" >&2; fail "the box patch does not have 72 particles"; }
"$py" - "$b/0/particles.h5" <<'PY' || fail "a wall particle of the box on the floor faces into a solid"
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
P = {k: f["particles/" + k][:] for k in ("x", "y", "kind", "nx", "ny", "wx", "wy")}
w = P["kind"] != 0
# every wall particle's face looks into the water: foot + dx/4 normal is neither in the box nor below the floor
qx, qy = P["wx"] + 0.005 * P["nx"], P["wy"] + 0.005 * P["ny"]
inBox = (qx > 0.4) & (qx < 0.6) & (qy < 0.2)
outside = (qx < 0) | (qx > 1) | (qy < 0) | (qy > 1)
assert not np.any(w & (inBox | outside)), np.flatnonzero(w & (inBox | outside))[:5]
PY
sed -i 's/surface water;/surface waterOver;/' "$b/system/seedDict"
expect 0 "" "$bin/seedParticles" -case "$b"
expect 0 "WARNING: .*0/particles.h5: 100 fluid particles lie inside a wall's solid .*-removeOverlap" \
    "$bin/makeBoundaryParticles" -case "$b"
expect 0 "Removed [0-9]+ fluid particles closer than dx/2 to a wall particle or inside a wall's solid" \
    "$bin/makeBoundaryParticles" -case "$b" -removeOverlap

# two closed tanks side by side, each with its own water: the solid is outside every tank, so
# neither tank's walls are buried by the other and no water lies "inside a wall's solid"
t2=$tmp/twoTanks
newCase "$t2"
cat >"$t2/constant/geometry/two.geo" <<'GEO'
For k In {0:1}
  x0 = 2 * k;
  p = newp; Point(p) = {x0, 0, 0}; Point(p + 1) = {x0 + 1, 0, 0}; Point(p + 2) = {x0 + 1, 1, 0}; Point(p + 3) = {x0, 1, 0};
  l = newl; Line(l) = {p, p + 1}; Line(l + 1) = {p + 1, p + 2}; Line(l + 2) = {p + 2, p + 3}; Line(l + 3) = {p + 3, p};
  tank[k] = l;
  q = newp; Point(q) = {x0 + 1, 0.6, 0}; Point(q + 1) = {x0, 0.6, 0};
  m = newl; Line(m) = {p, p + 1}; Line(m + 1) = {p + 1, q}; Line(m + 2) = {q, q + 1}; Line(m + 3) = {q + 1, p};
  cl = newll; Curve Loop(cl) = {m, m + 1, m + 2, m + 3}; s = news; Plane Surface(s) = {cl}; water[k] = s;
EndFor
Physical Surface("water") = {water[0], water[1]};
Physical Curve("left") = {tank[0], tank[0] + 1, tank[0] + 2, tank[0] + 3};
Physical Curve("right") = {tank[1], tank[1] + 1, tank[1] + 2, tank[1] + 3};
GEO
cat >"$t2/system/boundaryDict" <<'DICT'
geometry "constant/geometry/two.geo";
patches
{
    left  { curves (left); type wall; fluidSide inside; }
    right { curves (right); type wall; fluidSide inside; }
}
DICT
printf 'geometry "constant/geometry/two.geo";
regions { water { surface water; phase water; } }
' >"$t2/system/seedDict"
expect 0 "End" "$bin/seedParticles" -case "$t2"
expect 0 "Keeping 3000 fluid" "$bin/makeBoundaryParticles" -case "$t2"
grep -q "Buried\|inside a wall's solid" "$tmp/out" "$tmp/err" && { cat "$tmp/out" >&2; fail "two tanks bury each other's walls"; }
grep -qE "left +wall +inside +water +3 +636 " "$tmp/out" && grep -qE "right +wall +inside +water +3 +636 " "$tmp/out" \
    || { cat "$tmp/out" >&2; fail "the two tanks do not have a whole tank's walls each"; }

echo "makeBoundaryParticles CLI test passed"
