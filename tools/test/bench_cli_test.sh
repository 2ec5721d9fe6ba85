#!/usr/bin/env bash
# The bench binaries' command lines: --help documents the exit status, bad inputs exit 2 with
# a message naming what is wrong (the benches themselves are run by hand, optimised).
set -uo pipefail
source "${BASH_SOURCE[0]%/*}/cli_expect.sh" || { echo "FAIL: cli_expect.sh not found" >&2; exit 1; }
bench_execution="$1"
bench_grasps="$2"
bench_offline="$3"
bench_robustness="$4"
tmp="$TEST_TMPDIR"

for b in "$bench_execution" "$bench_grasps" "$bench_offline" "$bench_robustness"; do
  grep -q "Exit status" <<<"$("$b" --help)" || fail "$b --help does not document the exit status"
done
expect_2 grasps_container "NOPE" "$bench_grasps" --container NOPE
expect_2 grasps_radius "min_curvature_radius_m" "$bench_grasps" --min-radius -1
expect_2 exec_cup "strict or compliant" "$bench_execution" --cup soft --orders 1
expect_2 exec_items "--items" "$bench_execution" --items 5-3 --orders 1
expect_2 exec_budget "verify_item_budget" "$bench_execution" --physics --physics-budget 0 --orders 1
expect_2 exec_gap "check-contact-gap" "$bench_execution" --check-contact-gap 0 --orders 1
expect_2 exec_policy "place, defer or require" "$bench_execution" --physics --physics-unverified maybe --orders 1
expect_2 exec_offset "--physics-offset" "$bench_execution" --physics --physics-offset -0.001 --orders 1
expect_2 exec_restarts "failed_first_restarts" "$bench_execution" --restarts -1 --orders 1
expect_2 offline_restarts "failed_first_restarts" "$bench_offline" --restarts -1 --orders 1
expect_2 robust_restarts "failed_first_restarts" "$bench_robustness" --restarts -1 --orders 1
expect_2 offline_gap "contact_gap_m" "$bench_offline" --contact-gap -1 --orders 1
expect_2 offline_cup "strict or compliant" "$bench_offline" --cup soft --orders 1
expect_2 robust_variant "V1, V2, V3 or V4" "$bench_robustness" --variants V1,V5 --orders 1
expect_2 robust_scale "--scales" "$bench_robustness" --scales 0,-1 --orders 1
expect_2 robust_container "NOPE" "$bench_robustness" --container NOPE --orders 1
echo "bench CLIs: all checks passed"
