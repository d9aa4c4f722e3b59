// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_VSA_SEGMENTATION_FROM_LABELS_H
#define CGAL_POINT_SET_PROCESSING_EXT_VSA_SEGMENTATION_FROM_LABELS_H

/// \file vsa_segmentation_from_labels.h
/// A `Vsa_segmentation` from planes found elsewhere (a scan's own plane labels, CGAL's region
/// growing or RANSAC): each label's plane fitted the way the plane metric fits a proxy, so that
/// `vsa_reconstruct_surface()` can build a model of them.

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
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
#include <cstdint>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtVsa
/// The segmentation that a labelling of the points into planes stands for: label l >= 0 puts a
/// point in proxy l, a negative label leaves it `Vsa_segmentation::unassigned`. Each proxy is
/// the plane of least `Vsa_metric::plane` energy over its points (through their centroid, its
/// normal balancing the positions' spread against the normals', as a VSA proxy update does);
/// the adjacency is that of the symmetrized neighborhood graph. The result goes to
/// `vsa_reconstruct_surface()` as a segmentation of `vsa_segment_point_set()` does: PolyFit, or
/// Algorithm 4, on given planes.
///
/// A label with no point gives a proxy of size 0, zero normal and zero energy (no point
/// witnesses it, so no reconstruction uses it); `floods` is 0 and `stop` is `converged`;
/// `min_region_size` is 0 (none is applied).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the neighborhood queries)
/// \param points the input, read only
/// \param labels one integer per point, in the same order
/// \param np `point_map`; `normal_map` (required; normals are normalized); `vsa_distance_scale`
///        (h of the plane metric, > 0, default 1 % of the bounding-box diagonal);
///        `neighborhood` (the graph of the adjacency, default `Neighborhood::k_nearest(10)`)
/// \throws Invalid_input_data (a `std::invalid_argument`) for an empty range, a missing normal
///         map, zero or non-finite normals, non-finite coordinates, or `labels` of another size;
///         `std::invalid_argument` for h not positive or a label above 2^32 - 2.
template <typename ConcurrencyTag, typename PointRange, typename LabelRange,
          typename NamedParameters = parameters::Default_named_parameters>
Vsa_segmentation vsa_segmentation_from_labels(const PointRange& points, const LabelRange& labels,
                                              const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  static_assert(NP_helper::has_normal_map(), "vsa_segmentation_from_labels requires a normal_map");
  internal::require_data(internal::has_normals(points, np), "normal_map", "present", "none");
  const internal::Vsa_params params = internal::vsa_params(np); // h and the graph, checked as the segmentation's
  const internal::Vsa_input<PointRange, NamedParameters> input(points, np);
  const auto& positions = input.positions;
  const auto& normals = input.normals;
  const std::size_t n = positions.size();

  Vsa_segmentation result;
  result.labels.reserve(n);
  for(const auto& label : labels) {
    const long long value = (long long)(label);
    internal::require(value < (long long)(Vsa_segmentation::unassigned), "labels", "below 2^32 - 1", value);
    result.labels.push_back(value < 0 ? Vsa_segmentation::unassigned : std::uint32_t(value));
  }
  internal::require_data(result.labels.size() == n, "labels", "one per point", result.labels.size());

  // The fit in coordinates relative to the box's center: the moments of a scan far from the
  // origin would lose the plane's offset to cancellation.
  const Bbox_3 box = CGAL::bbox_3(positions.begin(), positions.end());
  const std::array<double, 3> origin = {0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()),
                                        0.5 * (box.zmin() + box.zmax())};
  const double h = internal::vsa_resolved_distance_scale(params.options.distance_scale, internal::bbox_diagonal(box));
  std::vector<internal::Vsa_region_sums> sums;
  for(std::size_t i = 0; i < n; ++i) {
    const std::uint32_t label = result.labels[i];
    if(label == Vsa_segmentation::unassigned) {
      ++result.unassigned_points;
      continue;
    }
    if(label >= sums.size()) {
      sums.resize(std::size_t(label) + 1);
      result.proxies.resize(sums.size());
    }
    const std::array<double, 3> p = internal::to_vec3(positions[i]);
    if(sums[label].count == 0)
      result.proxies[label].seed = i;
    sums[label].add({p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]}, normals[i], 1.);
  }
  for(std::size_t l = 0; l < sums.size(); ++l) {
    Vsa_proxy& proxy = result.proxies[l];
    if(const auto fitted = internal::vsa_fitted_plane(sums[l], 1. / (h * h), &proxy.energy)) {
      proxy.normal = fitted->normal;
      for(int c = 0; c < 3; ++c)
        proxy.center[c] = fitted->center[c] + origin[c];
    }
    proxy.size = sums[l].count;
    proxy.weight = sums[l].weight;
    result.energy += proxy.energy;
  }

  std::vector<std::size_t> start;
  std::vector<std::uint32_t> targets, component;
  internal::vsa_symmetric_graph<ConcurrencyTag, Kernel>(positions, params.graph, start, targets);
  result.components = internal::connected_components(start, targets, component);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t e = start[i]; e < start[i + 1]; ++e) {
      const std::uint32_t a = result.labels[i], b = result.labels[targets[e]];
      if(a < b && b != Vsa_segmentation::unassigned)
        result.adjacency.emplace_back(a, b);
    }
  std::sort(result.adjacency.begin(), result.adjacency.end());
  result.adjacency.erase(std::unique(result.adjacency.begin(), result.adjacency.end()), result.adjacency.end());
  result.distance_scale = h;
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_VSA_SEGMENTATION_FROM_LABELS_H
