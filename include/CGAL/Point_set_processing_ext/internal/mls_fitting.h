// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_MLS_FITTING_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_MLS_FITTING_H

// The fitting of one MLS projection (thesis §4.4.1), on plain arrays: the weight θ of (4.3),
// the samples around a foot point, step one (the local plane of (4.2), iterated) and step two
// (the local polynomial of (4.4)). mls_projection.h builds the public projection on these.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

constexpr std::size_t nb_monomials(unsigned int degree) { return std::size_t(degree + 1) * (degree + 2) / 2; }

/// θ of (4.3): exp(-x^2 / (x - r)^2) on [0, r), 0 from r on. θ(0) = 1; all derivatives vanish
/// at r, so points entering or leaving the support change nothing abruptly.
inline double mls_weight(double distance, double radius)
{
  if(!(distance < radius))
    return 0.;
  const double t = distance / (distance - radius);
  return std::exp(-t * t);
}

/// The largest distance with θ >= `min_weight`, as a fraction of r: θ(x) >= w exactly when
/// x <= r c / (1 + c) with c = sqrt(-ln w) (0.6028 r for w = 0.1).
inline double mls_weight_reach(double min_weight)
{
  const double c = std::sqrt(-std::log(min_weight));
  return c / (1. + c);
}

/// One sample point as the projection sees it: its offset from the projected point p and the
/// extra factor multiplying θ (the shape-aware weight of §1.5.2, or 1).
struct Mls_candidate
{
  Vec3 offset;
  double extra_weight;
};

struct Mls_settings
{
  unsigned int degree = defaults::mls_degree;
  double tolerance = defaults::mls_tolerance;
  std::size_t max_iterations = defaults::mls_max_iterations;
  bool error_estimate = false; ///< fill Mls_fit::kernel_norm and residual_variance (step two)
};

/// Steps one and two at one point p, in coordinates relative to p.
struct Mls_fit
{
  Vec3 origin{};                   ///< q - p, the foot point on H_p (4.1)
  Vec3 e1{}, e2{}, normal{};       ///< right-handed frame of H_p; `normal` is a
  std::array<double, 15> coefficients{}; ///< of (4.4), in the coordinates (u / r, v / r)
  unsigned int degree = 0;         ///< degree used (lower than asked where (4.4) is singular)
  double radius = 0.;
  double functional = 0.;          ///< I_p(a, s) of (4.2) at the solution, μ^Func of (7.5)
  std::size_t iterations = 0;
  std::size_t support = 0;         ///< sample points with θ > 0 around q
  /// With Mls_settings::error_estimate: the projected height P(0) is Σ l_j f_j, linear in the
  /// samples' heights; `kernel_norm` is Σ l_j^2 (so σ^2 Σ l_j^2 is its variance under
  /// independent height noise of variance σ^2), and `residual_variance` the weighted mean of
  /// (f_j - P(u_j))^2 divided by 1 - p / n_eff (p monomials, n_eff = (Σ w)^2 / Σ w^2).
  double kernel_norm = 0.;
  double residual_variance = 0.;
  /// The distance from p to the farthest sample the fit could depend on: r, or |q - p| + r for
  /// the foot points step one re-queried around (a tiled run checks its halo with it).
  double reach = 0.;
  bool converged = false;
  bool valid = false;              ///< false: fewer than 3 weighted points, or all collinear
};

/// Powers x^0 .. x^degree.
inline std::array<double, 5> powers(double x, unsigned int degree)
{
  std::array<double, 5> p{1., 0., 0., 0., 0.};
  for(unsigned int e = 1; e <= degree; ++e)
    p[e] = p[e - 1] * x;
  return p;
}

/// The monomials x^α y^β of total degree <= `degree` (x = u/r, y = v/r), by degree, then by β:
/// 1, x, y, x^2, xy, y^2, ...
inline void monomials(double x, double y, unsigned int degree, double* out)
{
  const std::array<double, 5> px = powers(x, degree), py = powers(y, degree);
  std::size_t k = 0;
  for(unsigned int t = 0; t <= degree; ++t)
    for(unsigned int beta = 0; beta <= t; ++beta)
      out[k++] = px[t - beta] * py[beta];
}

