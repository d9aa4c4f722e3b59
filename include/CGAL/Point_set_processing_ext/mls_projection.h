// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_MLS_PROJECTION_H
#define CGAL_POINT_SET_PROCESSING_EXT_MLS_PROJECTION_H

/// \file mls_projection.h
/// The moving least squares projection of Sober and Levin (thesis §4.4.1, §1.5.2): the local
/// hyperplane of (4.2), the local polynomial of (4.4), the projection (4.5), the local charts and
/// transition maps of §4.4.2, and the automatic radius of §7.3.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/mls_fitting.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/neighborhood_reach.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtMls
/// How one MLS projection ended.
enum class Mls_status
{
  converged,        ///< step one converged; the projection is valid
  not_converged,    ///< step one hit its iteration limit; the last iterate was used
  too_few_neighbors ///< fewer than 3 weighted samples, or all collinear: not projected
};

/// \ingroup PkgPointSetProcessingExtMls
/// The local chart φ of one point (§4.4.2): coordinates on the hyperplane H_p of step one and
/// the lift back by the polynomial of step two.
///
/// The chart has origin q (the foot point of step one) and the right-handed orthonormal frame
/// (`first_axis()`, `second_axis()`, `plane_normal()`). `coordinates(x)` is φ restricted to the
/// MLS surface: the orthogonal projection of x onto H_p in that frame. `point(u, v)` is φ^-1:
/// q + u e1 + v e2 + P(u, v) a, a point of the local approximation of the surface. Charts are
/// plain values: keep them, copy them, evaluate them anywhere (they are accurate within about r
/// of the origin, where the polynomial was fitted).
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Mls_chart
{
public:
  using Point_2 = typename GeomTraits::Point_2;
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;

  Mls_chart() = default;
  /// \cond SKIP_IN_MANUAL
  Mls_chart(const internal::Vec3& base, const internal::Mls_fit& fit) : m_fit(fit)
  {
    for(int c = 0; c < 3; ++c)
      m_origin[c] = base[c] + fit.origin[c];
  }
  /// \endcond

  Point_3 origin() const { return Point_3(m_origin[0], m_origin[1], m_origin[2]); } ///< q
  Vector_3 plane_normal() const { return vector(m_fit.normal); } ///< a, the unit normal of H_p
  Vector_3 first_axis() const { return vector(m_fit.e1); }       ///< e1: the u direction
  Vector_3 second_axis() const { return vector(m_fit.e2); }      ///< e2 = a x e1: the v direction
  unsigned int degree() const { return m_fit.degree; } ///< degree of the polynomial (4.4) actually fitted
  double radius() const { return m_fit.radius; }       ///< r of θ (4.3)

  /// φ: the chart coordinates (u, v) of x, its orthogonal projection onto H_p.
  Point_2 coordinates(const Point_3& x) const
  {
    const internal::Vec3 d = offset(x);
    return Point_2(internal::dot3(d, m_fit.e1), internal::dot3(d, m_fit.e2));
  }

  /// The height P(u, v) of the polynomial of step two over H_p.
  double height(const Point_2& uv) const { return internal::polynomial_with_gradient(m_fit, uv.x(), uv.y())[0]; }

  /// φ^-1: the point q + u e1 + v e2 + P(u, v) a.
  Point_3 point(const Point_2& uv) const
  {
    const double h = height(uv);
    double x[3];
    for(int c = 0; c < 3; ++c)
      x[c] = m_origin[c] + uv.x() * m_fit.e1[c] + uv.y() * m_fit.e2[c] + h * m_fit.normal[c];
    return Point_3(x[0], x[1], x[2]);
  }

  /// The unit normal of the graph of P at (u, v), on the side of `plane_normal()`.
  Vector_3 normal(const Point_2& uv) const
  {
    const std::array<double, 3> g = internal::polynomial_with_gradient(m_fit, uv.x(), uv.y());
    internal::Vec3 n;
    for(int c = 0; c < 3; ++c)
      n[c] = m_fit.normal[c] - g[1] * m_fit.e1[c] - g[2] * m_fit.e2[c];
    return vector(internal::normalized3(n));
  }

  /// The MLS projection p' of the point the chart was built for: `point(0, 0)`, see (4.5).
  Point_3 projection() const { return point(Point_2(0., 0.)); }

private:
  internal::Vec3 offset(const Point_3& x) const
  {
    return {CGAL::to_double(x.x()) - m_origin[0], CGAL::to_double(x.y()) - m_origin[1],
            CGAL::to_double(x.z()) - m_origin[2]};
  }
  static Vector_3 vector(const internal::Vec3& v) { return Vector_3(v[0], v[1], v[2]); }

  internal::Mls_fit m_fit;
  internal::Vec3 m_origin{};
};

