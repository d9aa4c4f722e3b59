// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOOD_GRID_H
#define CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOOD_GRID_H

/// \file Neighborhood_grid.h
/// The neighborhood grid of Joselli et al. (thesis ch. 3): N points of R^d stored in a
/// d-dimensional grid of side n = ⌈N^{1/d}⌉ that is sorted along every grid axis, its four
/// building algorithms, and approximate nearest neighbors from the cells around a point's cell.
/// `Grid_search` (Grid_search.h) serves it as a back end of the neighborhood layer.

#include <CGAL/Point_set_processing_ext/internal/grid_keys.h>
#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <tuple>
#include <type_traits>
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
///
/// Memory: the points (8 D bytes each), 4 bytes per cell and 4 per point for the placement,
/// and the work space of the last build (see `release_work_space()`). Copies are independent.
template <int D>
class Neighborhood_grid
{
  static_assert(D >= 1, "a grid has at least one axis");
  static_assert(D <= 16, "the per-cell axis flags of (b) are 16 bits");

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
    set_auxiliary_coordinates(); // a point may now lie beyond the old largest coordinates
  }

  /// Makes the placement stable with `method`; returns the work done: 1 for (a), the rounds for
  /// (b) and (c) (the last one changes nothing), the exchanges for (d). `after_step`, if set, is
  /// called after every change of (b)-(d): a line sorted, a pair exchanged (with `cell_of()`
  /// not yet updated; `energy()` and `point_in()` are current).
  ///
  /// With `CGAL::Parallel_tag` (TBB), (a) sorts the slabs of each axis and (b) the lines of each
  /// axis on TBB threads; (c) and (d) run on one thread. The result is the same with either
  /// tag. Throws `std::invalid_argument` (naming `after_step`) for an observer with
  /// `Parallel_tag`, whose steps have no order.
  template <typename ConcurrencyTag = CGAL::Sequential_tag>
  std::size_t build(Grid_build method, const std::function<void()>& after_step = {})
  {
    constexpr bool parallel = std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value;
    internal::require(!(parallel && after_step), "after_step", "empty with Parallel_tag", "an observer");
    m_after_step = after_step;
    std::size_t work = 0;
    switch(method) {
    case Grid_build::direct: build_direct<ConcurrencyTag>(); work = 1; break;
    case Grid_build::iterative_sort: work = sort_lines_until_stable<ConcurrencyTag>(); break;
    case Grid_build::odd_even_steps: work = odd_even_until_stable(); break;
    case Grid_build::largest_gain_exchange: work = exchange_until_stable(); break;
    }
    m_after_step = nullptr;
    return work;
  }

  /// Frees the work space that (a) and (b) keep between builds (16 bytes per point after (a),
  /// 18 bytes per cell after (b)); the next build allocates it again.
  void release_work_space()
  {
    std::vector<Record>().swap(m_records);
    std::vector<std::uint16_t>().swap(m_stale);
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

  /// Calls `visit(c, q)` for every cell c within grid distance r of cell `center`
  /// (|c_ℓ - c'_ℓ| <= r on every axis: r = 1 is the one-ring of 3^D - 1 cells), `center`
  /// excluded, that holds a point q (not an auxiliary one), in cell order.
  template <typename Visitor>
  void for_each_cell_in_ring(std::size_t center, std::size_t r, Visitor&& visit) const
  {
    const auto middle = cell_coordinates(center);
    std::array<std::size_t, D> low, high, at;
    for(std::size_t l = 0; l < std::size_t(D); ++l) {
      low[l] = middle[l] >= r ? middle[l] - r : 0;
      high[l] = (std::min)(m_side - 1, middle[l] + r);
    }
    at = low;
    // The odometer runs over axes 1.. ; axis 0 is the inner loop over consecutive cells.
    while(true) {
      std::size_t row = 0;
      for(std::size_t l = 1; l < std::size_t(D); ++l)
        row += at[l] * m_stride[l];
      for(std::size_t c = row + low[0]; c <= row + high[0]; ++c) {
        const std::uint32_t p = m_cell[c];
        if(p < m_count && c != center)
          visit(c, p);
      }
      std::size_t l = 1;
      while(l < std::size_t(D) && at[l] == high[l]) {
        at[l] = low[l];
        ++l;
      }
      if(l >= std::size_t(D))
        break;
      ++at[l];
    }
  }

  /// Calls `visit(q)` for every point q of the r-ring of point i's cell (never an auxiliary
  /// point, never i itself), in cell order.
  template <typename Visitor>
  void for_each_in_ring(std::size_t i, std::size_t r, Visitor&& visit) const
  {
    for_each_cell_in_ring(m_cell_of[i], r, [&](std::size_t, std::uint32_t q) { visit(q); });
  }

  /// The points of `for_each_in_ring(i, r)`, in cell order.
  std::vector<std::uint32_t> ring(std::size_t i, std::size_t r) const
  {
    std::vector<std::uint32_t> found;
    for_each_in_ring(i, r, [&](std::uint32_t q) { found.push_back(q); });
    return found;
  }

  /// The approximate k nearest neighbors of point i: the k points of its r-ring closest to it
  /// (fewer if the ring holds fewer), as (index, squared distance), nearest first, ties by
  /// index, written to `out` (whose storage is reused: no allocation once it is large enough).
  void approximate_k_nearest(std::size_t i, std::size_t k, std::size_t r,
                             std::vector<std::pair<std::uint32_t, double>>& out) const
  {
    out.clear();
    for_each_in_ring(i, r, [&](std::uint32_t q) { out.emplace_back(q, squared_distance(i, q)); });
    const auto closer = [](const auto& a, const auto& b) { return std::tie(a.second, a.first) < std::tie(b.second, b.first); };
    const std::size_t kept = (std::min)(k, out.size());
    std::partial_sort(out.begin(), out.begin() + std::ptrdiff_t(kept), out.end(), closer);
    out.resize(kept);
  }

  /// The same, returned.
  std::vector<std::pair<std::uint32_t, double>> approximate_k_nearest(std::size_t i, std::size_t k,
                                                                      std::size_t r = 1) const
  {
    std::vector<std::pair<std::uint32_t, double>> out;
    approximate_k_nearest(i, k, r, out);
    return out;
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
    internal::require_data(m_count >= 2, "points", "at least 2", m_count);
    internal::require_data(m_count < std::numeric_limits<std::uint32_t>::max() / 2, "points", "fewer than 2^31", m_count);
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
    set_auxiliary_coordinates();
    update_cell_of();
  }

  // The auxiliary points' coordinates in the energy (3.4): the largest coordinates plus 1
  // (§3.5.1), so that moving an auxiliary point towards the far end always gains energy.
  void set_auxiliary_coordinates()
  {
    for(int l = 0; l < D; ++l) {
      double top = -std::numeric_limits<double>::infinity();
      for(const Point& p : m_points)
        top = (std::max)(top, p[std::size_t(l)]);
      m_auxiliary_coordinate[std::size_t(l)] = top + 1.;
    }
  }

  static void check_finite(const std::vector<Point>& points)
  {
    for(std::size_t i = 0; i < points.size(); ++i)
      for(double x : points[i])
        if(!std::isfinite(x))
          internal::throw_invalid_data("points", "finite coordinates", i);
  }

  // m_cell_of from m_cell: every point is written by its one cell, so chunks of cells can run
  // in parallel.
  template <typename ConcurrencyTag = CGAL::Sequential_tag>
  void update_cell_of()
  {
    m_cell_of.resize(m_count);
    internal::for_each_chunk<ConcurrencyTag>(m_cell.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t c = begin; c < end; ++c)
        if(m_cell[c] < m_count)
          m_cell_of[m_cell[c]] = std::uint32_t(c);
    }, {}, 65536);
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

  // The first line along axis l of index t in [0, n^{D-1}): t's digits below axis l and above
  // it, with c_l = 0.
  std::size_t line_start(std::size_t t, int l) const
  {
    const std::size_t stride = m_stride[std::size_t(l)];
    return t % stride + (t / stride) * stride * m_side;
  }

  using Record = internal::Grid_record<D>;
  using Key_map = internal::Grid_key_map<D>;

  // The key map of the points' bounding box (internal/grid_keys.h).
  template <typename ConcurrencyTag>
  Key_map key_map() const
  {
    return internal::grid_key_map<ConcurrencyTag, D>(m_points, m_count);
  }

  // Whether record a precedes record b along axis l: by key, equal keys by (3.3) itself.
  bool record_precedes(int l, const Record& a, const Record& b) const
  {
    const std::size_t axis = std::size_t(l);
    return a.key[axis] != b.key[axis] ? a.key[axis] < b.key[axis] : precedes(l, a.id, b.id);
  }

  // Sorts records exactly by precedes(l), ties included (internal/grid_keys.h).
  void sort_records(Record* first, std::size_t size, int l, std::vector<Record>& spare,
                    std::vector<std::size_t>& begin) const
  {
    internal::sort_grid_records(first, size, l, spare, begin, precedes_along());
  }
  void sort_ties(Record* first, std::size_t size, int l) const
  {
    internal::sort_grid_record_ties(first, size, l, precedes_along());
  }
  auto precedes_along() const
  {
    return [this](int l, std::uint32_t a, std::uint32_t b) { return precedes(l, a, b); };
  }
  static unsigned int bucket_bits(std::size_t size) { return internal::grid_bucket_bits(size); }
  static void sort_buckets(Record* first, const std::vector<std::size_t>& begin, int l)
  {
    internal::sort_grid_buckets(first, begin, l);
  }

  // (a): the slab recursion of Theorem 3. Auxiliary points sort last along every axis, so
  // after the first sort they fill the last N' = n^D - N entries, and every later slab that
  // holds some of them holds them at its end: only the first N entries need sorting.
  template <typename ConcurrencyTag>
  void build_direct()
  {
    const Key_map keys = key_map<ConcurrencyTag>();
    const auto record = [&](std::size_t p, std::size_t axes = D) { return keys(m_points[p], std::uint32_t(p), axes); };
    // The first sort: a counting pass that writes the records straight into the buckets of
    // the top bits of key 0, then the buckets and the ties.
    std::vector<Record>& records = m_records;
    records.resize(m_count);
    {
      const unsigned int shift = 32 - bucket_bits(m_count);
      std::vector<std::size_t> begin((std::size_t(1) << (32 - shift)) + 1, 0);
      for(std::size_t p = 0; p < m_count; ++p)
        ++begin[(record(p, 1).key[0] >> shift) + 1];
      std::partial_sum(begin.begin(), begin.end(), begin.begin());
      std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
      for(std::size_t p = 0; p < m_count; ++p) {
        const Record r = record(p);
        records[next[r.key[0] >> shift]++] = r;
      }
      internal::for_each_chunk<ConcurrencyTag>(
        begin.size() - 1, [&](std::size_t first, std::size_t last) {
          std::vector<std::size_t> part(begin.begin() + std::ptrdiff_t(first), begin.begin() + std::ptrdiff_t(last + 1));
          sort_buckets(records.data(), part, 0);
        }, {}, 1024);
      sort_ties(records.data(), m_count, 0);
    }
    // Then slab after slab: along axis ℓ >= 1 a slab has n^{D-ℓ} entries, cut into n slabs of
    // n^{D-ℓ-1} along axis ℓ.
    std::size_t slab = m_cell.size() / m_side;
    for(int l = 1; l < D; ++l) {
      const std::size_t slabs = (m_count + slab - 1) / slab;
      internal::for_each_chunk<ConcurrencyTag>(
        slabs,
        [&](std::size_t first, std::size_t last) {
          std::vector<Record> spare;
          std::vector<std::size_t> begin;
          for(std::size_t s = first; s < last; ++s) {
            const std::size_t from = s * slab, to = (std::min)(m_count, from + slab);
            sort_records(records.data() + from, to - from, l, spare, begin);
          }
        },
        {}, (std::max)(std::size_t(1), std::size_t(65536) / slab));
      slab /= m_side;
    }
    // Entry e lies in slab e / n^{D-1} of axis 0, in sub-slab (e / n^{D-2}) mod n of axis 1,
    // ...: written in base n, its most significant digit is c_0, its least c_{D-1}. Entries
    // from N on are the auxiliary points, in index order.
    for(std::size_t e = 0; e < m_cell.size(); ++e) {
      std::size_t rest = e, c = 0;
      for(int l = D - 1; l >= 0; --l) { // least significant digit: axis D-1
        c += (rest % m_side) * m_stride[std::size_t(l)];
        rest /= m_side;
      }
      m_cell[c] = e < m_count ? records[e].id : std::uint32_t(e);
    }
    update_cell_of<ConcurrencyTag>();
  }

  // Sorts the line through cell `first` along axis l, in `records` (the cells' records) and
  // in m_cell; returns whether it changed, and marks the cells that changed stale for the
  // other axes. Insertion sort, since after a motion or in late rounds lines are nearly
  // sorted; std::sort once it has shifted 4n entries.
  bool sort_line(std::size_t first, int l, std::vector<Record>& records, std::vector<Record>& line,
                 std::vector<std::uint16_t>& stale)
  {
    const std::size_t stride = m_stride[std::size_t(l)];
    line.clear();
    for(std::size_t k = 0; k < m_side; ++k)
      line.push_back(records[first + k * stride]);
    const auto before = [&](const Record& a, const Record& b) { return record_precedes(l, a, b); };
    std::size_t shifts = 0;
    for(std::size_t k = 1; k < line.size() && shifts <= 4 * m_side; ++k)
      for(std::size_t j = k; j > 0 && before(line[j], line[j - 1]); --j, ++shifts)
        std::swap(line[j], line[j - 1]);
    if(shifts > 4 * m_side)
      std::sort(line.begin(), line.end(), before);
    const std::uint16_t others = std::uint16_t(((1u << D) - 1) & ~(1u << l));
    bool changed = false;
    for(std::size_t k = 0; k < m_side; ++k) {
      const std::size_t c = first + k * stride;
      if(records[c].id != line[k].id) {
        records[c] = line[k];
        m_cell[c] = line[k].id;
        stale[c] |= others;
        changed = true;
      }
      stale[c] &= std::uint16_t(~(1u << l));
    }
    if(changed)
      notify();
    return changed;
  }

  // (b) until a round changes nothing; returns the rounds. The lines are sorted on records of
  // keys in cell order (gathered once), so that sorting reads memory along the line. A line
  // is sorted only if one of its cells changed since it was last sorted (bit ℓ of `stale`):
  // the others are sorted already, so skipping them leaves every round's result as
  // Algorithm 3's. In a phase, the lines of one axis own disjoint cells, so they run in
  // parallel.
  template <typename ConcurrencyTag>
  std::size_t sort_lines_until_stable()
  {
    const Key_map keys = key_map<ConcurrencyTag>();
    std::vector<Record>& records = m_records;
    records.resize(m_cell.size());
    internal::for_each_chunk<ConcurrencyTag>(m_cell.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t c = begin; c < end; ++c) {
        const std::uint32_t p = m_cell[c];
        if(p < m_count)
          records[c] = keys(m_points[p], p);
        else { // an auxiliary point: the largest key on every axis, then (3.3) by index
          records[c].key.fill(std::numeric_limits<std::uint32_t>::max());
          records[c].id = p;
        }
      }
    });
    std::vector<std::uint16_t>& stale = m_stale;
    stale.assign(m_cell.size(), std::uint16_t((1u << D) - 1));
    const std::size_t lines = m_cell.size() / m_side;
    std::size_t rounds = 0;
    std::atomic<bool> changed(true);
    while(changed) {
      changed = false;
      ++rounds;
      for(int l = 0; l < D; ++l) {
        const std::size_t stride = m_stride[std::size_t(l)];
        internal::for_each_chunk<ConcurrencyTag>(
          lines,
          [&](std::size_t first_line, std::size_t last_line) {
            std::vector<Record> line;
            for(std::size_t t = first_line; t < last_line; ++t) {
              const std::size_t first = line_start(t, l);
              bool is_stale = false;
              for(std::size_t k = 0; k < m_side && !is_stale; ++k)
                is_stale = (stale[first + k * stride] >> l) & 1u;
              if(is_stale && sort_line(first, l, records, line, stale))
                changed.store(true, std::memory_order_relaxed);
            }
          },
          {}, (std::max)(std::size_t(1), std::size_t(16384) / m_side));
      }
    }
    update_cell_of<ConcurrencyTag>();
    return rounds;
  }

  // (c) until a round changes nothing; returns the rounds.
  std::size_t odd_even_until_stable()
  {
    std::size_t rounds = 0;
    bool changed = true;
    while(changed) {
      changed = false;
      ++rounds;
      for(int l = 0; l < D; ++l) {
        const std::size_t stride = m_stride[std::size_t(l)];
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
      exchanges += sort_lines_until_stable<CGAL::Sequential_tag>() - 1;
    return exchanges;
  }

  std::vector<Point> m_points;
  std::size_t m_count = 0, m_side = 0;
  std::array<std::size_t, D> m_stride{};
  std::array<double, D> m_auxiliary_coordinate{};
  std::vector<std::uint32_t> m_cell;    // cell -> point
  std::vector<std::uint32_t> m_cell_of; // point -> cell
  std::function<void()> m_after_step;   // the observer of build()
  // Work space of (a) and (b), kept between builds so that repeated re-stabilizations (one
  // per iteration of a denoising loop, say) do not allocate: 16 + 2 bytes per cell.
  std::vector<Record> m_records;
  std::vector<std::uint16_t> m_stale;
};

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_NEIGHBORHOOD_GRID_H
