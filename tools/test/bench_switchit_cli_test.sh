#!/usr/bin/env bash
# bench_switchit's command line: --help, bad arguments exit 2 naming the problem, a tiny
# localisation run (2 trials at 320 px) prints both conditions with every trial counted, and a
# one-panel operation run prints its table with the four switches counted, and a two-push
# accuracy run prints its figures and writes its histogram.
set -uo pipefail
source "${BASH_SOURCE[0]%/*}/cli_expect.sh" || { echo "FAIL: cli_expect.sh not found" >&2; exit 1; }
bench="$1"
tmp="$TEST_TMPDIR"
grep -q "Exit status" <<<"$("$bench" --help)" || fail "--help does not document the exit status"
expect_2 trials "trials must be >= 1" "$bench" --trials 0
expect_2 width "multiple of 4" "$bench" --width 30
expect_2 distance "camera_distance_m" "$bench" --distance-m 0.05
expect_2 study "--study must be" "$bench" --study everything
"$bench" --trials 2 --width 320 > "$tmp/run.out" 2> "$tmp/run.err" || fail "tiny run exited $?: $(cat "$tmp/run.err")"
for needle in "static  trials   2  tag found   2" "moved   trials   2  tag found   2" "tag + ICP" "seed max"; do
  grep -qF "$needle" "$tmp/run.out" || fail "output lacks '$needle': $(cat "$tmp/run.out")"
done
"$bench" --study operation --trials 1 --width 480 > "$tmp/op.out" 2> "$tmp/op.err" ||
  fail "operation run exited $?: $(cat "$tmp/op.err")"
for needle in "bench_switchit: operation, 1 panels" "push (latching, LED)" "toggle" "rocker" "localisations"; do
  grep -qF "$needle" "$tmp/op.out" || fail "operation output lacks '$needle': $(cat "$tmp/op.out")"
done
grep -qE "^all +4 " "$tmp/op.out" || fail "the operation table does not count four attempts: $(cat "$tmp/op.out")"
grep -qF "tag found" "$tmp/op.out" && fail "--study operation ran the localisation study too"
"$bench" --study push --pushes 2 --width 480 --histogram "$tmp/hist.png" > "$tmp/push.out" 2> "$tmp/push.err" ||
  fail "push run exited $?: $(cat "$tmp/push.err")"
for needle in "bench_switchit: push accuracy, 2 pushes" "calibration residual" "pushes 2, reached" "tip to button"; do
  grep -qF "$needle" "$tmp/push.out" || fail "push output lacks '$needle': $(cat "$tmp/push.out")"
done
[ -s "$tmp/hist.png" ] || fail "--histogram wrote nothing"
expect_2 histogram "histogram" "$bench" --study push --histogram /nonexistent/dir/h.png
echo PASS
