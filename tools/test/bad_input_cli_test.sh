#!/usr/bin/env bash
# The bad-input catalogue: every tool, fed truncated, binary, NaN, huge, deeply nested and
# mistyped files, missing files, directories instead of files and unwritable outputs, exits
# 2 (meshinfo: its documented 1 for a mesh that is no solid) with one clear message on
# stderr, never crashes, never prints raw bytes of the input, and leaves no partial output.
set -uo pipefail
pack="$1"; simulate="$2"; meshinfo="$3"; ndop="$4"; qop="$5"; itemgen="$6"; bench_execution="$7"
bench_offline="$8"
t="$TEST_TMPDIR/bad"
mkdir -p "$t/dir"
failures=0
cases=0
fail() { echo "FAIL [$1]: $2" >&2; failures=$((failures + 1)); }

# expect NAME STATUS OUTPUT_THAT_MUST_NOT_EXIST -- COMMAND...
expect() {
  local name="$1" want="$2" no_file="$3"
  shift 4
  cases=$((cases + 1))
  timeout 120 "$@" > "$t/out.txt" 2> "$t/err.txt"
  local got=$?
  if [ "$got" -ne "$want" ]; then
    fail "$name" "exit $got, expected $want; stderr: $(head -c 400 "$t/err.txt")"
    return
  fi
  # One clear message: a line naming the tool (progress lines aside), at most 3 lines.
  local lines
  lines=$(grep -vc '^\[' "$t/err.txt" || true)
  if [ "$want" -eq 2 ] && { [ "$lines" -lt 1 ] || [ "$lines" -gt 3 ]; }; then
    fail "$name" "expected one message on stderr, got $lines lines: $(head -c 400 "$t/err.txt")"
  fi
  if LC_ALL=C grep -q '[^[:print:][:space:]]' "$t/err.txt" "$t/out.txt"; then
    fail "$name" "raw non-printable bytes in the output"
  fi
  if [ "$no_file" != "-" ] && [ -e "$no_file" ]; then
    fail "$name" "left an output file $no_file"
  fi
  if ls -A "$t" "$t/dir" | grep -q '\.tmp\.\|\.probe\.'; then
    fail "$name" "left a temporary file: $(ls -A "$t" "$t/dir" | grep '\.tmp\.\|\.probe\.')"
  fi
}

# Inputs.
printf '{"format": "packing-plan/1", "container": {"id": "A1", "inner_size_m": [0.2, 0.2' > "$t/truncated.json"
head -c 3000 /dev/urandom > "$t/binary.json"
printf '\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\xff\xfe\x1b[2J' > "$t/escape.json"
{ head -c 100000 /dev/zero | tr '\0' '['; head -c 100000 /dev/zero | tr '\0' ']'; } > "$t/deep.json"
[ "$(wc -c < "$t/deep.json")" -eq 200000 ] || { echo "FAIL: could not make deep.json" >&2; exit 1; }
cp "$t/binary.json" "$t/binary.obj"
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n' > "$t/collinear.obj"
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n' > "$t/flat.obj"
cat > "$t/nan_plan.json" <<'JSON'
{"format": "packing-plan/1", "container": {"id": "A1", "inner_size_m": [0.25, 0.18, 0.08]},
 "items": [{"id": "a", "mesh": "tests/data/items/meshes/ycb_036_wood_block.ply", "mass_kg": 0.1, "class": "a"}],
 "placements": [{"item": "a", "step": 0, "T_container_item": {"translation_m": [1e999, 0, 0], "quaternion_wxyz": [1, 0, 0, 0]}}],
 "unplaced": [], "stats": {}}
