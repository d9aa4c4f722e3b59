"""MLS projection, surface, charts and feature measures against psx and ground truth."""
import numpy as np
import pytest

import psx
from helpers import noisy_cube, run_psx, sphere


def noisy_sphere(n, noise, seed=4):
    rng = np.random.default_rng(seed + 1000)  # not the sphere's own stream: the noise is independent
    points = sphere(n, seed)
    return points + rng.normal(scale=noise, size=points.shape)


def rms_off_sphere(points):
    return np.sqrt(np.mean((np.linalg.norm(points, axis=1) - 1.0) ** 2))


def test_projection_equals_psx_mls_and_smooths_a_noisy_sphere():
    points = noisy_sphere(4000, 0.01)
    original = points.copy()
    projected, normals, summary = psx.mls_project_point_set(points)
    assert np.array_equal(points, original)
    written = run_psx("mls", points)
    assert np.array_equal(projected, psx.ply.points_of(written))
    assert np.array_equal(normals, psx.ply.normals_of(written))
    assert rms_off_sphere(projected) < rms_off_sphere(points) / 3
    assert summary["noise_level"] == pytest.approx(0.01, rel=0.3)
    assert sum(summary["radius_factor_counts"]) == 4000
    fixed, _, fixed_summary = psx.mls_project_point_set(points, neighbor_radius=summary["radius"])
    assert fixed_summary["radius"] == summary["radius"] and sum(fixed_summary["radius_factor_counts"]) == 0
    written = run_psx("mls", points, None, "--radius", repr(summary["radius"]))
    assert np.array_equal(fixed, psx.ply.points_of(written))


def test_surface_projects_samples_as_the_set_projection_and_arbitrary_points():
    points = noisy_sphere(3000, 0.005, seed=6)
    surface = psx.MlsSurface(points)
    assert surface.size == 3000 and surface.adaptive_radius and surface.noise_level > 0
    samples = surface.project_samples()
    projected, _, _ = psx.mls_project_point_set(points)
    assert np.array_equal(samples["points"], projected)
    assert np.all(samples["status"] == int(psx.MlsStatus.converged))
    queries = 1.05 * sphere(200, seed=11)
    result = surface.project(queries, threads=1)
    assert np.max(np.abs(np.linalg.norm(result["points"], axis=1) - 1.0)) < 0.01
    assert np.min(np.abs(np.sum(result["normals"] * queries, axis=1))) > 0.95 * 1.05
    radii = surface.radii()
    assert radii.shape == (3000,) and np.all(radii >= surface.radius)
    assert set(surface.samples_beyond_radius.tolist()) == set(np.flatnonzero(radii > surface.radius).tolist())


def test_charts_and_transition_maps():
    points = sphere(3000, seed=12)
    surface = psx.MlsSurface(points, neighbor_radius=0.2)
    chart = surface.chart(0)
    assert chart.radius == 0.2 and chart.degree == 2
    assert np.allclose(chart.projection(), chart.point(np.zeros((1, 2)))[0])
    frame = np.vstack([chart.first_axis, chart.second_axis, chart.plane_normal])
    assert np.allclose(frame @ frame.T, np.eye(3), atol=1e-12)
    uv = 0.05 * np.random.default_rng(1).normal(size=(20, 2))
    on_surface = chart.point(uv)
    assert np.max(np.abs(np.linalg.norm(on_surface, axis=1) - 1.0)) < 1e-3
    assert np.allclose(chart.coordinates(on_surface), uv, atol=1e-12)
    assert np.allclose(chart.height(uv), (on_surface - chart.origin) @ chart.plane_normal, atol=1e-12)
    nearest = int(np.argsort(np.linalg.norm(points - points[0], axis=1))[5])
    other = surface.chart(nearest)
    assert np.allclose(psx.transition_map(chart, other, uv), other.coordinates(chart.point(uv)), atol=0)
    with pytest.raises(ValueError, match="`i`"):
        surface.chart(3000)


def test_feature_measures_equal_psx_features_and_mark_the_edges():
    points, _ = noisy_cube(700, 0.002)
    measures = psx.compute_mls_feature_measures(points)
    written = run_psx("features", points)
    names = {"two_radii": "mu_2rad", "double_projection": "mu_double", "distance": "mu_dist",
             "functional": "mu_func"}
    for ours, theirs in names.items():
        assert np.array_equal(measures["normalized"][ours], written[theirs], equal_nan=True), ours
    assert measures["second_radius"] == pytest.approx(measures["radius"] / 3)
    near_edge = np.sum(np.abs(points) > 1 - 0.1, axis=1) >= 2
    distance = measures["raw"]["distance"]
    assert np.nanmedian(distance[near_edge]) > 3 * np.nanmedian(distance[~near_edge])
    with pytest.raises(ValueError, match="mls_second_radius"):
        psx.compute_mls_feature_measures(points, neighbor_radius=0.2, mls_second_radius=0.3)


def test_mls_parameters_are_checked_by_name():
    points = noisy_sphere(500, 0.01)
    with pytest.raises(ValueError, match="neighbor_radius"):
        psx.mls_project_point_set(points, neighbor_radius=-1.0)
    with pytest.raises(ValueError, match="mls_adaptive_radius"):
        psx.mls_project_point_set(points, neighbor_radius=0.3, mls_adaptive_radius=True)
    with pytest.raises(ValueError, match="degree_fitting"):
        psx.MlsSurface(points, degree_fitting=7)
    with pytest.raises(ValueError, match="normal_map"):
        psx.MlsSurface(points, shape_aware=True)
    with pytest.raises(ValueError, match="mls_min_neighbors"):
        psx.MlsSurface(points, mls_min_neighbors=-3)
