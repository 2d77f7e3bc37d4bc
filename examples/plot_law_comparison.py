#!/usr/bin/env python3
"""Plot of examples/law_comparison: one panel per control law, part 1 and part 2.

    python3 examples/plot_law_comparison.py --out DIR

Part 1 (upper panels): |sigma(t)| on a log axis on the paper's plant, with the ideal actuator
and with the actuator of eq. (17), read from DIR/law_comparison_traces.csv and
DIR/law_comparison.csv; the rows include eq. (14) with its observer swapped for the linear
disturbance observers (DOB, ESO, HGO) in DisturbanceCompensation. Part 2 (lower panels): |y(t)|
of the relative-degree-2 laws on the double integrator, read from
DIR/law_comparison_double_integrator_traces.csv and DIR/law_comparison_double_integrator.csv
(left out when law_comparison ran with --plant paper). Writes DIR/law_comparison.png. Needs
matplotlib (on Debian: the system /usr/bin/python3 with python3-matplotlib); with Pillow the
PNG is reduced to a 64-colour palette (a third of the size).
"""

import argparse
import csv
import math
import os
import sys
from collections import OrderedDict

COLS = 4


def read_traces(path, key):
    """law -> key value -> (t, |signal|), in file order."""
    traces = OrderedDict()
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            law = traces.setdefault(row["law"], OrderedDict())
            t, s = law.setdefault(row.get("actuator", "ideal"), ([], []))
            t.append(float(row["t"]))
            s.append(max(abs(float(row[key])), 1e-12))
    return traces


def read_metrics(path):
    metrics = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            metrics[(row["law"], row["actuator"])] = (float(row["accuracy"]),
                                                      float(row["hf_fraction"]))
    return metrics


def draw(axes, traces, metrics, styles, ylabel, legend):
    for ax, (name, by_actuator) in zip(axes, traces.items()):
        label_parts = []
        for actuator, (t, s) in by_actuator.items():
            color, label, short = styles[actuator]
            ax.semilogy(t, s, color=color, linewidth=0.5, label=label)
            acc, hf = metrics.get((name, actuator), (float("nan"), float("nan")))
            label_parts.append(f"{short}{acc:.1e}, hf {hf:.3f}")
        ax.set_title(name, fontsize=8)
        ax.text(0.99, 0.97, "\n".join(label_parts), transform=ax.transAxes, ha="right",
                va="top", fontsize=6.5, family="monospace",
                bbox=dict(boxstyle="round", facecolor="white", alpha=0.8, linewidth=0.3))
        ax.set_ylim(1e-9, 2)
        ax.grid(True, which="major", linewidth=0.3)
        ax.tick_params(labelsize=7)
    for ax in axes[len(traces):]:
        ax.set_visible(False)
    for i, ax in enumerate(axes[:len(traces)]):
        if i % COLS == 0:
            ax.set_ylabel(ylabel, fontsize=8)
        if i + COLS >= len(traces):
            ax.set_xlabel("t [s]", fontsize=8)
            ax.tick_params(labelbottom=True)
    if legend and len(traces):
        axes[0].legend(loc="lower left", fontsize=6.5)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="directory written by law_comparison")
    args = parser.parse_args()

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_law_comparison.py: matplotlib is not installed "
              "(apt-get install python3-matplotlib, or pip install matplotlib)", file=sys.stderr)
        return 1

    paper = read_traces(os.path.join(args.out, "law_comparison_traces.csv"), "sigma")
    paper_metrics = read_metrics(os.path.join(args.out, "law_comparison.csv"))
    di_path = os.path.join(args.out, "law_comparison_double_integrator_traces.csv")
    di = read_traces(di_path, "y") if os.path.exists(di_path) else OrderedDict()
    di_metrics = (read_metrics(os.path.join(args.out, "law_comparison_double_integrator.csv"))
                  if di else {})

    rows1 = math.ceil(len(paper) / COLS)
    rows2 = math.ceil(len(di) / COLS)
    row_h = 2.0
    fig = plt.figure(figsize=(15, row_h * (rows1 + rows2) + 0.5 * (1 + bool(di))),
                     layout="constrained")
    parts = fig.subfigures(2 if di else 1, 1, height_ratios=[rows1 + 0.25, rows2 + 0.25][:2 if di else 1],
                           squeeze=False)[:, 0]
    top = parts[0]
    axes1 = top.subplots(rows1, COLS, sharex=True, sharey=True, squeeze=False).ravel()
    styles1 = {"ideal": ("tab:blue", "ideal actuator", "ideal: "),
               "eq17": ("tab:red", "actuator eq. (17)", "eq.17: ")}
    draw(axes1, paper, paper_metrics, styles1, "|σ|", legend=True)
    top.suptitle("Part 1: the paper's plant dσ/dt = e^σ − 1 + sin t + u, T = 1 ms "
                 "(max|σ| over the second half and hf fraction of u̇ in the boxes)", fontsize=10)
    if di:
        axes2 = parts[1].subplots(rows2, COLS, sharex=True, sharey=True, squeeze=False).ravel()
        styles2 = {"ideal": ("tab:green", "y, ideal actuator", "")}
        draw(axes2, di, di_metrics, styles2, "|y|", legend=False)
        parts[1].suptitle("Part 2: the double integrator ÿ = u + 0.5·sin 2t from y = 1, "
                          "T = 1 ms (max|y| over the second half and hf fraction of u̇)",
                          fontsize=10)
    path = os.path.join(args.out, "law_comparison.png")
    fig.savefig(path, dpi=80)
    try:
        from PIL import Image

        Image.open(path).convert("RGB").quantize(colors=64).save(path, optimize=True)
    except ImportError:
        pass
    print(f"written: {path} ({os.path.getsize(path) // 1024} KiB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
