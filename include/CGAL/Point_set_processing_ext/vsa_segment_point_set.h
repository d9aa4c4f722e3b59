// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_VSA_SEGMENT_POINT_SET_H
#define CGAL_POINT_SET_PROCESSING_EXT_VSA_SEGMENT_POINT_SET_H

/// \file vsa_segment_point_set.h
/// Variational shape approximation on point sets (thesis ch. 5, §5.2) in one call: the points
/// of a range with normals segmented into flat proxies, with split and merge driven by κ.

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/spatial_order.h>
#include <CGAL/Point_set_processing_ext/internal/uninitialized_vector.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/vsa_graph.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \cond SKIP_IN_MANUAL
namespace internal {
// The ω_j of `weighting` for the points of `neighborhoods`; empty means all 1 (the uniform
// weights, which the approximation fills in itself).
inline std::vector<double> vsa_point_weights(const Neighborhoods& neighborhoods, Vsa_weighting weighting)
{
  if(weighting == Vsa_weighting::uniform)
    return {};
  const std::size_t n = neighborhoods.size();
  std::vector<double> weights(n, 0.);
  double total = 0.;
  std::size_t with_neighbors = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const auto nbrs = neighborhoods.neighbors(i);
    if(nbrs.empty())
      continue;
    double sum = 0.;
    for(std::size_t j = 0; j < nbrs.size(); ++j)
      sum += nbrs.squared_distance(j);
    weights[i] = sum / double(nbrs.size());
    total += weights[i];
    ++with_neighbors;
  }
  const double fallback = with_neighbors > 0 ? total / double(with_neighbors) : 1.;
  for(std::size_t i = 0; i < n; ++i)
    if(neighborhoods.neighbors(i).empty() || !(weights[i] > 0.))
      weights[i] = fallback > 0. ? fallback : 1.;
  return weights;
}

// The positions and unit normals of a range whose named parameters give a normal map, checked
// as every VSA entry point checks its input (Invalid_input_data for a zero or non-finite normal,
// a non-finite coordinate, or an empty range).
template <typename PointRange, typename NamedParameters>
struct Vsa_input
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Point_3 = typename NP_helper::Geom_traits::Point_3;
  std::vector<Point_3> positions;
  std::vector<std::array<double, 3>> normals;

  Vsa_input(const PointRange& points, const NamedParameters& np)
  {
    const auto point_map = NP_helper::get_const_point_map(points, np);
    const auto normal_map = NP_helper::get_normal_map(points, np);
    for(const auto& item : points) {
      positions.push_back(get(point_map, item));
      normals.push_back(unit_normal(get(normal_map, item), normals.size()));
    }
    require_data(!positions.empty(), "points", "non-empty", "an empty range");
    for(std::size_t i = 0; i < positions.size(); ++i)
      require_finite_point(positions[i], i);
  }
};

// The symmetrized neighborhood graph of `positions` (offsets + targets), as the segmentation
// builds it from `graph`.
template <typename ConcurrencyTag, typename Kernel>
void vsa_symmetric_graph(const std::vector<typename Kernel::Point_3>& positions, const Neighborhood& graph,
                         std::vector<std::size_t>& start, std::vector<std::uint32_t>& targets)
{
  const Kd_tree_search<Kernel> search(positions);
  build_symmetric_graph(compute_neighborhoods<ConcurrencyTag>(search, graph, {}, Neighbor_distances::dropped), start,
                        targets);
}

// The named parameters of `vsa_segment_point_set()`, read and checked once.
struct Vsa_params
{
  Point_set_shape_approximation::Options options;
  Vsa_weighting weighting = defaults::vsa_weighting;
  std::size_t initial_proxies = defaults::vsa_initial_proxies;
  std::uint64_t seed = 0;
  std::size_t max_floods = defaults::vsa_max_floods;
  Neighborhood graph = Neighborhood::k_nearest(defaults::vsa_k);
  std::function<bool(double)> callback;
};

