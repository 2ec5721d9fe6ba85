#!/usr/bin/env bash
# bench_scanning's command line: --help, bad arguments exit 2 naming the problem, and a tiny
# run (one 6-frame sub-sequence at 64 x 48) prints the table with every method.
set -uo pipefail
bench="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp="$TEST_TMPDIR"
grep -q "Exit status" <<<"$("$bench" --help)" || fail "--help does not document the exit status"
expect_2() {  # expect_2 NAME PATTERN CMD...
  local name="$1" pattern="$2"; shift 2
  "$@" > "$tmp/$name.out" 2> "$tmp/$name.err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2"
  grep -q -- "$pattern" "$tmp/$name.err" || fail "$name: message lacks '$pattern': $(cat "$tmp/$name.err")"
}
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
