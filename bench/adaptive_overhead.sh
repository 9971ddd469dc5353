#!/usr/bin/env bash
# The adaptive sampler's cost per sample against uniform sobol at equal total samples, as
# bench/criteria.sh's scenes are rendered there (60 spp on average): uniform sobol, the
# display, cycles and thesis presets of the batch scheme and the tree scheme (SETUPS, which
# must hold uniform), THREADS threads (1), back to back and REPEAT times in turn, so that whatever else
# runs on the machine weighs on all of them alike. Prints one JSON
# object per line: scene, set-up, threads, the least CPU seconds (user + system) and the least
# wall seconds over the repetitions, and the throughputs against uniform's (uniform's least
# time over its own). With one thread the CPU time is the loop's cost per sample; with more,
# the wall time also shows threads that wait for each other.
# Usage: bench/adaptive_overhead.sh [path/to/entropic]   (default: build/entropic; REPEAT=3,
#        THREADS=1, SETUPS="uniform display cycles thesis tree")
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/entropic}"
repeat="${REPEAT:-3}"
threads="${THREADS:-1}"
read -r -a setups <<< "${SETUPS:-uniform display cycles thesis tree}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# seconds FLAGS...: the CPU and the wall time of one render.
seconds() {
  /usr/bin/time -f "%U %S %e" -o "$tmp/time" "$bin" render "$@" --nthreads "$threads" --quiet \
    --outfile "$tmp/out.exr" > /dev/null 2>&1
  awk '{print $1 + $2, $3}' "$tmp/time"
}

# lower NAME VALUE: least[NAME] becomes VALUE if that is less.
lower() {
  if [ -z "${least[$1]:-}" ] || awk -v a="$2" -v b="${least[$1]}" 'BEGIN { exit !(a < b) }'; then
    least[$1]=$2
  fi
}

for scene in thesis-rt cornell-box office; do
  case "$scene" in
    thesis-rt) args=("$root/scenes/thesis-rt/scene.pbrt") ;;
    cornell-box) args=("$root/scenes/cornell-box/scene.pbrt" --resolution 128 128) ;;
    office) args=("$root/scenes/office/view1.pbrt" --resolution 128 96) ;;
  esac
  declare -A least=()
  for ((r = 0; r < repeat; ++r)); do
    for setup in "${setups[@]}"; do
      case "$setup" in
        uniform) flags=(--sampler sobol) ;;
        display) flags=(--sampler adaptive) ;;
        cycles) flags=(--sampler adaptive --param "string preset" cycles) ;;
        thesis) flags=(--sampler adaptive --param "string preset" thesis) ;;
        tree) flags=(--sampler adaptive --param "string scheme" tree) ;;
        *) echo "error: unknown set-up '$setup' (uniform, display, cycles, thesis, tree)" >&2
           exit 1 ;;
      esac
      read -r cpu wall <<< "$(seconds "${args[@]}" --spp 60 "${flags[@]}")"
      lower "$setup-cpu" "$cpu"
      lower "$setup-wall" "$wall"
    done
  done
  for setup in "${setups[@]}"; do
    awk -v s="$scene" -v u="$setup" -v n="$threads" \
      -v c="${least[$setup-cpu]}" -v cb="${least[uniform-cpu]}" \
      -v w="${least[$setup-wall]}" -v wb="${least[uniform-wall]}" 'BEGIN {
        printf "{\"scene\": \"%s\", \"setup\": \"%s\", \"threads\": %d, ", s, u, n
        printf "\"cpu_seconds\": %.3f, \"wall_seconds\": %.3f, ", c, w
        printf "\"cpu_throughput\": %.3f, \"wall_throughput\": %.3f}\n", cb / c, wb / w
      }'
  done
  unset least
done
