"""Tiled processing on Dask against one process (issue 28's floors): peak memory and time.

Writes `--points` uniform random points as a binary PLY, then runs the stage once in a single
process (this script with --single) and tiled on a LocalCluster of `--workers` processes for
each tile count of `--tiles`; each process reports its own peak resident memory (VmHWM). Prints the ratios and the
floors: each worker's peak <= 0.25x the single process's, total time <= 1.5x, at 16 tiles.

    PYTHONPATH=build/python /usr/bin/python3 benchmark/Point_set_processing_ext/tiled_benchmark.py \
        [--points 10000000] [--tiles 4,16] [--workers 2] [--stage normals|neighborhoods|density|curvature]
        [--k 16] [--method pca|robust] [--work /tmp] [--json]

The stages other than normals run with their defaults and read the input's normals: the points
get (0, 0, 1), which costs what any normals cost. One process runs the tiles' own code on the
whole set, on every core.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

MEMORY_FLOOR = 0.25
TIME_FLOOR = 1.5


def single(path, output, stage, k, method):
    """The stage in this process: the whole cloud in memory."""
    import point_set_processing_ext as psx
    properties = psx.ply.read_ply(path)
    points = psx.ply.points_of(properties)
    if stage == "normals":
        del properties
        estimate = psx.estimate_pca_normals if method == "pca" else psx.estimate_robust_normals
        normals = estimate(points, k=k)
        values = {"nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]}
    else:
        import point_set_processing_ext.tiled as tiled
        normals = psx.ply.normals_of(properties)
        del properties
        job = tiled.STAGES[stage]()
        job.threads = 0
        values, _ = job.compute(job.phases[0], points, normals, {})
        values = {name: values[name] for name in compared(stage)}
    psx.ply.write_ply(output, {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2], **values})
    print(json.dumps({"peak_bytes": peak_rss()}))


def compared(stage):
    """The properties the stage computes."""
    if stage == "normals":
        return ("nx", "ny", "nz")
    import point_set_processing_ext.tiled as tiled
    return tuple(name for name, _ in tiled.STAGES[stage]().properties())


def peak_rss():
    """This process's peak resident memory in bytes: VmHWM, the high-water mark of its own
    address space. Not getrusage's ru_maxrss, which Linux carries across execve: a worker
    spawned by a large driver would report the driver's size."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmHWM in /proc/self/status")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10_000_000)
    parser.add_argument("--tiles", default="4,16")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--stage", default="normals", choices=["normals", "neighborhoods", "density", "curvature"])
    parser.add_argument("--k", type=int, default=16, help="normals: k")
    parser.add_argument("--method", default="pca", choices=["pca", "robust"])
    parser.add_argument("--work", default=None, help="folder of the files (default: a temporary one)")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--single", nargs=2, metavar=("IN", "OUT"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.single:
        single(args.single[0], args.single[1], args.stage, args.k, args.method)
        return

    import distributed

    import point_set_processing_ext as psx
    import point_set_processing_ext.tiled as tiled

    folder = tempfile.mkdtemp(prefix="psx_tiled_benchmark_", dir=args.work)
    try:
        source = os.path.join(folder, "input.ply")
        rng = np.random.default_rng(1)
        points = rng.uniform(size=(args.points, 3)) * np.array([4.0, 2.0, 1.0])
        columns = {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]}
        if args.stage != "normals":
            columns.update({"nx": np.zeros(args.points), "ny": np.zeros(args.points), "nz": np.ones(args.points)})
        psx.ply.write_ply(source, columns)
        del points, columns

        start = time.perf_counter()
        done = subprocess.run([sys.executable, __file__, "--single", source, os.path.join(folder, "single.ply"),
                               "--stage", args.stage, "--k", str(args.k), "--method", args.method], check=True,
                              capture_output=True,
                              text=True)
        single_seconds = time.perf_counter() - start
        single_memory = json.loads(done.stdout.strip().splitlines()[-1])["peak_bytes"]
        reference = psx.ply.read_ply(os.path.join(folder, "single.ply"), mmap=True)

        options = {"k": args.k, "method": args.method} if args.stage == "normals" else {}
        results = {"points": args.points, "workers": args.workers, "stage": args.stage, **options,
                   "single_seconds": single_seconds, "single_peak_bytes": single_memory, "tiled": []}
        for tiles in [int(t) for t in args.tiles.split(",")]:
            cluster = tiled.local_cluster(args.workers)
            client = distributed.Client(cluster)
            try:
                target = os.path.join(folder, "tiled_%d.ply" % tiles)
                start = time.perf_counter()
                summary = tiled.run(source, target, args.stage, tiles=tiles, client=client, work_dir=folder,
                                    **options)
                seconds = time.perf_counter() - start
                worker_peaks = list(client.run(peak_rss).values())
            finally:
                client.close()
                cluster.close()
            written = psx.ply.read_ply(target, mmap=True)
            equal = all(np.array_equal(written[c], reference[c], equal_nan=True) for c in compared(args.stage))
            row = {"tiles": tiles, "seconds": seconds, "time_ratio": seconds / single_seconds,
                   "worker_peak_bytes": max(worker_peaks), "memory_ratio": max(worker_peaks) / single_memory,
                   "rounds": summary["rounds"], "recomputed": summary["recomputed"], "halo": summary["halo"],
                   "equal": equal}
            results["tiled"].append(row)
            if not args.json:
                print("%2d tiles: %.1f s (%.2fx one process), worker peak %.0f MB (%.2fx), halo %.4g, %d point(s) "
                      "computed again, %s" % (tiles, seconds, row["time_ratio"], row["worker_peak_bytes"] / 2**20,
                                              row["memory_ratio"], summary["halo"], summary["recomputed"],
                                              "equal" if equal else "DIFFERENT"))
        last = results["tiled"][-1]
        met = last["equal"] and last["memory_ratio"] <= MEMORY_FLOOR and last["time_ratio"] <= TIME_FLOOR
        results["floors_met"] = met
        if args.json:
            print(json.dumps(results))
        else:
            print("one process: %.1f s, peak %.0f MB" % (single_seconds, single_memory / 2**20))
            print("floors (at %d tiles: memory <= %.2fx, time <= %.1fx): %s"
                  % (last["tiles"], MEMORY_FLOOR, TIME_FLOOR, "met" if met else "not all met"))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
