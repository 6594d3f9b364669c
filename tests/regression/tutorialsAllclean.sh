#!/bin/bash
# Regression: Allclean of every tutorial that no other regression script runs through
# runTutorial (found by listing tutorials/*/*/Allrun against the runTutorial lines of
# tests/regression/*.sh, so a new tutorial is covered without editing this file): each runs
# its ./Allrun -test in a copy of the tree with this build's binaries, then checkAllclean
# (tests/lib/regressionFunctions).
#
# Asserted, for each: the Allrun -test succeeds, and after its Allclean the case holds exactly
# the files it held before the run: its inputs (tracked files, geometry links), plus a user's
# own plot and mesh added before the run (myOwnPlot.png, constant/geometry/myOwnMesh.msh, the
# kinds of file the Allrun writes: before 2026-12-17 cleanCase removed every *.png and
# constant/geometry/*.msh), with nothing generated left behind (RunFunctions records what an
# Allrun writes in .generated; CleanFunctions removes exactly that). The tutorials run by the
# other scripts get the same check at their end.
# Measured (2026-12-17, one thread): zhou1999, hydrostatic/tank, columnCollapse, 28 s in all.
set -euo pipefail
. "$2/tests/lib/regressionFunctions"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

covered=$(sed -n 's/^runTutorial \([^ ]*\) .*/\1/p' "$SRC"/tests/regression/*.sh | sort -u)
n=0
for allrun in "$SRC"/tutorials/*/*/Allrun; do
    t=${allrun#"$SRC/tutorials/"}; t=${t%/Allrun}
    if grep -qxF "$t" <<< "$covered"; then continue; fi
    echo "== $t (./Allrun -test)"
    mkdir -p "$work/$t"
    runTutorial "$t" "$work/$t" -test
    checkAllclean
    n=$((n + 1))
done
echo "covered by the other regression scripts: $(tr '\n' ' ' <<< "$covered")"
[ "$n" -gt 0 ] || { echo "FAIL: no tutorial left to run (the list is wrong)"; exit 1; }
echo "PASS ($n tutorials)"
