// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOOD_GRID_H
#define CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOOD_GRID_H

/// \file Neighborhood_grid.h
/// The neighborhood grid of Joselli et al. (thesis ch. 3): N points of R^d stored in a
/// d-dimensional grid of side n = ⌈N^{1/d}⌉ that is sorted along every grid axis, its four
/// building algorithms, and approximate nearest neighbors from the cells around a point's cell.

#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtGrid
/// The building algorithms of §3.1.3 and §3.5.2 (Fig. 3.17 (a)-(d)).
enum class Grid_build
{
  /// (a) Theorem 3 in d dimensions: sort all points along axis 0, cut into n slabs, sort each
  /// slab along axis 1, cut again, ... Θ(N log N); ignores the current placement.
  direct,
  /// (b) Algorithm 3: sort every line along axis 0, then every line along axis 1, ..., until a
  /// round changes nothing.
  iterative_sort,
  /// (c) Malheiros-Walter: one odd-even transposition step per axis and parity (2d phases per
  /// round), until a round changes nothing.
  odd_even_steps,
  /// (d) repeatedly exchange the neighboring pair of cells (along one axis) whose exchange
  /// raises the energy (3.4) most, until no exchange raises it; then (b) settles ties.
  largest_gain_exchange
};

/// \ingroup PkgPointSetProcessingExtGrid
/// A neighborhood grid of points in R^D (thesis §3.1.2, §3.5.1).
///
/// The N points fill the n^D cells of a grid of side n = ⌈N^{1/D}⌉; the n^D - N remaining
/// cells hold auxiliary points that compare greater than every point along every axis (the
/// thesis's (x_max + 1, y_max + 1), §3.5.1), so a stable grid keeps them at the far ends, and
/// queries never return them. Along grid axis ℓ points are compared by the cyclic
/// lexicographic order (3.3) that starts at coordinate ℓ, ties between equal points broken by
/// index. A placement is stable (Definition 3) when every line along every axis is sorted.
///
/// Cells are numbered c = c_0 + n c_1 + n^2 c_2 + ..., c_ℓ ∈ [0, n) the cell's coordinate
/// along grid axis ℓ.
template <int D>
class Neighborhood_grid
{
  static_assert(D >= 1, "a grid has at least one axis");

public:
  using Point = std::array<double, D>; ///< a point of R^D

  /// Stores `points` (at least 2, finite coordinates) in cell order: point i in cell i, the
  /// auxiliary points after them. Not stable yet: call `build()`. Throws
  /// `std::invalid_argument` (naming `points`) otherwise.
  explicit Neighborhood_grid(std::vector<Point> points) : m_points(std::move(points)) { initialize(); }

  /// The same from rows of coordinates; throws `std::invalid_argument` also if a row does not
  /// have D coordinates.
  explicit Neighborhood_grid(const std::vector<std::vector<double>>& rows)
  {
    for(std::size_t i = 0; i < rows.size(); ++i) {
      internal::require(rows[i].size() == std::size_t(D), "points", "rows of D coordinates", rows[i].size());
      Point p;
      std::copy(rows[i].begin(), rows[i].end(), p.begin());
      m_points.push_back(p);
    }
    initialize();
  }

  std::size_t size() const { return m_count; }                   ///< N, the points
  std::size_t side() const { return m_side; }                    ///< n
  std::size_t number_of_cells() const { return m_cell.size(); }  ///< n^D
  const Point& point(std::size_t i) const { return m_points[i]; } ///< point i
  /// The point in cell c: an index below `size()`, or `size()` and above for an auxiliary point.
  std::uint32_t point_in(std::size_t c) const { return m_cell[c]; }
  /// The cell of point i.
  std::size_t cell_of(std::size_t i) const { return m_cell_of[i]; }
  /// The coordinates (c_0, ..., c_{D-1}) of cell c.
  std::array<std::size_t, D> cell_coordinates(std::size_t c) const
  {
    std::array<std::size_t, D> coordinates;
    for(int l = 0; l < D; ++l) {
      coordinates[std::size_t(l)] = c % m_side;
      c /= m_side;
    }
    return coordinates;
  }

