// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOODS_H
#define CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOODS_H

/// \file neighborhoods.h
/// The neighborhood definitions of thesis §1.1 and the back-end independent queries over them.

#include <CGAL/assertions.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/uninitialized_vector.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// One neighbor of a query point: its index in the input range, where the back end stores it,
/// and its squared distance.
///
/// `position` is the neighbor's place in the back end's `spatial_order()`
/// (`search.spatial_order()[position] == index`). Per-point data laid out in that order is read
/// through it without the scattered index-to-position lookup, which on 10^6 points in random
/// order is a cache miss per neighbor. It fills what would otherwise be padding.
struct Neighbor
{
  std::uint32_t index;     ///< index of the neighbor in the input range
  std::uint32_t position;  ///< position of the neighbor in the back end's `spatial_order()`
  double squared_distance; ///< squared Euclidean distance to the query point
};

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Whether `T` models the `NeighborSearch` concept: the contract between the neighborhood layer
/// and its back ends (`Kd_tree_search`, exact; `Grid_search`, approximate). Every function of the
/// package that takes a search takes any model. For a `const T& search` with n points:
///
/// | member | returns |
/// |---|---|
/// | `search.size()` | n, convertible to `std::size_t` |
/// | `search.point(i)` | point i of the input, a CGAL `Point_3` |
/// | `search.spatial_order()` | a `const std::vector<std::uint32_t>&`: the input indices in the back end's memory order, a permutation of [0, n) |
/// | `search.point_in_spatial_order(s)` | `search.point(search.spatial_order()[s])` |
/// | `search.k_nearest(i, k, out)` | fills `out` (a `std::vector<Neighbor>&`) with min(k, n - 1) other points, sorted by `closer()` |
/// | `search.k_nearest_in_spatial_order(s, k, out)` | the same for the point at position s |
/// | `search.within_radius(i, r, out)` | the other points within distance r (closed ball), sorted by `closer()` |
/// | `search.within_radius_in_spatial_order(s, r, out)` | the same for the point at position s |
///
/// Each `Neighbor` carries its index, its position in `spatial_order()` and its squared
/// distance. An exact back end returns exactly these sets; an approximate one may return other
/// points (the grid: from the cells around the query's), documented with the back end. Queries
/// are `const` and called from several threads at once with `CGAL::Parallel_tag`.
template <typename T, typename = void>
struct is_neighbor_search : std::false_type
{};

/// \cond SKIP_IN_MANUAL
template <typename T>
struct is_neighbor_search<
  T, std::void_t<decltype(std::size_t(std::declval<const T&>().size())),
                 decltype(std::declval<const T&>().point(std::size_t())),
                 std::enable_if_t<std::is_same_v<decltype(std::declval<const T&>().spatial_order()),
                                                 const std::vector<std::uint32_t>&>>,
                 decltype(std::declval<const T&>().point_in_spatial_order(std::size_t())),
                 decltype(std::declval<const T&>().k_nearest(std::size_t(), std::size_t(),
                                                             std::declval<std::vector<Neighbor>&>())),
                 decltype(std::declval<const T&>().k_nearest_in_spatial_order(std::size_t(), std::size_t(),
                                                                              std::declval<std::vector<Neighbor>&>())),
                 decltype(std::declval<const T&>().within_radius(std::size_t(), double(),
                                                                 std::declval<std::vector<Neighbor>&>())),
                 decltype(std::declval<const T&>().within_radius_in_spatial_order(
                   std::size_t(), double(), std::declval<std::vector<Neighbor>&>()))>> : std::true_type
{};
/// \endcond

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// `is_neighbor_search<T>::value`.
template <typename T>
inline constexpr bool is_neighbor_search_v = is_neighbor_search<T>::value;

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// The deterministic order of every neighbor list of the package: by distance, ties by index.
inline bool closer(const Neighbor& a, const Neighbor& b)
{
  return a.squared_distance < b.squared_distance ||
         (a.squared_distance == b.squared_distance && a.index < b.index);
}

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Which neighbors a point gets: one of the five definitions of thesis §1.1.
///
/// Conventions shared by all of them: the query point itself is never its own neighbor (a
/// duplicate of it, at distance 0, is); neighbors come sorted by `closer()`; distances are
/// Euclidean and balls are closed (a point at distance exactly r is inside).
///
/// The relaxed definitions read (1.7)/(1.8) as (6.1) does: first the k nearest (or all within r)
/// among the points at distance at least ε_m, then every point whose distance lies within ε_r of
/// the farthest of these. A point closer than ε_m is never returned, so the relaxed k nearest has
/// at least k members when the set has k points at distance >= ε_m, and possibly more (ties and
/// near-ties at the boundary). An empty radius neighborhood stays empty after relaxation (the
/// maximum in (1.8) is over an empty set).
class Neighborhood
{
public:
  /// The five definitions.
  enum class Kind
  {
    k_nearest,           ///< (1.1)
    radius,              ///< (1.4)
    k_nearest_in_radius, ///< (1.6)
    relaxed_k_nearest,   ///< (1.7), read as (6.1)
    relaxed_radius       ///< (1.8)
  };

