// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_DENSITY_WEIGHTED_OPERATORS_H
#define CGAL_POINT_SET_PROCESSING_EXT_DENSITY_WEIGHTED_OPERATORS_H

/// \file density_weighted_operators.h
/// The discrete operators of thesis §6.3 with directional density weights: principal curvatures
/// from Taubin's shape operator (6.16), from a least-squares fit of the second fundamental form,
/// and from CGAL's Monge jet fit on the same neighbors; weighted PCA normals; the weighted graph
/// Laplacian. All run on a `Directional_density_weights` computed once.

#include <CGAL/Point_set_processing_ext/directional_density_weights.h>

#include <CGAL/Monge_via_jet_fitting.h>

#include <Eigen/Cholesky>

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
/// The least-squares fit of `fit_principal_curvatures()`: whether the surface passes through the
/// point itself, and how the neighbors' rows are weighted.
enum class Curvature_fit
{
  /// The offset h0 of the point from the surface is fitted too, and each row is weighted by
  /// σ_ij (‖e‖ / mean ‖e‖)²: noise on the point and on its nearest neighbors is not read as
  /// curvature. The default: scans are noisy.
  noise_tolerant,
  /// The surface passes through the point (h0 = 0) and each row has the weight σ_ij: exact on a
  /// sphere, about half the error of `noise_tolerant` on clean curved samples (a torus), and
  /// several times its error on noisy ones. For clean or smoothed points.
  through_point
};

namespace defaults {
/// `fit_principal_curvatures()`'s fit: the one that holds on noisy scans.
constexpr Curvature_fit curvature_fit = Curvature_fit::noise_tolerant;
/// The weights σ of the curvature fit where a front end chooses them (`psx curvature`): the fit
/// makes no assumption on how the neighbors spread, and the density weights do not lower its
/// error on the manual's random and thinned samples (uniform is the lowest or within 0.03 points).
constexpr Density_weight curvature_weight = Density_weight::uniform;
} // namespace defaults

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

// The eigenvalues (k1 >= k2) and unit eigenvectors of the symmetric tangent form
// [[a, b], [b, c]] given in the basis (u1, u2).
inline Principal_curvatures tangent_eigen(double a, double b, double c, const std::array<double, 3>& u1,
                                          const std::array<double, 3>& u2)
{
  Principal_curvatures result;
  const double half_trace = (a + c) / 2., radius = std::hypot((a - c) / 2., b);
  result.k1 = half_trace + radius;
  result.k2 = half_trace - radius;
  const double theta = 0.5 * std::atan2(2. * b, a - c); // eigenvector angle of k1 in (u1, u2)
  const double ct = std::cos(theta), st = std::sin(theta);
  for(int k = 0; k < 3; ++k) {
    result.d1[k] = ct * u1[k] + st * u2[k];
    result.d2[k] = -st * u1[k] + ct * u2[k];
  }
  return result;
}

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
  result = tangent_eigen(a, b, c, u1, u2); // m1 >= m2 and their directions
  const double m1 = result.k1, m2 = result.k2;
  result.k1 = 3. * m1 - m2; // κ1 = 3 m1 - m2
  result.k2 = 3. * m2 - m1; // κ2 = 3 m2 - m1
  return result;
}

