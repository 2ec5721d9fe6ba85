#!/usr/bin/env bash
# End-to-end test of inhandgen: a small recording is written with every file a recording
# holds, the same seed writes the same bytes, bad flags and unknown items fail clearly.
set -euo pipefail
inhandgen="$1"
out="${TEST_TMPDIR}/inhandgen"
mkdir -p "$out"

fail() { echo "FAIL: $*" >&2; exit 1; }

"$inhandgen" --help | grep -qF -- "--frames" || fail "--help does not list --frames"
"$inhandgen" --list > "$out/list.txt" || fail "--list exited $?"
[ "$(wc -l < "$out/list.txt")" -eq 13 ] || fail "--list: expected the 13 default sequences"
grep -qF ycb_012_strawberry "$out/list.txt" || fail "--list lacks the strawberry"

"$inhandgen" --out "$out/a" --frames 200 --width 64 --threads 2 > "$out/a.txt" 2> "$out/a.err" ||
  fail "generation exited $?: $(cat "$out/a.err")"
grep -qF "wrote 200 frames of ycb_005_tomato_soup_can (2 regrasps" "$out/a.txt" || fail "summary: $(cat "$out/a.txt")"
for f in camera.json ground_truth.json colour/000000.png depth/000199.png mask/000123.png; do
  [ -s "$out/a/$f" ] || fail "$f not written"
done
[ "$(ls "$out/a/colour" | wc -l)" -eq 200 ] || fail "expected 200 colour frames"
grep -qF '"format": "packbot-camera/1"' "$out/a/camera.json" || fail "camera.json format"
grep -qF '"regrasps": 2' "$out/a/ground_truth.json" || fail "ground truth lacks the regrasps"
grep -qF '"handover": true' "$out/a/ground_truth.json" || fail "ground truth has no handover frames"

# Deterministic: the same arguments give byte-identical frames (one thread this time).
"$inhandgen" --out "$out/b" --frames 200 --width 64 --threads 1 > /dev/null 2>&1 || fail "second run exited $?"
cmp -s "$out/a/colour/000150.png" "$out/b/colour/000150.png" || fail "colour frame 150 differs between runs"
cmp -s "$out/a/depth/000150.png" "$out/b/depth/000150.png" || fail "depth frame 150 differs between runs"
cmp -s "$out/a/ground_truth.json" "$out/b/ground_truth.json" || fail "ground truth differs between runs"

expect_exit() {
  local want="$1" needle="$2"; shift 2
  set +e
  "$@" > "$out/err.txt" 2>&1; local code=$?
  set -e
  [ "$code" -eq "$want" ] || fail "$*: expected exit $want, got $code: $(cat "$out/err.txt")"
  grep -qF -- "$needle" "$out/err.txt" || fail "$*: message lacks '$needle': $(cat "$out/err.txt")"
}
expect_exit 2 "give --out" "$inhandgen"
expect_exit 2 "already holds a recording" "$inhandgen" --out "$out/a" --frames 200 --width 64
# --force replaces it: a shorter recording leaves no frame of the old one behind.
"$inhandgen" --out "$out/a" --frames 190 --width 64 --force > /dev/null 2>&1 || fail "--force exited $?"
[ "$(ls "$out/a/colour" | wc -l)" -eq 190 ] || fail "--force left old frames behind"
[ ! -e "$out/a/mask/000195.png" ] || fail "--force left an old mask behind"
expect_exit 2 "--frames must be >= 2" "$inhandgen" --out "$out/d" --frames 0
expect_exit 2 "ycb_005_tomato_soup" "$inhandgen" --out "$out/c" --item ycb_005_tomato_soup
expect_exit 2 "at least 30 frames" "$inhandgen" --out "$out/c" --frames 50 --width 64
expect_exit 2 "multiple of 4" "$inhandgen" --out "$out/c" --width 30
echo PASS
