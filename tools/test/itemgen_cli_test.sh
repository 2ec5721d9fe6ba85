#!/usr/bin/env bash
# itemgen's command line: --list, --sample (both modes), bad arguments.
set -euo pipefail
itemgen="$1"
library="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }

[ "$("$itemgen" --list | wc -l)" -ge 90 ] || fail "--list shows fewer than 90 items"
grep -q "dims_source" <<<"$("$itemgen" --help)" || fail "--help does not document items.json"

a="$("$itemgen" --library "$library" --sample 20 --items 3-5 --seed 4)"
b="$("$itemgen" --library "$library" --sample 20 --items 3-5 --seed 4)"
[ "$a" = "$b" ] || fail "sampling is not deterministic"
[ "$(echo "$a" | wc -l)" -eq 20 ] || fail "expected 20 orders"
while IFS= read -r line; do
  n=$(echo "$line" | tr ',' '\n' | wc -l)
  [ "$n" -ge 3 ] && [ "$n" -le 5 ] || fail "order with $n items: $line"
done <<< "$a"
c="$("$itemgen" --library "$library" --sample 5 --classes 2 --per-class 4-6 --seed 1)"
while IFS= read -r line; do
  k=$(echo "$line" | tr ',' '\n' | sort -u | wc -l)
  [ "$k" -eq 2 ] || fail "class mode order has $k classes: $line"
done <<< "$c"
"$itemgen" --library "$library" --sample 3 --items 5 --subset ycb_video_15 > /dev/null ||
  fail "subset sampling"

set +e
"$itemgen" > /dev/null 2>&1; [ $? -eq 2 ] || fail "no arguments should exit 2"
"$itemgen" --sample 3 > /dev/null 2>&1; [ $? -eq 2 ] || fail "--sample without --library"
"$itemgen" --library "$library" --sample 3 --items 5-2 > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad range"
"$itemgen" --out "$TEST_TMPDIR/x" --detail ultra > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad detail"
"$itemgen" --out "$TEST_TMPDIR/x" --only no_such_item > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad --only"
msg="$("$itemgen" --library /nonexistent/items.json --sample 1 2>&1)"; [ $? -eq 2 ] || fail "missing library"
echo "$msg" | grep -q "/nonexistent/items.json" || fail "missing library not named"
set -e
"$itemgen" --out "$TEST_TMPDIR/one" --detail coarse --only ycb_025_mug > /dev/null
[ -s "$TEST_TMPDIR/one/meshes/ycb_025_mug.ply" ] || fail "--only did not write the mug"
echo "itemgen CLI: all checks passed"
