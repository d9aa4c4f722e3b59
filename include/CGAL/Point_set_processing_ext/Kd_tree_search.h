// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_KD_TREE_SEARCH_H
#define CGAL_POINT_SET_PROCESSING_EXT_KD_TREE_SEARCH_H

/// \file Kd_tree_search.h
/// The exact neighbor search back end: CGAL's `Kd_tree` over the points in Morton order (ch. 2).

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/spatial_order.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/iterator/counting_iterator.hpp>

#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// How a `Kd_tree_search` lays its points out in memory.
enum class Point_layout
{
  /// Sorted along the Morton curve at construction: the default, for points in any order.
  spatial_order,
  /// Kept in the order given, for points the caller has already numbered spatially (the
  /// algorithms that renumber their points for their own loops): the search skips a sort that
  /// would leave them in place, and its `spatial_order()` is the identity. Queries answer the
  /// same either way; only their speed depends on the layout.
  as_given
};

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Exact k-nearest and radius queries over a fixed point set: the package's default back end of
/// the neighborhood layer, used by every algorithm through `find_neighbors()` and
/// `compute_neighborhoods()`.
///
/// Build once, query many times. At construction the points are copied into Morton (Z-curve)
/// order and CGAL's `Kd_tree` (sliding-midpoint splitter) is built over their
/// positions in that order, through `Search_traits_adapter`. The tree does not cache coordinates
/// in its leaves: with spatially ordered points a leaf's points are already close in memory, and
/// the cache doubled the build time without making queries measurably faster.
/// Memory order matters more than the tree: neighbors of neighbors sit in the same cache lines,
/// and `spatial_order()` lets batch queries visit points the same way.
///
/// All queries identify points by their index in the input range and return neighbors sorted by
/// `closer()` (distance, then index), so that results do not depend on the tree's tie breaking.
///
/// \tparam GeomTraits a CGAL kernel with `Point_3`; coordinates are converted to `double`.
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Kd_tree_search
{
public:
  using Geom_traits = GeomTraits;
  using Point_3 = typename GeomTraits::Point_3;

  /// \cond SKIP_IN_MANUAL
  using Point_map = typename CGAL::Pointer_property_map<Point_3>::const_type;
  using Base_traits = CGAL::Search_traits_3<GeomTraits>;
  using Traits = CGAL::Search_traits_adapter<std::uint32_t, Point_map, Base_traits>;
  using Splitter = CGAL::Sliding_midpoint<Traits>;
  using Tree = CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_false>;
  using Distance = CGAL::Distance_adapter<std::uint32_t, Point_map, CGAL::Euclidean_distance<Base_traits>>;
  using K_search = CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree>;
  using Sphere = CGAL::Fuzzy_sphere<Traits>;
  /// \endcond

  /// Builds the search over `points` (copied), laid out by `layout`. Throws
  /// `Invalid_input_data` (a `std::invalid_argument`) if `points` is empty, holds more than
  /// 2^32 - 1 points or a non-finite coordinate, `std::invalid_argument` if `bucket_size == 0`. With `CGAL::Parallel_tag` the sort and the
  /// tree are built on TBB threads. `points` may have any allocator. As in every constructor of
  /// the package, the concurrency tag comes last.
  template <typename ConcurrencyTag = CGAL::Sequential_tag, typename Allocator = std::allocator<Point_3>>
  explicit Kd_tree_search(const std::vector<Point_3, Allocator>& points,
                          unsigned int bucket_size = defaults::bucket_size,
                          Point_layout layout = Point_layout::spatial_order,
                          ConcurrencyTag = ConcurrencyTag())
  {
    internal::require_data(!points.empty(), "points", "non-empty", "an empty range");
    internal::require_data(points.size() < std::numeric_limits<std::uint32_t>::max(), "points",
                      "fewer than 2^32 - 1 points", points.size());
    internal::require(bucket_size >= 1, "bucket_size", ">= 1", bucket_size);
    for(std::size_t i = 0; i < points.size(); ++i)
      internal::require_finite_point(points[i], i);

    const std::size_t n = points.size();
    if(layout == Point_layout::spatial_order)
      m_order = internal::spatial_order<ConcurrencyTag>(points);
    else {
      m_order.resize(n);
      std::iota(m_order.begin(), m_order.end(), std::uint32_t(0));
    }
    m_sorted_points.resize(n);
    internal::permute<ConcurrencyTag>(points, m_order, m_sorted_points.data());
    m_position.resize(n);
    internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
      for(std::size_t s = begin; s < end; ++s)
        m_position[m_order[s]] = std::uint32_t(s);
    });

    // The tree's keys are the positions 0..n-1 in spatial order.
    m_tree = std::make_unique<Tree>(boost::counting_iterator<std::uint32_t>(0),
                                    boost::counting_iterator<std::uint32_t>(std::uint32_t(n)), Splitter(bucket_size),
                                    Traits(Point_map(std::as_const(m_sorted_points).data())));
