#!/usr/bin/env bash
# Runs every fuzz target under libFuzzer (ASan + UBSan) for SECONDS each (default 900) and
# prints, per target, the CPU seconds, executions and findings. Each target fuzzes a
# scratch copy of its checked-in corpus; crashes, leaks, timeouts and out-of-memory inputs
# are copied to $OUT/findings/<target>/ to be minimised and checked in under the target's
# corpus (they then become its _regression test).
#
#   tools/fuzz/run.sh [SECONDS] [TARGET ...]      OUT=/tmp/packbot-fuzz by default
set -euo pipefail
cd "$(dirname "$0")/../.."
root="$PWD"
seconds="${1:-900}"
shift || true
out="${OUT:-/tmp/packbot-fuzz}"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(//geometry/fuzz:mesh_obj_fuzzer //geometry/fuzz:mesh_stl_fuzzer //geometry/fuzz:mesh_ply_fuzzer
           //geometry/fuzz:mesh_off_fuzzer //geometry/fuzz:mesh_gltf_fuzzer //geometry/fuzz:mesh_glb_fuzzer
           //packing/fuzz:plan_fuzzer //packing/fuzz:items_fuzzer //packing/fuzz:containers_fuzzer
           //nondeterministic/fuzz:certificate_fuzzer //nondeterministic/fuzz:policy_fuzzer)
fi
bazel build --config=fuzz "${targets[@]}"
bin="$(bazel info --config=fuzz bazel-bin)"
mkdir -p "$out"
printf "%-22s %10s %12s %9s  %s\n" target cpu_s executions findings corpus
for t in "${targets[@]}"; do
  pkg="${t#//}"; pkg="${pkg%%:*}"; name="${t##*:}"
  case "$name" in
    mesh_*_fuzzer) fmt="${name#mesh_}"; fmt="${fmt%_fuzzer}"; seeds="$pkg/corpus/$fmt" ;;
    *) seeds="$pkg/corpus/${name%_fuzzer}" ;;
  esac
  work="$out/corpus/$name"; found="$out/findings/$name"; log="$out/$name.log"
  mkdir -p "$work" "$found"
  cp -n "$seeds"/* "$work"/ 2>/dev/null || true
  # One process at a time (CPU time = wall time); after a finding libFuzzer stops, so it is
  # restarted on the grown corpus until the time is used up.
  : > "$log"
  execs=0
  began=$SECONDS
  while [ $((SECONDS - began)) -lt "$seconds" ]; do
    left=$((seconds - (SECONDS - began)))
    ( LSAN_OPTIONS="suppressions=$root/tools/fuzz/lsan.supp" && export LSAN_OPTIONS && cd "$found" && \
        timeout $((left + 120)) "$bin/$pkg/$name" "$work" -max_total_time="$left" \
        -max_len=262144 -rss_limit_mb=3000 -timeout=20 -print_final_stats=1 \
        -artifact_prefix="$found/" >> "$log" 2>&1 ) || true
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    execs=$((execs + ${n:-0}))
    sed -i 's/^stat::number_of_executed_units:/counted_units:/' "$log"
  done
  printf "%-22s %10s %12s %9s  %s\n" "$name" "$((SECONDS - began))" "$execs" "$(ls "$found" | wc -l)" "$(ls "$work" | wc -l)"
done
echo "logs and findings in $out"
