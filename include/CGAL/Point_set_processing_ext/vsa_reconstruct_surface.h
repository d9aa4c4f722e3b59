// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_VSA_RECONSTRUCT_SURFACE_H
#define CGAL_POINT_SET_PROCESSING_EXT_VSA_RECONSTRUCT_SURFACE_H

/// \file vsa_reconstruct_surface.h
/// The simplified polygonal reconstruction from the proxies of a VSA segmentation (thesis §5.3,
/// Algorithm 4), with exact constructions for the plane intersections and exact predicates for
/// every ordering decision; or CGAL's PolyFit on the proxies, where that surface is not usable.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vsa_polygons.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/mixed_integer_program_traits.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygonal_surface_reconstruction.h>
#include <CGAL/assertions.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/centroid.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <optional>
#include <set>
#include <string>
#include <tuple>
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

/// \ingroup PkgPointSetProcessingExtVsa
/// Which surface `vsa_reconstruct_surface()` builds.
enum class Vsa_reconstruction_method
{
  /// The thesis's surface (§5.3, Algorithm 4) when it is closed, manifold and free of
  /// self-intersections, else PolyFit's. The default: Algorithm 4 keeps the proxies' own
  /// corners where it succeeds, and on scans, where it seldom does, PolyFit still gives a
  /// watertight model.
  automatic,
  /// Algorithm 4 only, whatever its result (the flags say what it is).
  thesis,
  /// CGAL's `Polygonal_surface_reconstruction` (PolyFit) on the proxies' planes: the planes are
  /// fitted to each region's points, cut into candidate faces, and a mixed-integer program
  /// chooses the faces of a closed, manifold surface.
  polyfit
};

/// \ingroup PkgPointSetProcessingExtVsa
/// The name of a method, as `psx vsa --json` prints it: "automatic", "thesis" or "polyfit".
inline const char* to_string(Vsa_reconstruction_method method)
{
  switch(method) {
  case Vsa_reconstruction_method::thesis: return "thesis";
  case Vsa_reconstruction_method::polyfit: return "polyfit";
  case Vsa_reconstruction_method::automatic: break;
  }
  return "automatic";
}

namespace defaults {
/// How the faces' corners are ordered when `vsa_face_ordering` is not given.
constexpr Vsa_face_ordering vsa_face_ordering = Vsa_face_ordering::boundary_chain;
/// The surface built when `vsa_reconstruction` is not given.
constexpr Vsa_reconstruction_method vsa_reconstruction = Vsa_reconstruction_method::automatic;
} // namespace defaults

/// \ingroup PkgPointSetProcessingExtVsa
/// The result of `vsa_reconstruct_surface()`.
struct Vsa_reconstruction
{
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>; ///< output type

  /// The surface: one polygon per kept proxy (Algorithm 4) or PolyFit's faces; empty if the
  /// faces do not form a mesh, or if `automatic` found no usable surface.
  Mesh polygon_mesh;
  /// `polygon_mesh` with its faces triangulated: ear clipping with exact predicates, or, for a
  /// face that folds over itself, a fan around a vertex added at its corners' centroid
  Mesh triangle_mesh;
  /// The method that built `polygon_mesh` (`thesis` or `polyfit`; with `automatic`, the last
  /// one tried).
  Vsa_reconstruction_method method = Vsa_reconstruction_method::thesis;
  /// Empty when `polygon_mesh` is closed, manifold (a valid polygon mesh) and free of
  /// self-intersections; else why not, for each method tried ("thesis: open; polyfit: ...").
  std::string failure;
  Mip_report mip; ///< PolyFit's solve (`status` stays `failed` when PolyFit was not run)
  // Algorithm 4's intermediate results (empty when only PolyFit ran):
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

