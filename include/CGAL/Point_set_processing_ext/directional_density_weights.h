// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_DIRECTIONAL_DENSITY_WEIGHTS_H
#define CGAL_POINT_SET_PROCESSING_EXT_DIRECTIONAL_DENSITY_WEIGHTS_H

/// \file directional_density_weights.h
/// Directional density weights σ^Cov, σ^Arc, σ^RBF of thesis §6.2 on each point's tangent plane,
/// for all points of a set or for one neighborhood.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtDensity
/// Which directional density weight σ_ij a neighbor p_j of p_i gets (§6.2).
enum class Density_weight
{
  uniform, ///< σ = 1: no correction (with the shape operator this is Taubin's ω^Tau (6.17))
  cov,     ///< σ^Cov (6.10): the covariance density (6.7), shifted (6.9), reflected at its mean
  arc,     ///< σ^Arc (6.12): half the two arcs adjacent to the neighbor's direction (6.11)
  rbf      ///< σ^RBF (6.15): the bump-function density (6.13)/(6.14), see `Rbf_orientation`
};

/// \ingroup PkgPointSetProcessingExtDensity
/// How the weights of one neighborhood are scaled (§6.2, "partition of unity").
enum class Weight_normalization
{
  mean_one,          ///< Σ_j σ_ij = |N_i| (weights near 1 on a regular |N_i|-gon): the thesis's default
  partition_of_unity ///< Σ_j σ_ij = 1: (6.10), (6.12), (6.15) without the factor |N_i|
};

/// \ingroup PkgPointSetProcessingExtDensity
/// Which way σ^RBF points. (6.13)-(6.15) as printed give a density: large toward dense
/// directions, the opposite of σ^Cov (reflected at its mean) and σ^Arc, which grow toward sparse
/// ones. A weight meant to even out the sampling must grow toward sparse directions, so the
/// default is the normalized reciprocal 1/δ^RBF. Settled by experiment: on 1,000 thinned
/// cylinders (§6.3.2, `density_weight_studies --runs 1000`), PCA normals weighted by the
/// reciprocal err 0.971° on average and beat plain PCA (1.014°) in 99.9 % of the runs; weighted
/// by σ^RBF as printed they err 1.158° and never beat it.
enum class Rbf_orientation
{
  reciprocal, ///< σ_j ∝ 1/δ^RBF(φ_j), normalized as (6.15): grows toward sparse directions (default)
  as_printed  ///< σ_j ∝ δ^RBF(φ_j), (6.15) literally: grows toward dense directions
};

/// \ingroup PkgPointSetProcessingExtDensity
/// The tangent frame of a point (§6.2): the eigen-decomposition of the covariance C_i of the
/// point and its neighbors (N_i ∪ {p_i}, plain barycenter).
struct Tangent_frame
{
  std::array<double, 3> barycenter{};   ///< p̄_i
  std::array<double, 3> v1{};           ///< unit eigenvector of λ1: first tangent direction, φ = 0
  std::array<double, 3> v2{};           ///< unit eigenvector of λ2: second tangent direction
  std::array<double, 3> normal{};       ///< unit eigenvector of λ3 (sign arbitrary)
  std::array<double, 3> eigenvalues{};  ///< λ1 >= λ2 >= λ3 >= 0
  /// True when no tangent plane exists: fewer than two neighbors, all points on one spot, or
  /// all on one line (λ2 <= 1e-12 λ1). Degenerate points get uniform weights.
  bool degenerate = true;
};

namespace defaults {
/// The weights of ch. 6 when `density_weight` is not given: σ^RBF (6.15).
constexpr Density_weight density_weight = Density_weight::rbf;
/// How the weights are normalized when `density_weight_normalization` is not given.
constexpr Weight_normalization density_weight_normalization = Weight_normalization::mean_one;
/// The orientation of σ^RBF when `density_rbf_orientation` is not given.
constexpr Rbf_orientation density_rbf_orientation = Rbf_orientation::reciprocal;
} // namespace defaults

/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr double two_pi = 6.28318530717958647692;

