// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_VSA_RECONSTRUCT_SURFACE_H
#define CGAL_POINT_SET_PROCESSING_EXT_VSA_RECONSTRUCT_SURFACE_H

/// \file vsa_reconstruct_surface.h
/// The simplified polygonal reconstruction from the proxies of a VSA segmentation (thesis §5.3,
/// Algorithm 4), with exact constructions for the plane intersections and exact predicates for
/// every ordering decision.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/centroid.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtVsa
/// How `vsa_reconstruct_surface()` orders the vertices of a proxy's face.
enum class Vsa_face_ordering
{
  /// Along the region's boundary: consecutive vertices share a second proxy, the neighbor
  /// across that edge, so the face follows the order in which the region meets its neighbors.
  /// Right for any simple face, star-shaped or not (e.g. the U-shaped caps of a U prism). Where
  /// the triples do not chain that way, the face falls back to `angle_around_center`. The default.
  boundary_chain,
  /// The thesis's rule (§5.3): by angle around the region's centroid. Right only for faces that
  /// are star-shaped with respect to the centroid; a U-shaped face, whose centroid lies in its
  /// notch, comes out folded.
  angle_around_center
};

namespace defaults {
/// How the faces' corners are ordered when `vsa_face_ordering` is not given.
constexpr Vsa_face_ordering vsa_face_ordering = Vsa_face_ordering::boundary_chain;
} // namespace defaults

/// \ingroup PkgPointSetProcessingExtVsa
/// The result of `vsa_reconstruct_surface()`.
struct Vsa_reconstruction
{
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>; ///< output type

  Mesh polygon_mesh;  ///< one polygon per kept proxy (empty if the faces do not form a mesh)
  /// `polygon_mesh` with its faces triangulated: ear clipping with exact predicates, or, for a
  /// face that folds over itself, a fan around a vertex added at its corners' centroid
  Mesh triangle_mesh;
  std::vector<std::array<std::uint32_t, 3>> triples; ///< the triples of K, one per vertex
  std::vector<std::array<double, 3>> vertices;       ///< one per triple, in the same order (before merging)
  /// Proxies without a face: fewer than three vertices (fewer than three neighboring proxies,
  /// e.g. a proxy enclosed by another, Fig. 5.9b), or a boundary that visits a vertex twice.
  std::vector<std::uint32_t> dropped_proxies;
  /// Triples whose planes do not meet in one point, or meet farther than `vsa_max_vertex_offset`
  /// from the points that witnessed them (near-parallel planes, Fig. 5.9a): their vertex is the
  /// witnesses' centroid instead.
  std::vector<std::uint32_t> far_vertex_triples;
  bool is_polygon_mesh = false; ///< the faces form a (oriented) polygon mesh
  bool valid = false;           ///< `CGAL::is_valid_polygon_mesh(polygon_mesh)`
  bool closed = false;          ///< at least one face and no border edge
  bool self_intersecting = false; ///< `does_self_intersect(triangle_mesh)`
};

/// \cond SKIP_IN_MANUAL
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
/// \endcond

