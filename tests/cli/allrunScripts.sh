#!/usr/bin/env bash
# CLI test of the shell side: etc/RunFunctions, etc/CleanFunctions, etc/bootstrap
# (check mode only: no apt), the top-level Allrun's argument handling and .ci/run.
# Run by ctest as: bash allrunScripts.sh <binDir> <sourceDir>; exit 0 = pass.
# shellcheck disable=SC2016  # snippets in single quotes are expanded by the inner bash
set -euo pipefail

binDir="$(cd "${1:?usage: allrunScripts.sh <binDir> <sourceDir>}" 2>/dev/null && pwd -P || echo "$1")"
srcDir="$(cd "${2:?usage: allrunScripts.sh <binDir> <sourceDir>}" && pwd -P)"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"

# A fake case and fake applications (in a bin dir that has no sphDictionary)
fakeBin="$tmp/fakeBin"
mkdir -p "$fakeBin"
cat > "$fakeBin/okApp" <<'EOF'
#!/usr/bin/env bash
echo "okApp stdout $*"
echo "okApp stderr" >&2
EOF
cat > "$fakeBin/failApp" <<'EOF'
#!/usr/bin/env bash
for i in $(seq 1 30); do echo "failApp line $i"; done
exit 3
EOF
chmod +x "$fakeBin/okApp" "$fakeBin/failApp"

makeCase() {
    local c="$1"
    mkdir -p "$c/system" "$c/constant/geometry"
    cat > "$c/system/controlDict" <<'EOF'
FoamFile
{
    format      ascii;
    class       dictionary;
    object      controlDict;
}
// applicationOld  notThis;
application     twoPhaseSph;   // the solver

endTime         1;
EOF
    echo 'Point(1) = {0, 0, 0};' > "$c/constant/geometry/tank.geo"
    echo '(0 -9.81)' > "$c/constant/g"
}

caseDir="$tmp/case"
makeCase "$caseDir"

# Run a snippet in a fresh bash with RunFunctions sourced, in the case.
# SPH_BIN=fakeBin: no sphDictionary there, so getApplication uses its fallback.
inCase() {
    (cd "$caseDir" && SPH_BIN="$fakeBin" bash -c ". '$srcDir/etc/RunFunctions'; $1" 2>&1)
}

#------------------------------------------------------------------------------
# RunFunctions: environment
out=$(inCase 'echo "$SPH_PROJECT_DIR|$SPH_BIN|$SPH_PYTHON"; command -v okApp')
check "SPH_PROJECT_DIR is the source dir, SPH_BIN overridable, SPH_PYTHON default" \
    test "$(head -n 1 <<< "$out")" = "$srcDir|$fakeBin|/usr/bin/python3"
check "SPH_BIN is prepended to PATH" test "$(tail -n 1 <<< "$out")" = "$fakeBin/okApp"
out=$(cd "$caseDir" && env -u SPH_BIN bash -c ". '$srcDir/etc/RunFunctions'; echo \"\$SPH_BIN\"")
check "SPH_BIN defaults to <project>/build/bin" test "$out" = "$srcDir/build/bin"
out=$(cd /tmp && bash -c "set -euo pipefail; . '$srcDir/etc/RunFunctions'; echo sourced-ok; false || echo not-e")
check "RunFunctions can be sourced under set -euo pipefail from any dir" contains "$out" "sourced-ok"
out=$(bash -c ". '$srcDir/etc/RunFunctions'; false; echo still-running")
check "sourcing RunFunctions does not set -e" contains "$out" "still-running"

# runApplication: log, skip, -append, -overwrite, -s
out=$(inCase 'runApplication okApp a b; echo rc=$?')
check "runApplication returns 0 on success" contains "$out" "rc=0"
check "runApplication writes log.okApp with stdout and stderr" \
    grep -q "okApp stdout a b" "$caseDir/log.okApp"
check "log.okApp contains stderr too" grep -q "okApp stderr" "$caseDir/log.okApp"

out=$(inCase 'runApplication okApp second; echo rc=$?')
check "second runApplication is skipped with the message" \
    contains "$out" "okApp already run on $caseDir: remove log file 'log.okApp' to re-run"