// The frame of §6.2 from the neighbors' offsets p_j - p_i (p_i itself is the origin).
template <typename OffsetAt>
Tangent_frame tangent_frame(std::size_t nb_neighbors, OffsetAt offset_at)
{
  Tangent_frame frame;
  const Covariance_eigen eigen = weighted_covariance_eigen(nb_neighbors + 1, with_origin_first(offset_at),
                                                           [](std::size_t) { return 1.; }, Eigen_solve::closed_form_accurate_largest);
  frame.barycenter = eigen.mean;
  if(!eigen.valid)
    return frame;
  frame.v1 = eigen.eigenvectors[2];
  frame.v2 = eigen.eigenvectors[1];
  frame.normal = eigen.eigenvectors[0];
  for(int l = 0; l < 3; ++l)
    frame.eigenvalues[l] = (std::max)(0., eigen.eigenvalues[2 - l]);
  frame.degenerate = nb_neighbors < 2 || !(frame.eigenvalues[1] > defaults::collinear_ratio * frame.eigenvalues[0]);
  return frame;
}

// Unit direction (cos φ, sin φ) of e^tan in the (v1, v2) basis. A neighbor straight above p_i
// along the normal has no tangential part: it is given the direction of v1 (φ = 0), so that
// every weight stays defined.
inline std::array<double, 2> tangent_direction(const Tangent_frame& frame, const std::array<double, 3>& offset)
{
  const double c = dot3(offset, frame.v1), s = dot3(offset, frame.v2);
  const double length = std::hypot(c, s);
  if(!(length > 0.))
    return {1., 0.};
  return {c / length, s / length};
}

// φ in [0, 2π) of a unit direction.
inline double angle_of(const std::array<double, 2>& direction)
{
  const double phi = std::atan2(direction[1], direction[0]);
  return phi < 0. ? phi + two_pi : phi;
}

// Scales raw positive values so that they sum to |N| (mean_one) or 1.
inline void normalize_weights(Weight_normalization normalization, std::vector<double>& sigma)
{
  const double sum = std::accumulate(sigma.begin(), sigma.end(), 0.);
  const double target = normalization == Weight_normalization::mean_one ? double(sigma.size()) : 1.;
  for(double& s : sigma)
    s *= target / sum;
}

inline void uniform_weights(std::size_t count, Weight_normalization normalization, std::vector<double>& sigma)
{
  sigma.assign(count, normalization == Weight_normalization::mean_one ? 1. : 1. / double(count));
}

// σ^Cov, (6.7) (6.9) (6.10).
template <typename OffsetAt>
void cov_weights(const Tangent_frame& frame, std::size_t count, OffsetAt offset_at,
                 Weight_normalization normalization, std::vector<double>& sigma)
{
  const double l1 = frame.eigenvalues[0], l2 = frame.eigenvalues[1];
  sigma.resize(count);
  double lowest = std::numeric_limits<double>::infinity();
  for(std::size_t j = 0; j < count; ++j) {
    const std::array<double, 2> t = tangent_direction(frame, offset_at(j));
    sigma[j] = (3. * l1 - l2) * t[0] * t[0] + (3. * l2 - l1) * t[1] * t[1]; // δ̄ (6.7)
    lowest = (std::min)(lowest, sigma[j]);
  }
  const double shift = (std::max)(-lowest, 0.); // (6.9)
  double mean = 0.;
  for(double& d : sigma) {
    d += shift;
    mean += d;
  }
  mean /= double(count);
  if(!(mean > 0.)) {
    // Every δ^Cov is 0 (all neighbors along v1 with λ1 > 3 λ2 after the shift): no direction is
    // denser than another, and (6.10) would divide 0 by 0.
    uniform_weights(count, normalization, sigma);
    return;
  }
  // (6.10): 2 - δ/m, i.e. |N| (2m - δ) / Σ (2m - δ). Negative when δ_j > 2m (one neighbor far
  // denser than the mean): kept as printed, the thesis does not clamp.
  const double scale = normalization == Weight_normalization::mean_one ? 1. : 1. / double(count);
  for(double& d : sigma)
    d = scale * (2. - d / mean);
}

