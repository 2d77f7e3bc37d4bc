#!/usr/bin/env python3
"""Draw the figures of Section VII of Shtessel, Shkolnikov, Brown 2003 from hosm's data.

    plot_paper.py --out DIR [--figures DIR2]

Reads what `paper_figures` and `accuracy_order` wrote into DIR (trace_<scenario>.csv,
accuracy_order.csv, accuracy_order_slopes.csv, accuracy_order_asymptotic.csv,
accuracy_order_asymptotic_points.csv) and writes fig1.png ... fig9.png, accuracy_order.png and
accuracy_order_asymptotic.png into DIR2 (default DIR). Each figure has the content and the axes of the
paper's figure of the same number; a figure whose data is missing is skipped with a note.
Needs matplotlib (and numpy, which it depends on); without it, prints one line saying how to
install it and exits with status 3.
"""

import argparse
import csv
import math
import os
import sys

INSTALL_HINT = ("plot_paper.py: matplotlib is not installed for {}; install it with "
                "'apt-get install python3-matplotlib' or 'python3 -m pip install matplotlib'")

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter
except ImportError:
    print(INSTALL_HINT.format(sys.executable))
    sys.exit(3)

DPI = 100
FIGSIZE = (7.0, 4.2)  # inches: 700 x 420 pixels at DPI

# fig number -> (scenario, what to plot, y limits, the paper's caption)
FIGURES = {
    1: ("smooth", "sigma", (-1e-5, 1e-5),
        "Fig. 1. Smooth asymptotic second order SMC: \u03c3 versus time (high resolution)"),
    2: ("smooth", "f", (-2.0, 2.0),
        "Fig. 2. Smooth asymptotic second order SMC: f(\u03c3, t) and "
        "$\\hat f_{smooth}$ versus time"),
    3: ("smooth", "u", (-5.0, 10.0),
        "Fig. 3. Smooth asymptotic second order SMC: control u[kT] and control derivative"),
    4: ("smooth_actuator", "sigma", (-1e-5, 1e-5),
        "Fig. 4. Smooth asymptotic second order SMC with unmodeled dynamics: \u03c3 versus time"),
    5: ("smooth_actuator", "u", (-5.0, 10.0),
        "Fig. 5. Smooth asymptotic second order SMC with unmodeled dynamics: control u[kT] "
        "and control derivative"),
    6: ("super_twisting", "sigma", (-1e-5, 1e-5),
        "Fig. 6. Super-twist SMC: \u03c3 versus time (high resolution)"),
    7: ("super_twisting", "u_dot", (-5.0, 5.0),
        "Fig. 7. Super-twist SMC: control derivative (u[(k+1)T] \u2212 u[kT])/T"),
    8: ("super_twisting_actuator", "sigma", (-1e-4, 1e-4),
        "Fig. 8. Super-twist SMC with unmodeled dynamics: \u03c3 versus time (high resolution)"),
    9: ("super_twisting_actuator", "u_dot", (-5.0, 5.0),
        "Fig. 9. Super-twist SMC with unmodeled dynamics: control derivative"),
}


