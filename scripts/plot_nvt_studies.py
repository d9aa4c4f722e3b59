#!/usr/bin/python3
"""Plots the figures of `nvt_studies` (thesis Figs. 8.6, 8.7, 8.9a, 8.9b) from its CSV files.

usage: /usr/bin/python3 scripts/plot_nvt_studies.py DIR     (DIR: the --out of nvt_studies)
Writes figure_8_6.png, figure_8_7.png, figure_8_9b.png and, when its CSV is there, figure_8_9a.png
into DIR.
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


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