// Neighbors sorted by angle, ties by index (§6.2.2): positions into the neighborhood.
template <typename IndexAt>
void angular_order(const std::vector<double>& angles, IndexAt index_at, std::vector<std::size_t>& order)
{
  order.resize(angles.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return angles[a] < angles[b] || (angles[a] == angles[b] && index_at(a) < index_at(b));
  });
}

// Counter-clockwise arc from angle a to angle b in [0, 2π]; `wrap` marks the closing arc from
// the last to the first, which is the full circle when there is one neighbor.
inline double arc(double from, double to, bool wrap)
{
  return wrap ? to + two_pi - from : to - from;
}

// σ^Arc, (6.11) (6.12). The ∢ of (6.11) is read as the arc between consecutive directions along
// the circle (the text's "arc length on the unit circle from p̃_{j_{l-1}} to p̃_{j_l}"), not as the
// angle between the two vectors: they differ only for an arc longer than π (a half-empty
// neighborhood), where the vector angle 2π - arc would make Σ δ^Arc fall below 2π, and to 0
// when all directions coincide, the division by ~0 behind the 10^12 entries of Table 6.4.
// With arcs, Σ δ^Arc = 2π for every neighborhood.
template <typename IndexAt>
void arc_weights(const std::vector<double>& angles, IndexAt index_at, Weight_normalization normalization,
                 std::vector<std::size_t>& order, std::vector<double>& sigma)
{
  const std::size_t count = angles.size();
  angular_order(angles, index_at, order);
  sigma.resize(count);
  for(std::size_t l = 0; l < count; ++l) {
    const std::size_t previous = order[(l + count - 1) % count], current = order[l], next = order[(l + 1) % count];
    const double before = arc(angles[previous], angles[current], l == 0);
    const double after = arc(angles[current], angles[next], l + 1 == count);
    sigma[current] = before / 2. + after / 2.; // (6.11)
  }
  normalize_weights(normalization, sigma); // (6.12)
}

// ψ of (6.14) at angular distance d (already wrapped to [0, π]) with support radius r.
inline double bump(double d, double r)
{
  if(!(d < r))
    return 0.;
  const double x = d / r;
  return std::exp(1. / (x * x - 1.));
}

// σ^RBF, (6.13)-(6.15). Only neighbors within r = 2π/|N| in angle contribute to δ^RBF(φ_j): the
// angularly sorted order finds them in O(|N| log |N|) instead of |N|^2 bump evaluations.
template <typename IndexAt>
void rbf_weights(const std::vector<double>& angles, IndexAt index_at, Weight_normalization normalization,
                 Rbf_orientation orientation, std::vector<std::size_t>& order, std::vector<double>& sigma)
{
  const std::size_t count = angles.size();
  const double r = two_pi / double(count);
  angular_order(angles, index_at, order);
  sigma.assign(count, 0.);
  for(std::size_t l = 0; l < count; ++l) {
    const std::size_t j = order[l];
    double density = bump(0., r); // ψ_j(φ_j)
    // Walk counter-clockwise, then clockwise, while the arc stays below r; `visited` keeps a
    // neighbor from being counted from both sides (all directions within r of each other).
    std::size_t visited = 0;
    for(bool counter_clockwise : {true, false})
      for(std::size_t step = 1; visited + 1 < count; ++step, ++visited) {
        const std::size_t m = order[counter_clockwise ? (l + step) % count : (l + count - step) % count];
        double d = counter_clockwise ? angles[m] - angles[j] : angles[j] - angles[m];
        if(d < 0.)
          d += two_pi;
        if(!(d < r))
          break;
        density += bump(d, r);
      }
    density /= double(count); // (6.13)
    sigma[j] = orientation == Rbf_orientation::as_printed ? density : 1. / density;
  }
  normalize_weights(normalization, sigma); // (6.15)
}

// Options of one weight computation, parsed once from the named parameters.
struct Density_options
{
  Density_weight kind = defaults::density_weight;
  Weight_normalization normalization = defaults::density_weight_normalization;
  Rbf_orientation orientation = defaults::density_rbf_orientation;
};

