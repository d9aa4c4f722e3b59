#!/usr/bin/python3
"""Renders the Figure 3.17 study of `grid_studies --study fig3.17 --out DIR`, headless.

Reads DIR/fig3_17.json and writes DIR/grid_fig3_17.png: for each building method (a)-(d), the
percentage of points whose 1st, 1st-2nd, ..., 1st-8th nearest neighbors all lie in their
one-ring, as grouped bars, with each method's mean build time in the legend. Reads
DIR/stable_grids.txt and writes DIR/grid_stable_states.png: the points of a stable 20 x 20 grid
at their positions, the grid's rows and columns drawn as polylines, built by (a) and by (d).

usage: /usr/bin/python3 scripts/plot_grid.py DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

NAMES = {
    "a": "(a) direct (Theorem 3)",
    "b": "(b) sorting lines (Algorithm 3)",
    "c": "(c) odd-even steps",
    "d": "(d) largest energy gain",
}


def main(directory):
    with open(os.path.join(directory, "fig3_17.json")) as f:
        study = json.load(f)
    methods = study["methods"]
    m = np.arange(1, 9)
    width = 0.8 / len(methods)
    fig, ax = plt.subplots(figsize=(8, 4))
    for i, method in enumerate(methods):
        label = "%s, %.2f ms" % (NAMES[method["method"]], 1e3 * method["seconds"])
        ax.bar(m + (i - 1.5) * width, method["percent"], width, label=label)
    ax.set_xticks(m)
    ax.set_xticklabels(["1st"] + ["1st-%d" % k for k in range(2, 9)])
    ax.set_xlabel("nearest neighbors that all lie in the one-ring")
    ax.set_ylabel("points (%)")
    ax.set_title("%d sets of %d random points in the unit square, %d placements each"
                 % (study["sets"], study["points"], study["placements"]))
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join(directory, "grid_fig3_17.png")
    fig.savefig(out, dpi=110)
    print(out)
    stable_grids(directory)


def stable_grids(directory):
    """Two panels: each stable grid's rows (x grows along them) and columns (y grows)."""
    rows = {}
    with open(os.path.join(directory, "stable_grids.txt")) as f:
        for line in f:
            method, x, y, c0, c1 = line.split()
            rows.setdefault(method, []).append((float(x), float(y), int(c0), int(c1)))
    fig, axes = plt.subplots(1, len(rows), figsize=(5 * len(rows), 5))
    for ax, (method, points) in zip(np.atleast_1d(axes), sorted(rows.items())):
        cell = {(c0, c1): (x, y) for x, y, c0, c1 in points}
        side = max(max(c0, c1) for _, _, c0, c1 in points) + 1
        for k in range(side):
            row = [cell[(j, k)] for j in range(side) if (j, k) in cell]
            column = [cell[(k, j)] for j in range(side) if (k, j) in cell]
            ax.plot(*zip(*row), color="tab:blue", linewidth=0.7)
            ax.plot(*zip(*column), color="tab:red", linewidth=0.7)
        ax.scatter([p[0] for p in points], [p[1] for p in points], s=6, color="black", zorder=3)
        ax.set_title("%s:\nrows (blue, x grows), columns (red, y grows)" % NAMES[method], fontsize=9)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    out = os.path.join(directory, "grid_stable_states.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
