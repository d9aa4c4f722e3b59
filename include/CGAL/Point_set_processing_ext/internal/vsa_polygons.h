// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_POLYGONS_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_POLYGONS_H

// The polygon geometry of the thesis's reconstruction (§5.3, Algorithm 4), with exact
// predicates: ordering proxies and vertices around an axis, cutting a cycle of proxies into
// triples, chaining a face's vertices along its boundary, and triangulating a face.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {
using Exact_kernel = CGAL::Exact_predicates_exact_constructions_kernel;

// Sorts `items` counterclockwise around the axis `normal` through `center`, by the exact angle
// of their positions projected onto the plane orthogonal to `normal`: half-plane first (against
// a reference direction in the plane), then the sign of the orientation. Ties keep input order.
template <typename Item, typename PositionOf>
void sort_around(std::vector<Item>& items, const Exact_kernel::Point_3& center, const Exact_kernel::Vector_3& normal,
                 PositionOf position_of)
{
  using V = Exact_kernel::Vector_3;
  const auto in_plane = [&](const V& v) { return v - (v * normal) / normal.squared_length() * normal; };
  // A reference direction in the plane: the first item not on the axis.
  V reference(0, 0, 0);
  for(const Item& item : items) {
    reference = in_plane(position_of(item) - center);
    if(reference != V(0, 0, 0))
      break;
  }
  const V side = CGAL::cross_product(normal, reference); // 90° counterclockwise of `reference`
  const auto half = [&](const V& v) { // 0: angle in [0, 180°), 1: in [180°, 360°)
    const auto s = CGAL::sign(v * side);
    return (s == CGAL::POSITIVE || (s == CGAL::ZERO && CGAL::sign(v * reference) != CGAL::NEGATIVE)) ? 0 : 1;
  };
  std::stable_sort(items.begin(), items.end(), [&](const Item& a, const Item& b) {
    const V va = in_plane(position_of(a) - center), vb = in_plane(position_of(b) - center);
    const int ha = half(va), hb = half(vb);
    if(ha != hb)
      return ha < hb;
    return CGAL::sign(CGAL::cross_product(va, vb) * normal) == CGAL::POSITIVE; // a before b
  });
}

// Triangulates the cyclic polygon `cycle` of proxies: the diagonal whose two planes meet in the
// line closest to `center` first (the rule of Fig. 5.3 for four proxies), then each side again.
inline void split_cycle(const std::vector<std::uint32_t>& cycle, const std::vector<Exact_kernel::Plane_3>& planes,
                        const Exact_kernel::Point_3& center, std::vector<std::array<std::uint32_t, 3>>& triples)
{
  const std::size_t k = cycle.size();
  if(k < 3)
    return;
  if(k == 3) {
    triples.push_back({cycle[0], cycle[1], cycle[2]});
    return;
  }
  std::size_t best_a = 0, best_b = 2;
  bool found = false;
  Exact_kernel::FT best_distance = 0;
  for(std::size_t a = 0; a < k; ++a)
    for(std::size_t b = a + 2; b < k; ++b) {
      if(a == 0 && b == k - 1)
        continue; // an edge of the cycle, not a diagonal
      const auto meet = CGAL::intersection(planes[cycle[a]], planes[cycle[b]]);
      if(!meet)
        continue; // parallel planes: their line is at infinity
      const Exact_kernel::Line_3* line = boost::get<Exact_kernel::Line_3>(&*meet);
      if(line == nullptr)
        continue; // the same plane
      const Exact_kernel::FT d = CGAL::squared_distance(*line, center);
      if(!found || d < best_distance) {
        best_distance = d;
        best_a = a;
        best_b = b;
        found = true;
      }
    }
  std::vector<std::uint32_t> first(cycle.begin() + std::ptrdiff_t(best_a), cycle.begin() + std::ptrdiff_t(best_b) + 1);
  std::vector<std::uint32_t> second(cycle.begin() + std::ptrdiff_t(best_b), cycle.end());
  second.insert(second.end(), cycle.begin(), cycle.begin() + std::ptrdiff_t(best_a) + 1);
  split_cycle(first, planes, center, triples);
  split_cycle(second, planes, center, triples);
}

