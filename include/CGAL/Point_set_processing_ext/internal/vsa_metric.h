// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_METRIC_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VSA_METRIC_H

// The L^{2,1} metric of the point-set VSA (thesis §5.2.2, (5.3)-(5.5)) and the two ways of
// splitting a region (§5.2.4), on plain arrays: what Point_set_shape_approximation measures and
// cuts with.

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

// The sums of a region that (5.5) needs.
struct Vsa_region_sums
{
  std::array<double, 3> weighted_normal{}; // Σ ω n
  double weight = 0.;                      // Σ ω
  std::size_t count = 0;
  void add(const std::array<double, 3>& n, double w)
  {
    for(int c = 0; c < 3; ++c)
      weighted_normal[c] += w * n[c];
    weight += w;
    ++count;
  }
  void merge(const Vsa_region_sums& other)
  {
    for(int c = 0; c < 3; ++c)
      weighted_normal[c] += other.weighted_normal[c];
    weight += other.weight;
    count += other.count;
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
