#!/usr/bin/env python3
"""Markdown tables of bench/oracles.sh's JSON rows beside the thesis' numbers (Tables 5.1-5.6
and 6.2, as the thesis digest transcribes them): RMSEa / RMSEp / PSNRa / PSNRp, entropic's as
the mean over seeds with the 95% interval of RMSEa, and the oracle kernels' share of the
refinement's thread time (their own cost, beyond their form-factor rays).
Usage: bench/oracles.sh | bench/oracles_table.py"""
import json
import sys

# (oracle, alpha) -> {scene: (RMSEa, RMSEp, PSNRa, PSNRp)}; scene B is the thesis' scene B.
THESIS = {
    ("tp", None): {"A-view1": (9.836, 9.064, 28.275, 28.984), "A-view2": (10.670, 10.005, 27.567, 28.127), "B": (11.301, 11.198, 27.068, 27.148)},
    ("ti", 1.5): {"A-view1": (9.717, 8.924, 28.380, 29.120), "A-view2": (10.579, 9.785, 27.642, 28.320), "B": (11.369, 11.358, 27.016, 27.025)},
    ("ti", 1.25): {"A-view1": (9.685, 8.916, 28.409, 29.127), "A-view2": (10.459, 9.753, 27.741, 28.348), "B": (11.332, 11.231, 27.045, 27.123)},
    ("ti", 1.0): {"A-view1": (9.675, 8.884, 28.418, 29.158), "A-view2": (10.316, 9.605, 27.860, 28.481), "B": (11.186, 11.062, 27.157, 27.254)},
    ("ti", 0.75): {"A-view1": (9.847, 9.058, 28.265, 28.990), "A-view2": (10.489, 9.747, 27.716, 28.354), "B": (11.472, 11.414, 26.938, 26.982)},
    ("ti", 0.5): {"A-view1": (10.154, 9.390, 27.998, 28.678), "A-view2": (10.603, 9.880, 27.622, 28.236), "B": (11.649, 11.682, 26.805, 26.780)},
    ("ks", None): {"A-view1": (13.791, 13.128, 25.339, 25.767), "A-view2": (15.167, 14.354, 24.513, 24.991), "B": (13.531, 13.520, 25.504, 25.511)},
    ("is", 1.5): {"A-view1": (9.983, 9.218, 28.146, 28.838), "A-view2": (10.212, 9.497, 27.948, 28.579), "B": (10.978, 10.899, 27.321, 27.383)},
    ("is", 1.25): {"A-view1": (9.957, 9.193, 28.168, 28.862), "A-view2": (10.189, 9.502, 27.968, 28.575), "B": (10.989, 10.909, 27.311, 27.375)},
    ("is", 1.0): {"A-view1": (9.905, 9.144, 28.213, 28.908), "A-view2": (10.210, 9.501, 27.950, 28.576), "B": (11.086, 10.977, 27.235, 27.321)},
    ("is", 0.75): {"A-view1": (9.793, 9.017, 28.312, 29.029), "A-view2": (10.131, 9.394, 28.018, 28.674), "B": (11.126, 11.019, 27.204, 27.288)},
    ("is", 0.5): {"A-view1": (9.712, 8.931, 28.384, 29.113), "A-view2": (9.930, 9.162, 28.192, 28.891), "B": (11.220, 11.224, 27.131, 27.128)},
    ("rs", None): {"A-view1": (14.925, 14.144, 24.653, 25.119), "A-view2": (14.254, 13.845, 25.052, 25.305), "B": (13.198, 13.171, 25.721, 25.738)},
    ("mi", 1.5): {"A-view1": (11.889, 11.280, 26.628, 27.084), "A-view2": (13.046, 12.473, 25.821, 26.211), "B": (13.162, 13.178, 25.745, 25.734)},
    ("mi", 1.25): {"A-view1": (10.872, 10.173, 27.405, 27.982), "A-view2": (11.903, 11.279, 26.618, 27.086), "B": (12.011, 11.943, 26.539, 26.588)},
    ("mi", 1.0): {"A-view1": (9.998, 9.232, 28.133, 28.825), "A-view2": (10.438, 9.709, 27.758, 28.387), "B": (11.175, 11.109, 27.166, 27.217)},
    ("mi", 0.75): {"A-view1": (9.555, 8.786, 28.526, 29.254), "A-view2": (10.010, 9.257, 28.122, 28.801), "B": (10.810, 10.745, 27.454, 27.507)},
    ("mi", 0.5): {"A-view1": (9.370, 8.568, 28.696, 29.473), "A-view2": (9.548, 8.740, 28.533, 29.300), "B": (10.361, 10.344, 27.823, 27.837)},
    ("kl", None): {"A-view1": (9.475, 8.698, 28.599, 29.342), "A-view2": (9.712, 8.956, 28.385, 29.088)},
    ("cs", None): {"A-view1": (10.097, 9.355, 28.047, 28.710), "A-view2": (10.556, 9.825, 27.661, 28.284)},
    ("hl", None): {"A-view1": (9.990, 9.217, 28.139, 28.839), "A-view2": (10.404, 9.687, 27.787, 28.407)},
    ("vt", None): {"A-view1": (16.414, 15.898, 23.826, 24.104), "A-view2": (17.829, 17.378, 23.108, 23.331)},
}


def label(oracle, alpha):
    return oracle.upper() if alpha is None else f"{oracle.upper()}{alpha:.2f}"


def main():
    rows = [json.loads(line) for line in sys.stdin if line.strip()]
    scenes = []
    for r in rows:
        if r["scene"] not in scenes:
            scenes.append(r["scene"])
    for scene in scenes:
        print(f"\n**{scene}**\n")
        print("| oracle | entropic RMSEa (±95%) | RMSEp | PSNRa | PSNRp | thesis RMSEa / RMSEp / PSNRa / PSNRp | form-factor rays | solve s | kernels % |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            if r["scene"] != scene:
                continue
            alpha = r["alpha"]
            thesis = THESIS.get((r["oracle"], None if alpha is None else float(alpha)), {}).get(scene)
            t = " / ".join(f"{v:.3f}" for v in thesis) if thesis else "—"
            print(f"| {label(r['oracle'], alpha)} | {r['rmse_a'][0]:.3f} ± {r['rmse_a'][1]:.3f} | "
                  f"{r['rmse_p'][0]:.3f} | {r['psnr_a'][0]:.3f} | {r['psnr_p'][0]:.3f} | {t} | "
                  f"{r['form_factor_rays'] / 1e6:.2f} M | {r['solve_seconds']:.2f} | "
                  f"{r['oracle_share_percent']:.1f} |")


if __name__ == "__main__":
    main()
