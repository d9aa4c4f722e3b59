// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_ESTIMATE_ROBUST_NORMALS_H
#define CGAL_POINT_SET_PROCESSING_EXT_ESTIMATE_ROBUST_NORMALS_H

/// \file estimate_robust_normals.h
/// Normals that stay on one face at sharp edges: the plane of a shifted neighborhood, refitted
/// with weights that leave out the points of other faces. For scans, which come without the mesh
/// whose vertex normals the thesis's denoising starts from (ch. 8).

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The factors of the estimator, in units of k and of the noise σ̂ (defaults.h says how each
// was chosen). A struct so that a study can sweep them; the public function uses the defaults.
struct Robust_normal_options
{
  double reach = defaults::robust_normal_reach;
  double flat_residual = defaults::robust_normal_flat_residual;
  double band = defaults::robust_normal_band;
  double kernel = defaults::robust_normal_kernel;
  double noise_floor = defaults::robust_normal_noise_floor;
};

// The least-squares plane of one point's neighborhood (the point and its k nearest): its
// centroid as an offset from the point, its unit normal and its mean squared residual.
struct Local_plane
{
  std::array<double, 3> centroid_offset{};
  std::array<double, 3> normal{};
  double residual = 0.;
  bool valid = false;
};

template <typename OffsetAt>
Local_plane local_plane(std::size_t count, OffsetAt offset_at)
{
  Local_plane plane;
  if(count < 2) // with the point itself, fewer than 3 points
    return plane;
  const Covariance_eigen eigen = weighted_covariance_eigen(count + 1, with_origin_first(offset_at),
                                                           [](std::size_t) { return 1.; });
  if(!eigen.valid)
    return plane;
  plane.centroid_offset = eigen.mean;
  plane.normal = eigen.eigenvectors[0];
  plane.residual = (std::max)(eigen.eigenvalues[0], 0.) / eigen.total_weight; // λ_min / (k + 1)
  plane.valid = true;
  return plane;
}

// Signed distance to `plane` (of point j) of a point at `offset` = p - p_j.
inline double distance_to_plane(const Local_plane& plane, const std::array<double, 3>& offset)
{
  return (offset[0] - plane.centroid_offset[0]) * plane.normal[0] +
         (offset[1] - plane.centroid_offset[1]) * plane.normal[1] +
         (offset[2] - plane.centroid_offset[2]) * plane.normal[2];
}

// The normal at point i from its `count` nearest neighbors (indices `neighbor(j)`, offsets from
// p_i `offset_at(j)`, the first k of them the plane's), the planes of all points and the noise
// scale `sigma`:
// 1. a neighborhood whose residual is at most flat_residual σ² is taken as flat: its own plane;
// 2. else the shifted neighborhoods: among its own plane and the planes of the `count` nearest
//    that pass within band σ of p_i, the one of least residual (a neighborhood on one face, which
//    near an edge is not centered on p_i: Fleishman et al.'s idea, without their search over
//    all neighborhoods containing p_i);
// 3. one reweighted fit: the covariance of p_i and the `count` nearest weighted by
//    exp(-d²/2(kernel σ)²), d the distance to the chosen plane, whose least eigenvector is the
//    normal (the chosen plane's if the weights leave fewer than 3 points of spread).
// Returns the zero vector when the point's own plane is invalid and no neighbor's is a candidate.
template <typename NeighborAt, typename OffsetAt, typename PlaneOf>
std::array<double, 3> robust_normal(std::size_t i, std::size_t count, NeighborAt neighbor, OffsetAt offset_at,
                                    PlaneOf plane_of, double sigma, const Robust_normal_options& options)
{
  const Local_plane& own = plane_of(i);
  const Local_plane* chosen = own.valid ? &own : nullptr;
  std::array<double, 3> chosen_at{0., 0., 0.}; // p_j - p_i of the chosen plane's point j
  if(!own.valid || own.residual > options.flat_residual * sigma * sigma) {
    const double band = options.band * sigma;
    for(std::size_t j = 0; j < count; ++j) {
      const Local_plane& candidate = plane_of(neighbor(j));
      if(!candidate.valid || (chosen != nullptr && candidate.residual >= chosen->residual))
        continue;
      const std::array<double, 3> d = offset_at(j); // p_j - p_i
      if(std::abs(distance_to_plane(candidate, {-d[0], -d[1], -d[2]})) <= band) {
        chosen = &candidate;
        chosen_at = d;
      }
    }
  }
  if(chosen == nullptr)
    return {0., 0., 0.};
  // The chosen plane relative to p_i: centroid p_j + c_j - p_i.
  Local_plane plane = *chosen;
  for(int c = 0; c < 3; ++c)
    plane.centroid_offset[c] += chosen_at[c];
  const double width = options.kernel * sigma;
  const auto point_at = with_origin_first(offset_at);
  const Covariance_eigen refit = weighted_covariance_eigen(count + 1, point_at, [&](std::size_t j) {
    const double d = distance_to_plane(plane, point_at(j));
    return std::exp(-0.5 * (d * d) / (width * width));
  });
  // A refit spread over fewer than 3 points (a line or a point) has no meaningful normal.
  if(!refit.valid || !(refit.eigenvalues[1] > defaults::collinear_ratio * refit.eigenvalues[2]))
    return plane.normal;
  return refit.eigenvectors[0];
}

// σ̂ from its statistics: the root of the median plane residual, at least `floor` times the mean
// distance between nearest neighbors, so that noise-free data keep a positive scale.
inline double noise_scale_of(double median_residual, double mean_nearest, double floor)
{
  return (std::max)(std::sqrt(median_residual), floor * mean_nearest);
}

// σ̂ of the estimator: `residuals` are the planes' mean squared residuals (reordered here), the
// median the element of rank n / 2; `nearest` the distances to the nearest neighbors, summed in
// their order (a tiled run reproduces both exactly).
inline double noise_scale(std::vector<double>& residuals, const std::vector<double>& nearest, double floor)
{
  if(residuals.empty())
    return 0.;
  double spacing = 0.;
  for(double d : nearest)
    spacing += d;
  spacing /= double(nearest.size());
  const auto middle = residuals.begin() + std::ptrdiff_t(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  return noise_scale_of(*middle, spacing, floor);
}

// The two terms a point adds to σ̂ (noise_scale()): the mean squared residual of its `plane`
// and the distance to its nearest neighbor, the first of its `count` neighbors' offsets.
struct Noise_terms
{
  double residual = 0.;
  double nearest = 0.;
};
template <typename OffsetAt>
Noise_terms noise_terms(const Local_plane& plane, std::size_t count, OffsetAt offset_at)
{
  return {plane.residual, count > 0 ? length3(offset_at(0)) : 0.};
}

// σ̂ of the points of `search` with planes of k neighbors, as `estimate_robust_normals()` finds it:
// the noise scale the denoising's tangent planes are compared with. A median needs no more than
// a sample: the planes of at most `sample` points, spread evenly over the spatial order.
template <typename ConcurrencyTag, typename NeighborSearch>
double plane_noise_scale(const NeighborSearch& search, unsigned int k, std::size_t sample)
{
  const std::size_t n = search.size();
  const std::size_t m = (std::min)(n, (std::max)(sample, std::size_t(1)));
  const auto& order = search.spatial_order();
  std::vector<double> residuals(m, 0.), nearest(m, 0.);
  for_each_chunk<ConcurrencyTag>(m, [&](std::size_t begin, std::size_t end) {
    std::vector<Neighbor> neighbors;
    for(std::size_t j = begin; j < end; ++j) {
      const std::size_t s = j * n / m; // j < m <= n: exact below 2^32 points
      search.k_nearest_in_spatial_order(s, k, neighbors);
      const auto offset_at = [&](std::size_t t) { return offset(search, std::size_t(order[s]), neighbors[t].index); };
      const Noise_terms terms = noise_terms(local_plane(neighbors.size(), offset_at), neighbors.size(), offset_at);
      residuals[j] = terms.residual;
      nearest[j] = terms.nearest;
    }
  });
  return noise_scale(residuals, nearest, defaults::robust_normal_noise_floor);
}

// The estimator over all points of `search`, normals in input order. The neighborhoods (the
// reach × k nearest, stored once: the planes read their first k) take the first half of the
// progress, the planes and the normals a quarter each. `given_sigma`, when set, is σ̂ (a tiled
// run computes the median over all tiles); `reach`, when not null, receives each point's reach:
// the farthest point its normal depends on, its own neighbors or theirs (the planes it chooses
// among). Returns false if `callback` cancelled.
template <typename ConcurrencyTag, typename NeighborSearch>
bool robust_normals(const NeighborSearch& search, unsigned int k, const Robust_normal_options& options,
                    std::optional<double> given_sigma, const std::function<bool(double)>& callback,
                    std::vector<std::array<double, 3>>& normals, std::vector<double>* reach = nullptr)
{
  const std::size_t n = search.size();
  normals.assign(n, {0., 0., 0.});
  const auto part = [&callback](double start, double width) -> std::function<bool(double)> {
    if(!callback)
      return {};
    return [&callback, start, width](double fraction) { return callback(start + width * fraction); };
  };
  const std::size_t candidates = std::size_t(std::ceil(options.reach * double(k)));
  const Neighborhoods neighborhoods = compute_neighborhoods<ConcurrencyTag>(
    search, Neighborhood::k_nearest((std::max)(candidates, std::size_t(k))), part(0., 0.5),
    Neighbor_distances::dropped);
  if(neighborhoods.empty() && n > 0)
    return false;
  const auto& rows = neighborhoods.order();
  std::vector<Local_plane> planes(n);
  std::vector<double> residuals(n, 0.), nearest(n, 0.);
  // The reach of each plane: the distance to the k-th of its neighbors.
  std::vector<double> plane_reach(reach ? n : 0, 0.);
  if(!for_each_chunk<ConcurrencyTag>(
       n,
       [&](std::size_t begin, std::size_t end) {
         for(std::size_t row = begin; row < end; ++row) {
           const std::size_t i = rows[row];
           const auto nbrs = neighborhoods.neighbors(i);
           const std::size_t count = (std::min)(nbrs.size(), std::size_t(k));
           const auto offset_at = [&](std::size_t j) { return offset(search, i, nbrs.index(j)); };
           planes[i] = local_plane(count, offset_at);
           const Noise_terms terms = noise_terms(planes[i], count, offset_at);
           residuals[i] = terms.residual;
           nearest[i] = terms.nearest;
           if(reach) // infinite when the set holds fewer than k other points
             plane_reach[i] = nbrs.size() < k ? std::numeric_limits<double>::infinity() : length3(offset_at(count - 1));
         }
       },
       part(0.5, 0.25)))
    return false;
  const double sigma = given_sigma ? *given_sigma : noise_scale(residuals, nearest, options.noise_floor);
  if(reach)
    reach->assign(n, 0.);
  return for_each_chunk<ConcurrencyTag>(
    n,
    [&](std::size_t begin, std::size_t end) {
      for(std::size_t row = begin; row < end; ++row) {
        const std::size_t i = rows[row];
        const auto nbrs = neighborhoods.neighbors(i);
        const std::size_t count = (std::min)(nbrs.size(), candidates);
        normals[i] = robust_normal(
          i, count, [&](std::size_t j) { return nbrs.index(j); },
          [&](std::size_t j) { return offset(search, i, nbrs.index(j)); },
          [&](std::size_t j) -> const Local_plane& { return planes[j]; }, sigma, options);
        if(reach) {
          double farthest = count < candidates ? std::numeric_limits<double>::infinity() : plane_reach[i];
          for(std::size_t j = 0; j < count; ++j)
            farthest = (std::max)(farthest, length3(offset(search, i, nbrs.index(j))) + plane_reach[nbrs.index(j)]);
          (*reach)[i] = farthest;
        }
      }
    },
    part(0.75, 0.25));
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtNormals
/// Estimates unoriented normals that stay on one face near sharp edges and corners, from the
/// points alone: where PCA blends the planes of the faces its neighborhood straddles, this
/// estimator takes the plane of a neighborhood that lies on the point's face.
///
/// 1. The PCA plane of every point's neighborhood (the point and its k nearest, as
///    `estimate_pca_normals()`) and its mean squared residual; the noise scale σ̂ is the square
///    root of the median residual (at least `defaults::robust_normal_noise_floor` times the mean
///    distance between nearest neighbors).
/// 2. A point whose residual is at most `defaults::robust_normal_flat_residual` σ̂² keeps its
///    plane. Any other (its neighborhood crosses an edge, or holds an outlier) takes, among the
///    planes of its ⌈`defaults::robust_normal_reach` k⌉ nearest neighbors that pass within
///    `defaults::robust_normal_band` σ̂ of it, the one of least residual: the shifted
///    neighborhoods of Fleishman, Cohen-Or and Silva (2005), restricted to the neighbors.
/// 3. One reweighted least-squares fit over the point and the same nearest neighbors, each
///    weighted by a Gaussian of its distance to the chosen plane (standard deviation
///    `defaults::robust_normal_kernel` σ̂): the points of another face weigh nothing, and the
///    twice larger neighborhood averages the noise of a flat one further than PCA does.
///
/// On the noisy cube of the tests (two sides at quarter density, noise 0.3 spacing along the
/// normal) the share of points within two spacings of an edge whose normal is within 10 degrees
/// of a face normal is 0.89-0.93, where PCA, CGAL's jet fit and CGAL's VCM reach 0.29-0.43;
/// \ref denoising_manual compares them near and far from the edges.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \param points the input; only the normals are written
/// \param k number of neighbors of each plane (>= 2; 16 as `defaults::pca_k`)
/// \param np `point_map`, `normal_map` (required), `geom_traits`, `callback` (progress in
///        [0, 1]; returning false cancels, and then no normal is written),
///        `robust_noise_scale` (σ̂ itself, a length > 0, instead of the median over the points:
///        a tiled run gives every tile the σ̂ of the whole set), `neighborhood_reach_map`
///        (optional output, a writable property map from the point to `double`: the farthest
///        point the normal depends on for a given σ̂, its own ⌈reach k⌉ nearest or the k nearest
///        of those, whose planes it chooses among; infinite when the set holds fewer points
///        than these neighborhoods ask for).
///
/// Points none of whose candidate neighborhoods spans a plane (fewer than 3 distinct points)
/// get the zero vector, as with `estimate_pca_normals()`. Normals come out with arbitrary signs.
/// \returns false if cancelled (the normals are then unchanged).
/// \throws std::invalid_argument if `k < 2` or `robust_noise_scale` is not positive and finite;
///         `Invalid_input_data` (a `std::invalid_argument`) if the range is empty, a coordinate
///         is not finite or a `Point_set_3` has no normal map.
///
/// Complexity: one k-d tree query of 2k neighbors per point, two covariance fits per point.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
bool estimate_robust_normals(PointRange& points, unsigned int k,
                             const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  static_assert(NP_helper::has_normal_map(), "estimate_robust_normals requires a normal_map");
  internal::check_normal_estimation_input(points, np, k);
  return estimate_robust_normals<ConcurrencyTag>(points, make_kd_tree_search<ConcurrencyTag>(points, np), k, np);
}

/// \ingroup PkgPointSetProcessingExtNormals
/// Same as above with the neighbors from a given back end built on the same points in the same
/// order (`Kd_tree_search`, exact, or `Grid_search`, approximate).
/// \throws std::invalid_argument also if `search.size()` differs from the number of points.
template <typename ConcurrencyTag, typename PointRange, typename NeighborSearch,
          typename NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<is_neighbor_search_v<NeighborSearch>, int> = 0>
bool estimate_robust_normals(PointRange& points, const NeighborSearch& search, unsigned int k,
                             const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  static_assert(NP_helper::has_normal_map(), "estimate_robust_normals requires a normal_map");
  internal::check_normal_estimation_input(points, np, k, search);
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());
  std::optional<double> sigma;
  if(internal::has_parameter(np, internal_np::robust_noise_scale)) {
    sigma = double(internal::parameter_or(np, internal_np::robust_noise_scale, 0.));
    internal::require(*sigma > 0. && std::isfinite(*sigma), "robust_noise_scale", "positive and finite", *sigma);
  }
  std::vector<std::array<double, 3>> normals;
  std::vector<double> reach;
  if(!internal::robust_normals<ConcurrencyTag>(search, k, internal::Robust_normal_options(), sigma, callback, normals,
                                               internal::wants_reach<NamedParameters>() ? &reach : nullptr))
    return false;
  internal::put_normals(points, np, normals);
  internal::put_reach(points, np, reach);
  return true;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// Robust normals (k neighbors), oriented, in input order.
template <typename Point_3>
std::vector<typename CGAL::Kernel_traits<Point_3>::Kernel::Vector_3> oriented_robust_normals(const std::vector<Point_3>& points,
                                                                                            unsigned int k)
{
  return oriented_normals(points, k, [](auto& set, unsigned int nb_neighbors) {
    estimate_robust_normals<CGAL::Parallel_tag>(set, nb_neighbors, parameters::normal_map(set.normal_map()));
  });
}

} // namespace internal
/// \endcond

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_ESTIMATE_ROBUST_NORMALS_H
