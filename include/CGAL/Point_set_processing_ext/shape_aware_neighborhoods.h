// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_SHAPE_AWARE_NEIGHBORHOODS_H
#define CGAL_POINT_SET_PROCESSING_EXT_SHAPE_AWARE_NEIGHBORHOODS_H

/// \file shape_aware_neighborhoods.h
/// Shape-aware neighborhoods (thesis §1.3): the cosine sigmoid, the weights (1.13), the weighted
/// covariance (1.14), the eigen-entropy measures (1.10)-(1.12) and the per-point choice of k.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/neighborhood_reach.h>
#include <CGAL/Point_set_processing_ext/internal/symmetric_eigenvalues.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtShapeAware
/// Checks the parameters (a, b) of the cosine sigmoid (Definition 1) as every function that takes
/// them does, so that a front end can refuse them before it reads any data.
/// \throws std::invalid_argument unless 0 <= a < 1 and b >= 1 (b may be infinite).
inline void check_sigmoid_parameters(double a, double b)
{
  internal::require(a >= 0. && a < 1., "sigmoid_a", "in [0, 1)", a);
  internal::require(b >= 1., "sigmoid_b", ">= 1 (or infinity)", b); // NaN fails both comparisons
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// Definition 1 without parameter checks, for inner loops.
inline double cosine_sigmoid_unchecked(double x, double a, double b)
{
  if(x < a)
    return 0.;
  if(std::isinf(b))
    return 1.; // a' = a: the sharp cut-off
  const double a_prime = (1. - a) / b + a;
  if(x >= a_prime)
    return 1.;
  constexpr double pi = 3.14159265358979323846;
  const double c = b * pi / (1. - a);
  return 0.5 - 0.5 * std::cos(c * (x - a));
}

// The weight (1.13) from the dot product of two unit normals, clamped against rounding.
inline double shape_aware_weight_of_dot(double dot, double a, double b)
{
  return cosine_sigmoid_unchecked((std::clamp(dot, -1., 1.) + 1.) / 2., a, b); // (1.13)
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtShapeAware
/// The cosine sigmoid sig^cos_{a,b}(x) of Definition 1: 0 below `a`, a half cosine wave rising
/// to 1 on [a, a') with a' = (1 - a)/b + a, and 1 from a' on. `b = +infinity` is the sharp
/// cut-off at `a` (0 below, 1 from `a` on).
///
/// Throws `std::invalid_argument` if `a` is not in [0, 1), `b` is not >= 1, or `x` is not in
/// [0, 1] (all NaN included).
inline double cosine_sigmoid(double x, double a, double b)
{
  check_sigmoid_parameters(a, b);
  internal::require(x >= 0. && x <= 1., "x", "in [0, 1]", x);
  return internal::cosine_sigmoid_unchecked(x, a, b);
}

/// \ingroup PkgPointSetProcessingExtShapeAware
/// The shape-aware weight w_ij^sig(a, b) of (1.13) between two unit normals:
/// sig^cos_{a,b}((<n_i, n_j> + 1) / 2). Equal normals weigh 1, opposite normals 0.
///
/// The dot product is clamped to [-1, 1] against rounding. Throws as `cosine_sigmoid()`.
template <typename Vector_3>
double shape_aware_weight(const Vector_3& n_i, const Vector_3& n_j, double a, double b)
{
  check_sigmoid_parameters(a, b);
  return internal::shape_aware_weight_of_dot(CGAL::to_double(n_i * n_j), a, b);
}

/// \ingroup PkgPointSetProcessingExtShapeAware
/// The eigenvalue features of one neighborhood: (1.10), (1.11) and (1.12).
struct Eigen_entropy
{
  std::array<double, 3> eigenvalues{}; ///< λ1 >= λ2 >= λ3 >= 0 (negative rounding clamped to 0)
  double linearity = 0.;  ///< L = (λ1 - λ2)/λ1 (1.10)
  double planarity = 0.;  ///< P = (λ2 - λ3)/λ1 (1.10)
  double scattering = 0.; ///< S = λ3/λ1 (1.10)
  double e_dim = 0.;      ///< dimensionality entropy (1.11)
  double e_lambda = 0.;   ///< eigen-entropy (1.12)
  bool degenerate = true; ///< λ1 == 0: no spread at all, the measures are undefined
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// -Σ_l (x_l / t) ln(x_l / t) for x_l >= 0 with Σ x_l = t > 0, written as -(1/t) Σ x_l (ln x_l -
// ln t): one division, and a term with x_l = t is exactly 0 (a flat ring, λ1 = λ2 and λ3 = 0,
// gives E^dim = 0 exactly, which the smallest-k rule needs to see the tie). A vanishing x_l is
// dropped (§1.3: 0 ln 0 = 0). `log_t` is ln t, shared by the callers.
inline double entropy_of_parts(double x1, double x2, double x3, double total, double log_t)
{
  const auto term = [log_t](double x) { return x > 0. ? x * (std::log(x) - log_t) : 0.; };
  return -(term(x1) + term(x2) + term(x3)) / total;
}

// E^dim (1.11) and E^λ (1.12) from eigenvalues sorted decreasingly, λ1 > 0 and λ3 >= 0: the form
// the size selection's inner loop calls, 15 times per point (6 logarithms, 2 divisions).
// E^dim's parts are L, P, S of (1.10) times λ1: λ1 - λ2, λ2 - λ3, λ3.
inline std::pair<double, double> entropies_of_sorted(double l1, double l2, double l3)
{
  const double log_l1 = std::log(l1), sum = l1 + l2 + l3;
  return {entropy_of_parts(l1 - l2, l2 - l3, l3, l1, log_l1), entropy_of_parts(l1, l2, l3, sum, std::log(sum))};
}

// (1.10)-(1.12) from eigenvalues already sorted decreasingly. Negative rounding is clamped to 0.
inline Eigen_entropy entropy_measures_of_sorted(double l1, double l2, double l3)
{
  l1 = (std::max)(0., l1);
  l2 = (std::max)(0., l2);
  l3 = (std::max)(0., l3);
  Eigen_entropy e;
  e.eigenvalues = {l1, l2, l3};
  if(!(l1 > 0.))
    return e;
  e.degenerate = false;
  e.linearity = (l1 - l2) / l1;  // (1.10)
  e.planarity = (l2 - l3) / l1;  // (1.10)
  e.scattering = l3 / l1;        // (1.10)
  std::tie(e.e_dim, e.e_lambda) = entropies_of_sorted(l1, l2, l3); // (1.11), (1.12)
  return e;
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtShapeAware
/// Computes linearity, planarity, scattering (1.10), E^dim (1.11) and E^λ (1.12) from the
/// eigenvalues of a covariance matrix (any order; they are sorted).
///
/// Equal or zero eigenvalues are handled as in §1.3: a term whose factor is 0 (λ1 = λ2 gives
/// L = 0, λ2 = λ3 gives P = 0, λ3 = 0 gives S = 0) contributes 0, which is also the limit of
/// -x ln x. If λ1 = 0 (all weights 0, or all neighbors on one point) the result is `degenerate`
/// and all measures are 0. Scale invariant: multiplying the eigenvalues by c > 0 changes nothing.
inline Eigen_entropy eigen_entropy_measures(std::array<double, 3> eigenvalues)
{
  std::sort(eigenvalues.begin(), eigenvalues.end(), [](double a, double b) { return a > b; });
  return internal::entropy_measures_of_sorted(eigenvalues[0], eigenvalues[1], eigenvalues[2]);
}

/// \ingroup PkgPointSetProcessingExtShapeAware
/// The shape-aware covariance C_i^sig(a, b) of (1.14) of one neighborhood:
/// Σ_j w_j (p_j - p̄)(p_j - p̄)^T, where p̄ is the plain (unweighted) barycenter of the neighbors,
/// as printed in (1.14). With all weights 1 it is the covariance (1.9).
///
/// Returns the 3x3 matrix row-major. Throws `std::invalid_argument` if the sizes differ, a weight
/// is negative or not finite, or `neighbors` is empty.
template <typename Point_3>
std::array<double, 9> shape_aware_covariance(const std::vector<Point_3>& neighbors,
                                             const std::vector<double>& weights)
{
  internal::require(!neighbors.empty(), "neighbors", "non-empty", "an empty range");
  internal::require(weights.size() == neighbors.size(), "weights", "as many as the neighbors",
                    weights.size());
  const Point_3& origin = neighbors.front();
  internal::Covariance_sums sums;
  for(std::size_t j = 0; j < neighbors.size(); ++j) {
    internal::require(std::isfinite(weights[j]) && weights[j] >= 0., "weights", "finite and >= 0",
                      weights[j]);
    sums.add({CGAL::to_double(neighbors[j].x() - origin.x()),
              CGAL::to_double(neighbors[j].y() - origin.y()),
              CGAL::to_double(neighbors[j].z() - origin.z())},
             weights[j]);
  }
  const internal::Symmetric_3x3 c = sums.covariance();
  return {c.xx, c.xy, c.xz, c.xy, c.yy, c.yz, c.xz, c.yz, c.zz};
}

/// \ingroup PkgPointSetProcessingExtShapeAware
/// Per-point result of `select_shape_aware_neighborhood_sizes()`, in the input range's order.
///
/// A point is *failed* when its weighted covariance degenerates for every k of the scanned range
/// (all weights 0, e.g. no neighbor with a similar enough normal, or all neighbors on one spot):
/// the "n.a." cells of Tables B.1-B.4. Failed points have k = 0 and measures NaN, and are listed
/// in `failed_points`; the statistics skip them.
struct Shape_aware_neighborhood_sizes
{
  std::vector<std::uint32_t> k_dim;    ///< k_i^dim: the k minimizing E_i^dim (smallest on ties)
  std::vector<std::uint32_t> k_lambda; ///< k_i^λ: the k minimizing E_i^λ (smallest on ties)
  std::vector<double> e_dim;           ///< min over k of E_i^dim (1.11)
  std::vector<double> e_lambda;        ///< min over k of E_i^λ (1.12)
  std::vector<std::size_t> failed_points; ///< indices of failed points, increasing

  /// Minimum, maximum, mean (this is (1.15)/(1.16)) and population standard deviation.
  struct Statistics
  {
    double min = 0., max = 0., mean = 0., standard_deviation = 0.;
    std::size_t count = 0; ///< number of points that entered (the non-failed ones)
  };
  Statistics e_dim_statistics() const { return statistics(e_dim); }       ///< of E^dim, (1.15)
  Statistics e_lambda_statistics() const { return statistics(e_lambda); } ///< of E^λ, (1.16)

  /// \cond SKIP_IN_MANUAL
  static Statistics statistics(const std::vector<double>& values)
  {
    Statistics s;
    s.min = std::numeric_limits<double>::infinity();
    s.max = -s.min;
    double sum = 0., sum_sq = 0.;
    for(double v : values) {
      if(std::isnan(v))
        continue;
      ++s.count;
      s.min = (std::min)(s.min, v);
      s.max = (std::max)(s.max, v);
      sum += v;
    }
    if(s.count == 0)
      return Statistics();
    s.mean = sum / double(s.count);
    for(double v : values)
      if(!std::isnan(v))
        sum_sq += (v - s.mean) * (v - s.mean);
    s.standard_deviation = std::sqrt(sum_sq / double(s.count));
    return s;
  }
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Shape_aware_params
{
  double a = defaults::sigmoid_a;
  double b = defaults::sigmoid_b;
  std::size_t k_min = defaults::k_min;
  std::size_t k_max = defaults::k_max;
  std::function<bool(double)> callback;
};

template <typename NamedParameters>
Shape_aware_params shape_aware_params(const NamedParameters& np)
{
  Shape_aware_params p;
  p.a = parameter_or(np, internal_np::sigmoid_a, defaults::sigmoid_a);
  p.b = parameter_or(np, internal_np::sigmoid_b, defaults::sigmoid_b);
  p.k_min = parameter_or(np, internal_np::k_min, defaults::k_min);
  p.k_max = parameter_or(np, internal_np::k_max, defaults::k_max);
  p.callback = parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());
  check_sigmoid_parameters(p.a, p.b);
  require(p.k_min >= 2, "k_min", ">= 2 (a covariance needs two points)", p.k_min);
  require(p.k_max >= p.k_min, "k_max", ">= k_min", p.k_max);
  return p;
}

// The per-point kernel: scans k = k_min..k_max over the sorted k_max neighbors with running
// sums (one query, O(k_max) updates, one closed-form 3x3 eigenvalue solve per k).
struct Size_choice
{
  std::uint32_t k_dim = 0, k_lambda = 0;
  double e_dim = std::numeric_limits<double>::quiet_NaN();
  double e_lambda = std::numeric_limits<double>::quiet_NaN();
};

template <typename PointAt, typename WeightAt>
Size_choice choose_neighborhood_size(std::size_t nb_neighbors, PointAt point_at, WeightAt weight_at,
                                     std::size_t k_min, std::size_t k_max)
{
  Size_choice choice;
  Covariance_sums sums;
  const std::size_t last = (std::min)(k_max, nb_neighbors);
  for(std::size_t j = 0; j < last; ++j) {
    sums.add(point_at(j), weight_at(j));
    const std::size_t k = j + 1;
    if(k < k_min || !(sums.weight > 0.))
      continue;
    const std::array<double, 3> l = symmetric_eigenvalues(sums.covariance()); // sorted
    const double l1 = (std::max)(0., l[0]);
    if(!(l1 > 0.)) // degenerate: no spread at this k
      continue;
    const auto [e_dim, e_lambda] = entropies_of_sorted(l1, (std::max)(0., l[1]), (std::max)(0., l[2]));
    if(!(e_dim >= choice.e_dim)) { // also true while choice.e_dim is NaN
      choice.e_dim = e_dim;
      choice.k_dim = std::uint32_t(k);
    }
    if(!(e_lambda >= choice.e_lambda)) {
      choice.e_lambda = e_lambda;
      choice.k_lambda = std::uint32_t(k);
    }
  }
  return choice;
}

// The selection on `search`. `reach`, when not null, receives each point's reach: its k_max-th
// neighbor's distance, the farthest point its choice depends on (infinite when the set holds
// fewer than k_max other points).
template <typename ConcurrencyTag, typename NeighborSearch, typename Vector_3>
Shape_aware_neighborhood_sizes shape_aware_sizes(const NeighborSearch& search, const std::vector<Vector_3>& normals,
                                                 const Shape_aware_params& params, std::vector<double>* reach)
{
  const std::size_t n = search.size();
  require(normals.size() == n, "normals", "one per point", normals.size());
  // Normals and points are read once per neighbor, both by position in spatial order (which the
  // neighbors carry): they share cache lines the way the neighbors do, with no scattered read.
  const auto& order = search.spatial_order();
  std::vector<std::array<double, 3>> unit_normals(n); // by position in spatial order
  for(std::size_t s = 0; s < n; ++s)
    unit_normals[s] = unit_normal(normals[order[s]], order[s]);

  // Choices are stored by position in spatial order, where the loop is, and scattered to input
  // order afterwards in one pass: four scattered writes per point inside the loop cost 15 %.
  std::vector<Size_choice> choices(n);
  if(reach)
    reach->assign(n, 0.);
  const bool complete = for_each_neighborhood_in_spatial_order<ConcurrencyTag>(
    search, Neighborhood::k_nearest(params.k_max),
    [&](std::size_t s, std::size_t i, const std::vector<Neighbor>& neighbors) {
      if(reach)
        (*reach)[i] = k_nearest_reach(neighbors, params.k_max);
      const auto& ni = unit_normals[s];
      choices[s] = choose_neighborhood_size(
        neighbors.size(),
        [&](std::size_t j) { return offset_in_spatial_order(search, s, neighbors[j].position); },
        [&](std::size_t j) {
          const auto& nj = unit_normals[neighbors[j].position];
          return shape_aware_weight_of_dot(ni[0] * nj[0] + ni[1] * nj[1] + ni[2] * nj[2], params.a, params.b);
        },
        params.k_min, params.k_max);
    },
    params.callback);
  if(!complete)
    return Shape_aware_neighborhood_sizes();
  Shape_aware_neighborhood_sizes result;
  result.k_dim.resize(n);
  result.k_lambda.resize(n);
  result.e_dim.resize(n);
  result.e_lambda.resize(n);
  for(std::size_t s = 0; s < n; ++s) {
    const std::size_t i = order[s];
    result.k_dim[i] = choices[s].k_dim;
    result.k_lambda[i] = choices[s].k_lambda;
    result.e_dim[i] = choices[s].e_dim;
    result.e_lambda[i] = choices[s].e_lambda;
  }
  for(std::size_t i = 0; i < n; ++i)
    if(result.k_dim[i] == 0)
      result.failed_points.push_back(i);
  return result;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtShapeAware
/// Chooses, for every point, the neighborhood sizes k_i^dim and k_i^λ in [k_min, k_max] that
/// minimize E^dim (1.11) and E^λ (1.12) of the shape-aware covariance (1.14) of its k nearest
/// neighbors (§1.4), on a search built beforehand (reuse it across calls).
///
/// \param search the neighbor search over the points (`Kd_tree_search` or another back end)
/// \param normals one normal per point, in the search's index order (normalized internally)
/// \param np named parameters: `sigmoid_a`, `sigmoid_b`, `k_min`, `k_max`, `callback`, as in the
///        range overload; `neighborhood_reach_map` keyed by the point's index (`std::size_t`).
///
/// Complexity: one k_max-nearest query per point, then O(k_max) work: O(n k_max log n) expected.
template <typename ConcurrencyTag, typename NeighborSearch, typename Vector_3,
          typename NamedParameters = parameters::Default_named_parameters>
Shape_aware_neighborhood_sizes
select_shape_aware_neighborhood_sizes(const NeighborSearch& search,
                                      const std::vector<Vector_3>& normals,
                                      const NamedParameters& np = parameters::default_values())
{
  std::vector<double> reach;
  Shape_aware_neighborhood_sizes result = internal::shape_aware_sizes<ConcurrencyTag>(
    search, normals, internal::shape_aware_params(np), internal::wants_reach<NamedParameters>() ? &reach : nullptr);
  if(!result.k_dim.empty())
    internal::put_reach_by_index(np, reach);
  return result;
}

/// \ingroup PkgPointSetProcessingExtShapeAware
/// Chooses, for every point of `points`, the neighborhood sizes k_i^dim and k_i^λ in
/// [k_min, k_max] minimizing E^dim (1.11) and E^λ (1.12) of the shape-aware covariance (1.14) of
/// its k nearest neighbors (1.1), weighted by (1.13) (§1.3-1.4). The averages (1.15)/(1.16) are
/// `e_dim_statistics().mean` and `e_lambda_statistics().mean` of the result.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \tparam PointRange a range of points with normals, e.g. `CGAL::Point_set_3`
/// \param points the input; not modified
/// \param np named parameters from `CGAL::Point_set_processing_ext::parameters`:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map} \cgalParamDescription{the points}
///     \cgalParamDefault{`points.point_map()` for `Point_set_3`, else identity} \cgalParamNEnd
///   \cgalParamNBegin{normal_map} \cgalParamDescription{the normals n_i, required; oriented
///     consistently (outward), normalized internally} \cgalParamNEnd
///   \cgalParamNBegin{sigmoid_a} \cgalParamDescription{shift a of Definition 1}
///     \cgalParamType{double in [0, 1)} \cgalParamDefault{0.75} \cgalParamNEnd
///   \cgalParamNBegin{sigmoid_b} \cgalParamDescription{steepness b of Definition 1;
///     `std::numeric_limits<double>::infinity()` is the sharp cut-off}
///     \cgalParamType{double >= 1} \cgalParamDefault{1} \cgalParamNEnd
///   \cgalParamNBegin{k_min} \cgalParamDescription{smallest k scanned}
///     \cgalParamType{std::size_t >= 2} \cgalParamDefault{6} \cgalParamNEnd
///   \cgalParamNBegin{k_max} \cgalParamDescription{largest k scanned}
///     \cgalParamType{std::size_t >= k_min} \cgalParamDefault{20} \cgalParamNEnd
///   \cgalParamNBegin{callback} \cgalParamDescription{progress in [0, 1]; return false to cancel,
///     then an empty result is returned} \cgalParamType{std::function<bool(double)>}
///     \cgalParamDefault{none} \cgalParamNEnd
///   \cgalParamNBegin{neighborhood_reach_map} \cgalParamDescription{optional output: each
///     point's k_max-th neighbor distance, the farthest point its choice depends on (infinite
///     when the set holds fewer than k_max other points); a tiled run checks its halo with it}
///     \cgalParamType{a writable property map from the point to `double`}
///     \cgalParamDefault{none} \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Conventions: the query point is not among its own k neighbors (§1.1.1); with a = 0 and
/// b = infinity all weights are 1, which is the unweighted selection of [WJM14]; the mean p̄ of
/// (1.14) is the plain barycenter of the k neighbors, as printed (zero-weight neighbors move it).
/// Sets with fewer than k_min + 1 points fail at every point.
///
/// \throws std::invalid_argument for a ∉ [0, 1), b < 1, k_min < 2, k_max < k_min;
///         `Invalid_input_data` for an empty range, non-finite coordinates, a missing normal map
///         or zero normals; `points` is never modified.
///
/// Complexity: one k-d tree build, O(n log n), then one k_max-nearest query and O(k_max) work per
/// point.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Shape_aware_neighborhood_sizes
select_shape_aware_neighborhood_sizes(const PointRange& points,
                                      const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  static_assert(NP_helper::has_normal_map(),
                "select_shape_aware_neighborhood_sizes requires a normal_map");
  using Kernel = typename NP_helper::Geom_traits;
  using Vector_3 = typename Kernel::Vector_3;
  internal::shape_aware_params(np); // reject bad parameters before the tree is built
  internal::require_data(internal::has_normals(points, np), "normal_map", "present (Point_set_3::add_normal_map())", "none");
  const auto normal_map = NP_helper::get_normal_map(points, np);
  std::vector<Vector_3> normals;
  normals.reserve(points.size());
  for(const auto& item : points)
    normals.push_back(get(normal_map, item));
  const auto search = make_kd_tree_search<ConcurrencyTag>(points, np);
  std::vector<double> reach;
  Shape_aware_neighborhood_sizes result = internal::shape_aware_sizes<ConcurrencyTag>(
    search, normals, internal::shape_aware_params(np), internal::wants_reach<NamedParameters>() ? &reach : nullptr);
  if(!result.k_dim.empty())
    internal::put_reach(points, np, reach);
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_SHAPE_AWARE_NEIGHBORHOODS_H
