#!/usr/bin/env bash
# End-to-end test of the meshinfo command line: good mesh, invalid mesh, unreadable file,
# bad flags, --help.
set -euo pipefail
meshinfo="$1"
sample="$2"
bad_dir="$3"
out="${TEST_TMPDIR}/meshinfo"
mkdir -p "$out"

fail() { echo "FAIL: $*" >&2; exit 1; }

# A valid sample: exit 0, report sections, both PNGs written.
"$meshinfo" "$sample" --png-dir "$out" > "$out/stdout.txt" || fail "sample mesh exited $?"
for section in "== validation ==" "closed 2-manifold: yes" "== mass properties" \
               "== convex hull ==" "== stable poses" "H_t:" "H_b:"; do
  grep -qF "$section" "$out/stdout.txt" || fail "missing '$section' in output"
done
for png in "$out/bowl_top.png" "$out/bowl_bottom.png"; do
  [ -s "$png" ] || fail "$png not written"
  head -c 4 "$png" | grep -q PNG || fail "$png is not a PNG"
done

# The simulator's shapes of the bowl: HACD alone fills its hollow (most rays from above
# meet a piece far above the bowl's floor); auto keeps fewer of them proud.
proud_from_above() { sed -n 's/.*-z *\([0-9.]*\) %.*/\1/p' "$1"; }
"$meshinfo" "$sample" --no-png --sim-shapes --cache-dir "$out/hulls" --method hacd > "$out/hacd.txt" ||
  fail "--sim-shapes --method hacd exited $?"
"$meshinfo" "$sample" --no-png --sim-shapes --cache-dir "$out/hulls" > "$out/auto.txt" || fail "--sim-shapes exited $?"
grep -qF "== simulator shapes (auto) ==" "$out/auto.txt" || fail "missing the simulator shapes section"
hacd_proud=$(proud_from_above "$out/hacd.txt")
auto_proud=$(proud_from_above "$out/auto.txt")
[ -n "$hacd_proud" ] && [ -n "$auto_proud" ] || fail "no proud fractions printed"
awk -v h="$hacd_proud" -v a="$auto_proud" 'BEGIN { exit !(h > 50 && a < h / 2) }' ||
  fail "bowl from above: hacd $hacd_proud %, auto $auto_proud % (expected hacd > 50, auto < half)"
ls "$out/hulls"/*.hulls > /dev/null 2>&1 || fail "no decomposition cached in --cache-dir"
set +e
"$meshinfo" "$sample" --no-png --sim-shapes --method vhacd > "$out/method.txt" 2>&1; code=$?
set -e
[ "$code" -eq 2 ] || fail "unknown --method: expected exit 2, got $code"
grep -q "choose hacd or auto" "$out/method.txt" || fail "unknown --method: choices not named"

# A 108-unit cube (a CAD export in millimetres) read as metres: refused at once with the
# unit to use, and item-sized with --unit mm.
cat > "$out/cube108.obj" <<'OBJ'
v 0 0 0
v 108 0 0
v 108 108 0
v 0 108 0
v 0 0 108
v 108 0 108
v 108 108 108
v 0 108 108
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
OBJ
set +e
"$meshinfo" "$out/cube108.obj" --no-png > "$out/big.txt" 2>&1; code=$?
set -e
[ "$code" -eq 2 ] || fail "108 m cube: expected exit 2, got $code"
grep -q "use --unit mm" "$out/big.txt" || fail "108 m cube: the message does not suggest --unit mm"
"$meshinfo" "$out/cube108.obj" --no-png --unit mm > "$out/mm.txt" || fail "--unit mm exited $?"
grep -qF "size [0.108000, 0.108000, 0.108000] m" "$out/mm.txt" || fail "--unit mm: not 0.108 m across"
"$meshinfo" "$out/cube108.obj" --no-png --max-extent-m 200 > /dev/null || fail "--max-extent-m 200 exited $?"
set +e
"$meshinfo" "$out/cube108.obj" --no-png --unit furlong > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad --unit"
"$meshinfo" "$out/cube108.obj" --no-png --unit mm --scale 0.001 > /dev/null 2>&1; [ $? -eq 2 ] || fail "--unit with --scale"
set -e

# An open mesh: exit 1 with the problem named.
set +e
"$meshinfo" "$bad_dir/open_box.obj" --no-png > "$out/open.txt" 2>&1
code=$?
set -e
[ "$code" -eq 1 ] || fail "open mesh: expected exit 1, got $code"
grep -q "surface is open" "$out/open.txt" || fail "open mesh: problem not named"

grep -qF "left a hole of 4 edges, 1.41e+03 mm across, open" "$out/open.txt" ||
  fail "open mesh: the hole left open is not described"

# Repair on load: an inside-out mesh is turned outwards and inspected (exit 0); --strict
# inspects it as loaded and refuses it (exit 1); a larger --max-hole-m closes the open box.
"$meshinfo" "$bad_dir/flipped.obj" --no-png > "$out/flipped.txt" || fail "flipped mesh: repair did not make it usable"
grep -qF "reversed the vertex order of" "$out/flipped.txt" || fail "flipped mesh: the repair is not listed"
grep -qF "== mass properties" "$out/flipped.txt" || fail "flipped mesh: no mass properties after repair"
set +e
"$meshinfo" "$bad_dir/flipped.obj" --no-png --strict > "$out/strict.txt" 2>&1; code=$?
set -e
[ "$code" -eq 1 ] || fail "flipped mesh with --strict: expected exit 1, got $code"
grep -q "== repair ==" "$out/strict.txt" && fail "--strict still repaired"
"$meshinfo" "$bad_dir/open_box.obj" --no-png --max-hole-m 2 > "$out/filled.txt" || fail "--max-hole-m 2: open box not closed"
grep -qF "filled 1 hole" "$out/filled.txt" || fail "--max-hole-m 2: the filled hole is not listed"
grep -qF "== self-intersections ==" "$out/filled.txt" || fail "no self-intersection section"
set +e
"$meshinfo" "$sample" --no-png --max-hole-m -1 > /dev/null 2>&1; [ $? -eq 2 ] || fail "negative --max-hole-m"
set -e

# Unreadable files and bad flags: exit 2 with a message naming the file.
for f in empty.obj garbage.stl truncated.stl text_not_mesh.ply does_not_exist.obj; do
  set +e
  "$meshinfo" "$bad_dir/$f" --no-png > "$out/bad.txt" 2>&1
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "$f: expected exit 2, got $code"
  grep -q "$f" "$out/bad.txt" || fail "$f: message does not name the file"
done
set +e
"$meshinfo" "$sample" --resolution-m -1 > /dev/null 2>&1; [ $? -eq 2 ] || fail "bad flag value"
"$meshinfo" --no-such-flag > /dev/null 2>&1; [ $? -eq 2 ] || fail "unknown flag"
set -e
grep -q "Exit status" <<<"$("$meshinfo" --help)" || fail "--help does not explain exit codes"
echo "meshinfo CLI: all checks passed"