def read_columns(path):
    """A CSV file with a header as {column: [float]} (an empty cell is NaN)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = [[] for _ in header]
        for row in reader:
            for i, cell in enumerate(row):
                cols[i].append(float(cell) if cell else math.nan)
    return dict(zip(header, cols))


def wrap_title(text, width=78):
    words, lines, line = text.split(" "), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    lines.append(line)
    return "\n".join(lines)


def new_axes(title):
    fig, ax = plt.subplots(figsize=FIGSIZE, dpi=DPI)
    ax.set_title(wrap_title(title), fontsize=9.5)
    ax.set_xlabel("Time (sec)")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    return fig, ax


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(f"plot_paper.py: wrote {path}")


def plot_trace_figure(number, trace, out_dir):
    scenario, what, ylim, caption = FIGURES[number]
    t = trace["t"]
    fig, ax = new_axes(caption)
    # Dense lines (20 000 samples) are drawn rasterized at the figure's resolution anyway;
    # a thin line width keeps the chattering readable.
    if what == "sigma":
        ax.plot(t, trace["sigma"], color="tab:blue", linewidth=0.6, rasterized=True)
        ax.set_ylabel("\u03c3")
        # Tick labels written out ("7.5e-06"), as on the paper's axes, instead of an offset
        # factor above the axis.
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: "0" if v == 0 else f"{v:.2g}"))
    elif what == "f":
        ax.plot(t, trace["f"], color="tab:blue", linewidth=1.2, label="disturbance f(t)")
        ax.plot(t, trace["f_hat_smooth"], color="tab:red", linewidth=1.0, linestyle="--",
                label="disturbance estimate $\\hat f_{smooth}$")
        ax.legend(loc="upper right", fontsize=8)
    elif what == "u":
        ax.plot(t, trace["u"], color="tab:blue", linewidth=1.0, label="control u(t)")
        ax.plot(t, trace["u_dot"], color="tab:red", linewidth=0.6, rasterized=True,
                label="control derivative $\\dot u(t)$")
        ax.legend(loc="upper right", fontsize=8)
    elif what == "u_dot":
        ax.plot(t, trace["u_dot"], color="tab:red", linewidth=0.4, rasterized=True)
        ax.set_ylabel("$\\dot u$ = (u[k+1] \u2212 u[k]) / T")
    ax.set_xlim(0.0, t[-1] + (t[1] - t[0]))
    ax.set_ylim(*ylim)
    fig.text(0.995, 0.005, f"hosm: scenario {scenario}", ha="right", va="bottom", fontsize=7,
             color="0.4")
    save(fig, os.path.join(out_dir, f"fig{number}.png"))


def plot_accuracy(data_dir, out_dir):
    points = os.path.join(data_dir, "accuracy_order.csv")
    slopes_path = os.path.join(data_dir, "accuracy_order_slopes.csv")
    if not (os.path.exists(points) and os.path.exists(slopes_path)):
        print(f"plot_paper.py: {points} or {slopes_path} missing, skipping accuracy_order.png")
        return
    with open(points, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(slopes_path, newline="") as f:
        slopes = {r["scenario"]: float(r["slope"]) for r in csv.DictReader(f)}
    series = {}
    for r in rows:
        series.setdefault(r["scenario"], ([], []))
        series[r["scenario"]][0].append(float(r["T"]))
        series[r["scenario"]][1].append(float(r["max_abs_sigma"]))

    fig, ax = plt.subplots(figsize=FIGSIZE, dpi=DPI)
    markers = {"smooth": "o", "super_twisting": "s", "first_order": "^"}
    for name, (T, acc) in series.items():
        ax.loglog(T, acc, marker=markers.get(name, "o"), linewidth=1.2,
                  label=f"{name} (slope {slopes.get(name, math.nan):.2f})")
    # Reference slopes 1 and 2, drawn a factor 4 below the super-twisting points so that they
    # do not hide them.
    if "super_twisting" in series:
        T, acc = series["super_twisting"]
        mid = len(T) // 2
        for p, style in ((2, ":"), (1, "-.")):
            ax.loglog(T, [0.25 * acc[mid] * (x / T[mid]) ** p for x in T], color="0.45",
                      linestyle=style, linewidth=1.0, label=f"reference $\\propto T^{p}$")
        ax.set_xticks(T)
        ax.set_xticklabels([f"{x * 1e3:g}e-3" for x in T])
        ax.minorticks_off()
    ax.set_xlabel("sample period T (s), \u03c4 = T/100")
    ax.set_ylabel("max |\u03c3| over [tf/2, tf]")
    ax.set_title("Accuracy order: |\u03c3| = O(T\u00b2) for second-order sliding (Sections III, "
                 "IV, VII)", fontsize=9.5)
    ax.grid(True, which="major", linewidth=0.4, alpha=0.5)
    ax.legend(fontsize=8, loc="lower right")
    save(fig, os.path.join(out_dir, "accuracy_order.png"))


ASYMPTOTIC_LABELS = {
    "observer_error": "observer |f \u2212 f\u0302|",
    "filter_stage1_error": "stage 1 |f\u0304 \u2212 z3|",
    "filter_stage2_error": "stage 2 |z3 \u2212 z1|",
    "max_abs_eps_rate": "|d\u03b5/dt|",
    "max_abs_sigma": "|\u03c3|",
}


def plot_accuracy_asymptotic(data_dir, out_dir):
    """accuracy_order_asymptotic.png: max|sigma| of smooth, smooth_no_filter,
    smooth_levant_filter and super_twisting
    down to T = 3.9e-6 s (left), and the chain of quantities of smooth (right), each labelled
    with its slope over the paper's range and over the asymptotic range."""
    points = os.path.join(data_dir, "accuracy_order_asymptotic_points.csv")
    slopes_path = os.path.join(data_dir, "accuracy_order_asymptotic.csv")
    if not (os.path.exists(points) and os.path.exists(slopes_path)):
        print(f"plot_paper.py: {points} or {slopes_path} missing, "
              "skipping accuracy_order_asymptotic.png")
        return
    series = {}
    with open(points, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["scenario"], r["quantity"])
            series.setdefault(key, ([], []))
            series[key][0].append(float(r["T"]))
            series[key][1].append(float(r["value"]))
    slopes = {}
    with open(slopes_path, newline="") as f:
        for r in csv.DictReader(f):
            slopes.setdefault((r["scenario"], r["quantity"]), []).append(
                (float(r["T_max"]), float(r["slope"])))

    def label(name, key):
        parts = [f"{s:.2f}" for _, s in sorted(slopes.get(key, []), reverse=True)]
        return f"{name} ({' / '.join(parts)})" if parts else name

    fig, (left, right) = plt.subplots(1, 2, figsize=FIGSIZE, dpi=DPI)
    for ax in (left, right):
        ax.axvline(2.5e-4, color="0.6", linewidth=0.8, linestyle="--")
        ax.grid(True, which="major", linewidth=0.4, alpha=0.5)
        ax.set_xlabel("sample period T (s)", fontsize=8)
        ax.tick_params(labelsize=7)
    for scenario, marker in (("smooth", "o"), ("smooth_no_filter", "s"),
                             ("smooth_levant_filter", "D"), ("super_twisting", "^")):
        key = (scenario, "max_abs_sigma")
        if key in series:
            T, v = series[key]
            left.loglog(T, v, marker=marker, markersize=3, linewidth=1.1,
                        label=label(scenario, key))
    key = ("super_twisting", "max_abs_sigma")
    if key in series:
        T, v = series[key]
        ref = min(range(len(T)), key=lambda i: T[i])
        for p, style in ((2, ":"), (1.5, "-.")):
            left.loglog(T, [0.1 * v[ref] * (x / T[ref]) ** p for x in T], color="0.45",
                        linestyle=style, linewidth=0.9, label=f"$\\propto T^{{{p:g}}}$")
    left.set_ylabel("max |\u03c3| over [tf/2, tf]", fontsize=8)
    left.set_title("max|\u03c3| (slope paper range / asymptotic)", fontsize=8)
    left.legend(fontsize=6, loc="lower right")
    for quantity, name in ASYMPTOTIC_LABELS.items():
        key = ("smooth", quantity)
        if key in series:
            T, v = series[key]
            right.loglog(T, v, marker="o", markersize=3, linewidth=1.1, label=label(name, key))
    right.set_title("smooth: the chain observer \u2192 filter \u2192 \u03b5 \u2192 \u03c3",
                    fontsize=8)
    right.legend(fontsize=6, loc="lower right")
    save(fig, os.path.join(out_dir, "accuracy_order_asymptotic.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True,
                        help="directory with the CSV files of paper_figures and accuracy_order")
    parser.add_argument("--figures", help="where to write the PNG files (default: --out)")
    args = parser.parse_args()
    data_dir = args.out
    out_dir = args.figures or data_dir
    if not os.path.isdir(data_dir):
        print(f"plot_paper.py: error: {data_dir} is not a directory", file=sys.stderr)
        return 2
    os.makedirs(out_dir, exist_ok=True)

    traces = {}
    for number in sorted(FIGURES):
        scenario = FIGURES[number][0]
        if scenario not in traces:
            path = os.path.join(data_dir, f"trace_{scenario}.csv")
            traces[scenario] = read_columns(path) if os.path.exists(path) else None
        if traces[scenario] is None:
            print(f"plot_paper.py: trace_{scenario}.csv missing, skipping fig{number}.png")
            continue
        plot_trace_figure(number, traces[scenario], out_dir)
    plot_accuracy(data_dir, out_dir)
    plot_accuracy_asymptotic(data_dir, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
