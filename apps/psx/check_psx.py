#!/usr/bin/python3
"""Value tests of the psx commands: each runs psx on an input with a known answer (a sphere, a
cube, CGAL's fandisk with the thesis's table), reads what psx printed and wrote, and checks the
values against that answer or a stated floor. One case per CTest test.

usage: check_psx.py CASE --psx PSX --scripts SCRIPTS_DIR --data DATA_DIR --work WORK_DIR
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

arguments = argparse.ArgumentParser()
arguments.add_argument("case")
arguments.add_argument("--psx", required=True)
arguments.add_argument("--scripts", required=True)
arguments.add_argument("--data", required=True)
arguments.add_argument("--work", required=True)
options = arguments.parse_args()
sys.path.insert(0, options.scripts)
import psx_figures  # noqa: E402  (its PLY, OFF and XYZ readers)

os.makedirs(options.work, exist_ok=True)
failures = []


def check(condition, what):
    print(("ok:     " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def work(name):
    return os.path.join(options.work, name)


def psx(*words, expect=0):
    """Runs psx; returns its stdout. Fails the case on another exit code than `expect`."""
    command = [options.psx] + [str(w) for w in words]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sys.stderr.write(done.stderr)
    if expect is not None and done.returncode != expect:
        print("FAILED: %s exited with %d, not %d" % (" ".join(command), done.returncode, expect))
        sys.exit(1)
    return done.stdout


def psx_json(*words, expect=0):
    return json.loads(psx(*words, "--json", expect=expect))


def read(path):
    return psx_figures.read_point_file(path)


def write_xyz(path, xyz, normals=None):
    with open(path, "w") as f:
        for i, p in enumerate(xyz):
            extra = "" if normals is None else " %.17g %.17g %.17g" % tuple(normals[i])
            f.write("%.17g %.17g %.17g%s\n" % (p[0], p[1], p[2], extra))


def fibonacci_sphere(n, radius):
    """n points spread evenly on a sphere (the golden-angle spiral), and their outward normals."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    phi = math.pi * (3.0 - math.sqrt(5.0)) * i
    r = np.sqrt(1.0 - z * z)
    normals = np.column_stack([r * np.cos(phi), r * np.sin(phi), z])
    return radius * normals, normals


