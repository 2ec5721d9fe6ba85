#!/usr/bin/env bash
# ndop and qop command lines: a 3-item order from the shipped library in the largest ARC box,
# --verify over all 3! arrival orders, --arrivals output, exit codes 1 and 2.
set -euo pipefail
ndop="$1"
qop="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
order=ycb_004_sugar_box,ycb_009_gelatin_box,ycb_036_wood_block
t="$TEST_TMPDIR"

grep -q -- "--verify" <<<"$("$ndop" --help)" || fail "ndop --help does not list --verify"
grep -q -- "--arrivals" <<<"$("$qop" --help)" || fail "qop --help does not list --arrivals"

for tool in ndop qop; do
  bin="${!tool}"
  file="$t/$tool.json"
  out="$("$bin" --order "$order" --container K3 --out "$file")" || fail "$tool found nothing: $out"
  echo "$out" | grep -q "3 items in K3" || fail "$tool: no summary line: $out"
  [ -s "$file" ] || fail "$tool wrote no file"
  out="$("$bin" --order "$order" --verify "$file")" || fail "$tool --verify failed: $out"
  echo "$out" | grep -q "verify: 6 of 6 arrival orders passed" || fail "$tool --verify: $out"
  out="$("$bin" --order "$order" --load "$file" --arrivals ycb_036_wood_block,ycb_004_sugar_box,ycb_009_gelatin_box)" ||
    fail "$tool --arrivals failed: $out"
  echo "$out" | grep -q "arrival 3: ycb_009_gelatin_box" || fail "$tool --arrivals: no line per arrival: $out"
  [ "$(echo "$out" | grep -c "  place ")" -eq 3 ] || fail "$tool --arrivals: not 3 placements: $out"

  set +e
  "$bin" > /dev/null 2>&1; [ $? -eq 2 ] || fail "$tool without arguments should exit 2"
  msg="$("$bin" --order no_such_item --container K3 2>&1)"; [ $? -eq 2 ] || fail "$tool: unknown item should exit 2"
  echo "$msg" | grep -q "no_such_item" || fail "$tool: unknown item not named: $msg"
  msg="$("$bin" --order "$order,$order,$order" --verify "$file" 2>&1)"; [ $? -eq 2 ] || fail "$tool: 9 items --verify"
  echo "$msg" | grep -q "at most 8 items" || fail "$tool: n > 8 message: $msg"
  msg="$("$bin" --order ycb_004_sugar_box,ycb_009_gelatin_box --verify "$file" 2>&1)"; [ $? -eq 2 ] ||
    fail "$tool: a file for other items should exit 2"
  echo "$msg" | grep -q "is for other items" || fail "$tool: mismatch message: $msg"
  "$bin" --order "$order" --load "$file" --arrivals ycb_004_sugar_box,nope > /dev/null 2>&1; [ $? -eq 2 ] ||
    fail "$tool: unknown arrival should exit 2"
  echo '{"format": "nothing/1"}' > "$t/bad.json"
  msg="$("$bin" --order "$order" --verify "$t/bad.json" 2>&1)"; [ $? -eq 2 ] || fail "$tool: bad file should exit 2"
  echo "$msg" | grep -q "format" || fail "$tool: bad file message does not name the field: $msg"
  set -e
done
# A certificate is not a policy.
set +e
msg="$("$qop" --order "$order" --verify "$t/ndop.json" 2>&1)"; [ $? -eq 2 ] || fail "qop should refuse a certificate"
set -e
echo "$msg" | grep -q "qop-policy/1" || fail "qop: wrong-format message: $msg"
echo "ndop/qop CLI: all checks passed"
