// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_MLS_FEATURE_MEASURES_H
#define CGAL_POINT_SET_PROCESSING_EXT_MLS_FEATURE_MEASURES_H

/// \file mls_feature_measures.h
/// Feature detection from MLS (thesis ch. 7): the measures μ^2rad (7.1), μ^double (7.3),
/// μ^dist (7.4) and μ^Func (7.5), normalized by (7.6).

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtFeatures
/// The four MLS feature measures of §7.2, per point in range order.
struct Mls_feature_measures
{
  /// The four measures of one kind (raw or normalized), NaN where a point could not be
  /// projected (see `Mls_status::too_few_neighbors`).
  struct Values
  {
    std::vector<double> two_radii;         ///< μ^2rad (7.1): |MLS_{P,r1}(p) - MLS_{P,r2}(p)|
    std::vector<double> double_projection; ///< μ^double (7.3): |p' - MLS_{P',r}(p')|
    std::vector<double> distance;          ///< μ^dist (7.4): |p - MLS_{P,r}(p)|
    std::vector<double> functional;        ///< μ^Func (7.5): I_p(a, s) at the minimizer
  };
  Values normalized;      ///< each measure mapped to [0, 1] by (7.6)
  Values raw;             ///< as defined, in units of length (μ^Func: length² times weight)
  double radius = 0.;     ///< r = r1
  double second_radius = 0.; ///< r2
  std::size_t not_projected = 0; ///< points with NaN measures
  bool completed = true;  ///< false if the callback cancelled (then all vectors are empty)
  /// Points (by index, increasing) with fewer than `mls_min_neighbors` neighbors of weight
  /// θ >= 0.1 within the automatic radius: those above its quantile (see `Mls_surface`). Their
  /// measures are computed with the same r1 and r2 as the others', on fewer neighbors.
  std::vector<std::size_t> fewer_than_min_neighbors;
};

/// \ingroup PkgPointSetProcessingExtFeatures
/// The normalization (7.6): (μ - min) / (max - min) over the finite values. All values equal
/// give 0 everywhere (the measure separates nothing); NaN stays NaN.
inline std::vector<double> normalize_measure(const std::vector<double>& measure)
{
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for(double v : measure)
    if(!std::isnan(v)) {
      low = (std::min)(low, v);
      high = (std::max)(high, v);
    }
  std::vector<double> normalized(measure.size());
  for(std::size_t i = 0; i < measure.size(); ++i)
    normalized[i] = std::isnan(measure[i]) ? measure[i] : (high > low ? (measure[i] - low) / (high - low) : 0.);
  return normalized;
}

