"""Tiled processing on Dask (2 local workers) against one process's results."""
import numpy as np
import pytest

import psx

tiled = pytest.importorskip("point_set_processing_ext.tiled")
pytest.importorskip("distributed")
# Debian's tornado and distributed 2022.12 disagree on event loops, harmlessly.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def test_tiled_pca_normals_equal_one_process(tmp_path):
    rng = np.random.default_rng(5)
    points = rng.uniform(size=(200_000, 3)) * np.array([4.0, 2.0, 1.0])
    source, target = str(tmp_path / "in.ply"), str(tmp_path / "out.ply")
    psx.ply.write_ply(source, {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]})
    summary = tiled.run(source, target, "normals", tiles=8, n_workers=2, work_dir=str(tmp_path), k=16)
    assert summary["tiles"] == 8 and summary["points"] == 200_000
    written = psx.ply.read_ply(target)
    assert np.array_equal(psx.ply.points_of(written), points)
    assert np.array_equal(psx.ply.normals_of(written), psx.estimate_pca_normals(points, k=16))
    with pytest.raises(ValueError, match="orient"):
        tiled.run(source, target, "normals", orient="components")
    with pytest.raises(ValueError, match="stage"):
        tiled.run(source, target, "smoothing")


def test_the_command_line_writes_what_psx_normals_writes(tmp_path):
    import subprocess
    import sys

    from helpers import run_psx

    rng = np.random.default_rng(6)
    points = rng.uniform(size=(60_000, 3))
    source, target = str(tmp_path / "in.ply"), str(tmp_path / "out.ply")
    psx.ply.write_ply(source, {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]})
    done = subprocess.run([sys.executable, "-m", "point_set_processing_ext.tiled", "normals", source, target,
                           "--tiles", "4", "--workers", "2", "--method", "pca", "--k", "16", "--orient", "none"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    ours = psx.ply.read_ply(target)
    theirs = run_psx("normals", points, None, "--method", "pca", "--k", "16", "--orient", "none")
    for name in ("x", "y", "z", "nx", "ny", "nz"):
        assert np.array_equal(ours[name], theirs[name]), name


def test_a_killed_worker_loses_no_tile(tmp_path):
    """A worker process killed mid-run: Dask recomputes its tile elsewhere, the output is the same."""
    import os
    import signal
    import threading
    import time

    import distributed

    rng = np.random.default_rng(7)
    points = rng.uniform(size=(400_000, 3))
    source, target = str(tmp_path / "in.ply"), str(tmp_path / "out.ply")
    psx.ply.write_ply(source, {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]})
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = distributed.Client(cluster)
    try:
        pids = list(client.run(os.getpid).values())
        killed = []

        def kill_one():
            # Once the tiles are being computed (the partition pass comes first).
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline and not killed:
                if any(client.processing().values()):
                    os.kill(pids[0], signal.SIGKILL)
                    killed.append(pids[0])
                time.sleep(0.01)

        killer = threading.Thread(target=kill_one)
        killer.start()
        tiled.run(source, target, "normals", tiles=16, client=client, work_dir=str(tmp_path), k=16)
        killer.join()
        assert killed, "no worker was killed during the run"
    finally:
        client.close()
        cluster.close()
    written = psx.ply.read_ply(target)
    assert np.array_equal(psx.ply.normals_of(written), psx.estimate_pca_normals(points, k=16))