  /// Whether point a precedes point b along grid axis `axis`: (3.3), the coordinates compared
  /// from `axis` on, cyclically, then the indices. Auxiliary points follow all points.
  bool precedes(int axis, std::uint32_t a, std::uint32_t b) const
  {
    const bool a_aux = a >= m_count, b_aux = b >= m_count;
    if(a_aux || b_aux)
      return a_aux == b_aux ? a < b : b_aux;
    const Point &p = m_points[a], &q = m_points[b];
    for(int k = 0; k < D; ++k) {
      const std::size_t c = std::size_t((axis + k) % D);
      if(p[c] != q[c])
        return p[c] < q[c];
    }
    return a < b;
  }

  /// Places the points in a uniformly random order (`std::mt19937_64` seeded with `seed`).
  void place_randomly(std::uint64_t seed)
  {
    std::mt19937_64 random(seed);
    std::iota(m_cell.begin(), m_cell.end(), 0u);
    for(std::size_t i = m_cell.size(); i > 1; --i) // Fisher-Yates
      std::swap(m_cell[i - 1], m_cell[std::size_t(random() % i)]);
    update_cell_of();
  }

  /// Places the points as given: `cells[c]` is the point (or auxiliary index) of cell c, a
  /// permutation of [0, n^D). Throws `std::invalid_argument` otherwise.
  void set_placement(const std::vector<std::uint32_t>& cells)
  {
    internal::require(cells.size() == m_cell.size(), "cells", "one entry per cell", cells.size());
    std::vector<char> seen(cells.size(), 0);
    for(std::uint32_t p : cells) {
      internal::require(p < cells.size() && !seen[p], "cells", "a permutation of the cells", p);
      seen[p] = 1;
    }
    m_cell = cells;
    update_cell_of();
  }

  /// Moves the points (the same number, finite) and keeps their cells: then `build()` with
  /// (b), (c) or (d) re-stabilizes from the previous placement, which after a small motion is
  /// nearly sorted. Throws `std::invalid_argument` if the count differs or a coordinate is not
  /// finite (the grid is left unchanged).
  void update_points(const std::vector<Point>& points)
  {
    internal::require(points.size() == m_count, "points", "as many as the grid holds", points.size());
    check_finite(points);
    m_points = points;
  }

  /// Makes the placement stable with `method`; returns the work done: 1 for (a), the rounds for
  /// (b) and (c) (the last one changes nothing), the exchanges for (d). `after_step`, if set, is
  /// called after every change of (b)-(d): a line sorted, a pair exchanged (with `cell_of()`
  /// not yet updated; `energy()` and `point_in()` are current).
  std::size_t build(Grid_build method, const std::function<void()>& after_step = {})
  {
    m_after_step = after_step;
    std::size_t work = 0;
    switch(method) {
    case Grid_build::direct: build_direct(); work = 1; break;
    case Grid_build::iterative_sort: work = sort_until_stable(false); break;
    case Grid_build::odd_even_steps: work = sort_until_stable(true); break;
    case Grid_build::largest_gain_exchange: work = exchange_until_stable(); break;
    }
    m_after_step = nullptr;
    return work;
  }

  /// Definition 3 in D dimensions: every pair of consecutive cells along every axis in order.
  bool is_stable() const
  {
    for(std::size_t c = 0; c < m_cell.size(); ++c)
      for(int l = 0; l < D; ++l)
        if(has_next(c, l) && !precedes(l, m_cell[c], m_cell[c + m_stride[std::size_t(l)]]))
          return false;
    return true;
  }

  /// The energy (3.4) in D dimensions: Σ over cells of Σ_ℓ (c_ℓ + 1) x_ℓ, x the coordinates of
  /// the cell's point (an auxiliary point's are the largest coordinates plus 1, §3.5.1). The
  /// thesis prints Σ i p^1 + j p^2 with i the row and j the column, but Definition 3 sorts x
  /// along the rows (over columns j) and y along the columns (over rows i): sorting a row raises
  /// Σ j x, not Σ i x, so the pairing used here is column with x and row with y, the one
  /// Theorem 10's argument needs.
  double energy() const
  {
    double e = 0.;
    for(std::size_t c = 0; c < m_cell.size(); ++c) {
      const auto coordinates = cell_coordinates(c);
      for(int l = 0; l < D; ++l)
        e += double(coordinates[std::size_t(l)] + 1) * coordinate(m_cell[c], l);
    }
    return e;
  }

