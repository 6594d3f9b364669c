#!/bin/bash
# CLI test of sphToVTK: -help, bad option, a case without time directories,
# conversion of state files written by h5py in the documented layout
# (StateFile.H) and read back with meshio, -latestTime, a broken state file.
# Usage: bash sphToVTK.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1/sphToVTK
py=/usr/bin/python3          # Debian python with h5py and meshio (not pyenv's)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect <status> <command...>: run, keep stdout/stderr in $tmp/out, $tmp/err
expect() {
    local want=$1; shift
    local rc=0
    "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
    [ "$rc" -eq "$want" ] || { cat "$tmp/err" >&2; fail "'$*' exited $rc, expected $want"; }
}

# -help: usage on stdout, exit 0
expect 0 "$bin" -help
grep -q "sphToVTK" "$tmp/out" || fail "-help does not name the application"
grep -q -- "-latestTime" "$tmp/out" || fail "-help does not list -latestTime"

# unknown option: exit 2
expect 2 "$bin" -noSuchOption

# a case without time directories: exit 1 with a clear message
mkdir -p "$tmp/empty/system"
expect 1 "$bin" -case "$tmp/empty"
grep -q "FATAL ERROR" "$tmp/err" || fail "no FATAL ERROR for a case without times"
grep -q "no time directories" "$tmp/err" || { cat "$tmp/err" >&2; fail "message does not say what is missing"; }

# a case with two saved times, written by h5py in the documented layout
case=$tmp/case
mkdir -p "$case/0" "$case/0.5" "$case/1"      # 1/ has no particles.h5: skipped with a warning
cat > "$tmp/writeState.py" <<'EOF'
import sys, h5py, numpy as np
def write(file, time, step, nFluid, nWall, pOffset):
    n = nFluid + nWall
    with h5py.File(file, "w") as f:
        a = f.attrs
        a["format"] = "twoPhaseSph particles 1"
        a["nParticles"] = np.int64(n)
        a["time"] = float(time); a["step"] = np.int64(step)
        a["dt"] = 1e-4; a["dx"] = 0.01; a["h"] = 0.013
        a["phaseNames"] = ["water", "air"]
        a["groupNames"] = ["tank"]
        P = f.create_group("particles")
        i = np.arange(n)
        real = dict(x=0.01 * i, y=0.02 * i, u=0.1 * i, v=-0.1 * i, rho=1000.0 + i,
                    p=pOffset + 10.0 * i, m=np.full(n, 0.1))
        for k in "x y u v rho p ax ay drho m nx ny wx wy".split():
            P[k] = real.get(k, np.zeros(n)).astype(np.float64)
        kind = np.where(i < nFluid, 0, 1).astype(np.uint8)
        P["kind"] = kind
        P["phase"] = np.where(i % 2 == 0, 0, 1).astype(np.int32)
        P["layer"] = np.where(kind == 0, -1, 0).astype(np.int32)
        P["group"] = np.where(kind == 0, -1, 0).astype(np.int32)
        P["id"] = (i + 100).astype(np.int64)
write(sys.argv[1] + "/0/particles.h5", 0.0, 0, 7, 3, 0.0)
write(sys.argv[1] + "/0.5/particles.h5", 0.5, 5000, 7, 3, 1000.0)
EOF
"$py" "$tmp/writeState.py" "$case"

expect 0 "$bin" -case "$case"
[ ! -s "$tmp/err" ] || fail "sphToVTK wrote to stderr on a good run (its log goes to stdout)"
grep -q "^End" "$tmp/out" || fail "log does not end with End"
grep -q "WARNING" "$tmp/out" || fail "no warning for the time directory without particles.h5"
for f in fluid.vtu.series walls.vtu.series fluid_0.vtu fluid_5000.vtu walls_0.vtu walls_5000.vtu; do
    [ -f "$case/VTK/$f" ] || fail "VTK/$f missing"
done

"$py" - "$case/VTK" <<'EOF' || fail "VTK output does not read back as expected"
import sys, json, meshio, numpy as np
d = sys.argv[1]
s = json.load(open(d + "/fluid.vtu.series"))
assert s["file-series-version"] == "1.0", s
assert [(e["name"], e["time"]) for e in s["files"]] == [("fluid_0.vtu", 0), ("fluid_5000.vtu", 0.5)], s
m = meshio.read(d + "/fluid_5000.vtu")
assert m.points.shape == (7, 3), m.points.shape
i = np.arange(7)
assert np.array_equal(m.points[:, 0], 0.01 * i) and np.all(m.points[:, 2] == 0)
assert np.array_equal(m.point_data["pressure"], 1000.0 + 10.0 * i), m.point_data["pressure"]
assert np.array_equal(m.point_data["velocity"][:, 1], -0.1 * i)
assert list(m.point_data["id"]) == list(range(100, 107))
assert "normal" not in m.point_data
w = meshio.read(d + "/walls_0.vtu")
assert w.points.shape == (3, 3), w.points.shape
assert np.array_equal(w.point_data["pressure"], 10.0 * np.arange(7, 10))
assert "normal" in w.point_data and list(w.point_data["kind"]) == [1, 1, 1]
print("VTK output ok")
EOF

# -latestTime rebuilds only the newest time and keeps the other entries
rmdir "$case/1"
rm "$case/VTK/fluid_5000.vtu"
expect 0 "$bin" -case "$case" -latestTime
[ -f "$case/VTK/fluid_5000.vtu" ] || fail "-latestTime did not write fluid_5000.vtu"
"$py" -c "
import json, sys
s = json.load(open('$case/VTK/fluid.vtu.series'))
assert [e['name'] for e in s['files']] == ['fluid_0.vtu', 'fluid_5000.vtu'], s
" || fail "series after -latestTime"

# a broken state file: exit 1 naming the file and the dataset
"$py" -c "
import h5py
with h5py.File('$case/0.5/particles.h5', 'a') as f: del f['particles/rho']
"
expect 1 "$bin" -case "$case" -time 0.5
grep -q "0.5/particles.h5" "$tmp/err" || { cat "$tmp/err" >&2; fail "error does not name the file"; }
grep -q "/particles/rho" "$tmp/err" || { cat "$tmp/err" >&2; fail "error does not name the dataset"; }

echo "sphToVTK CLI test passed"
