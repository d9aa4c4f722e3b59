"""Tiled processing with halos on Dask: per-point stages of the package on clouds larger than one
machine's memory, with results equal to one process's.

Every per-point algorithm of the package is local: a point's result depends on the points within
its neighborhood's reach. The input is cut into tiles, each carrying a halo at least as wide as
that reach; a tile is processed anywhere (a Dask worker), and each point's result is taken from
the tile that owns it. The reach is measured, not assumed: a tile reports the points whose
neighborhood reaches its halo's edge, and those tiles are processed again with a wider halo, so
a result never silently differs from one process's.

    import point_set_processing_ext.tiled as tiled
    tiled.run("scan.ply", "normals.ply", "normals", tiles=16, method="pca", k=16)

or from the shell, with the options of the psx command of the same name:

    python3 -m point_set_processing_ext.tiled normals scan.ply normals.ply --tiles 16 --workers 2 \\
        --method pca --k 16 --orient none

Out of core: the input PLY is read in chunks (a memory map), each tile's points (owned and halo)
go to numpy files in a work folder, each task reads its tile's files only and writes its owned
points' results, and the output is assembled in the input's order into a memory-mapped PLY.
No process holds the whole cloud.
"""
import argparse
import os
import shutil
import sys
import tempfile

import numpy as np

from . import _core, ply

# Points read or written per step of the passes over the input and the output.
CHUNK = 1 << 20
# Points of the sample the k-nearest reach is measured on.
REACH_SAMPLE = 20_000


class Stage:
    """One per-point stage: how to compute it on a tile's points, how far a point's result
    reaches, and which PLY properties it writes (those of the psx command of the same name)."""

    name = None

    def __init__(self, **options):
        self.options = options

    def reach(self, sample):
        """A first halo width from a sample of the points (units of length)."""
        raise NotImplementedError

    def compute(self, points):
        """(results by name: arrays of len(points), reach of each point) on a tile's points."""
        raise NotImplementedError

    def properties(self):
        """[(name, dtype)] of the output's per-point properties, besides x y z."""
        raise NotImplementedError


class NormalsStage(Stage):
    """`psx normals`: PCA or robust normals of the k nearest, unoriented (--orient none).

    A PCA normal depends on the point's k nearest; a robust normal also on its neighbors' PCA
    fits, so it reaches the k nearest of the k nearest: twice as far.
    """

    name = "normals"

    def __init__(self, method="pca", k=16, orient="none"):
        if method == "robust":
            # Its noise scale σ̂ is a median over the whole set: tiles would each take their own.
            raise ValueError("`method` robust is not tiled yet: its noise scale is global")
        if method != "pca":
            raise ValueError("`method` must be pca, got %r" % method)
        if orient != "none":
            raise ValueError("`orient` must be none in tiles: a consistent orientation is global "
                             "(orient the assembled result with psx normals --orient components)")
        super().__init__(method=method, k=int(k), orient=orient)
        self.hops = 1 if method == "pca" else 2

    def reach(self, sample):
        _, _, distances = _core.k_nearest_neighbors(sample, self.options["k"])
        return self.hops * float(np.max(distances)) if distances.size else 0.0

    def compute(self, points):
        k = self.options["k"]
        estimate = _core.estimate_pca_normals if self.options["method"] == "pca" else _core.estimate_robust_normals
        normals = estimate(points, k=k)
        offsets, indices, distances = _core.k_nearest_neighbors(points, k)
        own = distances[offsets[1:] - 1] if k > 0 else np.zeros(len(points))
        if self.hops == 2:
            # The farthest point the neighbors' own neighborhoods reach.
            reach = own.copy()
            rows = np.repeat(np.arange(len(points)), np.diff(offsets))
            np.maximum.at(reach, rows, distances + own[indices])
            own = reach
        return {"nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]}, own

    def properties(self):
        return [("nx", np.float64), ("ny", np.float64), ("nz", np.float64)]


STAGES = {"normals": NormalsStage}


# --- planning ------------------------------------------------------------------------------

def input_points(path):
    """The input's x y z as memory-mapped columns (binary PLY) and the vertex count."""
    properties = ply.read_ply(path, mmap=True)
    return properties, len(properties["x"])


def chunks(count):
    for begin in range(0, count, CHUNK):
        yield begin, min(count, begin + CHUNK)


def positions(properties, begin, end):
    return np.column_stack([np.asarray(properties[c][begin:end], dtype=np.float64) for c in ("x", "y", "z")])


def plan_tiles(properties, count, tiles, seed=1):
    """Tile boundaries: a grid over the bounding box whose cut planes are quantiles of a sample,
    so that the tiles hold about as many points each. Returns (cuts per axis, sample)."""
    rng = np.random.default_rng(seed)
    picks = np.sort(rng.choice(count, size=min(count, REACH_SAMPLE), replace=False))
    sample = positions(properties, 0, count)[picks] if count <= CHUNK else np.vstack(
        [positions(properties, b, e)[picks[(picks >= b) & (picks < e)] - b] for b, e in chunks(count)])
    low = np.full(3, np.inf)
    high = np.full(3, -np.inf)
    for begin, end in chunks(count):
        block = positions(properties, begin, end)
        low, high = np.minimum(low, block.min(axis=0)), np.maximum(high, block.max(axis=0))
    extent = high - low
    # Split the longest axes first: tiles = product of the counts per axis.
    counts = [1, 1, 1]
    for factor in prime_factors(tiles):
        axis = int(np.argmax(extent / np.array(counts)))
        counts[axis] *= factor
    cuts = []
    for axis in range(3):
        inner = np.quantile(sample[:, axis], np.arange(1, counts[axis]) / counts[axis]) if counts[axis] > 1 else []
        cuts.append(np.concatenate([[-np.inf], inner, [np.inf]]))
    return cuts, sample


def prime_factors(n):
    factors, p = [], 2
    while n > 1:
        while n % p == 0:
            factors.append(p)
            n //= p
        p += 1
    return factors


def tile_of(block, cuts):
    """The tile (flat index) owning each point of `block`."""
    index = np.zeros(len(block), dtype=np.int64)
    for axis in range(3):
        cell = np.searchsorted(cuts[axis], block[:, axis], side="right") - 1
        cell = np.clip(cell, 0, len(cuts[axis]) - 2)
        index = index * (len(cuts[axis]) - 1) + cell
    return index


def tile_boxes(cuts):
    """(low, high) of every tile, in the flat order of tile_of."""
    boxes = []
    for i in range(len(cuts[0]) - 1):
        for j in range(len(cuts[1]) - 1):
            for k in range(len(cuts[2]) - 1):
                boxes.append((np.array([cuts[0][i], cuts[1][j], cuts[2][k]]),
                              np.array([cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]])))
    return boxes