/// \ingroup PkgPointSetProcessingExtMls
/// The transition map φ_to ∘ φ_from^-1 of §4.4.2: chart coordinates of `from` to those of `to`,
/// through the point `from.point(uv)` of the local surface. Smooth (a polynomial followed by an
/// affine map); meaningful where the two charts overlap (within about r of both origins).
template <typename GeomTraits>
typename GeomTraits::Point_2 transition_map(const Mls_chart<GeomTraits>& from, const Mls_chart<GeomTraits>& to,
                                            const typename GeomTraits::Point_2& uv)
{
  return to.coordinates(from.point(uv));
}

/// \ingroup PkgPointSetProcessingExtMls
/// The outcome of one MLS projection.
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
struct Mls_projection
{
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;

  Point_3 point;           ///< p' of (4.5), or the input point when `status == too_few_neighbors`
  Vector_3 normal;         ///< unit normal of the local polynomial at p' (zero if not projected)
  Mls_chart<GeomTraits> chart; ///< the local chart built on the way
  double functional = 0.;  ///< I_p(a, s) of (4.2) at the solution: μ^Func of (7.5)
  std::size_t iterations = 0; ///< iterations of step one
  std::size_t support = 0; ///< samples with θ > 0 around the foot point
  Mls_status status = Mls_status::too_few_neighbors;
  /// The distance from the projected point to the farthest sample the projection could depend
  /// on, given its radius: the largest radius tried, or the foot point's distance plus the
  /// radius where step one re-queried around it (0 where the radius is 0).
  double reach = 0.;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// mls_support_radii(); `reach`, when not null, receives each radius's reach: the distance to the
// `min_neighbors`-th nearest, infinite when the set holds fewer others.
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<double> mls_support_radii(const NeighborSearch& search, std::size_t min_neighbors, double min_weight,
                                      const std::function<bool(double)>& callback, std::vector<double>* reach)
{
  require(min_neighbors >= 1, "mls_min_neighbors", ">= 1", min_neighbors);
  require(min_weight > 0. && min_weight < 1., "min_weight", "in (0, 1)", min_weight);
  const double weight_reach = mls_weight_reach(min_weight);
  std::vector<double> radii(search.size(), 0.);
  if(reach)
    reach->assign(search.size(), 0.);
  for_each_neighborhood<ConcurrencyTag>(
    search, Neighborhood::k_nearest(min_neighbors),
    [&](std::size_t i, const std::vector<Neighbor>& neighbors) {
      if(!neighbors.empty())
        radii[i] = std::sqrt(neighbors.back().squared_distance) / weight_reach;
      if(reach)
        (*reach)[i] = k_nearest_reach(neighbors, min_neighbors);
    },
    callback);
  return radii;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtMls
/// The radius r of θ (4.3) that gives point i at least `min_neighbors` other samples with
/// θ(|p_i - p_j|) >= `min_weight` (§7.3): the distance to its `min_neighbors`-th nearest
/// neighbor divided by the reach c/(1+c), c = sqrt(-ln min_weight) (r = 1.659 d_M for 0.1).
/// Returned per point in index order; the global radius of §7.3 is their maximum.
///
/// A point with fewer than `min_neighbors` others in the set uses the farthest of them; a point
/// whose `min_neighbors` nearest all coincide with it gets 0 (it cannot be projected).
/// \throws std::invalid_argument if `min_neighbors == 0` or `min_weight` is not in (0, 1).
template <typename ConcurrencyTag, typename NeighborSearch>
std::vector<double> mls_support_radii(const NeighborSearch& search,
                                      std::size_t min_neighbors = defaults::mls_min_neighbors,
                                      double min_weight = defaults::mls_min_weight,
                                      const std::function<bool(double)>& callback = {})
{
  return internal::mls_support_radii<ConcurrencyTag>(search, min_neighbors, min_weight, callback, nullptr);
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// The named parameters of the MLS functions, parsed once.
struct Mls_options
{
  std::optional<double> radius; // absent: automatic (§7.3)
  std::optional<double> automatic_radius; // the automatic rule's global radius, given (a tiled run)
  std::optional<double> noise_level;      // σ of the adaptive radius, given (a tiled run)
  bool radius_reach = false;              // keep each sample's radius reach (neighborhood_reach_map)
  std::size_t min_neighbors = defaults::mls_min_neighbors;
  double radius_quantile = defaults::mls_radius_quantile;
  bool per_point_radius = false;
  bool adaptive = defaults::mls_adaptive_radius; // only with the quantile rule
  double confidence = defaults::mls_adaptive_confidence;
  bool shape_aware = false;
  double sigmoid_a = defaults::sigmoid_a;
  double sigmoid_b = defaults::sigmoid_b;
  Mls_settings settings;
};

template <typename NamedParameters>
Mls_options mls_options(const NamedParameters& np)
{
  Mls_options o;
  if(has_parameter(np, CGAL::internal_np::neighbor_radius)) {
    o.radius = double(parameter_or(np, CGAL::internal_np::neighbor_radius, 0.));
    require(*o.radius > 0. && std::isfinite(*o.radius), "neighbor_radius", "positive and finite", *o.radius);
  }
  o.min_neighbors = std::size_t(parameter_or(np, internal_np::mls_min_neighbors, defaults::mls_min_neighbors));
  require(o.min_neighbors >= 1, "mls_min_neighbors", ">= 1", o.min_neighbors);
  o.radius_quantile = double(parameter_or(np, internal_np::mls_radius_quantile, defaults::mls_radius_quantile));
  require(o.radius_quantile > 0. && o.radius_quantile <= 1., "mls_radius_quantile", "in (0, 1]", o.radius_quantile);
  o.per_point_radius = bool(parameter_or(np, internal_np::mls_per_point_radius, false));
  require(!(o.per_point_radius && o.radius), "mls_per_point_radius", "false when neighbor_radius is given", "true");
  // The adaptive radius chooses around the automatic one: a given or per-point radius is kept as
  // it is, and asking for both is an error rather than silently one of them.
  const bool fixed_radius = o.radius || o.per_point_radius;
  o.adaptive = bool(parameter_or(np, internal_np::mls_adaptive_radius, defaults::mls_adaptive_radius && !fixed_radius));
  require(!(o.adaptive && fixed_radius), "mls_adaptive_radius", "false with neighbor_radius or mls_per_point_radius", "true");
  if(has_parameter(np, internal_np::mls_automatic_radius)) {
    o.automatic_radius = double(parameter_or(np, internal_np::mls_automatic_radius, 0.));
    require(*o.automatic_radius > 0. && std::isfinite(*o.automatic_radius), "mls_automatic_radius",
            "positive and finite", *o.automatic_radius);
    require(!fixed_radius, "mls_automatic_radius", "absent with neighbor_radius or mls_per_point_radius", "given");
  }
  if(has_parameter(np, internal_np::mls_noise_level)) {
    o.noise_level = double(parameter_or(np, internal_np::mls_noise_level, 0.));
    require(*o.noise_level >= 0. && std::isfinite(*o.noise_level), "mls_noise_level", ">= 0 and finite",
            *o.noise_level);
    require(o.adaptive, "mls_noise_level", "given only with the adaptive radius", "given");
  }
  o.radius_reach = wants_reach<NamedParameters>();
  o.confidence = double(parameter_or(np, internal_np::mls_adaptive_confidence, defaults::mls_adaptive_confidence));
  require(o.confidence > 0. && std::isfinite(o.confidence), "mls_adaptive_confidence", "positive and finite", o.confidence);
  o.shape_aware = bool(parameter_or(np, internal_np::shape_aware, false));
  o.sigmoid_a = double(parameter_or(np, internal_np::sigmoid_a, defaults::sigmoid_a));
  o.sigmoid_b = double(parameter_or(np, internal_np::sigmoid_b, defaults::sigmoid_b));
  check_sigmoid_parameters(o.sigmoid_a, o.sigmoid_b);
  const int degree = int(parameter_or(np, CGAL::internal_np::degree_fitting, int(defaults::mls_degree)));
  require(degree >= 0 && degree <= int(defaults::mls_max_degree), "degree_fitting", "in [0, 4]", degree);
  o.settings.degree = unsigned(degree);
  o.settings.tolerance = double(parameter_or(np, internal_np::mls_tolerance, defaults::mls_tolerance));
  require(o.settings.tolerance > 0. && o.settings.tolerance < 1., "mls_tolerance", "in (0, 1)", o.settings.tolerance);
  const long iterations = long(parameter_or(np, CGAL::internal_np::number_of_iterations, long(defaults::mls_max_iterations)));
  require(iterations >= 1, "number_of_iterations", ">= 1", iterations);
  o.settings.max_iterations = std::size_t(iterations);
  return o;
}

// The q-quantile of `values`: the smallest value at least a fraction q of them do not exceed
// (q = 1: the maximum). `values` is not empty.
inline double quantile_of(std::vector<double> values, double q)
{
  const std::size_t rank = std::size_t(std::ceil(q * double(values.size())));
  const auto at = values.begin() + std::ptrdiff_t((std::max)(rank, std::size_t(1)) - 1);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtMls
/// The MLS surface of a point set (§4.4.1): projects arbitrary points onto it and builds local
/// charts (§4.4.2). Build once, query many times; queries are `const` and thread safe.
///
/// The samples are copied into a `Kd_tree_search` (the package's neighborhood layer). The radius
/// r of θ (4.3) is `neighbor_radius` when given. Else it is automatic, from each sample's radius
/// r_i of §7.3 (the smallest giving it `mls_min_neighbors` neighbors with θ >= 0.1,
/// `mls_support_radii()`):
/// - r is the q-quantile of the r_i (`mls_radius_quantile`, q = 0.9), and the samples whose r_i
///   exceeds it (the sparsest tenth: outliers, sparse scan borders) keep their own r_i, so every
///   sample still has M neighbors; `samples_beyond_radius()` lists them;
/// - with `mls_radius_quantile(1)`, r is the largest r_i: the thesis's rule, where the sparsest
///   sample or a single outlier sets the radius of all;
/// - with `mls_per_point_radius(true)`, every sample has its own r_i.
///
/// An arbitrary query point takes the radius of its nearest sample where the radii differ.
///
/// With the automatic radius, the projection adapts it by default (`mls_adaptive_radius`, the
/// intersection of confidence intervals of Katkovnik's adaptive smoothing): each point is
/// projected with the radii f r, f in `defaults::mls_adaptive_radius_factors` (1/sqrt(2) to 2),
/// smallest first. The projected height h_f along the first fit's normal is linear in the
/// samples' heights, h_f = Σ l_j f_j, so its standard deviation is σ_f = σ sqrt(Σ l_j^2), with
/// the noise level σ (`noise_level()`) the median residual of the fits at the smallest radius
/// over a sample of the points. The largest radius whose interval h_f ± Γ σ_f
/// (`mls_adaptive_confidence`, Γ = 1) still shares a point with all the smaller radii' is
/// chosen: on a smooth noisy part the heights agree and the radius grows (less noise), at an
/// edge the wider fit's height runs away (its bias) and the radius stays small. The chart of a
/// projection carries the radius chosen. With `mls_adaptive_radius(false)` every point uses r
/// itself, as in the thesis; a given `neighbor_radius` or `mls_per_point_radius` is never adapted.
///
/// With `shape_aware(true)` (§1.5.2) θ is multiplied by the sigmoid weight w^sig(a, b) (1.13)
/// between the normal of the projected point and each sample's normal, in both steps; the
/// samples' normals come from `normal_map` (oriented, non-zero), and an arbitrary query point
/// needs a normal of its own (`project(x, n)`).
///
/// The projection (4.5) as printed divides by |p - q|, which vanishes when p lies on H_p, and
/// its direction (p - q)/|p - q| = -sign(s) a points away from the heights f_i = <p_i - q, a>
/// when s > 0. The heights and the polynomial are measured along a, so p' = q + P_p(0) a: the
/// printed formula wherever it is defined and points the right way, and defined everywhere.
template <typename GeomTraits = CGAL::Exact_predicates_inexact_constructions_kernel>
class Mls_surface
{
public:
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  using Search = Kd_tree_search<GeomTraits>;

  /// Builds the surface of the points of `points` (e.g. a `CGAL::Point_set_3`).
  /// \param points the samples (copied; the range is not kept)
  /// \param np `point_map`, `normal_map` (needed with `shape_aware`), `neighbor_radius` (r; default
  ///        automatic), `mls_min_neighbors` (M = 30), `mls_radius_quantile` (0.9, in (0, 1]),
  ///        `mls_per_point_radius` (false), `mls_adaptive_radius` (true with the automatic radius),
  ///        `mls_adaptive_confidence` (Γ = 1, positive), `mls_automatic_radius` (the global
  ///        radius of the automatic rule given instead of computed, positive: a tiled run gives
  ///        every tile the whole set's; the samples whose own radius exceeds it keep theirs),
  ///        `mls_noise_level` (σ of the adaptive radius given instead of estimated, >= 0; only
  ///        with the adaptive radius),
  ///        `degree_fitting` (m = 2, 0..4), `shape_aware` (false), `sigmoid_a` (0.75),
  ///        `sigmoid_b` (1), `mls_tolerance` (1e-10: step one stops when q moves less than this
  ///        times r), `number_of_iterations` (100, the limit of step one).
  /// \param tag `CGAL::Sequential_tag` (default) or `CGAL::Parallel_tag`: with the latter the
  ///        search and the automatic radii are built on TBB threads.
  /// \throws std::invalid_argument for a parameter out of range; `Invalid_input_data` (a
  ///         `std::invalid_argument`) for an empty range, a non-finite coordinate, or a missing or
  ///         zero normal with `shape_aware`.
  template <typename PointRange, typename NamedParameters = parameters::Default_named_parameters,
            typename ConcurrencyTag = CGAL::Sequential_tag>
  explicit Mls_surface(const PointRange& points, const NamedParameters& np = parameters::default_values(),
                       ConcurrencyTag tag = ConcurrencyTag())
    : Mls_surface(points, np, tag, internal::mls_options(np))
  {
  }

  /// \cond SKIP_IN_MANUAL
  // With the options parsed by the caller (the feature measures' own default quantile).
  template <typename PointRange, typename NamedParameters, typename ConcurrencyTag>
  Mls_surface(const PointRange& points, const NamedParameters& np, ConcurrencyTag, const internal::Mls_options& options)
    : m_options(options), m_search(make_kd_tree_search<ConcurrencyTag>(points, np))
  {
    m_options.settings.error_estimate = m_options.adaptive; // the intervals need step two's error terms
    using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
    if(m_options.shape_aware) {
      internal::require_data(internal::has_normals(points, np), "normal_map", "given with shape_aware(true)", "none");
      if constexpr(NP_helper::has_normal_map()) {
        const auto normal_map = NP_helper::get_normal_map(points, np);
        std::size_t i = 0;
        for(const auto& item : points) {
          m_normals.push_back(internal::unit_normal(get(normal_map, item), i));
          ++i;
        }
      }
    }
    if(m_options.radius) {
      m_radii.assign(1, *m_options.radius);
      m_global_radius = *m_options.radius;
      return;
    }
    m_radii = internal::mls_support_radii<ConcurrencyTag>(m_search, m_options.min_neighbors, defaults::mls_min_weight, {},
                                                           m_options.radius_reach ? &m_radius_reach : nullptr);
    if(m_options.per_point_radius) {
      m_global_radius = *std::max_element(m_radii.begin(), m_radii.end());
      return;
    }
    m_global_radius = m_options.automatic_radius ? *m_options.automatic_radius
                                                 : internal::quantile_of(m_radii, m_options.radius_quantile);
    for(std::size_t i = 0; i < m_radii.size(); ++i)
      if(m_radii[i] > m_global_radius)
        m_beyond.push_back(i);
      else
        m_radii[i] = m_global_radius;
    if(m_beyond.empty())
      m_radii.assign(1, m_global_radius);
    if(m_options.adaptive)
      m_noise = m_options.noise_level ? *m_options.noise_level : estimate_noise_level();
  }

  /// \endcond

  const Search& search() const { return m_search; } ///< the samples' neighbor search
  std::size_t size() const { return m_search.size(); } ///< number of samples

  /// The global radius: `neighbor_radius`, the quantile or maximum of the automatic rule, or the
  /// largest radius with `mls_per_point_radius`.
  double radius() const { return m_global_radius; }
  /// r of sample i: the global radius, or the sample's own (`mls_per_point_radius`, or a sample
  /// of `samples_beyond_radius()`).
  double radius(std::size_t i) const { return m_radii.size() == 1 ? m_radii[0] : m_radii[i]; }
  /// The samples (by index, increasing) whose radius of §7.3 exceeds the global radius of the
  /// quantile rule: they have fewer than `mls_min_neighbors` neighbors with θ >= 0.1 within it,
  /// and keep their own radius. Empty with `neighbor_radius`, `mls_radius_quantile(1)` or
  /// `mls_per_point_radius`.
  const std::vector<std::size_t>& samples_beyond_radius() const { return m_beyond; }
  /// Whether projections adapt the radius (`mls_adaptive_radius`).
  bool adaptive_radius() const { return m_options.adaptive; }
  /// σ of the adaptive radius: the median of the fits' residual standard deviations at the
  /// smallest radius, over up to `defaults::mls_noise_samples` samples; 0 without adaptation.
  double noise_level() const { return m_noise; }
  /// The radius within which sample i's neighbors are needed: `radius(i)`, times the largest
  /// factor of `defaults::mls_adaptive_radius_factors` when the radius adapts.
  double query_radius(std::size_t i) const { return reach_of(radius(i)); }

  /// Projects an arbitrary point onto the surface (plain MLS; with `shape_aware` use the overload
  /// with a normal).
  Mls_projection<GeomTraits> project(const Point_3& x) const { return project_point(x, nullptr); }

  /// Projects an arbitrary point with its own unit normal `n` for the shape-aware weights.
  Mls_projection<GeomTraits> project(const Point_3& x, const Vector_3& n) const
  {
    const internal::Vec3 normal = internal::unit_normal(n, 0);
    return project_point(x, &normal);
  }

  /// Projects sample i (its neighbors come from the layer, its radius is `radius(i)`, adapted).
  Mls_projection<GeomTraits> project_sample(std::size_t i) const
  {
    thread_local std::vector<Neighbor> neighbors;
    const double r = query_radius(i);
    if(r > 0.)
      m_search.within_radius(i, r, neighbors);
    else
      neighbors.clear();
    return project_sample_with(i, neighbors);
  }

  /// The chart of sample i (§4.4.2).
  Mls_chart<GeomTraits> chart(std::size_t i) const { return project_sample(i).chart; }

  /// \cond SKIP_IN_MANUAL
  // Projects sample i from its neighbors within query_radius(i) (the batch loops of the package).
  Mls_projection<GeomTraits> project_sample_with(std::size_t i, const std::vector<Neighbor>& neighbors) const
  {
    thread_local std::vector<internal::Mls_candidate> candidates;
    sample_candidates(i, neighbors, candidates);
    return finish(internal::to_vec3(m_search.point(i)), sample_normal(i), radius(i), candidates, adaptive_radius());
  }
  // The same with one fixed radius r <= query_radius(i) (the two radii of (7.1) share one query).
  Mls_projection<GeomTraits> project_sample_with(std::size_t i, const std::vector<Neighbor>& neighbors, double r) const
  {
    thread_local std::vector<internal::Mls_candidate> candidates;
    sample_candidates(i, neighbors, candidates);
    return finish(internal::to_vec3(m_search.point(i)), sample_normal(i), r, candidates, false);
  }
  const internal::Mls_options& options() const { return m_options; }
  // The reach of sample i's radius: its mls_min_neighbors-th neighbor's distance (infinite when
  // the set holds fewer), 0 for a given radius; kept only with `neighborhood_reach_map`.
  double radius_reach(std::size_t i) const { return m_radius_reach.empty() ? 0. : m_radius_reach[i]; }
  /// \endcond

private:
  // The ball a projection with radius r needs its samples from: r, or the largest radius tried.
  double reach_of(double r) const { return adaptive_radius() ? r * defaults::mls_adaptive_radius_factors.back() : r; }

  const internal::Vec3* sample_normal(std::size_t i) const { return m_normals.empty() ? nullptr : &m_normals[i]; }

  // Sample i and its neighbors as offsets from it, with their shape-aware factors.
  void sample_candidates(std::size_t i, const std::vector<Neighbor>& neighbors,
                         std::vector<internal::Mls_candidate>& candidates) const
  {
    const Point_3& sample = m_search.point(i);
    const internal::Vec3* normal = sample_normal(i);
    candidates.clear();
    candidates.push_back({{0., 0., 0.}, normal ? extra_weight(*normal, i) : 1.}); // p_i is a sample too
    for(const Neighbor& n : neighbors)
      candidates.push_back({internal::offset_of(sample, m_search.point_in_spatial_order(n.position)),
                            normal ? extra_weight(*normal, n.index) : 1.});
  }

  // σ of the adaptive radius: the median residual standard deviation of the fits at the smallest
  // radius, over samples spread evenly in index order. The median ignores the fits across edges,
  // whose residuals hold the surface's bend as well as the noise.
  double estimate_noise_level() const
  {
    const std::size_t n = size(), count = (std::min)(n, defaults::mls_noise_samples);
    std::vector<Neighbor> neighbors;
    std::vector<internal::Mls_candidate> candidates;
    std::vector<double> deviations;
    for(std::size_t s = 0; s < count; ++s) {
      const std::size_t i = std::size_t((unsigned long long)(s) * n / count);
      const double r = radius(i) * defaults::mls_adaptive_radius_factors.front();
      if(!(r > 0.))
        continue;
      m_search.within_radius(i, r, neighbors);
      sample_candidates(i, neighbors, candidates);
      const internal::Mls_fit fit = fit_at(internal::to_vec3(m_search.point(i)), sample_normal(i), r, candidates);
      if(fit.valid && std::isfinite(fit.residual_variance))
        deviations.push_back(std::sqrt(fit.residual_variance));
    }
    return deviations.empty() ? 0. : internal::quantile_of(deviations, 0.5);
  }

  double extra_weight(const internal::Vec3& normal, std::size_t j) const
  {
    return internal::shape_aware_weight_of_dot(internal::dot3(normal, m_normals[j]), m_options.sigmoid_a,
                                               m_options.sigmoid_b);
  }

  double radius_at(const Point_3& x) const
  {
    if(m_radii.size() == 1)
      return m_radii[0];
    thread_local std::vector<Neighbor> nearest;
    m_search.k_nearest(x, 1, nearest);
    return m_radii[nearest.front().index];
  }

  Mls_projection<GeomTraits> project_point(const Point_3& x, const internal::Vec3* normal) const
  {
    internal::require_finite_point(x, 0);
    thread_local std::vector<internal::Mls_candidate> candidates;
    const double r = radius_at(x);
    const internal::Vec3 p = internal::to_vec3(x);
    candidates.clear();
    if(r > 0.)
      internal::candidates_around(m_search, p, {0., 0., 0.}, reach_of(r), extra_weight_of(normal), candidates);
    return finish(p, normal, r, candidates, adaptive_radius());
  }

  std::function<double(std::size_t)> extra_weight_of(const internal::Vec3* normal) const
  {
    if(!normal || m_normals.empty())
      return {};
    return [this, n = *normal](std::size_t j) { return extra_weight(n, j); };
  }

  // Steps one and two at p with radius r, from candidates covering the ball of radius r.
  internal::Mls_fit fit_at(const internal::Vec3& p, const internal::Vec3* normal, double r,
                           std::vector<internal::Mls_candidate>& candidates) const
  {
    const internal::Vec3 orientation = normal ? *normal : internal::Vec3{0., 0., 0.};
    return internal::fit_mls(candidates, r, orientation, m_options.settings,
                             [&](const internal::Vec3& center, std::vector<internal::Mls_candidate>& out) {
                               internal::candidates_around(m_search, p, center, r, extra_weight_of(normal), out);
                             });
  }

  Mls_projection<GeomTraits> projection_of(const internal::Vec3& p, const internal::Mls_fit& fit) const
  {
    Mls_projection<GeomTraits> result;
    result.point = Point_3(p[0], p[1], p[2]);
    result.normal = Vector_3(0., 0., 0.);
    result.iterations = fit.iterations;
    result.support = fit.support;
    result.reach = fit.reach;
    if(!fit.valid)
      return result;
    result.chart = Mls_chart<GeomTraits>(p, fit);
    result.point = result.chart.projection();
    result.normal = result.chart.normal(typename GeomTraits::Point_2(0., 0.));
    result.functional = fit.functional;
    result.status = fit.converged ? Mls_status::converged : Mls_status::not_converged;
    return result;
  }

  // The projection of p with radius r, or, adaptive, with the radius chosen among f r by the
  // intersection of confidence intervals (see the class). `candidates` cover the ball of the
  // largest radius tried around p.
  Mls_projection<GeomTraits> finish(const internal::Vec3& p, const internal::Vec3* normal, double r,
                                    std::vector<internal::Mls_candidate>& candidates, bool adaptive) const
  {
    if(!(r > 0.))
      return projection_of(p, internal::Mls_fit{});
    if(!adaptive)
      return projection_of(p, fit_at(p, normal, r, candidates));
    thread_local std::vector<internal::Mls_candidate> within;
    internal::Mls_fit chosen;
    double reach = 0.; // of every fit the choice looked at
    internal::Vec3 axis{};
    double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
    for(const double factor : defaults::mls_adaptive_radius_factors) {
      const double radius = factor * r;
      // The samples within this radius of p, as the fixed-radius projection would query them.
      within.clear();
      for(const internal::Mls_candidate& c : candidates)
        if(internal::dot3(c.offset, c.offset) <= radius * radius)
          within.push_back(c);
      const internal::Mls_fit fit = fit_at(p, normal, radius, within);
      reach = (std::max)(reach, fit.reach);
      if(!fit.valid)
        continue; // too little support at this radius: a larger one may have enough
      if(!chosen.valid)
        axis = fit.normal;
      // p' - p = q + P(0) a (4.5), measured along the first valid fit's normal.
      const double lift = internal::polynomial_with_gradient(fit, 0., 0.)[0];
      const double height = internal::dot3(fit.origin, axis) + lift * internal::dot3(fit.normal, axis);
      const double half_width = m_options.confidence * m_noise * std::sqrt(fit.kernel_norm);
      low = (std::max)(low, height - half_width);
      high = (std::min)(high, height + half_width);
      if(chosen.valid && low > high)
        break; // this radius's height disagrees with a smaller one's beyond the noise: bias
      chosen = fit;
    }
    Mls_projection<GeomTraits> result = projection_of(p, chosen);
    result.reach = reach;
    return result;
  }

  internal::Mls_options m_options;
  Search m_search;
  std::vector<internal::Vec3> m_normals; // unit, by index; only with shape_aware
  std::vector<double> m_radii;           // one (global) or one per sample
  std::vector<double> m_radius_reach;    // of each sample's radius; only with neighborhood_reach_map
  double m_global_radius = 0.;
  std::vector<std::size_t> m_beyond;     // samples with their own radius above the global one
  double m_noise = 0.;                   // σ of the adaptive radius
};

/// \ingroup PkgPointSetProcessingExtMls
/// What `mls_project_point_set()` did.
struct Mls_summary
{
  double radius = 0.;                 ///< the global r (`Mls_surface::radius()`)
  std::size_t own_radius = 0;         ///< samples projected with their own, larger radius
                                      ///< (`Mls_surface::samples_beyond_radius()`)
  std::size_t not_converged = 0;      ///< points whose step one hit the iteration limit
  std::size_t too_few_neighbors = 0;  ///< points left in place (see `Mls_status`)
  std::size_t degree_lowered = 0;     ///< points whose polynomial has a lower degree than asked
  double noise_level = 0.;            ///< σ of the adaptive radius (`Mls_surface::noise_level()`)
  /// With the adaptive radius: how many points were projected with each factor of
  /// `defaults::mls_adaptive_radius_factors` (smallest first); all zero without adaptation.
  std::array<std::size_t, defaults::mls_adaptive_radius_factors.size()> radius_factor_counts{};
  double mean_displacement = 0.;      ///< mean |p' - p| over all points
  bool completed = true;              ///< false if the callback cancelled (nothing was written)
};

/// \ingroup PkgPointSetProcessingExtMls
/// Moves every point of `points` onto the MLS surface of the set (4.5): all points are projected
/// with respect to the original set (Jacobi style), then written.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \param points the input; its points are replaced by their projections
/// \param np the parameters of `Mls_surface` plus `callback` (progress in [0, 1]; returning false
///        cancels and leaves the points untouched) and `mls_projected_normal_map` (optional output:
///        the unit normal of each local polynomial at the projected point, oriented like the
///        input normal when `normal_map` is given, else of arbitrary sign), and
///        `neighborhood_reach_map` (optional output, a writable property map from the point to
///        `double`: the distance to the farthest sample its projection depends on, for the
///        given global radius and noise level: the radii tried, the foot points step one
///        re-queried around, and the `mls_min_neighbors`-th neighbor its radius comes from,
///        infinite when the set holds fewer; a tiled run checks its halo with it).
/// \returns the radius used and the counts of `Mls_summary`.
/// \throws std::invalid_argument as `Mls_surface`; the points are then untouched.
///
/// Complexity: one radius query and a few weighted 3x3 eigenproblems per point (step one, with
/// re-queries only where the foot point drifts more than r/8), one small linear system (step two);
/// with the adaptive radius (the default), the query reaches 2r and the two steps run for up to
/// four radii (4.6x the time of one radius on CGAL's scanned building).
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Mls_summary mls_project_point_set(PointRange& points, const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Vector_3 = typename Kernel::Vector_3;
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());

  const Mls_surface<Kernel> surface(points, np, ConcurrencyTag());
  const auto& search = surface.search();
  // Only what is written back is kept per point (a whole Mls_projection holds its chart).
  struct Outcome
  {
    typename Kernel::Point_3 point;
    Vector_3 normal;
    Mls_status status;
    unsigned int degree;
    double radius;
    double reach; // the farthest sample it depends on: its projection's, or its radius's
  };
  std::vector<Outcome> projections(search.size());
  // The orientation hint for the output normals: the input normals when there are any.
  std::vector<internal::Vec3> hints;
  if constexpr(NP_helper::has_normal_map()) {
    if(internal::has_normals(points, np)) {
      const auto normal_map = NP_helper::get_normal_map(points, np);
      for(const auto& item : points)
        hints.push_back(internal::to_vec3(get(normal_map, item)));
    }
  }
  // A zero radius (a sample whose M nearest coincide with it) is queried as the tiniest one: the
  // projection then reports too_few_neighbors and leaves the point in place.
  const auto radius_definition = [&](std::size_t i) { return Neighborhood::radius(std::max(surface.query_radius(i), 1e-300)); };
  const bool complete = internal::for_each_neighborhood_in_spatial_order<ConcurrencyTag>(
    search, radius_definition,
    [&](std::size_t, std::size_t i, const std::vector<Neighbor>& neighbors) {
      const Mls_projection<Kernel> projection = surface.project_sample_with(i, neighbors);
      projections[i] = {projection.point, projection.normal, projection.status, projection.chart.degree(),
                        projection.chart.radius(), (std::max)(projection.reach, surface.radius_reach(i))};
    },
    callback);
  Mls_summary summary;
  summary.completed = complete;
  if(!complete)
    return summary;
  summary.radius = surface.radius();
  summary.own_radius = surface.samples_beyond_radius().size();
  summary.noise_level = surface.noise_level();

  auto point_map = NP_helper::get_point_map(points, np);
  std::size_t i = 0;
  double total = 0.;
  for(auto& item : points) {
    const Outcome& pr = projections[i];
    summary.not_converged += pr.status == Mls_status::not_converged;
    summary.too_few_neighbors += pr.status == Mls_status::too_few_neighbors;
    summary.degree_lowered += pr.status != Mls_status::too_few_neighbors && pr.degree < surface.options().settings.degree;
    if(surface.adaptive_radius() && pr.status != Mls_status::too_few_neighbors) {
      // The factor the chart's radius was made with: the nearest of the ladder (the ratio is exact
      // up to rounding).
      const auto& factors = defaults::mls_adaptive_radius_factors;
      const double ratio = pr.radius / surface.radius(i);
      std::size_t nearest = 0;
      for(std::size_t f = 1; f < factors.size(); ++f)
        if(std::abs(factors[f] - ratio) < std::abs(factors[nearest] - ratio))
          nearest = f;
      ++summary.radius_factor_counts[nearest];
    }
    total += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(point_map, item), pr.point)));
    put(point_map, item, pr.point);
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::mls_projected_normal_map_t>::value) {
      Vector_3 n = pr.normal;
      if(!hints.empty() && internal::dot3(internal::to_vec3(n), hints[i]) < 0.)
        n = -n;
      put(CGAL::parameters::get_parameter(np, internal_np::mls_projected_normal_map), item, n);
    }
    ++i;
  }
  summary.mean_displacement = points.size() ? total / double(points.size()) : 0.;
  if constexpr(internal::wants_reach<NamedParameters>()) {
    std::vector<double> reach(projections.size());
    for(std::size_t j = 0; j < projections.size(); ++j)
      reach[j] = projections[j].reach;
    internal::put_reach(points, np, reach);
  }
  return summary;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_MLS_PROJECTION_H