/// \ingroup PkgPointSetProcessingExtVsa
/// Builds the simplified polygonal surface of a VSA segmentation (thesis §5.3, Algorithm 4).
///
/// 1. K: for every point, the set of proxies its neighborhood (itself included) touches, when
///    there are at least three; sets contained in another set of K are removed.
/// 2. A set of more than three proxies is ordered around its mean normal (the proxies' region
///    centroids projected onto the plane through their barycenter) and cut into triples,
///    diagonal by diagonal, taking first the diagonal whose two planes meet closest to the
///    barycenter (the rule of Fig. 5.3, so that the surface does not fold over itself).
/// 3. Each triple gives a vertex: the meeting point of its three proxy planes (the plane of a
///    proxy passes through its region's centroid with normal N_i), constructed exactly. If the
///    planes do not meet in a point, or meet farther than `vsa_max_vertex_offset` times the
///    bounding-box diagonal from the centroid of the points that witnessed the triple, the
///    vertex is that centroid (reported in `far_vertex_triples`).
/// 4. Vertices closer than `vsa_vertex_merge_distance` are merged (the first one stays): where more
///    than three planes meet at a corner, the vertices of the triples of its cut lie a little
///    apart, and the tiny edges between them would fold.
/// 5. Each proxy's face (`vsa_face_ordering`): by default the vertices of its triples chained
///    through the neighbor proxies they share (consecutive vertices of a face share a second
///    proxy), which walks the region's boundary and needs no star-shaped face, then turned
///    counterclockwise around N_i by the exact sign of the polygon's area. Where the triples do
///    not chain (a neighbor in other than two of them), and with
///    `Vsa_face_ordering::angle_around_center`, they are ordered by exact angle around the
///    region's centroid, as the thesis does, which assumes a face star-shaped about it.
///    Proxies with fewer than three vertices, or whose boundary visits a vertex twice, get no
///    face.
///
/// The faces are then oriented and assembled into `polygon_mesh` when they form a polygon
/// mesh; the result reports validity, closedness and self-intersection.
///
/// \param points the points that were segmented, in the same order
/// \param segmentation the result of `vsa_segment_point_set()` on them
/// \param np `point_map`; `neighborhood` (whose proxies a point witnesses, default
///        `Neighborhood::k_nearest(20)`, twice the segmentation's graph: with 10, a corner of a
///        sampled cube was seen by no point); `vsa_max_vertex_offset` (0.1, a fraction of the
///        bounding-box diagonal); `vsa_vertex_merge_distance` (a length, default half the mean
///        distance of a point to its nearest neighbor: finer than the sampling resolves);
///        `vsa_face_ordering` (`Vsa_face_ordering::boundary_chain`)
/// \throws std::invalid_argument if the sizes differ, a label is out of range,
///         `vsa_max_vertex_offset` is not positive, or `vsa_vertex_merge_distance` is negative.
template <typename PointRange, typename NamedParameters = parameters::Default_named_parameters>
Vsa_reconstruction vsa_reconstruct_surface(const PointRange& points, const Vsa_segmentation& segmentation,
                                           const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Point_3 = typename Kernel::Point_3;
  using EK = internal::Exact_kernel;

  const double max_offset =
    double(internal::parameter_or(np, internal_np::vsa_max_vertex_offset, defaults::vsa_max_vertex_offset));
  internal::require(max_offset > 0., "vsa_max_vertex_offset", "> 0", max_offset);
  // Checked here, before any work; the default needs the spacing, computed below.
  const bool merge_distance_given = internal::has_parameter(np, internal_np::vsa_vertex_merge_distance);
  const double given_merge_distance = double(internal::parameter_or(np, internal_np::vsa_vertex_merge_distance, 0.));
  internal::require(given_merge_distance >= 0. && std::isfinite(given_merge_distance), "vsa_vertex_merge_distance",
                    ">= 0 and finite", given_merge_distance);
  const Neighborhood definition =
    internal::parameter_or(np, internal_np::neighborhood, Neighborhood::k_nearest(defaults::vsa_witness_k));
  const Vsa_face_ordering ordering =
    internal::parameter_or(np, internal_np::vsa_face_ordering, defaults::vsa_face_ordering);
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<Point_3> positions;
  for(const auto& item : points)
    positions.push_back(get(point_map, item));
  const std::size_t n = positions.size();
  const std::size_t m = segmentation.proxies.size();
  internal::require(segmentation.labels.size() == n, "segmentation", "of the same points", segmentation.labels.size());
  for(std::uint32_t label : segmentation.labels)
    internal::require(label < m, "segmentation", "labels below the number of proxies", label);

  Vsa_reconstruction result;
  // Region centroids and the proxy planes, exact.
  std::vector<std::array<double, 3>> centroid(m, {0., 0., 0.});
  std::vector<double> count(m, 0.);
  for(std::size_t j = 0; j < n; ++j) {
    const std::uint32_t i = segmentation.labels[j];
    for(int c = 0; c < 3; ++c)
      centroid[i][c] += CGAL::to_double(positions[j][c]);
    count[i] += 1.;
  }
  std::vector<EK::Point_3> centers(m);
  std::vector<EK::Vector_3> normals(m);
  std::vector<EK::Plane_3> planes(m);
  for(std::size_t i = 0; i < m; ++i) {
    for(int c = 0; c < 3; ++c)
      centroid[i][c] /= (std::max)(1., count[i]);
    centers[i] = EK::Point_3(centroid[i][0], centroid[i][1], centroid[i][2]);
    const auto& nn = segmentation.proxies[i].normal;
    normals[i] = EK::Vector_3(nn[0], nn[1], nn[2]);
    planes[i] = EK::Plane_3(centers[i], normals[i]);
  }
  const double diagonal = internal::bbox_diagonal(CGAL::bbox_3(positions.begin(), positions.end()));

  // 1. K with its witnesses, then only the maximal sets.
  const Kd_tree_search<Kernel> search(positions);
  const Neighborhoods neighborhoods =
    compute_neighborhoods<CGAL::Sequential_tag>(search, definition, {}, Neighbor_distances::dropped);
  std::map<std::vector<std::uint32_t>, std::vector<std::uint32_t>> witnessed; // set -> points
  for(std::uint32_t p = 0; p < n; ++p) {
    std::vector<std::uint32_t> seen{segmentation.labels[p]};
    const auto nbrs = neighborhoods.neighbors(p);
    for(std::size_t j = 0; j < nbrs.size(); ++j)
      seen.push_back(segmentation.labels[nbrs.index(j)]);
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    if(seen.size() >= 3)
      witnessed[seen].push_back(p);
  }
  std::vector<std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>>> maximal;
  for(const auto& [set, witnesses] : witnessed) {
    bool contained = false;
    for(const auto& [other, unused] : witnessed)
      if(other.size() > set.size() && std::includes(other.begin(), other.end(), set.begin(), set.end())) {
        contained = true;
        break;
      }
    if(!contained)
      maximal.emplace_back(set, witnesses);
  }

  // 2. Triples, each with the witnesses of its set.
  std::map<std::array<std::uint32_t, 3>, std::vector<std::uint32_t>> triples;
  for(const auto& [set, witnesses] : maximal) {
    std::vector<std::array<std::uint32_t, 3>> cut;
    if(set.size() == 3)
      cut.push_back({set[0], set[1], set[2]});
    else {
      EK::Vector_3 mean_normal(0, 0, 0);
      std::array<double, 3> barycenter{0., 0., 0.};
      for(std::uint32_t i : set) {
        mean_normal = mean_normal + normals[i];
        for(int c = 0; c < 3; ++c)
          barycenter[c] += centroid[i][c] / double(set.size());
      }
      const EK::Point_3 bar(barycenter[0], barycenter[1], barycenter[2]);
      std::vector<std::uint32_t> cycle = set;
      if(mean_normal != EK::Vector_3(0, 0, 0))
        internal::sort_around(cycle, bar, mean_normal, [&](std::uint32_t i) { return centers[i]; });
      internal::split_cycle(cycle, planes, bar, cut);
    }
    for(auto t : cut) {
      std::sort(t.begin(), t.end());
      auto& w = triples[t];
      w.insert(w.end(), witnesses.begin(), witnesses.end());
    }
  }

  // 3. Vertices.
  std::vector<std::vector<std::uint32_t>> vertices_of_proxy(m);
  std::vector<EK::Point_3> exact_vertices;
  for(const auto& [t, witnesses] : triples) {
    std::array<double, 3> mean{0., 0., 0.};
    for(std::uint32_t p : witnesses)
      for(int c = 0; c < 3; ++c)
        mean[c] += CGAL::to_double(positions[p][c]) / double(witnesses.size());
    const EK::Point_3 witness_centroid(mean[0], mean[1], mean[2]);
    EK::Point_3 vertex = witness_centroid;
    bool far = true;
    const auto meet = CGAL::intersection(planes[t[0]], planes[t[1]], planes[t[2]]);
    if(meet)
      if(const EK::Point_3* point = boost::get<EK::Point_3>(&*meet))
        if(CGAL::squared_distance(*point, witness_centroid) <= EK::FT(CGAL::square(max_offset * diagonal))) {
          vertex = *point;
          far = false;
        }
    const std::uint32_t id = std::uint32_t(result.triples.size());
    if(far)
      result.far_vertex_triples.push_back(id);
    result.triples.push_back(t);
    exact_vertices.push_back(vertex);
    result.vertices.push_back(
      {CGAL::to_double(vertex.x()), CGAL::to_double(vertex.y()), CGAL::to_double(vertex.z())});
    for(std::uint32_t i : t)
      vertices_of_proxy[i].push_back(id);
  }

  // Vertices closer than the merge distance are one: where more than three planes meet at a
  // corner, the triples of their cut meet there up to the tilt a few stray points give the
  // proxy normals (10^-3 of the diagonal on the icosahedron of the tests), and the edges
  // between such vertices, shorter than the sampling resolves, fold over each other.
  const double merge_distance =
    merge_distance_given ? given_merge_distance : 0.5 * compute_mean_spacing<CGAL::Sequential_tag>(search, 1);
  std::vector<std::uint32_t> merged_id(result.vertices.size());
  std::vector<std::uint32_t> representatives;
  for(std::uint32_t v = 0; v < result.vertices.size(); ++v) {
    merged_id[v] = std::uint32_t(representatives.size());
    for(std::uint32_t r = 0; r < representatives.size(); ++r) {
      const auto &a = result.vertices[v], &b = result.vertices[representatives[r]];
      if(CGAL::square(a[0] - b[0]) + CGAL::square(a[1] - b[1]) + CGAL::square(a[2] - b[2]) <=
         CGAL::square(merge_distance)) {
        merged_id[v] = r;
        break;
      }
    }
    if(merged_id[v] == representatives.size())
      representatives.push_back(v);
  }

  // 4. Faces, counterclockwise around N_i.
  std::vector<std::vector<std::size_t>> polygons;
  for(std::uint32_t i = 0; i < m; ++i) {
    std::vector<std::uint32_t> face;
    if(ordering == Vsa_face_ordering::boundary_chain)
      face = internal::face_cycle(i, vertices_of_proxy[i], result.triples);
    if(face.empty()) { // by angle around the centroid (star-shaped faces)
      face = vertices_of_proxy[i];
      internal::sort_around(face, centers[i], normals[i], [&](std::uint32_t v) { return exact_vertices[v]; });
    } else if(!internal::is_counterclockwise(face, centers[i], normals[i], exact_vertices))
      std::reverse(face.begin(), face.end());
    std::vector<std::size_t> polygon;
    for(std::uint32_t v : face)
      if(polygon.empty() || polygon.back() != merged_id[v])
        polygon.push_back(merged_id[v]);
    while(polygon.size() > 1 && polygon.back() == polygon.front())
      polygon.pop_back();
    std::vector<std::size_t> sorted = polygon;
    std::sort(sorted.begin(), sorted.end());
    // Fewer than three vertices, or a vertex twice (the face touches itself after merging or
    // when its triples do not chain): no face. CGAL's soup orientation needs simple polygons.
    if(polygon.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      result.dropped_proxies.push_back(i);
      continue;
    }
    polygons.push_back(std::move(polygon));
  }

  std::vector<Vsa_reconstruction::Mesh::Point> soup_points;
  for(std::uint32_t r : representatives)
    soup_points.emplace_back(result.vertices[r][0], result.vertices[r][1], result.vertices[r][2]);
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::orient_polygon_soup(soup_points, polygons); // may duplicate points at non-manifold spots
  result.is_polygon_mesh = PMP::is_polygon_soup_a_polygon_mesh(polygons);
  if(result.is_polygon_mesh) {
    PMP::polygon_soup_to_polygon_mesh(soup_points, polygons, result.polygon_mesh);
    result.valid = CGAL::is_valid_polygon_mesh(result.polygon_mesh);
    result.closed = result.polygon_mesh.number_of_faces() > 0 && CGAL::is_closed(result.polygon_mesh);
    // Triangulated in the mesh by face splits, which may join two vertices that an edge of
    // another face joins already (a polygon soup could not hold that edge twice).
    using Mesh = Vsa_reconstruction::Mesh;
    Mesh& triangles = result.triangle_mesh;
    triangles = result.polygon_mesh;
    const std::vector<Mesh::Face_index> faces(triangles.faces().begin(), triangles.faces().end());
    for(Mesh::Face_index f : faces) {
      std::vector<Mesh::Vertex_index> cycle;
      std::vector<Mesh::Point> corners;
      for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(triangles.halfedge(f), triangles)) {
        cycle.push_back(triangles.target(h));
        corners.push_back(triangles.point(triangles.target(h)));
      }
      const auto ears = internal::triangulate_polygon(corners);
      if(!ears) { // folded: a fan around its centroid
        const Mesh::Halfedge_index spoke = CGAL::Euler::add_center_vertex(triangles.halfedge(f), triangles);
        triangles.point(triangles.target(spoke)) = CGAL::centroid(corners.begin(), corners.end());
        continue;
      }
      Mesh::Face_index rest = f;
      for(std::size_t e = 0; e + 1 < ears->size(); ++e) { // the last ear is what remains
        Mesh::Halfedge_index into_a, into_c;
        for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(triangles.halfedge(rest), triangles)) {
          if(triangles.target(h) == cycle[(*ears)[e][0]])
            into_a = h;
          if(triangles.target(h) == cycle[(*ears)[e][2]])
            into_c = h;
        }
        rest = triangles.face(CGAL::Euler::split_face(into_a, into_c, triangles)); // a -> c; the ear splits off
      }
    }
    result.self_intersecting = PMP::does_self_intersect(result.triangle_mesh);
  }
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_VSA_RECONSTRUCT_SURFACE_H
