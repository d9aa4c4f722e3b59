// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_QUALITY_METRICS_H
#define CGAL_POINT_SET_PROCESSING_EXT_QUALITY_METRICS_H

/// \file quality_metrics.h
/// The error measures of thesis §8.4 for comparing denoising and smoothing algorithms: the mean
/// angular deviation MAD (8.20), the shrinkage measure E_v (8.18), the area-weighted vertex
/// distance D_v (8.19) on a reconstructed surface, plain point-to-surface and point-to-points
/// distances, and the adjusted Rand index of two segmentations.

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/squared_distance_3.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtMetrics
/// The adjusted Rand index (Hubert and Arabie, 1985) of two labelings of the same items: the
/// share of item pairs on which they agree (both together or both apart), corrected for
/// chance, so that 1 means the same partition and 0 the agreement of random labelings with
/// the same cluster sizes (it can be negative). Labels are compared as values: -1 (a VSA
/// point in no proxy) is one more cluster, so leaving points unassigned costs what lumping
/// them together costs. When the index is undefined (fewer than 2 items, or both labelings one
/// cluster, or both all singletons) it is 1.
/// \tparam LabelRange, ReferenceLabelRange ranges of integers, e.g. `Vsa_segmentation::labels`
///         and a scan's plane labels
/// \throws std::invalid_argument if the ranges differ in size (nothing computed).
template <typename LabelRange, typename ReferenceLabelRange>
double adjusted_rand_index(const LabelRange& labels, const ReferenceLabelRange& reference_labels)
{
  const std::size_t n = std::size_t(std::distance(labels.begin(), labels.end()));
  internal::require(std::size_t(std::distance(reference_labels.begin(), reference_labels.end())) == n,
                    "reference_labels", "as many as labels", std::distance(reference_labels.begin(), reference_labels.end()));
  const auto pairs = [](double count) { return count * (count - 1.) / 2.; };
  std::map<std::pair<long long, long long>, double> joint;
  std::map<long long, double> first, second;
  auto b = reference_labels.begin();
  for(auto a = labels.begin(); a != labels.end(); ++a, ++b) {
    const long long x = static_cast<long long>(*a), y = static_cast<long long>(*b);
    joint[{x, y}] += 1.;
    first[x] += 1.;
    second[y] += 1.;
  }
  double together = 0., first_pairs = 0., second_pairs = 0.;
  for(const auto& entry : joint)
    together += pairs(entry.second);
  for(const auto& entry : first)
    first_pairs += pairs(entry.second);
  for(const auto& entry : second)
    second_pairs += pairs(entry.second);
  const double all_pairs = pairs(double(n));
  if(!(all_pairs > 0.))
    return 1.;
  const double expected = first_pairs * second_pairs / all_pairs;
  const double maximum = (first_pairs + second_pairs) / 2.;
  if(maximum - expected == 0.)
    return 1.;
  return (together - expected) / (maximum - expected);
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// The angle in degrees, in [0, 180], between each normal and its reference: the summands of
/// the MAD (8.20). Normals are compared as oriented vectors (a flipped normal deviates by 180°)
/// and need not be unit.
/// \tparam VectorRange, ReferenceVectorRange ranges of CGAL `Vector_3` (or anything with
///         `x()`, `y()`, `z()`), e.g. `Point_set_3::normals()`
/// \throws std::invalid_argument if the ranges differ in size; `Invalid_input_data` if they are
///         empty or a vector is zero or not finite (naming `normals` or `reference_normals` and
///         the index).
template <typename VectorRange, typename ReferenceVectorRange>
std::vector<double> angular_deviations(const VectorRange& normals, const ReferenceVectorRange& reference_normals)
{
  using internal::Vec3;
  const std::size_t n = std::size_t(std::distance(normals.begin(), normals.end()));
  const std::size_t m = std::size_t(std::distance(reference_normals.begin(), reference_normals.end()));
  internal::require(n == m, "reference_normals", "as many as `normals`", m);
  internal::require_data(n > 0, "normals", "non-empty", n);
  std::vector<double> degrees;
  degrees.reserve(n);
  auto r = reference_normals.begin();
  std::size_t i = 0;
  for(const auto& normal : normals) {
    const Vec3 a = internal::normalized3(internal::to_vec3(normal));
    const Vec3 b = internal::normalized3(internal::to_vec3(*r));
    internal::require_data(internal::dot3(a, a) > 0., "normals", "non-zero and finite at every index", i);
    internal::require_data(internal::dot3(b, b) > 0., "reference_normals", "non-zero and finite at every index", i);
    // atan2 of |a x b| and a.b: accurate at small angles, where acos of a rounded cosine is not.
    const Vec3 c = internal::cross3(a, b);
    degrees.push_back(std::atan2(std::sqrt(internal::dot3(c, c)), internal::dot3(a, b)) * (180. / CGAL_PI));
    ++r;
    ++i;
  }
  return degrees;
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// MAD (8.20): the mean of `angular_deviations()`, in degrees. The thesis compares the vertex
/// normals of the clean model with those of the denoised one; which normals are the reference
/// is the caller's choice (exact face normals, or blended mesh vertex normals as from
/// `compute_mean_face_normals_at_vertices()`, which differ at edges).
template <typename VectorRange, typename ReferenceVectorRange>
double mean_angular_deviation(const VectorRange& normals, const ReferenceVectorRange& reference_normals)
{
  const std::vector<double> degrees = angular_deviations(normals, reference_normals);
  double sum = 0.;
  for(double d : degrees)
    sum += d;
  return sum / double(degrees.size());
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// E_v (8.18): the mean of |p_i - c|² / R² over the points, 1 for points on the sphere of
/// center c and radius R, below 1 when a smoothing shrank it. The thesis's unit sphere at the
/// origin is the default.
/// \param points the points (e.g. a denoised sphere)
/// \param center c, the sphere's center
/// \param radius R, the sphere's radius
/// \param np `point_map`
/// \throws std::invalid_argument for an empty range or R not positive and finite.
template <typename PointRange, typename Point_3, typename NamedParameters = parameters::Default_named_parameters>
double sphere_shrinkage_measure(const PointRange& points, const Point_3& center, double radius = 1.,
                                const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  internal::require_data(points.size() > 0, "points", "non-empty", points.size());
  internal::require(radius > 0. && std::isfinite(radius), "radius", "positive and finite", radius);
  const auto point_map = NP_helper::get_const_point_map(points, np);
  const internal::Vec3 c = internal::to_vec3(center);
  double sum = 0.;
  for(const auto& item : points) {
    const internal::Vec3 p = internal::to_vec3(get(point_map, item));
    const internal::Vec3 d = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    sum += internal::dot3(d, d); // (8.18)
  }
  return sum / (double(points.size()) * radius * radius);
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// Statistics of distances, absolute and relative to the diagonal of the reference's bounding
/// box (the unit the thesis's studies report errors in).
struct Distance_statistics
{
  std::size_t count = 0;           ///< number of distances
  double min = 0.;                 ///< smallest distance
  double mean = 0.;                ///< mean distance
  double rms = 0.;                 ///< root mean square distance
  double max = 0.;                 ///< largest distance
  double reference_diagonal = 0.;  ///< diagonal of the reference's axis-aligned bounding box
  double relative_min() const { return min / reference_diagonal; }   ///< min / diagonal
  double relative_mean() const { return mean / reference_diagonal; } ///< mean / diagonal
  double relative_rms() const { return rms / reference_diagonal; }   ///< RMS / diagonal
  double relative_max() const { return max / reference_diagonal; }   ///< max / diagonal
};

/// \cond SKIP_IN_MANUAL
namespace internal {

inline Distance_statistics distance_statistics(const std::vector<double>& distances, const Bbox_3& reference_box)
{
  Distance_statistics s;
  s.count = distances.size();
  s.min = distances.empty() ? 0. : distances.front();
  double squares = 0.;
  for(double d : distances) {
    s.mean += d;
    squares += d * d;
    s.min = (std::min)(s.min, d);
    s.max = (std::max)(s.max, d);
  }
  s.mean /= double(s.count);
  s.rms = std::sqrt(squares / double(s.count));
  s.reference_diagonal = bbox_diagonal(reference_box);
  return s;
}

// The AABB tree of a triangle mesh's faces, for exact closest-point distances.
template <typename TriangleMesh>
struct Face_tree
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<TriangleMesh>;
  using Kernel = typename CGAL::Kernel_traits<
    typename boost::property_traits<typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::
      value_type>::Kernel;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Tree tree;
  Bbox_3 box;

  explicit Face_tree(const TriangleMesh& mesh) : tree(faces(mesh).first, faces(mesh).second, mesh)
  {
    internal::require_data(!tree.empty(), "reference", "a mesh with at least one face", "no face");
    for(auto v : vertices(mesh))
      box += get(CGAL::vertex_point, mesh, v).bbox();
    tree.accelerate_distance_queries();
  }

  template <typename Point_3>
  double distance(const Point_3& p) const
  {
    return std::sqrt(CGAL::to_double(tree.squared_distance(typename Kernel::Point_3(p.x(), p.y(), p.z()))));
  }
};

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtMetrics
/// The distance of each point to the closest point of the triangle mesh `reference` (an AABB
/// tree of its faces; exact up to the rounding of the closest-point construction).
/// \tparam TriangleMesh a model of `FaceListGraph` with triangle faces, e.g. `CGAL::Surface_mesh`
/// \param points the points to measure
/// \param reference the ground-truth surface
/// \param np `point_map`
/// \throws Invalid_input_data (a `std::invalid_argument`) for an empty point range or a mesh
///         without faces.
template <typename PointRange, typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Distance_statistics distances_to_surface(const PointRange& points, const TriangleMesh& reference,
                                         const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  internal::require_data(points.size() > 0, "points", "non-empty", points.size());
  const internal::Face_tree<TriangleMesh> tree(reference);
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<double> distances;
  distances.reserve(points.size());
  for(const auto& item : points)
    distances.push_back(tree.distance(get(point_map, item)));
  return internal::distance_statistics(distances, tree.box);
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// The distance of each point to its nearest point of `reference_points` (the exact k-d tree
/// back end): the measure when the reference is a point set, not a mesh.
/// \param points the points to measure
/// \param reference_points the ground truth, a range of `Point_3`
/// \param np `point_map` of `points`
/// \throws std::invalid_argument for an empty range.
template <typename PointRange, typename ReferencePointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Distance_statistics distances_to_points(const PointRange& points, const ReferencePointRange& reference_points,
                                        const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  internal::require_data(points.size() > 0, "points", "non-empty", points.size());
  const std::vector<typename Kernel::Point_3> reference(reference_points.begin(), reference_points.end());
  internal::require_data(!reference.empty(), "reference_points", "non-empty", 0);
  const Kd_tree_search<Kernel> search(reference);
  Bbox_3 box;
  for(const auto& p : reference)
    box += p.bbox();
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<double> distances;
  distances.reserve(points.size());
  std::vector<Neighbor> nearest;
  for(const auto& item : points) {
    search.k_nearest(get(point_map, item), 1, nearest);
    distances.push_back(std::sqrt(nearest.front().squared_distance));
  }
  return internal::distance_statistics(distances, box);
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// D_v (8.19), the vertex distance error of [Sun+07] on a triangulated surface reconstructed
/// from the points: sqrt( Σ_i A_i dist(p_i, reference)² / Σ_i A_i ), where A_i is the area of
/// the triangles incident to p_i (so Σ_i A_i = 3 Σ_k a_k, the normalization of (8.19)). A point
/// no triangle uses does not count.
/// \param points the vertices of the reconstruction (a range of `Point_3`)
/// \param triangles index triples into `points`, as from `advancing_front_triangles()`
/// \param reference the ground-truth triangle mesh
/// \returns D_v in the units of the coordinates (divide by the reference's diagonal, as
///          `distances_to_surface()` reports it, for a relative figure).
/// \throws std::invalid_argument if a triangle index is out of range, or the triangles have no
///         area, or the reference has no face.
template <typename PointRange, typename TriangleRange, typename TriangleMesh>
double vertex_distance_error(const PointRange& points, const TriangleRange& triangles, const TriangleMesh& reference)
{
  std::vector<internal::Vec3> p;
  for(const auto& q : points)
    p.push_back(internal::to_vec3(q));
  std::vector<double> incident_area(p.size(), 0.);
  double total = 0.;
  for(const auto& t : triangles) {
    for(int c = 0; c < 3; ++c)
      internal::require(std::size_t(t[c]) < p.size(), "triangles", "indices into `points`", std::size_t(t[c]));
    const internal::Vec3 &a = p[std::size_t(t[0])], &b = p[std::size_t(t[1])], &c = p[std::size_t(t[2])];
    const internal::Vec3 n = internal::cross3({b[0] - a[0], b[1] - a[1], b[2] - a[2]}, {c[0] - a[0], c[1] - a[1], c[2] - a[2]});
    const double area = 0.5 * std::sqrt(internal::dot3(n, n));
    for(int k = 0; k < 3; ++k)
      incident_area[std::size_t(t[k])] += area;
    total += 3. * area;
  }
  internal::require_data(total > 0., "triangles", "of positive total area", total);
  const internal::Face_tree<TriangleMesh> tree(reference);
  double sum = 0.;
  std::size_t i = 0;
  for(const auto& q : points) {
    if(incident_area[i] > 0.) {
      const double d = tree.distance(q);
      sum += incident_area[i] * d * d; // (8.19)
    }
    ++i;
  }
  return std::sqrt(sum / total);
}

/// \ingroup PkgPointSetProcessingExtMetrics
/// A triangulated surface through the points by CGAL's advancing-front reconstruction (Cohen-
/// Steiner and Da, with CGAL's defaults: radius ratio bound 5, β = 0.52), for
/// `vertex_distance_error()`. The thesis reconstructed with ball pivoting (MeshLab); the
/// advancing front needs no radius and is part of CGAL, which makes D_v reproducible in-package.
/// On degenerate input (many cospherical points, e.g. a regular grid) many candidate triangles
/// tie, and the reconstruction may break the ties differently from one call to the next within
/// one process: the triangles can then differ between calls, though each is a valid result.
/// \returns index triples into the point range (in its order), consistently oriented.
/// \throws Invalid_input_data (a `std::invalid_argument`) for fewer than 3 points.
template <typename PointRange, typename NamedParameters = parameters::Default_named_parameters>
std::vector<std::array<std::size_t, 3>> advancing_front_triangles(const PointRange& points,
                                                                   const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel; // what the reconstruction uses
  internal::require_data(points.size() >= 3, "points", "at least 3 points", points.size());
  const auto point_map = NP_helper::get_const_point_map(points, np);
  std::vector<Kernel::Point_3> copy;
  copy.reserve(points.size());
  for(const auto& item : points) {
    const auto& q = get(point_map, item);
    copy.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  }
  std::vector<std::array<std::size_t, 3>> triangles;
  CGAL::advancing_front_surface_reconstruction(copy.begin(), copy.end(), std::back_inserter(triangles));
  return triangles;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_QUALITY_METRICS_H
