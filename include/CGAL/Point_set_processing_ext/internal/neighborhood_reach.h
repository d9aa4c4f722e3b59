// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The reach of a per-point result (`neighborhood_reach_map`): the distance to the farthest point
// it depends on, which a tiled run checks its halos with.

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NEIGHBORHOOD_REACH_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NEIGHBORHOOD_REACH_H

#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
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

// The reach of a neighborhood of `definition` found for one point, `count` neighbors sorted by
// distance (`squared_distance_at(j)`): the radius of the ball around the point that holds every
// point the neighborhood depends on, so that any set holding that ball gives the same list.
// - k nearest: the k-th's distance; infinite when the set holds fewer than k other points (the
//   list then changes with any point added, however far: a tile holding few points must not
//   pass it as exact);
// - radius r: r; k nearest within r: the k-th's distance, r when fewer than k are within r;
// - relaxed (1.7)/(1.8): the distance the relaxation reaches, the k-th's (or r) plus ε_r;
//   infinite for the k nearest when fewer than k are found.
template <typename SquaredDistanceAt>
double neighborhood_reach(const Neighborhood& definition, std::size_t count, SquaredDistanceAt squared_distance_at)
{
  constexpr double unbounded = std::numeric_limits<double>::infinity();
  const std::size_t k = definition.k();
  switch(definition.kind()) {
  case Neighborhood::Kind::k_nearest:
    return count < k || count == 0 ? unbounded : std::sqrt(squared_distance_at(k - 1));
  case Neighborhood::Kind::radius:
    return definition.radius();
  case Neighborhood::Kind::k_nearest_in_radius:
    return count < k || count == 0 ? definition.radius() : std::sqrt(squared_distance_at(k - 1));
  case Neighborhood::Kind::relaxed_k_nearest:
    return count < k || count == 0 ? unbounded : std::sqrt(squared_distance_at(k - 1)) + definition.epsilon_r();
  case Neighborhood::Kind::relaxed_radius:
    return definition.radius() + definition.epsilon_r();
  }
  return unbounded;
}

// The same for the k nearest of a query (`neighbors` sorted by distance).
inline double k_nearest_reach(const std::vector<Neighbor>& neighbors, std::size_t k)
{
  return neighborhood_reach(Neighborhood::k_nearest(k), neighbors.size(),
                            [&](std::size_t j) { return neighbors[j].squared_distance; });
}

// Each point's reach (input order) from the stored lists (`Neighbor_distances::kept`).
inline std::vector<double> neighborhood_reaches(const Neighborhoods& lists, const Neighborhood& definition)
{
  require(lists.has_squared_distances(), "neighborhoods", "computed with their distances kept", "indices only");
  std::vector<double> reach(lists.size());
  for(std::size_t i = 0; i < lists.size(); ++i) {
    const Neighborhoods::Range neighbors = lists.neighbors(i);
    reach[i] = neighborhood_reach(definition, neighbors.size(), [&](std::size_t j) { return neighbors.squared_distance(j); });
  }
  return reach;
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
