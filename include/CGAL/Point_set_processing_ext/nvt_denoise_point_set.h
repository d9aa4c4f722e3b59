// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_NVT_DENOISE_POINT_SET_H
#define CGAL_POINT_SET_PROCESSING_EXT_NVT_DENOISE_POINT_SET_H

/// \file nvt_denoise_point_set.h
/// Feature-preserving denoising with the normal voting tensor and restricted quadric error
/// metrics (thesis ch. 8, Algorithm 5).

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/normal_voting_tensor.h>
#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/restricted_quadric_updates.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtDenoising
/// The normals `nvt_denoise_point_set()` starts from when the input has none
/// (`nvt_initial_normals`). Both use k = `defaults::pca_k`, oriented by `orient_normals()`.
enum class Nvt_initial_normals
{
  robust, ///< `estimate_robust_normals()`: each point's normal stays on its face at sharp edges
  pca     ///< `estimate_pca_normals()`: blended across edges (the package's start until 0.1)
};

/// \ingroup PkgPointSetProcessingExtDenoising
/// How `nvt_denoise_point_set()` finds corners and edges and which planes move them
/// (`nvt_features`).
enum class Nvt_features
{
  /// The neighbors whose filtered tangent planes pass within `nvt_plane_band` σ̂ of the point
  /// vote; the BEO of their normals' tensor with τ classifies, and the corner (8.11) and edge
  /// (8.13) quadrics use the voters' planes only (see `internal::classify_by_tangent_planes()`).
  tangent_planes,
  /// The thesis's §8.2.2: the covariance (8.8)-(8.10) of the neighbors with similar normals,
  /// the quadrics over all neighbors.
  covariance
};

namespace defaults {
/// `nvt_initial_normals`: on raw scans PCA's blended normals round the edges (see the manual).
constexpr Nvt_initial_normals nvt_initial_normals = Nvt_initial_normals::robust;
/// `nvt_features`: with normals that stay on their faces, (8.8)-(8.10) finds no feature.
constexpr Nvt_features nvt_features = Nvt_features::tangent_planes;
} // namespace defaults

