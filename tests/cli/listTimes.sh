#!/bin/bash
# CLI test of listTimes: -help, bad options, listing (order, -noZero, -latestTime, -time ranges),
# an empty case, -rm (the selection removed, time 0 kept unless -withZero, the log names each
# directory, stdout stays empty), a missing case directory.
# Usage: bash listTimes.sh <binDir> <sourceDir>
set -euo pipefail
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source-path=SCRIPTDIR source=../lib/cliFunctions
. "$(dirname "${BASH_SOURCE[0]}")/../lib/cliFunctions"
app=$bin/listTimes

expect 0 "" "$app" -help
grep -q "foamListTimes" "$tmp/out" || fail "-help does not say what it mirrors"
expect 2 "bogus" "$app" -bogus
expect 2 "-withZero goes with -rm" "$app" -withZero
expect 1 "does not exist" "$app" -case "$tmp/none"

c=$tmp/case
mkdir -p "$c/system" "$c/VTK" "$c/0.orig"
expect 0 "" "$app" -case "$c"
[ ! -s "$tmp/out" ] || fail "an empty case lists something"
for t in 0 0.5 1e-03 2 10 0.25; do mkdir -p "$c/$t"; touch "$c/$t/particles.h5"; done
expect 0 "" "$app" -case "$c"
[ "$(tr '\n' ' ' < "$tmp/out")" = "0 1e-03 0.25 0.5 2 10 " ] || { cat "$tmp/out" >&2; fail "listing: numeric order of all times"; }
expect 0 "" "$app" -case "$c" -noZero
[ "$(head -n 1 "$tmp/out")" = "1e-03" ] || fail "-noZero keeps 0"
expect 0 "" "$app" -case "$c" -latestTime
[ "$(cat "$tmp/out")" = "10" ] || fail "-latestTime is not 10"
expect 0 "" "$app" -case "$c" -time '0.25:2'
[ "$(tr '\n' ' ' < "$tmp/out")" = "0.25 0.5 2 " ] || fail "-time range"
[ ! -s "$tmp/err" ] || fail "listing wrote to stderr"

expect 0 "Removed .*/case/2" "$app" -case "$c" -time '0.5:' -rm
[ ! -s "$tmp/out" ] || fail "-rm wrote to stdout"
for t in 0.5 2 10; do [ ! -e "$c/$t" ] || fail "-rm left $t"; done
for t in 0 1e-03 0.25; do [ -d "$c/$t" ] || fail "-rm removed $t, outside the selection"; done
[ -d "$c/VTK" ] && [ -d "$c/0.orig" ] && [ -d "$c/system" ] || fail "-rm removed something that is not a time"
expect 0 "2 time directories removed" "$app" -case "$c" -rm
[ -d "$c/0" ] || fail "-rm removed time 0 without -withZero"
expect 0 "1 time directory removed" "$app" -case "$c" -rm -withZero
[ ! -e "$c/0" ] || fail "-rm -withZero kept time 0"
echo "listTimes CLI test passed"
