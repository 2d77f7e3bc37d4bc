#!/usr/bin/env python3
"""Figure of examples/two_link_arm: the two-link arm per control law, with joint 1's sensor fault.

    python3 examples/plot_two_link_arm.py --out DIR [--figures FIGDIR]

reads DIR/two_link_arm_traces.csv and DIR/metrics.csv (written by two_link_arm --out DIR) and
writes FIGDIR/two_link_arm.png (FIGDIR defaults to DIR): the joint angles against their
references (states), each joint's |error| on the run with the fault (errors), the torques over
a 50 ms window of the fault-free run (control) and their rate (control rate). Needs matplotlib
(on Debian: the system /usr/bin/python3 with python3-matplotlib).
"""

import argparse
import csv
import os
import sys
from collections import OrderedDict

COLOURS = {"smooth_eq14": "tab:blue", "smooth_eq14_small_sqrt": "tab:green",
           "super_twisting": "tab:red"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="directory written by two_link_arm")
    parser.add_argument("--figures", help="where to write two_link_arm.png (default: --out)")
    args = parser.parse_args()
    figures = args.figures or args.out
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_two_link_arm.py: matplotlib is not installed "
              "(apt-get install python3-matplotlib, or pip install matplotlib)", file=sys.stderr)
        return 1

    runs = OrderedDict()  # (law, fault) -> columns
    with open(os.path.join(args.out, "two_link_arm_traces.csv"), newline="") as f:
        for row in csv.DictReader(f):
            key = (row["law"], row["fault"] == "1")
            r = runs.setdefault(key, {k: [] for k in row if k not in ("law", "fault")})
            for k, v in row.items():
                if k not in ("law", "fault"):
                    r[k].append(float(v))
    metrics = {}
    with open(os.path.join(args.out, "metrics.csv"), newline="") as f:
        for row in csv.DictReader(f):
            metrics[row["law"]] = row

    tf = max(max(r["t"]) for r in runs.values())
    w0 = 0.8 * tf
    w1 = w0 + 0.05
    fig, axes = plt.subplots(3, 2, figsize=(12, 9))
    (a_q, a_e1), (a_e2, a_tau1), (a_tau2, a_rate) = axes
    first = next(iter(runs.values()))
    a_q.plot(first["t"], first["q1_ref"], color="k", linewidth=1.5, label="q1_ref")
    a_q.plot(first["t"], first["q2_ref"], color="grey", linewidth=1.5, label="q2_ref")
    for (name, fault), r in runs.items():
        c = COLOURS.get(name, None)
        m = metrics.get(name, {})
        if fault:
            a_q.plot(r["t"], r["q1"], color=c, linewidth=0.6, label=f"{name} (fault run)")
            a_q.plot(r["t"], r["q2"], color=c, linewidth=0.6, linestyle="--")
            a_e1.semilogy(r["t"], [max(abs(e), 1e-9) for e in r["error_1"]], color=c,
                          linewidth=0.5, label=f"{name}: recovery "
                                               f"{float(m.get('recovery_time_1', 'nan')):.2f} s")
            a_e2.semilogy(r["t"], [max(abs(e), 1e-9) for e in r["error_2"]], color=c,
                          linewidth=0.5, label=f"{name}: max in fault "
                                               f"{float(m.get('fault_max_error_2', 'nan')):.1e}")
            continue
        win = [i for i, t in enumerate(r["t"]) if w0 <= t <= w1]
        tw = [r["t"][i] for i in win]
        a_tau1.plot(tw, [r["torque_1"][i] for i in win], color=c, linewidth=0.7, label=name)
        a_tau2.plot(tw, [r["torque_2"][i] for i in win], color=c, linewidth=0.7, label=name)
        dt = [tw[j + 1] - tw[j] for j in range(len(tw) - 1)]
        rate = [(r["torque_1"][win[j + 1]] - r["torque_1"][win[j]]) / dt[j]
                for j in range(len(dt))]
        a_rate.plot(tw[:-1], rate, color=c, linewidth=0.7,
                    label=f"{name}: mean|Δτ̇1| {float(m.get('torque_dudot_1', 'nan')):.3g}")
    for ax in (a_e1, a_e2):
        ax.axvspan(6.0, 6.2, color="grey", alpha=0.3, label="joint 1 sensor NaN")
    a_q.set_title("states: q1 (solid), q2 (dashed) [rad]")
    a_e1.set_title("error: |q1 − q1_ref| [rad], run with the fault")
    a_e2.set_title("error: |q2 − q2_ref| [rad], run with the fault")
    a_tau1.set_title(f"control: τ1 [N·m], fault-free run, t ∈ [{w0:.2f}, {w1:.2f}] s")
    a_tau2.set_title("control: τ2 [N·m]")
    a_rate.set_title("control rate: dτ1/dt [N·m/s]")
    for ax in axes.ravel():
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=6, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("two_link_arm: per-joint sliding modes through M̂(q) (20 % model error), "
                 "T = 1 ms", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    os.makedirs(figures, exist_ok=True)
    path = os.path.join(figures, "two_link_arm.png")
    fig.savefig(path, dpi=64)
    print(f"plot_two_link_arm.py: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