/// \cond SKIP_IN_MANUAL
namespace internal {

// The named parameters of nvt_denoise_point_set() that do not depend on the data, parsed once.
struct Nvt_options
{
  double tau, rho, feature_threshold, alpha, damping;
  long iterations;
  bool automatic_tau;         // τ from the tensors' eigenvalues at the input normals (§8.3.1)
  bool automatic_rho;         // ρ from the spread of the input normals
  Flat_update_bandwidths bandwidths; // the factors of (8.17)
  bool shape_aware;           // §1.5.1: sigmoid votes in stage 1
  double sigmoid_a, sigmoid_b; // (1.13); a defaults to ρ, as the thesis set it (a = 0.95 with ρ = 0.95)
  Nvt_initial_normals initial_normals; // without input normals
  Nvt_features features;      // stages 2 and 3
  double plane_band;          // of Nvt_features::tangent_planes, in σ̂
};

template <typename NamedParameters>
Nvt_options nvt_options(const NamedParameters& np)
{
  Nvt_options o;
  o.tau = double(parameter_or(np, internal_np::nvt_tau, defaults::nvt_tau));
  o.rho = double(parameter_or(np, internal_np::nvt_rho, defaults::nvt_rho));
  o.feature_threshold = double(parameter_or(np, internal_np::nvt_feature_threshold, defaults::nvt_feature_threshold));
  o.alpha = double(parameter_or(np, internal_np::nvt_alpha, defaults::nvt_alpha));
  o.damping = double(parameter_or(np, internal_np::nvt_damping, defaults::nvt_damping));
  o.iterations = long(parameter_or(np, CGAL::internal_np::number_of_iterations, long(defaults::nvt_iterations)));
  o.automatic_tau = bool(parameter_or(np, internal_np::nvt_automatic_tau, false));
  if(o.automatic_tau)
    require(!has_parameter(np, internal_np::nvt_tau), "nvt_tau", "left out with nvt_automatic_tau(true)", o.tau);
  o.automatic_rho = bool(parameter_or(np, internal_np::nvt_automatic_rho, false));
  if(o.automatic_rho)
    require(!has_parameter(np, internal_np::nvt_rho), "nvt_rho", "left out with nvt_automatic_rho(true)", o.rho);
  o.bandwidths.normal =
    double(parameter_or(np, internal_np::nvt_normal_bandwidth, defaults::nvt_normal_bandwidth));
  o.bandwidths.distance =
    double(parameter_or(np, internal_np::nvt_distance_bandwidth, defaults::nvt_distance_bandwidth));
  require(o.bandwidths.normal >= 0. && std::isfinite(o.bandwidths.normal), "nvt_normal_bandwidth",
          "non-negative and finite", o.bandwidths.normal);
  require(o.bandwidths.distance >= 0. && std::isfinite(o.bandwidths.distance), "nvt_distance_bandwidth",
          "non-negative and finite", o.bandwidths.distance);
  o.initial_normals = parameter_or(np, internal_np::nvt_initial_normals, defaults::nvt_initial_normals);
  o.features = parameter_or(np, internal_np::nvt_features, defaults::nvt_features);
  o.plane_band = double(parameter_or(np, internal_np::nvt_plane_band, defaults::nvt_plane_band));
  require(o.plane_band > 0. && std::isfinite(o.plane_band), "nvt_plane_band", "positive and finite", o.plane_band);
  o.shape_aware = bool(parameter_or(np, internal_np::shape_aware, false));
  o.sigmoid_a = double(parameter_or(np, internal_np::sigmoid_a, o.rho));
  o.sigmoid_b = double(parameter_or(np, internal_np::sigmoid_b, defaults::sigmoid_b));
  if(o.shape_aware)
    check_sigmoid_parameters(o.sigmoid_a, o.sigmoid_b);
  require(o.tau > 0. && o.tau < 1., "nvt_tau", "in (0, 1)", o.tau);
  require(o.rho >= -1. && o.rho <= 1., "nvt_rho", "in [-1, 1]", o.rho);
  require(o.feature_threshold > 0. && o.feature_threshold < 1., "nvt_feature_threshold", "in (0, 1)", o.feature_threshold);
  require(o.alpha > 0. && o.alpha <= 1., "nvt_alpha", "in (0, 1]", o.alpha);
  require(o.damping > 0. && std::isfinite(o.damping), "nvt_damping", "positive and finite", o.damping);
  require(o.iterations >= 1, "number_of_iterations", ">= 1", o.iterations);
  return o;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtDenoising
/// Checks the named parameters of `nvt_denoise_point_set()` as that function does before it
/// touches anything, without running it: a front end can so refuse bad options before it reads
/// any data.
/// \throws std::invalid_argument naming the first parameter out of its range (see
/// `nvt_denoise_point_set()` for the ranges).
template <typename NamedParameters = parameters::Default_named_parameters>
void check_nvt_parameters(const NamedParameters& np = parameters::default_values())
{
  internal::nvt_options(np);
}

/// \ingroup PkgPointSetProcessingExtDenoising
/// What `nvt_denoise_point_set()` did, with the parameters it resolved.
struct Nvt_denoising_summary
{
  std::size_t iterations = 0; ///< iterations completed
  double epsilon = 0.;        ///< ε, the neighborhood radius
  double nu = 0.;             ///< ν, the bound on the distance to the input position
  double tau = 0.;            ///< τ of the BEO (the automatic choice, if asked)
  double rho = 0.;            ///< ρ, the cosine threshold of (8.3)/(8.9) (the automatic choice, if asked)
  bool shape_aware = false;   ///< stage 1 voted with the sigmoid weights of §1.5.1
  double sigmoid_a = 0., sigmoid_b = 0.; ///< their (a, b) (1.13), when `shape_aware`
  std::size_t corners = 0, edges = 0, flats = 0; ///< classes of the last iteration
  double moved_mean = 0.;     ///< mean distance of the output to the input positions
  bool estimated_normals = false; ///< the input had none: `nvt_initial_normals` were estimated
  Nvt_features features = defaults::nvt_features; ///< how corners and edges were found
  double noise = 0.;          ///< σ̂ of the input (`Nvt_features::tangent_planes` only, else 0)
  bool completed = true;      ///< false if the callback cancelled (nothing was written)
};

/// \ingroup PkgPointSetProcessingExtDenoising
/// Denoises a point set while keeping its sharp features: Algorithm 5 of thesis ch. 8.
///
/// Each iteration runs three stages on all points, each from the previous stage's results
/// (Jacobi style):
/// 1. normal filtering: the vertex-based normal voting tensor (8.1) of the neighbors within ε
///    whose normals pass the cut-off <n_i, n_j> >= ρ (8.2)/(8.3) (or, with `shape_aware(true)`,
///    of all of them weighted by the sigmoid w^sig(a, b) of (1.13), §1.5.1), binary eigenvalue
///    optimization with τ, the update ñ = D n + T~ n (8.6)/(8.7), normalized;
/// 2. classification into corners, edges and flat points. By default
///    (`Nvt_features::tangent_planes`, beyond the thesis) from the neighbors whose filtered
///    tangent planes pass within `nvt_plane_band` σ̂ of the point: the BEO with τ of their
///    normals' tensor (8.1), so that a point on an edge or a corner, which lies on the planes of
///    two or three faces, is found even when every normal stays on its face. With
///    `Nvt_features::covariance` the thesis's: the covariance (8.8) of the neighbors with similar
///    filtered normals (one ρ for (8.3) and (8.9); eigenvalues divided by ε² against
///    `nvt_feature_threshold`, see the manual);
/// 3. position updates by restricted quadrics: corners (8.11), edges (8.13) (from the voters'
///    planes with `tangent_planes`, from all neighbors' with `covariance`), flat points along
///    their normal (8.16) with α and the weights (8.17); a move is taken only if the point stays
///    within ν of its input position (8.12)/(8.14)/(8.16).
///
/// τ and ρ in stage 1: every voter of (8.3) is within arccos ρ of n_i, and the normals are unit,
/// so λ1 >= n_i^T T_i n_i >= ρ² and λ2 + λ3 <= 1 - ρ². The BEO's edge branch needs
/// τ <= 1 - ρ², its corner branch τ <= (1 - ρ²)/2: at the defaults (ρ = 0.95, 1 - ρ² = 0.0975,
/// τ = 0.3) neither can fire, and stage 1 is a windowed mode seeker that keeps each normal on its
/// face; the features are then stage 2's. With a lower ρ (e.g. ρ = 0, all neighbors within 90°)
/// the branches fire at edges and corners (the tests build a case for each).
/// The neighborhoods are queried again at the start of every iteration (the points move).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \param points the input; positions (and normals, when a normal map is there) are replaced
/// \param np `point_map`; `normal_map` (input normals, replaced by the filtered ones; without
///        one, normals with k = 16 oriented by `orient_normals()` are estimated and nothing is
///        written back; `nvt_initial_normals`, `Nvt_initial_normals::robust` by default, says which);
///        `nvt_features` (`Nvt_features::tangent_planes`; `covariance` for the thesis's stage 2);
///        `nvt_plane_band` (2, in σ̂: the root of the median mean squared residual of the input's
///        16-neighbor planes, as in `estimate_robust_normals()`, over at most
///        `defaults::nvt_noise_sample` points); `number_of_iterations` (I, 20);
///        `nvt_tau` (τ, 0.3); `nvt_automatic_tau` (false;
///        true chooses τ from the tensors' eigenvalues at the input normals, see
///        `internal::automatic_tau()`, and excludes `nvt_tau`); `nvt_automatic_rho` (false; true
///        sets ρ to the cosine of 1.6 median angles between neighbors' input normals, see
///        `internal::automatic_rho()`, and excludes `nvt_rho`); `nvt_rho` (ρ, 0.95, a cosine
///        in [-1, 1]); `nvt_feature_threshold` (0.05); `neighbor_radius` (ε, default 2 ℓ_a with ℓ_a
///        the mean distance to the 6 nearest neighbors); `nvt_nu` (ν, default 2ε); `nvt_alpha`
///        (α, 0.1); `nvt_damping` (D, 3); `nvt_normal_bandwidth` and `nvt_distance_bandwidth`
///        (the factors 16 and 4 of (8.17), W_ij = exp(-16 |ñ_i - ñ_j|²/δ²) exp(-4 |p_j - p_i|²/δ²);
///        the first divides a dimensionless difference by a squared length, as printed, so it
///        is not scale invariant: scaling the input by s acts as dividing it by s²);
///        `shape_aware` (false: the sigmoid votes of §1.5.1
///        in stage 1), `sigmoid_a` (a, default ρ as in §1.5.1; (1.13) starts at the cosine
///        2a - 1) and `sigmoid_b` (b, 1); `nvt_feature_map` (optional output, `int`:
///        `Feature_label`); `callback` (called after each iteration with the fraction done;
///        returning false cancels and leaves the points untouched).
/// \returns the resolved parameters and counts.
/// \throws Invalid_input_data (a `std::invalid_argument`; input untouched) for fewer than 4
///         points, all at one place, non-finite coordinates or zero input normals;
///         `std::invalid_argument` for a parameter out of range: τ not in (0, 1),
///         ρ not in [-1, 1], ε, ν or D not positive and finite, α not in (0, 1], I = 0, a
///         bandwidth negative or not finite, `nvt_plane_band` not positive and finite,
///         `nvt_feature_threshold` not in (0, 1), and with `shape_aware` a not in [0, 1) or b < 1.
///
/// The point count never changes.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Nvt_denoising_summary nvt_denoise_point_set(PointRange& points, const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;
  using internal::Vec3;

  const internal::Nvt_options o = internal::nvt_options(np); // checked before anything is touched
  internal::require_data(points.size() >= 4, "points", "at least 4 points", points.size());
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());