def cube_samples(side_samples):
    """A grid of side_samples^2 points on each face of the cube [-0.5, 0.5]^3, the faces' normals,
    and whether each point lies within one spacing of an edge."""
    t = (np.arange(side_samples) + 0.5) / side_samples - 0.5
    u, v = [a.ravel() for a in np.meshgrid(t, t)]
    points, normals = [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            p = np.zeros((u.size, 3))
            p[:, axis] = 0.5 * sign
            p[:, (axis + 1) % 3] = u
            p[:, (axis + 2) % 3] = v
            n = np.zeros((u.size, 3))
            n[:, axis] = sign
            points.append(p)
            normals.append(n)
    points, normals = np.vstack(points), np.vstack(normals)
    spacing = 1.0 / side_samples
    near_edge = np.sum(np.abs(points) > 0.5 - spacing, axis=1) >= 2
    return points, normals, near_edge


def distance_to_cube(points):
    """The distance of each point to the surface of the cube [-0.5, 0.5]^3."""
    q = np.abs(points) - 0.5
    outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
    inside = np.minimum(np.max(q, axis=1), 0.0)
    return outside - inside


def unoriented_angles(normals, truth):
    """Degrees between each normal and the true one, up to orientation."""
    cosine = np.abs(np.sum(normals * truth, axis=1)) / (
        np.linalg.norm(normals, axis=1) * np.linalg.norm(truth, axis=1))
    return np.degrees(np.arccos(np.clip(cosine, 0.0, 1.0)))


def roc_auc(score, positive):
    """The probability that a positive point scores above a negative one (ties count half)."""
    order = np.argsort(score, kind="mergesort")
    ranks = np.empty(len(score))
    ranks[order] = np.arange(1, len(score) + 1)
    s = np.asarray(score)[order]
    start = 0
    for end in range(1, len(s) + 1):  # average ranks of ties
        if end == len(s) or s[end] != s[start]:
            ranks[order[start:end]] = 0.5 * (start + 1 + end)
            start = end
    positives = np.count_nonzero(positive)
    negatives = len(score) - positives
    return (np.sum(ranks[positive]) - positives * (positives + 1) / 2.0) / (positives * negatives)


def normals_of(properties):
    return np.column_stack([properties["nx"], properties["ny"], properties["nz"]]).astype(float)


fandisk = os.path.join(options.data, "meshes", "fandisk.off")

# --- the cases -----------------------------------------------------------------------------------


def case_normals():
    """PCA (k-d tree and grid) and jet normals of a sphere: close to the radial directions, all
    turned outward by MST, the points kept in their order."""
    xyz, truth = fibonacci_sphere(2000, 1.0)
    write_xyz(work("sphere.xyz"), xyz)
    # 2000 even samples: 12 neighbors span about 8 degrees of the sphere; a plane fit through
    # them tilts by well under a degree, a jet fit less. The grid's neighbors are approximate
    # (its one-ring holds about a third of the 8 nearest), so its fit leans more.
    for method, extra, floor in (("pca", [], 1.0), ("pca", ["--backend", "grid"], 5.0), ("jet", [], 0.5)):
        name = "normals_%s%s.ply" % (method, "_grid" if extra else "")
        psx("normals", work("sphere.xyz"), work(name), "--method", method, "--k", 12, *extra)
        out_xyz, properties = read(work(name))
        normals = normals_of(properties)
        check(np.allclose(out_xyz, xyz, atol=1e-12), "%s: the points keep their order" % name)
        error = unoriented_angles(normals, truth)
        check(np.mean(error) < floor, "%s: mean error %.3f deg < %.1f deg" % (name, np.mean(error), floor))
        outward = np.mean(np.sum(normals * truth, axis=1) > 0.0)
        check(outward == 1.0, "%s: MST turned all normals outward (%.4f)" % (name, outward))
    psx("normals", work("sphere.xyz"), work("normals_unoriented.ply"), "--orient", "none", "--k", 12)
    error = unoriented_angles(normals_of(read(work("normals_unoriented.ply"))[1]), truth)
    check(np.mean(error) < 1.0, "--orient none: the same directions up to sign (%.3f deg)" % np.mean(error))


def case_neighborhoods():
    """Table B.2 (fandisk, vertex normals of the mesh, a = 0, b = inf): E_dim average 0.3549."""
    summary = psx_json("neighborhoods", fandisk, work("fandisk_sizes.ply"), "--normals", "mesh",
                       "--sigmoid-a", 0, "--sigmoid-b", "inf")
    check(summary["points"] == 6475, "6475 points (%d)" % summary["points"])
    # The thesis prints 0.3549; we reproduce it to four digits (the study's table).
    check(abs(summary["e_dim_avg"] - 0.3549) < 5e-4, "E_dim average %.5f = 0.3549 of Table B.2" % summary["e_dim_avg"])
    check(summary["failed_points"] == 0, "no point without a size")
    _, properties = read(work("fandisk_sizes.ply"))
    k_dim = properties["k_dim"]
    check(np.all((k_dim >= 6) & (k_dim <= 20)), "every k_dim in the scanned range [6, 20]")
    check(abs(np.mean(properties["e_dim"]) - summary["e_dim_avg"]) < 1e-5,
          "the written e_dim average %.6f is the printed one" % np.mean(properties["e_dim"]))


def case_density():
    """Taubin's shape operator on an evenly sampled sphere of radius 2: the mean curvature
    (k1 + k2) / 2, the trace of (6.16), is 1/2; k1 and k2 themselves split apart (the bias of
    random tangent directions that Taubin's estimator assumes away), less with σ^RBF."""
    xyz, truth = fibonacci_sphere(5000, 2.0)
    write_xyz(work("sphere2.xyz"), xyz, truth)
    split = {}
    for weights in ("uniform", "rbf"):
        out = work("sphere2_density_%s.ply" % weights)
        summary = psx_json("density", work("sphere2.xyz"), out, "--weights", weights, "--k", 12)
        _, properties = read(out)
        k1, k2 = properties["k1"], properties["k2"]
        mean_curvature = float(np.median(0.5 * (k1 + k2)))
        check(abs(mean_curvature - 0.5) < 0.005, "%s: median mean curvature %.4f within 1 %% of 1/2"
              % (weights, mean_curvature))
        split[weights] = float(np.median(k1 - k2))
        low, high = summary["max_curvature_range"]
        check(abs(low - np.min(k1)) <= 1e-5 * abs(low) and abs(high - np.max(k1)) <= 1e-5 * abs(high),
              "%s: the printed range [%g, %g] is the written k1's" % (weights, low, high))
        deviation = summary["mean_abs_weight_deviation"]
        written = np.mean(properties["mean_weight_deviation"])
        check(abs(deviation - written) <= 1e-5 * max(deviation, 1e-12) + 1e-12,
              "%s: the printed weight deviation %g is the written one's mean" % (weights, deviation))
        if weights == "uniform":
            check(deviation == 0, "uniform: the weights are all 1 (deviation %g)" % deviation)
        normals = normals_of(properties)
        check(np.mean(np.sum(normals * truth, axis=1) > 0.0) == 1.0, "%s: weighted normals on the input's side" % weights)
    # Measured: median k1 - k2 0.55 with uniform weights, 0.28 with σ^RBF.
    check(split["rbf"] < 0.7 * split["uniform"], "σ^RBF narrows the split k1 - k2 from %.3f to %.3f (< 0.7x)"
          % (split["uniform"], split["rbf"]))


def random_sphere(n, radius, seed):
    """n points uniform on a sphere (random directions), and their outward normals."""
    directions = np.random.default_rng(seed).normal(size=(n, 3))
    normals = directions / np.linalg.norm(directions, axis=1)[:, None]
    return radius * normals, normals


def random_torus(n, major, minor, seed):
    """n points uniform by area on the torus around z (rejection on the tube angle v), their
    outward normals and principal curvatures (k1 >= k2, positive bending away from the normal)."""
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(0, 2 * math.pi, size=(2, 4 * n))
    keep = rng.uniform(0, major + minor, size=4 * n) <= major + minor * np.cos(v)
    u, v = u[keep][:n], v[keep][:n]
    ring = major + minor * np.cos(v)
    xyz = np.column_stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)])
    normals = np.column_stack([np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)])
    across, along = np.full(n, 1.0 / minor), np.cos(v) / ring
    return xyz, normals, np.maximum(across, along), np.minimum(across, along)


