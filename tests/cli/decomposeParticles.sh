#!/bin/bash
# CLI test of decomposeParticles and reconstructParticles (solver/parallel/): -help, bad command
# lines (exit 2), a case without decomposeParDict or times, a bad dictionary (file, line, key),
# a state of 600 fluid and 124 wall particles written by h5py in the StateFile layout at two
# times, split with rcb into 3 (each processor's particles in its box, the fluid balanced to a
# lattice column: 200 each), an existing decomposition refused without -force, the way back
# the same datasets and attributes as the serial files (values and types; a second round trip gives
# the same bytes), -newTimes, a processor missing
# a time, a gap in the processor numbering.
# Usage: bash decomposeParticles.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1
py=/usr/bin/python3          # Debian python with h5py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"
dec=$bin/decomposeParticles
rec=$bin/reconstructParticles

expect 0 "" "$dec" -help
grep -q "decomposePar" "$tmp/out" || fail "decomposeParticles -help does not say what it mirrors"
expect 0 "" "$rec" -help
grep -q "reconstructPar" "$tmp/out" || fail "reconstructParticles -help does not say what it mirrors"
expect 2 "bogus" "$dec" -bogus
expect 2 "bogus" "$rec" -bogus

c=$tmp/case
mkdir -p "$c/system" "$c/0" "$c/0.5"
expect 1 "decomposeParDict: cannot open" "$dec" -case "$c"
expect 1 "no processor directories" "$rec" -case "$c"
cat > "$c/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 3;
method             rcb;
DICT
expect 1 "no time directory matches -time '7'" "$dec" -case "$c" -time 7

# a 30 x 20 water lattice (dx 0.01) on a floor of 2 x 62 wall particles, ids in order
cat > "$tmp/state.py" <<'PY'
import sys, h5py, numpy as np
path, t, shift = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
dx = 0.01
fx, fy = np.meshgrid((np.arange(30) + 0.5) * dx + shift, (np.arange(20) + 0.5) * dx)
wx, wy = np.meshgrid((np.arange(62) - 15.5) * dx * 0.5 + 0.15, -(np.arange(2) + 0.5) * dx)
x = np.concatenate([fx.ravel(), wx.ravel()]); y = np.concatenate([fy.ravel(), wy.ravel()])
n, nf = x.size, fx.size
kind = np.r_[np.zeros(nf), np.ones(n - nf)].astype(np.uint8)
with h5py.File(path, "w") as f:
    f.attrs["format"] = "twoPhaseSph particles 1"
    f.attrs["nParticles"] = np.int64(n); f.attrs["time"] = t; f.attrs["step"] = np.int64(t * 1000)
    f.attrs["dt"] = 1e-4 if t > 0 else 0.0; f.attrs["dx"] = dx; f.attrs["h"] = 1.3 * dx
    f.attrs["phaseNames"] = ["water"]; f.attrs["groupNames"] = ["floor"]
    f.attrs["wallWork"] = 0.5 * t; f.attrs["guardCorrections"] = np.int64(3)
    g = f.create_group("particles")
    for k in "x y u v rho p ax ay drho k m nx ny wx wy".split():
        v = {"x": x, "y": y, "rho": np.full(n, 1000.0), "m": np.full(n, 0.1), "k": np.ones(n),
             "p": 9810 * (0.2 - y), "ny": (kind == 1) * 1.0, "wx": x * (kind == 1),
             "u": np.sin(x * 7) * 0.01}.get(k, np.zeros(n))
        g[k] = v
    g["phase"] = np.zeros(n, np.int32); g["layer"] = np.where(kind == 1, np.round(-y / dx - 0.5), -1).astype(np.int32)
    g["group"] = np.where(kind == 1, 0, -1).astype(np.int32); g["kind"] = kind; g["id"] = np.arange(n, dtype=np.int64)
PY
$py "$tmp/state.py" "$c/0/particles.h5" 0 0
$py "$tmp/state.py" "$c/0.5/particles.h5" 0.5 0.013
cp "$c/0/particles.h5" "$tmp/serial0.h5"; cp "$c/0.5/particles.h5" "$tmp/serial05.h5"

