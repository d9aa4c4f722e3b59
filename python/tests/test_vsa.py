"""VSA segmentation and reconstruction against psx vsa and the synthetic sets' ground truth."""
import os

import numpy as np
import pytest

import psx
from helpers import run_psx, work_folder


def read_off(path):
    with open(path) as stream:
        words = [line.split() for line in stream if line.strip() and not line.startswith("#")]
    assert words[0][0] == "OFF"
    v, f = int(words[1][0]), int(words[1][1])
    vertices = np.array(words[2:2 + v], dtype=float)
    faces = [list(map(int, row[1:1 + int(row[0])])) for row in words[2 + v:2 + v + f]]
    return vertices, faces


def test_segmentation_equals_psx_vsa_and_the_cube_is_rebuilt():
    cube = psx.generate_cube(16)
    points, normals = cube["points"], cube["normals"]
    segmentation = psx.vsa_segment_point_set(points, normals, vsa_initial_proxies=6)
    assert isinstance(segmentation, psx.VsaSegmentation)
    labels = segmentation.labels
    assert labels.shape == (points.shape[0],) and labels.dtype == np.int64
    assert len(segmentation.proxies) == 6 and segmentation.adjacency.shape == (12, 2)
    assert segmentation.stop == psx.VsaStop.converged
    labels_path = os.path.join(work_folder(), "labels.ply")
    mesh_path = run_psx("vsa", points, normals, "--initial-proxies", "6", "--labels", labels_path, output="mesh.off")
    written = psx.ply.read_ply(labels_path)
    assert np.array_equal(labels, written["proxy"].astype(np.int64))
    axis = np.argmax(np.abs(normals), axis=1)
    face_of = 2 * axis + (normals[np.arange(len(axis)), axis] > 0)
    assert psx.adjusted_rand_index(labels[cube["labels"] == 0], face_of[cube["labels"] == 0]) == 1.0
    surface = psx.vsa_reconstruct_surface(points, segmentation)
    assert surface["usable"] and surface["method"] == psx.VsaReconstructionMethod.thesis
    vertices, faces = surface["polygon_mesh"]
    assert vertices.shape == (8, 3) and len(faces) == 6 and all(len(f) == 4 for f in faces)
    # The planes are the proxies' fits (edge samples weigh on two faces): corners within 2e-4.
    assert np.allclose(np.abs(vertices), 0.5, atol=1e-3)
    triangle_vertices, triangles = surface["triangle_mesh"]
    assert triangles.shape == (12, 3)
    assert surface["failure"] == "" and surface["closed"] and not surface["self_intersecting"]
    off_vertices, off_faces = read_off(mesh_path)
    assert np.array_equal(off_vertices, vertices) and off_faces == faces


def test_segmentation_of_the_synthetic_building_and_from_its_labels():
    scan = psx.generate_l_building_scan(spacing=0.2, seed=2)
    points = scan["points"]
    normals = psx.estimate_pca_normals(points)
    estimate = psx.estimate_vsa_parameters(points, normals)
    assert estimate["kappa"] >= 0.5 and estimate["outlier_threshold"] == 1.0
    segmentation = psx.vsa_segment_point_set(points, normals, vsa_kappa=estimate["kappa"],
                                             vsa_outlier_threshold=estimate["outlier_threshold"])
    assert segmentation.unassigned_points > 0  # the clutter
    ari = psx.adjusted_rand_index(segmentation.labels, scan["plane"])
    assert ari > 0.8, ari
    given = psx.vsa_segmentation_from_labels(points, normals, scan["plane"])
    assert len(given.proxies) == 8 and given.unassigned_points == int(np.sum(scan["plane"] < 0))
    for proxy, (normal, offset) in zip(given.proxies, scan["planes"]):
        assert abs(abs(np.dot(proxy["normal"], normal)) - 1.0) < 1e-3
    # PolyFit on the true planes: a closed model whose 12 corners are the building's.
    model = psx.vsa_reconstruct_surface(points, given, vsa_reconstruction=psx.VsaReconstructionMethod.polyfit)
    assert model["usable"] and model["mip"]["status"] in ("optimal", "feasible at time limit"), model["mip"]
    vertices, _ = model["polygon_mesh"]
    gaps = np.linalg.norm(vertices[:, None, :] - scan["corners"][None, :, :], axis=2).min(axis=0)
    assert gaps.max() < 0.1, gaps
    with pytest.raises(ValueError, match="vsa_kappa"):
        psx.vsa_segment_point_set(points, normals, vsa_kappa=-1.0)
    with pytest.raises(ValueError, match="vsa_distance_scale"):
        psx.vsa_segment_point_set(points, normals, vsa_distance_scale=0.0)
    with pytest.raises(ValueError, match="segmentation"):
        psx.vsa_reconstruct_surface(points[:100], segmentation)