def case_curvature():
    """Principal curvatures: on a random 5,000-point sphere of radius 2 with exact normals the
    default fit gives the true 1/2 at every point, where Taubin's shape operator overstates
    max_curvature (the issue measured a median of 0.698 with σ^RBF); on a random torus the fit
    is within 1.5x the error of CGAL's Monge fit (the library's test holds the finer floors)."""
    xyz, truth = random_sphere(5000, 2.0, 3)
    write_xyz(work("random_sphere2.xyz"), xyz, truth)
    out = work("random_sphere2_fit.ply")
    summary = psx_json("curvature", work("random_sphere2.xyz"), out)
    _, properties = read(out)
    k1, k2 = properties["max_curvature"], properties["min_curvature"]
    check(len(k1) == 5000 and summary["points"] == 5000, "every point written, once")
    check(np.all(k1 >= k2), "max_curvature >= min_curvature at every point")
    worst = float(np.max(np.abs(np.concatenate([k1, k2]) - 0.5)))
    check(worst < 1e-6, "fit: every curvature within 1e-6 of 1/2 (worst %.2g)" % worst)
    check(abs(summary["median_max_curvature"] - 0.5) < 1e-6, "the printed median %.6f is 1/2"
          % summary["median_max_curvature"])
    low, high = summary["max_curvature_range"]
    check(abs(low - np.min(k1)) <= 1e-5 and abs(high - np.max(k1)) <= 1e-5,
          "the printed range [%g, %g] is the written max_curvature's" % (low, high))
    taubin = psx_json("curvature", work("random_sphere2.xyz"), work("random_sphere2_taubin.ply"),
                      "--method", "taubin", "--weights", "rbf")
    check(taubin["median_max_curvature"] > 0.6, "taubin (rbf): median max_curvature %.3f overstates 1/2 by > 20 %%"
          % taubin["median_max_curvature"])
    # Inward normals flip every sign.
    write_xyz(work("random_sphere2_inward.xyz"), xyz, -truth)
    inward = psx_json("curvature", work("random_sphere2_inward.xyz"), work("random_sphere2_inward.ply"))
    check(abs(inward["median_max_curvature"] + 0.5) < 1e-6, "inward normals: median max_curvature %.6f is -1/2"
          % inward["median_max_curvature"])

    xyz, normals, true_k1, true_k2 = random_torus(12000, 1.0, 0.4, 5)
    write_xyz(work("torus.xyz"), xyz, normals)
    errors = {}
    for method in ("fit", "monge", "taubin"):
        out = work("torus_%s.ply" % method)
        psx("curvature", work("torus.xyz"), out, "--method", method)
        _, properties = read(out)
        errors[method] = float(np.mean(np.abs(properties["max_curvature"] - true_k1)
                                       + np.abs(properties["min_curvature"] - true_k2))) / 2 / 2.5
        print("torus, %s: mean error %.3f %% of 1/r" % (method, 100 * errors[method]))
    check(errors["fit"] <= 1.5 * errors["monge"], "torus: fit's error %.3f %% <= 1.5x Monge's %.3f %%"
          % (100 * errors["fit"], 100 * errors["monge"]))
    check(errors["taubin"] > 5 * errors["fit"], "torus: Taubin's error %.2f %% is > 5x the fit's"
          % (100 * errors["taubin"]))
    psx("curvature", work("torus.xyz"), work("bad.ply"), "--method", "taubin", "--fit", "through-point", expect=2)
    psx("curvature", work("torus.xyz"), work("bad.ply"), "--k", 1, expect=2)