JSON
sed 's/"mass_kg": 0.1/"mass_kg": "heavy"/; s/1e999/0.1/' "$t/nan_plan.json" > "$t/typed_plan.json"
sed 's/1e999/0.1/; s/ycb_036_wood_block.ply/no_such_mesh.ply/' "$t/nan_plan.json" > "$t/missing_mesh_plan.json"
sed 's/1e999/0.1/' "$t/nan_plan.json" > "$t/good_plan.json"
sed 's|tests/data/items/meshes/|'"$PWD"'/tests/data/items/meshes/|' "$t/good_plan.json" > "$t/good_plan_abs.json"
printf '{"format": "packbot-items/1", "items": [{"id": "x", "mesh": "m.ply", "mass_kg": 1e400}]}' > "$t/huge_items.json"
printf '{"format": "packbot-items/1", "items": [{"id": 7}]}' > "$t/typed_items.json"
printf '[{"id": "big", "inner_size_m": [1e300, 1e300, 1e300]}]' > "$t/huge_containers.json"
printf 'v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$t/nan.obj"
printf 'v 1e300 0 0\nv -1e300 0 0\nv 0 1e300 0\nv 0 0 1e300\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n' > "$t/huge.obj"
touch "$t/readonly_marker"
order=ycb_036_wood_block

# pack
expect pack-items-missing 2 - -- "$pack" --items "$t/none.json" --order $order
expect pack-items-directory 2 - -- "$pack" --items "$t/dir" --order $order
expect pack-items-binary 2 - -- "$pack" --items "$t/binary.json" --order $order
expect pack-items-escape-bytes 2 - -- "$pack" --items "$t/escape.json" --order $order
expect pack-items-truncated 2 - -- "$pack" --items "$t/truncated.json" --order $order
expect pack-items-deep 2 - -- "$pack" --items "$t/deep.json" --order $order
expect pack-items-huge-mass 2 - -- "$pack" --items "$t/huge_items.json" --order x
expect pack-items-wrong-type 2 - -- "$pack" --items "$t/typed_items.json" --order x
expect pack-containers-missing 2 - -- "$pack" --containers "$t/none.json" --order $order
expect pack-containers-binary 2 - -- "$pack" --containers "$t/binary.json" --order $order
expect pack-containers-huge 2 - -- "$pack" --containers "$t/huge_containers.json" --order $order
expect pack-unknown-item 2 "$t/plan_unknown.json" -- "$pack" --order no_such_item --container A1 --out "$t/plan_unknown.json"
expect pack-nan-step 2 - -- "$pack" --order $order --container A1 --xy-step nan
expect pack-huge-step 2 - -- "$pack" --order $order --container A1 --xy-step 1e308
expect pack-out-missing-dir 2 "$t/no/plan.json" -- "$pack" --order $order --container A1 --out "$t/no/plan.json"
expect pack-out-directory 2 - -- "$pack" --order $order --container A1 --out "$t/dir"
expect pack-out-unwritable 2 - -- "$pack" --order $order --container A1 --out /proc/plan.json
expect pack-png-dir-is-file 2 - -- "$pack" --order $order --container A1 --png-dir "$t/readonly_marker"

# simulate
expect simulate-plan-missing 2 - -- "$simulate" --plan "$t/none.json"
expect simulate-plan-directory 2 - -- "$simulate" --plan "$t/dir"
expect simulate-plan-binary 2 - -- "$simulate" --plan "$t/binary.json"
expect simulate-plan-escape-bytes 2 - -- "$simulate" --plan "$t/escape.json"
expect simulate-plan-truncated 2 - -- "$simulate" --plan "$t/truncated.json"
expect simulate-plan-deep 2 - -- "$simulate" --plan "$t/deep.json"
expect simulate-plan-huge-number 2 - -- "$simulate" --plan "$t/nan_plan.json"
expect simulate-plan-wrong-type 2 "$t/report_typed.json" -- "$simulate" --plan "$t/typed_plan.json" --report "$t/report_typed.json"
expect simulate-plan-missing-mesh 2 - -- "$simulate" --plan "$t/missing_mesh_plan.json"
expect simulate-report-unwritable 2 "$t/no/report.json" -- "$simulate" --plan "$t/good_plan_abs.json" --no-cache --report "$t/no/report.json"
expect simulate-report-directory 2 - -- "$simulate" --plan "$t/good_plan_abs.json" --no-cache --report "$t/dir"
expect simulate-png-dir-is-file 2 - -- "$simulate" --plan "$t/good_plan_abs.json" --no-cache --png-dir "$t/readonly_marker"
expect simulate-nan-error 2 - -- "$simulate" --plan "$t/good_plan_abs.json" --pose-error-m nan

