#!/usr/bin/env python3
"""Figure of examples/dc_motor: the encoder position servo, per control law.

    python3 examples/plot_dc_motor.py --out DIR [--figures FIGDIR]

reads DIR/dc_motor_traces.csv and DIR/metrics.csv (written by dc_motor --out DIR) and writes
FIGDIR/dc_motor.png (FIGDIR defaults to DIR): the position against its reference and the
tracking error over the whole run (states, errors), then over a 50 ms window the armature
current, the current command (control) and its rate (control rate). Needs matplotlib (on
Debian: the system /usr/bin/python3 with python3-matplotlib).
"""

import os
import sys

import plot_support

COLOURS = {"smooth_eq14": "tab:blue", "smooth_eq14_small_sqrt": "tab:green",
           "super_twisting": "tab:red", "boundary_layer": "tab:purple",
           "implicit_super_twisting": "tab:orange"}


def main() -> int:
    out, figures = plot_support.parse_args(__doc__, "dc_motor")
    plt = plot_support.pyplot("plot_dc_motor.py")
    if plt is None:
        return 1

    runs = plot_support.read_runs(os.path.join(out, "dc_motor_traces.csv"), ("law",),
                                  lambda row: row["law"])
    metrics = plot_support.read_metrics(os.path.join(out, "metrics.csv"), "law")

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
    title = ("dc_motor: position servo from a 2^16-count encoder, T = 1 ms, |i*| ≤ 3 A")
    return plot_support.finish(fig, axes, title, figures, "dc_motor", "plot_dc_motor.py", dpi=64,
                               legend_size=6)


if __name__ == "__main__":
    sys.exit(main())
