#!/usr/bin/python3
"""Plots the figures of `nvt_studies` (thesis Figs. 8.6, 8.7, 8.9a, 8.9b) from its CSV files.

usage: /usr/bin/python3 scripts/plot_nvt_studies.py DIR     (DIR: the --out of nvt_studies)
Writes figure_8_6.png, figure_8_7.png, figure_8_9b.png and, when their CSV files are there,
figure_8_9a.png and raw_cube_edges.png (the raw-points study's cube) into DIR.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {name: [float(r[name]) for r in rows] for name in rows[0]}


def main(directory):
    if os.path.exists(os.path.join(directory, "figure_8_7.csv")):
        sphere_figures(directory)
    convergence_figure(directory)
    raw_cube_figure(directory)


def sphere_figures(directory):
    fig7 = columns(os.path.join(directory, "figure_8_7.csv"))
    plt.figure(figsize=(5, 3.6))
    plt.plot(fig7["sigma"], fig7["e_v_noisy"], "o--", label="noisy")
    plt.plot(fig7["sigma"], fig7["e_v_denoised"], "o-", label="denoised")
    plt.plot(fig7["sigma"], [0.984, 0.983, 0.982, 0.9811], "s:", label="thesis, denoised")
    plt.xlabel("noise σ / ℓ_a (random directions)")
    plt.ylabel("E_v (8.18)")
    plt.title("Fig. 8.7: shrinkage of the unit sphere")
    plt.legend()
    plt.tight_layout()
    plt.savefig(os.path.join(directory, "figure_8_7.png"), dpi=120)

    fig9 = columns(os.path.join(directory, "figure_8_9b.csv"))
    plt.figure(figsize=(5, 3.6))
    plt.semilogx(fig9["iterations"], fig9["e_v"], "o-")
    plt.xlabel("iterations")
    plt.ylabel("E_v (8.18)")
    plt.title("Fig. 8.9b: E_v over the iterations (σ = 0.25 ℓ_a)")
    plt.tight_layout()
    plt.savefig(os.path.join(directory, "figure_8_9b.png"), dpi=120)

    fig6 = columns(os.path.join(directory, "figure_8_6.csv"))
    _, left = plt.subplots(figsize=(5, 3.6))
    left.semilogx(fig6["nu"], fig6["e_v"], "o-", color="tab:blue")
    left.set_xlabel("ν / ℓ_a")
    left.set_ylabel("E_v (8.18)", color="tab:blue")
    right = left.twinx()
    right.semilogx(fig6["nu"], fig6["rms"], "s--", color="tab:red")
    right.set_ylabel("RMS distance to the sphere", color="tab:red")
    plt.title("Fig. 8.6: the effect of ν (100 iterations)")
    plt.tight_layout()
    plt.savefig(os.path.join(directory, "figure_8_6.png"), dpi=120)


def convergence_figure(directory):
    path = os.path.join(directory, "figure_8_9a.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        rows = list(csv.DictReader(f))
    plt.figure(figsize=(5, 3.6))
    plt.semilogx([float(r["iterations"]) for r in rows], [float(r["ours"]) for r in rows], "o-", label="ours")
    rimls = [(float(r["iterations"]), float(r["rimls"])) for r in rows if r["rimls"]]
    if rimls:
        plt.semilogx([x for x, _ in rimls], [y for _, y in rimls], "s--", label="RIMLS (MeshLab), repeated")
    plt.xlabel("iterations")
    plt.ylabel("MAD (8.20), degrees")
    plt.title("Fig. 8.9a: MAD over the iterations (cube, σ = 0.13 ℓ_a)")
    plt.legend()
    plt.tight_layout()
    plt.savefig(os.path.join(directory, "figure_8_9a.png"), dpi=120)


def raw_cube_figure(directory):
    """The cube of the raw-points study seen from a corner, each point at its output position and
    colored by its normal's angle to the nearer face through its clean point (one fixed scale)."""
    path = os.path.join(directory, "cube_raw_edges.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        rows = list(csv.DictReader(f))
    panels = [("start", "noisy input, PCA normals"), ("bilateral", "CGAL bilateral (3 passes)"),
              ("ours", "ours, defaults")]
    fig = plt.figure(figsize=(12, 4.4))
    for index, (tag, title) in enumerate(panels):
        points = [r for r in rows if r["method"] == tag]
        axes = fig.add_subplot(1, len(panels), index + 1, projection="3d")
        dots = axes.scatter([float(r["x"]) for r in points], [float(r["y"]) for r in points],
                            [float(r["z"]) for r in points], c=[float(r["normal_error"]) for r in points],
                            cmap="viridis", vmin=0.0, vmax=30.0, s=4, depthshade=False)
        axes.view_init(elev=28, azim=40)
        axes.set_box_aspect((1, 1, 1))
        axes.set_axis_off()
        axes.set_title(title)
    bar = fig.colorbar(dots, ax=fig.axes, shrink=0.7, pad=0.02)
    bar.set_label("normal error, degrees (clipped at 30)")
    plt.savefig(os.path.join(directory, "raw_cube_edges.png"), dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
