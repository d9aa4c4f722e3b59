#!/usr/bin/python3
"""Figures 6.7-6.9: points colored by the maximum principal curvature, omega^Tau left, omega^RBF right.

Reads the "x y z k1_tau k1_rbf" files that `density_weight_studies --study models --out DIR`
writes and renders one PNG per file next to it (headless, Debian python3-matplotlib).

usage: /usr/bin/python3 scripts/plot_curvature_models.py DIR
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def render(path):
    data = np.loadtxt(path, ndmin=2)
    xyz, values = data[:, :3], data[:, 3:5]
    finite = np.isfinite(values)
    # Colors from blue (low) to yellow (high) as in the thesis; limits at the 2nd and 98th
    # percentiles of both columns, so that a few edge points do not wash out the rest.
    low, high = np.percentile(values[finite], [2, 98])
    fig = plt.figure(figsize=(12, 6))
    for column, title in ((0, "omega Tau (6.17)"), (1, "omega RBF (6.18)")):
        axis = fig.add_subplot(1, 2, column + 1, projection="3d")
        shown = finite[:, column]
        scatter = axis.scatter(xyz[shown, 0], xyz[shown, 1], xyz[shown, 2], c=values[shown, column],
                               cmap="viridis", vmin=low, vmax=high, s=2, linewidths=0)
        axis.set_title(f"{title}: range [{np.nanmin(values[:, column]):.2f}, {np.nanmax(values[:, column]):.2f}]")
        axis.set_box_aspect(np.ptp(xyz, axis=0) + 1e-9)
        axis.set_axis_off()
    fig.colorbar(scatter, ax=fig.axes, shrink=0.6, label="max principal curvature (clipped to 2-98 %)")
    name = os.path.basename(path)[: -len("_mpc.xyz")]
    fig.suptitle(f"{name}: maximum principal curvature, Taubin's shape operator")
    png = os.path.splitext(path)[0] + ".png"
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png


def main(directory):
    files = sorted(glob.glob(os.path.join(directory, "*_mpc.xyz")))
    if not files:
        sys.exit(f"plot_curvature_models: no *_mpc.xyz in {directory}")
    for path in files:
        print("wrote", render(path))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