  /// The points (never auxiliary ones, never i itself) in the cells within grid distance r of
  /// i's cell (|c_ℓ - c'_ℓ| <= r on every axis: r = 1 is the one-ring of 3^D - 1 cells).
  std::vector<std::uint32_t> ring(std::size_t i, std::size_t r) const
  {
    std::vector<std::uint32_t> found;
    const auto center = cell_coordinates(m_cell_of[i]);
    std::array<std::size_t, D> low, high, at;
    for(std::size_t l = 0; l < std::size_t(D); ++l) {
      low[l] = center[l] >= r ? center[l] - r : 0;
      high[l] = (std::min)(m_side - 1, center[l] + r);
    }
    at = low;
    while(true) {
      std::size_t c = 0;
      for(std::size_t l = 0; l < std::size_t(D); ++l)
        c += at[l] * m_stride[l];
      const std::uint32_t p = m_cell[c];
      if(p < m_count && p != i)
        found.push_back(p);
      std::size_t l = 0; // odometer over the box
      while(l < std::size_t(D) && at[l] == high[l]) {
        at[l] = low[l];
        ++l;
      }
      if(l == std::size_t(D))
        break;
      ++at[l];
    }
    return found;
  }

  /// The approximate k nearest neighbors of point i: the k points of its r-ring closest to it
  /// (fewer if the ring holds fewer), as (index, squared distance), nearest first, ties by index.
  std::vector<std::pair<std::uint32_t, double>> approximate_k_nearest(std::size_t i, std::size_t k,
                                                                      std::size_t r = 1) const
  {
    std::vector<std::pair<std::uint32_t, double>> candidates;
    for(std::uint32_t q : ring(i, r))
      candidates.emplace_back(q, squared_distance(i, q));
    const auto closer = [](const auto& a, const auto& b) { return std::tie(a.second, a.first) < std::tie(b.second, b.first); };
    const std::size_t kept = (std::min)(k, candidates.size());
    std::partial_sort(candidates.begin(), candidates.begin() + std::ptrdiff_t(kept), candidates.end(), closer);
    candidates.resize(kept);
    return candidates;
  }

  /// The squared Euclidean distance of points a and b.
  double squared_distance(std::size_t a, std::size_t b) const
  {
    double s = 0.;
    for(int l = 0; l < D; ++l) {
      const double d = m_points[a][std::size_t(l)] - m_points[b][std::size_t(l)];
      s += d * d;
    }
    return s;
  }

private:
  void initialize()
  {
    m_count = m_points.size();
    internal::require(m_count >= 2, "points", "at least 2", m_count);
    internal::require(m_count < std::numeric_limits<std::uint32_t>::max() / 2, "points", "fewer than 2^31", m_count);
    check_finite(m_points);
    // n = ⌈N^{1/D}⌉, corrected for the rounding of pow.
    std::size_t n = std::size_t(std::llround(std::pow(double(m_count), 1. / D)));
    const auto cells = [](std::size_t side) {
      std::size_t c = 1;
      for(int l = 0; l < D; ++l)
        c *= side;
      return c;
    };
    while(n > 1 && cells(n - 1) >= m_count)
      --n;
    while(cells(n) < m_count)
      ++n;
    m_side = n;
    for(std::size_t l = 0, s = 1; l < std::size_t(D); ++l, s *= n)
      m_stride[l] = s;
    m_cell.resize(cells(n));
    std::iota(m_cell.begin(), m_cell.end(), 0u);
    for(int l = 0; l < D; ++l) {
      double top = -std::numeric_limits<double>::infinity();
      for(const Point& p : m_points)
        top = (std::max)(top, p[std::size_t(l)]);
      m_auxiliary_coordinate[std::size_t(l)] = top + 1.;
    }
    update_cell_of();
  }

  static void check_finite(const std::vector<Point>& points)
  {
    for(std::size_t i = 0; i < points.size(); ++i)
      for(double x : points[i])
        if(!std::isfinite(x))
          internal::throw_invalid_parameter("points", "finite coordinates", i);
  }

  void update_cell_of()
  {
    m_cell_of.resize(m_count);
    for(std::size_t c = 0; c < m_cell.size(); ++c)
      if(m_cell[c] < m_count)
        m_cell_of[m_cell[c]] = c;
  }

  void notify() const
  {
    if(m_after_step)
      m_after_step();
  }

  double coordinate(std::uint32_t p, int l) const
  {
    return p < m_count ? m_points[p][std::size_t(l)] : m_auxiliary_coordinate[std::size_t(l)];
  }

  bool has_next(std::size_t c, int l) const { return (c / m_stride[std::size_t(l)]) % m_side + 1 < m_side; }