  /// Whether `polygon_mesh` is closed, manifold and free of self-intersections.
  bool usable() const { return failure.empty(); }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The named parameters of vsa_reconstruct_surface(), read and checked once, before any work.
struct Vsa_surface_params
{
  Vsa_reconstruction_method method = defaults::vsa_reconstruction;
  double max_offset = defaults::vsa_max_vertex_offset;
  std::optional<double> merge_distance; // default: from the spacing, computed with the surface
  Neighborhood witnesses = Neighborhood::k_nearest(defaults::vsa_witness_k);
  Vsa_face_ordering ordering = defaults::vsa_face_ordering;
  Mip_solver solver = defaults::vsa_mip_solver;
  double time_limit = defaults::vsa_mip_time_limit;
  std::size_t max_planes = defaults::vsa_polyfit_max_planes;
};

template <typename NamedParameters>
Vsa_surface_params vsa_surface_params(const NamedParameters& np)
{
  Vsa_surface_params p;
  p.method = parameter_or(np, internal_np::vsa_reconstruction, p.method);
  p.max_offset = double(parameter_or(np, internal_np::vsa_max_vertex_offset, p.max_offset));
  require(p.max_offset > 0., "vsa_max_vertex_offset", "> 0", p.max_offset);
  if(has_parameter(np, internal_np::vsa_vertex_merge_distance)) {
    p.merge_distance = double(parameter_or(np, internal_np::vsa_vertex_merge_distance, 0.));
    require(*p.merge_distance >= 0. && std::isfinite(*p.merge_distance), "vsa_vertex_merge_distance",
            ">= 0 and finite", *p.merge_distance);
  }
  p.witnesses = parameter_or(np, internal_np::neighborhood, p.witnesses);
  p.ordering = parameter_or(np, internal_np::vsa_face_ordering, p.ordering);
  p.solver = parameter_or(np, internal_np::vsa_mip_solver, p.solver);
  p.time_limit = double(parameter_or(np, internal_np::vsa_mip_time_limit, p.time_limit));
  require(p.time_limit > 0., "vsa_mip_time_limit", "> 0 seconds (infinity: none)", p.time_limit);
  p.max_planes = std::size_t(parameter_or(np, internal_np::vsa_polyfit_max_planes, p.max_planes));
  return p;
}

// The surface `method` built as a polygon soup, into `result`: the soup oriented and, when it
// is a polygon mesh, `polygon_mesh`; then validity, closedness, the triangulation and
// self-intersection, and `failure`: what keeps it from being a closed, manifold,
// intersection-free surface.
inline void assemble_surface(std::vector<Vsa_reconstruction::Mesh::Point>& soup_points,
                             std::vector<std::vector<std::size_t>>& polygons, Vsa_reconstruction_method method,
                             Vsa_reconstruction& result)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  result.method = method;
  PMP::orient_polygon_soup(soup_points, polygons); // may duplicate points at non-manifold spots
  result.is_polygon_mesh = PMP::is_polygon_soup_a_polygon_mesh(polygons);
  if(result.is_polygon_mesh)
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
  std::string problem;
  if(!result.is_polygon_mesh)
    problem = "the faces do not form a polygon mesh";
  else if(result.polygon_mesh.number_of_faces() == 0)
    problem = "no face";
  else if(!result.valid)
    problem = "not a valid polygon mesh";
  else if(!result.closed)
    problem = "open";
  else if(result.self_intersecting)
    problem = "self-intersecting";
  result.failure = problem.empty() ? std::string() : std::string(to_string(method)) + ": " + problem;
}