// Per-thread scratch of the per-point kernel.
struct Density_scratch
{
  std::vector<double> angles;
  std::vector<std::size_t> order;
};

// The weights of one neighborhood: the package's single implementation of §6.2.
template <typename OffsetAt, typename IndexAt>
void density_weights(const Tangent_frame& frame, std::size_t count, OffsetAt offset_at, IndexAt index_at,
                     const Density_options& options, Density_scratch& scratch, std::vector<double>& sigma)
{
  if(count == 0) {
    sigma.clear();
    return;
  }
  if(frame.degenerate || options.kind == Density_weight::uniform) {
    uniform_weights(count, options.normalization, sigma);
    return;
  }
  if(options.kind == Density_weight::cov) {
    cov_weights(frame, count, offset_at, options.normalization, sigma);
    return;
  }
  scratch.angles.resize(count);
  for(std::size_t j = 0; j < count; ++j)
    scratch.angles[j] = angle_of(tangent_direction(frame, offset_at(j)));
  if(options.kind == Density_weight::arc)
    arc_weights(scratch.angles, index_at, options.normalization, scratch.order, sigma);
  else
    rbf_weights(scratch.angles, index_at, options.normalization, options.orientation, scratch.order, sigma);
}

template <typename NamedParameters>
Density_options density_options(const NamedParameters& np)
{
  Density_options options;
  options.kind = parameter_or(np, internal_np::density_weight, defaults::density_weight);
  options.normalization = parameter_or(np, internal_np::density_weight_normalization, defaults::density_weight_normalization);
  options.orientation = parameter_or(np, internal_np::density_rbf_orientation, defaults::density_rbf_orientation);
  return options;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtDensity
/// The tangent frame (§6.2) of one neighborhood given by the offsets p_j - p_i of its members
/// from the point p_i (which is at the origin and belongs to the covariance).
inline Tangent_frame tangent_frame(const std::vector<std::array<double, 3>>& offsets)
{
  return internal::tangent_frame(offsets.size(), [&](std::size_t j) { return offsets[j]; });
}

/// \ingroup PkgPointSetProcessingExtDensity
/// The directional density weights σ_ij (§6.2) of one neighborhood, for users with their own
/// neighborhoods or operators.
///
/// \param offsets p_j - p_i for the neighbors p_j of p_i (p_i itself excluded)
/// \param np `density_weight` (default `Density_weight::rbf`), `density_weight_normalization`
///        (default `mean_one`), `density_rbf_orientation` (default `reciprocal`)
/// \returns one weight per offset, in the same order. Ties in angle are broken by position in
///          `offsets` (the thesis breaks them by index: pass offsets sorted by index for that).
///          A degenerate frame (see `Tangent_frame`) gives uniform weights.
template <typename NamedParameters = parameters::Default_named_parameters>
std::vector<double> directional_density_weights(const std::vector<std::array<double, 3>>& offsets,
                                                const NamedParameters& np = parameters::default_values())
{
  const internal::Density_options options = internal::density_options(np);
  const Tangent_frame frame = tangent_frame(offsets);
  internal::Density_scratch scratch;
  std::vector<double> sigma;
  internal::density_weights(frame, offsets.size(), [&](std::size_t j) { return offsets[j]; },
                            [](std::size_t j) { return j; }, options, scratch, sigma);
  return sigma;
}

/// \ingroup PkgPointSetProcessingExtDensity
/// The directional density weights of all points of a set, with the neighborhoods and tangent
/// frames they were computed on.
struct Directional_density_weights
{
  Neighborhoods neighborhoods;            ///< N_i of every point (rows in spatial order)
  std::vector<double> weights;            ///< σ_ij, aligned with the entries of `neighborhoods`
  std::vector<Tangent_frame> frames;      ///< the frame of every point, by input index

  /// The weights of the neighbors of point `i`, in the order of `neighborhoods.neighbors(i)`.
  const double* weights_of(std::size_t i) const
  {
    return weights.data() + neighborhoods.first_entry(i);
  }
};

/// \ingroup PkgPointSetProcessingExtDensity
/// Computes, for every point p_i of a neighbor search, its neighborhood N_i, its tangent frame
/// (§6.2) and the directional density weight σ_ij of each neighbor p_j.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \param search the neighbor search (`Kd_tree_search` or another back end)
/// \param np named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{neighborhood} \cgalParamDescription{N_i}
///     \cgalParamDefault{`Neighborhood::relaxed_k_nearest(12)`, the relaxed neighborhood (6.1)} \cgalParamNEnd
///   \cgalParamNBegin{density_weight} \cgalParamDescription{which σ}
///     \cgalParamDefault{`Density_weight::rbf`} \cgalParamNEnd
///   \cgalParamNBegin{density_weight_normalization} \cgalParamDescription{Σ_j σ_ij = |N_i| or 1}
///     \cgalParamDefault{`Weight_normalization::mean_one`} \cgalParamNEnd
///   \cgalParamNBegin{density_rbf_orientation} \cgalParamDescription{σ^RBF toward sparse or dense directions}
///     \cgalParamDefault{`Rbf_orientation::reciprocal`} \cgalParamNEnd
///   \cgalParamNBegin{callback} \cgalParamDescription{progress in [0, 1]; false cancels and an
///     empty result is returned} \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Degenerate cases: a point without neighbors has an empty row; a degenerate frame (fewer than
/// two neighbors, all on one spot or one line) gives uniform weights. No weight is NaN.
///
/// Complexity: one neighborhood query per point, then O(|N_i| log |N_i|).
template <typename ConcurrencyTag, typename NeighborSearch,
          typename NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<is_neighbor_search_v<NeighborSearch>, int> = 0>
Directional_density_weights compute_directional_density_weights(const NeighborSearch& search,
                                                                const NamedParameters& np = parameters::default_values())
{
  const internal::Density_options options = internal::density_options(np);
  const Neighborhood definition =
    internal::parameter_or(np, internal_np::neighborhood, Neighborhood::relaxed_k_nearest(defaults::density_k));
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());

  Directional_density_weights result;
  result.neighborhoods = compute_neighborhoods<ConcurrencyTag>(search, definition, callback);
  if(result.neighborhoods.empty())
    return result;
  const std::size_t n = search.size();
  result.weights.resize(result.neighborhoods.total_size());
  result.frames.resize(n);
  const auto& order = result.neighborhoods.order();
  internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    internal::Density_scratch scratch;
    std::vector<double> sigma;
    for(std::size_t row = begin; row < end; ++row) {
      const std::size_t i = order[row];
      const Neighborhoods::Range neighbors = result.neighborhoods.neighbors(i);
      auto offset_at = [&](std::size_t j) { return internal::offset(search, i, neighbors.index(j)); };
      result.frames[i] = internal::tangent_frame(neighbors.size(), offset_at);
      internal::density_weights(result.frames[i], neighbors.size(), offset_at,
                                [&](std::size_t j) { return neighbors.index(j); }, options, scratch, sigma);
      std::copy(sigma.begin(), sigma.end(), result.weights.begin() + std::ptrdiff_t(result.neighborhoods.first_entry(i)));
    }
  });
  return result;
}

/// \ingroup PkgPointSetProcessingExtDensity
/// Same as above on a point range (e.g. `CGAL::Point_set_3`), through a `Kd_tree_search` built
/// here; `point_map` and `geom_traits` are read from `np` as well. Indices are positions in the
/// range.
/// \throws Invalid_input_data (a `std::invalid_argument`) for an empty range or non-finite
///         coordinates; `std::invalid_argument` for a parameter out of range.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters,
          std::enable_if_t<!is_neighbor_search_v<PointRange>, int> = 0>
Directional_density_weights compute_directional_density_weights(const PointRange& points,
                                                                const NamedParameters& np = parameters::default_values())
{
  return compute_directional_density_weights<ConcurrencyTag>(make_kd_tree_search<ConcurrencyTag>(points, np), np);
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_DIRECTIONAL_DENSITY_WEIGHTS_H