template <typename NamedParameters>
Vsa_params vsa_params(const NamedParameters& np)
{
  Vsa_params p;
  p.options.kappa = double(parameter_or(np, internal_np::vsa_kappa, defaults::vsa_kappa));
  require(p.options.kappa >= 0., "vsa_kappa", ">= 0", p.options.kappa);
  p.options.kappa_measure = parameter_or(np, internal_np::vsa_kappa_measure, defaults::vsa_kappa_measure);
  p.options.metric = parameter_or(np, internal_np::vsa_metric, defaults::vsa_metric);
  if(has_parameter(np, internal_np::vsa_distance_scale)) {
    p.options.distance_scale = double(parameter_or(np, internal_np::vsa_distance_scale, 0.));
    require(p.options.distance_scale > 0. && std::isfinite(p.options.distance_scale), "vsa_distance_scale",
            "finite and > 0", p.options.distance_scale);
  }
  p.options.outlier_threshold =
    double(parameter_or(np, internal_np::vsa_outlier_threshold, defaults::vsa_outlier_threshold));
  require(p.options.outlier_threshold > 0., "vsa_outlier_threshold", "> 0", p.options.outlier_threshold);
  if(has_parameter(np, internal_np::vsa_min_region_size)) {
    const long smallest = long(parameter_or(np, internal_np::vsa_min_region_size, 1));
    require(smallest >= 1, "vsa_min_region_size", ">= 1", smallest);
    p.options.min_region_size = std::size_t(smallest);
  }
  p.options.split_rule = parameter_or(np, internal_np::vsa_split_rule, defaults::vsa_split_rule);
  p.weighting = parameter_or(np, internal_np::vsa_weighting, defaults::vsa_weighting);
  p.initial_proxies = std::size_t(parameter_or(np, internal_np::vsa_initial_proxies, defaults::vsa_initial_proxies));
  require(p.initial_proxies >= 1, "vsa_initial_proxies", ">= 1", p.initial_proxies);
  p.seed = std::uint64_t(parameter_or(np, CGAL::internal_np::random_seed, 0u));
  const long max_floods = long(parameter_or(np, CGAL::internal_np::number_of_iterations, long(defaults::vsa_max_floods)));
  require(max_floods >= 1, "number_of_iterations", ">= 1", max_floods);
  p.max_floods = std::size_t(max_floods);
  p.graph = parameter_or(np, internal_np::neighborhood, p.graph);
  p.callback = parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());
  return p;
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtVsa
/// The result of `vsa_segment_point_set()`.
struct Vsa_segmentation
{
  /// The label of a point in no proxy (`Vsa_metric::plane`): `vsa_proxy_map` receives -1.
  static constexpr std::uint32_t unassigned = Point_set_shape_approximation::unassigned;
  /// Proxy index per point, in the input's order, or `unassigned`.
  std::vector<std::uint32_t> labels;
  std::vector<Vsa_proxy> proxies;    ///< the proxies; `seed` indexes the input
  std::vector<std::pair<std::uint32_t, std::uint32_t>> adjacency; ///< neighboring proxies (i < j)
  double energy = 0.;                ///< (5.4)
  std::size_t floods = 0;            ///< floods done (iterations)
  Vsa_stop stop = Vsa_stop::converged; ///< why the loop ended
  std::size_t components = 0;        ///< connected components of the neighborhood graph
  std::size_t unassigned_points = 0; ///< points labelled `unassigned`
  double distance_scale = 0.;        ///< h of `Vsa_metric::plane`, as resolved from its default
  std::size_t min_region_size = 0;   ///< the smallest region of `Vsa_metric::plane`, as resolved
};

