#!/usr/bin/env bash
# Throughput of the path tracers: path on the Cornell box (512x512, 64 spp, maxdepth 6 and 65),
# bdpt on it (maxdepth 6), path on the gallery (scenes/gallery: 1.18 M triangles, textures,
# glossy metals and a coated floor; 256x256, 64 spp, its maxdepth 6), volpath and bdpt on
# the fog scene (scenes/fog: 256x256, 64 spp, its maxdepth 8) and path on the many-lights scene
# with the bvh and the power light samplers (scenes/many-lights: 128x128, 64 spp, maxdepth 5),
# 2 threads.
# Prints one JSON object per line: wall seconds (whole process), samples/s, rays/s (closest-hit
# plus shadow rays, from entropic's own counters) and peak resident memory; the many-lights
# rows add their error at equal spp against scenes/many-lights/reference.exr (linear and
# relative MSE, PSNRp).
# Usage: bench/throughput.sh [path/to/entropic]   (default: build/entropic)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/entropic}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# run NAME INTEGRATOR RESOLUTION MAXDEPTH SCENE_FILE [RENDER OPTIONS...]: renders and prints
# the JSON line (without its closing brace when EXTRA is set: the caller adds fields).
run() {
  local name="$1" integrator="$2" res="$3" depth="$4" scene="$5"
  shift 5
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f "%M" -o "$tmp/rss" "$bin" render "$scene" --spp 64 "$@" \
    --resolution "$res" "$res" --nthreads 2 --quiet --stats --outfile "$tmp/out.exr" 2> "$tmp/log"
  end=$(date +%s.%N)
  local samples rays shadow rss_kb
  samples=$(awk '/camera samples/ {print $3}' "$tmp/log")
  rays=$(awk '/closest-hit rays/ {print $3}' "$tmp/log")
  shadow=$(awk '/shadow rays/ {print $3}' "$tmp/log")
  rss_kb=$(tail -1 "$tmp/rss")
  awk -v name="$name" -v integ="$integrator" -v res="$res" -v d="$depth" -v s="$start" \
      -v e="$end" -v n="$samples" -v r="$rays" -v sh="$shadow" -v m="$rss_kb" \
      -v extra="${EXTRA:-}" 'BEGIN {
    w = e - s;
    printf "{\"scene\": \"%s\", \"integrator\": \"%s\", \"resolution\": %d, \"spp\": 64, ", name, integ, res
    printf "\"threads\": 2, \"maxdepth\": %d, \"wall_seconds\": %.3f, ", d, w
    printf "\"samples_per_second\": %.0f, \"rays_per_second\": %.0f, ", n / w, (r + sh) / w
    printf "\"peak_memory_mib\": %.1f%s", m / 1024, extra ? "" : "}\n"
  }'
}

# many_lights SAMPLER: the many-lights row for one light sampler, with its error.
many_lights() {
  local scene="$root/scenes/many-lights"
  EXTRA=1 run many-lights "path ($1)" 128 5 "$scene/scene.pbrt" --param "string lightsampler" "$1"
  "$bin" diff "$scene/reference.exr" "$tmp/out.exr" | awk '
    /^PSNRp/ {p = $2} /^MSE linear/ {l = $3} /^MSE relative/ {r = $3}
    END {printf ", \"mse_linear\": %s, \"mse_relative\": %s, \"psnr_p\": %s}\n", l, r, p}'
}

for depth in 6 65; do
  sed "s/\"integer maxdepth\" \[ 6 \]/\"integer maxdepth\" [ $depth ]/" \
    "$root/scenes/cornell-box/scene.pbrt" > "$tmp/scene.pbrt"
  run cornell-box path 512 "$depth" "$tmp/scene.pbrt"
done
sed 's/^Integrator "path"/Integrator "bdpt"/' "$root/scenes/cornell-box/scene.pbrt" > "$tmp/scene.pbrt"
run cornell-box bdpt 512 6 "$tmp/scene.pbrt"
run gallery path 256 6 "$root/scenes/gallery/scene.pbrt"
run fog volpath 256 8 "$root/scenes/fog/scene.pbrt"
sed 's/^Integrator "volpath"/Integrator "bdpt"/' "$root/scenes/fog/scene.pbrt" > "$tmp/fog.pbrt"
run fog bdpt 256 8 "$tmp/fog.pbrt"
many_lights bvh
many_lights power
