// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_GRID_KEYS_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_GRID_KEYS_H

// The sorts of the neighborhood grid's builds (a) and (b) (thesis ch. 3): points as records of
// 32-bit keys per axis, and a sort of records that is exactly the order (3.3), ties included.

#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

// A point with its D keys, so that the sorts of (a) and (b) read only what they move.
template <int D>
struct Grid_record
{
  std::array<std::uint32_t, D> key;
  std::uint32_t id;
};

// Per axis, an affine map of the coordinate onto [0, 2^32 - 1], truncated: a 32-bit key that
// never decreases along the coordinate (each step is monotone in floating point), so a
// smaller key means a smaller coordinate, and equal keys need the exact comparison. The map
// works on halved coordinates, whose differences cannot overflow (±1e308 in one input); a
// NaN product (0 times the infinite scale of a subnormal extent) maps to key 0, still monotone.
template <int D>
struct Grid_key_map
{
  std::array<double, D> half_low, scale;
  Grid_record<D> operator()(const std::array<double, D>& p, std::uint32_t id, std::size_t axes = D) const
  {
    Grid_record<D> r;
    for(std::size_t l = 0; l < axes; ++l) {
      const double key = (0.5 * p[l] - half_low[l]) * scale[l];
      r.key[l] = key >= 0. ? std::uint32_t((std::min)(key, 4294967295.)) : 0u;
    }
    r.id = id;
    return r;
  }
};

// The map of the bounding box of the first `count` points, in one pass (in chunks, in parallel
// with TBB).
template <typename ConcurrencyTag, int D>
Grid_key_map<D> grid_key_map(const std::vector<std::array<double, D>>& points, std::size_t count)
{
  constexpr std::size_t chunk = 65536;
  using Bounds = std::array<std::array<double, D>, 2>; // low, high
  std::vector<Bounds> bounds((count + chunk - 1) / chunk);
  for_each_chunk<ConcurrencyTag>(count, [&](std::size_t begin, std::size_t end) {
    Bounds& b = bounds[begin / chunk];
    b[0].fill(std::numeric_limits<double>::infinity());
    b[1].fill(-std::numeric_limits<double>::infinity());
    for(std::size_t p = begin; p < end; ++p)
      for(std::size_t l = 0; l < std::size_t(D); ++l) {
        b[0][l] = (std::min)(b[0][l], points[p][l]);
        b[1][l] = (std::max)(b[1][l], points[p][l]);
      }
  }, {}, chunk);
  Grid_key_map<D> map;
  for(std::size_t l = 0; l < std::size_t(D); ++l) {
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for(const Bounds& b : bounds) {
      low = (std::min)(low, b[0][l]);
      high = (std::max)(high, b[1][l]);
    }
    map.half_low[l] = 0.5 * low;
    map.scale[l] = high > low ? 4294967295. / (0.5 * high - 0.5 * low) : 0.;
  }
  return map;
}

// Bits of the counting pass for `size` records: about 8 records per bucket, 8 to 16 bits.
inline unsigned int grid_bucket_bits(std::size_t size)
{
  unsigned int bits = 8;
  while(bits < 16 && (std::size_t(8) << bits) < size)
    ++bits;
  return bits;
}

// Sorts each bucket [begin[b], begin[b + 1]) of records by (key l, index).
template <int D>
void sort_grid_buckets(Grid_record<D>* first, const std::vector<std::size_t>& begin, int l)
{
  const auto by_key = [axis = std::size_t(l)](const Grid_record<D>& a, const Grid_record<D>& b) {
    return a.key[axis] < b.key[axis] || (a.key[axis] == b.key[axis] && a.id < b.id);
  };
  for(std::size_t b = 0; b + 1 < begin.size(); ++b)
    if(begin[b + 1] - begin[b] > 1)
      std::sort(first + begin[b], first + begin[b + 1], by_key);
}

// Sorts the runs of equal key l, already in key order, by `precedes(l, a, b)` (the exact order
// (3.3) of points a and b along axis l).
template <int D, typename Precedes>
void sort_grid_record_ties(Grid_record<D>* first, std::size_t size, int l, const Precedes& precedes)
{
  const std::size_t axis = std::size_t(l);
  for(std::size_t run = 0; run < size;) {
    std::size_t end = run + 1;
    while(end < size && first[end].key[axis] == first[run].key[axis])
      ++end;
    if(end - run > 1)
      std::sort(first + run, first + end,
                [&](const Grid_record<D>& a, const Grid_record<D>& b) { return precedes(l, a.id, b.id); });
    run = end;
  }
}

// Sorts records by `precedes(l, a, b)`. The key orders nearly all pairs: up to 256 records are
// sorted as (key, position) pairs packed in 64 bits; more get a counting pass on the top
// bits of key l (about 8 records per bucket) and a std::sort of each bucket by (key, index).
// Runs of equal keys are then sorted by `precedes` itself, so the order is exactly (3.3),
// ties included.
template <int D, typename Precedes>
void sort_grid_records(Grid_record<D>* first, std::size_t size, int l, std::vector<Grid_record<D>>& spare,
                       std::vector<std::size_t>& begin, const Precedes& precedes)
{
  const std::size_t axis = std::size_t(l);
  if(size <= 256) {
    std::uint64_t packed[256];
    for(std::size_t e = 0; e < size; ++e)
      packed[e] = std::uint64_t(first[e].key[axis]) << 32 | e;
    std::sort(packed, packed + size);
    spare.assign(first, first + size);
    for(std::size_t e = 0; e < size; ++e)
      first[e] = spare[std::uint32_t(packed[e])];
  }
  else {
    const unsigned int bits = grid_bucket_bits(size), shift = 32 - bits;
    begin.assign((std::size_t(1) << bits) + 1, 0);
    for(std::size_t e = 0; e < size; ++e)
      ++begin[(first[e].key[axis] >> shift) + 1];
    std::partial_sum(begin.begin(), begin.end(), begin.begin());
    spare.resize(size);
    std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
    for(std::size_t e = 0; e < size; ++e)
      spare[next[first[e].key[axis] >> shift]++] = first[e];
    std::copy(spare.begin(), spare.begin() + std::ptrdiff_t(size), first);
    sort_grid_buckets(first, begin, l);
  }
  sort_grid_record_ties(first, size, l, precedes);
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_GRID_KEYS_H
