#!/usr/bin/env bash
# End-to-end test of scan: --demo renders a short synthetic recording, segments it with
# BackFlow, reconstructs a closed mesh that meshinfo accepts and an items.json that pack's
# loader accepts; a recording scan with the recording's own masks works too; bad input fails
# with exit 2 and a message naming the problem.
set -euo pipefail
scan="$1"
meshinfo="$2"
out="${TEST_TMPDIR}/scan"
mkdir -p "$out"

fail() { echo "FAIL: $*" >&2; exit 1; }

"$scan" --help | grep -qF -- "--demo" || fail "--help does not list --demo"

# 40 frames (a second of turning) show the box from one side: the surface may come out open,
# which scan reports with exit 1 (pack would refuse the mesh); a full sequence closes it
# (reconstruction/test:scan_test checks that on exact masks). Anything else is a failure.
set +e
"$scan" --demo --item ycb_003_cracker_box --width 320 --max-frames 40 --out "$out/box.ply" \
  > "$out/demo.txt" 2> "$out/demo.err"; code=$?
set -e
case "$code" in
  0) grep -qF "(closed)" "$out/demo.txt" || fail "exit 0 with an open mesh: $(cat "$out/demo.txt")" ;;
  1) grep -qF "the surface is not closed" "$out/demo.err" || fail "exit 1 without the reason: $(tail -5 "$out/demo.err")" ;;
  *) fail "demo exited $code: $(tail -5 "$out/demo.err")" ;;
esac
grep -qF "scanned 40 frames" "$out/demo.txt" || fail "demo summary: $(cat "$out/demo.txt")"
grep -qF "error against the true mesh" "$out/demo.txt" || fail "demo prints no error against the truth"
grep -qE "fused cloud max [0-9.]+ mean 0\.0[0-4]" "$out/demo.txt" ||
  fail "the fused cloud is not within 5 % of the box's diagonal: $(grep error "$out/demo.txt")"
for f in box.ply box.items.json box_sheet.png box_masks/000000.png box_masks/000039.png box_recording/camera.json; do
  [ -s "$out/$f" ] || fail "$f not written"
done
grep -qF '"mass_kg": 0.411' "$out/box.items.json" || fail "items.json lacks the library mass: $(cat "$out/box.items.json")"
"$meshinfo" "$out/box.ply" > "$out/meshinfo.txt" 2>&1 || [ "$code" -eq 1 ] ||
  fail "meshinfo refused the closed mesh: $(cat "$out/meshinfo.txt")"
grep -qF "faces" "$out/meshinfo.txt" || fail "meshinfo could not read the mesh: $(cat "$out/meshinfo.txt")"

# The same recording scanned with its own (exact) masks, no entry without --mass-kg.
set +e
"$scan" "$out/box_recording" --masks-from recorded --out "$out/truth.obj" > "$out/truth.txt" 2> "$out/truth.err"; code=$?
set -e
[ "$code" -le 1 ] || fail "recorded-mask scan exited $code: $(tail -5 "$out/truth.err")"
[ -s "$out/truth.obj" ] || fail "truth.obj not written"
[ ! -e "$out/truth.items.json" ] || fail "an items.json was written without --mass-kg"

# Bad input.
set +e
"$scan" "$out/nothing_here" --out "$out/x.ply" > /dev/null 2> "$out/missing.err"; code=$?
set -e
[ "$code" -eq 2 ] || fail "a missing recording exited $code, not 2"
grep -qF "camera.json" "$out/missing.err" || fail "missing recording: $(cat "$out/missing.err")"
set +e
"$scan" "$out/box_recording" --out "$out/x.stl" > /dev/null 2> "$out/ext.err"; code=$?
set -e
[ "$code" -eq 2 ] || fail "--out x.stl exited $code, not 2"
mkdir -p "$out/empty/mask"
cp "$out/box_recording/camera.json" "$out/empty/"
mkdir -p "$out/empty/colour" "$out/empty/depth"
for i in 000000 000001; do
  cp "$out/box_recording/colour/$i.png" "$out/empty/colour/"
  cp "$out/box_recording/depth/$i.png" "$out/empty/depth/"
done
set +e
"$scan" "$out/empty" --out "$out/y.ply" > /dev/null 2> "$out/nomask.err"; code=$?
set -e
[ "$code" -eq 2 ] || fail "a recording without a first mask exited $code, not 2"
grep -qF "mask/000000.png" "$out/nomask.err" || fail "no first mask: $(cat "$out/nomask.err")"
echo PASS