  const auto point_map = NP_helper::get_point_map(points, np);
  std::vector<Point_3> input;
  input.reserve(points.size());
  for(const auto& item : points)
    input.push_back(get(point_map, item));
  for(std::size_t i = 0; i < input.size(); ++i)
    internal::require_finite_point(input[i], i);
  const std::size_t n = input.size();

  Nvt_denoising_summary summary;
  summary.tau = o.tau;
  summary.rho = o.rho;
  summary.shape_aware = o.shape_aware;
  summary.sigmoid_a = o.sigmoid_a;
  summary.sigmoid_b = o.sigmoid_b;
  std::vector<Vec3> normals(n);
  const bool has_normals = internal::has_normals(points, np);
  if constexpr(NP_helper::has_normal_map()) {
    if(has_normals) {
      const auto normal_map = NP_helper::get_normal_map(points, np);
      std::size_t i = 0;
      for(const auto& item : points) {
        normals[i] = internal::unit_normal(get(normal_map, item), i);
        ++i;
      }
    }
  }
  if(!has_normals) {
    summary.estimated_normals = true;
    const std::vector<Vector_3> estimated = o.initial_normals == Nvt_initial_normals::robust
                                              ? internal::oriented_robust_normals(input, defaults::pca_k)
                                              : internal::oriented_pca_normals(input, defaults::pca_k);
    for(std::size_t i = 0; i < n; ++i)
      normals[i] = internal::normalized3(internal::to_vec3(estimated[i]));
  }

