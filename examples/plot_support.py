"""What the application examples' plot scripts share (plot_cascade.py, plot_dc_motor.py,
plot_two_link_arm.py): the command line, importing matplotlib, reading a traces file and
metrics.csv, and finishing and saving the 3x2 figure."""

import argparse
import csv
import os
import sys
from collections import OrderedDict


def parse_args(doc, program):
    """--out DIR (what `program` wrote) and --figures FIGDIR (default DIR)."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--out", required=True, help=f"directory written by {program}")
    parser.add_argument("--figures", help=f"where to write {program}.png (default: --out)")
    args = parser.parse_args()
    return args.out, args.figures or args.out


def pyplot(script):
    """matplotlib.pyplot on the Agg backend, or None (with a message) when it is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"{script}: matplotlib is not installed "
              "(apt-get install python3-matplotlib, or pip install matplotlib)", file=sys.stderr)
        return None
    return plt


def read_runs(path, key_columns, key):
    """The traces file as {key(row): {column: [float, ...]}}, in file order; the columns in
    key_columns name the run and are not kept."""
    runs = OrderedDict()
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            r = runs.setdefault(key(row), {k: [] for k in row if k not in key_columns})
            for k, v in row.items():
                if k not in key_columns:
                    r[k].append(float(v))
    return runs


def read_metrics(path, key_column):
    """metrics.csv as {row[key_column]: row}."""
    with open(path, newline="") as f:
        return {row[key_column]: row for row in csv.DictReader(f)}


def finish(fig, axes, title, figures, program, script, dpi, legend_size):
    """Grid and legend on every axis, t on the bottom row, the title; writes FIGDIR/program.png."""
    for ax in axes.ravel():
        ax.grid(True, linewidth=0.3)
        ax.legend(fontsize=legend_size, loc="upper right")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    os.makedirs(figures, exist_ok=True)
    path = os.path.join(figures, f"{program}.png")
    fig.savefig(path, dpi=dpi)
    print(f"{script}: wrote {path}")
    return 0
