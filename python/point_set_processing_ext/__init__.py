"""Point_set_processing_ext: point-set-surface processing on numpy arrays.

Points are (n, 3) float64 arrays (other dtypes and non-contiguous arrays are converted);
results keep the input's order and the input is never modified. Keyword arguments carry the
names of the C++ named parameters and their defaults; None leaves a parameter to the C++ layer
(an automatic radius, a default that follows another parameter). The work runs without the
GIL; `threads=0` uses every core, 1 the sequential path, n at most n threads. Bad parameters
raise ValueError naming the parameter, as the C++ layer's std::invalid_argument does; Ctrl-C
cancels a long call (KeyboardInterrupt).

    import psx                      # or: import point_set_processing_ext as psx
    normals = psx.estimate_pca_normals(points, k=16)
    offsets, indices, distances = psx.k_nearest_neighbors(points, k=16)
    search = psx.KdTreeSearch(points)          # or psx.GridSearch(points): build once,
    offsets, indices, distances = search.relaxed_k_nearest(12)   # query many times
    weights = psx.compute_directional_density_weights(search)
    curvatures = psx.fit_principal_curvatures(search, weights, normals)
    projected, projected_normals, summary = psx.mls_project_point_set(points)
"""
from . import _core, ply  # noqa: F401  (psx.ply: PLY files as numpy arrays)
from ._core import __version__

__all__ = sorted(name for name in dir(_core) if not name.startswith("_")) + ["__version__"]
globals().update({name: getattr(_core, name) for name in __all__ if name != "__version__"})
