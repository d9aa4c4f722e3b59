"""Tiled processing with halos on Dask: per-point stages of the package on clouds larger than one
machine's memory, with results equal to one process's.

Every per-point algorithm of the package is local: a point's result depends on the points within
its reach (its k nearest, or its neighbors' k nearest as well). The input is cut into tiles, each
carrying a halo; a tile is processed on any Dask worker, and each point's result is taken from the
tile that owns it. The reach is measured, not assumed: each result comes with the distance to the
farthest point it used (the C++ `neighborhood_reach_map`), and a point whose reach crosses its
tile's halo is computed again on the points around it, gathered from the whole input within a
radius that bounds its true reach. A result never silently differs from one process's.

    import point_set_processing_ext.tiled as tiled
    tiled.run("scan.ply", "normals.ply", "normals", tiles=16, method="pca", k=16)

or from the shell, with the options of the psx command of the same name:

    python3 -m point_set_processing_ext.tiled normals scan.ply normals.ply --tiles 16 --workers 2 \\
        --method pca --k 16 --orient none

Out of core: every pass over the input is a set of Dask tasks reading a range of rows of the
(memory-mapped, binary) input PLY; each tile's points (owned and halo) go to numpy files in a work
folder; each tile task reads its tile's files only and stages its owned points' results in
pieces, one per window of the output PLY; one task per window writes the window whole, in the
input's order. No process holds the whole cloud: the driver holds the tile plan and the few
points to compute again.

Global quantities are computed from all tiles exactly as one process computes them: the robust
normals' noise scale σ̂ is the median of every point's plane residual (an exact selection over
the tiles' values) and the mean of every nearest-neighbor distance, summed in the input's order.
"""
import argparse
import ctypes
import os
import shutil
import sys
import tempfile

import numpy as np

from . import _core, ply

# Rows per task of the passes over the input.
CHUNK = 1 << 20
# Points of the sample the tiles are planned on and the first halo is estimated from.
SAMPLE = 20_000
# Bytes of the output one assembly task writes at once.
WINDOW = 1 << 25
# The first halo, in units of the median reach estimated from the sample: a narrower one leaves
# more points to compute again, a wider one more halo points in every tile.
HALO_SAFETY = 2.0
# A point computed again is safe when its reach stays this much inside the gathered radius.
RADIUS_SLACK = 1.0 + 1e-9


# --- where rows go ---------------------------------------------------------------------------

