// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NORMAL_VOTING_TENSOR_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NORMAL_VOTING_TENSOR_H

// Stage 1 of the denoising of thesis ch. 8 for one point: the vertex-based normal voting tensor
// (8.1) over the binary cut-off neighborhood (8.2)/(8.3), the binary eigenvalue optimization
// and the normal update (8.6)/(8.7); and stage 2, the classification of §8.2.2 (8.8)-(8.10).
// The per-point kernels of the denoising; the loop over all points builds on them.

#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

struct Nvt_update
{
  Vec3 normal{};                ///< ñ_i of (8.7), unit
  /// What the binary eigenvalue optimization made of the tensor: `face` for one dominant
  /// eigenvalue (λ2 < τ: a planar neighborhood), `edge` for two (λ2 >= τ > λ3), `corner` for
  /// all three (λ3 >= τ); the count of eigenvalues set to 1 is the label plus 1.
  Feature_label kind = Feature_label::face;
  std::array<double, 3> eigenvalues{}; ///< λ1 >= λ2 >= λ3 of T_i (8.4); they sum to 1
  std::size_t nb_voters = 0;    ///< neighbors with a positive vote: |N_{ε,ρ}(p_i)| of (8.2)
};

/// The vote of a neighbor in (8.1) from <n_i, n_j>: the binary cut-off (8.2)/(8.3), 1 if the
/// cosine is at least ρ (ρ in [-1, 1]), else 0.
struct Binary_vote
{
  double rho;
  double operator()(double dot) const { return dot >= rho ? 1. : 0.; }
};

/// The shape-aware vote of §1.5.1: the sigmoid weight w^sig(a, b) of (1.13) in place of the
/// cut-off. (1.13) evaluates the sigmoid at (1 + cos)/2, so the sigmoid starts at the cosine
/// 2a - 1; the thesis's remark that a = ρ, b = ∞ is the cut-off (8.3) holds for a sigmoid of the
/// cosine itself: in (1.13)'s scale the cut-off at ρ is a = (1 + ρ)/2, b = ∞.
struct Sigmoid_vote
{
  double a, b;
  double operator()(double dot) const { return shape_aware_weight_of_dot(dot, a, b); }
};

/// Stage 1 at one point: `normal` is n_i (unit), `normal_at(j)` the unit normals of the
/// `count` metric neighbors N_ε(p_i) (p_i itself excluded, as in (8.2)), `vote(<n_i, n_j>)` the
/// weight in [0, 1] of neighbor j (`Binary_vote` or `Sigmoid_vote`).
///
/// (8.1) averages n_j n_j^T with these weights (the binary vote: over N_{ε,ρ}); as the normals
/// are unit, trace T_i = 1 and λ1 >= 1/3. BEO: λ~ = (1, 1, 1)
/// if λ3 >= τ, (1, 1, 0) if λ2 >= τ > λ3, (1, 0, 0) if λ1 >= τ > λ2, and (1, 1, 1) also when
/// λ1 < τ (the case the text leaves out); T~ = Σ λ~_l x_l x_l^T (8.6); ñ = D n_i + T~ n_i (8.7),
/// normalized.
/// Without voters (every neighbor's vote zero) the normal is kept.
template <typename NormalAt, typename Vote>
Nvt_update nvt_normal_update(const Vec3& normal, std::size_t count, NormalAt normal_at, Vote vote, double tau,
                             double damping)
{
  Nvt_update result;
  result.normal = normal;
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  double total_weight = 0.;
  for(std::size_t j = 0; j < count; ++j) {
    const Vec3 n = normal_at(j);
    const double w = vote(dot3(normal, n)); // (8.3), or (1.13) for the shape-aware vote
    if(!(w > 0.))
      continue;
    const Eigen::Vector3d v(n[0], n[1], n[2]);
    tensor.noalias() += w * (v * v.transpose()); // (8.1)
    total_weight += w;
    ++result.nb_voters;
  }
  if(result.nb_voters == 0)
    return result;
  tensor /= total_weight;
  // (8.4), increasing order. The closed form (a third of the iterative solver's cost) is
  // accurate for the eigenvectors the update uses: those of eigenvalues apart from the others
  // (x1 of a flat tensor, the span of x1 and x2 at an edge), and T~ = I needs none.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(tensor);
  for(int l = 0; l < 3; ++l)
    result.eigenvalues[l] = solver.eigenvalues()(2 - l);
  // BEO. λ1 < τ (possible for τ > 1/3, which §8.3.1 uses: up to 0.4) is not among the printed
  // cases; no direction dominates there, as at a corner, so it is treated as one (T~ = I).
  const auto& lambda = result.eigenvalues;
  const int nb_dominant = lambda[2] >= tau || lambda[0] < tau ? 3 : lambda[1] >= tau ? 2 : 1;
  result.kind = Feature_label(nb_dominant - 1);
  const Eigen::Vector3d n(normal[0], normal[1], normal[2]);
  Eigen::Vector3d updated = damping * n; // (8.7): D n_i + ...
  for(int l = 0; l < nb_dominant; ++l) {
    const Eigen::Vector3d x = solver.eigenvectors().col(2 - l);
    updated += x.dot(n) * x; // ... + Σ λ~_l <x_l, n_i> x_l with λ~_l = 1 (8.6)
  }
  result.normal = normalized3({updated.x(), updated.y(), updated.z()});
  return result;
}

