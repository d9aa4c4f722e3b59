"""NVT denoising against psx denoise and a noisy cube's faces."""
import numpy as np
import pytest

import psx
from helpers import noisy_cube, run_psx


def distance_to_cube(points):
    """Distance of each point to the surface of [-1, 1]^3 (points near it)."""
    return np.abs(np.max(np.abs(points), axis=1) - 1.0)


def test_denoising_equals_psx_denoise_and_keeps_the_cube():
    points, truth_normals = noisy_cube(800, 0.01)
    normals = psx.estimate_robust_normals(points)
    normals, _ = psx.orient_normals(points, normals)
    before = points.copy(), normals.copy()
    denoised, filtered, features, summary = psx.nvt_denoise_point_set(points, normals, number_of_iterations=5)
    assert np.array_equal(points, before[0]) and np.array_equal(normals, before[1])
    written = run_psx("denoise", points, normals, "--iterations", "5")
    assert np.array_equal(denoised, psx.ply.points_of(written))
    assert np.array_equal(filtered, psx.ply.normals_of(written))
    assert np.array_equal(features, written["feature"].astype(np.int8))
    # Five iterations on 800 points a face: measured 0.64 times the input's mean distance.
    assert np.mean(distance_to_cube(denoised)) < 0.75 * np.mean(distance_to_cube(points))
    assert summary["iterations"] == 5 and summary["edges"] > 0
    assert summary["corners"] + summary["edges"] + summary["flats"] == points.shape[0]
    assert set(np.unique(features)) <= {int(psx.FeatureLabel.face), int(psx.FeatureLabel.edge),
                                        int(psx.FeatureLabel.corner)}


def test_denoising_without_normals_and_the_automatic_choices():
    points, _ = noisy_cube(400, 0.01, seed=3)
    denoised, filtered, _, summary = psx.nvt_denoise_point_set(points, number_of_iterations=2, nvt_automatic_tau=True,
                                                               nvt_automatic_rho=True)
    assert filtered is None and summary["estimated_normals"]
    assert 0 < summary["tau"] < 1 and summary["rho"] != psx.nvt_denoise_point_set(points, number_of_iterations=1)[3]["rho"]
    given, _, _, given_summary = psx.nvt_denoise_point_set(points, number_of_iterations=2, neighbor_radius=0.2,
                                                           nvt_nu=0.1)
    assert given_summary["epsilon"] == 0.2 and given_summary["nu"] == 0.1
    assert np.max(np.linalg.norm(given - points, axis=1)) <= 0.1 + 1e-12
    with pytest.raises(ValueError, match="nvt_tau"):
        psx.nvt_denoise_point_set(points, nvt_tau=0.2, nvt_automatic_tau=True)
    with pytest.raises(ValueError, match="number_of_iterations"):
        psx.nvt_denoise_point_set(points, number_of_iterations=0)
    with pytest.raises(ValueError, match="points"):
        psx.nvt_denoise_point_set(points[:3])
