"""The first bindings against the C++ layer's results and their error handling."""
import os

import numpy as np
import pytest

import psx
import point_set_processing_ext
from helpers import psx_tool, run_psx, scan_like, sphere


def test_import_names():
    assert psx.estimate_pca_normals is point_set_processing_ext.estimate_pca_normals
    assert psx.__version__.count(".") == 2


def test_pca_normals_are_radial_on_a_sphere():
    points = sphere(5000)
    normals = psx.estimate_pca_normals(points)
    assert normals.shape == (5000, 3) and normals.dtype == np.float64
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)
    cosines = np.abs(np.sum(normals * points, axis=1))
    assert np.min(cosines) > 0.99


def test_pca_normals_equal_psx_normals():
    """Bit-identical to `psx normals --method pca --k 16 --orient none`."""
    points = sphere(3000, seed=5)
    written = psx_tool_normals(points, "--method", "pca", "--k", "16", "--orient", "none")
    if written is None:
        pytest.skip("the psx command line is not built")
    assert np.array_equal(psx.estimate_pca_normals(points, k=16), written)


def test_every_thread_count_gives_the_same_result():
    """threads=1 runs the sequential path, 0 every core, 2 an arena of two: the same numbers."""
    points = sphere(4000)
    sequential = psx.estimate_pca_normals(points, threads=1)
    neighbors = psx.k_nearest_neighbors(points, 8, threads=1)
    for threads in (0, 2):
        assert np.array_equal(psx.estimate_pca_normals(points, threads=threads), sequential)
        for x, y in zip(psx.k_nearest_neighbors(points, 8, threads=threads), neighbors):
            assert np.array_equal(x, y)
        search = psx.KdTreeSearch(points, threads=threads)
        for x, y in zip(search.k_nearest(8, threads=1), neighbors):
            assert np.array_equal(x, y)
    with pytest.raises(ValueError, match="`threads`"):
        psx.estimate_pca_normals(points, threads=-1)


def test_k_nearest_neighbors_against_brute_force():
    points = sphere(500, seed=9)
    k = 7
    offsets, indices, distances = psx.k_nearest_neighbors(points, k)
    assert offsets.shape == (501,) and offsets.dtype == np.int64
    assert indices.shape == (500 * k,) and distances.shape == (500 * k,)
    assert np.array_equal(offsets, np.arange(501) * k)
    all_distances = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=2)
    np.fill_diagonal(all_distances, np.inf)
    truth = np.sort(all_distances, axis=1)[:, :k]
    found = distances.reshape(500, k)
    assert np.allclose(found, truth, rtol=0, atol=1e-12)
    assert np.all(np.diff(found, axis=1) >= 0)          # nearest first
    assert not np.any(indices.reshape(500, k) == np.arange(500)[:, None])  # itself excluded
    recomputed = np.linalg.norm(points[indices.reshape(500, k)] - points[:, None, :], axis=2)
    assert np.allclose(recomputed, found, rtol=0, atol=1e-12)


def test_k_nearest_are_exact_at_the_ties_of_a_quantized_scan():
    """The k nearest are the first k of the k + 8 nearest: ties at the k-th distance go to the
    smallest indices, and a point within rounding of the k-th is never missed (CGAL's search
    missed one at point 17,802 of this set: it returned one an ulp farther instead)."""
    points = scan_like()
    offsets, indices, _ = psx.k_nearest_neighbors(points, 16)
    wider, wider_indices, _ = psx.k_nearest_neighbors(points, 24)
    assert np.array_equal(indices.reshape(-1, 16), wider_indices.reshape(-1, 24)[:, :16])


def test_float32_and_non_contiguous_input_are_converted():
    points = sphere(2000)
    expected = psx.estimate_pca_normals(points)
    wide = np.zeros((2000, 6))
    wide[:, ::2] = points
    assert np.array_equal(psx.estimate_pca_normals(wide[:, ::2]), expected)
    single = points.astype(np.float32)
    assert np.array_equal(psx.estimate_pca_normals(single), psx.estimate_pca_normals(single.astype(np.float64)))


def test_bad_parameters_raise_value_error_naming_them():
    points = sphere(100)
    with pytest.raises(ValueError, match="`k`"):
        psx.k_nearest_neighbors(points, 0)
    with pytest.raises(ValueError, match="`k`"):
        psx.estimate_pca_normals(points, k=1)
    with pytest.raises(ValueError, match="`points`"):
        psx.estimate_pca_normals(np.zeros((10, 2)))
    bad = points.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError):
        psx.estimate_pca_normals(bad)
    assert not np.isnan(points).any()  # the input is left as it was


