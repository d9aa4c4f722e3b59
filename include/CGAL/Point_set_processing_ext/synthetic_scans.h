// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_SYNTHETIC_SCANS_H
#define CGAL_POINT_SET_PROCESSING_EXT_SYNTHETIC_SCANS_H

/// \file synthetic_scans.h
/// A synthetic scan with known planes: an L-shaped building with a sloped roof, sampled the
/// way a scanner sees a building (noise along the surface normal, a density that varies over
/// the surface, clutter on no plane), for measuring a segmentation against the truth.

#include <CGAL/Point_set_processing_ext/internal/validation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtSynthetic
/// A point set with the planes it was sampled from.
template <typename GeomTraits>
struct Synthetic_scan
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  std::vector<Point_3> points;   ///< the samples, noise included
  std::vector<Vector_3> normals; ///< the true unit normal of each sample's plane (outward); zero for clutter
  std::vector<int> plane;        ///< the index of each sample's plane, -1 for clutter
  /// The planes, as (unit outward normal, offset d) with n · p = d on the plane.
  std::vector<std::pair<Vector_3, double>> planes;
  std::vector<Point_3> corners;  ///< the vertices of the model (where three or more planes meet)
  std::size_t size() const { return points.size(); } ///< number of samples
};

/// \ingroup PkgPointSetProcessingExtSynthetic
/// Samples a scan of an L-shaped building: the outline (0, 0), (10, 0), (10, 4), (4, 4),
/// (4, 8), (0, 8), six vertical walls, the ground z = 0 and one sloped roof z = 3 + 0.15 x over
/// the whole L: 8 planes and 12 corners, in a bounding box of diagonal about 13.6.
///
/// Points are uniformly random on each face, with a density that grows linearly along y from
/// a third of the densest to 1/`spacing`² at y = 8 (`density_ratio` = 3 gives the 3:1 of
/// scans seen from one side), then moved along their face normal by a Gaussian of standard
/// deviation `noise` × `spacing`. Then `clutter_share` × (the face samples) points are added
/// uniformly in the bounding box (vegetation, passers-by, noise of the scanner), with the
/// label -1. `normals` are the true ones; a scan has none, so pass PCA normals to a
/// segmentation. Deterministic for a given `seed`.
///
/// Throws `std::invalid_argument` if `spacing` is not finite and > 0, `noise` or
/// `clutter_share` is negative or not finite, or `density_ratio` is not finite and >= 1.
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
Synthetic_scan<GeomTraits> generate_l_building_scan(double spacing = 0.1, double noise = 0.3, double density_ratio = 3.,
                                                    double clutter_share = 0.03, std::uint64_t seed = 1)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  internal::require(std::isfinite(spacing) && spacing > 0., "spacing", "finite and > 0", spacing);
  internal::require(std::isfinite(noise) && noise >= 0., "noise", "finite and >= 0", noise);
  internal::require(std::isfinite(density_ratio) && density_ratio >= 1., "density_ratio", "finite and >= 1",
                    density_ratio);
  internal::require(std::isfinite(clutter_share) && clutter_share >= 0., "clutter_share", "finite and >= 0",
                    clutter_share);
  const std::vector<std::array<double, 2>> outline{{0., 0.}, {10., 0.}, {10., 4.}, {4., 4.}, {4., 8.}, {0., 8.}};
  constexpr double eave = 3., slope = 0.15, depth = 8., top = eave + slope * 10.;
  const auto roof = [&](double x) { return eave + slope * x; };
  const auto inside = [](double x, double y) { return x >= 0. && y >= 0. && x <= 10. && y <= 8. && !(x > 4. && y > 4.); };

  Synthetic_scan<GeomTraits> scan;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::normal_distribution<double> offset(0., noise * spacing);
  const double densest = 1. / (spacing * spacing);
  // The density at height-independent position y: from densest / ratio at y = 0 to densest.
  const auto keep = [&](double y) {
    const double share = (1. + (density_ratio - 1.) * y / depth) / density_ratio;
    return unit(random) < share;
  };
  const auto add = [&](double x, double y, double z, int plane) {
    const Vector_3& n = scan.planes[std::size_t(plane)].first;
    const double t = offset(random);
    scan.points.emplace_back(x + t * CGAL::to_double(n.x()), y + t * CGAL::to_double(n.y()), z + t * CGAL::to_double(n.z()));
    scan.normals.push_back(n);
    scan.plane.push_back(plane);
  };
  const auto add_plane = [&](double nx, double ny, double nz, double px, double py, double pz) {
    const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
    const Vector_3 n(nx / length, ny / length, nz / length);
    scan.planes.emplace_back(n, (nx * px + ny * py + nz * pz) / length);
    return int(scan.planes.size() - 1);
  };

  // The walls: outward normals of a counterclockwise outline.
  for(std::size_t e = 0; e < outline.size(); ++e) {
    const auto& a = outline[e];
    const auto& b = outline[(e + 1) % outline.size()];
    const double dx = b[0] - a[0], dy = b[1] - a[1], length = std::hypot(dx, dy);
    const int plane = add_plane(dy, -dx, 0., a[0], a[1], 0.);
    // Candidates at the densest rate over the wall's bounding rectangle, kept under the roof.
    const std::size_t candidates = std::size_t(std::ceil(length * top * densest));
    for(std::size_t c = 0; c < candidates; ++c) {
      const double u = unit(random), z = top * unit(random);
      const double x = a[0] + u * dx, y = a[1] + u * dy;
      if(z <= roof(x) && keep(y))
        add(x, y, z, plane);
    }
  }
  // The ground and the roof over the L (the roof's area is its footprint's times
  // sqrt(1 + slope²), so its candidates are drawn at that rate).
  const int ground = add_plane(0., 0., -1., 0., 0., 0.);
  const int roof_plane = add_plane(-slope, 0., 1., 0., 0., eave);
  for(const int plane : {ground, roof_plane}) {
    const double stretch = plane == ground ? 1. : std::sqrt(1. + slope * slope);
    const std::size_t candidates = std::size_t(std::ceil(10. * depth * stretch * densest));
    for(std::size_t c = 0; c < candidates; ++c) {
      const double x = 10. * unit(random), y = depth * unit(random);
      if(inside(x, y) && keep(y))
        add(x, y, plane == ground ? 0. : roof(x), plane);
    }
  }
  for(const auto& corner : outline) {
    scan.corners.emplace_back(corner[0], corner[1], 0.);
    scan.corners.emplace_back(corner[0], corner[1], roof(corner[0]));
  }
  // Clutter, uniform in the bounding box.
  const std::size_t clutter = std::size_t(std::round(clutter_share * double(scan.points.size())));
  for(std::size_t c = 0; c < clutter; ++c) {
    scan.points.emplace_back(10. * unit(random), depth * unit(random), top * unit(random));
    scan.normals.push_back(Vector_3(0., 0., 0.));
    scan.plane.push_back(-1);
  }
  return scan;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_SYNTHETIC_SCANS_H
