#!/usr/bin/env python3
"""Figure of examples/two_link_arm: the two-link arm per control law, with joint 1's sensor fault.

    python3 examples/plot_two_link_arm.py --out DIR [--figures FIGDIR]

reads DIR/two_link_arm_traces.csv and DIR/metrics.csv (written by two_link_arm --out DIR) and
writes FIGDIR/two_link_arm.png (FIGDIR defaults to DIR): the joint angles against their
references (states), each joint's |error| on the run with the fault (errors), the torques over
a 50 ms window of the fault-free run (control) and their rate (control rate). Needs matplotlib
(on Debian: the system /usr/bin/python3 with python3-matplotlib).
"""

import os
import sys

import plot_support

COLOURS = {"smooth_eq14": "tab:blue", "smooth_eq14_small_sqrt": "tab:green",
           "super_twisting": "tab:red"}


def main() -> int:
    out, figures = plot_support.parse_args(__doc__, "two_link_arm")
    plt = plot_support.pyplot("plot_two_link_arm.py")
    if plt is None:
        return 1

    runs = plot_support.read_runs(os.path.join(out, "two_link_arm_traces.csv"), ("law", "fault"),
                                  lambda row: (row["law"], row["fault"] == "1"))  # (law, fault)
    metrics = plot_support.read_metrics(os.path.join(out, "metrics.csv"), "law")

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
    title = ("two_link_arm: per-joint sliding modes through M̂(q) (20 % model error), "
                 "T = 1 ms")
    return plot_support.finish(fig, axes, title, figures, "two_link_arm", "plot_two_link_arm.py", dpi=64,
                               legend_size=6)


if __name__ == "__main__":
    sys.exit(main())