def partition(properties, count, boxes, cuts, halo, folder, tiles):
    """Streams the input once and writes, per chunk and tile of `tiles`, the tile's points inside
    its box grown by `halo`, with their input indices and whether the tile owns them:
    folder/tile_T/part_C.npz. Only one chunk is ever in memory."""
    for t in tiles:
        os.makedirs(os.path.join(folder, "tile_%d" % t), exist_ok=True)
    for c, (begin, end) in enumerate(chunks(count)):
        block = positions(properties, begin, end)
        owner = tile_of(block, cuts)
        ids = np.arange(begin, end, dtype=np.int64)
        for t in tiles:
            low, high = boxes[t]
            inside = np.all((block >= low - halo) & (block <= high + halo), axis=1)
            np.savez(os.path.join(folder, "tile_%d" % t, "part_%d.npz" % c),
                     points=block[inside], index=ids[inside], owned=owner[inside] == t)


def read_tile(folder, t):
    """A tile's points, input indices and ownership flags, from its parts."""
    directory = os.path.join(folder, "tile_%d" % t)
    names = [name for name in os.listdir(directory) if name.startswith("part_")]
    names.sort(key=lambda name: int(name[len("part_"):-len(".npz")]))  # in input order
    parts = [np.load(os.path.join(directory, name)) for name in names]
    return (np.vstack([p["points"] for p in parts]), np.concatenate([p["index"] for p in parts]),
            np.concatenate([p["owned"] for p in parts]))


def distance_to_outside(points, low, high, halo):
    """How far each point is from leaving the tile's box grown by `halo` (inf on open sides)."""
    return np.minimum(points - (low - halo), (high + halo) - points).min(axis=1)


def process_tile(stage_name, options, folder, t, low, high, halo):
    """One task: the stage on tile t's points; writes its owned points' results and the indices
    of the owned points whose neighborhood reaches the halo's edge (to recompute wider)."""
    stage = STAGES[stage_name](**options)
    points, index, owned = read_tile(folder, t)
    result = os.path.join(folder, "tile_%d" % t, "result.npz")
    if len(points) == 0 or not owned.any():
        np.savez(result, index=np.zeros(0, dtype=np.int64), short=np.zeros(0, dtype=np.int64))
        return 0
    values, reach = stage.compute(points)
    margin = distance_to_outside(points, low, high, halo)
    # A point is right when every point within its reach is in the tile: its reach stays
    # inside the grown box (strictly, so that a point on the edge counts as outside).
    short = owned & ~(reach < margin)
    keep = owned & ~short
    temporary = result + ".partial.npz"
    np.savez(temporary, index=index[keep], short=index[short], **{k: v[keep] for k, v in values.items()})
    os.replace(temporary, result)  # atomic: a retried task never leaves half a result
    return int(short.sum())


# --- running -------------------------------------------------------------------------------