  // The iterations number the points along a spatial order, not the input's: a point's
  // neighbors then sit near it in memory. On a shuffled input of 10^7 points the input's
  // numbering made nearly every neighbor a cache miss (one iteration grew 12.2 times from 10^6).
  // Every iteration's search keeps this numbering (Point_layout::as_given): the moves are a
  // fraction of the spacing, so a new sort would only shuffle points within their cells.
  const std::vector<std::uint32_t> order = internal::spatial_order<ConcurrencyTag>(input);
  input = internal::permuted<ConcurrencyTag>(input, order);
  normals = internal::permuted<ConcurrencyTag>(normals, order);

  // ε and ν: explicit, or from the spacing. The tree of the spacing serves the first iteration.
  std::optional<Kd_tree_search<Kernel>> search;
  double epsilon = double(internal::parameter_or(np, CGAL::internal_np::neighbor_radius, 0.));
  if(internal::has_parameter(np, CGAL::internal_np::neighbor_radius))
    internal::require(epsilon > 0. && std::isfinite(epsilon), "neighbor_radius", "positive and finite", epsilon);
  else {
    search.emplace(input, defaults::bucket_size, Point_layout::as_given, ConcurrencyTag());
    epsilon = defaults::nvt_epsilon_in_spacing * compute_mean_spacing<ConcurrencyTag>(*search, defaults::nvt_spacing_k);
    internal::require_data(epsilon > 0., "points", "not all at one place", "all coincident");
  }
  const double nu = double(internal::parameter_or(np, internal_np::nvt_nu, defaults::nvt_nu_in_epsilon * epsilon));
  internal::require(nu > 0. && std::isfinite(nu), "nvt_nu", "positive and finite", nu);
  summary.epsilon = epsilon;
  summary.nu = nu;
  summary.features = o.features;
  // The band of the tangent planes, from the noise of the input positions.
  if(o.features == Nvt_features::tangent_planes) {
    if(!search)
      search.emplace(input, defaults::bucket_size, Point_layout::as_given, ConcurrencyTag());
    summary.noise = internal::plane_noise_scale<ConcurrencyTag>(*search, defaults::pca_k, defaults::nvt_noise_sample);
  }
  const double plane_band = o.plane_band * summary.noise;

