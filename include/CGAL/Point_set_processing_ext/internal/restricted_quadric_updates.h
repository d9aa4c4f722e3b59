// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_RESTRICTED_QUADRIC_UPDATES_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_RESTRICTED_QUADRIC_UPDATES_H

// Stage 3 of the denoising of thesis ch. 8 for one point: the position updates of §8.2.3 by
// restricted quadric error metrics, for corners (8.11)/(8.12), edges (8.13)/(8.14) and flat
// points (8.15)-(8.17). All positions are offsets from the point's current position p_i, so the
// returned offset is the move; the bound ν (measured from the original noisy position) is
// applied by `bounded_move`.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <optional>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// The bandwidths of W_ij (8.17), as factors of 1/δ²: exp(-normal |ñ_i - ñ_j|² / δ²) ·
/// exp(-distance |p_j - p_i|² / δ²). The printed values are 16 and 4. The first divides a
/// difference of unit normals (dimensionless) by a squared length, so it is not scale invariant
/// as printed: it is kept in that form, with the factor a parameter.
struct Flat_update_bandwidths
{
  double normal = defaults::nvt_normal_bandwidth;
  double distance = defaults::nvt_distance_bandwidth;
};

/// The minimizer of x^T A x - 2 b^T x with A = `base` + Σ_j v_j v_j^T and b = Σ_j v_j v_j^T d_j
/// (v_j = `direction_at(j)`, d_j = `offset_at(j)`): the point closest, in the least-squares sense,
/// to the planes through the d_j orthogonal to the v_j. Empty when A is singular to 1e-9
/// relative condition (the planes do not pin a point down). Shared by (8.11) and (8.13).
template <typename OffsetAt, typename DirectionAt>
std::optional<Vec3> quadric_minimizer(const Eigen::Matrix3d& base, std::size_t count, OffsetAt offset_at,
                                      DirectionAt direction_at)
{
  Eigen::Matrix3d matrix = base;
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for(std::size_t j = 0; j < count; ++j) {
    const Eigen::Vector3d v = direction_at(j);
    const Vec3 d = offset_at(j);
    const Eigen::Matrix3d vv = v * v.transpose();
    matrix += vv;
    rhs += vv * Eigen::Vector3d(d[0], d[1], d[2]);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(matrix);
  const Eigen::Vector3d lambda = solver.eigenvalues();
  if(!(lambda(0) > 1e-9 * lambda(2)))
    return std::nullopt;
  // Solved with the decomposition the rank test already made.
  const Eigen::Matrix3d& basis = solver.eigenvectors();
  const Eigen::Vector3d x = basis * (basis.transpose() * rhs).cwiseQuotient(lambda);
  return Vec3{x.x(), x.y(), x.z()};
}

/// (8.11): the point minimizing Σ_j <ñ_j, x - p_j>², the meeting point of the neighbors'
/// tangent planes. Empty when the planes do not pin a point down (fewer than three independent
/// normals), then the corner stays.
template <typename OffsetAt, typename NormalAt>
std::optional<Vec3> corner_target(std::size_t count, OffsetAt offset_at, NormalAt normal_at)
{
  return quadric_minimizer(Eigen::Matrix3d::Zero(), count, offset_at, [&](std::size_t j) {
    const Vec3 n = normal_at(j);
    return Eigen::Vector3d(n[0], n[1], n[2]);
  });
}

/// (8.13): on the plane H_i through p_i orthogonal to the edge direction `edge` (unit), the
/// point closest to the lines of the projected neighbors and normals, kept at p_i's height along
/// the edge by the summand y y^T (which makes the system invertible). The projected positions
/// p_j^π enter only through <ñ_j^π, p_j^π> = <ñ_j^π, p_j>, so the unprojected offsets are used.
/// Empty when the projected normals span less than the plane H_i.
template <typename OffsetAt, typename NormalAt>
std::optional<Vec3> edge_target(const Vec3& edge, std::size_t count, OffsetAt offset_at, NormalAt normal_at)
{
  const Eigen::Vector3d y(edge[0], edge[1], edge[2]);
  // y y^T p_i = 0 in offsets from p_i: the summand adds to the matrix only.
  return quadric_minimizer(y * y.transpose(), count, offset_at, [&](std::size_t j) {
    const Vec3 n = normal_at(j);
    const Eigen::Vector3d v(n[0], n[1], n[2]);
    return Eigen::Vector3d(v - v.dot(y) * y); // ñ_j^π
  });
}

/// (8.16): the move α / Σ W_ij · Σ W_ij <ñ_j, p_j - p_i> ñ_i along the point's own filtered
/// normal `normal` (unit), W_ij of (8.17) with δ = `half_diameter` (half the diameter of
/// N_ε(p_i)). No neighbor, or δ = 0: no move.
template <typename OffsetAt, typename NormalAt>
Vec3 flat_move(const Vec3& normal, std::size_t count, OffsetAt offset_at, NormalAt normal_at, double alpha,
               double half_diameter, const Flat_update_bandwidths& bandwidths = {})
{
  if(count == 0 || !(half_diameter > 0.))
    return {0., 0., 0.};
  const double inverse_delta2 = 1. / (half_diameter * half_diameter);
  double total_weight = 0., sum = 0.;
  for(std::size_t j = 0; j < count; ++j) {
    const Vec3 n = normal_at(j), d = offset_at(j);
    const Vec3 dn = {normal[0] - n[0], normal[1] - n[1], normal[2] - n[2]};
    const double w = std::exp(-bandwidths.normal * dot3(dn, dn) * inverse_delta2) *
                     std::exp(-bandwidths.distance * dot3(d, d) * inverse_delta2); // (8.17)
    total_weight += w;
    sum += w * dot3(n, d); // <ñ_j, p_j - p_i>
  }
  if(!(total_weight > 0.))
    return {0., 0., 0.};
  const double s = alpha * sum / total_weight; // (8.16)
  return {s * normal[0], s * normal[1], s * normal[2]};
}

/// (8.12), (8.14), (8.16): a target (as an offset from the current position) is taken only if
/// it stays within ν of the original noisy position (`from_original`: current minus original);
/// otherwise the point does not move this iteration.
inline Vec3 bounded_move(const std::optional<Vec3>& target, const Vec3& from_original, double nu)
{
  if(!target)
    return {0., 0., 0.};
  const Vec3& t = *target;
  const Vec3 total = {from_original[0] + t[0], from_original[1] + t[1], from_original[2] + t[2]};
  return std::sqrt(dot3(total, total)) <= nu ? t : Vec3{0., 0., 0.};
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_RESTRICTED_QUADRIC_UPDATES_H
