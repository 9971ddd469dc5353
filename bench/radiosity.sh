#!/usr/bin/env bash
# Radiosity cost against mesh size: for scenes/office (view1) and the Cornell box, each solver
# at 5k, 10k, 20k and 40k leaf elements, with a fixed number of power-distribution rays per
# element (141, the thesis' 2,684,000 rays for ~19,000 elements), the tp oracle and 2 threads.
# Prints one JSON object per run: elements, rays of each kind, links evaluated and (galerkin)
# kept, iterations,
# the time of each phase, wall and CPU seconds of the whole process, peak memory.
# Usage: bench/radiosity.sh [path/to/entropic] [solver...]   (default: build/entropic stochastic)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/entropic}"
shift || true
solvers=("${@:-stochastic}")
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

rays_per_element=141
# A "--stats" line's numbers: field N of the line starting with LABEL.
stat() { sed -n "s/^  $1 *//p" "$tmp/log" | tr -d ',' | awk -v n="$2" '{print $n}'; }

for scene in office/view1.pbrt cornell-box/scene.pbrt; do
  for solver in "${solvers[@]}"; do
    for elements in 5000 10000 20000 40000; do
      rays=$((elements * rays_per_element))
      /usr/bin/time -f "%e %U %S %M" -o "$tmp/time" "$bin" render "$root/scenes/$scene" \
        --integrator radiosity --solver "$solver" --targetelements "$elements" --rays "$rays" \
        --spp 1 --resolution 64 48 --nthreads 2 --stats --quiet --outfile "$tmp/out.exr" \
        2> "$tmp/log"
      read -r wall user sys rss < "$tmp/time"
      # time: meshing, shooting, refining, push-pull seconds are fields 1, 4, 7, 10.
      awk -v scene="$scene" -v solver="$solver" -v target="$elements" \
          -v leaves="$(stat elements 1)" -v lit="$(stat elements 3 | tr -d '(')" \
          -v power="$(stat rays 1)" -v links="$(stat oracle 1)" \
          -v ff="$(sed -n 's/^  rays .*, \([0-9]*\) form factors.*/\1/p' "$tmp/log")" \
          -v kept="$(stat galerkin 1)" \
          -v iterations="$(stat iterations 1)" -v mesh="$(stat time 1)" -v shoot="$(stat time 4)" \
          -v refine="$(stat time 7)" -v pushpull="$(stat time 10)" -v wall="$wall" \
          -v cpu="$(echo "$user + $sys" | bc)" -v rss="$rss" 'BEGIN {
        printf "{\"scene\": \"%s\", \"solver\": \"%s\", \"target_elements\": %d, ", scene, solver, target
        printf "\"elements\": %d, \"lit_elements\": %d, \"power_rays\": %d, ", leaves, lit, power
        printf "\"form_factor_rays\": %d, \"links_evaluated\": %d, ", ff, links
        if (kept != "") printf "\"links\": %d, ", kept
        printf "\"iterations\": %d, ", iterations
        printf "\"seconds\": {\"meshing\": %.3f, \"shooting\": %.3f, \"refining\": %.3f, ", mesh, shoot, refine
        printf "\"push_pull\": %.3f}, \"wall_seconds\": %.2f, \"cpu_seconds\": %.2f, ", pushpull, wall, cpu
        printf "\"peak_memory_mib\": %.1f}\n", rss / 1024
      }'
    done
  done
done
