// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_WEIGHTED_COVARIANCE_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_WEIGHTED_COVARIANCE_H

#include <Eigen/Eigenvalues>

#include <array>
#include <cstddef>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// The points of a neighborhood with the query point first: the origin of the offsets
/// `offset_at(j)` of its neighbors, then the neighbors (index j + 1). The covariances of (1.9)
/// and §6.2 include the point itself.
template <typename OffsetAt>
auto with_origin_first(OffsetAt offset_at)
{
  return [offset_at](std::size_t j) { return j == 0 ? std::array<double, 3>{0., 0., 0.} : offset_at(j - 1); };
}

/// Mean, eigenvalues and eigenvectors of a weighted covariance.
struct Covariance_eigen
{
  std::array<double, 3> mean{};                         ///< Σ w p / Σ w
  std::array<double, 3> eigenvalues{};                  ///< increasing
  std::array<std::array<double, 3>, 3> eigenvectors{};  ///< unit, eigenvectors[c] for eigenvalues[c]
  bool valid = false; ///< false when Σ w <= 0 or the points have no spread (then all zero)
};

/// The eigen-decomposition of Σ_j w_j (p_j - m)(p_j - m)^T, m = Σ w_j p_j / Σ w_j, over `count`
/// points given relative to a local origin (so that large coordinates do not cost digits).
///
/// The closed-form 3x3 solver is several times faster than the iterative one and accurate when
/// the smallest eigenvalue is well separated, the usual case on a surface patch. When the two
/// smallest are close (relative gap below 1e-3: an edge, a noisy blob) its eigenvectors lose
/// digits, and the iterative solver (the one CGAL's estimators use) redoes them. Pass
/// `accurate_largest` when the two largest eigenvalues matter too (ch. 6 uses λ1, λ2): a close
/// pair there costs the closed form 1e-8 relative error (measured on regular 11-gons).
template <typename PointAt, typename WeightAt>
Covariance_eigen weighted_covariance_eigen(std::size_t count, PointAt point_at, WeightAt weight_at,
                                           bool accurate_largest = false)
{
  Covariance_eigen result;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double total_weight = 0.;
  for(std::size_t j = 0; j < count; ++j) {
    const std::array<double, 3> p = point_at(j);
    const double w = weight_at(j);
    mean += w * Eigen::Vector3d(p[0], p[1], p[2]);
    total_weight += w;
  }
  if(!(total_weight > 0.))
    return result;
  mean /= total_weight;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(std::size_t j = 0; j < count; ++j) {
    const std::array<double, 3> p = point_at(j);
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    covariance.noalias() += weight_at(j) * (d * d.transpose());
  }
  result.mean = {mean.x(), mean.y(), mean.z()};
  if(!(covariance.trace() > 0.))
    return result;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  const Eigen::Vector3d lambda = solver.eigenvalues();
  if(lambda(1) - lambda(0) < 1e-3 * lambda(2) || (accurate_largest && lambda(2) - lambda(1) < 1e-3 * lambda(2)))
    solver.compute(covariance);
  for(int c = 0; c < 3; ++c) {
    result.eigenvalues[c] = solver.eigenvalues()(c);
    const Eigen::Vector3d v = solver.eigenvectors().col(c).normalized();
    result.eigenvectors[c] = {v.x(), v.y(), v.z()};
  }
  result.valid = true;
  return result;
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_WEIGHTED_COVARIANCE_H
