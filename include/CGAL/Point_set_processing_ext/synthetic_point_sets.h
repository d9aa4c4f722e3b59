// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_SYNTHETIC_POINT_SETS_H
#define CGAL_POINT_SET_PROCESSING_EXT_SYNTHETIC_POINT_SETS_H

/// \file synthetic_point_sets.h
/// Seeded synthetic point sets with exact normals and feature labels, the noise models the
/// thesis's experiments use, and Bridson's Poisson-disk sampling: the fixtures of tests, studies
/// and comparisons.

#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtSynthetic
/// A generated point set with its ground truth: one unit outward normal and one label per point.
/// At edges and corners the normal is the normalized sum of the incident face normals (what
/// averaging face normals of a mesh gives there).
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
struct Synthetic_point_set
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  std::vector<Point_3> points;        ///< the samples
  std::vector<Vector_3> normals;      ///< exact unit outward normals
  std::vector<Feature_label> labels;  ///< face / edge / corner

  std::size_t size() const { return points.size(); } ///< number of samples

  /// \cond SKIP_IN_MANUAL
  void add(const Point_3& p, const Vector_3& n, Feature_label label = Feature_label::face)
  {
    points.push_back(p);
    normals.push_back(n / std::sqrt(CGAL::to_double(n.squared_length())));
    labels.push_back(label);
  }
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {
using Default_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr double pi = 3.14159265358979323846;
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Samples the surface of the axis-aligned cube [-side/2, side/2]^3 on a regular grid of
/// `resolution` points per edge (6r^2 - 12r + 8 points; r = 20 gives 2,168).
///
/// With `low_density_sides`, the two faces orthogonal to z are sampled on every other grid line
/// (about a quarter of the points of the other faces), the set-up of thesis Fig. 6.7; their
/// boundary points still coincide with the other faces' samples, so edges stay sampled.
/// Labels: corner (8), edge, face. Deterministic (no randomness).
///
/// Throws `std::invalid_argument` if `resolution < 2` (or `< 3` and odd-spacing is impossible
/// with `low_density_sides`: then `resolution` must be odd) or `side` is not > 0.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_cube(std::size_t resolution, double side = 1.,
                                              bool low_density_sides = false)
{
  internal::require(resolution >= 2, "resolution", ">= 2", resolution);
  internal::require(std::isfinite(side) && side > 0., "side", "finite and > 0", side);
  if(low_density_sides)
    internal::require(resolution % 2 == 1 && resolution >= 3, "resolution",
                      "odd and >= 3 with low_density_sides", resolution);
  using Vector_3 = typename GeomTraits::Vector_3;
  const long last = long(resolution) - 1;
  std::set<std::array<long, 3>> lattice;
  for(int axis = 0; axis < 3; ++axis)
    for(long fixed : {0L, last}) {
      const long step = (low_density_sides && axis == 2) ? 2 : 1;
      for(long u = 0; u <= last; u += step)
        for(long v = 0; v <= last; v += step) {
          std::array<long, 3> c{};
          c[axis] = fixed;
          c[(axis + 1) % 3] = u;
          c[(axis + 2) % 3] = v;
          lattice.insert(c);
        }
    }
  Synthetic_point_set<GeomTraits> set;
  for(const auto& c : lattice) {
    double xyz[3];
    double normal[3] = {0., 0., 0.};
    int nb_extreme = 0;
    for(int a = 0; a < 3; ++a) {
      xyz[a] = side * (double(c[a]) / double(last) - 0.5);
      if(c[a] == 0 || c[a] == last) {
        normal[a] = c[a] == 0 ? -1. : 1.;
        ++nb_extreme;
      }
    }
    const Feature_label label = nb_extreme == 1   ? Feature_label::face
                                : nb_extreme == 2 ? Feature_label::edge
                                                  : Feature_label::corner;
    set.add({xyz[0], xyz[1], xyz[2]}, Vector_3(normal[0], normal[1], normal[2]), label);
  }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// `nb_points` points uniformly distributed on the sphere of radius `radius` centered at the
/// origin, normals p/radius. Throws if `nb_points == 0` or `radius` is not > 0.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_sphere(std::size_t nb_points, double radius = 1.,
                                                std::uint64_t seed = 1)
{
  internal::require(nb_points >= 1, "nb_points", ">= 1", nb_points);
  internal::require(std::isfinite(radius) && radius > 0., "radius", "finite and > 0", radius);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1., 1.), angle(0., 2. * internal::pi);
  Synthetic_point_set<GeomTraits> set;
  for(std::size_t i = 0; i < nb_points; ++i) {
    // Archimedes: z uniform in [-1, 1] and a uniform angle give the uniform area measure.
    const double z = unit(rng), phi = angle(rng), r = std::sqrt((std::max)(0., 1. - z * z));
    const typename GeomTraits::Vector_3 n(r * std::cos(phi), r * std::sin(phi), z);
    set.add(CGAL::ORIGIN + radius * n, n);
  }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// `nb_points` points uniformly distributed (by area) on the torus around the z axis with
