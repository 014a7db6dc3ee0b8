#!/usr/bin/env python3
"""The discriminator over training on walker2d, seed 1 (and λ 0.03's seed 2), with and without GAIL-VR's term: per 100k
env steps, the medians of the iterations' D-loss, policy accuracy and training return, from each
run's progress.csv (the verdict's walker2d table).
  python3 saturation_over_training.py <study root>      (rosrun gail_vr study's --root)
Plain dac is the second study's main-table run (offpolicy walker2d/dac/dac/1), which repeats
dac_small's raw_obs run bit for bit and, unlike it, logs the discriminator."""
import csv
import os
import sys

import numpy as np

RUNS = {"0 (offpolicy dac/1)": "offpolicy/walker2d/dac/dac/1",
        **{f"{lam}": f"dac_lambda/walker2d/lambda_{lam}/dac/1" for lam in ("0.01", "0.03", "0.1")},
        "0.03 (seed 2)": "dac_lambda/walker2d/lambda_0.03/dac/2"}
WINDOWS = [(10_000, 100_000), (100_000, 200_000), (200_000, 300_000), (300_000, 400_000), (400_000, 500_000)]


def main(root):
    print("| λ | " + " | ".join(f"{lo // 1000}k–{hi // 1000}k" for lo, hi in WINDOWS) + " |")
    print("|---|" + "---:|" * len(WINDOWS))
    for name, run in RUNS.items():
        rows = list(csv.DictReader(open(os.path.join(root, run, "progress.csv"))))
        cells = []
        for lo, hi in WINDOWS:
            window = [r for r in rows if lo < float(r["env_steps"]) <= hi]
            if not window:
                cells.append("–")
                continue
            median = lambda key: np.median([float(r[key]) for r in window])  # noqa: E731
            cells.append(f"{median('d_loss'):.2f} / {median('disc_policy_accuracy'):.3f} / "
                         f"{median('true_return'):.0f}")
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
