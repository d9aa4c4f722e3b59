"""The Python module's overhead over the C++ calls it wraps, in one process (issue 27's floor).

For PCA normals and the k nearest neighbors at 10^6 points, times the module's call from a numpy
array (conversion, output arrays, CSR lists, the GIL released) and the same C++ call on a
std::vector of points (the module's _reference timings, clock inside C++), best of `--runs`,
interleaved, and prints each overhead and its floor (<= 5 %).

    PYTHONPATH=build/python /usr/bin/python3 benchmark/Point_set_processing_ext/binding_overhead.py \
        [--points 1000000] [--k 16] [--runs 5] [--threads 0] [--json]
"""
import argparse
import json
import time

import numpy as np

import point_set_processing_ext as psx
from point_set_processing_ext import _core

FLOOR = 0.05


def best_of(runs, call):
    """The smallest wall-clock time of `runs` calls (seconds)."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--k", type=int, default=16)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    points = np.random.default_rng(1).uniform(size=(args.points, 3))
    reference = _core._reference
    cases = {
        "pca_normals": (lambda: psx.estimate_pca_normals(points, k=args.k, threads=args.threads),
                        lambda: reference.pca_normals_seconds(points, args.k, args.threads)),
        "k_nearest_neighbors": (lambda: psx.k_nearest_neighbors(points, args.k, threads=args.threads),
                                lambda: reference.k_nearest_seconds(points, args.k, args.threads)),
    }
    results = {"points": args.points, "k": args.k, "threads": args.threads, "floor": FLOOR}
    met = True
    for name, (binding, cpp) in cases.items():
        binding()  # warm up: first-touch of the memory, TBB's threads
        # Interleaved, so that a drift of the machine's speed falls on both alike.
        python_seconds, cpp_seconds = float("inf"), float("inf")
        for _ in range(args.runs):
            python_seconds = min(python_seconds, best_of(1, binding))
            cpp_seconds = min(cpp_seconds, cpp())
        overhead = python_seconds / cpp_seconds - 1.0
        met = met and overhead <= FLOOR
        results[name] = {"python_seconds": python_seconds, "cpp_seconds": cpp_seconds, "overhead": overhead}
        if not args.json:
            print("%-20s python %.3f s  C++ %.3f s  overhead %+.1f %% (floor <= %.0f %%)"
                  % (name, python_seconds, cpp_seconds, 100 * overhead, 100 * FLOOR))
    results["floors_met"] = met
    if args.json:
        print(json.dumps(results))
    else:
        print("floors met" if met else "floors not all met")


if __name__ == "__main__":
    main()
