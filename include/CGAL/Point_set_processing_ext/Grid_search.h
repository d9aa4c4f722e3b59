// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_GRID_SEARCH_H
#define CGAL_POINT_SET_PROCESSING_EXT_GRID_SEARCH_H

/// \file Grid_search.h
/// The neighborhood grid of ch. 3 as an approximate back end of the neighborhood layer.

#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtGrid
/// The neighborhood grid as a back end of the neighborhood layer: the same queries as
/// `Kd_tree_search`, answered approximately from the cells around a point's cell, so that
/// `find_neighbors()`, `compute_neighborhoods()` and the algorithms that take a search back end
/// run on grid neighborhoods.
///
/// - `k_nearest(i, k)`: the k closest points of the r-ring of i's cell (default r = 1, the
///   one-ring); while the ring holds fewer than min(k, n - 1) points, it grows by one cell.
/// - `within_radius(i, radius)`: the points of the r-ring within `radius`, without growing:
///   points beyond the ring are missed, by design of the structure.
///
/// Results are sorted by `closer()`. `spatial_order()` is the order of the cells.
///
/// \tparam GeomTraits a CGAL kernel with `Point_3`; coordinates are converted to `double`.
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Grid_search
{
public:
  using Geom_traits = GeomTraits;             ///< the kernel
  using Point_3 = typename GeomTraits::Point_3; ///< its point type

  /// Builds a stable grid of `points` (copied) with `method` (default the direct build of
  /// Theorem 3); queries look `ring` cells around (>= 1). Throws `std::invalid_argument` for
  /// fewer than two points, a non-finite coordinate, or `ring == 0`.
  template <typename ConcurrencyTag = CGAL::Sequential_tag>
  explicit Grid_search(const std::vector<Point_3>& points, std::size_t ring = 1,
                       Grid_build method = Grid_build::direct, ConcurrencyTag = ConcurrencyTag())
    : m_grid(to_arrays(points)), m_ring(ring)
  {
    m_one_ring = one_ring_offsets(m_grid.side());
    internal::require(ring >= 1, "ring", ">= 1", ring);
    m_grid.template build<ConcurrencyTag>(method);
    m_grid.release_work_space(); // built once: its work space would only hold memory
    // The points are stored in cell order, with their positions, so that a ring's cells along
    // axis 0 are adjacent in memory too.
    m_cell_entry.resize(m_grid.number_of_cells());
    for(std::size_t c = 0; c < m_grid.number_of_cells(); ++c) {
      const std::uint32_t p = m_grid.point_in(c);
      if(p < points.size()) {
        m_cell_entry[c] = Cell_entry{points[p], std::uint32_t(m_order.size()), p};
        m_order.push_back(p);
        m_order_cell.push_back(std::uint32_t(c));
      }
    }
  }

  std::size_t size() const { return m_order.size(); }                   ///< number of points
  const Point_3& point(std::size_t i) const { return m_cell_entry[m_grid.cell_of(i)].point; } ///< point i
  const std::vector<std::uint32_t>& spatial_order() const { return m_order; } ///< indices in cell order
  const Point_3& point_in_spatial_order(std::size_t s) const { return m_cell_entry[m_order_cell[s]].point; } ///< by position
  const Neighborhood_grid<3>& grid() const { return m_grid; }           ///< the stable grid
  std::size_t ring() const { return m_ring; }                           ///< the query ring r

  /// The approximate k nearest other points of point i (see the class).
  void k_nearest(std::size_t i, std::size_t k, std::vector<Neighbor>& out) const
  {
    k_nearest_in_cell(m_grid.cell_of(i), k, out);
  }
  /// `k_nearest()` of the point at position s of `spatial_order()`.
  void k_nearest_in_spatial_order(std::size_t s, std::size_t k, std::vector<Neighbor>& out) const
  {
    k_nearest_in_cell(m_order_cell[s], k, out);
  }
  /// The other points of the r-ring of point i within `radius` (see the class).
  void within_radius(std::size_t i, double radius, std::vector<Neighbor>& out) const
  {
    within_radius_in_cell(m_grid.cell_of(i), radius, out);
  }
  /// `within_radius()` of the point at position s of `spatial_order()`.
  void within_radius_in_spatial_order(std::size_t s, double radius, std::vector<Neighbor>& out) const
  {
    within_radius_in_cell(m_order_cell[s], radius, out);
  }

private:
  static std::vector<std::array<double, 3>> to_arrays(const std::vector<Point_3>& points)
  {
    std::vector<std::array<double, 3>> arrays;
    arrays.reserve(points.size());
    for(const Point_3& p : points)
      arrays.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    return arrays;
  }

  // The points of the ring of cell `center` within `radius` of its point, sorted by closer().
  void within_radius_in_cell(std::size_t center, double radius, std::vector<Neighbor>& out) const
  {
    out.clear();
    const Point_3& p = m_cell_entry[center].point;
    const double limit = radius * radius;
    m_grid.for_each_cell_in_ring(center, m_ring, [&](std::size_t c, std::uint32_t q) {
      const double d = CGAL::to_double(CGAL::squared_distance(p, m_cell_entry[c].point));
      if(d <= limit)
        out.push_back(Neighbor{q, m_cell_entry[c].position, d});
    });
    std::sort(out.begin(), out.end(), closer);
  }

  // The k nearest of the point in cell `center`, widening the ring while it holds fewer than
  // min(k, N - 1) points.
  void k_nearest_in_cell(std::size_t center, std::size_t k, std::vector<Neighbor>& out) const
  {
    const std::size_t wanted = (std::min)(k, size() - 1);
    out.clear();
    for(std::size_t r = m_ring; out.size() < wanted && r <= m_grid.side(); ++r)
      nearest_in_ring(center, r, wanted, out);
  }

  // The `wanted` points of the r-ring of cell `center` closest to its point, nearest first by
  // `closer()`: each candidate is inserted into the sorted list, which keeps at most `wanted`.
  // The one-ring of a cell off the grid's faces is visited by fixed offsets, nearest cells
  // first (fewer insertions); the result does not depend on the order of the visit.
  void nearest_in_ring(std::size_t center, std::size_t r, std::size_t wanted, std::vector<Neighbor>& out) const
  {
    out.clear();
    const Point_3& p = m_cell_entry[center].point;
    const auto offer = [&](std::size_t c, std::uint32_t q) {
      const Neighbor candidate{q, m_cell_entry[c].position,
                               CGAL::to_double(CGAL::squared_distance(p, m_cell_entry[c].point))};
      if(out.size() == wanted && !closer(candidate, out.back()))
        return;
      if(out.size() < wanted)
        out.push_back(candidate);
      std::size_t j = out.size() - 1;
      for(; j > 0 && closer(candidate, out[j - 1]); --j)
        out[j] = out[j - 1];
      out[j] = candidate;
    };
    const std::size_t n = m_grid.side();
    const std::size_t c0 = center % n, c1 = (center / n) % n, c2 = center / (n * n);
    if(r == 1 && c0 > 0 && c1 > 0 && c2 > 0 && c0 + 1 < n && c1 + 1 < n && c2 + 1 < n) {
      for(const std::ptrdiff_t offset : m_one_ring) {
        const std::size_t c = std::size_t(std::ptrdiff_t(center) + offset);
        const std::uint32_t q = m_cell_entry[c].index;
        if(q < size())
          offer(c, q);
      }
      return;
    }
    m_grid.for_each_cell_in_ring(center, r, offer);
  }

  // The 26 cell offsets of the one-ring, by grid distance: 6 faces, 12 edges, 8 corners.
  static std::array<std::ptrdiff_t, 26> one_ring_offsets(std::size_t side)
  {
    std::array<std::ptrdiff_t, 26> offsets;
    std::size_t next = 0;
    for(int distance = 1; distance <= 3; ++distance)
      for(int z = -1; z <= 1; ++z)
        for(int y = -1; y <= 1; ++y)
          for(int x = -1; x <= 1; ++x)
            if(std::abs(x) + std::abs(y) + std::abs(z) == distance)
              offsets[next++] = x + std::ptrdiff_t(side) * (y + std::ptrdiff_t(side) * z);
    return offsets;
  }

  // A cell's point, its position in spatial_order() and its index (auxiliary cells: an index
  // of at least size(), so that the one-ring loop reads this array only).
  struct Cell_entry
  {
    Point_3 point;
    std::uint32_t position = 0;
    std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
  };

  Neighborhood_grid<3> m_grid;
  std::size_t m_ring;
  std::array<std::ptrdiff_t, 26> m_one_ring;
  std::vector<Cell_entry> m_cell_entry;        // by cell
  std::vector<std::uint32_t> m_order, m_order_cell; // by position in spatial_order(): point, cell
};

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_GRID_SEARCH_H
