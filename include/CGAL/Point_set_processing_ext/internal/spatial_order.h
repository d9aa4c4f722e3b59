// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_SPATIAL_ORDER_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_SPATIAL_ORDER_H

#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/uninitialized_vector.h>

#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// Bits per axis of the grid the curve is drawn on: 3 x 21 = 63 bits fit one key, and 2^21
/// cells per axis leave far fewer than one point per cell for any sample a 32-bit index can
/// address, unless the sample clusters in a tiny part of its bounding cube.
constexpr unsigned int spatial_key_bits = 21;

/// The position of grid cell `cell` (coordinates in [0, 2^21)) along the Morton (Z-order)
/// curve: the coordinates' bits interleaved, x the most significant of each triple.
///
/// Why Morton and not Hilbert: the Hilbert curve has no jumps, but for the k-d tree's queries
/// the two orders measured the same all-points query times (10^6 points), while a
/// Morton key costs a few shifts and a Hilbert key (Skilling's transform) thirty times more.
inline std::uint64_t morton_key(const std::array<std::uint32_t, 3>& cell)
{
  // Spreads 21 bits to every third bit of 63.
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(cell[0]) << 2 | spread(cell[1]) << 1 | spread(cell[2]);
}

/// Indices 0..n-1 of `points` sorted along the Morton curve of their bounding cube, ties (points
/// in one cell) by index: a deterministic spatial order, the same with either tag.
///
/// The sort is one bucket pass on the keys' top `bucket_bits` bits (a counting sort), then
/// `std::sort` inside each bucket; with `CGAL::Parallel_tag` keys and buckets are done on TBB
/// threads. O(n log n) in the worst case (one bucket), O(n log(n / buckets)) on surface samples.
/// CGAL's `Hilbert_sort_3` gives a similar order, but its middle policy runs on one thread and
/// is several times slower than this on one (design_notes.md, "Memory order").
template <typename ConcurrencyTag, typename Point_3, typename Allocator>
std::vector<std::uint32_t> spatial_order(const std::vector<Point_3, Allocator>& points)
{
  const std::size_t n = points.size();
  std::array<double, 3> low, high;
  low.fill(std::numeric_limits<double>::infinity());
  high.fill(-std::numeric_limits<double>::infinity());
  for(const Point_3& p : points)
    for(int axis = 0; axis < 3; ++axis) {
      low[axis] = (std::min)(low[axis], CGAL::to_double(p[axis]));
      high[axis] = (std::max)(high[axis], CGAL::to_double(p[axis]));
    }
  // One scale for all axes keeps cells cubes: the curve's locality is then isotropic. Halved
  // coordinates keep the extent finite for any finite input (±1e308 in one set); a NaN cell
  // (0 times the infinite scale of a subnormal extent) goes to cell 0.
  double half_extent = 0.;
  for(int axis = 0; axis < 3; ++axis)
    half_extent = (std::max)(half_extent, 0.5 * high[axis] - 0.5 * low[axis]);
  const double cells = double(std::uint32_t(1) << spatial_key_bits);
  const double scale = half_extent > 0. ? cells / half_extent : 0.;

  struct Keyed
  {
    std::uint64_t key;
    std::uint32_t index;
    bool operator<(const Keyed& other) const
    {
      return key < other.key || (key == other.key && index < other.index);
    }
  };
  // Both temporaries are written in full before any read: no zero fill, and huge pages.
  Uninitialized_vector<std::uint64_t> keys(n);
  for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      std::array<std::uint32_t, 3> cell;
      for(int axis = 0; axis < 3; ++axis) {
        const double c = (0.5 * CGAL::to_double(points[i][axis]) - 0.5 * low[axis]) * scale;
        cell[axis] = c >= 0. ? std::uint32_t((std::min)(c, cells - 1.)) : 0u; // the top face into the last cell
      }
      keys[i] = morton_key(cell);
    }
  });

  // Counting sort on the top bits; indices enter each bucket in increasing order.
  constexpr unsigned int bucket_bits = 15;
  constexpr unsigned int shift = 3 * spatial_key_bits - bucket_bits;
  std::vector<std::size_t> bucket_begin((std::size_t(1) << bucket_bits) + 1, 0);
  for(std::uint64_t key : keys)
    ++bucket_begin[(key >> shift) + 1];
  for(std::size_t b = 1; b < bucket_begin.size(); ++b)
    bucket_begin[b] += bucket_begin[b - 1];
  Uninitialized_vector<Keyed> keyed(n);
  {
    std::vector<std::size_t> next(bucket_begin.begin(), bucket_begin.end() - 1);
    for(std::size_t i = 0; i < n; ++i)
      keyed[next[keys[i] >> shift]++] = Keyed{keys[i], std::uint32_t(i)};
  }
  for_each_chunk<ConcurrencyTag>(
    bucket_begin.size() - 1,
    [&](std::size_t first, std::size_t last) {
      for(std::size_t b = first; b < last; ++b)
        std::sort(keyed.begin() + std::ptrdiff_t(bucket_begin[b]), keyed.begin() + std::ptrdiff_t(bucket_begin[b + 1]));
    },
    {}, 64);

  std::vector<std::uint32_t> order(n);
  for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t s = begin; s < end; ++s)
      order[s] = keyed[s].index;
  });
  return order;
}

/// Writes `values` renumbered by `order` (a permutation of its indices, e.g. a `spatial_order()`)
/// to `out`, which has room for `order.size()` elements: `out[s] = values[order[s]]`. With
/// `CGAL::Parallel_tag` the elements are copied on TBB threads.
template <typename ConcurrencyTag, typename T, typename Allocator>
void permute(const std::vector<T, Allocator>& values, const std::vector<std::uint32_t>& order, T* out)
{
  for_each_chunk<ConcurrencyTag>(order.size(), [&](std::size_t begin, std::size_t end) {
    for(std::size_t s = begin; s < end; ++s)
      out[s] = values[order[s]];
  });
}

/// `values` renumbered by `order`, as a new vector: see `permute()`.
template <typename ConcurrencyTag, typename T, typename Allocator>
std::vector<T, Allocator> permuted(const std::vector<T, Allocator>& values, const std::vector<std::uint32_t>& order)
{
  std::vector<T, Allocator> result(order.size());
  permute<ConcurrencyTag>(values, order, result.data());
  return result;
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_SPATIAL_ORDER_H
