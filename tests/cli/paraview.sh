#!/bin/bash
# CLI test of the shipped ParaView script etc/paraview/sphView.py (issue 15 item 9), where
# ParaView's pvbatch is installed (etc/bootstrap installs ParaView on a fresh machine; where
# libvtk9-dev's python3-vtk9 is installed it cannot be, and this test is skipped: exit 77,
# ctest's SKIP_RETURN_CODE). A tiny hydrostatic tank (dx = 0.05, 0.05 s) with an interface
# function object (the free surface line) is run, then
#   pvbatch sphView.py -case C -latestTime -png view.png -saveState view.pvsm
# on an Xvfb display (Debian's pvbatch needs an X server: --force-offscreen-rendering aborts). Checked: exit 0;
# the interface series is in VTK/ next to the particles'; the screenshot shows the fluid
# coloured by pressure (both ends of the colour map), the grey walls and the black line; the
# state has the fluid, walls and interface sources and the Point Gaussian radius dx/2 = 0.025;
# a case without VTK output exits 1 naming the missing file, a bad option exits 2.
set -euo pipefail
bin=$1
src=$2
py=/usr/bin/python3
if ! command -v pvbatch >/dev/null 2>&1 || ! command -v Xvfb >/dev/null 2>&1; then
    echo "SKIPPED: pvbatch or Xvfb not found (ParaView's python3-paraview and xvfb are not installed;"
    echo "         they cannot be beside libvtk9-dev on Debian 12, see etc/bootstrap)"
    exit 77
fi
tmp=$(mktemp -d)
# one X server for all the runs, on a display number it picks itself (-displayfd): starting
# one per run with xvfb-run -a raced with the previous one's shutdown ("bad X server
# connection", SIGABRT) in about one run in five
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$tmp/display" >"$tmp/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null; wait "$xvfb" 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 1 100); do [ -s "$tmp/display" ] && break; sleep 0.1; done
[ -s "$tmp/display" ] || { cat "$tmp/xvfb.log" >&2; echo "FAIL: Xvfb did not start" >&2; exit 1; }
export DISPLAY=":$(head -n 1 "$tmp/display")"
# pvbatch on Xvfb fails now and then before it renders ("bad X server connection", SIGABRT:
# 2 of 16 runs on one live server, 1 in 4 on a fresh one, measured 2026-12-24 with the test
# suite running beside it; also with xvfb-run -a): a run that failed that way is repeated
pvbatchRetry() {
    local try rc
    for try in 1 2 3 4 5; do
        rc=0
        timeout 300 pvbatch "$@" >"$tmp/pv.out" 2>"$tmp/pv.err" || rc=$?
        grep -q "bad X server connection" "$tmp/pv.out" "$tmp/pv.err" || break
        echo "pvbatch: X connection failed (try $try), again" >&2
        sleep 1
    done
    cat "$tmp/pv.out"
    cat "$tmp/pv.err" >&2
    return "$rc"
}
# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

c=$tmp/tank
mkdir -p "$c"
cp -rL "$src/tutorials/hydrostatic/tank/system" "$src/tutorials/hydrostatic/tank/constant" "$c/"
rm -f "$c"/system/*.variant
echo 'particleSpacing 0.05;' >"$c/system/sphSchemes.variant"
echo 'endTime 0.05; writeInterval 0.025;' >"$c/system/controlDict.variant"
cat >>"$c/system/functions" <<'DICT'
surface { type interface; executeControl adjustableRunTime; executeInterval 0.025; }
DICT
expect 0 "End" "$bin/seedParticles" -case "$c"
expect 0 "End" "$bin/makeBoundaryParticles" -case "$c"
expect 0 "End" "$bin/twoPhaseSph" -case "$c"
[ -f "$c/VTK/surface.vtp.series" ] && [ -f "$c/VTK/fluid.vtu.series" ] \
    || { ls -R "$c/VTK" >&2; fail "the interface series is not in VTK/ beside fluid.vtu.series"; }

view="$src/etc/paraview/sphView.py"
expect 0 "shown t = 0.05 s; Point Gaussian radius 0.025" \
    pvbatchRetry "$view" -case "$c" -latestTime -png view.png -saveState view.pvsm
[ -s "$c/view.png" ] && [ -s "$c/view.pvsm" ] || fail "no screenshot or state written"
"$py" - "$c/view.png" "$c/view.pvsm" <<'PY' || fail "the screenshot or the state is not what sphView.py should show"
import sys, re
import matplotlib.image as mpimg
import numpy as np
img = mpimg.imread(sys.argv[1])[..., :3]
r, g, b = img[..., 0], img[..., 1], img[..., 2]
red = ((r > 0.6) & (g < 0.3) & (b < 0.3)).sum()       # high pressure (cool-to-warm's red end)
blue = ((b > 0.6) & (r < 0.45) & (g < 0.55)).sum()     # low pressure (its blue end)
grey = ((abs(r - 0.55) < 0.03) & (abs(g - 0.55) < 0.03) & (abs(b - 0.55) < 0.03)).sum()   # walls
black = ((r < 0.08) & (g < 0.08) & (b < 0.08)).sum()   # the interface line
print(f"pixels: red {red}, blue {blue}, grey {grey}, black {black} of {r.size}")
assert red > 500 and blue > 500 and grey > 5000 and black > 200, "a layer is missing from the picture"
state = open(sys.argv[2]).read()
for name in ("fluid", "walls", "surface"):
    assert re.search(r'<Item id="\d+" name="%s"' % name, state), "state has no source " + name
radii = re.findall(r'name="GaussianRadius"[^>]*>\s*<Element index="0" value="([^"]+)"', state)
# the fluid's and the walls' representations (the lines' has ParaView's own, unused)
assert sum(abs(float(v) - 0.025) < 1e-12 for v in radii) >= 2, radii
PY

mkdir -p "$tmp/novtk"
expect 1 "novtk/VTK/fluid.vtu.series: no such file" pvbatchRetry "$view" -case "$tmp/novtk"
expect 2 "unrecognized arguments" pvbatchRetry "$view" -noSuchOption
echo "sphView.py (ParaView) CLI test passed"