  // (a): the slab recursion of Theorem 3, over all n^D entries, auxiliary ones included (they
  // sort last along every axis, so they end in the last slabs, as §3.5.1 asks).
  void build_direct()
  {
    std::vector<std::uint32_t> order(m_cell.size());
    std::iota(order.begin(), order.end(), 0u);
    // Slab of axis ℓ: n^{D-ℓ} entries, cut into n slabs of n^{D-ℓ-1} along axis ℓ.
    std::size_t slab = m_cell.size();
    for(int l = 0; l < D; ++l) {
      for(std::size_t begin = 0; begin < order.size(); begin += slab)
        std::sort(order.begin() + std::ptrdiff_t(begin), order.begin() + std::ptrdiff_t(begin + slab),
                  [&](std::uint32_t a, std::uint32_t b) { return precedes(l, a, b); });
      slab /= m_side;
    }
    // Entry e of `order` lies in slab e / n^{D-1} of axis 0, in sub-slab (e / n^{D-2}) mod n of
    // axis 1, ...: written in base n, its most significant digit is c_0, its least c_{D-1}.
    for(std::size_t e = 0; e < order.size(); ++e) {
      std::size_t rest = e, c = 0;
      for(int l = D - 1; l >= 0; --l) { // least significant digit: axis D-1
        c += (rest % m_side) * m_stride[std::size_t(l)];
        rest /= m_side;
      }
      m_cell[c] = order[e];
    }
    update_cell_of();
  }

  // Sorts the line through cell `first` along axis l (full sort); returns whether it changed.
  bool sort_line(std::size_t first, int l, std::vector<std::uint32_t>& line)
  {
    const std::size_t stride = m_stride[std::size_t(l)];
    line.clear();
    for(std::size_t k = 0; k < m_side; ++k)
      line.push_back(m_cell[first + k * stride]);
    if(std::is_sorted(line.begin(), line.end(), [&](std::uint32_t a, std::uint32_t b) { return precedes(l, a, b); }))
      return false;
    std::sort(line.begin(), line.end(), [&](std::uint32_t a, std::uint32_t b) { return precedes(l, a, b); });
    for(std::size_t k = 0; k < m_side; ++k)
      m_cell[first + k * stride] = line[k];
    notify();
    return true;
  }

  // (b) or (c) until a round changes nothing; returns the rounds.
  std::size_t sort_until_stable(bool odd_even)
  {
    std::vector<std::uint32_t> line;
    std::size_t rounds = 0;
    bool changed = true;
    while(changed) {
      changed = false;
      ++rounds;
      for(int l = 0; l < D; ++l) {
        const std::size_t stride = m_stride[std::size_t(l)];
        if(!odd_even) {
          for(std::size_t c = 0; c < m_cell.size(); ++c)
            if((c / stride) % m_side == 0)
              changed = sort_line(c, l, line) || changed;
          continue;
        }
        for(std::size_t parity = 0; parity < 2; ++parity)
          for(std::size_t c = 0; c < m_cell.size(); ++c) {
            const std::size_t position = (c / stride) % m_side;
            if(position % 2 == parity && position + 1 < m_side && !precedes(l, m_cell[c], m_cell[c + stride])) {
              std::swap(m_cell[c], m_cell[c + stride]);
              changed = true;
              notify();
            }
          }
      }
    }
    update_cell_of();
    return rounds;
  }

  // The energy gain of exchanging cell c with its next cell along axis l: (x_l(p) - x_l(q)) for
  // p in c and q next to it (the other terms of (3.4) do not change).
  double exchange_gain(std::size_t c, int l) const
  {
    return coordinate(m_cell[c], l) - coordinate(m_cell[c + m_stride[std::size_t(l)]], l);
  }