@pytest.mark.parametrize("threads", [1, 0])
def test_ctrl_c_cancels_with_keyboard_interrupt(threads):
    """Ctrl-C cancels through the package's callback on either path."""
    points = np.random.default_rng(1).uniform(size=(1_000_000, 3))
    assert_ctrl_c_cancels("pca normals", lambda: psx.estimate_pca_normals(points, threads=threads), points)
    assert_ctrl_c_cancels("k nearest", lambda: psx.k_nearest_neighbors(points, 16, threads=threads), points)


def assert_ctrl_c_cancels(name, call, data):
    """SIGINT a tenth of a whole call's time into `call`: KeyboardInterrupt, well before the call
    would have ended (a handler run only after the return would take as long), `data` untouched."""
    import signal
    import threading
    import time

    original = data.copy()
    start = time.monotonic()
    call()
    whole = time.monotonic() - start
    # Python's own handler, whatever the launcher left: a shell that starts a job in the background
    # without job control ignores SIGINT for it, and Python then installs no handler at all.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        # Two tries: a busy machine can delay one (a handler run only after the return fails both).
        for attempt in range(2):
            timer = threading.Timer(0.1 * whole, lambda: os.kill(os.getpid(), signal.SIGINT))
            start = time.monotonic()
            timer.start()
            try:
                with pytest.raises(KeyboardInterrupt):
                    call()
            finally:
                timer.cancel()
            cancelled = time.monotonic() - start
            assert np.array_equal(data, original), name
            if cancelled < 0.6 * whole:
                break
    finally:
        signal.signal(signal.SIGINT, previous)
    assert cancelled < 0.6 * whole, "%s: cancelled after %.2f s of %.2f s" % (name, cancelled, whole)


def brute_force_ball(points, i, radius):
    distances = np.linalg.norm(points - points[i], axis=1)
    inside = np.flatnonzero(distances <= radius)
    return set(inside[inside != i].tolist())


def test_search_objects_give_every_definition():
    points = sphere(800, seed=4)
    kd = psx.KdTreeSearch(points)
    assert kd.size == 800
    k_offsets, k_indices, _ = kd.k_nearest(10)
    for a, b in zip((k_offsets, k_indices), psx.k_nearest_neighbors(points, 10)[:2]):
        assert np.array_equal(a, b)
    offsets, indices, distances = kd.radius(0.15)
    for i in range(0, 800, 37):
        assert set(indices[offsets[i]:offsets[i + 1]].tolist()) == brute_force_ball(points, i, 0.15)
    offsets, indices, distances = kd.k_nearest_in_radius(10, 0.1)
    counts = np.diff(offsets)
    assert counts.max() <= 10 and np.all(distances <= 0.1)
    relaxed_offsets, _, _ = kd.relaxed_k_nearest(10)
    assert np.all(np.diff(relaxed_offsets) >= 10)
    relaxed_offsets, _, relaxed_distances = kd.relaxed_radius(0.1)
    assert relaxed_distances.size >= kd.radius(0.1)[1].size
    # The grid is approximate: its lists are true distances to other points, nearest first, and
    # wider rings find more of the exact neighbors (measured 0.44, 0.70, 0.86 for rings 1-3).
    overlaps = []
    for ring in (1, 2, 3):
        grid = psx.GridSearch(points, ring=ring)
        assert grid.size == 800
        g_offsets, g_indices, g_distances = grid.k_nearest(10)
        assert np.array_equal(g_offsets, k_offsets)
        found = g_distances.reshape(800, 10)
        assert np.all(np.diff(found, axis=1) >= 0)
        assert not np.any(g_indices.reshape(800, 10) == np.arange(800)[:, None])
        recomputed = np.linalg.norm(points[g_indices.reshape(800, 10)] - points[:, None, :], axis=2)
        assert np.allclose(recomputed, found, rtol=0, atol=1e-12)
        overlaps.append(np.mean([len(set(g_indices[g_offsets[i]:g_offsets[i + 1]])
                                     & set(k_indices[k_offsets[i]:k_offsets[i + 1]])) for i in range(800)]) / 10)
    assert overlaps[0] < overlaps[1] < overlaps[2]
    with pytest.raises(ValueError, match="`radius`"):
        kd.radius(-1.0)
    with pytest.raises(ValueError, match="`k`"):
        psx.GridSearch(points).k_nearest(0)
    with pytest.raises(ValueError, match="`ring`"):
        psx.GridSearch(points, ring=0)


