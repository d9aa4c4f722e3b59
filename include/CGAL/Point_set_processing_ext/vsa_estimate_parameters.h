// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_VSA_ESTIMATE_PARAMETERS_H
#define CGAL_POINT_SET_PROCESSING_EXT_VSA_ESTIMATE_PARAMETERS_H

/// \file vsa_estimate_parameters.h
/// κ and τ of the point-set VSA read from the data (`psx vsa --auto`): how far a point deviates
/// from the plane of its own neighborhood (the noise a plane of this data shows), and how many
/// points no neighborhood plane explains (the clutter).

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/vsa_graph.h>
#include <CGAL/Point_set_processing_ext/internal/vsa_metric.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtVsa
/// What `estimate_vsa_parameters()` read from the data, and the parameters it chose.
struct Vsa_parameter_estimate
{
  /// The median over the points of their `Vsa_metric::plane` deviation from the plane fitted
  /// (as a proxy is) to the point and its neighbors: the deviation a plane of this data shows.
  double plane_deviation = 0.;
  /// The share of the points whose neighbors' normals scatter more than
  /// `defaults::vsa_auto_clutter_scatter` (the mean squared sine of the angle between the
  /// point's and its neighbors' normal lines).
  double clutter_share = 0.;
  /// κ for `vsa_kappa`: `defaults::vsa_kappa`, or `defaults::vsa_auto_kappa_per_deviation` ×
  /// `plane_deviation` where that is larger.
  double kappa = defaults::vsa_kappa;
  /// τ for `vsa_outlier_threshold`: infinity (every point the flood reaches is assigned) if
  /// `plane_deviation` is at most `defaults::vsa_auto_noise_free_deviation` and `clutter_share`
  /// at most `defaults::vsa_auto_clutter_share`, else `defaults::vsa_outlier_threshold`.
  double outlier_threshold = defaults::vsa_outlier_threshold;
};

/// \ingroup PkgPointSetProcessingExtVsa
/// Chooses κ and τ of `vsa_segment_point_set()` from the data, for a scan of unknown kind.
///
/// τ: a point that fits no proxy stays unassigned under the default τ = 1, which is right for
/// clutter (vegetation, passers-by) and wrong for a curved surface, whose points a few planes
/// cannot all fit within τ: on the fandisk's 20,000 random samples (PCA normals) τ = 1 left a
/// sixth of the points, the curved strips, unassigned, and PolyFit's model cut corners there.
/// A sample of a CAD model has neither noise nor clutter, and there τ is infinity. The data is
/// taken for one when the median point lies on its neighborhood's plane to within
/// `defaults::vsa_auto_noise_free_deviation` and at most `defaults::vsa_auto_clutter_share` of
/// the points are clutter-like: their neighbors' normal lines scatter more than
/// `defaults::vsa_auto_clutter_scatter` (normals at random: 2/3), as a surface's, curved or
/// not, do only across an edge. Noisy scans keep τ = 1 even without clutter: there τ = ∞
/// gave more proxies (75 instead of 33 on the kitten, 18 instead of 8 on the synthetic L with
/// its 3 % clutter) and PolyFit found no model in its time on the kitten and hippo1.
///
/// κ: with `Vsa_kappa_measure::saving_per_point`, a noisy face cut into the two sides of its
/// plane saves about 3.9 times the median deviation of a point from its neighborhood's plane
/// per point of either side (see `defaults::vsa_auto_kappa_per_deviation`), so κ is kept
/// above `defaults::vsa_auto_kappa_per_deviation` times that median; it is never below the
/// default κ, which keeps faces apart on clean data (on CGAL's sample scans the median is
/// 0.01-0.03, so κ stays 0.5).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the neighborhood queries)
/// \param points the input, read only
/// \param np `point_map`; `normal_map` (required; normals are normalized); `neighborhood` (the
///        graph, default `Neighborhood::k_nearest(10)`, symmetrized, as the segmentation's);
///        `vsa_distance_scale` (h, > 0, default 1 % of the bounding-box diagonal)
/// \returns the measures and the parameters; pass `kappa` and `outlier_threshold` to
///          `vsa_segment_point_set()` with the same `neighborhood` and `vsa_distance_scale`.
/// \throws Invalid_input_data (a `std::invalid_argument`) for an empty range, a missing normal
///         map, zero or non-finite normals or non-finite coordinates; `std::invalid_argument`
///         for h not positive.
///
/// Complexity: one neighborhood query per point and O(k) work per point.
template <typename ConcurrencyTag, typename PointRange, typename NamedParameters = parameters::Default_named_parameters>
Vsa_parameter_estimate estimate_vsa_parameters(const PointRange& points,
                                               const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  static_assert(NP_helper::has_normal_map(), "estimate_vsa_parameters requires a normal_map");
  internal::require_data(internal::has_normals(points, np), "normal_map", "present", "none");
  const internal::Vsa_params params = internal::vsa_params(np); // h and the graph, checked as the segmentation's
  const internal::Vsa_input<PointRange, NamedParameters> input(points, np);
  const auto& positions = input.positions;
  const auto& normals = input.normals;
  const std::size_t n = positions.size();

  const Bbox_3 box = CGAL::bbox_3(positions.begin(), positions.end());
  const double h = internal::vsa_resolved_distance_scale(params.options.distance_scale, internal::bbox_diagonal(box));
  const double inverse_h2 = 1. / (h * h);
  std::vector<std::size_t> start;
  std::vector<std::uint32_t> targets;
  internal::vsa_symmetric_graph<ConcurrencyTag, Kernel>(positions, params.graph, start, targets);

  std::vector<float> scatter;
  internal::vsa_local_scatter(start, targets, normals, scatter);
  // Each neighborhood's plane in coordinates relative to its point: no cancellation in the
  // moments however far the scan is from the origin.
  std::vector<double> deviations(n);
  for(std::size_t j = 0; j < n; ++j) {
    const std::array<double, 3> pj = internal::to_vec3(positions[j]);
    const auto relative = [&](std::size_t q) {
      const std::array<double, 3> p = internal::to_vec3(positions[q]);
      return std::array<double, 3>{p[0] - pj[0], p[1] - pj[1], p[2] - pj[2]};
    };
    internal::Vsa_region_sums sums;
    sums.add(relative(j), normals[j], 1.);
    for(std::size_t e = start[j]; e < start[j + 1]; ++e)
      sums.add(relative(targets[e]), normals[targets[e]], 1.);
    const auto plane = internal::vsa_fitted_plane(sums, inverse_h2);
    deviations[j] = internal::plane_deviation({0., 0., 0.}, normals[j], plane->normal,
                                              internal::dot3(plane->center, plane->normal), inverse_h2);
  }
  const auto middle = deviations.begin() + std::ptrdiff_t(n / 2);
  std::nth_element(deviations.begin(), middle, deviations.end());

  Vsa_parameter_estimate estimate;
  estimate.plane_deviation = *middle;
  estimate.clutter_share =
    double(std::count_if(scatter.begin(), scatter.end(), [](float s) { return s > defaults::vsa_auto_clutter_scatter; })) /
    double(n);
  estimate.kappa = (std::max)(defaults::vsa_kappa, defaults::vsa_auto_kappa_per_deviation * estimate.plane_deviation);
  const bool clean = estimate.plane_deviation <= defaults::vsa_auto_noise_free_deviation &&
                     estimate.clutter_share <= defaults::vsa_auto_clutter_share;
  estimate.outlier_threshold = clean ? std::numeric_limits<double>::infinity() : defaults::vsa_outlier_threshold;
  return estimate;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_VSA_ESTIMATE_PARAMETERS_H
