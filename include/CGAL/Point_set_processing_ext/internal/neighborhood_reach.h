// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The reach of a per-point result (`neighborhood_reach_map`): the distance to the farthest point
// it depends on, which a tiled run checks its halos with.

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NEIGHBORHOOD_REACH_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NEIGHBORHOOD_REACH_H

#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

// Whether the caller asked for the reach of each point's result (`neighborhood_reach_map`).
template <typename NamedParameters>
constexpr bool wants_reach()
{
  return !CGAL::parameters::is_default_parameter<NamedParameters, internal_np::neighborhood_reach_map_t>::value;
}

// The reach of a result computed on the k nearest neighbors found, `neighbors` (sorted by
// distance): the k-th's distance. Infinite when the set holds fewer than k other points: the
// result then changes with any point added, however far (a tile holding few points must not
// pass it as exact).
inline double k_nearest_reach(const std::vector<Neighbor>& neighbors, std::size_t k)
{
  if(neighbors.size() < k || neighbors.empty())
    return std::numeric_limits<double>::infinity();
  return std::sqrt(neighbors.back().squared_distance);
}

// Writes `reach` (input order) into the `neighborhood_reach_map` of `np`, if it has one, keyed
// by the items of `points`.
template <typename PointRange, typename NamedParameters>
void put_reach(const PointRange& points, const NamedParameters& np, const std::vector<double>& reach)
{
  if constexpr(wants_reach<NamedParameters>()) {
    const auto reach_map = CGAL::parameters::get_parameter(np, internal_np::neighborhood_reach_map);
    std::size_t i = 0;
    for(const auto& item : points)
      put(reach_map, item, reach[i++]);
  }
}

// The same for the overloads on a search, whose points are indices: the map is keyed by the
// index (std::size_t).
template <typename NamedParameters>
void put_reach_by_index(const NamedParameters& np, const std::vector<double>& reach)
{
  if constexpr(wants_reach<NamedParameters>()) {
    const auto reach_map = CGAL::parameters::get_parameter(np, internal_np::neighborhood_reach_map);
    for(std::size_t i = 0; i < reach.size(); ++i)
      put(reach_map, i, reach[i]);
  }
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL
/// \endcond

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NEIGHBORHOOD_REACH_H
