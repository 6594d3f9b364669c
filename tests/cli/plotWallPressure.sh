#!/usr/bin/env bash
# CLI test of tests/benchmark/plotWallPressure (the dam break's wall pressure against Zhou et
# al., one panel per run): usage errors exit 2 (no arguments, an unknown option, a case
# without the tutorial's files, named); on one real run (tutorials/damBreak/zhou1999 at
# dx 0.08 to t* = 8, one thread, a copy of the tree) it exits 0 and writes the PNG.
# Run by ctest as: bash plotWallPressure.sh <binDir> <sourceDir>; exit 0 = pass.
set -euo pipefail

binDir="$(cd "${1:?usage: plotWallPressure.sh <binDir> <sourceDir>}" && pwd -P)"
srcDir="$(cd "${2:?usage: plotWallPressure.sh <binDir> <sourceDir>}" && pwd -P)"
plot="$srcDir/tests/benchmark/plotWallPressure"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

run "$plot"
check "no arguments: exit 2" test "$status" -eq 2
run "$plot" -output "$tmp/x.png" -bogus
check "unknown option: exit 2" test "$status" -eq 2
run "$plot" -output "$tmp/x.png" "a=$tmp/nowhere"
check "a case without its files: exit 2 naming it" bash -c "[ $status -eq 2 ] && grep -q 'nowhere' '$tmp/stderr'"

# one real run, in a copy of the tree
tree="$tmp/tree"
mkdir -p "$tree/tutorials/damBreak" "$tree/tests"
cp -r "$srcDir/etc" "$tree/"
cp -rL "$srcDir/tutorials/resources" "$tree/tutorials/"
cp -rL "$srcDir/tutorials/damBreak/zhou1999" "$tree/tutorials/damBreak/"
cp -r "$srcDir/tests/data" "$tree/tests/"
case="$tree/tutorials/damBreak/zhou1999"
"$case/Allclean" > /dev/null
if SPH_BIN="$binDir" SPH_PYTHON=/usr/bin/python3 OMP_NUM_THREADS=1 "$case/Allrun" -dx 0.08 > "$tmp/log.Allrun" 2>&1; then
    pass "zhou1999 -dx 0.08 ran"
else
    failed "zhou1999 -dx 0.08: $(tail -5 "$tmp/log.Allrun")"
fi
run "$plot" -output "$tmp/walls.png" "coarse=$case"
check "a real run: exit 0, the PNG written" bash -c "[ $status -eq 0 ] && [ -s '$tmp/walls.png' ]"

if [ "$nFail" -ne 0 ]; then
    echo "$nFail check(s) failed" >&2
    exit 1
fi
echo "All checks passed"