def psx_tool_normals(points, *options):
    """The normals `psx normals` writes for `points` with `options`, or None without the tool."""
    if psx_tool() is None:
        return None
    return psx.ply.normals_of(run_psx("normals", points, None, *options))


def test_robust_normals_equal_psx_normals_and_keep_a_cube_face():
    rng = np.random.default_rng(2)
    faces = []
    for axis in range(3):  # three faces of a cube meeting at a corner
        face = rng.uniform(0.0, 1.0, size=(1500, 3))
        face[:, axis] = 0.0
        faces.append(face)
    points = np.vstack(faces)
    normals = psx.estimate_robust_normals(points, k=16)
    truth = np.repeat(np.eye(3), 1500, axis=0)
    on_face = np.abs(np.sum(normals * truth, axis=1)) > np.cos(np.radians(10))
    pca_on_face = np.abs(np.sum(psx.estimate_pca_normals(points) * truth, axis=1)) > np.cos(np.radians(10))
    assert np.mean(on_face) > np.mean(pca_on_face)
    written = psx_tool_normals(points, "--method", "robust", "--k", "16", "--orient", "none")
    if written is not None:
        assert np.array_equal(normals, written)


def test_orient_normals_points_every_sphere_outward_and_leaves_the_input():
    first, second = sphere(2000, seed=1), sphere(2000, seed=2) + np.array([5.0, 0.0, 0.0])
    points = np.vstack([first, second])
    centers = np.vstack([np.zeros((2000, 3)), np.tile([5.0, 0.0, 0.0], (2000, 1))])
    unoriented = psx.estimate_pca_normals(points)
    before = unoriented.copy()
    oriented, report = psx.orient_normals(points, unoriented)
    assert np.array_equal(unoriented, before)
    assert report["number_of_components"] == 2 and report["component_sizes"] == [2000, 2000]
    assert report["unoriented_points"] == []
    assert np.all(np.sum(oriented * (points - centers), axis=1) > 0)
    written = psx_tool_normals(points, "--method", "pca", "--k", "16")
    if written is not None:
        assert np.array_equal(oriented, written)
    # CGAL's MST orients the component of the highest point only and says which it left.
    _, mst = psx.orient_normals(points, unoriented, method="mst")
    assert len(mst["unoriented_points"]) == 2000
    with pytest.raises(ValueError, match="`method`"):
        psx.orient_normals(points, unoriented, method="hoppe")
    with pytest.raises(ValueError, match="`normals`"):
        psx.orient_normals(points, unoriented[:10])


def test_jet_normals_equal_psx_normals_and_read_only_input_is_read():
    points = sphere(3000, seed=6)
    points.setflags(write=False)  # e.g. a memory-mapped file opened read only
    normals = psx.estimate_jet_normals(points, k=16)
    written = psx_tool_normals(points, "--method", "jet", "--k", "16", "--orient", "none")
    if written is not None:
        assert np.array_equal(normals, written)
    assert np.min(np.abs(np.sum(normals * points, axis=1))) > 0.99
    frozen = normals.copy()
    frozen.setflags(write=False)
    oriented, _ = psx.orient_normals(points, frozen)
    sizes = psx.select_shape_aware_neighborhood_sizes(points, oriented)
    assert sizes["k_dim"].shape == (3000,)


def long_calls():
    """One long call per family with a progress callback, on inputs that take about a second."""
    rng = np.random.default_rng(4)
    blob = rng.uniform(size=(300_000, 3))
    shell = sphere(200_000, seed=8) + rng.normal(scale=0.002, size=(200_000, 3))
    shell_normals = shell / np.linalg.norm(shell, axis=1, keepdims=True)
    search = psx.KdTreeSearch(shell)
    return {
        "robust normals": (blob, lambda: psx.estimate_robust_normals(blob)),
        "sizes": (shell, lambda: psx.select_shape_aware_neighborhood_sizes(shell, shell_normals)),
        "density weights": (shell, lambda: psx.compute_directional_density_weights(search)),
        "mls": (shell, lambda: psx.mls_project_point_set(shell[:12_000])),
        "features": (shell, lambda: psx.compute_mls_feature_measures(shell[:15_000])),
        "nvt": (shell, lambda: psx.nvt_denoise_point_set(shell[:60_000], shell_normals[:60_000],
                                                         number_of_iterations=6)),
    }


def test_ctrl_c_cancels_every_family():
    """The same for the other families' long calls (both cores)."""
    for name, (data, call) in long_calls().items():
        assert_ctrl_c_cancels(name, call, data)
