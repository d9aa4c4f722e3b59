"""Quality metrics against numpy, and the synthetic sets' ground truth."""
import numpy as np
import pytest

import psx
from helpers import sphere


def test_adjusted_rand_index_and_angular_deviations():
    labels = np.repeat(np.arange(5), 40)
    assert psx.adjusted_rand_index(labels, (labels + 3) % 5) == 1.0
    shuffled = np.random.default_rng(1).permutation(labels)
    assert abs(psx.adjusted_rand_index(labels, shuffled)) < 0.05
    with pytest.raises(ValueError, match="reference_labels"):
        psx.adjusted_rand_index(labels, labels[:10])
    a = sphere(300, seed=1)
    b = sphere(300, seed=2)
    degrees = np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1, 1)))
    assert np.allclose(psx.angular_deviations(a, b), degrees, atol=1e-6)
    assert psx.mean_angular_deviation(a, b) == pytest.approx(np.mean(degrees), abs=1e-6)


def test_distances_shrinkage_and_vertex_error():
    points = sphere(2000)
    assert psx.sphere_shrinkage_measure(0.9 * points, (0.0, 0.0, 0.0), 1.0) == pytest.approx(0.81)
    reference = sphere(500, seed=9)
    stats = psx.distances_to_points(points, reference)
    brute = np.min(np.linalg.norm(points[:, None, :] - reference[None, :, :], axis=2), axis=1)
    assert stats["count"] == 2000 and stats["mean"] == pytest.approx(np.mean(brute), rel=1e-12)
    assert stats["max"] == pytest.approx(np.max(brute), rel=1e-12)
    triangles = psx.advancing_front_triangles(points)
    assert triangles.shape[1] == 3 and triangles.shape[0] > 3000
    assert psx.vertex_distance_error(points, triangles, points, triangles) == 0.0
    # A tetrahedron, faces outward: a point below the face z = 0 and one inside.
    corners = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    stats = psx.distances_to_surface(np.array([[0.1, 0.1, -0.5], [0.2, 0.2, 0.2]]), corners, faces)
    assert stats["min"] == pytest.approx(0.2) and stats["max"] == pytest.approx(0.5)
    assert stats["reference_diagonal"] == pytest.approx(np.sqrt(3))
    with pytest.raises(ValueError, match="reference_faces"):
        psx.distances_to_surface(points, corners, faces + 10)


def test_synthetic_sets_carry_their_ground_truth():
    cube = psx.generate_cube(20)
    assert cube["points"].shape == (2168, 3) and cube["labels"].dtype == np.int8
    assert np.sum(cube["labels"] == int(psx.FeatureLabel.corner)) == 8
    ball = psx.generate_sphere(1000, radius=2.0, seed=4)
    assert np.allclose(np.linalg.norm(ball["points"], axis=1), 2.0)
    assert np.allclose(ball["normals"], ball["points"] / 2.0)
    torus = psx.generate_torus(2000)
    ring = np.linalg.norm(torus["points"][:, :2], axis=1)
    assert np.allclose((ring - 1.0) ** 2 + torus["points"][:, 2] ** 2, 0.4 ** 2)
    noisy, spacing = psx.add_gaussian_noise(ball["points"], ball["normals"], 0.5, seed=3)
    assert spacing > 0 and np.array_equal(ball["points"], psx.generate_sphere(1000, radius=2.0, seed=4)["points"])
    offsets = np.sum((noisy - ball["points"]) * ball["normals"], axis=1)
    assert np.std(offsets) == pytest.approx(0.5 * spacing, rel=0.15)
    thinned = psx.thin_along_x(ball["points"], ball["normals"])
    assert 0 < thinned["points"].shape[0] < 1000
    square = psx.generate_unit_square(psx.SquareSampling.grid, 22)
    assert square["points"].shape == (484, 3) and np.all(square["points"][:, 2] == 0)
    solid = psx.generate_regular_polyhedron(psx.RegularPolyhedron.octahedron)
    assert np.sum(solid["labels"] == int(psx.FeatureLabel.corner)) == 6
    prism = psx.generate_prism([(0, 0), (2, 0), (2, 1), (0, 1)], 1.0, spacing=0.1)
    assert np.all((prism["points"][:, 2] >= -1e-12) & (prism["points"][:, 2] <= 1 + 1e-12))
    with pytest.raises(ValueError, match="resolution"):
        psx.generate_cube(1)
    with pytest.raises(ValueError, match="nb_points"):
        psx.generate_sphere(-5)


def test_outliers_and_blue_noise():
    points = sphere(500)
    outliers = psx.uniform_outliers(points, 50, seed=2)
    assert outliers.shape == (50, 3)
    assert np.all(outliers >= points.min(axis=0)) and np.all(outliers <= points.max(axis=0))
    blue = psx.poisson_disk_sample_rectangle(10.0, 5.0, 0.5)
    assert blue.shape[1] == 3 and np.all(blue[:, 2] == 0)
    gaps = np.linalg.norm(blue[:, None, :2] - blue[None, :, :2], axis=2)
    np.fill_diagonal(gaps, np.inf)
    assert gaps.min() >= 0.5 and blue.shape[0] > 100  # packed: 50 / (π 0.25²/ 4) ≈ 1000 at most
    with pytest.raises(ValueError, match="radius"):
        psx.poisson_disk_sample_rectangle(1.0, 1.0, -1.0)
