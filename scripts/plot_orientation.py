#!/usr/bin/python3
"""Draws the manual's orientation figure from the files `orientation_benchmark --figure-data DIR`
writes: oni and hippo1, the points whose normal sign disagrees with the file's in red, for
CGAL's mst_orient_normals (top row) and orient_normals (bottom row).

usage: /usr/bin/python3 scripts/plot_orientation.py DIR OUT.png
"""
import sys

import matplotlib
import numpy

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The view of each model: the two coordinates plotted (oni faces -z, hippo1 is seen from the side).
VIEWS = {"oni": (0, 1), "hippo1": (0, 2)}


def main(directory, output):
    figure, axes = plt.subplots(2, 2, figsize=(8, 7.5))
    for column, model in enumerate(VIEWS):
        data = numpy.loadtxt("%s/orientation_%s.txt" % (directory, model))
        a, b = VIEWS[model]
        for row, (name, index) in enumerate((("CGAL mst_orient_normals", 4), ("orient_normals", 3))):
            wrong = data[:, index] < 0.5
            ax = axes[row][column]
            ax.scatter(data[~wrong, a], data[~wrong, b], s=1.5, c="0.6", linewidths=0)
            ax.scatter(data[wrong, a], data[wrong, b], s=3, c="red", linewidths=0)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title("%s, %s: %.1f %% agree" % (model, name, 100. * (1. - wrong.mean())), fontsize=9)
    figure.suptitle("Normal signs against the file's normals (red: disagree)", fontsize=10)
    figure.tight_layout()
    figure.savefig(output, dpi=90)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