/// The polynomial of `fit` and its two partial derivatives at chart coordinates (u, v).
inline std::array<double, 3> polynomial_with_gradient(const Mls_fit& fit, double u, double v)
{
  const double x = u / fit.radius, y = v / fit.radius;
  const std::array<double, 5> px = powers(x, fit.degree), py = powers(y, fit.degree);
  double value = 0., dx = 0., dy = 0.;
  std::size_t k = 0;
  for(unsigned int t = 0; t <= fit.degree; ++t)
    for(unsigned int beta = 0; beta <= t; ++beta, ++k) {
      const unsigned int alpha = t - beta;
      const double c = fit.coefficients[k];
      value += c * px[alpha] * py[beta];
      if(alpha > 0)
        dx += c * alpha * px[alpha - 1] * py[beta];
      if(beta > 0)
        dy += c * beta * px[alpha] * py[beta - 1];
    }
  return {value, dx / fit.radius, dy / fit.radius}; // d/du = (d/dx) / r
}

/// Fills `weights` with θ(|p_j - q|) times the extra factors, for the foot point `origin`.
inline std::size_t support_weights(const std::vector<Mls_candidate>& candidates, const Vec3& origin,
                                   double radius, std::vector<double>& weights)
{
  weights.resize(candidates.size());
  std::size_t support = 0;
  for(std::size_t j = 0; j < candidates.size(); ++j) {
    const Vec3& d = candidates[j].offset;
    const double dx = d[0] - origin[0], dy = d[1] - origin[1], dz = d[2] - origin[2];
    const double w = mls_weight(std::sqrt(dx * dx + dy * dy + dz * dz), radius) * candidates[j].extra_weight;
    weights[j] = w;
    support += (w > 0.);
  }
  return support;
}

/// Step one (4.2): the hyperplane H_p = {x : <a, x> = <a, p + s a>} minimizing I_p(a, s).
///
/// θ depends on (a, s) through q = p + s a, so (4.2) is not a linear problem. The iteration
/// freezes the weights at the current foot point q_k and solves the frozen problem exactly (a
/// weighted plane fit: a is the eigenvector of the smallest eigenvalue of the θ(|p_j - q_k|)-
/// weighted covariance, the plane passes through the weighted mean m, so s = <a, m - p>); the
/// plane's foot point T(q_k) = p + s a becomes the next center of the weights, and so on. It
/// starts at q_0 = p (weights centered on the point itself) and stops when
/// |T(q_k) - q_k| <= tolerance * r. Near sharp edges T can have an unstable fixed point around
/// which plain iteration oscillates with growing amplitude (seen on fandisk): the iteration is
/// relaxed, q_{k+1} = q_k + β (T(q_k) - q_k), which leaves the fixed points unchanged, with β
/// halved (down to 1/64) whenever two successive steps point in opposite directions and grown
/// by half (up to 1) while they point the same way.
///
/// The result is a fixed point of the reweighting; such a fixed point keeps the projection
/// property of Theorem 12 exactly (every p~ = p + t a projects onto the same plane at the same
/// foot point, so (a, q) is a fixed point for p~ as well). After `max_iterations` it returns
/// the plane of the smallest step |T(q_k) - q_k| met, with `converged = false`. The sign of a follows `orientation` when that is
/// non-zero.
inline void fit_mls_plane(const std::vector<Mls_candidate>& candidates, double radius, const Vec3& orientation,
                          const Mls_settings& settings, std::vector<double>& weights, Mls_fit& fit)
{
  Vec3 q = fit.origin;
  Vec3 previous_normal = orientation;
  Vec3 previous_step = {0., 0., 0.};
  double relaxation = 1.;
  // Without convergence the plane whose foot point moved least is kept: the one closest to a
  // fixed point, not wherever the last iteration happened to wander.
  double best_residual = std::numeric_limits<double>::infinity();
  Vec3 best_origin{}, best_normal{}, best_e1{};
  fit.converged = false;
  fit.radius = radius;
  for(std::size_t iteration = 1; iteration <= settings.max_iterations; ++iteration) {
    ++fit.iterations; // counted over the re-queries of fit_mls() too
    fit.valid = false;
    if(support_weights(candidates, q, radius, weights) < 3)
      return;
    const Covariance_eigen eigen = weighted_covariance_eigen(
      candidates.size(), [&](std::size_t j) { return candidates[j].offset; }, [&](std::size_t j) { return weights[j]; });
    // Collinear (or coincident) weighted points leave the plane's normal undetermined.
    if(!eigen.valid || !(eigen.eigenvalues[1] > 1e-12 * eigen.eigenvalues[2]))
      return;
    Vec3 a = eigen.eigenvectors[0];
    if(dot3(a, previous_normal) < 0.)
      a = {-a[0], -a[1], -a[2]};
    const double s = dot3(a, eigen.mean);
    fit.origin = {s * a[0], s * a[1], s * a[2]}; // T(q): the plane's foot point
    fit.normal = a;
    fit.e1 = eigen.eigenvectors[2];
    fit.valid = true;
    previous_normal = a;
    const Vec3 step = {fit.origin[0] - q[0], fit.origin[1] - q[1], fit.origin[2] - q[2]};
    const double residual = std::sqrt(dot3(step, step));
    if(residual <= settings.tolerance * radius) {
      fit.converged = true;
      break;
    }
    if(residual < best_residual) {
      best_residual = residual;
      best_origin = fit.origin;
      best_normal = fit.normal;
      best_e1 = fit.e1;
    }
    const double turn = dot3(step, previous_step);
    if(turn < 0.)
      relaxation = (std::max)(relaxation / 2., 1. / 64.);
    else if(turn > 0.)
      relaxation = (std::min)(relaxation * 1.5, 1.); // steady drift: lengthen the step again
    for(int c = 0; c < 3; ++c)
      q[c] += relaxation * step[c];
    previous_step = step;
  }
  if(!fit.converged && fit.valid) {
    fit.origin = best_origin;
    fit.normal = best_normal;
    fit.e1 = best_e1;
  }
  const Vec3& foot = fit.origin;
  fit.e2 = cross3(fit.normal, fit.e1); // right-handed (e1, e2, a)
  // I_p(a, s) (4.2) with the weights of the final foot point.
  fit.support = support_weights(candidates, foot, radius, weights);
  double functional = 0.;
  for(std::size_t j = 0; j < candidates.size(); ++j) {
    const Vec3& d = candidates[j].offset;
    const double height = dot3(fit.normal, {d[0] - foot[0], d[1] - foot[1], d[2] - foot[2]});
    functional += weights[j] * height * height;
  }
  fit.functional = functional;
}

