#!/usr/bin/python3
"""The perception benchmark's figure (ppsbed bench perception).

    /usr/bin/python3 tools/plot/plot_perception_bench.py BENCH_DIR [--dpi N]

Reads BENCH_DIR/perception_by_range.csv (the rows pooled over every approach) and writes
BENCH_DIR/perception_by_range.png: per keypoint group (head, shoulders, elbows, hands, hips)
against the range bin — the 3D error of the passed keypoints (median, and p95 thin), the
dropout, and the median 2D error — with the hand's targets (3D median <= 0.05 m from 0.5 m,
<= 0.10 m at 0.3-0.5 m; dropout <= 20 % from 0.5 m) and the 0.25 m p99 bound drawn in.
Only the bins between the first and the last range edge are drawn.

Exit status 2 on bad input (no such file, no rows), 3 if matplotlib is missing.
"""
import argparse
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # pragma: no cover - depends on the machine
    sys.stderr.write("plot_perception_bench.py: %s: install the Debian package python3-matplotlib\n" % e)
    sys.exit(3)

GROUPS = [("head", ["head"], "tab:orange"), ("shoulders", ["l_shoulder", "r_shoulder"], "tab:green"),
          ("elbows", ["l_elbow", "r_elbow"], "tab:purple"), ("hands", ["l_hand", "r_hand"], "tab:blue"),
          ("hips", ["l_hip", "r_hip"], "tab:brown")]


def read_rows(path):
    if not os.path.exists(path):
        raise ValueError("%s: no such file (run ppsbed bench perception first)" % path)
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["approach"] == "all"]
    rows = [r for r in rows if r["range_lo_m"] != "0" and r["range_hi_m"] != "inf"]
    if not rows:
        raise ValueError("%s: no rows inside the range edges" % path)
    return rows


def value(row, key):
    return float(row[key]) if row[key] != "" else math.nan


def draw(rows, out, dpi):
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.8))
    for name, keypoints, colour in GROUPS:
        for i, k in enumerate(keypoints):
            sel = sorted((r for r in rows if r["keypoint"] == k), key=lambda r: float(r["range_lo_m"]))
            if not sel:
                continue
            x = [0.5 * (float(r["range_lo_m"]) + float(r["range_hi_m"])) for r in sel]
            style = dict(color=colour, marker="o" if i == 0 else "s", ms=4,
                         ls="-" if i == 0 else "--", label=k)
            axes[0].plot(x, [value(r, "error3d_median_m") for r in sel], **style)
            axes[0].plot(x, [value(r, "error3d_p95_m") for r in sel], color=colour, lw=0.6,
                         ls=":" if i == 0 else "-.")
            axes[1].plot(x, [100 * value(r, "dropout") for r in sel], **style)
            axes[2].plot(x, [value(r, "error2d_median_px") for r in sel], **style)
    axes[0].plot([0.5, 1.2], [0.05, 0.05], color="k", lw=1.2,
                 label="hand target: median ≤ 5 cm at ≥ 0.5 m, ≤ 10 cm at 0.3–0.5 m (left)")
    axes[0].plot([0.3, 0.5], [0.10, 0.10], color="k", lw=1.2)
    axes[0].axhline(0.25, color="tab:red", lw=0.8, ls="--",
                    label="bound on the pooled p99: 0.25 m (left)")
    axes[0].set_ylabel("3D error (m): median, p95 thin")
    axes[0].set_ylim(0, 0.3)
    axes[1].plot([0.5, 1.2], [20, 20], color="k", lw=1.2,
                 label="hand target: ≤ 20 % at ≥ 0.5 m")
    axes[1].set_ylabel("dropout (%)")
    axes[1].set_ylim(0, 100)
    axes[2].set_ylabel("2D error, median (px)")
    for ax in axes:
        ax.set_xlabel("true range from the left eye (m, bin centre)")
        ax.grid(alpha=0.3)
    axes[0].set_title("3D error of the keypoints passed to the PPS", fontsize=10)
    axes[1].set_title("dropout: visible, not passed", fontsize=10)
    axes[2].set_title("2D error of the network's keypoint", fontsize=10)
    # One legend for the keypoints and the bounds, below the panels (inside the left panel
    # it covered the curves).
    labelled = [h for h in axes[0].get_lines() if not h.get_label().startswith("_")]
    fig.legend(handles=labelled, fontsize=8, ncol=6, loc="lower center", frameon=False)
    axes[1].legend(handles=[h for h in axes[1].get_lines() if h.get_label().startswith("hand")],
                   fontsize=7, loc="upper right")
    fig.suptitle("perception benchmark: anatomical truth, keypoints passed to the PPS")
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    partial = out[:-4] + ".partial.png"
    fig.savefig(partial, dpi=dpi)
    plt.close(fig)
    os.replace(partial, out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("bench_dir")
    p.add_argument("--dpi", type=int, default=110)
    a = p.parse_args()
    try:
        rows = read_rows(os.path.join(a.bench_dir, "perception_by_range.csv"))
    except ValueError as e:
        sys.stderr.write("plot_perception_bench.py: %s\n" % e)
        return 2
    draw(rows, os.path.join(a.bench_dir, "perception_by_range.png"), a.dpi)
    return 0


if __name__ == "__main__":
    sys.exit(main())
