#!/usr/bin/env python3
"""Figure of examples/dc_motor: the encoder position servo, per control law.

    python3 examples/plot_dc_motor.py --out DIR [--figures FIGDIR]

reads DIR/dc_motor_traces.csv and DIR/metrics.csv (written by dc_motor --out DIR) and writes
FIGDIR/dc_motor.png (FIGDIR defaults to DIR): the position against its reference and the
tracking error over the whole run (states, errors), then over a 50 ms window the armature
current, the current command (control) and its rate (control rate). Needs matplotlib (on
Debian: the system /usr/bin/python3 with python3-matplotlib).
"""

import argparse
import csv
import os
import sys
from collections import OrderedDict

COLOURS = {"smooth_eq14": "tab:blue", "smooth_eq14_small_sqrt": "tab:green",
           "super_twisting": "tab:red", "boundary_layer": "tab:purple",
           "implicit_super_twisting": "tab:orange"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="directory written by dc_motor")
    parser.add_argument("--figures", help="where to write dc_motor.png (default: --out)")
    args = parser.parse_args()
    figures = args.figures or args.out
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_dc_motor.py: matplotlib is not installed "
              "(apt-get install python3-matplotlib, or pip install matplotlib)", file=sys.stderr)
        return 1

    runs = OrderedDict()
    with open(os.path.join(args.out, "dc_motor_traces.csv"), newline="") as f:
        for row in csv.DictReader(f):
            r = runs.setdefault(row["law"], {k: [] for k in row if k != "law"})
            for k, v in row.items():
                if k != "law":
                    r[k].append(float(v))
    metrics = {}
    with open(os.path.join(args.out, "metrics.csv"), newline="") as f:
        for row in csv.DictReader(f):
            metrics[row["law"]] = row

    tf = max(max(r["t"]) for r in runs.values())
    w0 = 0.7 * tf
    w1 = w0 + 0.05
    fig, axes = plt.subplots(3, 2, figsize=(12, 9))
    (a_state, a_err), (a_cur, a_cmd), (a_sig, a_rate) = axes
    first = next(iter(runs.values()))
    a_state.plot(first["t"], first["theta_ref"], color="k", linewidth=1.5, label="θ_ref")
    for name, r in runs.items():
        c = COLOURS.get(name, None)
        m = metrics.get(name, {})
        a_state.plot(r["t"], r["theta"], color=c, linewidth=0.6, label=name)
        a_err.semilogy(r["t"], [max(abs(e), 1e-7) for e in r["error"]], color=c, linewidth=0.4,
                       label=f"{name}: max {float(m.get('max_abs_error', 'nan')):.1e}")
        win = [i for i, t in enumerate(r["t"]) if w0 <= t <= w1]
        tw = [r["t"][i] for i in win]
        a_cur.plot(tw, [r["current"][i] for i in win], color=c, linewidth=0.7,
                   label=f"{name}: ripple {float(m.get('current_ripple_rms', 'nan')):.3f} A")
        a_cmd.plot(tw, [r["current_cmd"][i] for i in win], color=c, linewidth=0.7, label=name)
        a_sig.plot(tw, [r["sigma_hat"][i] for i in win], color=c, linewidth=0.7, label=name)
        dt = [tw[j + 1] - tw[j] for j in range(len(tw) - 1)]
        rate = [(r["current_cmd"][win[j + 1]] - r["current_cmd"][win[j]]) / dt[j]
                for j in range(len(dt))]
        a_rate.plot(tw[:-1], rate, color=c, linewidth=0.7,
                    label=f"{name}: mean|Δu̇| {float(m.get('mean_abs_dudot_change', 'nan')):.3g}")
    a_state.set_title("states: position θ [rad]")
    a_err.set_title("error: |θ − θ_ref| [rad]")
    a_cur.set_title(f"armature current i [A], t ∈ [{w0:.2f}, {w1:.2f}] s")
    a_cmd.set_title("control: current command i* (applied) [A]")
    a_sig.set_title("σ̂ = ż1 − θ̇_ref + 20·(θ_k − θ_ref) [rad/s]")
    a_rate.set_title("control rate: di*/dt [A/s]")
    for ax in axes.ravel():
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=6, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("dc_motor: position servo from a 2^16-count encoder, T = 1 ms, |i*| ≤ 3 A",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    os.makedirs(figures, exist_ok=True)
    path = os.path.join(figures, "dc_motor.png")
    fig.savefig(path, dpi=64)
    print(f"plot_dc_motor.py: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