/// The error terms of Mls_fit for the polynomial just fitted: the equivalent kernel of P(0) is
/// l_j = w_j φ(u_j)^T G^-1 e_0 (G the normal matrix), so `row` = G^-1 e_0 gives it directly.
template <typename Vector>
void estimate_height_error(const std::vector<Mls_candidate>& candidates, const std::vector<double>& weights,
                           const Vector& row, Mls_fit& fit)
{
  const Vec3& q = fit.origin;
  double phi[15];
  double kernel_norm = 0., weighted_residuals = 0., sum_w = 0., sum_w2 = 0.;
  for(std::size_t j = 0; j < candidates.size(); ++j) {
    const double w = weights[j];
    if(!(w > 0.))
      continue;
    const Vec3 d = {candidates[j].offset[0] - q[0], candidates[j].offset[1] - q[1], candidates[j].offset[2] - q[2]};
    const double u = dot3(d, fit.e1), v = dot3(d, fit.e2);
    monomials(u / fit.radius, v / fit.radius, fit.degree, phi);
    double l = 0.;
    for(Eigen::Index k = 0; k < row.size(); ++k)
      l += phi[k] * row(k);
    l *= w;
    kernel_norm += l * l;
    const double residual = dot3(d, fit.normal) - polynomial_with_gradient(fit, u, v)[0];
    weighted_residuals += w * residual * residual;
    sum_w += w;
    sum_w2 += w * w;
  }
  fit.kernel_norm = kernel_norm;
  const double effective = sum_w * sum_w / sum_w2;
  const double dof = 1. - double(row.size()) / effective;
  fit.residual_variance = dof > 0. ? weighted_residuals / sum_w / dof : std::numeric_limits<double>::infinity();
}

