// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_GRAPH_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_GRAPH_H

// The neighborhood graph of the point-set VSA (thesis §5.2.2): the symmetric closure of
// neighbor lists, as offsets + targets, and its connected components; and the partition's
// bookkeeping: the points grouped by region and a hash of the labels.

#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

// Row i is i's own list, then every p that lists i but is not in i's list: the reverse edges
// not already there. Sized exactly by a counting pass and written in place, with no sort and
// no duplicate to remove (writing both directions of every edge and removing the duplicates
// after wrote 2k entries a point, 800 MB at 10^7 points, for about 1.3k kept). Rows are not
// sorted: the flood takes the same points in the same order whatever the order of a row,
// since its heap's keys are unique. Rows are free of duplicates as long as each list holds
// distinct points, as every back end's does. The membership test is run in both passes rather
// than stored: a flag per entry would be a fresh array of kn bytes, and both passes of the
// test together were 3% of a VSA run of 10^6 or 10^7 points in perf.
template <typename OffsetArray, typename TargetArray>
void build_symmetric_graph(const Neighborhoods& neighborhoods, OffsetArray& start, TargetArray& targets)
{
  const std::size_t n = neighborhoods.size();
  const auto lists = [&neighborhoods](std::uint32_t p, std::uint32_t q) {
    const auto nbrs = neighborhoods.neighbors(p);
    return std::find(nbrs.begin(), nbrs.end(), q) != nbrs.end();
  };
  start.assign(n + 1, 0);
  for(std::uint32_t i = 0; i < n; ++i)
    for(const std::uint32_t q : neighborhoods.neighbors(i))
      if(q != i) {
        ++start[i + 1];
        if(!lists(q, i))
          ++start[q + 1];
      }
  for(std::size_t i = 0; i < n; ++i)
    start[i + 1] += start[i];
  targets.resize(start[n]); // every entry is written below
  // start[i] is row i's write cursor, so that it ends at row i + 1's start; shifted back below.
  for(std::uint32_t i = 0; i < n; ++i)
    for(const std::uint32_t q : neighborhoods.neighbors(i))
      if(q != i) {
        targets[start[i]++] = q;
        if(!lists(q, i))
          targets[start[q]++] = i;
      }
  for(std::size_t i = n; i > 0; --i)
    start[i] = start[i - 1];
  start[0] = 0;
}

// scatter[j]: the mean of 1 - (n_j . n_q)² over j's neighbors q in the graph (offsets +
// targets; unit normals), 1 without neighbors: the squared sine of the angle between
// neighboring normals' lines, 0 on a plane and 2/3 on average for normals at random.
template <typename OffsetArray, typename TargetArray, typename NormalArray>
void vsa_local_scatter(const OffsetArray& start, const TargetArray& targets, const NormalArray& normals,
                       std::vector<float>& scatter)
{
  const std::size_t n = normals.size();
  scatter.assign(n, 1.f);
  for(std::size_t j = 0; j < n; ++j) {
    const std::size_t degree = start[j + 1] - start[j];
    if(degree == 0)
      continue;
    double sum = 0.;
    for(std::size_t e = start[j]; e < start[j + 1]; ++e) {
      const auto& a = normals[j];
      const auto& b = normals[targets[e]];
      const double cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      sum += 1. - cosine * cosine;
    }
    scatter[j] = float(sum / double(degree));
  }
}

// The connected components of the graph (offsets + targets), numbered in the order of their
// smallest point; returns their number.
template <typename OffsetArray, typename TargetArray, typename ComponentArray>
std::size_t connected_components(const OffsetArray& start, const TargetArray& targets, ComponentArray& component)
{
  constexpr std::uint32_t unassigned = std::numeric_limits<std::uint32_t>::max();
  const std::size_t n = start.size() - 1;
  component.assign(n, unassigned);
  std::size_t nb_components = 0;
  std::vector<std::uint32_t> stack;
  for(std::uint32_t first = 0; first < n; ++first) {
    if(component[first] != unassigned)
      continue;
    const std::uint32_t c = std::uint32_t(nb_components++);
    component[first] = c;
    stack.push_back(first);
    while(!stack.empty()) {
      const std::uint32_t p = stack.back();
      stack.pop_back();
      for(std::size_t e = start[p]; e < start[p + 1]; ++e)
        if(component[targets[e]] == unassigned) {
          component[targets[e]] = c;
          stack.push_back(targets[e]);
        }
    }
  }
  return nb_components;
}

// The points grouped by region label, each region's in increasing index order: a stable
// counting sort. The arrays are kept from one grouping to the next (see split_and_merge()).
class Regions_by_label
{
public:
  // The points of one region: a slice of the grouped array.
  struct Members
  {
    const std::uint32_t* first;
    std::size_t count;
    std::size_t size() const { return count; }
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return first + count; }
    std::uint32_t operator[](std::size_t k) const { return first[k]; }
  };

  // `labels` holds one label per point, in [0, nb_regions) or above for a point of no region.
  void group(const std::vector<std::uint32_t>& labels, std::size_t nb_regions)
  {
    m_begin.assign(nb_regions + 1, 0);
    for(std::uint32_t label : labels)
      if(label < nb_regions)
        ++m_begin[label + 1];
    for(std::size_t i = 1; i < m_begin.size(); ++i)
      m_begin[i] += m_begin[i - 1];
    m_members.resize(m_begin.back());
    std::vector<std::size_t> next(m_begin.begin(), m_begin.end() - 1);
    for(std::uint32_t j = 0; j < labels.size(); ++j)
      if(labels[j] < nb_regions)
        m_members[next[labels[j]]++] = j;
  }

  Members members(std::size_t region) const
  {
    const std::size_t first = m_begin[region];
    return Members{m_members.data() + first, m_begin[region + 1] - first};
  }

private:
  std::vector<std::uint32_t> m_members; // point indices grouped by region
  std::vector<std::size_t> m_begin;     // one per region, and the end
};

// SplitMix64 over the number of regions and the labels: the flood's test of a repeated partition.
inline std::uint64_t partition_hash(std::size_t nb_regions, const std::vector<std::uint32_t>& labels)
{
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(nb_regions);
  for(std::uint32_t label : labels)
    h = mix(h + 0x9E3779B97F4A7C15ull + label);
  return h;
}

// A hint to load the cache line of `address`. GCC 12 at -O2 deletes loops whose only work is
// prefetching (it counts a prefetch free of side effects, and C++ lets it assume that such a
// loop ends): without the signal fence, which emits no instruction, none of the flood's
// prefetch loops was compiled.
inline void prefetch(const void* address)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(address);
  std::atomic_signal_fence(std::memory_order_seq_cst);
#else
  (void)address;
#endif
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_GRAPH_H