  // Replaced by the automatic choices in the first iteration, if asked; a follows an automatic ρ
  // unless given.
  double tau = o.tau, rho = o.rho;
  const bool a_follows_rho = !internal::has_parameter(np, internal_np::sigmoid_a);
  double sigmoid_a = o.sigmoid_a;
  std::vector<Point_3> positions = input;
  std::vector<Vec3> filtered(n), moves(n);
  std::vector<internal::Feature_class> classes(n);
  for(long iteration = 0; iteration < o.iterations; ++iteration) {
    if(iteration > 0 || !search)
      search.emplace(positions, defaults::bucket_size, Point_layout::as_given, ConcurrencyTag());
    // Indices only: δ below is the one distance read, and it comes from the positions. The
    // distances were 8 bytes more per entry, in fresh memory at every iteration.
    const Neighborhoods neighborhoods = compute_neighborhoods<ConcurrencyTag>(
      *search, Neighborhood::radius(epsilon), {}, Neighbor_distances::dropped);
    const auto& rows = neighborhoods.order();
    const auto offset_of_neighbor = [&](std::size_t i, const Neighborhoods::Range& nbrs) {
      return [&, i](std::size_t j) { return internal::offset_of(positions[i], positions[nbrs.index(j)]); };
    };
    // The automatic ρ, from the spread of the input normals over the first neighborhoods.
    if(iteration == 0 && o.automatic_rho) {
      rho = internal::automatic_rho(internal::median_neighbor_normal_angle(
        n, [&](std::size_t i) { return neighborhoods.neighbors(i).size(); }, [&](std::size_t i) { return normals[i]; },
        [&](std::size_t i, std::size_t j) { return normals[neighborhoods.neighbors(i).index(j)]; }));
      summary.rho = rho;
      if(a_follows_rho) {
        sigmoid_a = rho; // in [0, cos 1°]: a valid a of (1.13)
        summary.sigmoid_a = sigmoid_a;
      }
    }
    // Stage 1 (8.1)-(8.7), with the binary votes of (8.3) or the sigmoid ones of §1.5.1. With the
    // automatic τ, a first pass of the first iteration collects the tensors' eigenvalues.
    const auto filter_normals = [&](auto vote) {
      if(iteration == 0 && o.automatic_tau) {
        std::vector<std::array<double, 3>> eigenvalues(n);
        std::vector<char> voted(n, 0);
        internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
          for(std::size_t i = begin; i < end; ++i) {
            const auto nbrs = neighborhoods.neighbors(i);
            const internal::Nvt_update u = internal::nvt_normal_update(
              normals[i], nbrs.size(), [&](std::size_t j) { return normals[nbrs.index(j)]; }, vote, tau, o.damping);
            eigenvalues[i] = u.eigenvalues;
            voted[i] = u.nb_voters > 0;
          }
        });
        std::size_t w = 0;
        for(std::size_t i = 0; i < n; ++i)
          if(voted[i])
            eigenvalues[w++] = eigenvalues[i];
        eigenvalues.resize(w);
        tau = internal::automatic_tau(eigenvalues, tau);
      }
      internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
        for(std::size_t row = begin; row < end; ++row) {
          const std::size_t i = rows[row];
          const auto nbrs = neighborhoods.neighbors(i);
          filtered[i] = internal::nvt_normal_update(
                          normals[i], nbrs.size(), [&](std::size_t j) { return normals[nbrs.index(j)]; }, vote, tau,
                          o.damping)
                          .normal;
        }
      });
    };
    if(o.shape_aware)
      filter_normals(internal::Sigmoid_vote{sigmoid_a, o.sigmoid_b});
    else
      filter_normals(internal::Binary_vote{rho});
    summary.tau = tau;
    // Stage 2: (8.8)-(8.10), or the tangent planes through each point, which also choose the
    // planes of its corner or edge quadric (`voters`, as offsets into the neighbor list).
    const bool by_planes = o.features == Nvt_features::tangent_planes;
    if(!by_planes) {
      internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
        for(std::size_t row = begin; row < end; ++row) {
          const std::size_t i = rows[row];
          const auto nbrs = neighborhoods.neighbors(i);
          classes[i] = internal::classify_point(filtered[i], nbrs.size(), offset_of_neighbor(i, nbrs),
                                                [&](std::size_t j) { return filtered[nbrs.index(j)]; }, rho,
                                                o.feature_threshold, epsilon);
        }
      });
    }
    // Stage 3 (8.11)-(8.17), each move bounded by ν from the input position.
    internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
      std::vector<std::size_t> voters;
      for(std::size_t row = begin; row < end; ++row) {
        const std::size_t i = rows[row];
        const auto nbrs = neighborhoods.neighbors(i);
        const auto offset_at = offset_of_neighbor(i, nbrs);
        const auto normal_at = [&](std::size_t j) { return filtered[nbrs.index(j)]; };
        if(by_planes)
          classes[i] = internal::classify_by_tangent_planes(filtered[i], nbrs.size(), offset_at, normal_at, plane_band,
                                                            tau, voters);
        // The corner (8.11) and edge (8.13) quadrics: over all neighbors' planes (the thesis's),
        // or over the voters' and the point's own.
        const auto feature_target = [&](std::size_t count, auto plane_offset, auto plane_normal) {
          return classes[i].kind == Feature_label::corner
                   ? internal::corner_target(count, plane_offset, plane_normal)
                   : internal::edge_target(classes[i].edge_direction, count, plane_offset, plane_normal);
        };
        std::optional<Vec3> target;
        switch(classes[i].kind) {
        case Feature_label::corner:
        case Feature_label::edge:
          if(by_planes)
            target = feature_target(
              voters.size() + 1,
              [&](std::size_t v) { return v == voters.size() ? Vec3{0., 0., 0.} : offset_at(voters[v]); },
              [&](std::size_t v) { return v == voters.size() ? filtered[i] : normal_at(voters[v]); });
          else
            target = feature_target(nbrs.size(), offset_at, normal_at);
          break;
        case Feature_label::face: {
          // δ of (8.17): half the diameter of N_ε(p_i), taken as its farthest member's distance
          // (the last of the list, which is sorted by distance).
          const Vec3 farthest = nbrs.empty() ? Vec3{0., 0., 0.} : offset_at(nbrs.size() - 1);
          const double delta = std::sqrt(internal::dot3(farthest, farthest));
          target = internal::flat_move(filtered[i], nbrs.size(), offset_at, normal_at, o.alpha, delta, o.bandwidths);
          break;
        }
        }
        moves[i] = internal::bounded_move(target, internal::offset_of(input[i], positions[i]), nu);
      }
    });
    for(std::size_t i = 0; i < n; ++i) {
      const Vec3& m = moves[i];
      positions[i] = Point_3(positions[i].x() + m[0], positions[i].y() + m[1], positions[i].z() + m[2]);
    }
    normals.swap(filtered);
    summary.iterations = std::size_t(iteration + 1);
    if(callback && !callback(double(iteration + 1) / double(o.iterations))) {
      summary.completed = false;
      return summary;
    }
  }

  // Write back, in the input's numbering: positions, filtered normals where there is a normal
  // map, classes.
  std::vector<std::uint32_t> rank(n); // input index -> place in `order`
  for(std::size_t s = 0; s < n; ++s)
    rank[order[s]] = std::uint32_t(s);
  double moved = 0.;
  std::size_t input_index = 0;
  for(auto& item : points) {
    const std::size_t i = rank[input_index++];
    moved += std::sqrt(CGAL::to_double(CGAL::squared_distance(input[i], positions[i])));
    put(point_map, item, positions[i]);
    if constexpr(NP_helper::has_normal_map())
      if(has_normals)
        put(NP_helper::get_normal_map(points, np), item, Vector_3(normals[i][0], normals[i][1], normals[i][2]));
    const Feature_label feature = classes[i].kind;
    summary.corners += feature == Feature_label::corner;
    summary.edges += feature == Feature_label::edge;
    summary.flats += feature == Feature_label::face;
    if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::nvt_feature_map_t>::value)
      put(CGAL::parameters::get_parameter(np, internal_np::nvt_feature_map), item, int(feature));
  }
  summary.moved_mean = moved / double(n);
  return summary;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_NVT_DENOISE_POINT_SET_H
