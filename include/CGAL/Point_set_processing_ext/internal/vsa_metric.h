// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_METRIC_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_METRIC_H

// The L^{2,1} metric of the point-set VSA (thesis §5.2.2, (5.3)-(5.5)) and the two ways of
// splitting a region (§5.2.4), on plain arrays: what Point_set_shape_approximation measures and
// cuts with.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

// ||n_j - N_i||², a point's term of (5.3).
inline double squared_normal_deviation(const std::array<double, 3>& n, const std::array<double, 3>& normal)
{
  const double d0 = n[0] - normal[0], d1 = n[1] - normal[1], d2 = n[2] - normal[2];
  return d0 * d0 + d1 * d1 + d2 * d2;
}

// The sums of a region that its fit needs: (5.5) reads Σ ω n; the plane metric also the
// moments of the positions and the normals' outer products.
struct Vsa_region_sums
{
  std::array<double, 3> weighted_normal{}; // Σ ω n
  double weight = 0.;                      // Σ ω
  std::size_t count = 0;
  std::array<double, 3> weighted_point{};  // Σ ω p            (plane metric)
  std::array<double, 6> point_moments{};   // Σ ω p p^T, upper (plane metric)
  std::array<double, 6> normal_moments{};  // Σ ω n n^T, upper (plane metric)
  void add(const std::array<double, 3>& n, double w)
  {
    for(int c = 0; c < 3; ++c)
      weighted_normal[c] += w * n[c];
    weight += w;
    ++count;
  }
  void add(const std::array<double, 3>& p, const std::array<double, 3>& n, double w)
  {
    add(n, w);
    for(int c = 0; c < 3; ++c)
      weighted_point[c] += w * p[c];
    add_outer(point_moments, p, w);
    add_outer(normal_moments, n, w);
  }
  void merge(const Vsa_region_sums& other)
  {
    for(int c = 0; c < 3; ++c) {
      weighted_normal[c] += other.weighted_normal[c];
      weighted_point[c] += other.weighted_point[c];
    }
    for(int c = 0; c < 6; ++c) {
      point_moments[c] += other.point_moments[c];
      normal_moments[c] += other.normal_moments[c];
    }
    weight += other.weight;
    count += other.count;
  }

private:
  static void add_outer(std::array<double, 6>& m, const std::array<double, 3>& v, double w)
  {
    m[0] += w * v[0] * v[0]; m[1] += w * v[0] * v[1]; m[2] += w * v[0] * v[2];
    m[3] += w * v[1] * v[1]; m[4] += w * v[1] * v[2]; m[5] += w * v[2] * v[2];
  }
};

// (5.5), normalized to unit length (`unit`) or divided by Σ ω; empty when it is undefined.
inline std::optional<std::array<double, 3>> vsa_fitted_normal(const Vsa_region_sums& s, bool unit)
{
  const auto& v = s.weighted_normal;
  const double length = std::sqrt(dot3(v, v));
  if(!(length > 0.) || !(s.weight > 0.))
    return std::nullopt;
  const double scale = unit ? 1. / length : 1. / s.weight;
  return std::array<double, 3>{v[0] * scale, v[1] * scale, v[2] * scale};
}

// A proxy plane of the plane metric: through `center`, with unit `normal`.
struct Vsa_plane
{
  std::array<double, 3> center{};
  std::array<double, 3> normal{};
};

// The plane metric's term of a point p with normal n for a plane with unit normal N through c:
// 1 - (n.N)^2 + ((p - c).N)^2 / h^2, given 1 / h^2 and the plane's offset c.N. The first term
// is sin^2 of the angle between the lines of n and N, so it does not see the sign of n (scans
// ship normals of either sign); the second is the squared distance to the plane in units of h.
// A normal at right angles, or a point h away, costs 1.
inline double plane_deviation(const std::array<double, 3>& p, const std::array<double, 3>& n,
                              const std::array<double, 3>& normal, double offset, double inverse_h2)
{
  const double cosine = dot3(n, normal), distance = dot3(p, normal) - offset;
  // The sine term clamped at 0: for n = N up to rounding, 1 - cos² is a few -1e-16.
  return (std::max)(0., 1. - cosine * cosine) + distance * distance * inverse_h2;
}

// h of the plane metric: the one asked for (> 0), else defaults::vsa_distance_scale of the
// bounding-box diagonal; 1 when all points are at one place, where any plane through them is
// exact and the unit is arbitrary.
inline double vsa_resolved_distance_scale(double asked, double diagonal)
{
  const double h = asked > 0. ? asked : defaults::vsa_distance_scale * diagonal;
  return h > 0. ? h : 1.;
}