/// Step two (4.4): the weighted least-squares polynomial of total degree <= settings.degree over
/// the coordinates of H_p, with the weights of step one frozen at q. A degree whose normal
/// equations are singular (too few weighted points, or points on a conic of the chart) is
/// lowered until they are not; degree 0 always succeeds on a valid plane.
inline void fit_mls_polynomial(const std::vector<Mls_candidate>& candidates, const std::vector<double>& weights,
                               unsigned int degree, bool error_estimate, Mls_fit& fit)
{
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 15, 15>;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 15, 1>;
  const Vec3& q = fit.origin;
  fit.coefficients.fill(0.);
  for(unsigned int m = degree;; --m) {
    const std::size_t count = nb_monomials(m);
    if(fit.support >= count || m == 0) {
      Matrix gram = Matrix::Zero(Eigen::Index(count), Eigen::Index(count));
      Vector rhs = Vector::Zero(Eigen::Index(count));
      double phi[15];
      for(std::size_t j = 0; j < candidates.size(); ++j) {
        const double w = weights[j];
        if(!(w > 0.))
          continue;
        const Vec3 d = {candidates[j].offset[0] - q[0], candidates[j].offset[1] - q[1], candidates[j].offset[2] - q[2]};
        monomials(dot3(d, fit.e1) / fit.radius, dot3(d, fit.e2) / fit.radius, m, phi);
        const double f = dot3(d, fit.normal); // f_j of §4.4.1: the height over H_p
        for(std::size_t r = 0; r < count; ++r) {
          rhs(Eigen::Index(r)) += w * f * phi[r];
          for(std::size_t c = 0; c <= r; ++c)
            gram(Eigen::Index(r), Eigen::Index(c)) += w * phi[r] * phi[c];
        }
      }
      gram.template triangularView<Eigen::StrictlyUpper>() = gram.transpose();
      const Eigen::LDLT<Matrix> solver(gram);
      // The coordinates are scaled by r, so a well-spread support gives rcond near 1e-2..1e-4;
      // 1e-12 only rejects systems that are singular up to rounding.
      if(m == 0 || (solver.info() == Eigen::Success && solver.isPositive() && solver.rcond() > 1e-12)) {
        const Vector solution = solver.solve(rhs);
        for(std::size_t k = 0; k < count; ++k)
          fit.coefficients[k] = solution(Eigen::Index(k));
        fit.degree = m;
        if(error_estimate) {
          const Vector row = solver.solve(Vector::Unit(Eigen::Index(count), 0)); // evaluated once
          estimate_height_error(candidates, weights, row, fit);
        }
        return;
      }
    }
  }
}

/// Steps one and two at p from the samples in `candidates` (offsets from p, within r of p).
///
/// The candidates cover the ball of radius r around p. The support of θ is the ball around q,
/// and the samples of that ball outside the queried one are at least r - |q - p| from q, where θ
/// <= exp(-((r - |q - p|) / |q - p|)^2): below 5e-22 while |q - p| <= r / 8. Farther, `requery`
/// refills the candidates around the current foot point and step one goes on from there.
template <typename Requery>
Mls_fit fit_mls(std::vector<Mls_candidate>& candidates, double radius, const Vec3& orientation,
                const Mls_settings& settings, Requery requery)
{
  thread_local std::vector<double> weights;
  Mls_fit fit;
  fit.radius = radius;
  fit.reach = radius;
  Vec3 center = {0., 0., 0.};
  for(int round = 0;; ++round) {
    fit_mls_plane(candidates, radius, orientation, settings, weights, fit);
    if(!fit.valid)
      return fit;
    const Vec3 drift = {fit.origin[0] - center[0], fit.origin[1] - center[1], fit.origin[2] - center[2]};
    if(std::sqrt(dot3(drift, drift)) <= radius / 8.)
      break;
    if(round == 8) { // the foot point keeps running away: not a point near the surface
      fit.converged = false;
      break;
    }
    center = fit.origin;
    fit.reach = (std::max)(fit.reach, std::sqrt(dot3(center, center)) + radius);
    requery(center, candidates);
  }
  fit_mls_polynomial(candidates, weights, settings.degree, settings.error_estimate, fit);
  return fit;
}

// Samples of `search` within `radius` of the point p + center, as offsets from p.
template <typename NeighborSearch>
void candidates_around(const NeighborSearch& search, const Vec3& p, const Vec3& center, double radius,
                       const std::function<double(std::size_t)>& extra_weight_of,
                       std::vector<Mls_candidate>& candidates)
{
  using Point_3 = typename NeighborSearch::Geom_traits::Point_3;
  thread_local std::vector<Neighbor> found;
  search.within_radius(Point_3(p[0] + center[0], p[1] + center[1], p[2] + center[2]), radius, found);
  candidates.clear();
  for(const Neighbor& n : found) {
    const auto& x = search.point_in_spatial_order(n.position);
    candidates.push_back({{CGAL::to_double(x.x()) - p[0], CGAL::to_double(x.y()) - p[1], CGAL::to_double(x.z()) - p[2]},
                          extra_weight_of ? extra_weight_of(n.index) : 1.});
  }
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_MLS_FITTING_H