check "skipped runApplication returns 0" contains "$out" "rc=0"
check "skipped run leaves the log unchanged" bash -c "! grep -q second '$caseDir/log.okApp'"

inCase 'runApplication -append okApp appended' > /dev/null
check "-append appends to the log" \
    bash -c "grep -q 'okApp stdout a b' '$caseDir/log.okApp' && grep -q appended '$caseDir/log.okApp'"
inCase 'runApplication -o okApp overwritten' > /dev/null
check "-overwrite replaces the log" \
    bash -c "grep -q overwritten '$caseDir/log.okApp' && ! grep -q appended '$caseDir/log.okApp'"
inCase 'runApplication -s fine okApp suffixed' > /dev/null
check "-s suffix writes log.okApp.fine" grep -q suffixed "$caseDir/log.okApp.fine"
rm -f "$caseDir/log.okApp"
inCase "runApplication '$fakeBin/okApp' byPath" > /dev/null
check "path application writes log.okApp" grep -q byPath "$caseDir/log.okApp"

# runApplication: failure stops the calling script with exit 1 and the log tail
status=0
out=$(inCase 'runApplication failApp; echo SHOULD_NOT_BE_REACHED') || status=$?
check "failing application makes the script exit 1" test "$status" -eq 1
check "failure does not continue the script" lacks "$out" SHOULD_NOT_BE_REACHED
check "failure shows the last line of the log" contains "$out" "failApp line 30"
check "failure shows 20 lines of the log (line 11)" contains "$out" "failApp line 11"
check "failure shows only the last 20 lines (not line 10)" lacksLine "$out" "    failApp line 10"
check "failure message names the application and the status" contains "$out" "failApp failed"
check "the failing run left log.failApp" test -f "$caseDir/log.failApp"
status=0
out=$(inCase 'set -e; runApplication failApp; echo SHOULD_NOT_BE_REACHED') || status=$?
check "a failed run is re-run, not skipped" contains "$out" "failApp failed last time on $caseDir: re-running"
check "failure exits 1 also under set -e" test "$status" -eq 1
check "failure under set -e shows the log tail" contains "$out" "failApp line 30"
check "the failure mark is not repeated in the log" test "$(grep -c 'FAILED' "$caseDir/log.failApp")" -eq 1
status=0
out=$(inCase 'runApplication noSuchApp; echo SHOULD_NOT_BE_REACHED') || status=$?
check "missing application: exit 1" test "$status" -eq 1
check "missing application: message" contains "$out" "'noSuchApp' not found"

# runPython
cat > "$caseDir/plotThing.py" <<'EOF'
import sys
import numpy
print("python ok", sys.executable, numpy.__name__, *sys.argv[1:])
open("plotThing.png", "w").write("a plot")
EOF
touch "$caseDir/pressure.png"     # the user's own plot, there before any run
cat > "$caseDir/badScript.py" <<'EOF'
raise SystemExit("bad script failed on purpose")
EOF
if [ -x /usr/bin/python3 ]; then
    out=$(inCase 'runPython plotThing.py x1; echo rc=$?')
    check "runPython returns 0" contains "$out" "rc=0"
    check "runPython writes log.plotThing using /usr/bin/python3 with numpy" \
        grep -q "python ok /usr/bin/python3 numpy x1" "$caseDir/log.plotThing"
    check "runPython records the plot its script wrote in .generated" grep -qx "plotThing.png" "$caseDir/.generated"
    check "runPython does not record a file it did not write" bash -c "! grep -q pressure.png '$caseDir/.generated'"
    out=$(inCase 'runPython plotThing.py x2')
    check "second runPython is skipped" contains "$out" "plotThing already run on"
    status=0
    out=$(inCase 'runPython badScript.py; echo SHOULD_NOT_BE_REACHED') || status=$?
    check "failing Python script exits 1" test "$status" -eq 1
    check "failing Python script shows the log tail" contains "$out" "bad script failed on purpose"
    check "failing Python script stops the script" lacks "$out" SHOULD_NOT_BE_REACHED
else
    failed "/usr/bin/python3 missing: run etc/bootstrap"
