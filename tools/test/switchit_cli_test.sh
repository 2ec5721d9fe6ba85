#!/usr/bin/env bash
# switchit's command line: --help, bad arguments exit 2 naming the problem (before anything
# moves), the demo operates the simulated panel's default sequence with every step done, and a
# panel annotated in a database on a written reference capture is operated from it.
set -uo pipefail
source "${BASH_SOURCE[0]%/*}/cli_expect.sh" || { echo "FAIL: cli_expect.sh not found" >&2; exit 1; }
tool="$1"
tmp="$TEST_TMPDIR"
grep -q "Exit status" <<<"$("$tool" --help)" || fail "--help does not document the exit status"
expect_2 hardware "only --sim" "$tool" --demo
expect_2 what "give --demo" "$tool" --sim
expect_2 goal "unknown goal 'up'" "$tool" --sim --demo --press lamp:up
expect_2 tip "cylinder" "$tool" --sim --demo --tip spoon
expect_2 button "no button 'door'" "$tool" --sim --demo --press lamp,door
expect_2 stateless "has no state" "$tool" --sim --demo --press bell:on

"$tool" --sim --demo > "$tmp/demo.out" 2> "$tmp/demo.err" || fail "the demo exited $?: $(cat "$tmp/demo.out" "$tmp/demo.err")"
grep -qF "5 of 5 steps done" "$tmp/demo.out" || fail "the demo did not do every step: $(cat "$tmp/demo.out")"
for needle in "step 2 lamp:on      read off -> on   simulator on" "step 5 lamp:off     read on  -> off  simulator off"; do
  grep -qF "$needle" "$tmp/demo.out" || fail "demo output lacks '$needle': $(cat "$tmp/demo.out")"
done

"$tool" --sim --write-reference "$tmp/ref" --db "$tmp/panels.sqlite" --panel wall > "$tmp/ref.out" 2>&1 ||
  fail "--write-reference exited $?: $(cat "$tmp/ref.out")"
for f in camera.json colour/000000.png depth/000000.png; do
  [ -s "$tmp/ref/$f" ] || fail "--write-reference did not write $f"
done
expect_2 panel "no panel 'nope'.*wall" "$tool" --sim --db "$tmp/panels.sqlite" --panel nope --press lamp
expect_2 camera "another camera" "$tool" --sim --db "$tmp/panels.sqlite" --panel wall --reference "$tmp/ref" \
  --width 320 --press lamp
"$tool" --sim --db "$tmp/panels.sqlite" --panel wall --reference "$tmp/ref" --press lamp:on,lamp:on > "$tmp/db.out" 2>&1 ||
  fail "operating the database's panel exited $?: $(cat "$tmp/db.out")"
grep -qF "2 of 2 steps done" "$tmp/db.out" || fail "the database's panel was not operated: $(cat "$tmp/db.out")"
grep -qE "^step 2 lamp:on .* still " "$tmp/db.out" || fail "a lamp already on was pressed again: $(cat "$tmp/db.out")"
echo PASS