/// The automatic τ (§8.3.1, the thesis's future work): "τ needs to be smaller than the lowest
/// [dominant] eigenvalue of all T_i", and above the eigenvalues noise leaves in flat tensors, or
/// the BEO keeps the noise. From the eigenvalues of all tensors at the input normals
/// (`eigenvalues[i]` = λ1 >= λ2 >= λ3 of T_i, points without voters left out): τ is the
/// geometric mean of the 99th percentile of λ2 (the noise level, robust to the few points
/// whose voters straddle a feature) and the smallest λ1 (the smallest dominant eigenvalue),
/// the middle of the admissible range on a log scale. Measured on the noisy cube of the tests
/// (σ = 0.3 ℓ): ρ = 0.8 gives 0.35, ρ = 0.95 gives 0.21, within the thesis's hand-tuned 0.25..0.4
/// for synthetic data; data with less noise get a smaller τ, as the thesis's 0.05..0.1 for scans.
/// Without any tensor, `fallback`.
inline double automatic_tau(const std::vector<std::array<double, 3>>& eigenvalues, double fallback)
{
  if(eigenvalues.empty())
    return fallback;
  std::vector<double> second(eigenvalues.size());
  double smallest_dominant = 1.;
  for(std::size_t i = 0; i < eigenvalues.size(); ++i) {
    second[i] = eigenvalues[i][1];
    smallest_dominant = (std::min)(smallest_dominant, eigenvalues[i][0]);
  }
  const auto q99 = second.begin() + std::ptrdiff_t(0.99 * double(second.size() - 1));
  std::nth_element(second.begin(), q99, second.end());
  // λ2 >= 0 up to rounding; a noise-free set (λ2 = 0) gets half the smallest dominant eigenvalue
  // as the floor of the noise level would be 0.
  const double noise = (std::max)(*q99, 0.);
  return noise > 0. ? std::sqrt(noise * smallest_dominant) : 0.5 * smallest_dominant;
}

/// The factor of `automatic_rho()`: the cut-off angle in units of the median angle between
/// neighbors' input normals.
constexpr double automatic_rho_angle_factor = 1.6;

/// The automatic ρ (§8.3.1 tunes it by hand, high on CAD models, lower on smooth ones): the
/// cosine of 1.6 times the median angle between the input normals of neighbors within ε
/// (`median_angle` in radians), the angle kept between 1° (noise-free normals: ρ < 1, so that
/// equal normals still vote despite rounding) and 90°. The median measures the spread of normals on one
/// smooth piece (noise and curvature at the scale ε; the pairs across features are a minority),
/// and the cut-off admits the bulk of that spread, for a Rayleigh-like spread about 80 %, while
/// keeping out neighbors across an edge. The factor was chosen on the studies of
/// `nvt_studies` (three models with noisy mesh normals, the cube with PCA normals at three
/// noise levels): there the best ρ of a sweep lay at 1.5 to 1.8 median angles.
inline double automatic_rho(double median_angle)
{
  constexpr double right_angle = 1.57079632679489661923, one_degree = right_angle / 90.;
  return std::cos(std::clamp(automatic_rho_angle_factor * median_angle, one_degree, right_angle));
}

