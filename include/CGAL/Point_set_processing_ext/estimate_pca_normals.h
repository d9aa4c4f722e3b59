// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_ESTIMATE_PCA_NORMALS_H
#define CGAL_POINT_SET_PROCESSING_EXT_ESTIMATE_PCA_NORMALS_H

/// \file estimate_pca_normals.h
/// PCA normals (the eigenvector of the smallest eigenvalue of the covariance (1.9)) through the
/// package's neighborhood layer: a drop-in for `CGAL::pca_estimate_normals()`.

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/neighborhood_reach.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Unit eigenvector of the smallest eigenvalue of the covariance (1.9) of `count` points given
// relative to a local origin. Returns the zero vector when the points do not span a plane's worth
// of directions (fewer than 3 points, or all coincident); collinear points get an arbitrary
// normal of the line's orthogonal plane, as an eigen-solver gives.
template <typename PointAt>
std::array<double, 3> pca_normal(std::size_t count, PointAt point_at)
{
  if(count < 3)
    return {0., 0., 0.};
  const Covariance_eigen eigen = weighted_covariance_eigen(count, point_at, [](std::size_t) { return 1.; });
  return eigen.valid ? eigen.eigenvectors[0] : std::array<double, 3>{0., 0., 0.};
}

// The input checks of the normal estimators (PCA, robust): k, a normal map, and, when a search
// is given, that it holds the same number of points.
template <typename PointRange, typename NamedParameters>
void check_normal_estimation_input(const PointRange& points, const NamedParameters& np, unsigned int k)
{
  require(k >= 2, "k", ">= 2", k);
  require_data(has_normals(points, np), "normal_map", "present (Point_set_3::add_normal_map())", "none");
}
template <typename PointRange, typename NamedParameters, typename NeighborSearch>
void check_normal_estimation_input(const PointRange& points, const NamedParameters& np, unsigned int k,
                                   const NeighborSearch& search)
{
  check_normal_estimation_input(points, np, k);
  require(search.size() == std::size_t(std::distance(points.begin(), points.end())), "search",
          "built on the same points", search.size());
}

// Writes `normals` (input order) into the normal map of `np`.
template <typename PointRange, typename NamedParameters>
void put_normals(PointRange& points, const NamedParameters& np, const std::vector<std::array<double, 3>>& normals)
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Vector_3 = typename NP_helper::Geom_traits::Vector_3;
  auto normal_map = NP_helper::get_normal_map(points, np);
  std::size_t i = 0;
  for(auto& item : points) {
    put(normal_map, item, Vector_3(normals[i][0], normals[i][1], normals[i][2]));
    ++i;
  }
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtNormals
/// Estimates unoriented normals by PCA on the k-d tree layer: for each point, the eigenvector
/// of the smallest eigenvalue of the covariance (1.9) of the point and its k nearest neighbors
/// (k + 1 points), exactly the neighborhood `CGAL::pca_estimate_normals()` uses with the same `k`
/// (the results agree to 1e-6 rad; a test checks it).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \param points the input; only the normals are written
/// \param k number of neighbors; the covariance has k + 1 points, the point itself included (>= 2)
/// \param np `point_map`, `normal_map` (required), `geom_traits`, `callback` (progress in
///        [0, 1]; returning false cancels, and then no normal is written),
///        `neighborhood_reach_map` (optional output, a writable property map from the point to
///        `double`: the distance to the k-th nearest neighbor, the farthest point the normal
///        depends on, infinite when the set holds fewer than k other points; a tiled run checks
///        its halo with it).
///
/// Degenerate neighborhoods (all k points at one spot) get the zero vector. Normals come out
/// with arbitrary signs: orient them with `orient_normals()`.
/// \returns false if cancelled (the normals are then unchanged).
/// \throws std::invalid_argument if `k < 2`; `Invalid_input_data` (a `std::invalid_argument`) if
///         the range is empty, a coordinate is not finite or a `Point_set_3` has no normal map.
///
/// Complexity: O(n log n) for the spatial sort and the tree, O(k log n) expected per point.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
bool estimate_pca_normals(PointRange& points, unsigned int k,
                          const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  static_assert(NP_helper::has_normal_map(), "estimate_pca_normals requires a normal_map");
  internal::check_normal_estimation_input(points, np, k);
  return estimate_pca_normals<ConcurrencyTag>(points, make_kd_tree_search<ConcurrencyTag>(points, np), k, np);
}

/// \ingroup PkgPointSetProcessingExtNormals
/// Same as above with the k nearest neighbors from a given back end built on the same points in
/// the same order: `Kd_tree_search` (exact) or `Grid_search` (the neighborhood grid of ch. 3,
/// approximate), e.g. to compare normals from exact and approximate neighborhoods.
/// \throws std::invalid_argument also if `search.size()` differs from the number of points.
template <typename ConcurrencyTag, typename PointRange, typename NeighborSearch,
          typename NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<is_neighbor_search_v<NeighborSearch>, int> = 0>
bool estimate_pca_normals(PointRange& points, const NeighborSearch& search, unsigned int k,
                          const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  static_assert(NP_helper::has_normal_map(), "estimate_pca_normals requires a normal_map");
  internal::check_normal_estimation_input(points, np, k, search);
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());
  std::vector<std::array<double, 3>> normals(search.size());
  std::vector<double> reach(internal::wants_reach<NamedParameters>() ? search.size() : 0);
  const bool complete = internal::for_each_neighborhood_in_spatial_order<ConcurrencyTag>(
    search, Neighborhood::k_nearest(k),
    [&](std::size_t s, std::size_t i, const std::vector<Neighbor>& neighbors) {
      if(internal::wants_reach<NamedParameters>())
        reach[i] = internal::k_nearest_reach(neighbors, k);
      // The point itself (offset 0) and its k nearest neighbors, as CGAL's estimator.
      normals[i] = internal::pca_normal(neighbors.size() + 1, internal::with_origin_first([&](std::size_t j) {
                                          return internal::offset_in_spatial_order(search, s, neighbors[j].position);
                                        }));
    },
    callback);
  if(!complete)
    return false;
  internal::put_normals(points, np, normals);
  internal::put_reach(points, np, reach);
  return true;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_ESTIMATE_PCA_NORMALS_H
