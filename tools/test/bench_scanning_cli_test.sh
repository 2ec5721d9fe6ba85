#!/usr/bin/env bash
# bench_scanning's command line: --help, bad arguments exit 2 naming the problem, and a tiny
# run (one 6-frame sub-sequence at 64 x 48) prints the table with every method.
set -uo pipefail
source "${BASH_SOURCE[0]%/*}/cli_expect.sh" || { echo "FAIL: cli_expect.sh not found" >&2; exit 1; }
bench="$1"
tmp="$TEST_TMPDIR"
grep -q "Exit status" <<<"$("$bench" --help)" || fail "--help does not document the exit status"
expect_2 method "unknown method 'osvos'" "$bench" --methods backflow,osvos
expect_2 sequence "not a default sequence" "$bench" --sequences ycb_999_nothing
expect_2 width "multiple of 4" "$bench" --width 30
"$bench" --sequences ycb_012_strawberry --width 64 --length 6 --max-subsequences 1 --threads 1 \
    --png "$tmp/iou.png" > "$tmp/run.out" 2> "$tmp/run.err" || fail "tiny run exited $?: $(cat "$tmp/run.err")"
for needle in "Table 4.1 protocol: 1 sequences, 1 sub-sequences of 6 frames" "ycb_012_strawberry" \
              "overall (all frames)" "frames per second" "failed sub-sequences:  backflow 0 of 1"; do
  grep -qF "$needle" "$tmp/run.out" || fail "output lacks '$needle': $(cat "$tmp/run.out")"
done
head -c 4 "$tmp/iou.png" | grep -q PNG || fail "--png wrote no PNG"
echo PASS
