#!/usr/bin/env bash
# CLI test of tests/benchmark/speedVsError (the speed-against-error report): its quick mode on
# the still tank (tutorials/hydrostatic/tank -test at dx 0.08, 0.06, 0.04, one thread) with
# another solver's rows (-compare), and its errors on bad command lines (exit 2), a bad
# comparison file (exit 1 naming the file and line) and a failing run (exit 1 naming its log).
# Checked: the report's table, CSV and chart exist; each point is the run's validation row
# (the tank's bottomPressureError, its error |value|, the tutorial's own postProcessing/
# validation.dat, kept with -keep); finer runs have more particles and more particle-steps;
# the errors are those of a still tank (below 0.1 rho g H at every spacing: 0.07 measured at
# dx 0.08, the coarsest, and 0.011 at 0.04); the other solver's rows are on the chart's CSV.
# Wall times are reported, never asserted (DESIGN.md: tests never time).
# Run by ctest as: bash speedVsError.sh <binDir> <sourceDir>; exit 0 = pass.
set -euo pipefail

binDir="$(cd "${1:?usage: speedVsError.sh <binDir> <sourceDir>}" && pwd -P)"
srcDir="$(cd "${2:?usage: speedVsError.sh <binDir> <sourceDir>}" && pwd -P)"
report="$srcDir/tests/benchmark/speedVsError"
python=/usr/bin/python3
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"
export SPH_BIN="$binDir"

# usage errors: exit 2 before anything runs
run "$report" -study nowhere
check "unknown study: exit 2" test "$status" -eq 2
check "... naming it and the studies" contains "$err" "unknown study 'nowhere'; studies: zhou1999"
run "$report" -dx "0.1 0.05" -study tank -study zhou1999
check "-dx with two studies: exit 2" test "$status" -eq 2
run "$report" -dx "0.1 abc" -study tank
check "-dx not numbers: exit 2" test "$status" -eq 2
run "$report" -option nameless
check "-option without NAME=ARGS: exit 2" test "$status" -eq 2
run "$report" -list
check "-list: exit 0, every quantity with its reference" \
    bash -c "[ $status -eq 0 ] && grep -q 'bottomPressureError' '$tmp/stdout' && grep -q 'Wagner' '$tmp/stdout'"

# a bad comparison file: exit 1 with the file and line, before any run
printf 'solver,study,quantity,dx,wallTime\n' > "$tmp/noError.csv"
run "$report" -quick -study tank -compare "$tmp/noError.csv" -output "$tmp/bad"
check "comparison file without an error column: exit 1" test "$status" -eq 1
check "... naming the file, line 1 and the column" contains "$err" "$tmp/noError.csv: line 1: missing column(s) error"
printf 'solver,study,quantity,dx,wallTime,error\nother,tank,bottomPressureError,0.04,3,0.01\nother,tank,bottomPressureError,0.02,x,0.01\n' \
    > "$tmp/notNumber.csv"
run "$report" -quick -study tank -compare "$tmp/notNumber.csv" -output "$tmp/bad"
check "comparison file with a word for a number: exit 1 naming line 3" \
    bash -c "[ $status -eq 1 ] && grep -qF '$tmp/notNumber.csv: line 3: dx, wallTime and error must be numbers' <<< \"\$(cat '$tmp/stderr')\""
check "... and nothing was run" test ! -e "$tmp/bad/runs"

# a run that fails: exit 1 naming the Allrun's log
run "$report" -quick -study tank -option broken="-soundSpeed nonsense" -output "$tmp/broken" -threads 1
check "a failing Allrun: exit 1" test "$status" -eq 1
check "... naming its log" contains "$err" "/runs/tank/broken/dx0.08/log.Allrun"
check "... the report still written, the failed runs marked" \
    grep -q '^| broken | 0.08 | | | | failed before the solver ran |' "$tmp/broken/speedVsError.md"

