#!/usr/bin/env python3
"""Figure of examples/cascade: the DC motor's speed loop over its current loop, per outer law.

    python3 examples/plot_cascade.py --out DIR [--figures FIGDIR]

reads DIR/cascade_traces.csv and DIR/metrics.csv (written by cascade --out DIR) and writes
FIGDIR/cascade.png (FIGDIR defaults to DIR): the speed against its reference (states), the
speed and current tracking errors (errors), the amplifier's output voltage (control) and its
rate (control rate), the last two over a 50 ms window. Needs matplotlib (on Debian: the
system /usr/bin/python3 with python3-matplotlib).
"""

import argparse
import csv
import os
import sys
from collections import OrderedDict

COLOURS = {"smooth_design": "tab:blue", "super_twisting_design": "tab:red",
           "smooth_small_sqrt": "tab:green", "super_twisting_small_sqrt": "tab:orange"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="directory written by cascade")
    parser.add_argument("--figures", help="where to write cascade.png (default: --out)")
    args = parser.parse_args()
    figures = args.figures or args.out
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_cascade.py: matplotlib is not installed "
              "(apt-get install python3-matplotlib, or pip install matplotlib)", file=sys.stderr)
        return 1

    runs = OrderedDict()
    with open(os.path.join(args.out, "cascade_traces.csv"), newline="") as f:
        for row in csv.DictReader(f):
            r = runs.setdefault(row["outer_law"], {k: [] for k in row if k != "outer_law"})
            for k, v in row.items():
                if k != "outer_law":
                    r[k].append(float(v))
    metrics = {}
    with open(os.path.join(args.out, "metrics.csv"), newline="") as f:
        for row in csv.DictReader(f):
            metrics[row["outer_law"]] = row

    tf = max(max(r["t"]) for r in runs.values())
    w0 = 0.6 * tf
    w1 = w0 + 0.05
    fig, axes = plt.subplots(3, 2, figsize=(12, 9))
    (a_state, a_speed), (a_current, a_cmd), (a_v, a_vrate) = axes
    first = next(iter(runs.values()))
    a_state.plot(first["t"], first["omega_ref"], color="k", linewidth=1.5, label="ω_ref")
    for name, r in runs.items():
        c = COLOURS.get(name, None)
        a_state.plot(r["t"], r["omega"], color=c, linewidth=0.6, label=name)
        win = [i for i, t in enumerate(r["t"]) if w0 <= t <= w1]
        tw = [r["t"][i] for i in win]
        m = metrics.get(name, {})
        a_speed.plot(tw, [r["speed_error"][i] for i in win], color=c, linewidth=0.8,
                     label=f"{name}: max {float(m.get('max_abs_speed_error', 'nan')):.1e}")
        a_current.plot(tw, [r["current_error"][i] for i in win], color=c, linewidth=0.8,
                       label=f"{name}: max {float(m.get('max_abs_current_error', 'nan')):.1e}")
        a_cmd.plot(tw, [r["current_cmd_rate"][i] for i in win], color=c, linewidth=0.8,
                   label=f"{name}: hf {float(m.get('command_rate_hf', 'nan')):.3f}")
        a_v.plot(tw, [r["voltage_act"][i] for i in win], color=c, linewidth=0.8, label=name)
        a_vrate.plot(tw, [r["voltage_act_rate"][i] for i in win], color=c, linewidth=0.8,
                     label=f"{name}: rms {float(m.get('actuator_rate_rms', 'nan')):.3g}, "
                           f"hf {float(m.get('actuator_rate_hf', 'nan')):.2f}")
    a_state.set_title("states: speed ω [rad/s]")
    a_speed.set_title(f"error: ω − ω_ref [rad/s], t ∈ [{w0:.2f}, {w1:.2f}] s")
    a_current.set_title("error: inner loop i − i*_ref [A]")
    a_cmd.set_title("command derivative di*/dt [A/s] (outer rate)")
    a_v.set_title("control: amplifier output V_act [V]")
    a_vrate.set_title("control rate: dV_act/dt [V/s] (every 5th inner sample)")
    for ax in axes.ravel():
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=7, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle("cascade: speed loop (outer, 1 ms) over current loop (inner, 0.1 ms), "
                 "amplifier (μs + 1)⁻², μ = 0.2 ms", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    os.makedirs(figures, exist_ok=True)
    path = os.path.join(figures, "cascade.png")
    fig.savefig(path, dpi=72)
    print(f"plot_cascade.py: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
