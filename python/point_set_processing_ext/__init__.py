"""Point_set_processing_ext: point-set-surface processing on numpy arrays.

Points are (n, 3) float64 arrays (other dtypes and non-contiguous arrays are converted);
results keep the input's order. The work runs without the GIL. Bad parameters raise
ValueError naming the parameter, as the C++ layer's std::invalid_argument does.

    import psx                      # or: import point_set_processing_ext as psx
    normals = psx.estimate_pca_normals(points, k=16)
    offsets, indices, distances = psx.k_nearest_neighbors(points, k=16)
    search = psx.KdTreeSearch(points)          # or psx.GridSearch(points): build once,
    offsets, indices, distances = search.relaxed_k_nearest(12)   # query many times
"""
from ._core import (GridSearch, KdTreeSearch, __version__, estimate_pca_normals, estimate_robust_normals,
                    k_nearest_neighbors, orient_normals)

__all__ = ["GridSearch", "KdTreeSearch", "__version__", "estimate_pca_normals", "estimate_robust_normals",
           "k_nearest_neighbors", "orient_normals"]