// The second fundamental form II fitted by weighted least squares to the neighbors' chord
// curvatures, at one point: the per-point kernel of fit_principal_curvatures(). With
// h = <n, e> and (x, y) = e's coordinates in the tangent basis (u1, u2), t = (x, y)/|(x, y)|,
// the osculating paraboloid near p_i reads
//   h / |e|² = -½ II(t, t) - (δ1 x + δ2 y) / |e|² - h0 / |e|²,
// one row per neighbor. The unknowns are II = [[a, b], [b, c]], the tilt δ of `normal` from
// the surface's normal (so that PCA's normals, tilted on curved or unevenly sampled
// neighborhoods, do not leak into II) and, with `noise_tolerant`, the offset h0 of p_i from the
// surface. Dividing by |e|² makes every row a curvature, exact on a sphere (h / |e|² = -1/(2R)
// for every chord); nothing assumes that the directions t spread evenly.
//
// A row's error is the height noise over |e|² plus a model error growing like |e|: weight 1
// is exact on clean samples, weight |e|⁴ (the plain height fit, as a jet fit) resists noise
// best. `noise_tolerant` takes |e|²: higher exponents push the clean error on a thinned torus
// past 1 % of its largest curvature, lower ones let the nearest neighbors' noise back in.
template <typename OffsetAt>
Principal_curvatures second_fundamental_form_fit(const std::array<double, 3>& normal, std::size_t count,
                                                 OffsetAt offset_at, const double* sigma, Curvature_fit fit)
{
  constexpr int max_unknowns = 6; // a, b, c, δ1, δ2, h0
  using Vector = Eigen::Matrix<double, max_unknowns, 1>;
  using Matrix = Eigen::Matrix<double, max_unknowns, max_unknowns>;
  Principal_curvatures result;
  if(!(dot3(normal, normal) > 0.))
    return result;
  const bool with_offset = fit == Curvature_fit::noise_tolerant;
  const std::array<double, 3> u1 = any_orthogonal(normal), u2 = cross3(normal, u1);
  // δ's columns are scaled by the mean neighbor distance ℓ and h0's by ℓ², so that all are
  // dimensionless curvatures of comparable size and the rank test below is scale free.
  double mean_length = 0.;
  for(std::size_t j = 0; j < count; ++j) {
    const std::array<double, 3> e = offset_at(j);
    mean_length += std::sqrt(dot3(e, e));
  }
  if(count > 0)
    mean_length /= double(count);
  Matrix normal_matrix = Matrix::Zero();
  Vector right_side = Vector::Zero();
  std::size_t nb_rows = 0;
  for(std::size_t j = 0; j < count; ++j) {
    const std::array<double, 3> e = offset_at(j); // e_ij = p_j - p_i
    const double squared_length = dot3(e, e);
    const double x = dot3(e, u1), y = dot3(e, u2);
    const double tangential_length = std::hypot(x, y);
    const double weight = with_offset ? sigma[j] * squared_length / (mean_length * mean_length) : sigma[j];
    if(!(tangential_length > 0.) || !(weight > 0.))
      continue; // no tangential direction, or no weight: the row says nothing
    const double c1 = x / tangential_length, c2 = y / tangential_length;
    const double tilt_scale = mean_length / squared_length;
    Vector row;
    row << -0.5 * c1 * c1, -c1 * c2, -0.5 * c2 * c2, -x * tilt_scale, -y * tilt_scale,
      with_offset ? -mean_length * tilt_scale : 0.;
    normal_matrix.noalias() += weight * row * row.transpose();
    right_side.noalias() += (weight * dot3(e, normal) / squared_length) * row;
    ++nb_rows;
  }
  const int nb_unknowns = with_offset ? max_unknowns : max_unknowns - 1;
  if(nb_rows < std::size_t(nb_unknowns))
    return result;
  if(!with_offset)
    normal_matrix(max_unknowns - 1, max_unknowns - 1) = 1.; // h0 = 0: its row and column are zero
  const Eigen::LDLT<Matrix> solver(normal_matrix);
  // Directions t of fewer than three distinct values (all neighbors on one line through p_i,
  // say) leave II undetermined; 1e-10 is far above the rounding of a 6 x 6 system of
  // unit-size entries and far below what a sample spreading its directions gives.
  const Vector pivots = solver.vectorD();
  if(solver.info() != Eigen::Success || !(pivots.minCoeff() > 1e-10 * pivots.maxCoeff()))
    return result;
  const Vector solution = solver.solve(right_side);
  return tangent_eigen(solution(0), solution(1), solution(2), u1, u2);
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
/// Principal curvatures from a weighted least-squares fit of the second fundamental form II to
/// the neighbors' chord curvatures, for every point, on weights computed by
/// `compute_directional_density_weights()`: the accurate estimator where Taubin's shape operator
/// (`estimate_principal_curvatures()`) is the thesis's.
///
/// Each neighbor p_j gives one equation,
///   ⟨n_i, e⟩ / ‖e‖² = -½ II(t, t) - (⟨δ, e⟩ + h0) / ‖e‖²,   e = p_j - p_i,
/// with t the unit tangential direction of e, δ the tangential tilt of n_i from the surface's
/// normal and h0 the offset of p_i from the surface, fitted along with II (h0 = 0 with
/// `Curvature_fit::through_point`). An estimated normal (PCA's) is then as good as the exact
/// one. Unlike Taubin's κ1 = 3 m1 - m2, nothing assumes that the directions t spread evenly
/// around p_i; a sphere of radius R gives κ1 = κ2 = 1/R exactly, whatever the sample. The rows
/// are weighted by σ_ij, times (‖e‖ / mean ‖e‖)² with `noise_tolerant` (the default), which
/// leans on the far neighbors, whose heights carry the curvature above the noise. Curvature from
/// a dozen neighbors of a noisy scan is noise-dominated with every estimator, a jet fit
/// included: widen the neighborhood or smooth first.
///
/// \param search the search the weights were computed on
/// \param weights the neighborhoods, frames and σ_ij (uniform σ: an unweighted fit)
/// \param normals one unit normal per point (input index order) giving the frame and the sign of
///        curvature; empty: each point's frame normal (sign arbitrary, so is the curvature's)
/// \param fit see `Curvature_fit` (default `defaults::curvature_fit`, `noise_tolerant`)
/// \returns one `Principal_curvatures` per point, by input index, signed as Taubin's (positive
///          where the surface bends away from the normal). NaN (directions zero) where fewer
///          neighbors than unknowns (6, or 5 `through_point`) have a tangential offset and a
///          positive weight, or where they leave the unknowns undetermined: all neighbors on
///          one line through p_i, or (`noise_tolerant`) all at one distance from p_i, where the
///          offset h0 and the mean curvature cannot be told apart (a jet fit fails there too).
/// \throws std::invalid_argument if `normals` is neither empty nor one per point, or if `weights`
///         were not computed on `search`.
///
/// Complexity: O(n k) after the weights (a 6 x 6 system per point).
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<Principal_curvatures> fit_principal_curvatures(const NeighborSearch& search,
                                                           const Directional_density_weights& weights,
                                                           const std::vector<std::array<double, 3>>& normals = {},
                                                           Curvature_fit fit = defaults::curvature_fit)
{
  const std::size_t n = search.size();
  internal::require_weights_of(search, weights);
  internal::require(normals.empty() || normals.size() == n, "normals", "empty or one per point", normals.size());
  std::vector<Principal_curvatures> result(n);
  internal::for_each_weighted_neighborhood<ConcurrencyTag>(
    weights, [&](std::size_t i, const Neighborhoods::Range& neighbors, const double* sigma) {
      const std::array<double, 3> normal = internal::normalized3(normals.empty() ? weights.frames[i].normal : normals[i]);
      result[i] = internal::second_fundamental_form_fit(
        normal, neighbors.size(), [&](std::size_t j) { return internal::offset(search, i, neighbors.index(j)); }, sigma, fit);
    });
  return result;
}

/// \ingroup PkgPointSetProcessingExtDensity
/// Principal curvatures from CGAL's `Monge_via_jet_fitting` (a jet of degree `degree` fitted in
/// its PCA frame, curvatures of degree 2) on each point and its neighborhood of `weights`: the
/// reference the other two estimators are compared with, on the same neighbors. The σ_ij are not
/// used (CGAL's fit is unweighted).
///
/// \param search the search the weights were computed on
/// \param weights the neighborhoods (the σ_ij are not read)
/// \param normals as for `fit_principal_curvatures()`: the side the Monge frame is turned to
///        (`comply_wrt_given_normal()`), hence the curvatures' sign; empty: CGAL's own frame
/// \param degree the jet's degree, 2 to 4 (default 2)
/// \returns one `Principal_curvatures` per point, by input index, signed as Taubin's. NaN
///          (directions zero) where the point and its neighbors are fewer than a jet of
///          `degree` has coefficients, (degree + 1)(degree + 2)/2.
/// \throws std::invalid_argument if `degree` is outside [2, 4], if `normals` is neither empty
///         nor one per point, or if `weights` were not computed on `search`.
///
/// Complexity: O(n k) after the weights, each point a small singular value decomposition.
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<Principal_curvatures> estimate_monge_principal_curvatures(const NeighborSearch& search,
                                                                      const Directional_density_weights& weights,
                                                                      const std::vector<std::array<double, 3>>& normals = {},
                                                                      unsigned int degree = 2)
{
  using Kernel = typename NeighborSearch::Geom_traits;
  const std::size_t n = search.size();
  internal::require(degree >= 2 && degree <= 4, "degree", "in [2, 4]", degree);
  internal::require_weights_of(search, weights);
  internal::require(normals.empty() || normals.size() == n, "normals", "empty or one per point", normals.size());
  const std::size_t nb_coefficients = (degree + 1) * (degree + 2) / 2;
  std::vector<Principal_curvatures> result(n);
  internal::for_each_weighted_neighborhood<ConcurrencyTag>(
    weights, [&](std::size_t i, const Neighborhoods::Range& neighbors, const double*) {
      if(neighbors.size() + 1 < nb_coefficients)
        return;
      std::vector<typename Kernel::Point_3> local{search.point(i)};
      for(std::size_t j = 0; j < neighbors.size(); ++j)
        local.push_back(search.point(neighbors.index(j)));
      CGAL::Monge_via_jet_fitting<Kernel> fitting;
      auto monge = fitting(local.begin(), local.end(), degree, 2);
      if(!normals.empty())
        monge.comply_wrt_given_normal(typename Kernel::Vector_3(normals[i][0], normals[i][1], normals[i][2]));
      // Monge's z axis is its normal, so a surface bending away from it has negative
      // curvature: the opposite of Taubin's sign, which swaps the maximal and minimal ones.
      Principal_curvatures& c = result[i];
      c.k1 = -monge.principal_curvatures(1);
      c.k2 = -monge.principal_curvatures(0);
      const auto d1 = monge.minimal_principal_direction(), d2 = monge.maximal_principal_direction();
      c.d1 = {CGAL::to_double(d1.x()), CGAL::to_double(d1.y()), CGAL::to_double(d1.z())};
      c.d2 = {CGAL::to_double(d2.x()), CGAL::to_double(d2.y()), CGAL::to_double(d2.z())};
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
