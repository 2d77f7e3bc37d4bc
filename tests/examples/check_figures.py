#!/usr/bin/env python3
"""Check the figures of examples/plot_paper.py (ctest examples_figures).

    check_figures.py DIR [--size WxH NAME.png ...]

Every one of fig1.png ... fig9.png, accuracy_order.png and accuracy_order_asymptotic.png must exist in DIR, be a PNG image of
the size plot_paper.py draws (700 x 420 pixels), and not be blank: enough of it differs from the
white background, and the plotted data (coloured, non-grey pixels) covers a real part of it.
Exits 0 when all pass, 1 otherwise, printing one line per figure.

With --size WxH and names (the application examples' figures, e.g. cascade.png), those figures
are checked the same way at that size instead.
"""

import os
import sys

import matplotlib.image as mpimg
import numpy as np

NAMES = [f"fig{i}.png" for i in range(1, 10)] + ["accuracy_order.png",
                                                  "accuracy_order_asymptotic.png"]
WIDTH, HEIGHT = 700, 420
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def check(path, width=WIDTH, height=HEIGHT):
    """A list of problems with one figure (empty when it is fine)."""
    if not os.path.exists(path):
        return ["missing"]
    with open(path, "rb") as f:
        if f.read(8) != PNG_SIGNATURE:
            return ["not a PNG file"]
    problems = []
    size = os.path.getsize(path)
    if size < 10_000:
        problems.append(f"only {size} bytes")
    if size > 250_000:
        problems.append(f"{size} bytes, too large to commit")
    img = mpimg.imread(path)
    if img.shape[0] != height or img.shape[1] != width:
        problems.append(f"size {img.shape[1]}x{img.shape[0]}, expected {width}x{height}")
    rgb = img[:, :, :3].astype(float)
    ink = np.any(rgb < 0.95, axis=2).mean()  # anything not (near) white
    spread = rgb.max(axis=2) - rgb.min(axis=2)
    colour = (spread > 0.25).mean()  # data lines are coloured; axes, text and grid are grey
    if ink < 0.02:
        problems.append(f"nearly blank: {ink:.1%} non-white pixels")
    if colour < 0.002:
        problems.append(f"no plotted data: {colour:.2%} coloured pixels")
    return problems


def main():
    names, width, height = NAMES, WIDTH, HEIGHT
    if len(sys.argv) >= 5 and sys.argv[2] == "--size":
        try:
            width, height = (int(v) for v in sys.argv[3].split("x"))
        except ValueError:
            print(__doc__)
            return 2
        names = sys.argv[4:]
    elif len(sys.argv) != 2:
        print(__doc__)
        return 2
    failed = 0
    for name in names:
        problems = check(os.path.join(sys.argv[1], name), width, height)
        print(f"check_figures.py: {name}: {'ok' if not problems else '; '.join(problems)}")
        failed += bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
