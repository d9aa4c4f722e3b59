"""What the binding tests share: sample sets and the psx command line as the C++ reference."""
import os
import subprocess

import numpy as np
import pytest

from point_set_processing_ext import ply


def sphere(n, seed=3):
    """n points uniformly on the unit sphere."""
    rng = np.random.default_rng(seed)
    xyz = rng.normal(size=(n, 3))
    return xyz / np.linalg.norm(xyz, axis=1, keepdims=True)


def noisy_cube(per_face, noise, seed=7):
    """Points on the six faces of the cube [-1, 1]^3 with Gaussian noise, and the faces' normals."""
    rng = np.random.default_rng(seed)
    points, normals = [], []
    for axis in range(3):
        for side in (-1.0, 1.0):
            face = rng.uniform(-1.0, 1.0, size=(per_face, 3))
            face[:, axis] = side
            normal = np.zeros((per_face, 3))
            normal[:, axis] = side
            points.append(face)
            normals.append(normal)
    points = np.vstack(points)
    return points + rng.normal(scale=noise, size=points.shape), np.vstack(normals)


def scan_like(on_sheet=150_000, outliers=500, seed=5):
    """A wavy sheet with coordinates on a 5 mm grid, as a scanner quantizes them (exact ties of
    distances everywhere), and outliers in the volume around it."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(size=(on_sheet, 2)) * 3.0
    sheet = np.column_stack([u, 0.2 * np.sin(3.0 * u[:, 0]) * np.cos(2.0 * u[:, 1])])
    return np.vstack([np.round(sheet * 200.0) / 200.0, rng.uniform(size=(outliers, 3)) * 3.0])


def psx_tool():
    """The psx command of the build (PSX_BINARY_DIR), or None."""
    binary = os.environ.get("PSX_BINARY_DIR")
    tool = os.path.join(binary, "apps", "psx", "psx") if binary else None
    return tool if tool and os.path.exists(tool) else None


def work_folder():
    """The folder of the files the tests exchange with psx (skips the test without psx)."""
    if psx_tool() is None:
        pytest.skip("the psx command line is not built")
    work = os.path.join(os.environ["PSX_BINARY_DIR"], "python_tests")
    os.makedirs(work, exist_ok=True)
    return work


def run_psx(command, points, normals=None, *options, output="output.ply"):
    """What `psx COMMAND IN OUTPUT OPTIONS` writes for `points` (and `normals`): the vertex
    properties as a dict of arrays for a PLY output, else the output's path; the test is
    skipped where the command line is not built."""
    tool = psx_tool()
    if tool is None:
        pytest.skip("the psx command line is not built")
    source, target = os.path.join(work_folder(), "input.ply"), os.path.join(work_folder(), output)
    properties = {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]}
    if normals is not None:
        properties.update({"nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]})
    ply.write_ply(source, properties)
    subprocess.run([tool, command, source, target, *options], check=True, capture_output=True)
    return ply.read_ply(target) if target.endswith(".ply") else target
