#!/usr/bin/env python3
"""Figure of examples/cascade: the DC motor's speed loop over its current loop, per outer law.

    python3 examples/plot_cascade.py --out DIR [--figures FIGDIR]

reads DIR/cascade_traces.csv and DIR/metrics.csv (written by cascade --out DIR) and writes
FIGDIR/cascade.png (FIGDIR defaults to DIR): the speed against its reference (states), the
speed and current tracking errors (errors), the amplifier's output voltage (control) and its
rate (control rate), the last two over a 50 ms window. Needs matplotlib (on Debian: the
system /usr/bin/python3 with python3-matplotlib).
"""

import os
import sys

import plot_support

COLOURS = {"smooth_design": "tab:blue", "super_twisting_design": "tab:red",
           "smooth_small_sqrt": "tab:green", "super_twisting_small_sqrt": "tab:orange"}


def main() -> int:
    out, figures = plot_support.parse_args(__doc__, "cascade")
    plt = plot_support.pyplot("plot_cascade.py")
    if plt is None:
        return 1

    runs = plot_support.read_runs(os.path.join(out, "cascade_traces.csv"), ("outer_law",),
                                  lambda row: row["outer_law"])
    metrics = plot_support.read_metrics(os.path.join(out, "metrics.csv"), "outer_law")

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
    title = ("cascade: speed loop (outer, 1 ms) over current loop (inner, 0.1 ms), "
             "amplifier (μs + 1)⁻², μ = 0.2 ms")
    return plot_support.finish(fig, axes, title, figures, "cascade", "plot_cascade.py", dpi=72,
                               legend_size=7)


if __name__ == "__main__":
    sys.exit(main())