def assemble(output, properties, count, stage, folder, tiles):
    """The output PLY in the input's order: x y z and the stage's properties, each point's from
    the tile that owns it, written through a memory map one tile at a time."""
    names = [("x", np.float64), ("y", np.float64), ("z", np.float64)] + stage.properties()
    header = ["ply", "format binary_little_endian 1.0", "element vertex %d" % count]
    header += ["property %s %s" % (ply._NAMES[np.dtype(t).str[1:]], n) for n, t in names]
    header.append("end_header")
    head = ("\n".join(header) + "\n").encode("ascii")
    dtype = np.dtype([(n, "<" + np.dtype(t).str[1:]) for n, t in names])
    with open(output, "wb") as stream:
        stream.write(head)
        stream.truncate(len(head) + dtype.itemsize * count)
    table = np.memmap(output, dtype=dtype, mode="r+", offset=len(head), shape=(count,))
    for begin, end in chunks(count):
        for c in ("x", "y", "z"):
            table[c][begin:end] = properties[c][begin:end]
    written = 0
    for t in range(tiles):
        result = np.load(os.path.join(folder, "tile_%d" % t, "result.npz"))
        index = result["index"]
        for name, _ in stage.properties():
            table[name][index] = result[name]
        written += len(index)
    table.flush()
    del table
    if written != count:
        raise RuntimeError("tiled: %d of %d points have a result" % (written, count))


def run(input, output, stage, tiles=8, client=None, n_workers=2, work_dir=None, progress=False, **parameters):
    """Runs `stage` ("normals") on the PLY file `input` in `tiles` tiles on Dask and writes the
    PLY file `output` (x y z and the stage's properties, in the input's order).

    client: a distributed.Client, a scheduler address, or None for a LocalCluster of
    `n_workers` processes (one thread each). parameters: the stage's options, named as the psx
    command's (normals: method="pca", k=16, orient="none"). Returns a dict: the tiles, the halo
    widths used, and how many tiles were recomputed with a wider halo.
    """
    import distributed

    if stage not in STAGES:
        raise ValueError("`stage` must be one of %s, got %r" % (", ".join(sorted(STAGES)), stage))
    if tiles < 1:
        raise ValueError("`tiles` must be >= 1, got %d" % tiles)
    job = STAGES[stage](**parameters)
    properties, count = input_points(input)
    if count == 0:
        raise ValueError("`input` has no points")
    own_cluster = None
    if client is None:
        own_cluster = distributed.LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                               dashboard_address=None)
        client = distributed.Client(own_cluster)
    elif isinstance(client, str):
        client = distributed.Client(client)
    folder = tempfile.mkdtemp(prefix="psx_tiled_", dir=work_dir)
    try:
        cuts, sample = plan_tiles(properties, count, tiles)
        boxes = tile_boxes(cuts)
        # The sample is sparser than the set: its k-nearest reach bounds the set's from above.
        halo = job.reach(sample)
        pending = list(range(len(boxes)))
        halos, rounds = {}, 0
        while pending:
            partition(properties, count, boxes, cuts, halo, folder, pending)  # the tiles done keep their result
            futures = {t: client.submit(process_tile, stage, job.options, folder, t, boxes[t][0], boxes[t][1], halo,
                                        key="psx-tile-%d-%d" % (rounds, t), retries=3, pure=False)
                       for t in pending}
            if progress:
                distributed.progress(list(futures.values()))
            shorts = {t: f.result() for t, f in futures.items()}
            for t in pending:
                halos[t] = halo
            pending = [t for t, short in shorts.items() if short > 0]
            halo *= 2.0
            rounds += 1
        assemble(output, properties, count, job, folder, len(boxes))
        return {"tiles": len(boxes), "halos": [halos[t] for t in range(len(boxes))], "rounds": rounds,
                "points": count}
    finally:
        shutil.rmtree(folder, ignore_errors=True)
        if own_cluster is not None:
            client.close()
            own_cluster.close()


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m point_set_processing_ext.tiled",
                                     description="A per-point stage of psx, tiled with halos on Dask.")
    parser.add_argument("stage", choices=sorted(STAGES))
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--tiles", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--scheduler", help="address of a Dask scheduler (default: a local cluster)")
    parser.add_argument("--method", default="pca", help="normals: pca")
    parser.add_argument("--k", type=int, default=16)
    parser.add_argument("--orient", default="none", help="normals: none (orientation is global)")
    args = parser.parse_args(argv)
    try:
        summary = run(args.input, args.output, args.stage, tiles=args.tiles, client=args.scheduler,
                      n_workers=args.workers, method=args.method, k=args.k, orient=args.orient)
    except ValueError as error:
        print("tiled: %s" % error, file=sys.stderr)
        return 2
    print("wrote %s: %d points in %d tiles, %d rounds" % (args.output, summary["points"], summary["tiles"],
                                                         summary["rounds"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