/// The median of the angles (radians) between each point's normal and its neighbors' normals,
/// over all neighbor pairs: `count(i)` neighbors of point i, `normal_of(i)` and
/// `neighbor_normal(i, j)` unit normals. A histogram of 0.01° bins keeps it in constant memory
/// (10^6 points have about 10^7 pairs); the median is exact to half a bin.
template <typename Count, typename NormalOf, typename NeighborNormal>
double median_neighbor_normal_angle(std::size_t n, Count count, NormalOf normal_of, NeighborNormal neighbor_normal)
{
  constexpr double pi = 3.14159265358979323846;
  constexpr std::size_t bins = 18000; // 0.01° over [0°, 180°]
  std::vector<std::size_t> histogram(bins, 0);
  std::size_t total = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const Vec3 a = normal_of(i);
    for(std::size_t j = 0; j < count(i); ++j) {
      const Vec3 b = neighbor_normal(i, j);
      const Vec3 c = cross3(a, b);
      const double angle = std::atan2(std::sqrt(dot3(c, c)), dot3(a, b));
      ++histogram[(std::min)(bins - 1, std::size_t(angle / pi * double(bins)))];
      ++total;
    }
  }
  if(total == 0)
    return 0.;
  std::size_t seen = 0;
  for(std::size_t b = 0; b < bins; ++b) {
    seen += histogram[b];
    if(2 * seen >= total)
      return (double(b) + 0.5) * pi / double(bins);
  }
  return pi;
}

/// Stage 2 at one point (§8.2.2): the class of p_i and, for an edge, its direction.
struct Feature_class
{
  Feature_label kind = Feature_label::face; ///< flat (face), edge or corner
  Vec3 edge_direction{};                ///< y_{i,1}: the eigenvector of μ1 (unit)
  std::array<double, 3> normalized_eigenvalues{}; ///< μ_l / ε² (or, by tangent planes, λ_l), decreasing
};

/// Classifies p_i from the covariance (8.8) of itself and its metric neighbors N_ε(p_i)
/// (`offset_at(j)` = p_j - p_i) whose filtered normals `normal_at(j)` are similar to ñ_i.
///
/// Two inconsistencies of the text, resolved here:
/// - (8.3) thresholds a dot product with ρ and (8.9) an angle with the same ρ. Both are read as
///   the cosine test <ñ_i, ñ_j> >= ρ (angle <= arccos ρ), so one ρ in [-1, 1] serves both.
/// - §8.2.2 compares the eigenvalues μ of (8.8), squared lengths, with the τ of the BEO, which
///   is dimensionless. They are divided by ε² (ε: the radius of N_ε, so μ/ε² <= 1 and a flat
///   disk gives 1/4, 1/4, 0) and compared with their own threshold `tau_feature`. Dividing by ε²
///   rather than by the sum of the μ keeps the thesis's "no eigenvalue significant" corner case
///   (a point whose filtered normal no neighbor shares), which a sum normalization would lose.
///
/// Classes as §8.2.2: flat if μ1, μ2 >= τ > μ3; edge if μ1 >= τ > μ2; corner otherwise (all
/// three significant, or none).
template <typename OffsetAt, typename NormalAt>
Feature_class classify_point(const Vec3& normal, std::size_t count, OffsetAt offset_at, NormalAt normal_at,
                             double rho, double tau_feature, double epsilon)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(); // p_i itself is the origin and always counts
  std::size_t members = 1;
  for(std::size_t j = 0; j < count; ++j)
    if(dot3(normal, normal_at(j)) >= rho) { // (8.9), read as a cosine
      const Vec3 d = offset_at(j);
      mean += Eigen::Vector3d(d[0], d[1], d[2]);
      ++members;
    }
  mean /= double(members);
  Eigen::Matrix3d covariance = mean * mean.transpose(); // p_i's own term (0 - mean)(0 - mean)^T
  for(std::size_t j = 0; j < count; ++j)
    if(dot3(normal, normal_at(j)) >= rho) {
      const Vec3 d = offset_at(j);
      const Eigen::Vector3d v = Eigen::Vector3d(d[0], d[1], d[2]) - mean;
      covariance.noalias() += v * v.transpose();
    }
  covariance /= double(members) * epsilon * epsilon; // (8.8), then divided by ε²
  // (8.10) in closed form: y1 is used at edges only, where μ1 stands apart from μ2 and μ3.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  Feature_class result;
  for(int l = 0; l < 3; ++l)
    result.normalized_eigenvalues[l] = solver.eigenvalues()(2 - l);
  const Eigen::Vector3d y1 = solver.eigenvectors().col(2);
  result.edge_direction = {y1.x(), y1.y(), y1.z()};
  const auto& mu = result.normalized_eigenvalues;
  if(mu[0] >= tau_feature && mu[1] >= tau_feature && mu[2] < tau_feature)
    result.kind = Feature_label::face;
  else if(mu[0] >= tau_feature && mu[1] < tau_feature)
    result.kind = Feature_label::edge;
  else
    result.kind = Feature_label::corner;
  return result;
}

