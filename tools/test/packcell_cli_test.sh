#!/usr/bin/env bash
# packcell's command line: --help, hardware mode and bad input refused with exit 2, a one-item
# order run end to end in simulation (perception, transfer, execution) that journals one
# line and prints the summary read back from the journal, a resumed run that adds nothing, and
# a journal that already holds orders refused without --resume, and a pick driven through the
# drivers against the fake UR controller and EPick.
set -uo pipefail
source "${BASH_SOURCE[0]%/*}/cli_expect.sh" || { echo "FAIL: cli_expect.sh not found" >&2; exit 1; }
packcell="$1"
tmp="$TEST_TMPDIR"
grep -q "Exit status" <<<"$("$packcell" --help)" || fail "--help does not document the exit status"
expect_2 hardware "hardware mode is not available" "$packcell" --robot 10.0.0.2 --journal "$tmp/j.jsonl"
expect_2 journal "give --journal" "$packcell" --sim
expect_2 strategy "V5" "$packcell" --sim --journal "$tmp/j.jsonl" --strategy V5
expect_2 item "no_such_item" "$packcell" --sim --journal "$tmp/j.jsonl" --order no_such_item
journal="$tmp/run.jsonl"
"$packcell" --sim --journal "$journal" --order ycb_005_tomato_soup_can --training-scenes 4 --strategy V1 \
  > "$tmp/run.out" 2> "$tmp/run.err" || fail "one-item run exited $?: $(cat "$tmp/run.err")"
[ "$(wc -l < "$journal")" -eq 1 ] || fail "the journal holds $(wc -l < "$journal") lines, expected 1"
grep -q '"order":0' "$journal" || fail "the journal line is not order 0: $(cat "$journal")"
grep -q '"picks":\[{' "$journal" || fail "the journal records no pick: $(cat "$journal")"
grep -qF "1 orders" "$tmp/run.out" || fail "no summary: $(cat "$tmp/run.out")"
grep -qF "picks 1:" "$tmp/run.out" || fail "the summary does not count the pick: $(cat "$tmp/run.out")"
"$packcell" --sim --journal "$journal" --order ycb_005_tomato_soup_can --training-scenes 4 --strategy V1 --resume \
  > "$tmp/resume.out" 2> "$tmp/resume.err" || fail "resumed run exited $?: $(cat "$tmp/resume.err")"
[ "$(wc -l < "$journal")" -eq 1 ] || fail "the resumed run ran a journaled order again"
expect_2 existing "--resume" "$packcell" --sim --journal "$journal" --order ycb_005_tomato_soup_can
# The pick driven through the UR and EPick drivers against their fakes.
"$packcell" --sim --drivers --journal "$tmp/drivers.jsonl" --order ycb_005_tomato_soup_can --training-scenes 4 \
  --strategy V1 > "$tmp/drivers.out" 2> "$tmp/drivers.err" || fail "--drivers run exited $?: $(cat "$tmp/drivers.err")"
grep -qF "drivers connected" "$tmp/drivers.err" || fail "--drivers did not connect the drivers: $(cat "$tmp/drivers.err")"
if grep -q '"identified_as":"ycb_005_tomato_soup_can"' "$tmp/drivers.jsonl"; then
  grep -qF "picks driven through the drivers 1" "$tmp/drivers.out" ||
    grep -qE '"failure":"(arm|gripper):' "$tmp/drivers.jsonl" ||
    fail "an identified pick was neither driven nor failed at the arm or gripper: $(cat "$tmp/drivers.jsonl")"
fi
echo PASS