def case_mls():
    """MLS on a noisy unit sphere: the projected points lie nearer the sphere than the input."""
    rng = np.random.default_rng(7)
    xyz, truth = fibonacci_sphere(3000, 1.0)
    noisy = xyz + truth * rng.normal(0.0, 0.01, size=(len(xyz), 1))
    write_xyz(work("noisy_sphere.xyz"), noisy)
    summary = psx_json("mls", work("noisy_sphere.xyz"), work("noisy_sphere_mls.ply"))
    check(summary["not_converged"] == 0 and summary["too_few_neighbors"] == 0, "every point projected")
    out_xyz, properties = read(work("noisy_sphere_mls.ply"))
    before = math.sqrt(np.mean((np.linalg.norm(noisy, axis=1) - 1.0) ** 2))
    after = math.sqrt(np.mean((np.linalg.norm(out_xyz, axis=1) - 1.0) ** 2))
    # σ = 0.01; the automatic radius spans ~30 neighbors: the fit averages the noise away to a
    # third or less.
    check(after < 0.35 * before, "RMS distance to the sphere %.2e -> %.2e (< 0.35x)" % (before, after))
    moved = np.mean(np.linalg.norm(out_xyz - noisy, axis=1))
    check(abs(moved - summary["mean_displacement"]) < 1e-6, "the printed mean displacement is the written one")
    error = unoriented_angles(normals_of(properties), truth)
    # σ = 1 % of the radius: the tilt of a fit through ~30 noisy neighbors is a degree or so.
    check(np.mean(error) < 2.0, "polynomial normals within %.3f deg (< 2) of the radial ones on average"
          % np.mean(error))
    # The adaptive radius (the default): σ is estimated from the fits, every point counted once.
    check(0.007 < summary["noise_level"] < 0.013, "noise level %.4f estimated near the σ = 0.01 put in"
          % summary["noise_level"])
    check(sum(summary["radius_factor_counts"]) == len(xyz), "radius factors %s count every point"
          % summary["radius_factor_counts"])
    fixed = psx_json("mls", work("noisy_sphere.xyz"), work("mls_fixed.ply"), "--adaptive", "off")
    fixed_xyz, _ = read(work("mls_fixed.ply"))
    after_fixed = math.sqrt(np.mean((np.linalg.norm(fixed_xyz, axis=1) - 1.0) ** 2))
    check(after < after_fixed, "a smooth sphere: adapted RMS %.2e below the fixed radius's %.2e" % (after, after_fixed))
    check(fixed["noise_level"] == 0 and sum(fixed["radius_factor_counts"]) == 0, "--adaptive off: nothing adapted")
    given = psx_json("mls", work("noisy_sphere.xyz"), work("mls_radius.ply"), "--radius", 0.15, "--degree", 1)
    check(given["radius"] == 0.15, "--radius 0.15 is the radius used (%g)" % given["radius"])
    psx("mls", work("noisy_sphere.xyz"), work("bad.ply"), "--radius", 0.15, "--adaptive", "on", expect=2)