/// major radius `major_radius` (center of the tube) and minor radius `minor_radius` (the
/// tube), outward normals. At the tube angle v (v = 0 on the outer equator) the principal
/// curvatures, positive where the surface bends away from the outward normal, are 1/r across
/// the tube and cos v / (R + r cos v) along it: negative on the inner half.
/// Throws unless 0 < `minor_radius` < `major_radius` and `nb_points` >= 1.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_torus(std::size_t nb_points, double major_radius = 1.,
                                               double minor_radius = 0.4, std::uint64_t seed = 1)
{
  internal::require(nb_points >= 1, "nb_points", ">= 1", nb_points);
  internal::require(std::isfinite(minor_radius) && minor_radius > 0., "minor_radius", "finite and > 0", minor_radius);
  internal::require(std::isfinite(major_radius) && major_radius > minor_radius, "major_radius",
                    "finite and > minor_radius", major_radius);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0., 2. * internal::pi), unit(0., 1.);
  Synthetic_point_set<GeomTraits> set;
  while(set.size() < nb_points) {
    // The area element is r (R + r cos v) du dv: accept v with probability (R + r cos v)/(R + r).
    const double u = angle(rng), v = angle(rng);
    if(unit(rng) * (major_radius + minor_radius) > major_radius + minor_radius * std::cos(v))
      continue;
    const typename GeomTraits::Vector_3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    const double ring = major_radius + minor_radius * std::cos(v);
    set.add({ring * std::cos(u), ring * std::sin(u), minor_radius * std::sin(v)}, n);
  }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// The cylinder of thesis §6.3.2: `nb_circles` circles of radius `radius` around the z axis,
