"""Shape-aware sizes, density weights and the operators on them, against psx and ground truth."""
import numpy as np
import pytest

import psx
from helpers import run_psx, sphere


def oriented_sphere(n, seed=3):
    points = sphere(n, seed)
    return points, points.copy()  # the exact outward normals


def test_shape_aware_sizes_equal_psx_neighborhoods():
    points, normals = oriented_sphere(3000)
    sizes = psx.select_shape_aware_neighborhood_sizes(points, normals)
    assert sizes["k_dim"].shape == (3000,) and sizes["k_dim"].dtype == np.uint32
    assert np.all((sizes["k_dim"] >= 6) & (sizes["k_dim"] <= 20)) and sizes["failed_points"].size == 0
    written = run_psx("neighborhoods", points, normals, "--normals", "input")
    for name in ("k_dim", "k_lambda", "e_dim", "e_lambda"):
        assert np.array_equal(sizes[name], written[name].astype(sizes[name].dtype)), name
    narrow = psx.select_shape_aware_neighborhood_sizes(points, normals, k_min=8, k_max=9, threads=1)
    assert set(np.unique(narrow["k_dim"])) <= {8, 9}
    with pytest.raises(ValueError, match="`k_max`"):
        psx.select_shape_aware_neighborhood_sizes(points, normals, k_min=10, k_max=9)
    with pytest.raises(ValueError, match="`k_min`"):
        psx.select_shape_aware_neighborhood_sizes(points, normals, k_min=-1)
    with pytest.raises(ValueError, match="`normals`"):
        psx.select_shape_aware_neighborhood_sizes(points, normals[:10])


@pytest.mark.parametrize("method", ["fit", "taubin", "monge"])
def test_curvatures_equal_psx_curvature(method):
    points, normals = oriented_sphere(4000, seed=5)
    search = psx.KdTreeSearch(points)
    weights = psx.compute_directional_density_weights(search, psx.Neighborhood.relaxed_k_nearest(12),
                                                      density_weight=psx.DensityWeight.uniform)
    estimate = {"fit": psx.fit_principal_curvatures, "taubin": psx.estimate_principal_curvatures,
                "monge": psx.estimate_monge_principal_curvatures}[method]
    curvatures = estimate(search, weights, normals)
    written = run_psx("curvature", points, normals, "--method", method, "--weights", "uniform", "--k", "12")
    assert np.array_equal(curvatures["k1"], written["max_curvature"])
    assert np.array_equal(curvatures["k2"], written["min_curvature"])
    assert curvatures["d1"].shape == (4000, 3)


def test_fit_is_exact_on_a_sphere_and_the_sign_follows_the_normals():
    points, normals = oriented_sphere(3000)
    search = psx.KdTreeSearch(points)
    weights = psx.compute_directional_density_weights(search)
    outward = psx.fit_principal_curvatures(search, weights, normals, fit=psx.CurvatureFit.through_point)
    assert np.allclose(outward["k1"], 1.0, atol=1e-9) and np.allclose(outward["k2"], 1.0, atol=1e-9)
    inward = psx.fit_principal_curvatures(search, weights, -normals, fit=psx.CurvatureFit.through_point)
    assert np.allclose(inward["k1"], -1.0, atol=1e-9)
    tangential = np.abs(np.sum(outward["d1"] * normals, axis=1))
    assert np.max(tangential) < 1e-6  # principal directions lie in the tangent plane
    # Another search's weights are refused, naming them.
    other = psx.KdTreeSearch(points[:1000])
    with pytest.raises(ValueError, match="weights"):
        psx.fit_principal_curvatures(other, weights)


def test_weights_csr_weighted_pca_and_laplacian_against_numpy():
    points = sphere(1500, seed=8)
    search = psx.KdTreeSearch(points)
    k = 10
    uniform = psx.compute_directional_density_weights(search, psx.Neighborhood.k_nearest(k),
                                                      density_weight=psx.DensityWeight.uniform)
    offsets, indices, sigma = uniform.csr
    assert np.array_equal(offsets, np.arange(1501) * k) and np.all(sigma == 1.0)
    assert np.array_equal(indices, psx.k_nearest_neighbors(points, k)[1])
    # Laplacian: the sum of the offsets to the neighbors with σ = 1.
    neighbors = indices.reshape(1500, k)
    expected = np.sum(points[neighbors] - points[:, None, :], axis=1)
    assert np.allclose(psx.compute_weighted_laplacian(search, uniform), expected, rtol=0, atol=1e-12)
    # Weighted PCA with uniform weights is plain PCA of the point and its k nearest.
    pca = psx.estimate_pca_normals(points, k=k)
    weighted = psx.estimate_weighted_pca_normals(search, uniform)
    assert np.min(np.abs(np.sum(pca * weighted, axis=1))) > 1 - 1e-9
    # Density weights (mean one by default) and the frames.
    rbf = psx.compute_directional_density_weights(search)
    r_offsets, _, r_sigma = rbf.csr
    means = np.add.reduceat(r_sigma, r_offsets[:-1]) / np.diff(r_offsets)
    assert np.allclose(means, 1.0) and rbf.size == 1500
    assert np.min(np.abs(np.sum(rbf.frame_normals * points, axis=1))) > 0.99
    assert np.all(rbf.frame_eigenvalues[:, 0] >= rbf.frame_eigenvalues[:, 2]) and not rbf.degenerate.any()
    unit = psx.compute_directional_density_weights(
        search, density_weight_normalization=psx.WeightNormalization.partition_of_unity)
    u_offsets, _, u_sigma = unit.csr
    assert np.allclose(np.add.reduceat(u_sigma, u_offsets[:-1]), 1.0)


def test_density_weights_on_the_grid_back_end():
    points = sphere(2000, seed=2)
    grid = psx.GridSearch(points, ring=2)
    weights = psx.compute_directional_density_weights(grid, psx.Neighborhood.k_nearest(8))
    assert weights.size == 2000
    curvature = psx.fit_principal_curvatures(grid, weights, points)
    assert np.nanmedian(curvature["k1"]) == pytest.approx(1.0, abs=0.05)