/// \ingroup PkgPointSetProcessingExtVsa
/// Segments a point set with normals into flat proxies: variational shape approximation on
/// point sets with split and merge (thesis §5.2.2-§5.2.4), seeded at random.
///
/// The defaults are made for scans (`Vsa_metric::plane`, `Vsa_kappa_measure::saving_per_point`):
/// normals of either sign, noise, clutter that fits no plane (left unassigned), faces cut
/// apart by recesses (one proxy). The thesis's rule is `vsa_metric(Vsa_metric::normal)`,
/// `vsa_kappa_measure(Vsa_kappa_measure::sum)` and `vsa_split_rule(
/// Vsa_split_rule::principal_direction)` with a κ of its scale.
///
/// The points are numbered along a spatial order (`internal::spatial_order()`, the same with
/// either tag) while they are segmented, so the random seeds and the flood's ties follow that
/// numbering; everything returned is in the input's numbering.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the neighborhood
///         queries; the flood itself is sequential)
/// \param points the input, read only
/// \param np `point_map`; `normal_map` (required; normals are normalized); `neighborhood` (the
///        graph, default `Neighborhood::k_nearest(10)`, symmetrized); `vsa_metric`
///        (`Vsa_metric::plane`); `vsa_distance_scale` (h of the plane metric, > 0, default 1 %
///        of the bounding-box diagonal); `vsa_outlier_threshold` (τ of the plane metric, > 0,
///        1; infinity assigns every reached point); `vsa_min_region_size` (of the plane metric,
///        >= 1, default 0.1 % of the points and at least 3); `vsa_kappa` (κ, 0.5; infinity
///        disables split and merge); `vsa_kappa_measure` (`Vsa_kappa_measure::saving_per_point`);
///        `vsa_split_rule` (`Vsa_split_rule::normal_two_means`); `vsa_weighting`
///        (`Vsa_weighting::uniform`); `vsa_initial_proxies` (m, 1); `random_seed` (0);
///        `number_of_iterations` (the most floods, 100); `vsa_proxy_map` (optional output, per item,
///        a signed integer property map receiving the proxy index, -1 for unassigned); `callback` (see
///        `Point_set_shape_approximation::run()`).
/// \returns the partition, proxies, adjacency, energy and stopping reason.
/// \throws Invalid_input_data (a `std::invalid_argument`; nothing written) for an empty range,
///         a missing normal map, zero or non-finite normals or non-finite coordinates;
///         `std::invalid_argument` for κ negative or NaN, h or τ not positive, a smallest region
///         of 0, m = 0, or `number_of_iterations` = 0.
///
/// Complexity: per flood O(E log E) for the E edges of the graph.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Vsa_segmentation vsa_segment_point_set(const PointRange& points, const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;
  static_assert(NP_helper::has_normal_map(), "vsa_segment_point_set requires a normal_map");
  internal::require_data(internal::has_normals(points, np), "normal_map", "present", "none");

  const internal::Vsa_params params = internal::vsa_params(np);
  const auto point_map = NP_helper::get_const_point_map(points, np);
  const auto normal_map = NP_helper::get_normal_map(points, np);
  // Reserved, and in the package's allocator (huge pages): at 10^7 points, growing both by
  // doubling touched 480 MB of fresh memory more, and in 4 KiB pages each first touch is a fault.
  internal::Uninitialized_vector<Point_3> positions;
  internal::Uninitialized_vector<Vector_3> normals;
  positions.reserve(std::size_t(std::distance(points.begin(), points.end())));
  normals.reserve(positions.capacity());
  for(const auto& item : points) {
    positions.push_back(get(point_map, item));
    const std::array<double, 3> unit = internal::unit_normal(get(normal_map, item), normals.size());
    normals.emplace_back(unit[0], unit[1], unit[2]);
  }
  internal::require_data(!positions.empty(), "points", "non-empty", "an empty range");
  for(std::size_t i = 0; i < positions.size(); ++i)
    internal::require_finite_point(positions[i], i);

  // The approximation numbers the points along a spatial order, not the input's: a flood then
  // walks memory the way it walks the surface. On a shuffled input the input's numbering made
  // every graph step a cache miss, and the time from 10^6 to 10^7 points grew 16.6 times. The
  // search keeps this numbering (Point_layout::as_given) instead of sorting the points again.
  const std::vector<std::uint32_t> order = internal::spatial_order<ConcurrencyTag>(positions);
  positions = internal::permuted<ConcurrencyTag>(positions, order);
  normals = internal::permuted<ConcurrencyTag>(normals, order);

  // The search, the lists and the inputs live only while the approximation is set up: it keeps
  // what it needs (the graph, the normals), and the peak memory of the floods is its own.
  Point_set_shape_approximation approximation = [&] {
    const Kd_tree_search<Kernel> search(positions, defaults::bucket_size, Point_layout::as_given, ConcurrencyTag());
    // Only the area weights read the distances; uniform weights need the graph alone.
    const Neighborhoods neighborhoods = compute_neighborhoods<ConcurrencyTag>(
      search, params.graph, {},
      params.weighting == Vsa_weighting::area ? Neighbor_distances::kept : Neighbor_distances::dropped);
    return Point_set_shape_approximation(positions, normals, neighborhoods,
                                         internal::vsa_point_weights(neighborhoods, params.weighting), params.options);
  }();
  decltype(positions)().swap(positions);
  decltype(normals)().swap(normals);

  approximation.initialize_random_seeds(params.initial_proxies, params.seed);
  Vsa_segmentation result;
  result.stop = approximation.run(params.max_floods, params.callback);
  result.labels.resize(order.size());
  for(std::size_t s = 0; s < order.size(); ++s)
    result.labels[order[s]] = approximation.labels()[s];
  result.proxies = approximation.proxies();
  for(Vsa_proxy& proxy : result.proxies)
    proxy.seed = order[proxy.seed];
  result.adjacency = approximation.adjacency();
  result.energy = approximation.energy();
  result.floods = approximation.floods();
  result.components = approximation.number_of_components();
  result.unassigned_points = std::size_t(std::count(result.labels.begin(), result.labels.end(), Vsa_segmentation::unassigned));
  result.distance_scale = approximation.options().distance_scale;
  result.min_region_size = approximation.options().min_region_size;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::vsa_proxy_map_t>::value) {
    const auto proxy_map = CGAL::parameters::get_parameter(np, internal_np::vsa_proxy_map);
    std::size_t i = 0;
    for(const auto& item : points) {
      const std::uint32_t label = result.labels[i++];
      put(proxy_map, item, label == Vsa_segmentation::unassigned ? -1 : std::int64_t(label));
    }
  }
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_VSA_SEGMENT_POINT_SET_H