// The boundary of proxy i's face as a chain of its triples: consecutive triples share a second
// proxy (the neighbor across that edge). Empty if the triples do not form one such cycle, each
// other proxy in exactly two of them (then the caller orders by angle).
inline std::vector<std::uint32_t> face_cycle(std::uint32_t i, const std::vector<std::uint32_t>& triples_of_i,
                                             const std::vector<std::array<std::uint32_t, 3>>& triples)
{
  const std::size_t k = triples_of_i.size();
  if(k < 3)
    return {};
  std::map<std::uint32_t, std::vector<std::size_t>> by_neighbor; // other proxy -> positions in triples_of_i
  const auto others = [&](std::size_t position) {
    std::array<std::uint32_t, 2> o{};
    std::size_t w = 0;
    for(std::uint32_t q : triples[triples_of_i[position]])
      if(q != i && w < 2)
        o[w++] = q;
    return o;
  };
  for(std::size_t t = 0; t < k; ++t)
    for(std::uint32_t q : others(t))
      by_neighbor[q].push_back(t);
  for(const auto& entry : by_neighbor)
    if(entry.second.size() != 2)
      return {};
  std::vector<std::uint32_t> cycle{triples_of_i[0]};
  std::vector<char> used(k, 0);
  used[0] = 1;
  std::size_t current = 0;
  std::uint32_t across = others(0)[1]; // leave through the second neighbor
  for(std::size_t step = 1; step < k; ++step) {
    const auto& pair = by_neighbor[across];
    const std::size_t next = pair[0] == current ? pair[1] : pair[0];
    if(used[next])
      return {};
    used[next] = 1;
    cycle.push_back(triples_of_i[next]);
    const auto o = others(next);
    across = o[0] == across ? o[1] : o[0];
    current = next;
  }
  // Closed: the last triple leads back to the first.
  const auto& closing = by_neighbor[across];
  if(!((closing[0] == current && closing[1] == 0) || (closing[1] == current && closing[0] == 0)))
    return {};
  return cycle;
}

// Whether the polygon `face` (vertex ids) turns counterclockwise around `normal`: the sign of
// its area vector about `center` along `normal`, exact.
inline bool is_counterclockwise(const std::vector<std::uint32_t>& face, const Exact_kernel::Point_3& center,
                                const Exact_kernel::Vector_3& normal, const std::vector<Exact_kernel::Point_3>& vertices)
{
  Exact_kernel::Vector_3 area(0, 0, 0);
  for(std::size_t k = 0; k < face.size(); ++k)
    area = area + CGAL::cross_product(vertices[face[k]] - center, vertices[face[(k + 1) % face.size()]] - center);
  return CGAL::sign(area * normal) != CGAL::NEGATIVE;
}

// Triangles of a polygon face (vertex positions in order, any orientation) by ear clipping on
// its projection onto the coordinate plane most orthogonal to its Newell normal, with exact
// predicates: a simple face gets a proper triangulation in its own orientation, as ears (a, b,
// c), each cutting b off what is left, in cutting order (the last is what remains). A face
// whose projection is not simple (a folded reconstruction) gets none (std::nullopt): the caller
// fans it around an added center vertex, whose new edges all end there, so its
// self-intersection shows. CGAL's triangulate_faces() crashed on such a face (its constrained
// triangulation with inexact constructions meets intersecting constraints).
template <typename Point_3>
std::optional<std::vector<std::array<std::size_t, 3>>> triangulate_polygon(const std::vector<Point_3>& corners)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::size_t k = corners.size();
  std::vector<std::array<std::size_t, 3>> triangles;
  std::array<double, 3> newell{0., 0., 0.};
  for(std::size_t i = 0; i < k; ++i) {
    const Point_3 &a = corners[i], &b = corners[(i + 1) % k];
    newell[0] += (a.y() - b.y()) * (a.z() + b.z());
    newell[1] += (a.z() - b.z()) * (a.x() + b.x());
    newell[2] += (a.x() - b.x()) * (a.y() + b.y());
  }
  int drop = 0;
  for(int c = 1; c < 3; ++c)
    if(std::abs(newell[c]) > std::abs(newell[drop]))
      drop = c;
  std::vector<K::Point_2> projected;
  for(const Point_3& p : corners)
    projected.emplace_back(p[(drop + 1) % 3], p[(drop + 2) % 3]);
  const CGAL::Polygon_2<K> polygon(projected.begin(), projected.end());
  if(k < 3 || !polygon.is_simple())
    return std::nullopt;
  const CGAL::Orientation turn = polygon.orientation(); // of the face's own order
  std::vector<std::size_t> left(k);
  std::iota(left.begin(), left.end(), std::size_t(0));
  while(left.size() > 3) {
    const std::size_t m = left.size();
    bool clipped = false;
    for(std::size_t i = 0; i < m && !clipped; ++i) {
      const std::size_t a = left[(i + m - 1) % m], b = left[i], c = left[(i + 1) % m];
      if(CGAL::orientation(projected[a], projected[b], projected[c]) != turn)
        continue; // a reflex or flat corner: no ear
      bool empty = true;
      for(std::size_t j : left)
        if(j != a && j != b && j != c &&
           CGAL::orientation(projected[a], projected[b], projected[j]) != -turn &&
           CGAL::orientation(projected[b], projected[c], projected[j]) != -turn &&
           CGAL::orientation(projected[c], projected[a], projected[j]) != -turn) {
          empty = false; // another corner inside or on the candidate ear
          break;
        }
      if(!empty)
        continue;
      triangles.push_back({a, b, c});
      left.erase(left.begin() + std::ptrdiff_t(i));
      clipped = true;
    }
    if(!clipped) // only flat corners left (collinear vertices): fan the rest
      break;
  }
  for(std::size_t i = 1; i + 1 < left.size(); ++i)
    triangles.push_back({left[0], left[i], left[i + 1]});
  return triangles;
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_POLYGONS_H