# the quick report on the still tank, with another code's rows
cat > "$tmp/other.csv" <<'EOF'
solver,study,quantity,dx,wallTime,error
otherCode,tank,bottomPressureError,0.04,2.5,0.02
otherCode,tank,bottomPressureError,0.02,20,0.008
EOF
run "$report" -quick -study tank -option tutorial= -compare "$tmp/other.csv" -output "$tmp/r" -threads 1 -keep
check "quick report on the tank: exit 0" test "$status" -eq 0
[ "$status" -eq 0 ] || { cat "$tmp/stdout" "$tmp/stderr" >&2; }
echo "$out"
for f in speedVsError.md speedVsError.csv tank.png; do
    check "report file $f written" test -s "$tmp/r/$f"
done
check "tank.png is a PNG" bash -c "head -c 8 '$tmp/r/tank.png' | od -An -c | grep -q 'P   N   G'"
md=$(cat "$tmp/r/speedVsError.md" 2>/dev/null || true)
check "the table has a row per spacing and the other solver's" \
    bash -c "grep -q '^| tutorial | 0.08 |' '$tmp/r/speedVsError.md' && grep -q '^| tutorial | 0.04 |' '$tmp/r/speedVsError.md' \
             && grep -q '^| otherCode | 0.02 |' '$tmp/r/speedVsError.md'"
check "the chart is in the table's page" contains "$md" "![tank](tank.png)"

"$python" - "$tmp/r" <<'PY' && pass "CSV points are the runs' validation rows, finer runs cost more, errors of a still tank" || failed "CSV points"
import csv, math, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "speedVsError.csv"))))
ours = [r for r in rows if r["solver"] == "twoPhaseSph"]
other = [r for r in rows if r["solver"] == "otherCode"]
assert [float(r["dx"]) for r in ours] == [0.08, 0.06, 0.04], [r["dx"] for r in ours]
assert len(other) == 2 and other[1]["error"] == "0.008", other
for r in ours:
    assert r["quantity"] == "bottomPressureError" and r["option"] == "tutorial", r
    v, e = float(r["value"]), float(r["error"])
    assert abs(e - abs(v)) <= 1e-12, r                    # the error of this quantity: |value|
    assert e < 0.1, r                                     # a still tank: 0.07 measured at dx 0.08
    case = os.path.join(out, "runs", "tank", "tutorial", "dx%g" % float(r["dx"]))
    lines = [l.split() for l in open(os.path.join(case, "postProcessing", "validation.dat"))]
    row = dict(zip(lines[0][1:], lines[1]))
    assert abs(float(row["bottomPressureError"]) - v) <= 1e-5 * max(1e-3, abs(v)), (row, r)
    assert int(row["particles"]) == int(r["particles"]) and int(row["steps"]) == int(r["steps"]), (row, r)
    assert float(row["dx"]) == float(r["dx"]), (row, r)
cost = [int(r["particles"]) * int(r["steps"]) for r in ours]
assert all(a < b for a, b in zip(cost, cost[1:])), cost
assert all(int(a["particles"]) < int(b["particles"]) for a, b in zip(ours, ours[1:])), ours
print("points:", [(r["dx"], r["particles"], r["steps"], r["error"]) for r in ours])
PY
check "-keep kept the runs" test -d "$tmp/r/runs/tank/tutorial/dx0.04"

# the same report again from its CSV, without runs
run "$report" -fromCsv "$tmp/r/speedVsError.csv" -output "$tmp/again"
check "-fromCsv: exit 0" test "$status" -eq 0
check "... the same table rows" \
    bash -c "diff <(grep '^| tutorial\|^| otherCode' '$tmp/r/speedVsError.md') <(grep '^| tutorial\|^| otherCode' '$tmp/again/speedVsError.md')"
check "... and its chart" test -s "$tmp/again/tank.png"

if [ "$nFail" -ne 0 ]; then
    echo "$nFail check(s) failed" >&2
    exit 1
fi
echo "All checks passed"
