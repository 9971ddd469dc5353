#!/usr/bin/env python3
"""Markdown tables from bench/criteria.sh's JSON rows: one table per scene and spp, one line
per set-up, each value the mean over the seeds (RMSEa with its spread, half the range).

Equal time: a row's errors are scaled to the CPU time uniform sobol took for the same scene
and spp, as MSE x (its time / uniform's time), that is assuming MSE falls as 1/time, as it does
for Monte Carlo at these sample counts; RMSE scales with the square root. The time of a set-up
is the least CPU time over its seeds (the work of the seeds is the same, and the least is the
run that other processes on the machine disturbed least), over the rows without maps.
Throughput is camera samples per CPU second against uniform sobol's.

Usage: bench/criteria_table.py rows.jsonl
"""
import json
import statistics
import sys
from collections import defaultdict


def label(r):
    if r["config"] == "uniform":
        return f"uniform {r['criterion']}"
    if r["config"] == "thesis":
        return f"thesis {r['criterion']} ({r['scheme']})"
    return f"{r['config']} ({r['criterion']})"


def main(path):
    rows = [json.loads(line) for line in open(path) if line.strip().startswith("{")]
    errors = [r for r in rows if "error" in r]
    for r in errors:
        print(f"error: {r}", file=sys.stderr)
    groups = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if "error" not in r:
            groups[(r["scene"], r["spp"])][label(r)].append(r)
    for (scene, spp), sets in groups.items():
        uniform = sets["uniform sobol"]
        cpu_u = min(r["cpu_seconds"] for r in uniform)
        seeds = len(uniform)
        print(f"\n{scene}, {spp} spp on average, {seeds} seeds (thesis rows: seed 0)\n"
              if any(k.startswith("thesis") for k in sets) else
              f"\n{scene}, {spp} spp on average, {seeds} seeds\n")
        print("| set-up | RMSEa | PSNRa | RMSEp | linear MSE | relative MSE | mean bias | "
              "spp min–max | samples/s vs uniform | RMSEa at equal time | "
              "linear MSE at equal time |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        def time_ratio(rs):
            return min(r["cpu_seconds"] for r in ([r for r in rs if not r["maps"]] or rs)) / cpu_u

        order = sorted(sets.items(), key=lambda kv: statistics.mean(
            r["rmse_a"] for r in kv[1]) * time_ratio(kv[1]) ** 0.5)
        for name, rs in order:
            mean = lambda k: statistics.mean(r[k] for r in rs)
            rmse = [r["rmse_a"] for r in rs]
            spread = (max(rmse) - min(rmse)) / 2
            ratio = time_ratio(rs)
            rmse_text = f"{mean('rmse_a'):.2f}" + (f" ± {spread:.2f}" if len(rs) > 1 else "")
            print(f"| {name} | {rmse_text} | {mean('psnr_a'):.2f} | "
                  f"{mean('rmse_p'):.2f} | {mean('mse_linear'):.3g} | "
                  f"{mean('mse_relative'):.3g} | {100 * mean('mean_bias'):+.2f}% | "
                  f"{min(r['spp_min'] for r in rs):g}–{max(r['spp_max'] for r in rs):g} | "
                  f"{1 / ratio:.2f} | {mean('rmse_a') * ratio ** 0.5:.2f} | "
                  f"{mean('mse_linear') * ratio:.3g} |")


if __name__ == "__main__":
    main(sys.argv[1])
