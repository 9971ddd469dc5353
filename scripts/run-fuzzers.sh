#!/usr/bin/env bash
# Runs every fuzz target of a build made with -DENTROPIC_FUZZ=ON for SECONDS each (or until RUNS
# executions, when RUNS is given and not 0), over seed corpora taken from scenes/ and test/ (and
# kept in BUILD/corpus/ between runs), with the format's dictionary; stops at the first crash,
# hang (over 1 s for one input) or out-of-memory (over 2 GB). libFuzzer first runs every seed
# once, so each run also replays all the files the corpora hold. Prints one line per target
# with its executions. TARGETS (space-separated names, default all) picks targets; FUZZ_SEED
# (default 0: a new random seed each run) fixes libFuzzer's seed, so that a run can be repeated
# with the same inputs. FUZZ_DETECT_LEAKS=0 turns libFuzzer's leak detection off: for long
# campaigns of fuzz_image_reader, where OpenImageIO 2.4 leaks the error message of every reader
# that fails (the library leak fuzz/lsan.supp suppresses), so that nearly every input is followed
# by a full LeakSanitizer scan (about 2,000 inputs a second without it, 400 with).
# Usage: scripts/run-fuzzers.sh BUILD SECONDS [RUNS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
seconds="$2"
runs=-1  # libFuzzer's "no limit"
if [ "${3:-0}" != 0 ]; then runs="$3"; fi

# A corpus file's name: its path under the checkout, so that the many scene.pbrt stay apart.
corpus_name() { local path="${1#"$root"/}"; echo "${path//\//_}"; }

seed() {  # seed TARGET EXTENSION...
  local dir="$build/corpus/$1"
  shift
  mkdir -p "$dir"
  local file
  for ext in "$@"; do
    while IFS= read -r -d '' file; do
      cp -n "$file" "$dir/$(corpus_name "$file")"
    done < <(find "$root/scenes" "$root/test" -name "*.$ext" -size -200k -print0)
  done
}
targets="${TARGETS:-pbrt_parser mgf_reader ply_reader image_reader diff_metrics}"
# Whether TARGET runs this time: only its corpus is seeded (CI calls the script once per group).
wanted() { case " $targets " in *" $1 "*) return 0 ;; esac; return 1; }

if wanted pbrt_parser; then seed pbrt_parser pbrt; fi
if wanted mgf_reader; then seed mgf_reader mgf; fi
if wanted ply_reader; then seed ply_reader ply; fi
# fuzz_image_reader takes its extension from the first byte (an index into its list). Its seeds
# are small files (fuzz/seeds/image has one per format and encoding): decoding a 200-kilobyte
# reference image under the sanitizers takes tens of milliseconds an input.
seed_images() {
  local dir="$build/corpus/image_reader" index=0 file
  mkdir -p "$dir"
  for ext in png exr hdr pfm tga ppm jpg; do
    while IFS= read -r -d '' file; do
      local copy="$dir/$(corpus_name "$file")"
      [ -e "$copy" ] || { printf "\\$(printf %03o "$index")"; cat "$file"; } > "$copy"
    done < <(find "$root/fuzz/seeds" "$root/scenes" "$root/test" -name "*.$ext" -size -16k -print0)
    index=$((index + 1))
  done
}
if wanted image_reader; then seed_images; fi
if wanted diff_metrics; then seed diff_metrics exr; fi

export LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
for target in $targets; do
  dict=()
  case "$target" in
    pbrt_parser) dict=(-dict="$root/fuzz/pbrt.dict") ;;
    mgf_reader) dict=(-dict="$root/fuzz/mgf.dict") ;;
    ply_reader) dict=(-dict="$root/fuzz/ply.dict") ;;
  esac
  log="$build/fuzz_$target.log"
  "$build/fuzz_$target" "$build/corpus/$target" "${dict[@]}" -max_total_time="$seconds" \
    -runs="$runs" -seed="${FUZZ_SEED:-0}" -detect_leaks="${FUZZ_DETECT_LEAKS:-1}" -timeout=1 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/$target-" \
    > "$log" 2>&1 || { tail -40 "$log"; echo "fuzz_$target: FAILED (log: $log)"; exit 1; }
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  time=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log")
  echo "fuzz_$target: $executions executions in ${time:-$seconds} s, no crash, hang or out-of-memory"
done
