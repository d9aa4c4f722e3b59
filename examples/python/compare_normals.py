"""Normals of a noisy CAD sample by this package and by Open3D, against the exact normals.

Computes PCA, jet (CGAL's jet_estimate_normals) and robust normals with the package's Python
module and PCA normals with Open3D on the same points and the same k, prints each method's
angular error (normals compared as lines: the sign is free) and time, and plots the cumulative
error distributions with matplotlib.

The sample is an L-shaped prism from the package's synthetic sets (exact normals, sharp edges)
with Gaussian noise along the normals; --mesh uses the vertices of an OFF mesh instead (e.g.
CGAL's fandisk.off), with area-weighted face normals as the truth.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_normals.py \
        [--mesh fandisk.off] [--noise 0.2] [--k 16] [--output compare_normals.png]
"""
import argparse
import time

import matplotlib
matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

import psx  # noqa: E402


def read_off(path):
    """Vertices (v, 3) and triangles (f, 3) of an OFF file (polygons fanned into triangles)."""
    with open(path) as stream:
        words = [line.split() for line in stream if line.strip() and not line.startswith("#")]
    if words[0][0] != "OFF":
        raise ValueError(path + ": not an OFF file")
    header = words[1] if len(words[0]) == 1 else words[0][1:]
    v, f = int(header[0]), int(header[1])
    start = 2 if len(words[0]) == 1 else 1
    vertices = np.array([row[:3] for row in words[start:start + v]], dtype=float)
    triangles = []
    for row in words[start + v:start + v + f]:
        corners = list(map(int, row[1:1 + int(row[0])]))
        triangles += [[corners[0], corners[i], corners[i + 1]] for i in range(1, len(corners) - 1)]
    return vertices, np.array(triangles)


def mesh_sample(path):
    """The mesh's vertices and their area-weighted normals (the sum of the incident faces' cross products)."""
    vertices, triangles = read_off(path)
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    face_normals = np.cross(b - a, c - a)  # length: twice the area
    normals = np.zeros_like(vertices)
    for i in range(3):
        np.add.at(normals, triangles[:, i], face_normals)
    lengths = np.linalg.norm(normals, axis=1)
    used = lengths > 0
    return vertices[used], normals[used] / lengths[used, None]


def prism_sample():
    """An L-shaped prism: six walls, a floor and a roof, exact normals."""
    outline = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    prism = psx.generate_prism(outline, 1.0, spacing=0.02, seed=1)
    return prism["points"], prism["normals"]


def line_errors(normals, truth):
    """Angles in degrees between the normals' lines and the truth's (0 to 90)."""
    degrees = psx.angular_deviations(normals, truth)
    return np.minimum(degrees, 180.0 - degrees)


def open3d_pca_normals(points, k):
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    # Open3D counts the point itself among its k nearest: k + 1 gives the package's neighborhood.
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=k + 1))
    return np.asarray(cloud.normals)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh", help="an OFF mesh whose vertices are the sample (default: an L prism)")
    parser.add_argument("--noise", type=float, default=0.2, help="noise in units of the mean spacing")
    parser.add_argument("--k", type=int, default=16, help="neighbors of every estimator")
    parser.add_argument("--output", default="compare_normals.png", help="the plot")
    args = parser.parse_args()

    # [use]
    clean, truth = mesh_sample(args.mesh) if args.mesh else prism_sample()
    points, spacing = psx.add_gaussian_noise(clean, truth, args.noise, seed=2)
    print("%d points, noise %.2f x spacing %.4g, k = %d" % (len(points), args.noise, spacing, args.k))

    methods = {
        "psx PCA": lambda: psx.estimate_pca_normals(points, k=args.k),
        "psx jet (CGAL)": lambda: psx.estimate_jet_normals(points, k=args.k),
        "psx robust": lambda: psx.estimate_robust_normals(points, k=args.k),
        "Open3D PCA": lambda: open3d_pca_normals(points, args.k),
    }
    # [use]
    errors = {}
    print("%-16s %9s %9s %12s %9s" % ("method", "mean (°)", "median", "share < 5°", "time (s)"))
    for name, estimate in methods.items():
        start = time.perf_counter()
        normals = estimate()
        seconds = time.perf_counter() - start
        errors[name] = line_errors(normals, truth)
        e = errors[name]
        print("%-16s %9.2f %9.2f %11.1f%% %9.3f" % (name, e.mean(), np.median(e), 100 * np.mean(e < 5), seconds))

    figure, axes = plt.subplots(figsize=(6, 4))
    for name, e in errors.items():
        axes.plot(np.sort(e), np.linspace(0, 1, len(e), endpoint=False), label=name)
    axes.set_xscale("log")
    axes.set_xlabel("angular error (degrees)")
    axes.set_ylabel("share of points")
    axes.set_title("Normals of a noisy CAD sample (k = %d)" % args.k)
    axes.legend()
    figure.tight_layout()
    figure.savefig(args.output, dpi=120)
    print("wrote " + args.output)


if __name__ == "__main__":
    main()