class Table:
    """`count` rows of the structured `dtype` at byte `offset` of the file `path`: the vertices of
    the output PLY, or a work array. Tasks do not write into it directly: each stages its rows
    as pieces, one per window of WINDOW bytes of the file (`stage()`), and one task per window
    assembles them with the input's x y z and writes the window at once (`assemble()`).
    Scattering rows through a memory map instead faults in every page of the file once per tile
    when the input is not in spatial order."""

    def __init__(self, path, offset, dtype, count, pieces, copied=()):
        self.path, self.offset, self.dtype, self.count, self.pieces = path, offset, np.dtype(dtype), count, pieces
        self.rows_per_window = max(1, WINDOW // self.dtype.itemsize)
        # Fields copied from the input's vertex properties of the same names (x y z, and the
        # normals a stage reads), and the values the tiles stage.
        self.copied = list(copied)
        self.values = [name for name in self.dtype.names if name not in self.copied]
        types = {self.dtype[name] for name in self.values}
        # The pieces hold the values as one matrix, of their common type (exact for the int32
        # sizes too).
        self.value_type = types.pop() if len(types) == 1 else np.dtype("<f8")
        # Rows of one type throughout are written as a matrix, fields as its columns: the copied
        # fields as its first columns and the values as a block of columns, when laid out so.
        names = list(self.dtype.names)
        self.uniform = len({self.dtype[name] for name in names}) == 1
        first = names.index(self.values[0]) if self.values else 0
        self.copied_columns = self.uniform and names[:len(self.copied)] == self.copied
        self.value_columns = (slice(first, first + len(self.values))
                              if self.uniform and names[first:first + len(self.values)] == self.values else None)

    @classmethod
    def create_ply(cls, path, dtype, count, pieces, copied):
        return cls(path, ply.create_ply(path, dtype, count), dtype, count, pieces, copied)

    @classmethod
    def create(cls, path, dtype, count, pieces):
        with open(path, "wb") as stream:
            stream.truncate(np.dtype(dtype).itemsize * count)
        return cls(path, 0, dtype, count, pieces)

    def windows(self):
        return range((self.count + self.rows_per_window - 1) // self.rows_per_window)

    def stage(self, name, index, values):
        """Stages the rows `index` (increasing) with `values` ({field: array}) as pieces `name` of
        their windows, written whole (a retried task writes the same files)."""
        bounds = np.searchsorted(index, np.arange(0, self.count + self.rows_per_window, self.rows_per_window))
        for window in self.windows():
            first, last = bounds[window], bounds[window + 1]
            if first == last:
                continue
            directory = os.path.join(self.pieces, "window_%d" % window)
            os.makedirs(directory, exist_ok=True)
            target = os.path.join(directory, name + ".npz")
            with open(target + ".partial", "wb") as stream:
                np.savez(stream, index=index[first:last],
                         values=np.column_stack([values[f][first:last] for f in self.values]).astype(self.value_type))
            os.replace(target + ".partial", target)

    def assemble(self, window, source):
        """Writes window `window` of the table from its pieces and, for the copied fields, the
        rows of the input PLY `source`. Returns the number of rows the pieces held."""
        begin = window * self.rows_per_window
        end = min(self.count, begin + self.rows_per_window)
        rows = np.empty(end - begin, dtype=self.dtype)  # every row is written, or the run fails
        matrix = rows.view(self.dtype[0]).reshape(len(rows), len(self.dtype.names)) if self.uniform else None
        if self.copied:
            block = vertex_columns(source, self.copied, begin, end)
            if self.copied_columns:
                matrix[:, :len(self.copied)] = block
            else:
                for j, name in enumerate(self.copied):
                    rows[name] = block[:, j]
        directory = os.path.join(self.pieces, "window_%d" % window)
        held = 0
        for name in sorted(os.listdir(directory)) if os.path.isdir(directory) else []:
            if name.endswith(".npz"):
                piece = np.load(os.path.join(directory, name))
                at, values = piece["index"] - begin, piece["values"]
                if self.value_columns is not None:
                    matrix[at, self.value_columns] = values
                else:
                    for j, field in enumerate(self.values):
                        rows[field][at] = values[:, j]
                held += len(at)
        descriptor = os.open(self.path, os.O_WRONLY)
        try:
            os.pwrite(descriptor, memoryview(rows).cast("B"), self.offset + begin * self.dtype.itemsize)
        finally:
            os.close(descriptor)
        return held

    def column(self, name, begin, end):
        view = np.memmap(self.path, dtype=self.dtype, mode="r", offset=self.offset, shape=(self.count,))
        return np.array(view[name][begin:end])


def assemble_task(table, window, source):
    return table.assemble(window, source)


# --- stages ----------------------------------------------------------------------------------

def check_k(k):
    if int(k) < 2:
        raise ValueError("`k` must be >= 2, got %r" % (k,))
    return int(k)


class Stage:
    """One per-point stage: its passes over the tiles, how far a point's result reaches, and the
    PLY properties it writes (those of the psx command of the same name).

    A pass computes `compute(phase, points, attributes, context)` on each tile: (values by name,
    reach of each point); `attributes` are the tile's rows of the input properties `inputs`
    (None if none), which the output carries too, after x y z. `bound(phase, reach)` is a radius
    that surely holds every point a result depends on, given the reach the point had in a tile
    (a subset of the input)."""

    name = None
    inputs = ()
    # Threads of the C++ calls: one per task (a worker runs one task per core); a single
    # process on the whole set may take every core (0).
    threads = 1

    def __init__(self, **options):
        self.options = options

    def copied(self):
        """The output's fields copied from the input: x y z and the properties the stage reads
        (a stage that rewrites one, as density does the normals, leaves it out)."""
        return ["x", "y", "z"] + list(self.inputs)

    phases = ()

    @staticmethod
    def add_arguments(parser):
        """The stage's options on the command line, as the psx command's."""
        raise NotImplementedError

    def first_halo(self, phase, reach_of):
        """The first halo width of `phase`, from `reach_of(k)`: the k-nearest reach estimated
        for the set. The tiles are cut once, with the widest; a phase that reaches less reads
        only its own halo of them."""
        raise NotImplementedError

    def properties(self):
        raise NotImplementedError

    def run(self, tiler):
        """The stage's passes; returns its global quantities. A stage of one pass with nothing
        global writes the output in that pass."""
        (phase,) = self.phases
        tiler.tile_pass(phase, {}, tiler.output)
        return {}

    def compute(self, phase, points, attributes, context):
        raise NotImplementedError

    def bound(self, phase, reach):
        raise NotImplementedError


class NormalsStage(Stage):
    """`psx normals`: PCA or robust normals of the k nearest, unoriented (--orient none).

    A PCA normal depends on the point's k nearest. A robust normal depends on its 2k nearest and
    on their k nearest (the planes it chooses among), and on σ̂, which is global: a first pass
    computes every point's share of σ̂ (its plane's residual, its nearest distance), σ̂ is reduced
    over all tiles exactly as one process computes it, and the second pass gives it to each tile.
    """

    name = "normals"

    def __init__(self, method="pca", k=_core._defaults["pca_k"], orient="none"):
        if method not in ("pca", "robust"):
            raise ValueError("`method` must be pca or robust, got %r" % (method,))
        if orient != "none":
            raise ValueError("`orient` must be none in tiles: a consistent orientation is global "
                             "(orient the assembled result with psx normals --orient components)")
        super().__init__(method=method, k=check_k(k), orient=orient)

    @staticmethod
    def add_arguments(parser):
        parser.add_argument("--method", default="pca", help="pca or robust")
        parser.add_argument("--k", type=int, default=_core._defaults["pca_k"])
        parser.add_argument("--orient", default="none", help="none (orientation is global)")

    @property
    def phases(self):
        return ("normals",) if self.options["method"] == "pca" else ("noise_terms", "normals")

    def reaches_k_nearest_only(self, phase):
        """PCA normals and the noise terms depend on the k nearest alone."""
        return phase == "noise_terms" or self.options["method"] == "pca"

    def first_halo(self, phase, reach_of):
        k = self.options["k"]
        return reach_of(k) if self.reaches_k_nearest_only(phase) else reach_of(2 * k) + reach_of(k)

    def properties(self):
        return [("nx", np.float64), ("ny", np.float64), ("nz", np.float64)]

    def run(self, tiler):
        context = {}
        if self.options["method"] == "robust":
            terms = Table.create(os.path.join(tiler.folder, "noise_terms.bin"),
                                 [("residual", "<f8"), ("nearest", "<f8")], tiler.count,
                                 os.path.join(tiler.folder, "noise_terms"))
            tiler.tile_pass("noise_terms", context, terms)
            context["noise_scale"] = float(_core._robust_noise_scale(
                median_of(terms, "residual"), sequential_mean(terms, "nearest")))
        tiler.tile_pass("normals", context, tiler.output)
        return context

    def compute(self, phase, points, attributes, context):
        k = self.options["k"]
        if phase == "noise_terms":
            residual, nearest, reach = _core._robust_noise_terms(points, k=k, threads=self.threads)
            return {"residual": residual, "nearest": nearest}, reach
        if self.options["method"] == "pca":
            normals, reach = _core.estimate_pca_normals(points, k=k, threads=self.threads, reach=True)
        else:
            normals, reach = _core.estimate_robust_normals(points, k=k, threads=self.threads, reach=True,
                                                          noise_scale=context["noise_scale"])
        return {"nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]}, reach

    def bound(self, phase, reach):
        # k nearest: a tile's points are a subset of the input, so a point's k-th distance in a
        # tile is at least its true one. Robust: with r the true 2k-th distance of point i, a
        # true candidate j lies within r, and j's k-th nearest within d_ij + r_k(i) <= 2 r (that
        # ball around j holds i and i's k nearest), so the true reach is at most 3 r; and r is
        # at most the 2k-th distance in the tile, which is at most the reach the tile measured.
        return reach if self.reaches_k_nearest_only(phase) else 3.0 * reach


class NeighborhoodsStage(Stage):
    """`psx neighborhoods --normals input`: the shape-aware neighborhood sizes k_dim, k_lambda and
    their eigen-entropies e_dim, e_lambda, from the input's normals. A point's choice depends on
    its k_max nearest and their normals, which the tiles carry; nothing is global."""

    name = "neighborhoods"
    inputs = ("nx", "ny", "nz")

    def __init__(self, normals="input", k_min=_core._defaults["k_min"], k_max=_core._defaults["k_max"],
                 sigmoid_a=_core._defaults["sigmoid_a"], sigmoid_b=_core._defaults["sigmoid_b"]):
        if normals != "input":
            raise ValueError("`normals` must be input in tiles: the mesh's vertex normals need the mesh, "
                             "and PCA normals can be tiled first (stage normals) and given as the input's")
        super().__init__(normals=normals, k_min=int(k_min), k_max=int(k_max), sigmoid_a=float(sigmoid_a),
                         sigmoid_b=float(sigmoid_b))
        # The C++ layer checks the parameters (ValueError naming one) on three points, before
        # any task starts.
        corner = np.eye(3)
        self.sizes(corner, corner)

    @staticmethod
    def add_arguments(parser):
        parser.add_argument("--normals", default="input", help="input (the input's nx ny nz)")
        parser.add_argument("--k-min", type=int, default=_core._defaults["k_min"])
        parser.add_argument("--k-max", type=int, default=_core._defaults["k_max"])
        parser.add_argument("--sigmoid-a", type=float, default=_core._defaults["sigmoid_a"])
        parser.add_argument("--sigmoid-b", type=float, default=_core._defaults["sigmoid_b"])

    phases = ("sizes",)

    def sizes(self, points, normals):
        o = self.options
        return _core.select_shape_aware_neighborhood_sizes(points, normals, k_min=o["k_min"], k_max=o["k_max"],
                                                           sigmoid_a=o["sigmoid_a"], sigmoid_b=o["sigmoid_b"],
                                                           threads=self.threads, reach=True)

    def first_halo(self, phase, reach_of):
        return reach_of(self.options["k_max"])

    def properties(self):
        return [("k_dim", np.int32), ("k_lambda", np.int32), ("e_dim", np.float64), ("e_lambda", np.float64)]

    def compute(self, phase, points, attributes, context):
        result = self.sizes(points, attributes)
        return {name: result[name] for name in ("k_dim", "k_lambda", "e_dim", "e_lambda")}, result["reach"]

    def bound(self, phase, reach):
        return reach  # the k_max nearest: as NormalsStage.bound


def density_weight_of(name):
    """psx's weight names: the DensityWeight of that name, and tau (Taubin's) for uniform."""
    members = _core.DensityWeight.__members__
    if name == "tau":
        return members["uniform"]
    if name not in members:
        raise ValueError("`weights` must be one of uniform, tau, cov, arc, rbf, got %r" % (name,))
    return members[name]


class WeightedStage(Stage):
    """The stages on the directional density weights of the relaxed k nearest (thesis ch. 6): a
    point's weights, tangent frame and curvature depend on its own relaxed neighborhood and its
    neighbors' input normals, which the tiles carry; nothing is global."""

    inputs = ("nx", "ny", "nz")
    phases = ("weighted",)

    def neighborhood(self):
        return _core.Neighborhood.relaxed_k_nearest(self.options["k"])

    def weights(self, points):
        search = _core.KdTreeSearch(points, threads=self.threads)
        weights = _core.compute_directional_density_weights(
            search, neighborhood=self.neighborhood(), density_weight=density_weight_of(self.options["weights"]),
            threads=self.threads)
        return search, weights, _core._neighborhood_reach(weights, self.neighborhood())

    def first_halo(self, phase, reach_of):
        return reach_of(self.options["k"])

    def bound(self, phase, reach):
        # A tile's relaxed neighborhood starts at its k-th distance, at least the true one.
        return reach


class DensityStage(WeightedStage):
    """`psx density`: the directional density weights, Taubin's principal curvatures k1 k2 on
    them (max_curvature = k1), each point's mean |σ_ij - 1| and the weighted PCA normals, turned
    to the side of the input's (kept where the weighted points span less than a plane)."""

    name = "density"

    def __init__(self, weights=_core._defaults["density_weight"].name, k=_core._defaults["density_k"]):
        density_weight_of(weights)
        super().__init__(weights=weights, k=check_k(k))

    @staticmethod
    def add_arguments(parser):
        parser.add_argument("--weights", default=_core._defaults["density_weight"].name,
                            help="uniform, tau (the same), cov, arc or rbf")
        parser.add_argument("--k", type=int, default=_core._defaults["density_k"])

    def copied(self):
        return ["x", "y", "z"]  # the normals written are the weighted ones

    def properties(self):
        return [(name, np.float64) for name in ("nx", "ny", "nz", "k1", "k2", "max_curvature", "mean_weight_deviation")]

    def compute(self, phase, points, attributes, context):
        search, weights, reach = self.weights(points)
        curvatures = _core.estimate_principal_curvatures(search, weights, normals=attributes, threads=self.threads)
        weighted = _core.estimate_weighted_pca_normals(search, weights, threads=self.threads)
        offsets, _, sigma = weights.csr
        # Σ_j |σ_ij - 1| / |N_i|, summed in the neighbors' order as psx's loop does.
        sizes = np.diff(offsets)
        total = np.zeros(len(points))
        for j in range(int(sizes.max()) if len(sizes) else 0):
            rows = np.flatnonzero(sizes > j)
            total[rows] += np.abs(sigma[offsets[rows] + j] - 1.0)
        deviation = np.where(sizes > 0, total / np.maximum(sizes, 1), 0.0)
        side = weighted[:, 0] * attributes[:, 0] + weighted[:, 1] * attributes[:, 1] + weighted[:, 2] * attributes[:, 2]
        normals = np.where((side < 0.0)[:, None], -weighted, weighted)
        normals = np.where(weighted.any(axis=1)[:, None], normals, attributes)
        values = {"nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2], "k1": curvatures["k1"],
                  "k2": curvatures["k2"], "max_curvature": curvatures["k1"], "mean_weight_deviation": deviation}
        return values, reach


class CurvatureStage(WeightedStage):
    """`psx curvature`: principal curvatures max_curvature >= min_curvature by the fit of the
    second fundamental form (fit), Taubin's shape operator (taubin) or CGAL's Monge jet fit
    (monge), on the relaxed k nearest weighted by σ."""

    name = "curvature"
    METHODS = ("fit", "taubin", "monge")
    FITS = {"noise-tolerant": "noise_tolerant", "through-point": "through_point"}

    def __init__(self, method="fit", fit=None, weights=_core._defaults["curvature_weight"].name,
                 k=_core._defaults["density_k"]):
        if method not in self.METHODS:
            raise ValueError("`method` must be fit, taubin or monge, got %r" % (method,))
        if fit is not None and method != "fit":
            raise ValueError("`fit` applies to method fit only")
        if method == "fit":
            fit = fit or _core._defaults["curvature_fit"].name.replace("_", "-")
            if fit not in self.FITS:
                raise ValueError("`fit` must be noise-tolerant or through-point, got %r" % (fit,))
        if weights == "tau" or weights not in _core.DensityWeight.__members__:
            raise ValueError("`weights` must be one of uniform, cov, arc, rbf, got %r" % (weights,))
        super().__init__(method=method, fit=fit, weights=weights, k=check_k(k))

    @staticmethod
    def add_arguments(parser):
        parser.add_argument("--method", default="fit", help="fit, taubin or monge")
        parser.add_argument("--fit", default=None, help="with --method fit: noise-tolerant or through-point")
        parser.add_argument("--weights", default=_core._defaults["curvature_weight"].name,
                            help="uniform, cov, arc or rbf")
        parser.add_argument("--k", type=int, default=_core._defaults["density_k"])

    def properties(self):
        return [("max_curvature", np.float64), ("min_curvature", np.float64)]

    def compute(self, phase, points, attributes, context):
        search, weights, reach = self.weights(points)
        method, given = self.options["method"], {"normals": attributes, "threads": self.threads}
        if method == "fit":
            fit = _core.CurvatureFit.__members__[self.FITS[self.options["fit"]]]
            curvatures = _core.fit_principal_curvatures(search, weights, fit=fit, **given)
        elif method == "taubin":
            curvatures = _core.estimate_principal_curvatures(search, weights, **given)
        else:
            curvatures = _core.estimate_monge_principal_curvatures(search, weights, **given)
        return {"max_curvature": curvatures["k1"], "min_curvature": curvatures["k2"]}, reach


STAGES = {stage.name: stage for stage in (NormalsStage, NeighborhoodsStage, DensityStage, CurvatureStage)}


# --- global quantities, exactly as one process computes them -----------------------------------

def median_of(table, name):
    """The element of rank count // 2 of the column `name` (non-negative doubles) of `table`,
    as std::nth_element finds it: an exact radix selection on the bits, 16 at a time, reading the
    column a chunk at a time."""
    rank = table.count // 2
    prefix = 0
    for shift in (48, 32, 16, 0):
        counts = np.zeros(1 << 16, dtype=np.int64)
        for begin, end in chunks(table.count):
            bits = table.column(name, begin, end).view(np.uint64)
            if shift < 48:
                bits = bits[(bits >> np.uint64(shift + 16)) == np.uint64(prefix)]
            counts += np.bincount(((bits >> np.uint64(shift)) & np.uint64(0xFFFF)).astype(np.int64),
                                  minlength=1 << 16)
        below = np.cumsum(counts)
        digit = int(np.searchsorted(below, rank, side="right"))
        rank -= int(below[digit - 1]) if digit > 0 else 0
        prefix = (prefix << 16) | digit
    return float(np.array([prefix], dtype=np.uint64).view(np.float64)[0])


def sequential_mean(table, name):
    """The mean of the column `name`, summed one value after the other in the table's order
    (the C++ loop's rounding; numpy's sum would pair the values differently)."""
    total = 0.0
    for begin, end in chunks(table.count):
        total = float(np.add.accumulate(np.concatenate([[total], table.column(name, begin, end)]))[-1])
    return total / table.count


# --- planning --------------------------------------------------------------------------------

def chunks(count):
    for begin in range(0, count, CHUNK):
        yield begin, min(count, begin + CHUNK)


def vertex_columns(path, names, begin, end):
    """Rows begin:end of the input's vertex properties `names`, (m, len(names)) float64."""
    properties = ply.read_ply(path, mmap=True)
    return np.column_stack([np.asarray(properties[c][begin:end], dtype=np.float64) for c in names])


def positions(path, begin, end):
    """Rows begin:end of the input's x y z, (m, 3) float64."""
    return vertex_columns(path, ("x", "y", "z"), begin, end)


def plan_task(path, begin, end, picks):
    """One chunk's bounding box and its rows of the sample."""
    block = positions(path, begin, end)
    return block.min(axis=0), block.max(axis=0), block[picks - begin]


def prime_factors(n):
    factors, p = [], 2
    while n > 1:
        while n % p == 0:
            factors.append(p)
            n //= p
        p += 1
    return factors


def plan_cuts(low, high, sample, tiles):
    """Cut planes of a grid of `tiles` tiles: the longest axes are split first, at quantiles of
    the sample, so that the tiles hold about as many points each."""
    extent = high - low
    counts = [1, 1, 1]
    for factor in prime_factors(tiles):
        axis = int(np.argmax(extent / np.array(counts)))
        counts[axis] *= factor
    cuts = []
    for axis in range(3):
        inner = np.quantile(sample[:, axis], np.arange(1, counts[axis]) / counts[axis]) if counts[axis] > 1 else []
        cuts.append(np.concatenate([[-np.inf], inner, [np.inf]]))
    return cuts


def estimated_reach(sample, count):
    """reach_of(k): the median k-nearest distance the full set of `count` points will have, from
    a sample of it. The sample is sparser: its distances scale as (sample / count)^(1/d), d the
    set's dimension (2 for a scan's surfaces, 3 for a volume), measured by thinning the sample
    eightfold. A median, not a maximum: outliers and sparse borders would set the halo of every
    tile, where they only send their own few points to be computed again."""
    m = len(sample)

    def median_reach(points, k):
        _, _, distances = _core.k_nearest_neighbors(points, k, threads=1)
        return float(np.median(distances[k - 1::k]))

    def reach_of(k):
        k = min(k, m - 1)
        if k < 1:
            return 0.0
        full = median_reach(sample, k)
        thin = sample[::8]
        if m >= count or len(thin) <= k:
            return full
        ratio = median_reach(thin, k) / full if full > 0 else 1.0
        inverse_dimension = np.clip(np.log(max(ratio, 1.0)) / np.log(m / len(thin)), 1.0 / 3.0, 1.0)
        return full * (m / count) ** inverse_dimension

    return reach_of


def tile_boxes(cuts):
    """(low, high) of every tile, in the flat order of cells_of."""
    boxes = []
    for i in range(len(cuts[0]) - 1):
        for j in range(len(cuts[1]) - 1):
            for k in range(len(cuts[2]) - 1):
                boxes.append((np.array([cuts[0][i], cuts[1][j], cuts[2][k]]),
                              np.array([cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]])))
    return boxes


def cells_of(values, cuts):
    """The cell of each value along one axis (cells [cut_i, cut_i+1); the outer cuts are
    infinite): a comparison per inner cut, faster than a binary search for a few cuts."""
    cell = np.zeros(len(values), dtype=np.int64)
    for cut in cuts[1:-1]:
        cell += values >= cut
    return cell


# --- the passes over the input ------------------------------------------------------------------

def save_part(directory, chunk, points, attributes, index, owned):
    """Writes a part of a tile atomically (a retried task rewrites it whole); `attributes`, the
    rows of the input properties the stage reads, or None."""
    os.makedirs(directory, exist_ok=True)
    name = os.path.join(directory, "part_%d.npz" % chunk)
    extra = {} if attributes is None else {"attributes": attributes}
    with open(name + ".partial", "wb") as stream:
        np.savez(stream, points=points, index=index, owned=owned, **extra)
    os.replace(name + ".partial", name)


def partition_task(path, inputs, begin, end, chunk, cuts, halo, folder):
    """Writes the points of rows begin:end into the tiles whose box grown by `halo` holds them:
    folder/tile_T/part_<chunk>.npz, with their input properties `inputs`, their input indices
    and whether tile T owns them (the points of each part in input order). O(m) per chunk: a
    point lies in its own tile and, when within `halo` of a cut, in its neighbors' too."""
    block = positions(path, begin, end)
    attributes = vertex_columns(path, inputs, begin, end) if inputs else None
    sizes = [len(c) - 1 for c in cuts]

    def flat(cells):
        return (cells[0] * sizes[1] + cells[1]) * sizes[2] + cells[2]

    own = [cells_of(block[:, a], cuts[a]) for a in range(3)]
    # Near a cut: within halo of its own cell's sides (the outer sides are infinitely far).
    near = np.zeros(len(block), dtype=bool)
    for a in range(3):
        near |= (block[:, a] - halo < cuts[a][own[a]]) | (block[:, a] + halo >= cuts[a][own[a] + 1])
    near = np.flatnonzero(near)
    rows, tiles = [np.arange(len(block))], [flat(own)]
    if len(near):
        # The halo copies: the other cells of each near point's range of cells.
        own_n = [c[near] for c in own]
        low_n = [cells_of(block[near, a] - halo, cuts[a]) for a in range(3)]
        high_n = [cells_of(block[near, a] + halo, cuts[a]) for a in range(3)]
        spans = [range(int((low_n[a] - own_n[a]).min()), int((high_n[a] - own_n[a]).max()) + 1) for a in range(3)]
        for offset in np.ndindex(*[len(span) for span in spans]):
            shift = [spans[a][offset[a]] for a in range(3)]
            if shift == [0, 0, 0]:
                continue
            cell = [own_n[a] + shift[a] for a in range(3)]
            inside = np.ones(len(near), dtype=bool)
            for a in range(3):
                inside &= (cell[a] >= low_n[a]) & (cell[a] <= high_n[a])
            rows.append(near[inside])
            tiles.append(flat([c[inside] for c in cell]))
    owner = tiles[0]
    rows, tiles = np.concatenate(rows), np.concatenate(tiles)
    order = np.argsort(tiles, kind="stable")  # a radix sort of small integers
    rows, tiles = rows[order], tiles[order]
    starts = np.flatnonzero(np.r_[True, tiles[1:] != tiles[:-1]])
    for first, last in zip(starts, np.r_[starts[1:], len(tiles)]):
        picked = np.sort(rows[first:last])  # in input order
        save_part(os.path.join(folder, "tile_%d" % tiles[first]), chunk, block[picked],
                  None if attributes is None else attributes[picked], begin + picked, owner[picked] == tiles[first])
    return len(rows)


def gather_task(path, inputs, begin, end, chunk, folder, requests):
    """The second chance of the points whose reach crossed their tile's halo: writes every point
    of rows begin:end that lies within the radius of one of them, for each request
    {tile: (short indices, short points, radii)}, to folder/tile_T/part_<chunk>.npz, with
    owned = it is one of the short points. A grid of cells as wide as the largest radius finds
    them (a superset of the balls: the cells their boxes touch). An infinite radius (a result
    computed on fewer points than its neighborhood asks for) gathers every point."""
    block = positions(path, begin, end)
    attributes = vertex_columns(path, inputs, begin, end) if inputs else None
    written = 0

    def save(t, picked, index):
        ids = begin + picked
        save_part(os.path.join(folder, "tile_%d" % t), chunk, block[picked],
                  None if attributes is None else attributes[picked], ids, np.isin(ids, index))
        return len(picked)

    for t, (index, points, radii) in requests.items():
        if not np.isfinite(radii).all():
            written += save(t, np.arange(len(block)), index)
            continue
        width = 2.0 * float(radii.max())  # a box of side 2 r <= width spans at most 2 cells per axis
        origin = (points - radii[:, None]).min(axis=0)
        top = (points + radii[:, None]).max(axis=0)
        near = np.flatnonzero(np.all((block >= origin) & (block <= top), axis=1))
        if len(near) == 0:
            continue
        shape = np.floor((top - origin) / width).astype(np.int64) + 1
        if float(np.prod(shape.astype(float))) >= 2.0 ** 62:
            raise RuntimeError("tiled: the gathering grid is too fine")

        def key(cells):
            return (cells[:, 0] * shape[1] + cells[:, 1]) * shape[2] + cells[:, 2]

        first = np.floor((points - radii[:, None] - origin) / width).astype(np.int64)
        marked = [key(first + np.array(corner)) for corner in np.ndindex(2, 2, 2)]
        marked = np.unique(np.concatenate(marked))
        cells = np.minimum(np.floor((block[near] - origin) / width).astype(np.int64), shape - 1)
        written += save(t, near[np.isin(key(cells), marked)], index)
    return written


def read_tile(directory):
    """A tile's points, input attributes (None if the stage reads none), input indices and
    ownership flags, from its parts, in input order."""
    names = [name for name in os.listdir(directory) if name.startswith("part_") and name.endswith(".npz")]
    names.sort(key=lambda name: int(name[len("part_"):-len(".npz")]))  # numerically: in input order
    parts = [np.load(os.path.join(directory, name)) for name in names]
    attributes = np.concatenate([p["attributes"] for p in parts]) if "attributes" in parts[0] else None
    return (np.concatenate([p["points"] for p in parts]), attributes, np.concatenate([p["index"] for p in parts]),
            np.concatenate([p["owned"] for p in parts]))


def release_freed_memory():
    """Returns the memory freed by a task to the system (glibc's malloc_trim), so that a worker's
    peak is one task's, not the sum of what the heaps of its tasks kept; a no-op elsewhere."""
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass


def tile_task(stage_name, options, phase, context, directory, check, table, piece):
    """One tile of one pass: the stage on the tile's points; the owned points whose reach stays
    inside what the tile holds are staged for their rows of `table` (pieces named `piece`); the
    others are returned (input indices, points, the radius to gather around each) to be
    computed again.

    check: ("box", low, high, halo): the tile holds every input point of its box grown by halo;
    ("radius", indices, radii): it holds every input point within radii[j] of point indices[j]."""
    stage = STAGES[stage_name](**options)
    empty = (0, np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros(0))
    if not os.path.isdir(directory):
        return empty
    points, attributes, index, owned = read_tile(directory)
    if check[0] == "box":
        _, low, high, halo = check
        # The tile was cut with the widest halo of the stage's phases; this phase reads only its
        # own (no copy when they are the same). The margins are computed after the stage: held
        # through it, they and their temporaries raised a worker's peak by 40-50 MB at 10^7.
        inside = np.all((points >= low - halo) & (points <= high + halo), axis=1)
        if not inside.all():
            points, index, owned = points[inside], index[inside], owned[inside]
            attributes = None if attributes is None else attributes[inside]
    if not owned.any():
        return empty
    values, reach = stage.compute(phase, points, attributes, context)
    if check[0] == "box":
        # How far each point is from leaving the grown box; strictly inside, since a point on
        # its edge may be outside the tile.
        margin = np.minimum(points - (low - halo), (high + halo) - points).min(axis=1)
    else:
        _, requested, radii = check
        margin = np.full(len(points), -np.inf)
        margin[owned] = radii[np.searchsorted(requested, index[owned])]
    # Exact: the reach stays strictly inside what the tile holds, or the tile holds every point
    # (an infinite margin: a single tile, or an infinite radius gathered).
    short = owned & ~((reach < margin) | (margin == np.inf))
    keep = owned & ~short
    table.stage(piece, index[keep], {name: values[name][keep] for name in table.values})
    result = (int(keep.sum()), index[short], points[short], stage.bound(phase, reach[short]) * RADIUS_SLACK)
    del points, attributes, index, owned, values, reach, margin
    release_freed_memory()
    return result


# --- running ---------------------------------------------------------------------------------

class Tiler:
    """The state of one run: the input, the plan, the work folder and the Dask client."""

    def __init__(self, client, path, count, stage, tiles, folder, output, progress):
        self.client, self.path, self.count, self.stage, self.folder = client, path, count, stage, folder
        self.output, self.progress = output, progress
        self.rounds = 0
        self.recomputed = 0
        self.spans = list(chunks(count))
        picks = np.sort(np.random.default_rng(1).choice(count, size=min(count, SAMPLE), replace=False))
        planned = self.wait([client.submit(plan_task, path, b, e, picks[(picks >= b) & (picks < e)], pure=False)
                             for b, e in self.spans])
        low = np.min([p[0] for p in planned], axis=0)
        high = np.max([p[1] for p in planned], axis=0)
        sample = np.vstack([p[2] for p in planned])
        self.cuts = plan_cuts(low, high, sample, tiles)
        self.boxes = tile_boxes(self.cuts)
        reach_of = estimated_reach(sample, count)
        self.halos = {phase: HALO_SAFETY * stage.first_halo(phase, reach_of) for phase in stage.phases}
        self.halo = max(self.halos.values())
        self.wait([client.submit(partition_task, path, stage.inputs, b, e, c, self.cuts, self.halo, folder,
                                 pure=False, retries=3)
                   for c, (b, e) in enumerate(self.spans)])

    def wait(self, futures):
        if self.progress:
            import distributed
            distributed.progress(futures)
        return self.client.gather(futures)

    def tile_pass(self, phase, context, table):
        """The stage's `phase` on every tile, then on the points whose reach crossed their
        tile's halo, until every row of `table` is written."""
        stage = self.stage
        results = self.wait([
            self.client.submit(tile_task, stage.name, stage.options, phase, context,
                               os.path.join(self.folder, "tile_%d" % t), ("box", low, high, self.halos[phase]), table,
                               "tile_%d" % t, pure=False, retries=3)
            for t, (low, high) in enumerate(self.boxes)])
        written = sum(r[0] for r in results)
        requests = {t: r[1:] for t, r in enumerate(results) if len(r[1])}
        round_number = 0
        while requests:
            round_number += 1
            self.recomputed += sum(len(r[0]) for r in requests.values())
            folder = os.path.join(self.folder, "%s_again_%d" % (phase, round_number))
            shared = self.client.scatter([requests])[0]  # sent once, not once per task
            self.wait([self.client.submit(gather_task, self.path, stage.inputs, b, e, c, folder, shared, pure=False,
                                          retries=3)
                       for c, (b, e) in enumerate(self.spans)])
            tasks = {}
            for t, (index, _, radii) in requests.items():
                order = np.argsort(index)
                tasks[t] = self.client.submit(tile_task, stage.name, stage.options, phase, context,
                                              os.path.join(folder, "tile_%d" % t), ("radius", index[order], radii[order]),
                                              table, "tile_%d_again_%d" % (t, round_number), pure=False, retries=3)
            again = dict(zip(tasks, self.wait(list(tasks.values()))))
            written += sum(r[0] for r in again.values())
            # Not expected (the radius bounds the true reach), but never a silent difference.
            requests = {t: (r[1], r[2], 2.0 * r[3]) for t, r in again.items() if len(r[1])}
        self.rounds = max(self.rounds, round_number + 1)
        held = sum(self.wait([self.client.submit(assemble_task, table, w, self.path, pure=False, retries=3)
                              for w in table.windows()]))
        if written != self.count or held != self.count:
            raise RuntimeError("tiled: %d of %d points have a result (%d assembled)" % (written, self.count, held))


def local_cluster(n_workers):
    """A distributed.LocalCluster of `n_workers` processes of one thread each, as run() starts.

    Without Dask's MALLOC_TRIM_THRESHOLD_ for its workers: setting it turns glibc's adaptive mmap
    threshold off, every large numpy temporary is then mapped and faulted in afresh, and the
    partition pass took 2.3 times as long."""
    import dask
    import distributed

    environment = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
    environment.pop("MALLOC_TRIM_THRESHOLD_", None)
    with dask.config.set({"distributed.nanny.pre-spawn-environ": environment}):
        return distributed.LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                        dashboard_address=None)


def run(input, output, stage, tiles=8, client=None, n_workers=2, work_dir=None, progress=False, **parameters):
    """Runs `stage` on the binary PLY file `input` in `tiles` tiles on Dask and writes the PLY
    file `output`: x y z, the input properties the stage reads and the stage's properties, as
    the psx command of the same name writes them, in the input's order and equal to the
    single-process result for every point. Stages:

    - "normals": nx ny nz (float64), PCA or robust, unoriented;
    - "neighborhoods": nx ny nz (the input's), k_dim k_lambda (int32), e_dim e_lambda (float64),
      the shape-aware sizes from the input's normals;
    - "density": nx ny nz (the weighted PCA normals, on the input normals' side), k1 k2
      max_curvature mean_weight_deviation (float64);
    - "curvature": nx ny nz (the input's), max_curvature min_curvature (float64).

    client: a distributed.Client, a scheduler address, or None for a LocalCluster of `n_workers`
    processes (one thread each). The work folder (default: the system's temporary folder) and
    the input must be readable by every worker. parameters: the stage's options, named as the psx
    command's (normals: method="pca" or "robust", k=16, orient="none"; neighborhoods:
    normals="input", k_min=6, k_max=20, sigmoid_a=0.75, sigmoid_b=1; density: weights="rbf",
    k=12; curvature: method="fit", fit="noise-tolerant", weights="uniform", k=12). progress: Dask's progress
    bar for each pass. Returns a dict: points, tiles, halo (the first width, the widest of the
    stage's phases), rounds (1 when no point was computed again), recomputed (points computed
    again), and the stage's global quantities (robust normals: noise_scale).
    """
    import distributed

    if stage not in STAGES:
        raise ValueError("`stage` must be one of %s, got %r" % (", ".join(sorted(STAGES)), stage))
    if tiles < 1:
        raise ValueError("`tiles` must be >= 1, got %d" % tiles)
    job = STAGES[stage](**parameters)
    header = ply.PlyHeader(input)
    if header.format == "ascii":
        raise ValueError("`input` must be a binary PLY file (an ASCII one cannot be read in slices)")
    if not all(name in header.dtype.names for name in ("x", "y", "z")):
        raise ValueError("`input` has no x y z vertex properties")
    if not all(name in header.dtype.names for name in job.inputs):
        raise ValueError("`input` has no %s vertex properties (the %s stage reads them)"
                         % (" ".join(job.inputs), stage))
    count = header.count
    if count == 0:
        raise ValueError("`input` has no points")
    own_cluster = None
    if os.path.exists(output) and os.path.samefile(input, output):
        raise ValueError("`output` must not be the input file")
    if client is None:
        own_cluster = local_cluster(n_workers)
        client = distributed.Client(own_cluster)
    elif isinstance(client, str):
        client = distributed.Client(client)
    folder = tempfile.mkdtemp(prefix="psx_tiled_", dir=work_dir)
    table = None
    try:
        copied = job.copied()
        columns = [(name, np.float64) for name in copied] + job.properties()
        table = Table.create_ply(output, [(n, "<" + np.dtype(t).str[1:]) for n, t in columns], count,
                                 os.path.join(folder, "output"), copied)
        tiler = Tiler(client, os.path.abspath(input), count, job, tiles, folder, table, progress)
        quantities = job.run(tiler)
        summary = {"points": count, "tiles": len(tiler.boxes), "halo": tiler.halo, "rounds": tiler.rounds,
                   "recomputed": tiler.recomputed}
        summary.update(quantities)
        return summary
    except BaseException:
        if table is not None and os.path.exists(output):
            os.remove(output)  # no half-written result
        raise
    finally:
        shutil.rmtree(folder, ignore_errors=True)
        if own_cluster is not None:
            client.close()
            own_cluster.close()


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m point_set_processing_ext.tiled",
                                     description="A per-point stage of psx, tiled with halos on Dask.")
    stages = parser.add_subparsers(dest="stage", required=True, metavar="STAGE")
    for name in sorted(STAGES):
        sub = stages.add_parser(name, help="as psx %s" % name)
        sub.add_argument("input")
        sub.add_argument("output")
        sub.add_argument("--tiles", type=int, default=8)
        sub.add_argument("--workers", type=int, default=2)
        sub.add_argument("--scheduler", help="address of a Dask scheduler (default: a local cluster)")
        sub.add_argument("--work", help="the work folder, readable by every worker (default: a temporary one)")
        sub.add_argument("--progress", action="store_true", help="Dask's progress bar for each pass")
        STAGES[name].add_arguments(sub)
    args = vars(parser.parse_args(argv))
    run_options = {key: args.pop(key) for key in ("input", "output", "stage", "tiles", "workers", "scheduler",
                                                  "work", "progress")}
    try:
        summary = run(run_options["input"], run_options["output"], run_options["stage"], tiles=run_options["tiles"],
                      client=run_options["scheduler"], n_workers=run_options["workers"], work_dir=run_options["work"],
                      progress=run_options["progress"], **args)
    except ValueError as error:
        print("tiled: %s" % error, file=sys.stderr)
        return 2
    print("wrote %s: %d points in %d tiles, %d computed again" % (run_options["output"], summary["points"],
                                                                 summary["tiles"], summary["recomputed"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