  // (d): a lazy max-heap of the gains of neighboring pairs; after an exchange, the pairs that
  // involve the two cells get their new gains. Ends when no exchange raises the energy; pairs
  // out of order with equal coordinates (gain 0) are then sorted by (b).
  std::size_t exchange_until_stable()
  {
    using Entry = std::tuple<double, std::size_t, int>; // gain, cell, axis
    std::priority_queue<Entry> heap;
    const auto offer = [&](std::size_t c, int l) {
      if(has_next(c, l)) {
        const double gain = exchange_gain(c, l);
        if(gain > 0.)
          heap.emplace(gain, c, l);
      }
    };
    for(std::size_t c = 0; c < m_cell.size(); ++c)
      for(int l = 0; l < D; ++l)
        offer(c, l);
    std::size_t exchanges = 0;
    while(!heap.empty()) {
      const auto [gain, c, l] = heap.top();
      heap.pop();
      if(exchange_gain(c, l) != gain) // stale: the pair changed since it was offered
        continue;
      const std::size_t d = c + m_stride[std::size_t(l)];
      std::swap(m_cell[c], m_cell[d]);
      ++exchanges;
      notify();
      for(std::size_t cell : {c, d})
        for(int m = 0; m < D; ++m) {
          offer(cell, m);
          const std::size_t stride = m_stride[std::size_t(m)];
          if((cell / stride) % m_side > 0)
            offer(cell - stride, m);
        }
    }
    update_cell_of();
    if(!is_stable())
      exchanges += sort_until_stable(false) - 1;
    return exchanges;
  }

  std::vector<Point> m_points;
  std::size_t m_count = 0, m_side = 0;
  std::array<std::size_t, D> m_stride{};
  std::array<double, D> m_auxiliary_coordinate{};
  std::vector<std::uint32_t> m_cell;    // cell -> point
  std::vector<std::size_t> m_cell_of;   // point -> cell
  std::function<void()> m_after_step;   // the observer of build()
};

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
  explicit Grid_search(const std::vector<Point_3>& points, std::size_t ring = 1,
                       Grid_build method = Grid_build::direct)
    : m_points(points), m_grid(to_arrays(points)), m_ring(ring)
  {
    internal::require(ring >= 1, "ring", ">= 1", ring);
    m_grid.build(method);
    m_position.resize(points.size());
    for(std::size_t c = 0; c < m_grid.number_of_cells(); ++c) {
      const std::uint32_t p = m_grid.point_in(c);
      if(p < points.size()) {
        m_position[p] = std::uint32_t(m_order.size());
        m_order.push_back(p);
      }
    }
  }

  std::size_t size() const { return m_points.size(); }                  ///< number of points
  const Point_3& point(std::size_t i) const { return m_points[i]; }     ///< point i
  const std::vector<std::uint32_t>& spatial_order() const { return m_order; } ///< indices in cell order
  const Point_3& point_in_spatial_order(std::size_t s) const { return m_points[m_order[s]]; } ///< by position
  const Neighborhood_grid<3>& grid() const { return m_grid; }           ///< the stable grid
  std::size_t ring() const { return m_ring; }                           ///< the query ring r

  /// The approximate k nearest other points of point i (see the class).
  void k_nearest(std::size_t i, std::size_t k, std::vector<Neighbor>& out) const
  {
    const std::size_t wanted = (std::min)(k, size() - 1);
    std::size_t r = m_ring;
    std::vector<std::uint32_t> candidates = m_grid.ring(i, r);
    while(candidates.size() < wanted && r < m_grid.side())
      candidates = m_grid.ring(i, ++r);
    fill(i, candidates, std::numeric_limits<double>::infinity(), out);
    if(out.size() > k)
      out.resize(k);
  }
  /// `k_nearest()` of the point at position s of `spatial_order()`.
  void k_nearest_in_spatial_order(std::size_t s, std::size_t k, std::vector<Neighbor>& out) const
  {
    k_nearest(m_order[s], k, out);
  }
  /// The other points of the r-ring of point i within `radius` (see the class).
  void within_radius(std::size_t i, double radius, std::vector<Neighbor>& out) const
  {
    fill(i, m_grid.ring(i, m_ring), radius * radius, out);
  }
  /// `within_radius()` of the point at position s of `spatial_order()`.
  void within_radius_in_spatial_order(std::size_t s, double radius, std::vector<Neighbor>& out) const
  {
    within_radius(m_order[s], radius, out);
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

  void fill(std::size_t i, const std::vector<std::uint32_t>& candidates, double squared_limit,
            std::vector<Neighbor>& out) const
  {
    out.clear();
    for(std::uint32_t q : candidates) {
      const double d = m_grid.squared_distance(i, q);
      if(d <= squared_limit)
        out.push_back(Neighbor{q, m_position[q], d});
    }
    std::sort(out.begin(), out.end(), closer);
  }

  std::vector<Point_3> m_points;
  Neighborhood_grid<3> m_grid;
  std::size_t m_ring;
  std::vector<std::uint32_t> m_order, m_position;
};

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOOD_GRID_H