def case_features():
    """The MLS feature measures on a sampled cube: they rank the points near the edges first."""
    xyz, _, near_edge = cube_samples(30)
    write_xyz(work("cube30.xyz"), xyz)
    summary = psx_json("features", work("cube30.xyz"), work("cube30_features.ply"))
    check(summary["not_projected"] == 0, "every point projected")
    _, properties = read(work("cube30_features.ply"))
    # Measured: 0.97, 0.64, 0.97, 0.995. mu_double, the distance between two projections, is the
    # weakest of the four on a clean cube, as on the pipeline's noisy one (0.78 there).
    for name, floor in (("mu_2rad", 0.9), ("mu_double", 0.6), ("mu_dist", 0.9), ("mu_func", 0.9)):
        values = properties[name]
        auc = roc_auc(values, near_edge)
        check(auc > floor, "%s: ROC AUC %.3f against the points within a spacing of an edge > %g" % (name, auc, floor))
        check(abs(np.mean(values) - summary[name + "_mean"]) < 1e-5, "%s: the printed mean is the written one" % name)
    one = psx_json("features", work("cube30.xyz"), work("cube30_dist.ply"), "--measure", "dist")
    _, properties = read(work("cube30_dist.ply"))
    check("mu_dist" in properties and "mu_2rad" not in properties and "mu_2rad_mean" not in one,
          "--measure dist writes mu_dist alone")
    # 1 % of uniform outliers: the automatic radius (the 0.9 quantile) stays, the thesis's
    # maximum (--radius-quantile 1) grows with the loneliest outlier; the report counts them.
    outliers = np.random.default_rng(4).uniform(-0.5, 0.5, size=(len(xyz) // 100, 3))
    write_xyz(work("cube30_outliers.xyz"), np.vstack([xyz, outliers]))
    dirty = psx_json("features", work("cube30_outliers.xyz"), work("cube30_outliers.ply"), "--measure", "dist")
    check(dirty["radius"] <= 1.15 * summary["radius"], "outliers: radius %.4f within 1.15x of the clean cube's %.4f"
          % (dirty["radius"], summary["radius"]))
    check(dirty["fewer_than_min_neighbors"] >= len(outliers) // 2,
          "%d points reported with fewer than M neighbors (%d outliers)" % (dirty["fewer_than_min_neighbors"], len(outliers)))
    thesis = psx_json("features", work("cube30_outliers.xyz"), work("cube30_outliers_thesis.ply"), "--measure", "dist",
                      "--radius-quantile", 1)
    check(thesis["radius"] > 1.5 * summary["radius"] and thesis["fewer_than_min_neighbors"] == 0,
          "--radius-quantile 1 (the thesis's rule): radius %.4f, every point with M neighbors" % thesis["radius"])
    psx("features", work("cube30.xyz"), work("bad.ply"), "--radius-quantile", 0, expect=2)
    psx("features", work("cube30.xyz"), work("bad.ply"), "--radius", 0.1, "--radius-quantile", 0.5, expect=2)


def case_denoise():
    """NVT denoising of a noisy cube: nearer the true surface, edges found where they are."""
    rng = np.random.default_rng(11)
    xyz, normals, near_edge = cube_samples(30)
    spacing = 1.0 / 30
    noisy = xyz + normals * rng.normal(0.0, 0.2 * spacing, size=(len(xyz), 1))
    write_xyz(work("noisy_cube.xyz"), noisy)
    # The default finds corners and edges from the tangent planes through a point: it labels the
    # points on two faces' planes, and this sampling has none on an edge line (the nearest rows
    # lie half a spacing off it). Its points near the edges are checked by where they end; the
    # thesis's stage 2 from PCA normals, which labels a band along each edge, by its labels.
    default = psx_json("denoise", work("noisy_cube.xyz"), work("noisy_cube_default.ply"), "--iterations", 10)
    check(default["features"] == "tangent-planes" and default["noise"] > 0, "the default: tangent planes, noise %.2e"
          % default["noise"])
    default_xyz, _ = read(work("noisy_cube_default.ply"))
    near_before = np.mean(distance_to_cube(noisy[near_edge]))
    near_after = np.mean(distance_to_cube(default_xyz[near_edge]))
    check(near_after < 0.6 * near_before, "near the edges, mean distance to the cube %.2e -> %.2e (< 0.6x)"
          % (near_before, near_after))
    summary = psx_json("denoise", work("noisy_cube.xyz"), work("noisy_cube_denoised.ply"), "--iterations", 10,
                       "--features", "covariance", "--initial-normals", "pca")
    out_xyz, properties = read(work("noisy_cube_denoised.ply"))
    before, after = np.mean(distance_to_cube(noisy)), np.mean(distance_to_cube(out_xyz))
    check(after < 0.7 * before, "mean distance to the cube %.2e -> %.2e (< 0.7x)" % (before, after))
    feature = properties["feature"]
    check(summary["edges"] == np.count_nonzero(feature == 1) and summary["corners"] == np.count_nonzero(feature == 2),
          "the printed class counts are the written ones")
    found = np.mean(feature[near_edge] > 0)
    wrong = np.mean(feature[~near_edge & (np.sum(np.abs(xyz) > 0.5 - 3 * spacing, axis=1) < 2)] > 0)
    check(found > 0.5, "%.2f of the points within a spacing of an edge classified edge or corner (> 0.5)" % found)
    check(wrong < 0.01, "%.4f of the points three spacings from every edge classified edge or corner (< 0.01)" % wrong)
    check(summary["iterations"] == 10, "10 iterations run")


def case_compare():
    """The denoised fandisk against the fandisk mesh: within a thousandth of the diagonal; a point
    set against itself: zero."""
    psx_json("denoise", fandisk, work("fandisk_denoised.ply"), "--auto", "--iterations", 5)
    to_mesh = psx_json("compare", work("fandisk_denoised.ply"), fandisk)
    check(to_mesh["reference"] == "mesh", "the fandisk is read as a mesh")
    check(to_mesh["relative_mean"] < 1e-3, "mean distance / diagonal %.2e < 1e-3" % to_mesh["relative_mean"])
    to_itself = psx_json("compare", work("fandisk_denoised.ply"), work("fandisk_denoised.ply"))
    check(to_itself["reference"] == "points" and to_itself["max"] == 0 and to_itself["mad"] == 0,
          "against itself: max distance %g, MAD %g" % (to_itself["max"], to_itself["mad"]))


def case_vsa():
    """VSA on a sampled cube with its normals: six proxies, a closed model with the cube's corners."""
    xyz, normals, _ = cube_samples(20)
    write_xyz(work("cube20.xyz"), xyz, normals)
    summary = psx_json("vsa", work("cube20.xyz"), work("cube20_vsa.off"), "--labels", work("cube20_labels.ply"))
    check(summary["proxies"] == 6 and summary["stop"] == "converged", "6 proxies, converged (%d, %s)"
          % (summary["proxies"], summary["stop"]))
    check(summary["closed"] and summary["manifold"] and not summary["self_intersecting"],
          "closed, manifold, no self-intersection")
    check(summary["dropped_proxies_count"] == 0 and summary["dropped_proxies"] == [], "no proxy dropped")
    vertices, faces = psx_figures.read_off(work("cube20_vsa.off"))
    check(len(faces) == 6 and len(vertices) == 8, "the model has 6 faces and 8 vertices (%d, %d)"
          % (len(faces), len(vertices)))
    corner_error = np.max(np.abs(np.abs(vertices) - 0.5))
    check(corner_error < 1e-6, "its vertices are the cube's corners (within %.1e)" % corner_error)
    _, properties = read(work("cube20_labels.ply"))
    proxy = properties["proxy"]
    same_face = all(len(set(proxy[i * 400:(i + 1) * 400])) == 1 for i in range(6))
    check(same_face and len(set(proxy)) == 6, "each face's points carry one proxy label, six in all")
    check(summary["reconstruction"] == "thesis" and summary["failure"] == "",
          "automatic keeps the thesis's surface (%s)" % summary["reconstruction"])

    # PolyFit on the same six proxies: the six squares of the cube, solved to the optimum.
    fitted = psx_json("vsa", work("cube20.xyz"), work("cube20_polyfit.off"), "--reconstruction", "polyfit")
    check(fitted["reconstruction"] == "polyfit" and fitted["mip_status"] == "optimal",
          "polyfit, solved to the optimum (%s, %s)" % (fitted["reconstruction"], fitted["mip_status"]))
    check(fitted["closed"] and fitted["manifold"] and not fitted["self_intersecting"] and fitted["failure"] == "",
          "closed, manifold, no self-intersection (%s)" % fitted["failure"])
    vertices, faces = psx_figures.read_off(work("cube20_polyfit.off"))
    check(len(faces) == 6 and len(vertices) == 8, "PolyFit's model has 6 faces and 8 vertices (%d, %d)"
          % (len(faces), len(vertices)))
    corner_error = np.max(np.abs(np.abs(vertices) - 0.5))
    check(corner_error < 1e-6, "its vertices are the cube's corners (within %.1e)" % corner_error)


def case_vsa_bounded_list():
    """A segmentation with many small proxies: the JSON lists at most 20 dropped ids, and counts all."""
    # The thesis's metric at κ = 0.01 on the fandisk's PCA normals: 348 proxies, 123 of them dropped by the reconstruction.
    summary = psx_json("vsa", fandisk, work("fandisk_vsa.off"), "--kappa", 0.01, "--metric", "normal",
                       "--reconstruction", "thesis",
                       expect=None)
    check(len(summary["dropped_proxies"]) == min(20, summary["dropped_proxies_count"]),
          "%d ids printed of %d dropped" % (len(summary["dropped_proxies"]), summary["dropped_proxies_count"]))
    check(summary["dropped_proxies_count"] > 20, "the case drops more than 20 proxies (%d)"
          % summary["dropped_proxies_count"])


def case_vsa_building():
    """VSA on CGAL's scanned building (issue 24): its 19 labelled planes in at most 40 proxies,
    adjusted Rand index >= 0.7, a closed, manifold, intersection-free model."""
    building = os.path.join(options.data, "points_3", "building.ply")
    summary = psx_json("vsa", building, work("building_vsa.off"), "--truth", "segment_index")
    check(summary["proxies"] <= 40 and summary["stop"] == "converged", "at most 40 proxies, converged (%d, %s)"
          % (summary["proxies"], summary["stop"]))
    check(summary["ari"] >= 0.7, "adjusted Rand index %.3f >= 0.7 on the labelled points" % summary["ari"])
    check(summary["closed"] and summary["manifold"] and not summary["self_intersecting"] and summary["failure"] == "",
          "closed, manifold, no self-intersection (%s, %s)" % (summary["reconstruction"], summary["failure"]))
    # Most of the 25,632 points on no plane stay unassigned, few of the labelled ones do.
    check(15000 <= summary["unassigned"] <= 30000, "%d points unassigned" % summary["unassigned"])
    check(summary["kappa"] == 0.5 and summary["outlier_threshold"] == 1 and summary["clutter_share"] is None,
          "the defaults: kappa 0.5, outlier threshold 1, no estimate")
    # --auto: a quarter of the building's points look like clutter, so the defaults stay.
    estimated = psx_json("vsa", building, work("building_vsa_auto.off"), "--auto")
    check(0.15 < estimated["clutter_share"] < 0.4 and estimated["kappa"] == 0.5 and estimated["outlier_threshold"] == 1,
          "--auto keeps kappa 0.5 and the outlier threshold 1 (clutter share %.3f)" % estimated["clutter_share"])
    check(estimated["proxies"] == summary["proxies"] and estimated["unassigned"] == summary["unassigned"],
          "--auto's segmentation is the defaults' (%d proxies)" % estimated["proxies"])
    psx("vsa", building, work("building_vsa_auto.off"), "--auto", "--kappa", 1, expect=2)


def case_grid_study():
    """Figure 3.17 on one set: each method's share of points whose m nearest lie in the one-ring
    falls with m; about 70-90 % for the 1st nearest (the thesis's Figure 3.17)."""
    summary = psx_json("grid-study", "--sets", 1, "--placements", 2)
    check(summary["points"] == 1764 and len(summary["methods"]) == 4, "1764 points, four methods")
    for method in summary["methods"]:
        percent = method["percent"]
        check(all(a >= b for a, b in zip(percent, percent[1:])), "(%s): falls with m" % method["method"])
        check(60 < percent[0] <= 100 and percent[-1] >= 0, "(%s): %.1f %% for the 1st nearest" % (method["method"], percent[0]))


def case_grid_bench():
    """The grid benchmark on 5000 points: the one-ring holds a third to a half of the 8 nearest."""
    summary = psx_json("grid-bench", "--points", 5000)
    recall = summary["recall_at_8_ring1"]
    check(0.25 < recall < 0.6, "recall at 8 of the one-ring %.3f in (0.25, 0.6)" % recall)
    for key in ("build_speedup_vs_kdtree", "query_speedup_vs_knn", "restabilize_speedup_vs_rebuild"):
        check(summary[key] > 0, "%s %.3f is a positive ratio" % (key, summary[key]))


def case_help():
    """psx --help and psx CMD --help exit 0 and print the usage; the manual's psx page shows
    psx --help as it prints; unknown options and missing values are usage errors (2)."""
    overview = psx("--help")
    commands = [line.split()[0] for line in overview.splitlines()[1:] if line.startswith("  ") and line[2] != " "]
    check(len(commands) == 12, "psx --help lists 12 commands (%d)" % len(commands))
    for command in commands:
        text = psx(command, "--help")
        check(text.startswith("usage: psx " + command), "psx %s --help starts with its usage" % command)
    manual = open(os.path.join(options.scripts, "..", "doc", "Point_set_processing_ext", "psx.md")).read()
    check("```\n" + overview + "```" in manual, "doc/.../psx.md shows psx --help as it prints")
    psx("normals", "--k", 3, expect=2)  # no operands
    psx("normals", "a.xyz", "b.ply", "--frobnicate", expect=2)
    psx("normals", "a.xyz", "b.ply", "--k", expect=2)  # a value missing


cases = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}
if options.case not in cases:
    print("unknown case %s; cases: %s" % (options.case, ", ".join(sorted(cases))))
    sys.exit(2)
cases[options.case]()
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