/// `spacing` apart (from z = 0 up), each with `nb_per_circle` equally spaced points; defaults
/// 20 x 100 points, 0.1 apart, radius 1. Normals (x, y, 0)/radius, also on the two boundary
/// circles.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_cylinder(std::size_t nb_circles = 20,
                                                  std::size_t nb_per_circle = 100,
                                                  double spacing = 0.1, double radius = 1.)
{
  internal::require(nb_circles >= 1, "nb_circles", ">= 1", nb_circles);
  internal::require(nb_per_circle >= 3, "nb_per_circle", ">= 3", nb_per_circle);
  internal::require(std::isfinite(spacing) && spacing > 0., "spacing", "finite and > 0", spacing);
  internal::require(std::isfinite(radius) && radius > 0., "radius", "finite and > 0", radius);
  Synthetic_point_set<GeomTraits> set;
  for(std::size_t c = 0; c < nb_circles; ++c)
    for(std::size_t j = 0; j < nb_per_circle; ++j) {
      const double phi = 2. * internal::pi * double(j) / double(nb_per_circle);
      set.add({radius * std::cos(phi), radius * std::sin(phi), spacing * double(c)},
              {std::cos(phi), std::sin(phi), 0.});
    }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// The probabilistic thinning of §6.3.2: a point (x, y, z) is removed when a uniform draw
/// ρ ∈ [0, 1] satisfies ρ >= (x/R + 1)/2 + 0.05, R the largest |x| of the set (1 for the default
/// cylinder, where the rule is the thesis's (x + 1)/2 + 0.05). Keeps about 55 % of the
/// default cylinder (1,093 points on average in the thesis); density grows with x.
template <typename GeomTraits>
Synthetic_point_set<GeomTraits> thin_along_x(const Synthetic_point_set<GeomTraits>& set,
                                             std::uint64_t seed = 1)
{
  double extent = 0.;
  for(const auto& p : set.points)
    extent = (std::max)(extent, std::abs(CGAL::to_double(p.x())));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  Synthetic_point_set<GeomTraits> thinned;
  for(std::size_t i = 0; i < set.size(); ++i) {
    const double x = extent > 0. ? CGAL::to_double(set.points[i].x()) / extent : 0.;
    if(unit(rng) < (x + 1.) / 2. + 0.05)
      thinned.add(set.points[i], set.normals[i], set.labels[i]);
  }
  return thinned;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// A Gaussian bump z = height * exp(-(x^2 + y^2) / (2 width^2)) over [-1, 1]^2, sampled on a
/// `resolution` x `resolution` grid, exact normals (-f_x, -f_y, 1)/|.| (upward).
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_gaussian_bump(std::size_t resolution = 40,
                                                       double height = 0.5, double width = 0.25)
{
  internal::require(resolution >= 2, "resolution", ">= 2", resolution);
  internal::require(std::isfinite(height), "height", "finite", height);
  internal::require(std::isfinite(width) && width > 0., "width", "finite and > 0", width);
  Synthetic_point_set<GeomTraits> set;
  for(std::size_t i = 0; i < resolution; ++i)
    for(std::size_t j = 0; j < resolution; ++j) {
      const double x = -1. + 2. * double(i) / double(resolution - 1);
      const double y = -1. + 2. * double(j) / double(resolution - 1);
      const double f = height * std::exp(-(x * x + y * y) / (2. * width * width));
      const double fx = -x / (width * width) * f, fy = -y / (width * width) * f;
      set.add({x, y, f}, {-fx, -fy, 1.});
    }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// How `generate_unit_square()` places its points (thesis §6.3.3, Fig. 6.13).
enum class Square_sampling
{
  grid,     ///< a regular n x n grid including the boundary (22 x 22 = 484 in the thesis)
  uniform,  ///< n points, x and y uniform in [0, 1] (500 in the thesis)
  gaussian  ///< n points, x and y normal with mean 0.5 and s.d. 0.25, not truncated (500)
};

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Samples of the unit square in the plane z = 0, normals (0, 0, 1). For `grid`, `count` is
/// the number of points per side; otherwise the number of points. The Gaussian samples are not
/// clipped to the square: the thesis's 296.6 points on average in [0.2, 0.8]^2 out of 500 match
/// the untruncated distribution (500 * P(|Z| <= 1.2)^2 = 296.4).
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_unit_square(Square_sampling sampling, std::size_t count,
                                                     std::uint64_t seed = 1)
{
  internal::require(count >= (sampling == Square_sampling::grid ? 2u : 1u), "count",
                    ">= 2 for a grid, >= 1 otherwise", count);
  Synthetic_point_set<GeomTraits> set;
  const typename GeomTraits::Vector_3 up(0., 0., 1.);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0., 1.);
  std::normal_distribution<double> gaussian(0.5, 0.25);
  if(sampling == Square_sampling::grid) {
    for(std::size_t i = 0; i < count; ++i)
      for(std::size_t j = 0; j < count; ++j)
        set.add({double(i) / double(count - 1), double(j) / double(count - 1), 0.}, up);
    return set;
  }
  for(std::size_t i = 0; i < count; ++i) {
    const double x = sampling == Square_sampling::uniform ? uniform(rng) : gaussian(rng);
    const double y = sampling == Square_sampling::uniform ? uniform(rng) : gaussian(rng);
    set.add({x, y, 0.}, up);
  }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Two parallel square planes [0, 1]^2 at z = 0 and z = `gap`, each on a `resolution`^2 grid,
/// normals pointing away from each other: -z below, +z above (thesis Fig. 1.7). The first
/// resolution^2 points are the lower plane.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_parallel_planes(std::size_t resolution = 20,
                                                         double gap = 0.05)
{
  internal::require(resolution >= 2, "resolution", ">= 2", resolution);
  internal::require(std::isfinite(gap) && gap > 0., "gap", "finite and > 0", gap);
  Synthetic_point_set<GeomTraits> set;
  for(int plane = 0; plane < 2; ++plane)
    for(std::size_t i = 0; i < resolution; ++i)
      for(std::size_t j = 0; j < resolution; ++j)
        set.add({double(i) / double(resolution - 1), double(j) / double(resolution - 1),
                 plane == 0 ? 0. : gap},
                {0., 0., plane == 0 ? -1. : 1.});
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// The five regular polyhedra.
enum class Regular_polyhedron
{
  tetrahedron,  ///< 4 faces
  cube,         ///< 6 faces
  octahedron,   ///< 8 faces
  dodecahedron, ///< 12 faces
  icosahedron   ///< 20 faces
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Vertices (any scale) of a regular polyhedron centered at the origin.
inline std::vector<Vec3> polyhedron_vertices(Regular_polyhedron shape)
{
  const double phi = (1. + std::sqrt(5.)) / 2.;
  std::vector<Vec3> v;
  auto add_cyclic = [&](double a, double b) { // (0, ±a, ±b) and its cyclic permutations
    for(double s : {-1., 1.})
      for(double t : {-1., 1.}) {
        v.push_back({0., s * a, t * b});
        v.push_back({s * a, t * b, 0.});
        v.push_back({t * b, 0., s * a});
      }
  };
  auto add_cube = [&] {
    for(double x : {-1., 1.})
      for(double y : {-1., 1.})
        for(double z : {-1., 1.})
          v.push_back({x, y, z});
  };
  switch(shape) {
  case Regular_polyhedron::tetrahedron: v = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}; break;
  case Regular_polyhedron::cube: add_cube(); break;
  case Regular_polyhedron::octahedron: v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}; break;
  case Regular_polyhedron::dodecahedron: add_cube(); add_cyclic(1. / phi, phi); break;
  case Regular_polyhedron::icosahedron: add_cyclic(1., phi); break;
  }
  return v;
}

// Outward unit normals of the faces of the convex hull of `vertices` (a few dozen points: the
// planes through all triples that have every vertex on one side, deduplicated).
inline std::vector<Vec3> convex_face_normals(const std::vector<Vec3>& vertices)
{
  std::vector<Vec3> normals;
  const std::size_t n = vertices.size();
  for(std::size_t a = 0; a < n; ++a)
    for(std::size_t b = a + 1; b < n; ++b)
      for(std::size_t c = b + 1; c < n; ++c) {
        const Vec3 &p = vertices[a], &q = vertices[b], &r = vertices[c];
        const Vec3 e1{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, e2{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
        Vec3 nrm = cross3(e1, e2);
        if(dot3(nrm, nrm) < 1e-18)
          continue;
        nrm = normalized3(nrm);
        if(dot3(nrm, p) < 0.)
          nrm = {-nrm[0], -nrm[1], -nrm[2]}; // outward: the origin is inside
        const double offset = dot3(nrm, p);
        bool supporting = true;
        for(const Vec3& w : vertices)
          supporting = supporting && dot3(nrm, w) <= offset + 1e-9;
        bool known = false;
        for(const Vec3& m : normals)
          known = known || dot3(m, nrm) > 1. - 1e-9;
        if(supporting && !known)
          normals.push_back(nrm);
      }
  return normals;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Samples a regular polyhedron with circumradius 1 centered at the origin: its vertices
/// (label corner), points every `spacing` along each edge (label edge) and uniformly random
/// points on each face with density 1/spacing^2 per unit area, at least one per face
/// (label face). Face points carry the exact face normal.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_regular_polyhedron(Regular_polyhedron shape,
                                                            double spacing = 0.05,
                                                            std::uint64_t seed = 1)
{
  using internal::Vec3;
  internal::require(std::isfinite(spacing) && spacing > 0., "spacing", "finite and > 0", spacing);
  std::vector<Vec3> vertices = internal::polyhedron_vertices(shape);
  for(Vec3& v : vertices)
    v = internal::normalized3(v);
  const std::vector<Vec3> face_normals = internal::convex_face_normals(vertices);

  // Each face: the vertices on its supporting plane (maximal dot with the normal), in angular
  // order around the face center.
  std::vector<std::vector<std::size_t>> faces;
  for(const Vec3& n : face_normals) {
    double best = -1e300;
    for(const Vec3& v : vertices)
      best = (std::max)(best, internal::dot3(v, n));
    std::vector<std::size_t> face;
    for(std::size_t i = 0; i < vertices.size(); ++i)
      if(internal::dot3(vertices[i], n) > best - 1e-9)
        face.push_back(i);
    Vec3 center{0, 0, 0};
    for(std::size_t i : face)
      for(int c = 0; c < 3; ++c)
        center[c] += vertices[i][c] / double(face.size());
    const Vec3 u = internal::normalized3({vertices[face[0]][0] - center[0],
                                          vertices[face[0]][1] - center[1],
                                          vertices[face[0]][2] - center[2]});
    const Vec3 w{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    auto angle = [&](std::size_t i) {
      const Vec3 d{vertices[i][0] - center[0], vertices[i][1] - center[1], vertices[i][2] - center[2]};
      return std::atan2(internal::dot3(d, w), internal::dot3(d, u));
    };
    std::sort(face.begin(), face.end(), [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
    faces.push_back(face);
  }

  using Vector_3 = typename GeomTraits::Vector_3;
  auto sum_of_normals = [&](auto&& incident) {
    Vec3 s{0, 0, 0};
    for(std::size_t f = 0; f < faces.size(); ++f)
      if(incident(faces[f]))
        for(int c = 0; c < 3; ++c)
          s[c] += face_normals[f][c];
    return Vector_3(s[0], s[1], s[2]);
  };
  auto contains = [](const std::vector<std::size_t>& face, std::size_t v) {
    return std::find(face.begin(), face.end(), v) != face.end();
  };

  Synthetic_point_set<GeomTraits> set;
  for(std::size_t v = 0; v < vertices.size(); ++v)
    set.add({vertices[v][0], vertices[v][1], vertices[v][2]},
            sum_of_normals([&](const auto& face) { return contains(face, v); }),
            Feature_label::corner);

  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(const auto& face : faces)
    for(std::size_t j = 0; j < face.size(); ++j) {
      const std::size_t a = face[j], b = face[(j + 1) % face.size()];
      edges.insert({(std::min)(a, b), (std::max)(a, b)});
    }
  for(const auto& [a, b] : edges) {
    const Vec3 &pa = vertices[a], &pb = vertices[b];
    const double length = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                                    (pa[2] - pb[2]) * (pa[2] - pb[2]));
    const std::size_t nb_inner = std::size_t(std::floor(length / spacing));
    const Vector_3 normal =
      sum_of_normals([&](const auto& face) { return contains(face, a) && contains(face, b); });
    for(std::size_t s = 1; s < nb_inner; ++s) {
      const double t = double(s) / double(nb_inner);
      set.add({pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2])},
              normal, Feature_label::edge);
    }
  }

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  for(std::size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    // Fan triangulation around the first vertex; sample triangles proportionally to area.
    std::vector<double> areas;
    for(std::size_t j = 1; j + 1 < face.size(); ++j) {
      const Vec3 &p0 = vertices[face[0]], &p1 = vertices[face[j]], &p2 = vertices[face[j + 1]];
      const Vec3 e1{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, e2{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
      const Vec3 c{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      areas.push_back(0.5 * std::sqrt(internal::dot3(c, c)));
    }
    double total = 0.;
    for(double a : areas)
      total += a;
    const std::size_t nb_samples = (std::max)(std::size_t(1), std::size_t(std::lround(total / (spacing * spacing))));
    std::discrete_distribution<std::size_t> pick(areas.begin(), areas.end());
    const Vector_3 normal(face_normals[f][0], face_normals[f][1], face_normals[f][2]);
    for(std::size_t s = 0; s < nb_samples; ++s) {
      const std::size_t t = pick(rng) + 1;
      double r1 = unit(rng), r2 = unit(rng);
      if(r1 + r2 > 1.) { // fold the unit square onto the triangle
        r1 = 1. - r1;
        r2 = 1. - r2;
      }
      const Vec3 &p0 = vertices[face[0]], &p1 = vertices[face[t]], &p2 = vertices[face[t + 1]];
      set.add({p0[0] + r1 * (p1[0] - p0[0]) + r2 * (p2[0] - p0[0]),
               p0[1] + r1 * (p1[1] - p0[1]) + r2 * (p2[1] - p0[1]),
               p0[2] + r1 * (p1[2] - p0[2]) + r2 * (p2[2] - p0[2])},
              normal, Feature_label::face);
    }
  }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Samples the right prism over a simple polygon: the caps z = 0 and z = `height` over
/// `outline` (x, y corners of a simple polygon, either orientation) and one rectangular wall per
/// outline edge, with uniformly random points of density 1/spacing^2 per unit area (at least
/// one per face) and their exact outward face normals (label face), plus the 2|outline| corners
/// (label corner, normals blended as in `Synthetic_point_set`). Non-convex outlines give faces
/// that are not star-shaped about their centroids, e.g. a U, whose centroid lies in the notch:
/// the case of §5.3's limitation of the VSA reconstruction. Cap points are drawn by rejection
/// from the outline's bounding box (even-odd rule).
///
/// Throws `std::invalid_argument` if the outline has fewer than 3 corners or zero area, a
/// coordinate is not finite, or `height` or `spacing` is not finite and > 0.
template <typename GeomTraits = internal::Default_kernel>
Synthetic_point_set<GeomTraits> generate_prism(std::vector<std::array<double, 2>> outline, double height,
                                               double spacing = 0.05, std::uint64_t seed = 1)
{
  using Vector_3 = typename GeomTraits::Vector_3;
  internal::require(outline.size() >= 3, "outline", "at least 3 corners", outline.size());
  for(const auto& corner : outline)
    internal::require(std::isfinite(corner[0]) && std::isfinite(corner[1]), "outline", "finite coordinates",
                      "a non-finite coordinate");
  internal::require(std::isfinite(height) && height > 0., "height", "finite and > 0", height);
  internal::require(std::isfinite(spacing) && spacing > 0., "spacing", "finite and > 0", spacing);
  const std::size_t k = outline.size();
  double twice_area = 0.; // shoelace
  for(std::size_t i = 0; i < k; ++i)
    twice_area += outline[i][0] * outline[(i + 1) % k][1] - outline[(i + 1) % k][0] * outline[i][1];
  internal::require(twice_area != 0., "outline", "a polygon of non-zero area", 0.);
  if(twice_area < 0.) // counterclockwise from now on, so that wall normals point outward
    std::reverse(outline.begin(), outline.end());
  const double area = 0.5 * std::abs(twice_area);

  Synthetic_point_set<GeomTraits> set;
  const auto wall_normal = [&](std::size_t i) { // outward for a counterclockwise outline
    const auto &a = outline[i], &b = outline[(i + 1) % k];
    return Vector_3(b[1] - a[1], a[0] - b[0], 0.);
  };
  const auto unit_xy = [](const Vector_3& v) { return v / std::sqrt(CGAL::to_double(v.squared_length())); };
  for(std::size_t i = 0; i < k; ++i) {
    const Vector_3 sides = unit_xy(wall_normal((i + k - 1) % k)) + unit_xy(wall_normal(i));
    for(double z : {0., height})
      set.add({outline[i][0], outline[i][1], z}, sides + Vector_3(0., 0., z == 0. ? -1. : 1.), Feature_label::corner);
  }

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  const auto count_for = [&](double face_area) {
    return (std::max)(std::size_t(1), std::size_t(std::lround(face_area / (spacing * spacing))));
  };
  // Walls.
  for(std::size_t i = 0; i < k; ++i) {
    const auto &a = outline[i], &b = outline[(i + 1) % k];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const Vector_3 normal = wall_normal(i);
    for(std::size_t s = 0, count = count_for(length * height); s < count; ++s) {
      const double t = unit(rng), z = height * unit(rng);
      set.add({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), z}, normal);
    }
  }
  // Caps: uniform in the bounding box, kept inside the outline.
  double low[2] = {outline[0][0], outline[0][1]}, high[2] = {outline[0][0], outline[0][1]};
  for(const auto& corner : outline)
    for(int c = 0; c < 2; ++c) {
      low[c] = (std::min)(low[c], corner[c]);
      high[c] = (std::max)(high[c], corner[c]);
    }
  const auto inside = [&](double x, double y) { // even-odd rule
    bool in = false;
    for(std::size_t i = 0, j = k - 1; i < k; j = i++) {
      const auto &a = outline[i], &b = outline[j];
      if((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
        in = !in;
    }
    return in;
  };
  for(double z : {0., height}) {
    const Vector_3 normal(0., 0., z == 0. ? -1. : 1.);
    for(std::size_t accepted = 0, count = count_for(area); accepted < count;) {
      const double x = low[0] + unit(rng) * (high[0] - low[0]), y = low[1] + unit(rng) * (high[1] - low[1]);
      if(inside(x, y)) {
        set.add({x, y, z}, normal);
        ++accepted;
      }
    }
  }
  return set;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Direction of the displacement of `add_gaussian_noise()`.
enum class Noise_direction
{
  along_normal, ///< p + N(0, σ) n, n the ground-truth normal
  random        ///< p + N(0, σ) d, d a uniformly random unit direction per point
};

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Adds Gaussian noise of standard deviation `sigma_in_spacing` x ℓ to every point, where ℓ is
/// the mean 1-nearest-neighbor distance of the clean set (`compute_mean_spacing()`, k = 1),
/// the unit of the thesis's noise levels (σ ≈ 0.2 ℓ_nn etc.). Normals and labels stay the
/// clean ground truth. Returns ℓ. Throws if `sigma_in_spacing` is negative or not finite.
template <typename GeomTraits>
double add_gaussian_noise(Synthetic_point_set<GeomTraits>& set, double sigma_in_spacing,
                          Noise_direction direction = Noise_direction::along_normal,
                          std::uint64_t seed = 1)
{
  internal::require(std::isfinite(sigma_in_spacing) && sigma_in_spacing >= 0., "sigma_in_spacing",
                    "finite and >= 0", sigma_in_spacing);
  if(set.size() < 2)
    return 0.;
  const Kd_tree_search<GeomTraits> search(set.points);
  const double spacing = compute_mean_spacing<CGAL::Sequential_tag>(search, 1);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gaussian(0., sigma_in_spacing * spacing);
  std::normal_distribution<double> standard(0., 1.);
  for(std::size_t i = 0; i < set.size(); ++i) {
    typename GeomTraits::Vector_3 d = set.normals[i];
    if(direction == Noise_direction::random) {
      double x, y, z, l2;
      do { // a normalized standard Gaussian vector is uniform on the sphere
        x = standard(rng);
        y = standard(rng);
        z = standard(rng);
        l2 = x * x + y * y + z * z;
      } while(l2 < 1e-20);
      const double l = std::sqrt(l2);
      d = typename GeomTraits::Vector_3(x / l, y / l, z / l);
    }
    set.points[i] = set.points[i] + gaussian(rng) * d;
  }
  return spacing;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// `nb_outliers` points uniformly distributed in the axis-aligned bounding box of `points`: the
/// outliers of a scan, to append to a sample (they have no normal and no label). Throws if
/// `points` is empty while `nb_outliers` > 0.
template <typename Point_3>
std::vector<Point_3> uniform_outliers(const std::vector<Point_3>& points, std::size_t nb_outliers,
                                      std::uint64_t seed = 1)
{
  std::vector<Point_3> outliers;
  if(nb_outliers == 0)
    return outliers;
  internal::require(!points.empty(), "points", "not empty when outliers are asked for", "empty");
  const auto box = CGAL::bbox_3(points.begin(), points.end());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(box.xmin(), box.xmax()), y(box.ymin(), box.ymax()), z(box.zmin(), box.zmax());
  for(std::size_t i = 0; i < nb_outliers; ++i) {
    const double px = x(rng), py = y(rng), pz = z(rng); // in this order, whatever the compiler
    outliers.emplace_back(px, py, pz);
  }
  return outliers;
}

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Bridson's Poisson-disk ("blue noise") sampling of the rectangle [0, width] x [0, height]
/// (z = 0): no two samples closer than `radius`, each active sample tries `nb_tries` candidates
/// in the annulus [radius, 2 radius] before it retires (thesis §6.2, Fig. 6.6: 500 x 500,
/// radius 10, 30 tries). Returns the points; O(n) with a background grid of cell radius/√2.
template <typename GeomTraits = internal::Default_kernel>
std::vector<typename GeomTraits::Point_3>
poisson_disk_sample_rectangle(double width, double height, double radius,
                              std::size_t nb_tries = 30, std::uint64_t seed = 1)
{
  internal::require(std::isfinite(width) && width > 0., "width", "finite and > 0", width);
  internal::require(std::isfinite(height) && height > 0., "height", "finite and > 0", height);
  internal::require(std::isfinite(radius) && radius > 0., "radius", "finite and > 0", radius);
  internal::require(nb_tries >= 1, "nb_tries", ">= 1", nb_tries);
  const double cell = radius / std::sqrt(2.); // a cell holds at most one sample
  const std::size_t nx = std::size_t(std::ceil(width / cell)), ny = std::size_t(std::ceil(height / cell));
  internal::require(double(nx) * double(ny) < 1e9, "radius", "not tiny compared to the rectangle", radius);
  std::vector<long> grid(nx * ny, -1);
  std::vector<std::array<double, 2>> samples;
  std::vector<std::size_t> active;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0., 1.);

  auto cell_of = [&](double x, double y) {
    return std::pair<std::size_t, std::size_t>((std::min)(nx - 1, std::size_t(x / cell)),
                                               (std::min)(ny - 1, std::size_t(y / cell)));
  };
  auto insert = [&](double x, double y) {
    const auto [cx, cy] = cell_of(x, y);
    grid[cy * nx + cx] = long(samples.size());
    active.push_back(samples.size());
    samples.push_back({x, y});
  };
  auto is_free = [&](double x, double y) {
    const auto [cx, cy] = cell_of(x, y);
    for(std::size_t gy = cy >= 2 ? cy - 2 : 0; gy <= (std::min)(ny - 1, cy + 2); ++gy)
      for(std::size_t gx = cx >= 2 ? cx - 2 : 0; gx <= (std::min)(nx - 1, cx + 2); ++gx) {
        const long s = grid[gy * nx + gx];
        if(s >= 0) {
          const double dx = samples[s][0] - x, dy = samples[s][1] - y;
          if(dx * dx + dy * dy < radius * radius)
            return false;
        }
      }
    return true;
  };

  insert(unit(rng) * width, unit(rng) * height);
  while(!active.empty()) {
    const std::size_t slot = std::size_t(unit(rng) * double(active.size())) % active.size();
    const auto origin = samples[active[slot]];
    bool placed = false;
    for(std::size_t t = 0; t < nb_tries && !placed; ++t) {
      // Uniform in the annulus by area: r^2 uniform in [radius^2, 4 radius^2].
      const double r = radius * std::sqrt(1. + 3. * unit(rng));
      const double a = 2. * internal::pi * unit(rng);
      const double x = origin[0] + r * std::cos(a), y = origin[1] + r * std::sin(a);
      if(x >= 0. && x <= width && y >= 0. && y <= height && is_free(x, y)) {
        insert(x, y);
        placed = true;
      }
    }
    if(!placed) {
      active[slot] = active.back();
      active.pop_back();
    }
  }
  std::vector<typename GeomTraits::Point_3> points;
  points.reserve(samples.size());
  for(const auto& s : samples)
    points.emplace_back(s[0], s[1], 0.);
  return points;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_SYNTHETIC_POINT_SETS_H