# meshinfo (exit 1: loaded, but no solid)
expect meshinfo-directory 2 - -- "$meshinfo" "$t/dir" --no-png
expect meshinfo-binary-obj 2 - -- "$meshinfo" "$t/binary.obj" --no-png
expect meshinfo-collinear-triangle 1 - -- "$meshinfo" "$t/collinear.obj" --no-png
expect meshinfo-flat-square 1 - -- "$meshinfo" "$t/flat.obj" --no-png
expect meshinfo-nan-vertex 1 - -- "$meshinfo" "$t/nan.obj" --no-png
# 1e300 overflows the loader's 32-bit floats: reported as non-finite vertices.
expect meshinfo-huge-coordinates 1 - -- "$meshinfo" "$t/huge.obj" --no-png
grep -q "non-finite vertices: [1-9]" "$t/out.txt" || fail meshinfo-huge-coordinates "the overflow is not reported"
expect meshinfo-nan-resolution 2 - -- "$meshinfo" tests/data/items/meshes/ycb_036_wood_block.ply --no-png --resolution-m nan

# ndop / qop
expect ndop-verify-missing 2 - -- "$ndop" --order $order --verify "$t/none.json"
expect ndop-verify-directory 2 - -- "$ndop" --order $order --verify "$t/dir"
expect ndop-verify-binary 2 - -- "$ndop" --order $order --verify "$t/binary.json"
expect ndop-load-truncated 2 - -- "$ndop" --order $order --load "$t/truncated.json" --arrivals $order
expect ndop-load-deep 2 - -- "$ndop" --order $order --load "$t/deep.json" --arrivals $order
expect ndop-out-unwritable 2 "$t/no/cert.json" -- "$ndop" --order $order --container A1 --out "$t/no/cert.json"
expect ndop-unknown-arrival 2 "$t/cert_bad.json" -- "$ndop" --order $order --container A1 --arrivals nope --out "$t/cert_bad.json"
expect qop-load-binary 2 - -- "$qop" --order $order --load "$t/escape.json" --arrivals $order
expect qop-load-plan-instead 2 - -- "$qop" --order $order --load "$t/good_plan.json" --arrivals $order
expect qop-out-directory 2 - -- "$qop" --order $order --container A1 --out "$t/dir"
expect qop-items-wrong-type 2 - -- "$qop" --items "$t/typed_items.json" --order x

# itemgen
expect itemgen-out-unwritable 2 - -- "$itemgen" --out /proc/packbot-library --only ycb_036_wood_block
expect itemgen-out-is-file 2 - -- "$itemgen" --out "$t/readonly_marker" --only ycb_036_wood_block
expect itemgen-library-missing 2 - -- "$itemgen" --library "$t/none.json" --sample 3
expect itemgen-library-binary 2 - -- "$itemgen" --library "$t/binary.json" --sample 3
expect itemgen-negative-sample 2 - -- "$itemgen" --sample -5

# benches
expect bench-execution-items-missing 2 - -- "$bench_execution" --items-json "$t/none.json" --orders 1
expect bench-execution-items-deep 2 - -- "$bench_execution" --items-json "$t/deep.json" --orders 1
expect bench-execution-negative-orders 2 - -- "$bench_execution" --orders -1
expect bench-execution-save-plans-is-file 2 - -- "$bench_execution" --orders 1 --save-plans "$t/readonly_marker"
expect bench-offline-items-binary 2 - -- "$bench_offline" --items "$t/binary.json" --tables small --small-orders 1
expect bench-offline-containers-truncated 2 - -- "$bench_offline" --containers "$t/truncated.json" --tables small --small-orders 1

echo "$cases bad-input cases, $failures failed"
[ "$failures" -eq 0 ]