  /// The k nearest neighbors (1.1). Throws `std::invalid_argument` if `k == 0`.
  static Neighborhood k_nearest(std::size_t k)
  {
    check_k(k);
    return Neighborhood(Kind::k_nearest, k, 0., 0., 0.);
  }
  /// All points in the closed ball of radius `radius` (1.4). Throws if `radius` is not > 0.
  static Neighborhood radius(double radius)
  {
    check_radius(radius);
    return Neighborhood(Kind::radius, 0, radius, 0., 0.);
  }
  /// The k nearest neighbors that lie within `radius` (1.6): between 0 and k points.
  static Neighborhood k_nearest_in_radius(std::size_t k, double radius)
  {
    check_k(k);
    check_radius(radius);
    return Neighborhood(Kind::k_nearest_in_radius, k, radius, 0., 0.);
  }
  /// The relaxed k nearest neighbors (1.7)/(6.1), with relaxation range `epsilon_r` and
  /// exclusion distance `epsilon_m` (both >= 0, lengths in the units of the points).
  static Neighborhood relaxed_k_nearest(std::size_t k,
                                        double epsilon_r = defaults::relaxation_epsilon,
                                        double epsilon_m = defaults::machine_epsilon)
  {
    check_k(k);
    check_epsilons(epsilon_r, epsilon_m);
    return Neighborhood(Kind::relaxed_k_nearest, k, 0., epsilon_r, epsilon_m);
  }
  /// The relaxed radius neighborhood (1.8).
  static Neighborhood relaxed_radius(double radius,
                                     double epsilon_r = defaults::relaxation_epsilon,
                                     double epsilon_m = defaults::machine_epsilon)
  {
    check_radius(radius);
    check_epsilons(epsilon_r, epsilon_m);
    return Neighborhood(Kind::relaxed_radius, 0, radius, epsilon_r, epsilon_m);
  }

  Kind kind() const { return m_kind; }          ///< which definition
  std::size_t k() const { return m_k; }         ///< k (0 for the radius kinds)
  double radius() const { return m_radius; }    ///< radius (0 for the k-only kinds)
  double epsilon_r() const { return m_epsilon_r; } ///< ε_r (0 for the non-relaxed kinds)
  double epsilon_m() const { return m_epsilon_m; } ///< ε_m (0 for the non-relaxed kinds)
  /// Whether every point gets exactly min(k, n-1) neighbors (only `k_nearest`).
  bool has_fixed_size() const { return m_kind == Kind::k_nearest; }

private:
  Neighborhood(Kind kind, std::size_t k, double radius, double epsilon_r, double epsilon_m)
    : m_kind(kind), m_k(k), m_radius(radius), m_epsilon_r(epsilon_r), m_epsilon_m(epsilon_m)
  {}
  static void check_k(std::size_t k) { internal::require(k >= 1, "k", ">= 1", k); }
  static void check_radius(double r)
  {
    internal::require(std::isfinite(r) && r > 0., "radius", "finite and > 0", r);
  }
  static void check_epsilons(double epsilon_r, double epsilon_m)
  {
    internal::require(std::isfinite(epsilon_r) && epsilon_r >= 0., "epsilon_r", "finite and >= 0",
                      epsilon_r);
    internal::require(std::isfinite(epsilon_m) && epsilon_m >= 0., "epsilon_m", "finite and >= 0",
                      epsilon_m);
  }

