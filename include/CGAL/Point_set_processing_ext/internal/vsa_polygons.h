// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_POLYGONS_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_POLYGONS_H

// The polygon geometry of the thesis's reconstruction (§5.3, Algorithm 4), with exact
// predicates: ordering proxies and vertices around an axis, cutting a cycle of proxies into
// triples, chaining a face's vertices along its boundary, and triangulating a face.

#include <CGAL/Point_set_processing_ext/internal/vector3.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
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

// The Newell normal of a polygon of k corners, corner_at(i) the i-th: twice its area times its
// unit normal, for any simple polygon, planar or nearly so.
template <typename CornerAt>
std::array<double, 3> newell_normal(std::size_t k, const CornerAt& corner_at)
{
  std::array<double, 3> n{0., 0., 0.};
  for(std::size_t i = 0; i < k; ++i) {
    const auto &a = corner_at(i), &b = corner_at((i + 1) % k);
    n[0] += (a.y() - b.y()) * (a.z() + b.z());
    n[1] += (a.z() - b.z()) * (a.x() + b.x());
    n[2] += (a.x() - b.x()) * (a.y() + b.y());
  }
  return n;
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
  const std::array<double, 3> newell = newell_normal(k, [&](std::size_t i) -> const Point_3& { return corners[i]; });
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
  // The ear cut is the roundest one (largest area over squared longest side): a corner almost on
  // the line of its neighbors is then cut with a far vertex, not as a sliver. Slivers on both
  // sides of an almost straight edge chain, one in each face, were the same three vertices
  // twice, which the self-intersection test rightly reports.
  const auto roundness = [&](std::size_t a, std::size_t b, std::size_t c) {
    const auto &pa = projected[a], &pb = projected[b], &pc = projected[c];
    const double area = std::abs(CGAL::to_double(CGAL::area(pa, pb, pc)));
    const double longest = (std::max)({CGAL::to_double(CGAL::squared_distance(pa, pb)),
                                       CGAL::to_double(CGAL::squared_distance(pb, pc)),
                                       CGAL::to_double(CGAL::squared_distance(pc, pa))});
    return longest > 0. ? area / longest : 0.;
  };
  while(left.size() > 3) {
    const std::size_t m = left.size();
    std::optional<std::size_t> best;
    double best_roundness = -1.;
    for(std::size_t i = 0; i < m; ++i) {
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
      const double r = roundness(a, b, c);
      if(r > best_roundness) {
        best = i;
        best_roundness = r;
      }
    }
    if(!best) // only flat corners left (collinear vertices): fan the rest
      break;
    const std::size_t i = *best;
    triangles.push_back({left[(i + m - 1) % m], left[i], left[(i + 1) % m]});
    left.erase(left.begin() + std::ptrdiff_t(i));
  }
  for(std::size_t i = 1; i + 1 < left.size(); ++i)
    triangles.push_back({left[0], left[i], left[i + 1]});
  return triangles;
}


