#!/usr/bin/python3
"""Renders the kappa sweep of `vsa_studies --study kappa` (thesis Fig. 5.8), headless.

Reads DIR/kappa_<model>_<kappa>.xyz ("# x y z proxy": the segmentation) and the matching .off
(the reconstructed polygonal surface) and writes DIR/vsa_kappa_<model>.png: one column per
kappa, the segmentation (points colored by proxy) above its reconstruction (faces in flat
colors, shaded by their normals).

usage: /usr/bin/python3 scripts/plot_vsa_kappa.py DIR
"""
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from psx_figures import draw_mesh, frame, label_colors, read_off  # noqa: E402


def point_panel(axis, xyz, labels, title):
    assigned = labels >= 0
    colors = label_colors(labels[assigned])
    axis.scatter(xyz[~assigned, 0], xyz[~assigned, 1], xyz[~assigned, 2], c="0.8", s=1.0, linewidths=0)
    # Points that hold a proxy but few of their region (the seeds) drawn large.
    size = 2.0 if assigned.sum() > 0.5 * len(labels) else 16.0
    axis.scatter(xyz[assigned, 0], xyz[assigned, 1], xyz[assigned, 2], c=colors, s=size, linewidths=0)
    axis.set_title(title, fontsize=9)


def mesh_panel(axis, off_path, title):
    vertices, faces = read_off(off_path) if os.path.exists(off_path) else (np.zeros((0, 3)), [])
    if faces:
        draw_mesh(axis, vertices, faces)
    axis.set_title("%s: %d faces" % (title, len(faces)), fontsize=9)


def load(xyz_path):
    data = np.loadtxt(xyz_path, ndmin=2, comments="#")
    return data[:, :3], data[:, 3].astype(int)


def save(fig, title, top, png):
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0, 1, top))
    fig.savefig(png, dpi=90)
    plt.close(fig)
    return png


def render_kappa(directory, model, runs):
    fig = plt.figure(figsize=(3.2 * len(runs), 6.6))
    for column, (kappa, xyz_path) in enumerate(runs):
        xyz, labels = load(xyz_path)
        low, high = xyz.min(axis=0), xyz.max(axis=0)
        top = fig.add_subplot(2, len(runs), column + 1, projection="3d")
        point_panel(top, xyz, labels, "kappa %s: %d proxies" % (kappa, len(set(labels))))
        bottom = fig.add_subplot(2, len(runs), len(runs) + column + 1, projection="3d")
        mesh_panel(bottom, os.path.splitext(xyz_path)[0] + ".off", "reconstruction")
        frame(top, low, high)
        frame(bottom, low, high)
    return save(fig, "%s: the effect of kappa (segmentation above, reconstruction below)" % model, 0.95,
                os.path.join(directory, "vsa_kappa_%s.png" % model))


def render_pipeline(directory, model, steps):
    panels = len(steps) + (1 if os.path.exists(os.path.splitext(steps[-1][1])[0] + ".off") else 0)
    fig = plt.figure(figsize=(3.2 * panels, 3.6))
    low = high = None
    for column, (step, xyz_path) in enumerate(steps):
        xyz, labels = load(xyz_path)
        low, high = xyz.min(axis=0), xyz.max(axis=0)
        axis = fig.add_subplot(1, panels, column + 1, projection="3d")
        proxies = len(set(labels[labels >= 0]))
        point_panel(axis, xyz, labels, "%s: %d proxies" % (step.split("_", 1)[1].replace("_", " "), proxies))
        frame(axis, low, high)
    if panels > len(steps):
        axis = fig.add_subplot(1, panels, panels, projection="3d")
        mesh_panel(axis, os.path.splitext(steps[-1][1])[0] + ".off", "surface")
        frame(axis, low, high)
    return save(fig, "%s: seeding, flood, split and merge, segmentation, reconstruction" % model, 0.9,
                os.path.join(directory, "vsa_pipeline_%s.png" % model))


def collect(directory, prefix, pattern):
    found = {}
    for path in glob.glob(os.path.join(directory, prefix + "_*.xyz")):
        match = re.match(prefix + pattern, os.path.basename(path))
        if match:
            found.setdefault(match.group(1), []).append((match.group(2), path))
    return found


def main(arguments):
    if len(arguments) != 1:
        sys.exit(__doc__)
    directory = arguments[0]
    kappa_runs = collect(directory, "kappa", r"_(.+)_([0-9.eE+-]+)\.xyz$")
    pipelines = collect(directory, "pipeline", r"_([^_]+)_([0-9]+_.+)\.xyz$")
    if not kappa_runs and not pipelines:
        sys.exit("no kappa_*.xyz or pipeline_*.xyz in " + directory)
    for model, runs in sorted(kappa_runs.items()):
        runs.sort(key=lambda run: float(run[0]))
        print("wrote", render_kappa(directory, model, runs))
    for model, steps in sorted(pipelines.items()):
        steps.sort()
        print("wrote", render_pipeline(directory, model, steps))


if __name__ == "__main__":
    main(sys.argv[1:])
