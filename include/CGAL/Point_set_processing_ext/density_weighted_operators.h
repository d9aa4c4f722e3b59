// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_DENSITY_WEIGHTED_OPERATORS_H
#define CGAL_POINT_SET_PROCESSING_EXT_DENSITY_WEIGHTED_OPERATORS_H

/// \file density_weighted_operators.h
/// The discrete operators of thesis §6.3 with directional density weights: Taubin's shape
/// operator (6.16) and its principal curvatures, weighted PCA normals, the weighted graph
/// Laplacian. All three run on a `Directional_density_weights` computed once.

#include <CGAL/Point_set_processing_ext/directional_density_weights.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtDensity
/// How the shape-operator weights ω_ij of (6.17)/(6.18) are scaled.
enum class Omega_normalization
{
  /// ω_ij = 2π σ_ij ‖e_ij‖ / Σ_l σ_il ‖e_il‖: Σ_j ω_ij = 2π, which Taubin's κ1 = 3 m1 - m2 assumes
  /// (the sum stands for the integral over the circle of directions). The default.
  sum_two_pi,
  /// ω_ij = 2π σ_ij ‖e_ij‖ / Σ_l ‖e_il‖ literally as (6.18): Σ_j ω_ij differs from 2π by the
  /// σ-weighted mean of ‖e‖ over the plain mean, and every curvature of the point is scaled by
  /// that factor (on a sphere of radius R, κ = factor / R). For re-making Table 6.2.
  as_printed
};

