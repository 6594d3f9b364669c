#!/bin/bash
# CLI test of sphDictionary: -help exits 0, bad options exit 2, missing and
# malformed files exit 1 with file (and line) in the message, -entry/-set round
# trip on a temporary copy keeps comments.
# Run by ctest as: bash sphDictionary.sh <binDir> <sourceDir>
set -euo pipefail
bin="$1/sphDictionary"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect <rc> <cmd...>: run, keep stdout/stderr in $tmp/out, $tmp/err
expect() {
    local want=$1; shift
    local rc=0
    "$@" >"$tmp/out" 2>"$tmp/err" || rc=$?
    [ "$rc" -eq "$want" ] || { cat "$tmp/err" >&2; fail "'$*' exited $rc, expected $want"; }
}
errHas() { grep -qF -- "$1" "$tmp/err" || { cat "$tmp/err" >&2; fail "stderr lacks '$1'"; }; }
outIs()  { [ "$(cat "$tmp/out")" = "$1" ] || fail "stdout is '$(cat "$tmp/out")', expected '$1'"; }

# -help: exit 0, usage on stdout
expect 0 "$bin" -help
grep -q "sphDictionary \[OPTIONS\] <file>" "$tmp/out" || fail "-help lacks the usage line"
grep -q -- "-entry <name>" "$tmp/out" || fail "-help lacks the options table"

# usage errors: exit 2
expect 2 "$bin" -foo x;            errHas "unknown option '-foo'"
expect 2 "$bin";                   errHas "expected 1 argument"
expect 2 "$bin" x -entry;          errHas "needs an argument"
expect 2 "$bin" -set 1 x;          errHas "-set' needs '-entry"

# missing file: exit 1, the path in the message
expect 1 "$bin" "$tmp/noSuchDict"; errHas "$tmp/noSuchDict: cannot open file"

# malformed dictionary: exit 1 with file and line
expect 1 "$bin" "$src/tests/data/dict/unterminated"
errHas "tests/data/dict/unterminated:20: unterminated '{' opened here"

# a case with a controlDict
mkdir -p "$tmp/case/system"
cat > "$tmp/case/system/controlDict" <<'DICT'
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
// the end time
endTime         1.5;   // seconds
deltaT          1e-5;
boundary
{
    type        dynamic;
}
// ************************************************************************* //
DICT
cp "$tmp/case/system/controlDict" "$tmp/orig"

expect 0 "$bin" -case "$tmp/case" system/controlDict
outIs "$(printf 'endTime\ndeltaT\nboundary')"
expect 0 "$bin" -case "$tmp/case" -entry endTime system/controlDict;          outIs "1.5"
expect 0 "$bin" -case "$tmp/case" -entry endTime -value system/controlDict;   outIs "1.5"
expect 0 "$bin" -case "$tmp/case" -entry boundary/type system/controlDict;    outIs "dynamic"
expect 0 "$bin" -case "$tmp/case" -entry boundary -keywords system/controlDict; outIs "type"
[ -z "$(cat "$tmp/err")" ] || fail "stderr not empty on success: $(cat "$tmp/err")"

# unknown entry: exit 1 with file, line, did-you-mean
expect 1 "$bin" -case "$tmp/case" -entry boundary/typ system/controlDict
errHas "system/controlDict:11: missing key 'typ' in 'controlDict/boundary'; did you mean 'type'"

# -set round trip
expect 0 "$bin" -case "$tmp/case" -entry endTime -set 2.5 system/controlDict
expect 0 "$bin" -case "$tmp/case" -entry endTime system/controlDict;          outIs "2.5"
expect 0 "$bin" -case "$tmp/case" -entry boundary/type -set pressureInterpolation system/controlDict
expect 0 "$bin" -case "$tmp/case" -entry boundary/type system/controlDict;    outIs "pressureInterpolation"
expect 0 "$bin" -case "$tmp/case" -entry g -set '(0 -9.81)' system/controlDict
expect 0 "$bin" -case "$tmp/case" -entry g system/controlDict;                outIs "(0 -9.81)"
# only the values changed: comments and layout are kept
diff <(sed -e 's/1\.5;/2.5;/' -e 's/ dynamic;/ pressureInterpolation;/' "$tmp/orig") \
     <(grep -v '^g ' "$tmp/case/system/controlDict" | sed '/^$/d') >/dev/null \
    || { diff "$tmp/orig" "$tmp/case/system/controlDict" >&2 || true; fail "-set changed more than the values"; }
grep -q "// seconds" "$tmp/case/system/controlDict" || fail "comment lost"

# a bad value is refused and the file is left alone
cp "$tmp/case/system/controlDict" "$tmp/before"
expect 1 "$bin" -case "$tmp/case" -entry endTime -set '(1 2' system/controlDict
errHas "invalid value"
cmp -s "$tmp/before" "$tmp/case/system/controlDict" || fail "a refused -set changed the file"

echo "sphDictionary CLI: all checks passed"