expect 0 "imbalance \(max/mean\) 1$" "$dec" -case "$c"
grep -q "Decomposed 2 time directories" "$tmp/out" || fail "both times decomposed"
for n in 0 1 2; do for t in 0 0.5; do
    [ -f "$c/processor$n/$t/particles.h5" ] || fail "no processor$n/$t/particles.h5"
done; done
grep -q "processor1: 200 fluid" "$tmp/out" || { cat "$tmp/out"; fail "rcb: 200 fluid particles each"; }
# each processor's particles lie in its own box, and the boxes are written in every file
$py - "$c" <<'PY' || fail "a processor file holds a particle outside its box"
import sys, h5py, numpy as np
for n in range(3):
    f = h5py.File(f"{sys.argv[1]}/processor{n}/0.5/particles.h5")
    assert f.attrs["processor"] == n and f.attrs["nProcessors"] == 3
    b = f.attrs["subdomains"][4 * n:4 * n + 4]
    x, y = f["particles/x"][:], f["particles/y"][:]
    assert np.all((x >= b[0]) & (x < b[2]) & (y >= b[1]) & (y < b[3])), n
    assert (f.attrs["guardCorrections"] == 3) == (n == 0)
PY

expect 1 "already decomposed into 3 processor directories.*-force" "$dec" -case "$c"
expect 0 "Removed 3 processor directories" "$dec" -case "$c" -force -latestTime
[ ! -d "$c/processor0/0" ] || fail "-force kept the old decomposition's time 0"
expect 0 "" "$dec" -case "$c" -force

rm -rf "$c/0" "$c/0.5"
expect 0 "Reconstructed 2 time directories" "$rec" -case "$c"
# the same datasets (values, types) and attributes as the serial files h5py wrote
cat > "$tmp/same.py" <<'PY'
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
assert set(a["particles"]) == set(b["particles"]), "datasets"
for k in a["particles"]:
    u, v = a["particles"][k][:], b["particles"][k][:]
    assert u.dtype == v.dtype and np.array_equal(u, v), k
for k in set(a.attrs) | set(b.attrs):
    assert np.array_equal(np.asarray(a.attrs.get(k, 0)), np.asarray(b.attrs.get(k, 0))), k
PY
$py "$tmp/same.py" "$c/0/particles.h5" "$tmp/serial0.h5" || fail "time 0 put back differs from the serial file"
$py "$tmp/same.py" "$c/0.5/particles.h5" "$tmp/serial05.h5" || fail "time 0.5 put back differs from the serial file"
# decomposed again and put back: the same bytes as the first reconstruction
cp "$c/0.5/particles.h5" "$tmp/rec05.h5"
expect 0 "" "$dec" -case "$c" -force -latestTime
expect 0 "" "$rec" -case "$c" -latestTime
cmp "$c/0.5/particles.h5" "$tmp/rec05.h5" || fail "a second round trip changed the file's bytes"
expect 0 "" "$dec" -case "$c" -force
expect 0 "Reconstructed 0 time directories" "$rec" -case "$c" -newTimes

rm "$c/processor2/0.5/particles.h5"
expect 1 "processor2/0.5/particles.h5: missing" "$rec" -case "$c" -latestTime
mv "$c/processor1" "$c/processor7"
expect 1 "processor2 but no processor1 \\(processor directories are numbered from 0" "$rec" -case "$c"

# a bad dictionary: the file, the line and the key
cat > "$c/system/decomposeParDict" <<'DICT'
numberOfSubdomains 4;
method             hierarchical;
hierarchicalCoeffs
{
    n              (3 1);
}
DICT
rm -rf "$c"/processor*
expect 1 "decomposeParDict:5: .*n: \(3 1\) makes 3 subdomains, numberOfSubdomains is 4" "$dec" -case "$c"
[ ! -d "$c/processor0" ] || fail "a bad dictionary left processor directories"
echo "decomposeParticles / reconstructParticles CLI test passed"