// The plane of least plane-metric energy Σ ω [1 - (n.N)^2 + ((p - c).N)^2 / h^2] over a region:
// c is the weighted centroid (the best c for any N), and N the eigenvector of the least
// eigenvalue of C / h^2 - A, C the positions' weighted covariance about c and A = Σ ω n n^T,
// since the energy is Σ ω + N^T (C / h^2 - A) N. N is signed to agree with most normals
// (Σ ω n.N >= 0), so that a reconstruction can orient the model from it. `energy` gets the
// energy at the optimum (the least eigenvalue + Σ ω, clamped at 0 against rounding). Empty
// when the region has no weight.
inline std::optional<Vsa_plane> vsa_fitted_plane(const Vsa_region_sums& s, double inverse_h2, double* energy = nullptr)
{
  if(!(s.weight > 0.))
    return std::nullopt;
  Vsa_plane plane;
  for(int c = 0; c < 3; ++c)
    plane.center[c] = s.weighted_point[c] / s.weight;
  const auto& q = s.point_moments;
  const auto& a = s.normal_moments;
  const auto& m = plane.center;
  const auto entry = [&](int k, int r, int c) { return (q[k] - s.weight * m[r] * m[c]) * inverse_h2 - a[k]; };
  Eigen::Matrix3d matrix;
  matrix << entry(0, 0, 0), entry(1, 0, 1), entry(2, 0, 2),
            entry(1, 0, 1), entry(3, 1, 1), entry(4, 1, 2),
            entry(2, 0, 2), entry(4, 1, 2), entry(5, 2, 2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(matrix);
  Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  const Eigen::Vector3d weighted_normal(s.weighted_normal[0], s.weighted_normal[1], s.weighted_normal[2]);
  if(normal.dot(weighted_normal) < 0.)
    normal = -normal;
  plane.normal = {normal.x(), normal.y(), normal.z()};
  if(energy)
    *energy = (std::max)(0., s.weight + solver.eigenvalues()(0));
  return plane;
}

// Normal two-means of a region given by its normals and weights: `side` gets 1 for the second
// cluster. Started one standard deviation on either side of the mean normal along the normals'
// principal axis: the worst-fitting normal as a start (tried first) is often a lone corner
// point, and the split then cuts off that point alone, which the next merge undoes, round
// after round. `unit` is the proxy update's normalization (see vsa_fitted_normal()).
inline void split_by_normal_two_means(const std::vector<std::array<double, 3>>& normals,
                                      const std::vector<double>& weights, bool unit, std::vector<char>& side)
{
  const std::size_t count = normals.size();
  side.assign(count, 0);
  const Covariance_eigen spread = weighted_covariance_eigen(
    count, [&](std::size_t k) { return normals[k]; }, [&](std::size_t k) { return weights[k]; }, Eigen_solve::iterative);
  if(!(spread.total_weight > 0.))
    return;
  const Eigen::Vector3d mean(spread.mean[0], spread.mean[1], spread.mean[2]);
  const Eigen::Vector3d axis(spread.eigenvectors[2][0], spread.eigenvectors[2][1], spread.eigenvectors[2][2]);
  const Eigen::Vector3d offset = std::sqrt((std::max)(0., spread.eigenvalues[2] / spread.total_weight)) * axis;
  std::array<std::array<double, 3>, 2> centers;
  for(int c = 0; c < 2; ++c) {
    const Eigen::Vector3d v = c == 0 ? Eigen::Vector3d(mean + offset) : Eigen::Vector3d(mean - offset);
    centers[std::size_t(c)] = {v.x(), v.y(), v.z()};
  }
  // Lloyd on normals. From the second round on (both centers fitted) every round lowers the
  // clusters' energy Σ ω ||n - center||²; the rounds stop when no normal changes side, or when
  // a round lowers that energy by less than a relative `tolerance`. Without the tolerance,
  // large curved regions ran to the cap: on half a torus the cut drifted by a few boundary
  // points a round and such regions took more rounds the more points they held. The split only
  // seeds the next flood, which reassigns every point, so those last digits buy nothing.
  constexpr int max_rounds = 32;
  constexpr double tolerance = 1e-5;
  double previous_energy = std::numeric_limits<double>::infinity();
  for(int round = 0; round < max_rounds; ++round) {
    bool changed = false;
    double energy = 0.;
    // Two named sums, not an array indexed by the side: the compiler keeps them in registers.
    Vsa_region_sums first_sums, second_sums;
    for(std::size_t k = 0; k < count; ++k) {
      const double d0 = squared_normal_deviation(normals[k], centers[0]);
      const double d1 = squared_normal_deviation(normals[k], centers[1]);
      const bool second = d1 < d0;
      changed |= char(second) != side[k];
      side[k] = char(second);
      energy += weights[k] * (second ? d1 : d0);
      if(second)
        second_sums.add(normals[k], weights[k]);
      else
        first_sums.add(normals[k], weights[k]);
    }
    if(round > 0 && !changed)
      break;
    if(round >= 2 && energy > (1. - tolerance) * previous_energy)
      break;
    previous_energy = energy;
    if(const auto fitted = vsa_fitted_normal(first_sums, unit))
      centers[0] = *fitted;
    if(const auto fitted = vsa_fitted_normal(second_sums, unit))
      centers[1] = *fitted;
  }
}

// Two-means under the plane metric of a region of `count` points: two planes fitted by Lloyd
// rounds (each point to the plane it deviates less from, then each plane refitted), from three
// starts, keeping the cut of least energy: the normals' lines (each normal to the nearer of the
// two main axes of Σ ω n n^T: planes at an angle), the side of the region's plane (parallel
// planes, a step) and the side across the positions' most spread direction (the thesis's cut).
// `side` gets 1 for the second plane's points; returns the two halves' energy (infinity when
// no start gives two non-empty halves).
template <typename PointAt, typename NormalAt, typename WeightAt>
double split_by_plane_two_means(std::size_t count, PointAt point_at, NormalAt normal_at, WeightAt weight_at,
                                double inverse_h2, std::vector<char>& side)
{
  Vsa_region_sums all;
  for(std::size_t k = 0; k < count; ++k)
    all.add(point_at(k), normal_at(k), weight_at(k));
  const auto whole = vsa_fitted_plane(all, inverse_h2);
  side.assign(count, 0);
  if(!whole)
    return std::numeric_limits<double>::infinity();
  const auto& a = all.normal_moments;
  Eigen::Matrix3d normal_moments;
  normal_moments << a[0], a[1], a[2], a[1], a[3], a[4], a[2], a[4], a[5];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(normal_moments);
  const Covariance_eigen spread = weighted_covariance_eigen(count, point_at, weight_at, Eigen_solve::iterative);
  const Eigen::Vector3d first_axis = axes.eigenvectors().col(2), second_axis = axes.eigenvectors().col(1);
  const auto along = [](const std::array<double, 3>& v, const Eigen::Vector3d& u) { return v[0] * u.x() + v[1] * u.y() + v[2] * u.z(); };
  const auto offset_of = [](const Vsa_plane& plane) { return dot3(plane.center, plane.normal); };
  std::vector<char> trial(count), best_side;
  double best_energy = std::numeric_limits<double>::infinity();
  for(int start = 0; start < 3; ++start) {
    for(std::size_t k = 0; k < count; ++k) {
      const std::array<double, 3> p = point_at(k), n = normal_at(k);
      if(start == 0)
        trial[k] = char(std::abs(along(n, second_axis)) > std::abs(along(n, first_axis)));
      else if(start == 1)
        trial[k] = char(dot3(p, whole->normal) > offset_of(*whole));
      else {
        const std::array<double, 3> d = {p[0] - spread.mean[0], p[1] - spread.mean[1], p[2] - spread.mean[2]};
        trial[k] = char(dot3(d, spread.eigenvectors[2]) > 0.);
      }
    }
    double energy = std::numeric_limits<double>::infinity();
    constexpr int max_rounds = 16;
    for(int round = 0; round <= max_rounds; ++round) {
      Vsa_region_sums halves[2];
      for(std::size_t k = 0; k < count; ++k)
        halves[std::size_t(trial[k])].add(point_at(k), normal_at(k), weight_at(k));
      double energies[2];
      const auto first = vsa_fitted_plane(halves[0], inverse_h2, &energies[0]);
      const auto second = vsa_fitted_plane(halves[1], inverse_h2, &energies[1]);
      if(!first || !second) { // a start, or a round, that leaves one side empty cuts nothing
        energy = std::numeric_limits<double>::infinity();
        break;
      }
      energy = energies[0] + energies[1];
      if(round == max_rounds)
        break;
      bool changed = false;
      const double offsets[2] = {offset_of(*first), offset_of(*second)};
      for(std::size_t k = 0; k < count; ++k) {
        const std::array<double, 3> p = point_at(k), n = normal_at(k);
        const char to_second = char(plane_deviation(p, n, second->normal, offsets[1], inverse_h2) <
                                    plane_deviation(p, n, first->normal, offsets[0], inverse_h2));
        changed |= to_second != trial[k];
        trial[k] = to_second;
      }
      if(!changed)
        break;
    }
    if(energy < best_energy) {
      best_energy = energy;
      best_side = trial;
    }
  }
  if(std::isfinite(best_energy))
    side = std::move(best_side);
  return best_energy;
}

// The thesis's split of a region of `count` points: `side` gets 1 for the points beyond the
// weighted center along the most spread direction of the positions (none for a region of one
// point, whose covariance is zero).
template <typename PointAt, typename WeightAt>
void split_by_principal_direction(std::size_t count, PointAt point_at, WeightAt weight_at, std::vector<char>& side)
{
  side.assign(count, 0);
  const Covariance_eigen spread = weighted_covariance_eigen(count, point_at, weight_at, Eigen_solve::iterative);
  if(!(spread.total_weight > 0.))
    return;
  const Eigen::Vector3d center(spread.mean[0], spread.mean[1], spread.mean[2]);
  const Eigen::Vector3d direction(spread.eigenvectors[2][0], spread.eigenvectors[2][1], spread.eigenvectors[2][2]);
  for(std::size_t k = 0; k < count; ++k) {
    const std::array<double, 3> p = point_at(k);
    side[k] = (Eigen::Vector3d(p[0], p[1], p[2]) - center).dot(direction) > 0. ? 1 : 0;
  }
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_METRIC_H