  Kind m_kind;
  std::size_t m_k;
  double m_radius;
  double m_epsilon_r;
  double m_epsilon_m;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Removes the neighbors closer than epsilon_m (compared squared, as stored).
inline void drop_closer_than(double epsilon_m, std::vector<Neighbor>& neighbors)
{
  const double squared_epsilon_m = epsilon_m * epsilon_m;
  neighbors.erase(std::remove_if(neighbors.begin(), neighbors.end(),
                                 [&](const Neighbor& n) { return n.squared_distance < squared_epsilon_m; }),
                  neighbors.end());
}

// The two primitive queries of one point of a back end, by input index (the public API) or
// by position in spatial_order() (the batch loops, which visit points in that order: no
// scattered lookup of an index's position, a cache miss per query on large random-order sets).
template <typename NeighborSearch>
struct Query_by_index
{
  const NeighborSearch& search;
  std::size_t i;
  std::size_t nb_points() const { return search.size(); }
  void k_nearest(std::size_t k, std::vector<Neighbor>& out) const { search.k_nearest(i, k, out); }
  void within_radius(double r, std::vector<Neighbor>& out) const { search.within_radius(i, r, out); }
};
template <typename NeighborSearch>
struct Query_by_position
{
  const NeighborSearch& search;
  std::size_t s;
  std::size_t nb_points() const { return search.size(); }
  void k_nearest(std::size_t k, std::vector<Neighbor>& out) const { search.k_nearest_in_spatial_order(s, k, out); }
  void within_radius(double r, std::vector<Neighbor>& out) const { search.within_radius_in_spatial_order(s, r, out); }
};

// All points within `max_distance + epsilon_r` of the query point, at distance >= epsilon_m:
// the second set of (1.7)/(1.8) united with the first.
template <typename Query>
void relax(const Query& query, double max_distance, double epsilon_r, double epsilon_m, std::vector<Neighbor>& out)
{
  const double reach = max_distance + epsilon_r;
  // Query a hair wider: squaring `reach` may round a point at distance exactly `reach` out.
  query.within_radius(reach * (1. + 1e-12), out);
  drop_closer_than(epsilon_m, out);
  // within_radius compares squared distances; (1.7) compares distances: |d - d_max| <= eps_r.
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](const Neighbor& n) { return std::sqrt(n.squared_distance) > reach; }),
            out.end());
}