/// \ingroup PkgPointSetProcessingExtDensity
/// Principal curvatures and directions at one point, κ1 >= κ2. Signs follow Taubin: positive
/// where the surface bends away from the normal (a sphere with outward normals has κ = +1/R).
/// Both are NaN, and the directions zero, when no neighbor has a tangential offset or the
/// point has no usable normal.
struct Principal_curvatures
{
  double k1 = std::numeric_limits<double>::quiet_NaN(); ///< maximal principal curvature κ1
  double k2 = std::numeric_limits<double>::quiet_NaN(); ///< minimal principal curvature κ2
  std::array<double, 3> d1{}; ///< unit principal direction of κ1
  std::array<double, 3> d2{}; ///< unit principal direction of κ2
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Taubin's shape operator (6.16) at one point and its principal curvatures: the per-point
// kernel. `normal` must be unit (or zero: no result).
template <typename OffsetAt>
Principal_curvatures shape_operator_curvatures(const std::array<double, 3>& normal, std::size_t count,
                                               OffsetAt offset_at, const double* sigma,
                                               Omega_normalization normalization)
{
  Principal_curvatures result;
  if(!(dot3(normal, normal) > 0.))
    return result;
  const std::array<double, 3> u1 = any_orthogonal(normal), u2 = cross3(normal, u1);
  // M restricted to the tangent plane, in the basis (u1, u2): a, b / b, c.
  double a = 0., b = 0., c = 0., denominator = 0.;
  for(std::size_t j = 0; j < count; ++j) {
    const std::array<double, 3> e = offset_at(j); // e_ij = p_j - p_i
    const double squared_length = dot3(e, e);
    const double length = std::sqrt(squared_length);
    const double t1 = dot3(e, u1), t2 = dot3(e, u2);
    const double tangential_length = std::hypot(t1, t2);
    if(normalization == Omega_normalization::as_printed)
      denominator += length; // Σ ‖e_il‖ of (6.17)/(6.18), over all neighbors
    if(!(tangential_length > 0.) || !(squared_length > 0.))
      continue; // no tangential direction: the neighbor says nothing about curvature
    if(normalization == Omega_normalization::sum_two_pi)
      denominator += sigma[j] * length;
    // κ_ij = 2 <n_i, p_i - p_j> / ‖p_i - p_j‖² (Taubin): 1/length, exactly 1/R on a sphere of
    // radius R. The thesis's copy divides by ‖e_ij‖ only, which is dimensionless.
    const double kappa = -2. * dot3(normal, e) / squared_length;
    const double w = sigma[j] * length * kappa; // ω_ij κ_ij up to the common factor 2π / denominator
    const double c1 = t1 / tangential_length, c2 = t2 / tangential_length; // unit e_ij^tan
    a += w * c1 * c1;
    b += w * c1 * c2;
    c += w * c2 * c2;
  }
  if(!(denominator > 0.))
    return result;
  // (6.16): M = 1/(2π) Σ ω κ T T^T with ω = 2π σ ‖e‖ / denominator.
  a /= denominator;
  b /= denominator;
  c /= denominator;
  const double half_trace = (a + c) / 2., radius = std::hypot((a - c) / 2., b);
  const double m1 = half_trace + radius, m2 = half_trace - radius;
  result.k1 = 3. * m1 - m2; // κ1 = 3 m1 - m2
  result.k2 = 3. * m2 - m1; // κ2 = 3 m2 - m1
  const double theta = 0.5 * std::atan2(2. * b, a - c); // eigenvector angle of m1 in (u1, u2)
  const double ct = std::cos(theta), st = std::sin(theta);
  for(int k = 0; k < 3; ++k) {
    result.d1[k] = ct * u1[k] + st * u2[k];
    result.d2[k] = -st * u1[k] + ct * u2[k];
  }
  return result;
}

// The weights must come from `search` (or from one built the same way on the same points): their
// rows are in its spatial order, and the operators read the search's points through them.
template <typename NeighborSearch>
void require_weights_of(const NeighborSearch& search, const Directional_density_weights& weights)
{
  const auto& order = weights.neighborhoods.order();
  const auto& spatial_order = search.spatial_order();
  require(order.size() == spatial_order.size() && std::equal(order.begin(), order.end(), spatial_order.begin()),
          "weights", "computed on `search` (the same points in the same spatial order)", "another search's");
  require(weights.frames.size() == search.size() && weights.weights.size() == weights.neighborhoods.total_size(),
          "weights", "as compute_directional_density_weights() returns them", "inconsistent sizes");
}

// The loop of the three operators: body(i, neighbors, sigma) for every point, in the rows'
// order, so that the neighbor lists and their weights are read sequentially.
template <typename ConcurrencyTag, typename Body>
void for_each_weighted_neighborhood(const Directional_density_weights& weights, Body&& body)
{
  const auto& order = weights.neighborhoods.order();
  for_each_chunk<ConcurrencyTag>(order.size(), [&](std::size_t begin, std::size_t end) {
    for(std::size_t row = begin; row < end; ++row) {
      const std::size_t i = order[row];
      body(i, weights.neighborhoods.neighbors(i), weights.weights_of(i));
    }
  });
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtDensity
/// Principal curvatures from Taubin's shape operator (6.16) with ω_ij = 2π σ_ij ‖e_ij‖ / Σ ...
/// (6.17)/(6.18), for every point, on weights computed by `compute_directional_density_weights()`
/// (uniform σ gives Taubin's ω^Tau (6.17)).
///
/// \param search the search the weights were computed on
/// \param weights the neighborhoods, frames and σ_ij
/// \param normals one unit normal per point (input index order) giving the sign of curvature;
///        empty: each point's frame normal (sign arbitrary, so is the curvature's)
/// \param normalization see `Omega_normalization` (default `sum_two_pi`)
/// \returns one `Principal_curvatures` per point, by input index.
/// \throws std::invalid_argument if `normals` is neither empty nor one per point, or if `weights`
///         were not computed on `search` (another search, or other points).
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<Principal_curvatures>
estimate_principal_curvatures(const NeighborSearch& search, const Directional_density_weights& weights,
                              const std::vector<std::array<double, 3>>& normals = {},
                              Omega_normalization normalization = Omega_normalization::sum_two_pi)
{
  const std::size_t n = search.size();
  internal::require_weights_of(search, weights);
  internal::require(normals.empty() || normals.size() == n, "normals", "empty or one per point", normals.size());
  std::vector<Principal_curvatures> result(n);
  internal::for_each_weighted_neighborhood<ConcurrencyTag>(
    weights, [&](std::size_t i, const Neighborhoods::Range& neighbors, const double* sigma) {
      const std::array<double, 3> normal = internal::normalized3(normals.empty() ? weights.frames[i].normal : normals[i]);
      result[i] = internal::shape_operator_curvatures(
        normal, neighbors.size(), [&](std::size_t j) { return internal::offset(search, i, neighbors.index(j)); }, sigma,
        normalization);
    });
  return result;
}

/// \ingroup PkgPointSetProcessingExtDensity
/// Weighted ("geographically weighted") PCA normals (§6.3.2): for every point, the eigenvector
/// of the smallest eigenvalue of Σ w_j (p_j - p̄_w)(p_j - p̄_w)^T over N_i ∪ {p_i}, with w_j = σ_ij
/// for the neighbors, the mean of the σ_ij for p_i itself (1 with `mean_one`), and p̄_w the
/// weighted mean. With uniform weights and `Neighborhood::k_nearest(k)` this is exactly
/// `CGAL::pca_estimate_normals()` with the same k (a test checks 1e-6 rad).
///
/// \returns one unit normal per point (sign arbitrary); zero where the weighted points have no
///          spread or span less than a plane (fewer than two neighbors).
/// \throws std::invalid_argument if `weights` were not computed on `search`.
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<std::array<double, 3>> estimate_weighted_pca_normals(const NeighborSearch& search,
                                                                 const Directional_density_weights& weights)
{
  const std::size_t n = search.size();
  internal::require_weights_of(search, weights);
  std::vector<std::array<double, 3>> result(n, {0., 0., 0.});
  internal::for_each_weighted_neighborhood<ConcurrencyTag>(
    weights, [&](std::size_t i, const Neighborhoods::Range& neighbors, const double* sigma) {
      if(neighbors.size() < 2)
        return;
      double own_weight = 0.;
      for(std::size_t j = 0; j < neighbors.size(); ++j)
        own_weight += sigma[j];
      own_weight /= double(neighbors.size());
      const internal::Covariance_eigen eigen = internal::weighted_covariance_eigen(
        neighbors.size() + 1,
        internal::with_origin_first([&](std::size_t j) { return internal::offset(search, i, neighbors.index(j)); }),
        [&](std::size_t j) { return j == 0 ? own_weight : sigma[j - 1]; });
      if(eigen.valid)
        result[i] = eigen.eigenvectors[0];
    });
  return result;
}

/// \ingroup PkgPointSetProcessingExtDensity
/// The weighted graph Laplacian Δp_i = Σ_j σ_ij (p_j - p_i) of every point (§6.3.3), on the
/// weights as computed (uniform σ with `mean_one` is the plain graph Laplacian). A point
/// without neighbors gets the zero vector.
/// \throws std::invalid_argument if `weights` were not computed on `search`.
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<std::array<double, 3>> compute_weighted_laplacian(const NeighborSearch& search,
                                                              const Directional_density_weights& weights)
{
  const std::size_t n = search.size();
  internal::require_weights_of(search, weights);
  std::vector<std::array<double, 3>> result(n, {0., 0., 0.});
  internal::for_each_weighted_neighborhood<ConcurrencyTag>(
    weights, [&](std::size_t i, const Neighborhoods::Range& neighbors, const double* sigma) {
      for(std::size_t j = 0; j < neighbors.size(); ++j) {
        const std::array<double, 3> e = internal::offset(search, i, neighbors.index(j));
        for(int c = 0; c < 3; ++c)
          result[i][c] += sigma[j] * e[c];
      }
    });
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_DENSITY_WEIGHTED_OPERATORS_H