#ifdef CGAL_POINT_SET_PROCESSING_EXT_STD_THREADS
    m_tree->template build<CGAL::Sequential_tag>(); // the TSan build checks the package's threads, not CGAL's
#else
    m_tree->template build<ConcurrencyTag>();
#endif
  }

  Kd_tree_search(Kd_tree_search&&) = default;            ///< movable (the tree stays valid)
  Kd_tree_search& operator=(Kd_tree_search&&) = default; ///< movable
  Kd_tree_search(const Kd_tree_search&) = delete;        ///< the tree points into this object

  std::size_t size() const { return m_sorted_points.size(); } ///< number of points

  /// Point `i` (index in the input range).
  const Point_3& point(std::size_t i) const { return m_sorted_points[m_position[i]]; }

  /// Input indices in spatial (Morton) order: batch queries in this order are cache friendly.
  const std::vector<std::uint32_t>& spatial_order() const { return m_order; }

  /// The point at position `s` of `spatial_order()`: `point(spatial_order()[s])`, read without
  /// the lookup (neighbors carry their position, `Neighbor::position`).
  const Point_3& point_in_spatial_order(std::size_t s) const { return m_sorted_points[s]; }

  /// The `k` nearest other points of point `i` (1.1), sorted by `closer()`; min(k, n-1) of them.
  /// Among points tied at the k-th distance the smallest indices are taken.
  void k_nearest(std::size_t i, std::size_t k, std::vector<Neighbor>& out) const
  {
    k_nearest_impl(m_sorted_points[m_position[i]], m_position[i], k, out);
  }

  /// `k_nearest()` of the point at position `s` of `spatial_order()`: batch loops visit points
  /// in that order, and this form spares them the lookup of each index's position.
  void k_nearest_in_spatial_order(std::size_t s, std::size_t k, std::vector<Neighbor>& out) const
  {
    k_nearest_impl(m_sorted_points[s], std::uint32_t(s), k, out);
  }

  /// The `k` nearest points of an arbitrary query point (none excluded), sorted by `closer()`.
  void k_nearest(const Point_3& query, std::size_t k, std::vector<Neighbor>& out) const
  {
    k_nearest_impl(query, no_exclusion, k, out);
  }

  /// All other points at distance <= `radius` of point `i` (1.4), sorted by `closer()`.
  void within_radius(std::size_t i, double radius, std::vector<Neighbor>& out) const
  {
    within_radius_impl(m_sorted_points[m_position[i]], m_position[i], radius * radius, out);
  }

  /// `within_radius()` of the point at position `s` of `spatial_order()`.
  void within_radius_in_spatial_order(std::size_t s, double radius, std::vector<Neighbor>& out) const
  {
    within_radius_impl(m_sorted_points[s], std::uint32_t(s), radius * radius, out);
  }

  /// All points at distance <= `radius` of an arbitrary query point, sorted by `closer()`.
  void within_radius(const Point_3& query, double radius, std::vector<Neighbor>& out) const
  {
    within_radius_impl(query, no_exclusion, radius * radius, out);
  }

  /// The underlying CGAL tree (keys are positions in spatial order), for studies.
  const Tree& tree() const { return *m_tree; }