/// Stage 2 from the tangent planes through p_i (`Nvt_features::tangent_planes`, beyond the
/// thesis): the voters are p_i itself and the metric neighbors whose filtered tangent plane
/// passes within `band` of p_i, |<ñ_j, p_j - p_i>| <= band (`offset_at(j)` = p_j - p_i,
/// `normal_at(j)` = ñ_j); their indices are written to `voters`. The tensor (8.1) of the voters'
/// normals, with the BEO's rule and τ, gives the class: corner if λ3 >= τ, edge if λ2 >= τ > λ3,
/// flat otherwise; the edge direction is the eigenvector of λ3.
///
/// Why: (8.8)-(8.10) looks for features among the neighbors whose normals agree with ñ_i. When
/// the normals stay on their faces (robust initial normals), those neighbors all lie on p_i's
/// face, every point is flat, and a noisy corner or edge point is only pulled onto one face. A
/// point on an edge lies on the planes of both faces, and one beside it (a spacing or more
/// away, more than the noise) on one only: the planes through the point say which points
/// the quadrics (8.11)/(8.13) should move, and with which planes. For a dihedral edge the
/// share of the second face's voters is λ2, so τ is the least share of voters on a second face
/// (the binary cut-off (8.3) plays no part here and puts no bound on λ2).
template <typename OffsetAt, typename NormalAt>
Feature_class classify_by_tangent_planes(const Vec3& normal, std::size_t count, OffsetAt offset_at,
                                         NormalAt normal_at, double band, double tau,
                                         std::vector<std::size_t>& voters)
{
  voters.clear();
  Eigen::Matrix3d tensor = Eigen::Vector3d(normal[0], normal[1], normal[2]) *
                           Eigen::Vector3d(normal[0], normal[1], normal[2]).transpose();
  for(std::size_t j = 0; j < count; ++j) {
    const Vec3 n = normal_at(j);
    if(!(std::abs(dot3(n, offset_at(j))) <= band))
      continue;
    const Eigen::Vector3d v(n[0], n[1], n[2]);
    tensor.noalias() += v * v.transpose(); // (8.1) over the voters
    voters.push_back(j);
  }
  tensor /= double(voters.size() + 1);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(tensor);
  Feature_class result;
  for(int l = 0; l < 3; ++l)
    result.normalized_eigenvalues[l] = solver.eigenvalues()(2 - l);
  const Eigen::Vector3d along = solver.eigenvectors().col(0);
  result.edge_direction = {along.x(), along.y(), along.z()};
  const auto& lambda = result.normalized_eigenvalues;
  result.kind = lambda[2] >= tau ? Feature_label::corner : lambda[1] >= tau ? Feature_label::edge : Feature_label::face;
  return result;
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NORMAL_VOTING_TENSOR_H
