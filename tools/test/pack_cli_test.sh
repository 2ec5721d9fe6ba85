#!/usr/bin/env bash
# pack's command line: the README's --demo, plan output, PNGs, exit codes 1 and 2.
set -euo pipefail
pack="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }

grep -q -- "--optimize-container" <<<"$("$pack" --help)" || fail "--help does not list --optimize-container"

out="$("$pack" --demo --out "$TEST_TMPDIR/plan.json" --png-dir "$TEST_TMPDIR/png" --check 2> "$TEST_TMPDIR/err")" ||
  fail "--demo did not find a plan: $out $(cat "$TEST_TMPDIR/err")"
echo "$out" | grep -q "^plan: 5 items in " || fail "no summary line: $out"
echo "$out" | grep -q "independent check: valid" || fail "plan not valid: $out"
grep -q "placed " "$TEST_TMPDIR/err" || fail "no progress lines on stderr"
grep -q '"format": "packing-plan/1"' "$TEST_TMPDIR/plan.json" || fail "plan.json has no format"
[ "$(grep -c '"item"' "$TEST_TMPDIR/plan.json")" -ge 5 ] || fail "plan.json lacks placements"
[ -s "$TEST_TMPDIR/png/step_04.png" ] || fail "no PNG for step 4"
# Mesh paths in the plan are relative to the plan file and resolve.
mesh="$(grep -o '"mesh": *"[^"]*"' "$TEST_TMPDIR/plan.json" | head -1 | sed 's/.*: *"\(.*\)"/\1/')"
[ -s "$TEST_TMPDIR/$mesh" ] || fail "mesh path '$mesh' does not resolve from the plan's directory"

# Physics in the loop: a two-item order, every placement checked in the simulator.
out="$("$pack" --order ycb_009_gelatin_box,ycb_036_wood_block --container 1AD --physics \
      --cache-dir "$TEST_TMPDIR/hulls" --out "$TEST_TMPDIR/physics.json" 2> "$TEST_TMPDIR/physics.err")" ||
  fail "--physics found no plan: $out $(cat "$TEST_TMPDIR/physics.err")"
echo "$out" | grep -q "^plan: 2 items in 1AD" || fail "--physics: no summary line: $out"
grep -q '"physics_calls": [1-9]' "$TEST_TMPDIR/physics.json" || fail "--physics: no drops recorded in the plan's stats"
ls "$TEST_TMPDIR/hulls"/*.hulls > /dev/null 2>&1 || fail "--physics: no decomposition cached in --cache-dir"

set +e
"$pack" --order ycb_025_mug --container A1 --cup soft > /dev/null 2> "$TEST_TMPDIR/cup.err"
[ $? -eq 2 ] || fail "an unknown --cup should exit 2"
grep -q "strict or compliant" "$TEST_TMPDIR/cup.err" || fail "--cup: the choices are not named"
"$pack" --order ycb_025_mug --container A1 --contact-gap -1 > /dev/null 2> "$TEST_TMPDIR/gap.err"
[ $? -eq 2 ] || fail "a negative --contact-gap should exit 2"
grep -q "contact_gap_m" "$TEST_TMPDIR/gap.err" || fail "--contact-gap: the field is not named"
msg="$("$pack" --order ycb_003_cracker_box,ycb_003_cracker_box,ycb_003_cracker_box --container A1 \
      --constraints non-overlap 2>/dev/null)"
[ $? -eq 1 ] || fail "an impossible order should exit 1"
echo "$msg" | grep -q "no plan" || fail "no 'no plan' line: $msg"
echo "$msg" | grep -q "outside the box" || fail "the reason is not given: $msg"
"$pack" > /dev/null 2>&1; [ $? -eq 2 ] || fail "no arguments should exit 2"
msg="$("$pack" --order no_such_item --container A1 2>&1)"; [ $? -eq 2 ] || fail "unknown item should exit 2"
echo "$msg" | grep -q "no_such_item" || fail "unknown item not named: $msg"
"$pack" --order ycb_025_mug --container NOPE > /dev/null 2>&1; [ $? -eq 2 ] || fail "unknown container"
"$pack" --order ycb_025_mug --container A1 --optimize-container > /dev/null 2>&1; [ $? -eq 2 ] ||
  fail "both --container and --optimize-container should exit 2"
"$pack" --order ycb_025_mug --container A1 --heuristic best > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad heuristic"
"$pack" --order ycb_025_mug --container A1 --arm kuka > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad arm"
set -e
echo "pack CLI: all checks passed"