// Algorithm 4 on `positions` (see vsa_reconstruct_surface()).
template <typename Kernel>
Vsa_reconstruction vsa_thesis_surface(const std::vector<typename Kernel::Point_3>& positions,
                                      const Vsa_segmentation& segmentation, const Vsa_surface_params& params)
{
  using EK = Exact_kernel;
  const std::size_t n = positions.size();
  const std::size_t m = segmentation.proxies.size();
  const double max_offset = params.max_offset;
  const Neighborhood& definition = params.witnesses;
  const Vsa_face_ordering ordering = params.ordering;
  Vsa_reconstruction result;
  // Region centroids and the proxy planes, exact.
  std::vector<std::array<double, 3>> centroid(m, {0., 0., 0.});
  std::vector<double> count(m, 0.);
  for(std::size_t j = 0; j < n; ++j) {
    const std::uint32_t i = segmentation.labels[j];
    if(i == Vsa_segmentation::unassigned)
      continue;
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
    // The proxies p and its neighbors belong to; unassigned points witness no proxy.
    std::vector<std::uint32_t> seen{segmentation.labels[p]};
    const auto nbrs = neighborhoods.neighbors(p);
    for(std::size_t j = 0; j < nbrs.size(); ++j)
      seen.push_back(segmentation.labels[nbrs.index(j)]);
    seen.erase(std::remove(seen.begin(), seen.end(), Vsa_segmentation::unassigned), seen.end());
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
    params.merge_distance ? *params.merge_distance : 0.5 * compute_mean_spacing<CGAL::Sequential_tag>(search, 1);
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
  assemble_surface(soup_points, polygons, Vsa_reconstruction_method::thesis, result);
  return result;
}
// PolyFit on the regions: a region of at least three points gives a plane (PolyFit fits it to
// the region's points itself); smaller regions take no part. `normals` are per point.
template <typename Kernel>
Vsa_reconstruction vsa_polyfit_surface(const std::vector<typename Kernel::Point_3>& positions,
                                       const std::vector<std::array<double, 3>>& normals,
                                       const Vsa_segmentation& segmentation, const Vsa_surface_params& params)
{
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_with_plane = std::tuple<Epick::Point_3, Epick::Vector_3, int>;
  Vsa_reconstruction result;
  result.method = Vsa_reconstruction_method::polyfit;
  // The solver asked for, or the other one if only that is compiled in.
  const Mip_solver other = params.solver == Mip_solver::cbc ? Mip_solver::glpk : Mip_solver::cbc;
  const Mip_solver solver = is_available(params.solver) ? params.solver : other;
  if(!is_available(solver)) {
    result.failure = "polyfit: no mixed-integer solver compiled in (CGAL_POINT_SET_PROCESSING_EXT_USE_CBC or "
                     "CGAL_USE_GLPK; CMake: link CGAL::Point_set_processing_ext_MIP)";
    return result;
  }
  // Planes numbered densely over the regions that have one.
  std::vector<std::size_t> region_size(segmentation.proxies.size(), 0);
  for(std::uint32_t label : segmentation.labels)
    if(label != Vsa_segmentation::unassigned)
      ++region_size[label];
  std::vector<int> plane_of(region_size.size(), -1);
  int planes = 0;
  for(std::size_t i = 0; i < region_size.size(); ++i)
    if(region_size[i] >= 3)
      plane_of[i] = planes++;
  if(std::size_t(planes) > params.max_planes) {
    result.failure = "polyfit: " + std::to_string(planes) + " planes, more than vsa_polyfit_max_planes (" +
                     std::to_string(params.max_planes) + ")";
    return result;
  }
  std::vector<Point_with_plane> data;
  // The points moved by up to 1e-6 of the diagonal, by a fixed pseudo-random draw. PolyFit's
  // confidences come from 2D alpha shapes of each plane's points, and a CAD mesh's vertices lie
  // on grids: cocircular, with many Delaunay triangulations, of which CGAL builds the one its
  // insertion order leads to, and PolyFit orders by addresses. On the fandisk's 24 planes the
  // model then changed from one process to the next (a hull of 14 faces far from the points,
  // or 54 faces at the 60 s time limit); moved, the program solved to its optimum in 4-6 s, to
  // 41 faces, in every run. Far below any distance a study reports.
  const double jitter = 1e-6 * bbox_diagonal(CGAL::bbox_3(positions.begin(), positions.end()));
  std::mt19937_64 draw(1);
  std::uniform_real_distribution<double> unit(-jitter, jitter);
  data.reserve(positions.size());
  for(std::size_t j = 0; j < positions.size(); ++j) {
    const auto& p = positions[j];
    const double x = CGAL::to_double(p.x()) + unit(draw), y = CGAL::to_double(p.y()) + unit(draw);
    data.emplace_back(Epick::Point_3(x, y, CGAL::to_double(p.z()) + unit(draw)),
                      Epick::Vector_3(normals[j][0], normals[j][1], normals[j][2]),
                      segmentation.labels[j] == Vsa_segmentation::unassigned ? -1 : plane_of[segmentation.labels[j]]);
  }
  Vsa_reconstruction::Mesh polyfit_faces;
  bool built = false;
  std::string error;
  try {
    CGAL::Polygonal_surface_reconstruction<Epick> polyfit(data, CGAL::Nth_of_tuple_property_map<0, Point_with_plane>(),
                                                          CGAL::Nth_of_tuple_property_map<1, Point_with_plane>(),
                                                          CGAL::Nth_of_tuple_property_map<2, Point_with_plane>());
    if(polyfit.error_message().empty()) {
      const Mip_solve_scope scope(params.time_limit, &result.mip);
#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC)
      if(solver == Mip_solver::cbc)
        built = polyfit.template reconstruct<CBC_traits<double>>(polyfit_faces);
#endif
#if defined(CGAL_USE_GLPK)
      if(solver == Mip_solver::glpk)
        built = polyfit.template reconstruct<GLPK_time_limited_traits<double>>(polyfit_faces);
#endif
    }
    error = polyfit.error_message();
  }
  catch(const CGAL::Failure_exception& e) { // a CGAL assertion in PolyFit (debug builds): its input degenerate
    result.failure = std::string("polyfit: CGAL failed (") + e.what() + ")";
    return result;
  }
  if(!built) {
    const bool solved = result.mip.status == Mip_status::optimal || result.mip.status == Mip_status::feasible_at_time_limit;
    result.failure = "polyfit: " + (solved || result.mip.solver.empty()
                                      ? error
                                      : std::string(to_string(solver)) + " " + to_string(result.mip.status));
    return result;
  }
  // PolyFit's faces are the kept candidate faces, each with its own copy of the edges it
  // shares (a candidate edge can join four faces): glued by their identical corners, then
  // merged into one polygon per flat patch.
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Vsa_reconstruction::Mesh::Point> soup_points;
  std::vector<std::vector<std::size_t>> polygons;
  PMP::polygon_mesh_to_polygon_soup(polyfit_faces, soup_points, polygons);
  PMP::merge_duplicate_points_in_polygon_soup(soup_points, polygons);
  merge_coplanar_faces(soup_points, polygons);
  PMP::remove_isolated_points_in_polygon_soup(soup_points, polygons); // the merged faces' inner corners
  assemble_surface(soup_points, polygons, Vsa_reconstruction_method::polyfit, result);
  return result;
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
/// That is `Vsa_reconstruction_method::thesis`. With `polyfit`, the surface is CGAL's PolyFit
/// (`Polygonal_surface_reconstruction`) on the regions of at least three points, its program
/// solved by `vsa_mip_solver` within `vsa_mip_time_limit` seconds (the best feasible solution
/// when the time runs out); PolyFit's kept candidate faces, which the other planes cut apart,
/// are merged into one polygon per flat patch (where the patch is a disk), and corners left
/// on a straight edge between two faces are dropped. PolyFit reads the points moved by up to
/// 1e-6 of the bounding-box diagonal (a fixed draw), which makes grid-like input generic: its
/// model is then the same from run to run. With `automatic`, the default, Algorithm 4's surface is returned when
/// it is closed, manifold and free of self-intersections, else PolyFit's; when neither is,
/// `polygon_mesh` is empty. `failure` says why a surface is not usable, for each method tried.
///
/// \param points the points that were segmented, in the same order
/// \param segmentation the result of `vsa_segment_point_set()` on them
/// \param np `point_map`; `neighborhood` (whose proxies a point witnesses, default
///        `Neighborhood::k_nearest(20)`, twice the segmentation's graph: with 10, a corner of a
///        sampled cube was seen by no point); `vsa_max_vertex_offset` (0.1, a fraction of the
///        bounding-box diagonal); `vsa_vertex_merge_distance` (a length, default half the mean
///        distance of a point to its nearest neighbor: finer than the sampling resolves);
///        `vsa_face_ordering` (`Vsa_face_ordering::boundary_chain`); `vsa_reconstruction`
///        (`Vsa_reconstruction_method::automatic`); `normal_map` (PolyFit's normals; without
///        one, each point takes its proxy's normal); `vsa_mip_solver` (`Mip_solver::cbc`; the
///        other one when only that is compiled in); `vsa_mip_time_limit` (60 s);
///        `vsa_polyfit_max_planes` (64: PolyFit is not tried on more planes)
/// \throws std::invalid_argument if the sizes differ, a label is out of range,
///         `vsa_max_vertex_offset` is not positive, `vsa_vertex_merge_distance` is negative, or
///         `vsa_mip_time_limit` is not positive.
template <typename PointRange, typename NamedParameters = parameters::Default_named_parameters>
Vsa_reconstruction vsa_reconstruct_surface(const PointRange& points, const Vsa_segmentation& segmentation,
                                           const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Point_3 = typename Kernel::Point_3;

  const internal::Vsa_surface_params params = internal::vsa_surface_params(np);
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<Point_3> positions;
  for(const auto& item : points)
    positions.push_back(get(point_map, item));
  const std::size_t m = segmentation.proxies.size();
  internal::require(segmentation.labels.size() == positions.size(), "segmentation", "of the same points",
                    segmentation.labels.size());
  for(std::uint32_t label : segmentation.labels)
    internal::require(label < m || label == Vsa_segmentation::unassigned, "segmentation",
                      "labels below the number of proxies, or unassigned", label);

  Vsa_reconstruction thesis;
  if(params.method != Vsa_reconstruction_method::polyfit) {
    thesis = internal::vsa_thesis_surface<Kernel>(positions, segmentation, params);
    if(params.method == Vsa_reconstruction_method::thesis || thesis.usable())
      return thesis;
  }
  // PolyFit reads a normal per point: the input's, else the point's proxy normal.
  std::vector<std::array<double, 3>> normals;
  if constexpr(NP_helper::has_normal_map()) {
    const auto normal_map = NP_helper::get_normal_map(points, np);
    for(const auto& item : points) {
      const auto n = get(normal_map, item);
      normals.push_back({CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())});
    }
  }
  else
    for(std::uint32_t label : segmentation.labels) // PolyFit reads no normal of an unassigned point
      normals.push_back(label == Vsa_segmentation::unassigned ? std::array<double, 3>{0., 0., 1.}
                                                              : segmentation.proxies[label].normal);
  Vsa_reconstruction fitted = internal::vsa_polyfit_surface<Kernel>(positions, normals, segmentation, params);
  if(params.method == Vsa_reconstruction_method::automatic && !fitted.usable()) {
    // Neither is usable: no surface, and both reasons.
    fitted.failure = thesis.failure + "; " + fitted.failure;
    fitted.polygon_mesh.clear();
    fitted.triangle_mesh.clear();
  }
  return fitted;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_VSA_RECONSTRUCT_SURFACE_H