private:
  static constexpr std::uint32_t no_exclusion = std::numeric_limits<std::uint32_t>::max();

  double squared_distance(const Point_3& q, std::uint32_t position) const
  {
    const Point_3& p = m_sorted_points[position];
    const double dx = CGAL::to_double(p.x()) - CGAL::to_double(q.x());
    const double dy = CGAL::to_double(p.y()) - CGAL::to_double(q.y());
    const double dz = CGAL::to_double(p.z()) - CGAL::to_double(q.z());
    return dx * dx + dy * dy + dz * dz;
  }

  // A relative bound on the rounding of CGAL's incremental box distances (a few ulps per level
  // of the tree): far above it, and far below any distance gap that matters.
  static constexpr double boundary_rounding = 1e-12;

  // Both queries map tree keys (spatial positions) to input indices before sorting, so that
  // ties are broken by input index.
  void k_nearest_impl(const Point_3& query, std::uint32_t excluded, std::size_t k,
                      std::vector<Neighbor>& out) const
  {
    out.clear();
    const std::size_t n = size();
    k = (std::min)(k, n - (excluded == no_exclusion ? 0 : 1));
    if(k == 0)
      return;
    // One more than needed (plus the excluded point): if the (k+1)-th is strictly farther than
    // the k-th, the k nearest are unique; otherwise ties at the k-th distance are settled below.
    const std::size_t asked = (std::min)(n, k + 1 + (excluded == no_exclusion ? 0 : 1));
    K_search search(*m_tree, query, unsigned(asked), 0., true,
                    Distance(m_tree->traits().point_property_map()));
    // CGAL's transformed distance is the squared distance summed in the same order as ours.
    for(auto it = search.begin(); it != search.end(); ++it)
      if(it->first != excluded)
        out.push_back(Neighbor{m_order[it->first], it->first, it->second});
    sort_nearly_sorted(out); // already by distance: only ties move
    // CGAL's search skips a node when its distance to the node's box, updated incrementally and
    // rounded, reaches the worst candidate's: it can miss a point within rounding of that worst,
    // the (k+1)-th (measured on a quantized scan: a point tied with the k-th missed, one an ulp
    // farther returned, so the result depended on the tree). Unless the (k+1)-th is clearly
    // farther than the k-th, the k nearest are settled by the exact ball test, and the sort
    // keeps the smallest indices among ties.
    if(out.size() > k && out[k].squared_distance * (1. - boundary_rounding) <= out[k - 1].squared_distance) {
      // Both distances are summed the same way, so the ball holds at least k points; the check
      // guards against a compiler that contracts one of the two sums differently.
      thread_local std::vector<Neighbor> tied;
      within_radius_impl(query, excluded, out[k - 1].squared_distance, tied);
      if(tied.size() >= k)
        out.swap(tied);
    }
    out.resize((std::min)(out.size(), k));
  }

  // Takes the squared radius: going through a square root would round tied points out.
  void within_radius_impl(const Point_3& query, std::uint32_t excluded, double squared_radius,
                          std::vector<Neighbor>& out) const
  {
    out.clear();
    // The tree tests a slightly larger ball; the exact closed-ball test on squared distances is
    // done here, so that every query agrees on points at distance exactly the radius.
    // (With cached points CGAL tests leaf points with a strict `<`: the margin keeps either tree
    // type right, and 1e-150 keeps the squared radius of a zero radius positive.)
    const double search_radius = std::sqrt(squared_radius) * (1. + 1e-12) + 1e-150;
    std::vector<std::uint32_t>& found = scratch();
    found.clear();
    m_tree->search(std::back_inserter(found), Sphere(query, search_radius, 0., m_tree->traits()));
    for(std::uint32_t position : found) {
      if(position == excluded)
        continue;
      const double d2 = squared_distance(query, position);
      if(d2 <= squared_radius)
        out.push_back(Neighbor{m_order[position], position, d2});
    }
    std::sort(out.begin(), out.end(), closer);
  }

  // Insertion sort by closer(): linear on the distance-sorted lists the tree returns.
  static void sort_nearly_sorted(std::vector<Neighbor>& list)
  {
    for(std::size_t j = 1; j < list.size(); ++j) {
      const Neighbor moving = list[j];
      std::size_t k = j;
      for(; k > 0 && closer(moving, list[k - 1]); --k)
        list[k] = list[k - 1];
      list[k] = moving;
    }
  }

  // Per-thread buffer of the radius query: no allocation per query once warm.
  static std::vector<std::uint32_t>& scratch()
  {
    thread_local std::vector<std::uint32_t> buffer;
    return buffer;
  }

  // Filled by the workers right after allocation: uninitialized, so that with Parallel_tag no
  // thread zero-fills them first (a serial part of every parallel build).
  internal::Uninitialized_vector<Point_3> m_sorted_points; // points in spatial order
  std::vector<std::uint32_t> m_order;                      // spatial position -> input index
  internal::Uninitialized_vector<std::uint32_t> m_position; // input index -> spatial position
  std::unique_ptr<Tree> m_tree;
};

/// \ingroup PkgPointSetProcessingExtNeighborhoods
/// Builds a `Kd_tree_search` over the points of a range (copied through `point_map`), e.g. a
/// `CGAL::Point_set_3`: indices of the search are positions in the range.
///
/// \param points the range; not modified
/// \param np `point_map` (default: `points.point_map()` for `Point_set_3`, else identity),
///        `geom_traits`. With `CGAL::Parallel_tag` the search is built on TBB threads.
/// \throws std::invalid_argument as the constructor of `Kd_tree_search`.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
auto make_kd_tree_search(const PointRange& points, const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<typename Kernel::Point_3> positions;
  positions.reserve(points.size());
  for(const auto& item : points)
    positions.push_back(get(point_map, item));
  return Kd_tree_search<Kernel>(positions, defaults::bucket_size, Point_layout::spatial_order, ConcurrencyTag());
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_KD_TREE_SEARCH_H