fi
out=$(cd "$caseDir" && SPH_BIN="$fakeBin" SPH_PYTHON="$fakeBin/okApp" \
      bash -c ". '$srcDir/etc/RunFunctions'; runPython -s alt plotThing.py y" 2>&1)
check "SPH_PYTHON is overridable" grep -q "okApp stdout plotThing.py y" "$caseDir/log.plotThing.alt"

# isTest / isPaper
out=$(inCase 'isTest a -test b && echo T1; isTest a b || echo F1; isTest && echo BAD; isTest -testing || echo F2;
              isPaper -paper && echo P1; isPaper -test || echo F3')
for w in T1 F1 F2 P1 F3; do
    check "isTest/isPaper case $w" contains "$out" "$w"
done
check "isTest with no arguments is false" lacks "$out" BAD

# getApplication: sed fallback (no sphDictionary in SPH_BIN)
out=$(inCase 'getApplication')
check "getApplication (fallback) prints twoPhaseSph" test "$out" = "twoPhaseSph"
status=0
out=$(cd "$tmp" && SPH_BIN="$fakeBin" bash -c ". '$srcDir/etc/RunFunctions'; getApplication" 2>&1) || status=$?
check "getApplication without system/controlDict fails" test "$status" -ne 0

# With the real sphDictionary, when it has been built
if [ -x "$binDir/sphDictionary" ]; then
    out=$(cd "$caseDir" && SPH_BIN="$binDir" bash -c ". '$srcDir/etc/RunFunctions'; getApplication" 2>/dev/null)
    check "getApplication (sphDictionary) prints twoPhaseSph" test "$out" = "twoPhaseSph"
    cp "$caseDir/system/controlDict" "$tmp/controlDict.copy"
    (cd "$tmp" && SPH_BIN="$binDir" bash -c ". '$srcDir/etc/RunFunctions'; setDictEntry controlDict.copy endTime 2.5") \
        > /dev/null 2>&1 || true
    check "setDictEntry sets a value (sphDictionary)" grep -Eq '^endTime[[:space:]]+2\.5;' "$tmp/controlDict.copy"
    check "setDictEntry keeps comments" grep -q "// the solver" "$tmp/controlDict.copy"
else
    echo "NOTE: $binDir/sphDictionary not built; sphDictionary paths of getApplication/setDictEntry not tested"
fi
status=0
out=$(inCase 'setDictEntry system/controlDict endTime 3; echo SHOULD_NOT_BE_REACHED') || status=$?
check "setDictEntry without sphDictionary exits 1" test "$status" -eq 1
check "setDictEntry without sphDictionary says so" contains "$out" "sphDictionary not found"

#------------------------------------------------------------------------------
# CleanFunctions
printf 'FoamFile { object g; }\nvalue (0 -9.81);\n#includeIfPresent "g.variant"\n' > "$caseDir/constant/g"
out=$(inCase 'setVariant g "value (0 -1);"; recordGenerated constant/geometry/runTank.geo ../outside.txt /etc/hostname; echo rc=$?')
check "setVariant writes constant/g.variant" grep -q "value (0 -1);" "$caseDir/constant/g.variant"
check "setVariant records it in .generated" grep -qx "constant/g.variant" "$caseDir/.generated"
touch "$caseDir/constant/geometry/runTank.geo" "$tmp/outside.txt" "$caseDir/system/mine.variant"
mkdir -p "$caseDir"/{0,0.5,1e-03,10,0.orig,VTK,postProcessing/probes/0,processor0,constant/polyMesh}
touch "$caseDir/0/particles.h5" "$caseDir/0.5/particles.h5" "$caseDir/VTK/particles.vtu.series" \
      "$caseDir/postProcessing/probes/0/p" "$caseDir/log.seedParticles" \
      "$caseDir/constant/geometry/tank.msh" "$caseDir/0.orig/keep" "$caseDir/Allrun" "$caseDir/notes.txt"
(cd "$caseDir" && bash -c ". '$srcDir/etc/CleanFunctions'; cleanCase")
for gone in 0 0.5 1e-03 10 VTK postProcessing processor0 log.okApp log.okApp.fine log.seedParticles \
            log.plotThing plotThing.png constant/g.variant constant/geometry/runTank.geo .generated; do
    check "cleanCase removes $gone" test ! -e "$caseDir/$gone"
done
for kept in system/controlDict constant/g constant/geometry/tank.geo constant/polyMesh 0.orig/keep \
            Allrun notes.txt plotThing.py pressure.png constant/geometry/tank.msh system/mine.variant; do
    check "cleanCase keeps $kept (not recorded: an input or the user's)" test -e "$caseDir/$kept"
done
check "cleanCase ignores a recorded path outside the case (..)" test -e "$tmp/outside.txt"
check "cleanCase ignores a recorded absolute path" test -e /etc/hostname

mkdir -p "$caseDir/2" && touch "$caseDir/log.x"
(cd "$tmp" && bash -c "set -euo pipefail; . '$srcDir/etc/CleanFunctions'; cleanCase case")
check "cleanCase <dir> works from elsewhere and under set -euo pipefail" \
    bash -c "[ ! -e '$caseDir/2' ] && [ ! -e '$caseDir/log.x' ] && [ -d '$caseDir/system' ]"
touch "$caseDir/log.y"
(cd "$caseDir" && bash -c ". '$srcDir/etc/CleanFunctions'; cleanApplicationLogs")
check "cleanApplicationLogs removes log.*" test ! -e "$caseDir/log.y"
mkdir -p "$tmp/notACase/0" && touch "$tmp/notACase/log.z"
status=0
(cd "$tmp/notACase" && bash -c ". '$srcDir/etc/CleanFunctions'; cleanCase" 2> /dev/null) || status=$?
check "cleanCase refuses a directory without system/" \
    bash -c "[ $status -ne 0 ] && [ -d '$tmp/notACase/0' ] && [ -f '$tmp/notACase/log.z' ]"
out=$(cd "$caseDir" && bash -c "shopt -u nullglob; . '$srcDir/etc/CleanFunctions'; cleanCase; shopt -q nullglob && echo LEAK || echo clean")
check "cleanCase does not change the caller's shell options" test "$out" = "clean"

#------------------------------------------------------------------------------
# bootstrap (check mode only) and the top-level scripts' arguments
check "etc/bootstrap is executable" test -x "$srcDir/etc/bootstrap"
check "etc/bootstrap -help exits 0" bash -c "'$srcDir/etc/bootstrap' -help > /dev/null"
status=0; "$srcDir/etc/bootstrap" -nonsense > /dev/null 2>&1 || status=$?
check "etc/bootstrap unknown option exits 2" test "$status" -eq 2
status=0; out=$(cd "$tmp" && "$srcDir/etc/bootstrap" -check 2>&1) || status=$?
check "etc/bootstrap -check exits 0 on this (bootstrapped) machine: $out" test "$status" -eq 0
check "etc/bootstrap -check says all present" contains "$out" "bootstrap: all dependencies present"
# the VTK it builds against: the one this machine has (never the other, whose Python
# conflicts with it and would remove the user's); SPH_VTK forces one
if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "install ok installed"; then
    check "etc/bootstrap -check names ParaView's VTK where ParaView is installed" contains "$out" "VTK: ParaView's"
    status=0; out=$(SPH_VTK=system "$srcDir/etc/bootstrap" -check 2>&1) || status=$?
    check "etc/bootstrap -check SPH_VTK=system: libvtk9-dev missing here (it needs python3-vtk9)" \
        contains "$out" "missing Debian packages: libvtk9-dev"
else
    check "etc/bootstrap -check names libvtk9-dev where python3-vtk9 is installed" contains "$out" \
        "VTK: Debian's libvtk9-dev"
fi
status=0; SPH_VTK=nonsense "$srcDir/etc/bootstrap" -check > /dev/null 2>&1 || status=$?
check "etc/bootstrap SPH_VTK=nonsense exits 2" test "$status" -eq 2
status=0
out=$(SPH_BOOTSTRAP_PACKAGES="sph-no-such-package" "$srcDir/etc/bootstrap" -check 2>&1) || status=$?
check "etc/bootstrap -check exits 1 on a missing package" test "$status" -eq 1
check "etc/bootstrap -check names the missing package" contains "$out" "missing Debian packages: sph-no-such-package"
status=0
out=$(SPH_PYTHON="$fakeBin/failApp" "$srcDir/etc/bootstrap" -check 2>&1) || status=$?
check "etc/bootstrap -check fails when the Python lacks the modules" test "$status" -eq 1
check "etc/bootstrap names the modules the Python lacks" contains "$out" "cannot import numpy"

check "Allrun is executable" test -x "$srcDir/Allrun"
out=$(cd "$tmp" && "$srcDir/Allrun" -help)
check "Allrun -help exits 0 and prints usage (from any dir)" contains "$out" "-test"
status=0; (cd "$tmp" && "$srcDir/Allrun" -bogus > /dev/null 2>&1) || status=$?
check "Allrun unknown option exits 2" test "$status" -eq 2
status=0; "$srcDir/Allrun" -label > /dev/null 2>&1 || status=$?
check "Allrun -label without a value exits 2" test "$status" -eq 2
check ".ci/run calls exactly ./Allrun -test" grep -qx './Allrun -test' "$srcDir/.ci/run"

# every tutorial's Allrun: -help, -dx, and an unknown option or a bad -dx or -soundSpeed refused
# before anything is written, a valid -set before it included (run in the source tree: nothing
# may change there)
touch "$tmp/beforeTutorials"; sleep 0.01
for allrun in "$srcDir"/tutorials/*/*/Allrun; do
    t=${allrun#"$srcDir/tutorials/"}; t=${t%/Allrun}
    out=$("$allrun" -help 2>&1) || out="exit $?"
    check "$t/Allrun -help prints its options, -dx among them" contains "$out" "-dx X"
    status=0; out=$("$allrun" -test -bogus 2>&1) || status=$?
    check "$t/Allrun -bogus exits 2" test "$status" -eq 2
    check "... naming the option and listing the tutorial's" contains "$out" "unknown option '-bogus'; this tutorial's options: -test -paper"
    status=0; out=$("$allrun" -set sphSchemes 'particleSpacing 1;' -dx 0,01 2>&1) || status=$?
    check "$t/Allrun -dx 0,01 exits 2 (not a number)" test "$status" -eq 2
    check "... saying so" contains "$out" "-dx '0,01' is not a positive number"
    status=0; "$allrun" -test -dx > /dev/null 2>&1 || status=$?
    check "$t/Allrun -dx without a value exits 2" test "$status" -eq 2
    status=0; out=$("$allrun" -test -set noSuchDict 'a 1;' 2>&1) || status=$?
    check "$t/Allrun -set noSuchDict exits 2, naming it" bash -c "[ $status -eq 2 ] && grep -q 'no system/noSuchDict or constant/noSuchDict' <<< \"\$1\"" _ "$out"
    status=0; "$allrun" -test -set sphSchemes > /dev/null 2>&1 || status=$?
    check "$t/Allrun -set without entries exits 2" test "$status" -eq 2
    status=0; out=$("$allrun" -test -set sphSchemes 'particleSpacing 1;' -soundSpeed fast 2>&1) || status=$?
    check "$t/Allrun -soundSpeed fast exits 2" test "$status" -eq 2
    check "... naming the choices" contains "$out" "-soundSpeed 'fast': expected fromDepth"
done
check "... and none of them wrote into the source tree" \
    bash -c "[ -z \"\$(find '$srcDir/tutorials' -newer '$tmp/beforeTutorials' -print -quit)\" ]"

#------------------------------------------------------------------------------
# a tutorial copied out of the tree, as an OpenFOAM user does (cp -r, links and all): without
# etc/bashrc a clear error; with it, Allrun -test runs there and Allclean leaves the inputs
check "no tutorial geometry is a symbolic link (a copied case keeps its geometry)" \
    bash -c "[ -z \"\$(find '$srcDir/tutorials' -type l)\" ]"
check "damBreak/zhou1999 and zhou1999TwoPhase hold the same zhou1999.geo" \
    cmp -s "$srcDir/tutorials/damBreak/zhou1999/constant/geometry/zhou1999.geo" \
           "$srcDir/tutorials/damBreak/zhou1999TwoPhase/constant/geometry/zhou1999.geo"
mkdir -p "$tmp/run"
cp -r "$srcDir/tutorials/hydrostatic/tank" "$tmp/run/"
"$tmp/run/tank/Allclean" > /dev/null 2>&1 || true     # outputs of a run in the source tree, if any
# (an Allclean without etc/bashrc fails like Allrun: nothing is removed then)
(cd "$tmp/run/tank" && find . -type f | sort) > "$tmp/copied.files"
status=0
out=$(env -u SPH_PROJECT_DIR bash "$tmp/run/tank/Allrun" -test 2>&1) || status=$?
check "a copied tutorial without etc/bashrc: Allrun exits 1" test "$status" -eq 1
check "... and says to source etc/bashrc" contains "$out" "etc/bashrc"
check "etc/bashrc can be sourced under set -euo pipefail and prints nothing" \
    bash -c "set -euo pipefail; out=\$(. '$srcDir/etc/bashrc'); [ -z \"\$out\" ]"
out=$(bash -c ". '$srcDir/etc/bashrc'; echo \"\$SPH_PROJECT_DIR|\$(command -v seedParticles || true)\"")
check "etc/bashrc sets SPH_PROJECT_DIR to the tree" test "${out%%|*}" = "$srcDir"
if [ -x "$binDir/twoPhaseSph" ]; then
    status=0
    out=$(SPH_BIN="$binDir" bash -c ". '$srcDir/etc/bashrc' && '$tmp/run/tank/Allrun' -test -dx 0.05 -soundSpeed fromDepth -set sphSchemes 'artificialViscosity { alpha 0.02; }'" 2>&1) || status=$?
    check "a copied tutorial with etc/bashrc: Allrun -test -dx 0.05 -soundSpeed fromDepth -set ... runs there (exit 0)" test "$status" -eq 0
    [ "$status" -eq 0 ] || tail -20 <<< "$out"
    check "... at the spacing of -dx (seedParticles' log)" grep -q "with dx = 0.05 m" "$tmp/run/tank/log.seedParticles"
    check "... with -set's alpha 0.02 in the case and in its clone dynamic/ (whose boundary stays dynamic)" \
        bash -c "grep -q 'boundary pressureInterpolation, alpha 0.02' '$tmp/run/tank/log.twoPhaseSph' && grep -q 'boundary dynamic, alpha 0.02' '$tmp/run/tank/dynamic/log.twoPhaseSph'"
    check "... with c0 from the seeded depth, in the case and its clone dynamic/" \
        bash -c "grep -q 'Sound speed of water: fromDepth' '$tmp/run/tank/log.twoPhaseSph' && grep -q 'Sound speed of water: fromDepth' '$tmp/run/tank/dynamic/log.twoPhaseSph'"
    check "... its plot script found tutorials/resources/python" test -s "$tmp/run/tank/log.plot"
    SPH_BIN="$binDir" bash -c ". '$srcDir/etc/bashrc' && '$tmp/run/tank/Allclean'" > /dev/null 2>&1
    check "... and its Allclean leaves exactly the copied files" \
        bash -c "diff <(cd '$tmp/run/tank' && find . -type f | sort) '$tmp/copied.files'"
else
    echo "NOTE: $binDir/twoPhaseSph not built; the copied tutorial's run is not tested"
fi

for f in Allrun .ci/run etc/bootstrap etc/RunFunctions etc/CleanFunctions etc/bashrc; do
    check "bash -n $f" bash -n "$srcDir/$f"
done
if command -v shellcheck > /dev/null 2>&1; then
    check "shellcheck clean (warnings and errors)" shellcheck -x -S warning "$srcDir/Allrun" "$srcDir/.ci/run" "$srcDir/etc/bootstrap" \
        "$srcDir/etc/RunFunctions" "$srcDir/etc/CleanFunctions" "$srcDir/tests/cli/allrunScripts.sh"
fi

echo
if [ "$nFail" -ne 0 ]; then
    echo "allrunScripts: $nFail check(s) FAILED" >&2
    exit 1
fi
echo "allrunScripts: all checks passed"