// find_neighbors() for either kind of query.
template <typename Query>
void find_neighbors_of(const Query& query, const Neighborhood& definition, std::vector<Neighbor>& out)
{
  using Kind = Neighborhood::Kind;
  switch(definition.kind()) {
  case Kind::k_nearest:
    query.k_nearest(definition.k(), out);
    return;
  case Kind::radius:
    query.within_radius(definition.radius(), out);
    return;
  case Kind::k_nearest_in_radius: {
    query.k_nearest(definition.k(), out);
    const double squared_radius = definition.radius() * definition.radius();
    while(!out.empty() && out.back().squared_distance > squared_radius)
      out.pop_back();
    return;
  }
  case Kind::relaxed_k_nearest: {
    // Ask for one more than k, and more while points closer than ε_m take places among them.
    const std::size_t nb_others = query.nb_points() - 1;
    const std::size_t k = definition.k();
    std::size_t asked = k + 1;
    for(;;) {
      query.k_nearest(asked, out);
      const std::size_t nb_too_close =
        std::size_t(std::count_if(out.begin(), out.end(), [&](const Neighbor& n) {
          return n.squared_distance < definition.epsilon_m() * definition.epsilon_m();
        }));
      const std::size_t wanted = (std::min)(nb_others, k + 1 + nb_too_close);
      if(out.size() - nb_too_close >= k + 1 || wanted <= asked)
        break;
      asked = wanted;
    }
    drop_closer_than(definition.epsilon_m(), out);
    if(out.empty())
      return;
    const double farthest = std::sqrt(out[(std::min)(out.size(), k) - 1].squared_distance);
    const double reach = farthest + definition.epsilon_r();
    if(out.size() > k && std::sqrt(out.back().squared_distance) > reach) {
      // The list holds the nearest points up to one beyond `reach`, so it already holds every
      // point within `reach`: the radius query of relax() would return exactly its front. This
      // saves that query except at ties of the k-th distance (measured: 40 % of the time of
      // relaxed 12-NN on 10^6 points).
      while(std::sqrt(out.back().squared_distance) > reach)
        out.pop_back();
      return;
    }
    relax(query, farthest, definition.epsilon_r(), definition.epsilon_m(), out);
    return;
  }
  case Kind::relaxed_radius: {
    query.within_radius(definition.radius(), out);
    if(out.empty())
      return;
    const double farthest = std::sqrt(out.back().squared_distance);
    relax(query, farthest, definition.epsilon_r(), definition.epsilon_m(), out);
    return;
  }
  }
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Writes the neighbors of point `i` under `definition` into `out` (cleared first), sorted by
/// `closer()`.
///
/// \tparam NeighborSearch a neighbor search back end: `Kd_tree_search` (exact) or any class with
///         `size()`, `point(i)`, `spatial_order()`, `point_in_spatial_order(s)`,
///         `k_nearest(i, k, out)`, `within_radius(i, r, out)` and their by-position forms
///         `k_nearest_in_spatial_order(s, k, out)`, `within_radius_in_spatial_order(s, r, out)`,
///         with the conventions of `Neighborhood` and `Neighbor`.
///
/// Complexity: one or two back-end queries (the relaxed radius kind adds a radius query, the
/// relaxed k nearest one only where the k-th distance ties within ε_r, and it re-queries while
/// points closer than ε_m hide among the k nearest).
template <typename NeighborSearch>
void find_neighbors(const NeighborSearch& search, std::size_t i, const Neighborhood& definition,
                    std::vector<Neighbor>& out)
{
  static_assert(is_neighbor_search_v<NeighborSearch>, "NeighborSearch must model the NeighborSearch concept (see is_neighbor_search)");
  internal::find_neighbors_of(internal::Query_by_index<NeighborSearch>{search, i}, definition, out);
}

/// \cond SKIP_IN_MANUAL
namespace internal {
// The definition of point i: one for all points, or a callable giving each point its own (the
// per-point MLS radii of §7.3).
inline const Neighborhood& definition_of_point(const Neighborhood& definition, std::size_t) { return definition; }
template <typename DefinitionOf>
Neighborhood definition_of_point(const DefinitionOf& definition_of, std::size_t i) { return definition_of(i); }

// The loop of for_each_neighborhood(), with the point's position `s` in spatial_order() passed
// as well: outputs laid out in that order are then written without looking positions up.
// `definition` is a Neighborhood or a callable `Neighborhood(std::size_t i)`.
template <typename ConcurrencyTag, typename NeighborSearch, typename Definition, typename Body>
bool for_each_neighborhood_in_spatial_order(const NeighborSearch& search, const Definition& definition,
                                            Body&& body, const std::function<bool(double)>& callback)
{
  static_assert(is_neighbor_search_v<NeighborSearch>, "NeighborSearch must model the NeighborSearch concept (see is_neighbor_search)");
  const auto& order = search.spatial_order();
  return for_each_chunk<ConcurrencyTag>(
    search.size(),
    [&](std::size_t begin, std::size_t end) {
      std::vector<Neighbor> neighbors;
      for(std::size_t s = begin; s < end; ++s) {
        const std::size_t i = std::size_t(order[s]);
        find_neighbors_of(Query_by_position<NeighborSearch>{search, s}, definition_of_point(definition, i), neighbors);
        body(s, i, static_cast<const std::vector<Neighbor>&>(neighbors));
      }
    },
    callback);
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Calls `body(i, neighbors)` for every point `i` with its neighbors under `definition`, in the
/// back end's `spatial_order()`: the loop every per-point algorithm of the package runs.
///
/// With `CGAL::Parallel_tag` blocks of points run on TBB threads, so `body` may only write to
/// per-point outputs. `callback(fraction)` reports progress after each block; returning false
/// stops the loop (blocks already running finish). Returns false if cancelled.
template <typename ConcurrencyTag, typename NeighborSearch, typename Body>
bool for_each_neighborhood(const NeighborSearch& search, const Neighborhood& definition, Body&& body,
                           const std::function<bool(double)>& callback = {})
{
  return internal::for_each_neighborhood_in_spatial_order<ConcurrencyTag>(
    search, definition,
    [&](std::size_t, std::size_t i, const std::vector<Neighbor>& neighbors) { body(i, neighbors); }, callback);
}

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename Point_3>
std::array<double, 3> offset_of(const Point_3& pi, const Point_3& pj)
{
  return {CGAL::to_double(pj.x()) - CGAL::to_double(pi.x()), CGAL::to_double(pj.y()) - CGAL::to_double(pi.y()),
          CGAL::to_double(pj.z()) - CGAL::to_double(pi.z())};
}

// p_j - p_i in double precision: the local coordinates every per-point kernel works in.
template <typename NeighborSearch>
std::array<double, 3> offset(const NeighborSearch& search, std::size_t i, std::size_t j)
{
  return offset_of(search.point(i), search.point(j));
}

// The same for points given by their positions in spatial_order() (as `Neighbor::position`):
// reads stay in spatial order, with no index-to-position lookup.
template <typename NeighborSearch>
std::array<double, 3> offset_in_spatial_order(const NeighborSearch& search, std::size_t s_i, std::size_t s_j)
{
  return offset_of(search.point_in_spatial_order(s_i), search.point_in_spatial_order(s_j));
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// What `compute_neighborhoods()` stores besides the neighbors' indices.
enum class Neighbor_distances
{
  kept,   ///< each neighbor's squared distance too (8 more bytes per entry)
  dropped ///< indices only: for algorithms that read the graph alone, as VSA with uniform weights
};

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// The neighborhoods of all points, stored as compressed rows: for algorithms that reuse them
/// across iterations. `neighbors(i)` is the list of point `i` (input index), sorted by `closer()`.
///
/// Rows are laid out in the back end's `spatial_order()`, the order they are computed in, so
/// that writing them is sequential; loops that visit points in `order()` read them sequentially.
/// Lists of one size are one array; lists of varying sizes stay in the blocks of rows they were
/// computed in (no copy into one array: that copy doubled the peak memory and, at 10^7 points,
/// cost seconds of first-touch page faults).
class Neighborhoods
{
public:
  /// A contiguous list of neighbors.
  struct Range
  {
    const std::uint32_t* index_begin;
    const double* squared_distance_begin;
    std::size_t count;
    std::size_t size() const { return count; }       ///< number of neighbors
    bool empty() const { return count == 0; }        ///< whether there is none
    std::uint32_t index(std::size_t j) const { return index_begin[j]; } ///< j-th neighbor's index
    /// Its squared distance. \pre the lists were computed with `Neighbor_distances::kept`.
    double squared_distance(std::size_t j) const
    {
      CGAL_precondition(squared_distance_begin != nullptr);
      return squared_distance_begin[j];
    }
    const std::uint32_t* begin() const { return index_begin; }           ///< indices, iterable
    const std::uint32_t* end() const { return index_begin + count; }     ///< end of the indices
  };

  Neighborhoods() = default;

  std::size_t size() const { return m_row_of.size(); } ///< number of points
  bool empty() const { return size() == 0; } ///< true for a default-built or cancelled result
  std::size_t total_size() const { return m_offsets.empty() ? 0 : m_offsets.back(); } ///< sum of all list sizes
  /// Whether the squared distances were kept (`Neighbor_distances::kept`).
  bool has_squared_distances() const { return m_distances == Neighbor_distances::kept; }

  /// The neighbors of point `i` (input index).
  Range neighbors(std::size_t i) const
  {
    const std::size_t row = m_row_of[i];
    const Block& block = m_blocks[row / m_rows_per_block];
    const std::size_t b = m_offsets[row] - block.first_entry;
    const double* distances = has_squared_distances() ? block.squared_distances.data() + b : nullptr;
    return Range{block.indices.data() + b, distances, m_offsets[row + 1] - m_offsets[row]};
  }

  /// Where the list of point `i` starts in the concatenation of all lists, rows in `order()`:
  /// per-neighbor data (one value per entry, `total_size()` in all) is laid out by it.
  std::size_t first_entry(std::size_t i) const { return m_offsets[m_row_of[i]]; }

  /// Input indices in row order: visiting points in this order reads the lists sequentially.
  const std::vector<std::uint32_t>& order() const { return m_order; }

  /// \cond SKIP_IN_MANUAL
  // The lists of rows [b * m_rows_per_block, (b + 1) * m_rows_per_block) are in m_blocks[b],
  // from entry first_entry on.
  struct Block
  {
    std::size_t first_entry = 0;
    internal::Uninitialized_vector<std::uint32_t> indices;
    internal::Uninitialized_vector<double> squared_distances;
  };
  // All filled by the workers right after allocation (uninitialized: no serial zero fill).
  std::vector<std::uint32_t> m_order;                    // row -> input index
  internal::Uninitialized_vector<std::uint32_t> m_row_of; // input index -> row
  internal::Uninitialized_vector<std::size_t> m_offsets;  // row -> first entry, size() + 1 entries
  std::vector<Block> m_blocks;
  std::size_t m_rows_per_block = 1;
  Neighbor_distances m_distances = Neighbor_distances::kept;
  /// \endcond
};

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Computes the neighborhoods of all points of a back end under `definition`.
///
/// Points are processed in the back end's `spatial_order()`, so that consecutive queries touch
/// the same part of the tree. `callback(fraction)` is called after each block of points; if it
/// returns false the computation stops and an empty `Neighborhoods` is returned. With
/// `CGAL::Parallel_tag` the blocks run on TBB threads and the callback is called from them, one
/// call at a time. `distances = Neighbor_distances::dropped` keeps the indices only: 4 bytes per
/// entry instead of 12 (at 10^7 points and k = 10, 400 MB instead of 1.2 GB).
///
/// Complexity: n queries; O(n k log n) expected for the k-nearest kinds on a k-d tree.
template <typename ConcurrencyTag, typename NeighborSearch>
Neighborhoods compute_neighborhoods(const NeighborSearch& search, const Neighborhood& definition,
                                    const std::function<bool(double)>& callback = {},
                                    Neighbor_distances distances = Neighbor_distances::kept)
{
  static_assert(is_neighbor_search_v<NeighborSearch>, "NeighborSearch must model the NeighborSearch concept (see is_neighbor_search)");
  const std::size_t n = search.size();
  const bool keep_distances = distances == Neighbor_distances::kept;
  Neighborhoods result;
  result.m_distances = distances;
  result.m_order.resize(n);
  result.m_row_of.resize(n);
  result.m_offsets.resize(n + 1);
  const std::size_t fixed_size = definition.has_fixed_size() ? (std::min)(definition.k(), n - 1) : 0;
  // The set-up runs on the workers too: done on one thread it would be a serial part that
  // Amdahl charges to every parallel run.
  internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t row = begin; row < end; ++row) {
      const std::uint32_t i = search.spatial_order()[row];
      result.m_order[row] = i;
      result.m_row_of[i] = std::uint32_t(row);
      result.m_offsets[row + 1] = (row + 1) * fixed_size;
    }
  });
  result.m_offsets[0] = 0;

  if(definition.has_fixed_size()) {
    // Every list has min(k, n - 1) entries: one block, written in place, no second pass.
    const std::size_t k = fixed_size;
    result.m_rows_per_block = (std::max)(n, std::size_t(1));
    Neighborhoods::Block& block = result.m_blocks.emplace_back();
    block.indices.resize(n * k);
    if(keep_distances)
      block.squared_distances.resize(n * k);
    // Rows are in spatial order: row = s, no lookup of m_row_of (a cache miss per point).
    const bool complete = internal::for_each_neighborhood_in_spatial_order<ConcurrencyTag>(
      search, definition,
      [&](std::size_t row, std::size_t, const std::vector<Neighbor>& neighbors) {
        for(std::size_t j = 0; j < k; ++j)
          block.indices[row * k + j] = neighbors[j].index;
        if(keep_distances)
          for(std::size_t j = 0; j < k; ++j)
            block.squared_distances[row * k + j] = neighbors[j].squared_distance;
      },
      callback);
    // Not `complete ? result : Neighborhoods()`: a conditional expression copies `result`
    // (the whole lists, 1.2 GB at 10^7 points and k = 10), where a return statement moves it.
    if(!complete)
      return Neighborhoods();
    return result;
  }

  // Variable sizes: each block of rows keeps the lists it computed, indices and distances apart;
  // one prefix sum over the sizes then gives every row its place. Room for 16 neighbors per
  // point is reserved up front, which spares most of the regrowth, and a block that grew well
  // beyond its lists is trimmed at once, so that at most one block per thread holds slack.
  const std::size_t chunk = internal::default_chunk_size;
  result.m_rows_per_block = chunk;
  result.m_blocks.resize((n + chunk - 1) / chunk);
  const bool complete = internal::for_each_chunk<ConcurrencyTag>(
    n,
    [&](std::size_t begin, std::size_t end) {
      std::vector<Neighbor> neighbors;
      Neighborhoods::Block& block = result.m_blocks[begin / chunk];
      block.indices.reserve(16 * (end - begin));
      if(keep_distances)
        block.squared_distances.reserve(16 * (end - begin));
      for(std::size_t row = begin; row < end; ++row) {
        internal::find_neighbors_of(internal::Query_by_position<NeighborSearch>{search, row}, definition, neighbors);
        result.m_offsets[row + 1] = neighbors.size();
        for(const Neighbor& nb : neighbors)
          block.indices.push_back(nb.index);
        if(keep_distances)
          for(const Neighbor& nb : neighbors)
            block.squared_distances.push_back(nb.squared_distance);
      }
      if(4 * block.indices.capacity() > 5 * block.indices.size()) {
        block.indices.shrink_to_fit();
        block.squared_distances.shrink_to_fit();
      }
    },
    callback, chunk);
  if(!complete)
    return Neighborhoods();
  for(std::size_t row = 0; row < n; ++row)
    result.m_offsets[row + 1] += result.m_offsets[row];
  for(std::size_t b = 0; b < result.m_blocks.size(); ++b)
    result.m_blocks[b].first_entry = result.m_offsets[b * chunk];
  return result;
}

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// The mean spacing ℓ: the distance from each point to its `k` nearest neighbors, averaged over
/// the neighbors and then over all points. `k = 1` gives ℓ_nn, the mean 1-nearest-neighbor
/// distance the thesis measures noise in (§1.5.1); ch. 8 uses `k = 6` for ℓ_a.
///
/// Duplicates count with distance 0. Returns 0 for a single point. Throws
/// `std::invalid_argument` if `k == 0`.
template <typename ConcurrencyTag, typename NeighborSearch>
double compute_mean_spacing(const NeighborSearch& search, std::size_t k = 1)
{
  static_assert(is_neighbor_search_v<NeighborSearch>, "NeighborSearch must model the NeighborSearch concept (see is_neighbor_search)");
  internal::require(k >= 1, "k", ">= 1", k);
  const std::size_t n = search.size();
  if(n < 2)
    return 0.;
  std::vector<double> per_point(n, 0.);
  for_each_neighborhood<ConcurrencyTag>(search, Neighborhood::k_nearest(k),
                                        [&](std::size_t i, const std::vector<Neighbor>& neighbors) {
                                          double sum = 0.;
                                          for(const Neighbor& nb : neighbors)
                                            sum += std::sqrt(nb.squared_distance);
                                          per_point[i] = sum / double(neighbors.size());
                                        });
  double total = 0.;
  for(double d : per_point)
    total += d;
  return total / double(n);
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOODS_H
