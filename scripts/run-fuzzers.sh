#!/usr/bin/env bash
# Runs every fuzz target of a build made with -DENTROPIC_FUZZ=ON for SECONDS each, over seed
# corpora taken from scenes/ and test/ (and kept in BUILD/corpus/ between runs), with the
# format's dictionary; stops at the first crash, hang (over 1 s for one input) or
# out-of-memory (over 2 GB). Prints one line per target with its executions.
# Usage: scripts/run-fuzzers.sh BUILD SECONDS
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
seconds="$2"

seed() {  # seed TARGET EXTENSION...
  local dir="$build/corpus/$1"
  shift
  mkdir -p "$dir"
  for ext in "$@"; do
    find "$root/scenes" "$root/test" -name "*.$ext" -size -200k -exec cp -n {} "$dir/" \;
  done
}
seed pbrt_parser pbrt
seed mgf_reader mgf
seed ply_reader ply
seed image_reader png exr hdr pfm
seed diff_metrics exr

export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
for target in pbrt_parser mgf_reader ply_reader image_reader diff_metrics; do
  dict=()
  case "$target" in
    pbrt_parser) dict=(-dict="$root/fuzz/pbrt.dict") ;;
    mgf_reader) dict=(-dict="$root/fuzz/mgf.dict") ;;
    ply_reader) dict=(-dict="$root/fuzz/ply.dict") ;;
  esac
  log="$build/fuzz_$target.log"
  "$build/fuzz_$target" "$build/corpus/$target" "${dict[@]}" -max_total_time="$seconds" \
    -timeout=1 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/$target-" \
    > "$log" 2>&1 || { tail -40 "$log"; echo "fuzz_$target: FAILED (log: $log)"; exit 1; }
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz_$target: $runs executions in $seconds s, no crash, hang or out-of-memory"
done
