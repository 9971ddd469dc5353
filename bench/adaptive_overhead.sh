#!/usr/bin/env bash
# The adaptive sampler's cost per sample against uniform sobol at equal total samples, as
# bench/criteria.sh's scenes are rendered there (60 spp on average): uniform sobol, the
# display preset and the cycles preset, one thread, back to back and REPEAT times in turn, so
# that whatever else runs on the machine weighs on all three alike. Prints one JSON object per
# line: scene, set-up, the least CPU seconds (user + system) over the repetitions, and its
# throughput against uniform's (uniform's least time over its own).
# Usage: bench/adaptive_overhead.sh [path/to/entropic]   (default: build/entropic; REPEAT=3)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/entropic}"
repeat="${REPEAT:-3}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# cpu_seconds FLAGS...: the CPU time of one render.
cpu_seconds() {
  /usr/bin/time -f "%U %S" -o "$tmp/time" "$bin" render "$@" --nthreads 1 --quiet \
    --outfile "$tmp/out.exr" > /dev/null 2>&1
  awk '{print $1 + $2}' "$tmp/time"
}

for scene in thesis-rt cornell-box office; do
  case "$scene" in
    thesis-rt) args=("$root/scenes/thesis-rt/scene.pbrt") ;;
    cornell-box) args=("$root/scenes/cornell-box/scene.pbrt" --resolution 128 128) ;;
    office) args=("$root/scenes/office/view1.pbrt" --resolution 128 96) ;;
  esac
  declare -A least=()
  for ((r = 0; r < repeat; ++r)); do
    for setup in uniform display cycles; do
      case "$setup" in
        uniform) flags=(--sampler sobol) ;;
        display) flags=(--sampler adaptive) ;;
        cycles) flags=(--sampler adaptive --param "string preset" cycles) ;;
      esac
      t=$(cpu_seconds "${args[@]}" --spp 60 "${flags[@]}")
      if [ -z "${least[$setup]:-}" ] || awk -v a="$t" -v b="${least[$setup]}" 'BEGIN { exit !(a < b) }'; then
        least[$setup]=$t
      fi
    done
  done
  for setup in uniform display cycles; do
    awk -v s="$scene" -v u="$setup" -v t="${least[$setup]}" -v base="${least[uniform]}" \
      'BEGIN { printf "{\"scene\": \"%s\", \"setup\": \"%s\", \"cpu_seconds\": %.3f, \"throughput\": %.3f}\n", s, u, t, base / t }'
  done
  unset least
done
