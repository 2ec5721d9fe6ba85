#!/usr/bin/env bash
# simulate's command line: a plan from `pack --demo` runs end to end (report, frames, verdict);
# bad plans (missing mesh, unknown item, NaN pose) and bad options exit 2 with a clear message.
set -euo pipefail
pack="$1"
simulate="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp="$TEST_TMPDIR"
cache="$tmp/hulls"

grep -q "Exit status" <<<"$("$simulate" --help)" || fail "--help does not document the exit status"

"$pack" --demo --out "$tmp/plan.json" > "$tmp/pack.out" 2> "$tmp/pack.err" ||
  fail "pack --demo failed: $(cat "$tmp/pack.err")"
[ -s "$tmp/plan.json" ] || fail "pack --demo wrote no plan"

set +e
"$simulate" --plan "$tmp/plan.json" --report "$tmp/report.json" --png-dir "$tmp/frames" \
  --cache-dir "$cache" > "$tmp/sim.out" 2> "$tmp/sim.err"
rc=$?
set -e
cat "$tmp/sim.out"
# The README's demo plan must execute: exit 0 and a SUCCESS verdict.
[ "$rc" -eq 0 ] || fail "simulate exited $rc on the demo plan: $(cat "$tmp/sim.out" "$tmp/sim.err")"
grep -q "^verdict: SUCCESS" "$tmp/sim.out" || fail "exit 0 without SUCCESS"
# A failed execution exits 1 with a FAILED verdict: the demo plan with the mug planned 4 cm
# above its support (it falls 4 cm, twice the 2 cm tolerance).
python3 - "$tmp/plan.json" "$tmp/raised.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
for p in plan["placements"]:
    if p["item"] == "ycb_025_mug":
        p["T_container_item"]["translation_m"][2] += 0.04
json.dump(plan, open(sys.argv[2], "w"))
PY
set +e
"$simulate" --plan "$tmp/raised.json" --cache-dir "$cache" > "$tmp/raised.out" 2> "$tmp/raised.err"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a plan with a floating mug exited $rc, expected 1: $(cat "$tmp/raised.err")"
grep -q "^verdict: FAILED" "$tmp/raised.out" || fail "exit 1 without FAILED"
grep -q "ycb_025_mug" "$tmp/raised.out" || fail "the failure does not name the mug"
grep -q "ycb_025_mug" "$tmp/sim.out" || fail "the table does not list the mug"
[ -s "$tmp/report.json" ] || fail "no report"
grep -q '"format": "packbot-execution-report/1"' "$tmp/report.json" || fail "report format tag"
n_items=$(grep -c '"name":' "$tmp/report.json")
[ "$n_items" -eq 5 ] || fail "report lists $n_items items, expected 5"
if command -v python3 > /dev/null; then
  python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert len(r['items'])==5" \
    "$tmp/report.json" || fail "report is not valid JSON"
fi
for k in 00 01 02 03 04; do
  [ -s "$tmp/frames/step_$k.png" ] || fail "missing frame step_$k.png"
done
ls "$cache"/*.hulls > /dev/null 2>&1 || fail "no decomposition cached in --cache-dir"

# Bad plans: exit 2 and a message naming what is wrong.
expect_2() {  # expect_2 NAME PATTERN ARGS...
  local name="$1" pattern="$2"; shift 2
  set +e
  "$simulate" "$@" --cache-dir "$cache" > "$tmp/$name.out" 2> "$tmp/$name.err"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2"
  grep -q -- "$pattern" "$tmp/$name.err" || fail "$name: message lacks '$pattern': $(cat "$tmp/$name.err")"
}
sed 's#"mesh": "[^"]*ycb_025_mug.ply"#"mesh": "no/such/mug.ply"#' "$tmp/plan.json" > "$tmp/missing_mesh.json"
expect_2 missing_mesh "item 'ycb_025_mug'" --plan "$tmp/missing_mesh.json"
grep -q "no/such/mug.ply" "$tmp/missing_mesh.err" || fail "missing mesh: path not named"
sed 's#"item": "ycb_025_mug"#"item": "no_such_item"#' "$tmp/plan.json" > "$tmp/unknown_item.json"
expect_2 unknown_item "no_such_item" --plan "$tmp/unknown_item.json"
sed '0,/"translation_m": \[[-0-9.e]*,/s//"translation_m": [NaN,/' "$tmp/plan.json" > "$tmp/nan_pose.json"
grep -q NaN "$tmp/nan_pose.json" || fail "could not write the NaN plan"
expect_2 nan_pose "nan_pose.json" --plan "$tmp/nan_pose.json"
expect_2 missing_plan "/nonexistent/plan.json" --plan /nonexistent/plan.json
expect_2 bad_shape "gimpact" --plan "$tmp/plan.json" --shape spheres
expect_2 bad_pose_error "pose errors" --plan "$tmp/plan.json" --pose-error-m -1
expect_2 bad_variant "V1, V2" --plan "$tmp/plan.json" --variant V5
expect_2 bad_error_scale "scale" --plan "$tmp/plan.json" --variant V1 --error-scale -1
expect_2 variant_with_pose_error "error-scale" --plan "$tmp/plan.json" --variant V1 --pose-error-m 0.01

# The Ch. 5 cell on the demo plan: V3 at zero error senses before every placement and
# executes it (no replan is needed when nothing deviates).
set +e
"$simulate" --plan "$tmp/plan.json" --variant V3 --error-scale 0 --cache-dir "$cache" > "$tmp/v3.out" 2> "$tmp/v3.err"
rc=$?
set -e
[ "$rc" -eq 0 ] || fail "V3 at zero error exited $rc: $(cat "$tmp/v3.out" "$tmp/v3.err")"
grep -q "^cell V3 at error scale 0: .* 0 replans" "$tmp/v3.out" || fail "V3 line: $(grep '^cell' "$tmp/v3.out")"
grep -q "the cell's criterion (all inside the box) met" "$tmp/v3.out" || fail "V3: the cell's criterion"

set +e
"$simulate" > /dev/null 2>&1; [ $? -eq 2 ] || fail "no arguments should exit 2"
set -e
echo "simulate CLI: all checks passed"
