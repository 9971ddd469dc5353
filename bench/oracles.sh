#!/usr/bin/env bash
# The thesis' radiosity experiments (chapters 5 and 6, tables 5.1-5.6 and 6.2): every oracle,
# and alpha in {0.5, 0.75, 1, 1.25, 1.5} for ti, is and mi, with the stochastic solver at equal
# mesh size (targetelements) and equal power-distribution rays, on
#   scene A: scenes/office, views 1 and 2 (~19,000 elements, 2,684,000 rays), and
#   scene B: the Cornell box (~1,000 elements, 129,000 rays),
# against path-traced diffuse-only references (scenes/office/view*-diffuse-reference.exr,
# scenes/cornell-box/diffuse-reference.exr; scenes/README.md has the commands), over SEEDS
# seeds (default 5). Each oracle keeps its default lines per link (tp, ti 1; rs 10 x 10;
# the others 10), as the thesis does.
# Prints one JSON row per (scene, oracle, alpha): elements, links evaluated, rays of both
# kinds, solve seconds, the oracle kernels' share of the refinement's thread time (their own
# cost beyond their form-factor rays; the budget is 10%) and RMSEa/RMSEp/PSNRa/PSNRp (8-bit,
# entropic diff) as the mean over
# the seeds with a 95% interval (Student t); the Gouraud image and mesh picture of seed 0 go
# to the output folder.
# Usage: bench/oracles.sh [path/to/entropic] [output folder]   (defaults: build/entropic, a
# temporary folder); SEEDS=n, ORACLES="tp kl" and SCENES="B" narrow a run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/entropic}"
out="${2:-$(mktemp -d)}"
mkdir -p "$out"
seeds="${SEEDS:-5}"
oracles="${ORACLES:-tp ti ks is rs mi kl cs hl vt}"
only="${SCENES:-A-view1 A-view2 B}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# scene name, scene file, reference, elements, rays, spp, width, height (the reference's)
scenes=(
  "A-view1 office/view1.pbrt office/view1-diffuse-reference.exr 19000 2684000 16 256 192"
  "A-view2 office/view2.pbrt office/view2-diffuse-reference.exr 19000 2684000 16 256 192"
  "B cornell-box/scene.pbrt cornell-box/diffuse-reference.exr 1000 129000 16 128 128"
)

alphas_of() { case "$1" in ti|is|mi) echo "0.5 0.75 1 1.25 1.5" ;; *) echo "-" ;; esac; }
json_field() { sed -n "s/.*\"$1\": \([-0-9.e+]*\).*/\1/p"; }

for entry in "${scenes[@]}"; do
  read -r name file reference elements rays spp width height <<< "$entry"
  [[ " $only " == *" $name "* ]] || continue
  for oracle in $oracles; do
    for alpha in $(alphas_of "$oracle"); do
      alpha_args=()
      [ "$alpha" != "-" ] && alpha_args=(--param "float alpha" "$alpha")
      : > "$tmp/rows"
      for ((seed = 0; seed < seeds; ++seed)); do
        image="$tmp/out.exr"
        [ "$seed" -eq 0 ] && image="$out/$name-$oracle${alpha/-/}.png"
        "$bin" render "$root/scenes/$file" --integrator radiosity --oracle "$oracle" \
          --targetelements "$elements" --rays "$rays" --seed "$seed" --spp "$spp" --nthreads 2 \
          --resolution "$width" "$height" \
          --quiet --stats --outfile "$tmp/out.exr" --outfile "$image" \
          $([ "$seed" -eq 0 ] && echo --maps) "${alpha_args[@]}" 2> "$tmp/log"
        metrics=$("$bin" diff "$root/scenes/$reference" "$tmp/out.exr" --json)
        leaves=$(sed -n 's/^  elements *\([0-9]*\) leaves.*/\1/p' "$tmp/log")
        links=$(sed -n 's/^  oracle *\([0-9]*\) links.*/\1/p' "$tmp/log")
        power=$(sed -n 's/^  rays *\([0-9]*\) power.*/\1/p' "$tmp/log")
        ff=$(sed -n 's/^  rays .*, \([0-9]*\) form factors.*/\1/p' "$tmp/log")
        solve=$(sed -n 's/.* \([0-9.]*\) s solve.*/\1/p' "$tmp/log")
        share=$(sed -n 's/.*its kernels \([0-9.]*\)% of.*/\1/p' "$tmp/log")
        echo "$leaves $links $power $ff $solve $(echo "$metrics" | json_field rmse_a)" \
             "$(echo "$metrics" | json_field rmse_p) $(echo "$metrics" | json_field psnr_a)" \
             "$(echo "$metrics" | json_field psnr_p) $share" >> "$tmp/rows"
      done
      awk -v scene="$name" -v oracle="$oracle" -v alpha="$alpha" -v n="$seeds" '
        { for (i = 1; i <= 10; ++i) { s[i] += $i; q[i] += $i * $i } }
        END {
          # two-sided 95% Student t quantiles for n - 1 degrees of freedom
          split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262", t, " ")
          tq = n > 1 ? (n - 1 <= 9 ? t[n - 1] : 1.96) : 0
          printf "{\"scene\": \"%s\", \"oracle\": \"%s\", \"alpha\": %s, \"seeds\": %d", scene, oracle, alpha == "-" ? "null" : alpha, n
          split("elements links power_rays form_factor_rays solve_seconds rmse_a rmse_p psnr_a psnr_p", k, " ")
          for (i = 1; i <= 9; ++i) {
            m = s[i] / n; v = n > 1 ? (q[i] - n * m * m) / (n - 1) : 0; if (v < 0) v = 0
            if (i <= 5) printf ", \"%s\": %.6g", k[i], m
            else printf ", \"%s\": [%.3f, %.3f]", k[i], m, tq * sqrt(v / n)
          }
          printf ", \"oracle_share_percent\": %.2f", s[10] / n
          printf "}\n"
        }' "$tmp/rows"
    done
  done
done