// The faces of a polygon soup merged plane by plane: faces on one plane that share edges
// become one polygon where their union is a disk (its boundary one loop, no vertex of its
// inside used by another face, no inner edge shared with a third face); then a corner where
// exactly two polygons meet, on a straight line between the same two neighbors in both, is
// dropped from both. The points no polygon uses any more stay in `points`, unused. PolyFit
// returns its kept candidate faces as the other planes cut them: 374 polygons for the 24
// planes of a fandisk model, where the model has one face per flat patch (and the cuts cost
// triangles). Faces are on one plane when their Newell normals agree and their offsets differ
// by less than 1e-9 of the soup's extent: PolyFit's corners are constructions on its planes,
// rounded once.
template <typename Point_3>
void merge_coplanar_faces(const std::vector<Point_3>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  const std::size_t m = polygons.size();
  if(m < 2)
    return;
  Bbox_3 box;
  for(const Point_3& p : points)
    box += p.bbox();
  const double tolerance = 1e-9 * bbox_diagonal(box);
  std::vector<std::array<double, 4>> plane(m); // unit normal, offset
  for(std::size_t f = 0; f < m; ++f) {
    const auto& face = polygons[f];
    std::array<double, 3> n = newell_normal(face.size(), [&](std::size_t i) -> const Point_3& { return points[face[i]]; });
    std::array<double, 3> c{0., 0., 0.};
    for(std::size_t v : face)
      c = {c[0] + points[v].x(), c[1] + points[v].y(), c[2] + points[v].z()};
    const double length = std::sqrt(dot3(n, n));
    if(!(length > 0.)) {
      plane[f] = {0., 0., 0., std::numeric_limits<double>::quiet_NaN()}; // degenerate: merged with nothing
      continue;
    }
    for(double& v : n)
      v /= length;
    plane[f] = {n[0], n[1], n[2], dot3(n, c) / double(face.size())};
  }
  const auto coplanar = [&](std::size_t f, std::size_t g) {
    const auto &a = plane[f], &b = plane[g];
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] > 1. - 1e-12 && std::abs(a[3] - b[3]) <= tolerance;
  };
  // Undirected edges and the faces using them; vertices and the number of faces using them.
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> faces_of_edge;
  std::vector<std::size_t> faces_at(points.size(), 0);
  const auto key = [](std::size_t a, std::size_t b) { return std::make_pair((std::min)(a, b), (std::max)(a, b)); };
  for(std::size_t f = 0; f < m; ++f)
    for(std::size_t i = 0; i < polygons[f].size(); ++i) {
      faces_of_edge[key(polygons[f][i], polygons[f][(i + 1) % polygons[f].size()])].push_back(f);
      ++faces_at[polygons[f][i]];
    }
  // Groups: coplanar faces joined across edges that only they use.
  std::vector<std::size_t> parent(m);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const std::function<std::size_t(std::size_t)> root = [&](std::size_t f) {
    return parent[f] == f ? f : (parent[f] = root(parent[f]));
  };
  for(const auto& [edge, faces] : faces_of_edge)
    if(faces.size() == 2 && coplanar(faces[0], faces[1]))
      parent[root(faces[0])] = root(faces[1]);
  std::map<std::size_t, std::vector<std::size_t>> groups;
  for(std::size_t f = 0; f < m; ++f)
    groups[root(f)].push_back(f);

  std::vector<std::vector<std::size_t>> merged;
  for(const auto& [r, group] : groups) {
    if(group.size() == 1) {
      merged.push_back(polygons[group[0]]);
      continue;
    }
    // The group's boundary: its directed edges whose edge no other face of the group uses.
    std::map<std::size_t, std::size_t> uses_at;
    for(std::size_t f : group)
      for(std::size_t v : polygons[f])
        ++uses_at[v];
    std::map<std::size_t, std::size_t> next;
    bool disk = true;
    for(std::size_t f : group)
      for(std::size_t i = 0; i < polygons[f].size() && disk; ++i) {
        const std::size_t a = polygons[f][i], b = polygons[f][(i + 1) % polygons[f].size()];
        const std::vector<std::size_t>& users = faces_of_edge[key(a, b)];
        const auto inside = std::count_if(users.begin(), users.end(), [&, r = r](std::size_t g) { return root(g) == r; });
        if(inside == 1)
          disk = next.emplace(a, b).second; // a vertex starting two boundary edges: pinched
        else if(inside != 2 || users.size() != 2)
          disk = false; // an inner edge that a third face uses
      }
    std::vector<std::size_t> loop;
    if(disk && !next.empty()) {
      for(std::size_t v = next.begin()->first; loop.size() <= next.size();) {
        loop.push_back(v);
        const auto it = next.find(v);
        if(it == next.end()) {
          disk = false;
          break;
        }
        v = it->second;
        if(v == loop.front())
          break;
      }
      disk = disk && loop.size() == next.size();
    }
    for(const auto& [v, count] : uses_at) // an inside vertex must be the group's alone
      if(disk && !next.count(v) && count != faces_at[v])
        disk = false;
    if(disk)
      merged.push_back(std::move(loop));
    else
      for(std::size_t f : group)
        merged.push_back(polygons[f]);
  }

  // Straight corners between exactly two polygons, dropped from both. Straight: within the
  // tolerance of the segment of its neighbors. PolyFit's corners on one edge are each rounded,
  // and it makes corners a rounding apart (a tiny edge to a neighbor, whose direction is noise):
  // both are dropped, and the surface moves by less than the tolerance.
  const auto straight = [tolerance](const Point_3& a, const Point_3& v, const Point_3& b) {
    const std::array<double, 3> ab = {b.x() - a.x(), b.y() - a.y(), b.z() - a.z()};
    const std::array<double, 3> av = {v.x() - a.x(), v.y() - a.y(), v.z() - a.z()};
    const double length2 = dot3(ab, ab);
    const double t = length2 > 0. ? std::clamp(dot3(av, ab) / length2, 0., 1.) : 0.;
    const std::array<double, 3> off = {av[0] - t * ab[0], av[1] - t * ab[1], av[2] - t * ab[2]};
    return dot3(off, off) <= tolerance * tolerance;
  };
  std::vector<std::vector<std::size_t>> polygons_at(points.size());
  for(std::size_t f = 0; f < merged.size(); ++f)
    for(std::size_t v : merged[f])
      polygons_at[v].push_back(f);
  const auto neighbors_in = [&](std::size_t f, std::size_t v) {
    const auto& face = merged[f];
    const std::size_t k = face.size(), i = std::size_t(std::find(face.begin(), face.end(), v) - face.begin());
    return key(face[(i + k - 1) % k], face[(i + 1) % k]);
  };
  for(std::size_t v = 0; v < points.size(); ++v) {
    const auto& at = polygons_at[v];
    if(at.size() != 2 || merged[at[0]].size() <= 3 || merged[at[1]].size() <= 3)
      continue;
    const auto around = neighbors_in(at[0], v);
    if(around != neighbors_in(at[1], v) || !straight(points[around.first], points[v], points[around.second]))
      continue;
    for(std::size_t f : at)
      merged[f].erase(std::find(merged[f].begin(), merged[f].end(), v));
  }
  polygons = std::move(merged);
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_POLYGONS_H
