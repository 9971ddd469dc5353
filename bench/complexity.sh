#!/usr/bin/env bash
# Global-line throughput of `entropic complexity` (README "Scene complexity"): a closed room
# with four spheres of DIVISIONS^2 quads each (default 112: 50,176 quads, as Embree traces
# them, or 100,352 triangles), LINES global lines (10^6) on THREADS threads (all), then how
# the time grows with the lines (LINES/4, LINES/2, LINES) and with the cells (--subdivide 0..2
# on the room alone and --divisions DIVISIONS/4, /2, /1 with the spheres). Prints one JSON object per line: the
# case, cells, lines, segments, the least wall seconds of the line casting over REPEAT runs (3:
# the machine may be shared), lines/s and segments/s.
# Usage: bench/complexity.sh [path/to/entropic]   (default: build/entropic)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/entropic}"
lines="${LINES:-1000000}"
divisions="${DIVISIONS:-112}"
repeat="${REPEAT:-3}"
threads=()
[ -n "${THREADS:-}" ] && threads=(--nthreads "$THREADS")
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

cube='"point3 P" [0 0 0 1 0 0 1 1 0 0 1 0  0 0 1 1 0 1 1 1 1 0 1 1]
  "integer indices" [0 1 2 0 2 3  4 6 5 4 7 6  0 4 5 0 5 1  3 2 6 3 6 7  0 3 7 0 7 4  1 5 6 1 6 2]'
{
  echo 'WorldBegin'
  echo "AttributeBegin Scale 4 4 4 Shape \"trianglemesh\" $cube AttributeEnd"
} > "$tmp/room.pbrt"
{
  cat "$tmp/room.pbrt"
  for c in "1 1 1" "3 1 2" "1 3 3" "3 3 1"; do
    echo "AttributeBegin Translate $c Shape \"sphere\" \"float radius\" 0.8 AttributeEnd"
  done
} > "$tmp/spheres.pbrt"

# run CASE SCENE FLAGS...: one JSON line from the command's JSON and its summary line.
run() {
  local name="$1" scene="$2" seconds="" t
  shift 2
  for _ in $(seq "$repeat"); do
    "$bin" complexity "$scene" --quiet --json "$tmp/m.json" "${threads[@]}" "$@" \
      > /dev/null 2> "$tmp/err"
    t="$(sed -n 's/.* cells in \([0-9.]*\) s:.*/\1/p' "$tmp/err")"
    if [ -z "$seconds" ] || awk -v a="$t" -v b="$seconds" 'BEGIN { exit !(a < b) }'; then
      seconds="$t"
    fi
  done
  python3 - "$name" "$seconds" "$tmp/m.json" <<'PY'
import json, sys
name, seconds, path = sys.argv[1], float(sys.argv[2]), sys.argv[3]
m = json.load(open(path))
print(json.dumps({"case": name, "cells": m["cells"], "lines": m["lines"],
                  "segments": m["segments"], "seconds": seconds,
                  "lines_per_s": round(m["lines"] / seconds),
                  "segments_per_s": round(m["segments"] / seconds)}))
PY
}

run "spheres, ${divisions}^2 quads each" "$tmp/spheres.pbrt" --divisions "$divisions" --lines "$lines"
for n in $((lines / 4)) $((lines / 2)) "$lines"; do
  run "lines $n" "$tmp/spheres.pbrt" --divisions "$divisions" --lines "$n"
done
for s in 0 1 2; do
  run "room, subdivide $s" "$tmp/room.pbrt" --subdivide "$s" --lines "$lines"
done
for d in $((divisions / 4)) $((divisions / 2)) "$divisions"; do
  run "spheres, divisions $d" "$tmp/spheres.pbrt" --divisions "$d" --lines "$lines"
done
