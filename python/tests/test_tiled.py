"""Tiled processing on Dask (2 local workers) against one process's results."""
import numpy as np
import pytest

import psx
from helpers import scan_like

tiled = pytest.importorskip("point_set_processing_ext.tiled")
distributed = pytest.importorskip("distributed")
# Debian's tornado and distributed 2022.12 disagree on event loops, harmlessly.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


@pytest.fixture(scope="module")
def client():
    """One local cluster of 2 worker processes for the module's runs (each start costs seconds)."""
    cluster = tiled.local_cluster(2)
    connection = distributed.Client(cluster)
    yield connection
    connection.close()
    cluster.close()


def write_points(path, points, normals=None):
    properties = {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]}
    if normals is not None:
        properties.update({"nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]})
    psx.ply.write_ply(str(path), properties)
    return str(path)


def unit_normals_of(points):
    """PCA normals, with a fixed normal where the neighborhood is degenerate (the sizes refuse
    a zero normal)."""
    normals = psx.estimate_pca_normals(points, k=16)
    normals[~normals.any(axis=1)] = (0.0, 0.0, 1.0)
    return normals


SIZES = ("k_dim", "k_lambda", "e_dim", "e_lambda")


def test_tiled_pca_normals_equal_one_process(tmp_path, client):
    rng = np.random.default_rng(5)
    points = rng.uniform(size=(200_000, 3)) * np.array([4.0, 2.0, 1.0])
    source, target = write_points(tmp_path / "in.ply", points), str(tmp_path / "out.ply")
    summary = tiled.run(source, target, "normals", tiles=8, client=client, work_dir=str(tmp_path), k=16)
    assert summary["tiles"] == 8 and summary["points"] == 200_000
    written = psx.ply.read_ply(target)
    assert np.array_equal(psx.ply.points_of(written), points)
    assert np.array_equal(psx.ply.normals_of(written), psx.estimate_pca_normals(points, k=16))
    with pytest.raises(ValueError, match="orient"):
        tiled.run(source, target, "normals", client=client, orient="components")
    with pytest.raises(ValueError, match="method"):
        tiled.run(source, target, "normals", client=client, method="jet")
    with pytest.raises(ValueError, match="stage"):
        tiled.run(source, target, "smoothing", client=client)


def test_tiled_neighborhood_sizes_of_a_scan_equal_one_process(tmp_path, client):
    """The shape-aware sizes read the input's normals: the tiles carry them with the points."""
    points = scan_like(199_400, 600)
    normals = unit_normals_of(points)
    source, target = write_points(tmp_path / "in.ply", points, normals), str(tmp_path / "out.ply")
    summary = tiled.run(source, target, "neighborhoods", tiles=8, client=client, work_dir=str(tmp_path), k_max=18)
    written = psx.ply.read_ply(target)
    expected = psx.select_shape_aware_neighborhood_sizes(points, normals, k_max=18)
    assert list(written) == ["x", "y", "z", "nx", "ny", "nz", *SIZES]
    assert written["k_dim"].dtype == np.int32
    assert np.array_equal(psx.ply.points_of(written), points)
    assert np.array_equal(psx.ply.normals_of(written), normals)
    for name in SIZES:
        assert np.array_equal(written[name], expected[name], equal_nan=True), name
    assert summary["recomputed"] > 0  # the outliers
    with pytest.raises(ValueError, match="nx ny nz"):
        tiled.run(write_points(tmp_path / "bare.ply", points[:1000]), target, "neighborhoods", client=client)
    with pytest.raises(ValueError, match="normals"):
        tiled.run(source, target, "neighborhoods", client=client, normals="pca")
    with pytest.raises(ValueError, match="k_max"):
        tiled.run(source, target, "neighborhoods", client=client, k_min=8, k_max=7)
    with pytest.raises(ValueError, match="sigmoid_a"):
        tiled.run(source, target, "neighborhoods", client=client, sigmoid_a=1.5)


@pytest.mark.parametrize("stage, options", [("density", {}), ("curvature", {"method": "fit", "weights": "rbf"})])
def test_tiled_density_weights_and_curvatures_of_a_scan_equal_one_process(tmp_path, client, stage, options):
    """The stages on the directional density weights of the relaxed 12 nearest: the tiles carry
    the input's normals, which give the curvatures' signs (and density's normals their side)."""
    points = scan_like(199_400, 600)
    normals = unit_normals_of(points)
    source, target = write_points(tmp_path / "in.ply", points, normals), str(tmp_path / "out.ply")
    summary = tiled.run(source, target, stage, tiles=8, client=client, work_dir=str(tmp_path), **options)
    job = tiled.STAGES[stage](**options)
    expected, _ = job.compute("weighted", points, normals, {})
    written = psx.ply.read_ply(target)
    assert list(written) == job.copied() + [name for name, _ in job.properties()]
    assert np.array_equal(psx.ply.points_of(written), points)
    for name, values in expected.items():
        assert np.array_equal(written[name], values, equal_nan=True), name
    if stage == "curvature":
        assert np.array_equal(psx.ply.normals_of(written), normals)
    assert summary["recomputed"] > 0  # the outliers
    with pytest.raises(ValueError, match="weights"):
        tiled.run(source, target, stage, client=client, weights="sharp")
    with pytest.raises(ValueError, match="k"):
        tiled.run(source, target, stage, client=client, k=1)


@pytest.mark.parametrize("count, tiles", [(12, 2), (300, 16)])
def test_tiles_of_fewer_points_than_a_neighborhood_are_not_taken_as_exact(tmp_path, client, monkeypatch, count,
                                                                          tiles):
    """A tile holding fewer points than a neighborhood asks for: its results would change with
    any point added, however far, so their reach is infinite and they are computed again on
    every point (with 12 points, the whole set is smaller than the 16 nearest)."""
    monkeypatch.setattr(tiled, "HALO_SAFETY", 0.05)
    points = np.random.default_rng(count).uniform(size=(count, 3)) * np.array([8.0, 1.0, 1.0])
    normals = unit_normals_of(points)
    source = write_points(tmp_path / "in.ply", points, normals)
    def as_normals(normals):
        return dict(zip(("nx", "ny", "nz"), normals.T))

    sizes = psx.select_shape_aware_neighborhood_sizes(points, normals)
    curvatures, _ = tiled.CurvatureStage().compute("weighted", points, normals, {})
    for stage, options, expected in [
            ("normals", {"k": 16}, as_normals(psx.estimate_pca_normals(points, k=16))),
            ("normals", {"k": 8, "method": "robust"}, as_normals(psx.estimate_robust_normals(points, k=8))),
            ("neighborhoods", {}, {name: sizes[name] for name in SIZES}),
            ("curvature", {}, curvatures)]:
        target = str(tmp_path / "out.ply")
        summary = tiled.run(source, target, stage, tiles=tiles, client=client, work_dir=str(tmp_path), **options)
        assert summary["recomputed"] > 0
        written = psx.ply.read_ply(target)
        for name, values in expected.items():
            assert np.array_equal(written[name], values, equal_nan=True), (stage, options, name)


def test_progress_shows_dasks_bar_for_each_pass(tmp_path, client, capsys):
    points = np.random.default_rng(3).uniform(size=(20_000, 3))
    source, target = write_points(tmp_path / "in.ply", points), str(tmp_path / "out.ply")
    tiled.run(source, target, "normals", tiles=4, client=client, work_dir=str(tmp_path), progress=True)
    # Planning, partition, tiles, assembly.
    assert capsys.readouterr().out.count("100% Completed") == 4
    assert np.array_equal(psx.ply.normals_of(psx.ply.read_ply(target)), psx.estimate_pca_normals(points))


def test_bad_input_is_refused_and_left_as_it_was(tmp_path, client):
    points = np.random.default_rng(4).uniform(size=(1000, 3))
    source = write_points(tmp_path / "in.ply", points)
    before = open(source, "rb").read()
    with pytest.raises(ValueError, match="output"):
        tiled.run(source, source, "normals", client=client)
    ascii_source = tmp_path / "ascii.ply"
    ascii_source.write_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
                            "property double z\nend_header\n0 0 0\n")
    with pytest.raises(ValueError, match="binary"):
        tiled.run(str(ascii_source), str(tmp_path / "out.ply"), "normals", client=client)
    with pytest.raises(ValueError, match="k"):
        tiled.run(source, str(tmp_path / "out.ply"), "normals", client=client, k=1)
    assert open(source, "rb").read() == before
    # A coordinate that is not finite: the tile holding it fails, and no half-written output stays.
    points[10, 2] = np.nan
    with pytest.raises(ValueError, match="finite"):
        tiled.run(write_points(tmp_path / "nan.ply", points), str(tmp_path / "out.ply"), "normals", client=client)
    assert not (tmp_path / "out.ply").exists()


@pytest.mark.parametrize("method", ["pca", "robust"])
def test_tiled_normals_of_a_scan_equal_one_process(tmp_path, client, method):
    """Ties and outliers: the tiles break ties as one process does (by input index), and the
    robust normals' σ̂ is the whole set's, not each tile's."""
    points = scan_like(199_400, 600)
    source, target = write_points(tmp_path / "in.ply", points), str(tmp_path / "out.ply")
    summary = tiled.run(source, target, "normals", tiles=8, client=client, work_dir=str(tmp_path), k=16,
                        method=method)
    estimate = psx.estimate_pca_normals if method == "pca" else psx.estimate_robust_normals
    written = psx.ply.read_ply(target)
    assert np.array_equal(psx.ply.points_of(written), points)
    assert np.array_equal(psx.ply.normals_of(written), estimate(points, k=16))
    # The outliers' reach crosses any halo sized for the sheet: they are computed again.
    assert summary["recomputed"] > 0 and summary["rounds"] == 2
    if method == "robust":
        assert summary["noise_scale"] > 0


def test_points_computed_again_with_a_narrow_halo_are_equal(tmp_path, client, monkeypatch):
    """A halo far narrower than the reach: many points cross it, and each is computed again on
    the points gathered around it from the whole input."""
    monkeypatch.setattr(tiled, "HALO_SAFETY", 0.3)
    rng = np.random.default_rng(8)
    points = rng.uniform(size=(100_000, 3)) * np.array([2.0, 2.0, 1.0])
    source, target = write_points(tmp_path / "in.ply", points), str(tmp_path / "out.ply")
    summary = tiled.run(source, target, "normals", tiles=8, client=client, work_dir=str(tmp_path), k=16,
                        method="robust")
    assert summary["recomputed"] > 1000
    assert np.array_equal(psx.ply.normals_of(psx.ply.read_ply(target)), psx.estimate_robust_normals(points, k=16))


def test_the_global_statistics_are_exact(tmp_path, monkeypatch):
    """The median by radix selection is np.partition's; the mean sums in order, one at a time;
    rows staged in pieces by two tasks land where they belong, window by window."""
    monkeypatch.setattr(tiled, "CHUNK", 1000)
    monkeypatch.setattr(tiled, "WINDOW", 4096)
    rng = np.random.default_rng(9)
    count = 25_001
    values = np.concatenate([rng.exponential(size=count - 2000), np.zeros(1000), np.full(1000, 0.5)])
    table = tiled.Table.create(str(tmp_path / "values.bin"), [("a", "<f8"), ("b", "<f8")], count,
                               str(tmp_path / "pieces"))
    first = np.sort(rng.choice(count, size=count // 2, replace=False))
    second = np.setdiff1d(np.arange(count), first)
    for name, index in (("one", first), ("two", second)):
        table.stage(name, index, {"a": values[index], "b": -values[index]})
    assert sum(table.assemble(window, None) for window in table.windows()) == count
    assert np.array_equal(table.column("a", 0, count), values)
    assert np.array_equal(table.column("b", 0, count), -values)
    assert tiled.median_of(table, "a") == np.partition(values, count // 2)[count // 2]
    total = 0.0
    for value in values:
        total += float(value)
    assert tiled.sequential_mean(table, "a") == total / count


def test_the_command_line_writes_what_psx_normals_writes(tmp_path):
    import subprocess
    import sys

    from helpers import run_psx

    rng = np.random.default_rng(6)
    points = rng.uniform(size=(60_000, 3))
    source, target = write_points(tmp_path / "in.ply", points), str(tmp_path / "out.ply")
    done = subprocess.run([sys.executable, "-m", "point_set_processing_ext.tiled", "normals", source, target,
                           "--tiles", "4", "--workers", "2", "--method", "robust", "--k", "16", "--orient", "none"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    ours = psx.ply.read_ply(target)
    theirs = run_psx("normals", points, None, "--method", "robust", "--k", "16", "--orient", "none")
    for name in ("x", "y", "z", "nx", "ny", "nz"):
        assert np.array_equal(ours[name], theirs[name]), name


def test_the_command_line_writes_what_psx_neighborhoods_writes(tmp_path):
    import subprocess
    import sys

    from helpers import run_psx

    points = scan_like(40_000, 100, seed=8)
    normals = unit_normals_of(points)
    source, target = write_points(tmp_path / "in.ply", points, normals), str(tmp_path / "out.ply")
    options = ["--k-min", "5", "--k-max", "16", "--sigmoid-a", "0.5", "--sigmoid-b", "2"]
    done = subprocess.run([sys.executable, "-m", "point_set_processing_ext.tiled", "neighborhoods", source, target,
                           "--tiles", "4", "--normals", "input", *options], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    ours = psx.ply.read_ply(target)
    theirs = run_psx("neighborhoods", points, normals, "--normals", "input", *options)
    assert list(ours) == list(theirs)
    for name in ours:
        assert ours[name].dtype == theirs[name].dtype, name
        assert np.array_equal(ours[name], theirs[name], equal_nan=True), name
    refused = subprocess.run([sys.executable, "-m", "point_set_processing_ext.tiled", "neighborhoods", source, target,
                              "--normals", "mesh"], capture_output=True, text=True)
    assert refused.returncode == 2 and "normals" in refused.stderr


@pytest.mark.parametrize("stage, options", [("density", ["--weights", "cov", "--k", "10"]),
                                            ("curvature", ["--method", "monge", "--weights", "arc"]),
                                            ("curvature", ["--method", "fit", "--fit", "through-point"])])
def test_the_command_line_writes_what_psx_density_and_curvature_write(tmp_path, stage, options):
    import subprocess
    import sys

    from helpers import run_psx

    points = scan_like(30_000, 100, seed=9)
    normals = unit_normals_of(points)
    source, target = write_points(tmp_path / "in.ply", points, normals), str(tmp_path / "out.ply")
    done = subprocess.run([sys.executable, "-m", "point_set_processing_ext.tiled", stage, source, target,
                           "--tiles", "4", *options], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    ours = psx.ply.read_ply(target)
    theirs = run_psx(stage, points, normals, *options)
    assert list(ours) == list(theirs)
    for name in ours:
        assert np.array_equal(ours[name], theirs[name], equal_nan=True), name


def test_a_killed_worker_loses_no_tile(tmp_path):
    """A worker process killed mid-run: Dask recomputes its tile elsewhere, the output is the same."""
    import os
    import signal
    import threading
    import time

    rng = np.random.default_rng(7)
    points = rng.uniform(size=(400_000, 3))
    source, target = write_points(tmp_path / "in.ply", points), str(tmp_path / "out.ply")
    cluster = tiled.local_cluster(2)
    connection = distributed.Client(cluster)
    try:
        pids = list(connection.run(os.getpid).values())
        killed = []

        def kill_one():
            # Once the tiles are being computed (the planning and the partition come first).
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline and not killed:
                if any("tile_task" in key for keys in connection.processing().values() for key in keys):
                    os.kill(pids[0], signal.SIGKILL)
                    killed.append(pids[0])
                time.sleep(0.01)

        killer = threading.Thread(target=kill_one)
        killer.start()
        tiled.run(source, target, "normals", tiles=16, client=connection, work_dir=str(tmp_path), k=16)
        killer.join()
        assert killed, "no worker was killed during the run"
    finally:
        connection.close()
        cluster.close()
    written = psx.ply.read_ply(target)
    assert np.array_equal(psx.ply.normals_of(written), psx.estimate_pca_normals(points, k=16))