/// \ingroup PkgPointSetProcessingExtFeatures
/// Computes the four MLS feature measures of §7.2 for every point of `points`.
///
/// Work is shared: one radius query per point serves the projections with r1 and r2 (r2 < r1)
/// and gives μ^dist and μ^Func on the way; μ^double projects the projected set P' onto its own
/// MLS surface in a second pass (with the same r and degree).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \param points the input, not modified
/// \param np `point_map`, `neighbor_radius` (r1; default: the automatic radius of `Mls_surface`,
///        the `mls_radius_quantile` (0.9) quantile of the radii of §7.3 with `mls_min_neighbors`
///        (30); 1 gives the thesis's maximum), `mls_second_radius` (r2; default r1/3 as in §7.3),
///        `degree_fitting` (m, default 2; §7.3 used 3), `mls_tolerance`, `number_of_iterations`
///        (as `Mls_surface`), `callback` (progress over both passes; false cancels).
/// \throws std::invalid_argument for bad parameters (as `Mls_surface`; `mls_second_radius` must be
///         in (0, r1]); `mls_per_point_radius`, `mls_adaptive_radius(true)` and `shape_aware` are
///         not used by ch. 7 and rejected (the radius is never adapted here).
///
/// Degenerate input: samples all at one place (automatic radius 0) cannot be projected; every
/// measure is NaN and `not_projected` counts them all.
///
/// Complexity: about three MLS projections per point.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Mls_feature_measures compute_mls_feature_measures(const PointRange& points,
                                                  const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Point_3 = typename Kernel::Point_3;
  internal::Mls_options options = internal::mls_options(np);
  internal::require(!options.per_point_radius, "mls_per_point_radius", "false for the feature measures", "true");
  // The measures compare projections at the two radii of §7.3: a radius of their own per point
  // would blur what μ^2rad measures.
  internal::require(!internal::has_parameter(np, internal_np::mls_adaptive_radius) || !options.adaptive,
                    "mls_adaptive_radius", "false for the feature measures", "true");
  options.adaptive = false;
  internal::require(!options.shape_aware, "shape_aware", "false for the feature measures", "true");
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());
  const auto half_callback = [&](double offset) -> std::function<bool(double)> {
    if(!callback)
      return {};
    return [&callback, offset](double fraction) { return callback(offset + 0.5 * fraction); };
  };

  const Mls_surface<Kernel> surface(points, np, ConcurrencyTag(), options);
  const double r1 = surface.radius();
  const double r2 = double(internal::parameter_or(np, internal_np::mls_second_radius, defaults::mls_second_radius_ratio * r1));
  // Samples all at one place give the automatic radius 0: none can be projected, and every
  // measure is NaN (not_projected = n), as Mls_surface reports for such samples.
  const bool coincident = r1 == 0. && !internal::has_parameter(np, internal_np::mls_second_radius);
  internal::require(coincident || (r2 > 0. && r2 <= r1), "mls_second_radius", "in (0, neighbor_radius]", r2);

  Mls_feature_measures result;
  result.radius = r1;
  result.fewer_than_min_neighbors = surface.samples_beyond_radius();
  result.second_radius = r2;
  const std::size_t n = surface.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Mls_feature_measures::Values& raw = result.raw;
  raw.two_radii.assign(n, nan);
  raw.double_projection.assign(n, nan);
  raw.distance.assign(n, nan);
  raw.functional.assign(n, nan);
  std::vector<Point_3> projected(n);

  // Pass one: r1 and r2 from one query.
  const auto& search = surface.search();
  bool complete = internal::for_each_neighborhood_in_spatial_order<ConcurrencyTag>(
    search, Neighborhood::radius(std::max(r1, 1e-300)),
    [&](std::size_t, std::size_t i, const std::vector<Neighbor>& neighbors) {
      const Point_3& p = search.point(i);
      const Mls_projection<Kernel> first = surface.project_sample_with(i, neighbors, r1);
      projected[i] = first.point;
      if(first.status == Mls_status::too_few_neighbors)
        return;
      raw.distance[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, first.point))); // (7.4)
      raw.functional[i] = first.functional;                                                   // (7.5)
      const Mls_projection<Kernel> second = surface.project_sample_with(i, neighbors, r2);
      if(second.status != Mls_status::too_few_neighbors)
        raw.two_radii[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(first.point, second.point))); // (7.1)
    },
    half_callback(0.));
  if(!complete)
    return Mls_feature_measures{{}, {}, r1, r2, 0, false};

  // Pass two: P' onto its own MLS surface (7.3). Projecting P' onto the surface of P again
  // would not move it (Theorem 12): the difference would measure nothing.
  const Mls_surface<Kernel> projected_surface(
    projected, parameters::neighbor_radius(std::max(r1, 1e-300))
                 .degree_fitting(int(options.settings.degree))
                 .mls_tolerance(options.settings.tolerance)
                 .number_of_iterations(long(options.settings.max_iterations)),
    ConcurrencyTag());
  complete = for_each_neighborhood<ConcurrencyTag>(
    projected_surface.search(), Neighborhood::radius(std::max(r1, 1e-300)),
    [&](std::size_t i, const std::vector<Neighbor>& neighbors) {
      if(std::isnan(raw.distance[i]))
        return;
      const Mls_projection<Kernel> again = projected_surface.project_sample_with(i, neighbors);
      if(again.status != Mls_status::too_few_neighbors)
        raw.double_projection[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(projected[i], again.point)));
    },
    half_callback(0.5));
  if(!complete)
    return Mls_feature_measures{{}, {}, r1, r2, 0, false};

  for(std::size_t i = 0; i < n; ++i)
    result.not_projected += std::isnan(raw.distance[i]);
  result.normalized.two_radii = normalize_measure(raw.two_radii); // (7.6) for each
  result.normalized.double_projection = normalize_measure(raw.double_projection);
  result.normalized.distance = normalize_measure(raw.distance);
  result.normalized.functional = normalize_measure(raw.functional);
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_MLS_FEATURE_MEASURES_H
