// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_WEIGHTED_COVARIANCE_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_WEIGHTED_COVARIANCE_H

#include <CGAL/Point_set_processing_ext/internal/symmetric_eigenvalues.h>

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
  double total_weight = 0.;                             ///< Σ w
  bool valid = false; ///< false when Σ w <= 0 or the points have no spread (then all zero)
};

/// How `weighted_covariance_eigen()` solves the 3x3 eigenproblem.
///
/// The closed-form 3x3 solver is several times faster than the iterative one and accurate when
/// the smallest eigenvalue is well separated, the usual case on a surface patch. When the two
/// smallest are close (relative gap below 1e-3: an edge, a noisy blob) its eigenvectors lose
/// digits, and the iterative solver (the one CGAL's estimators use) redoes them.
enum class Eigen_solve
{
  closed_form,                  ///< closed form, iterative where the two smallest are close
  closed_form_accurate_largest, ///< the same, and iterative where the two largest are close
                                ///< (ch. 6 uses λ1, λ2: a close pair there costs the closed form
                                ///< 1e-8 relative error, measured on regular 11-gons)
  iterative                     ///< the iterative solver always (the VSA splits, rare and large)
};

/// The eigen-decomposition of a symmetric covariance matrix, eigenvalues increasing.
inline void symmetric_eigen_decomposition(const Eigen::Matrix3d& covariance, Eigen_solve solve, Covariance_eigen& result)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  if(solve == Eigen_solve::iterative)
    solver.compute(covariance);
  else {
    solver.computeDirect(covariance);
    const Eigen::Vector3d lambda = solver.eigenvalues();
    if(lambda(1) - lambda(0) < 1e-3 * lambda(2) ||
       (solve == Eigen_solve::closed_form_accurate_largest && lambda(2) - lambda(1) < 1e-3 * lambda(2)))
      solver.compute(covariance);
  }
  for(int c = 0; c < 3; ++c) {
    result.eigenvalues[c] = solver.eigenvalues()(c);
    const Eigen::Vector3d v = solver.eigenvectors().col(c).normalized();
    result.eigenvectors[c] = {v.x(), v.y(), v.z()};
  }
  result.valid = true;
}

/// The eigen-decomposition of Σ_j w_j (p_j - m)(p_j - m)^T, m = Σ w_j p_j / Σ w_j, over `count`
/// points given relative to a local origin (so that large coordinates do not cost digits): the
/// one weighted-covariance solve of the package (PCA normals, tangent frames, MLS planes, VSA
/// splits).
template <typename PointAt, typename WeightAt>
Covariance_eigen weighted_covariance_eigen(std::size_t count, PointAt point_at, WeightAt weight_at,
                                           Eigen_solve solve = Eigen_solve::closed_form)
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
  result.total_weight = total_weight;
  if(!(covariance.trace() > 0.))
    return result;
  symmetric_eigen_decomposition(covariance, solve, result);
  return result;
}

/// Running sums of one neighborhood that grows a neighbor at a time, coordinates relative to the
/// query point: the weighted covariance C^sig of (1.14) about the plain barycenter, at every
/// size k without summing again (the shape-aware size selection scans k = 6..20), for the
/// closed-form eigenvalues of symmetric_eigenvalues.h.
struct Covariance_sums
{
  double count = 0.;            // k
  std::array<double, 3> sum{};  // Σ p_j
  double weight = 0.;           // Σ w_j
  std::array<double, 3> wsum{}; // Σ w_j p_j
  Symmetric_3x3 wsq;            // Σ w_j p_j p_j^T

  void add(const std::array<double, 3>& p, double w)
  {
    count += 1.;
    weight += w;
    for(int c = 0; c < 3; ++c) {
      sum[c] += p[c];
      wsum[c] += w * p[c];
    }
    wsq.xx += w * p[0] * p[0];
    wsq.xy += w * p[0] * p[1];
    wsq.xz += w * p[0] * p[2];
    wsq.yy += w * p[1] * p[1];
    wsq.yz += w * p[1] * p[2];
    wsq.zz += w * p[2] * p[2];
  }

  // C^sig of (1.14): Σ w_j (p_j - m)(p_j - m)^T with m the plain barycenter 1/k Σ p_j, expanded
  // as Σ w p p^T - s m^T - m s^T + W m m^T with s = Σ w p and W = Σ w.
  Symmetric_3x3 covariance() const
  {
    const double inverse_count = 1. / count;
    const std::array<double, 3> m{sum[0] * inverse_count, sum[1] * inverse_count, sum[2] * inverse_count};
    auto entry = [&](double wpp, int r, int c) {
      return wpp - wsum[r] * m[c] - m[r] * wsum[c] + weight * m[r] * m[c];
    };
    Symmetric_3x3 cov;
    cov.xx = entry(wsq.xx, 0, 0);
    cov.xy = entry(wsq.xy, 0, 1);
    cov.xz = entry(wsq.xz, 0, 2);
    cov.yy = entry(wsq.yy, 1, 1);
    cov.yz = entry(wsq.yz, 1, 2);
    cov.zz = entry(wsq.zz, 2, 2);
    return cov;
  }
};

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_WEIGHTED_COVARIANCE_H
