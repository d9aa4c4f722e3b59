// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H
#define CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H

/// \file Point_set_shape_approximation.h
/// Variational shape approximation on point sets (thesis ch. 5, §5.2), step by step: the
/// segmentation of a point set into flat proxies by flooding the neighborhood graph, proxy
/// update, re-seeding, and the split and merge steps of §5.2.4 driven by the threshold κ; with
/// the plane metric (the default, for scans), points that fit no proxy stay unassigned.
/// `vsa_segment_point_set()` (vsa_segment_point_set.h) runs it in one call.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vsa_graph.h>
#include <CGAL/Point_set_processing_ext/internal/vsa_metric.h>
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
#include <optional>
#include <random>
#include <tuple>
#include <utility>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtVsa
/// What a point's deviation from a proxy is: the metric of the flood, the proxy fit and the
/// energy (5.3)-(5.5).
enum class Vsa_metric
{
  /// For scans, the default. A proxy is a plane (c_i, N_i), and a point p_j with normal n_j
  /// deviates from it by 1 - (n_j · N_i)² + ((p_j - c_i) · N_i)² / h²: the squared sine of the
  /// angle between the lines of n_j and N_i, which does not see the sign of n_j (scans ship
  /// normals of either sign), plus the squared distance to the plane in units of h
  /// (`vsa_distance_scale`), which tells apart parallel faces at different offsets. A point
  /// whose deviation exceeds the outlier threshold τ from every proxy that reaches it stays
  /// unassigned; regions smaller than `vsa_min_region_size` are released; and at the end,
  /// proxies of one plane are merged even where they do not touch (a wall cut by a recess).
  plane,
  /// The thesis's L^{2,1} metric (5.3): ||n_j - N_i||², with the normals as oriented. Every
  /// point belongs to a proxy.
  normal
};

/// \ingroup PkgPointSetProcessingExtVsa
/// How a proxy whose region deviates more than κ is split (§5.2.4).
enum class Vsa_split_rule
{
  /// Two-means under the metric. With `Vsa_metric::normal`: of the region's normals, started
  /// one standard deviation on either side of their weighted mean along their principal axis.
  /// With `Vsa_metric::plane`: two planes fitted by Lloyd rounds from three starts (the normals'
  /// two main lines, the two sides of the region's plane, the two sides across its longest
  /// direction), the cut of least energy kept. The default: a region that covers parts of two
  /// faces is cut between the faces.
  normal_two_means,
  /// The thesis's rule: the weighted principal direction of the region's positions, cut at the
  /// weighted center. Halves cut across the most spread direction can still straddle the same
  /// two faces, so on polyhedra the count of proxies may cycle instead of settling.
  principal_direction
};

/// \ingroup PkgPointSetProcessingExtVsa
/// What κ is compared with (§5.2.4).
enum class Vsa_kappa_measure
{
  /// The energy a cut saves per unit weight of its smaller side. A region is split in parts a
  /// and b if that lowers its energy by more than κ min(W_a, W_b) (W: Σ ω); two neighboring
  /// regions are merged if their union's energy exceeds the sum of theirs by at most κ
  /// min(W_a, W_b). Both compare the same quantity, so a split is never undone by the next
  /// merge. With the plane metric it reads in the metric's unit (1: a normal at right angles,
  /// or a point h off the plane): a face cut off a region saves about 1 per point of the face,
  /// while a rough or noisy face cut in two saves a fraction of its own mean deviation (about
  /// 0.7 of it for a Gaussian spread), so κ = 0.5 keeps faces apart and noisy faces whole. And
  /// a small misfit piece costs its union as much per point as a large one: a share of the
  /// union's energy would let a large rough region absorb it. The default, with κ = 0.5.
  saving_per_point,
  /// L^{2,1}(R_i, P_i) / Σ_{p_j ∈ R_i} ω_j: the mean squared normal deviation of the region,
  /// about θ² for a spread of θ radians: it does not grow with the sampling density or the
  /// region's size, but a scan's noise alone can exceed any κ that keeps faces apart.
  mean,
  /// L^{2,1}(R_i, P_i) itself (5.3), as the thesis writes it: a sum over the region's points.
  sum
};

/// \ingroup PkgPointSetProcessingExtVsa
/// The point weights ω_j of (5.3)-(5.5).
enum class Vsa_weighting
{
  uniform, ///< ω_j = 1, as in the thesis's experiments
  /// ω_j = the mean squared distance from p_j to its neighbors: an area estimate of the point
  /// (the thesis's ω_j = ||p_i - p_j||², averaged over p_j's neighbors). A point without
  /// neighbors gets the mean weight of the others.
  area
};

namespace defaults {
/// The metric when `vsa_metric` is not given.
constexpr Vsa_metric vsa_metric = Vsa_metric::plane;
/// What κ is compared with when `vsa_kappa_measure` is not given.
constexpr Vsa_kappa_measure vsa_kappa_measure = Vsa_kappa_measure::saving_per_point;
/// How a region is split when `vsa_split_rule` is not given.
constexpr Vsa_split_rule vsa_split_rule = Vsa_split_rule::normal_two_means;
/// The point weights ω_j when `vsa_weighting` is not given.
constexpr Vsa_weighting vsa_weighting = Vsa_weighting::uniform;
} // namespace defaults

/// \ingroup PkgPointSetProcessingExtVsa
/// Why a run stopped.
enum class Vsa_stop
{
  /// A flood reproduced the previous partition and no split or merge happened (with the plane
  /// metric, possibly after a cycle of split and merge was cut at its best partition: see
  /// `Point_set_shape_approximation::run()`).
  converged,
  /// A flood repeated the partition of an earlier one (not the one before): each round is a
  /// function of the partition alone, so the rounds repeat from there forever. The run ends on
  /// the partition of lowest energy (5.4) in the period. Seen on curved parts of CAD models,
  /// where splits and merges alternate with a period of a few floods.
  cycle,
  max_iterations, ///< the iteration limit was reached first
  cancelled       ///< the callback returned false
};

/// \ingroup PkgPointSetProcessingExtVsa
/// The name of a stopping reason, as `psx vsa --json` prints it: "converged", "cycle",
/// "iteration limit" or "cancelled".
inline const char* to_string(Vsa_stop stop)
{
  switch(stop) {
  case Vsa_stop::converged: return "converged";
  case Vsa_stop::cycle: return "cycle";
  case Vsa_stop::max_iterations: return "iteration limit";
  case Vsa_stop::cancelled: return "cancelled";
  }
  return "unknown";
}

/// \ingroup PkgPointSetProcessingExtVsa
/// A proxy P_i = (C_i, N_i) with its region's statistics.
struct Vsa_proxy
{
  std::size_t seed = 0;          ///< C_i: the index of its seed point
  std::array<double, 3> normal{}; ///< N_i, unit unless `unit_proxy_normals` is false
  /// c_i, the plane's point with `Vsa_metric::plane` (the region's weighted centroid); zero with
  /// `Vsa_metric::normal`, whose proxies have no position.
  std::array<double, 3> center{};
  double energy = 0.;            ///< L^{2,1}(R_i, P_i) of (5.3)
  double weight = 0.;            ///< Σ ω_j over the region
  std::size_t size = 0;          ///< number of points of the region
};

/// \ingroup PkgPointSetProcessingExtVsa
/// Variational shape approximation of a point set with normals (thesis §5.2.2-§5.2.4), step by
/// step, in the manner of CGAL's `Variational_shape_approximation` for meshes.
///
/// The neighborhood graph is the symmetric closure of a `Neighborhoods` (p and q are neighbors if
/// either lists the other): k-nearest lists are not symmetric, and the flood must be able to
/// cross a region's boundary in both directions. Each connected component of the graph is
/// segmented on its own: seeding adds a seed to every component that has none (documented in
/// `initialize_random_seeds()`), so an isolated point becomes a proxy of its own (with
/// `Vsa_metric::plane`, until the first split and merge releases it as a region below the
/// smallest size).
///
/// The loop of `run()`: flood, proxy update, then, until the partition is stable, split and merge
/// (if κ is finite), re-seed, flood, update; with `Vsa_metric::plane`, then the merge of
/// coplanar proxies.
class Point_set_shape_approximation
{
public:
  /// A point's label while it belongs to no proxy (`Vsa_metric::plane` only).
  static constexpr std::uint32_t unassigned = std::numeric_limits<std::uint32_t>::max();

  /// The settings of the split and merge steps and of the proxy update.
  struct Options
  {
    Vsa_metric metric = defaults::vsa_metric; ///< the deviation of a point from a proxy
    /// h of `Vsa_metric::plane` (> 0), in the points' unit; 0 (the default) means
    /// `defaults::vsa_distance_scale` times the diagonal of the points' bounding box.
    double distance_scale = 0.;
    /// τ of `Vsa_metric::plane` (> 0): the flood takes no point whose deviation exceeds it, so
    /// such points stay unassigned; infinity assigns every point the flood reaches.
    double outlier_threshold = defaults::vsa_outlier_threshold;
    /// With `Vsa_metric::plane`, regions of fewer points are released (their points become
    /// unassigned, and free for the neighbors' floods), and parts of fewer points get no proxy
    /// of their own; 0 (the default) means `defaults::vsa_min_region_share` of the points, at
    /// least 3.
    std::size_t min_region_size = 0;
    /// κ of §5.2.4 (>= 0); infinity (the default) disables split and merge, and the number of
    /// proxies stays the number of seeds.
    double kappa = std::numeric_limits<double>::infinity();
    Vsa_kappa_measure kappa_measure = defaults::vsa_kappa_measure; ///< what κ is compared with
    Vsa_split_rule split_rule = defaults::vsa_split_rule; ///< how regions are split
    /// true: N_i = Σ ω_j n_j / ||Σ ω_j n_j||, the minimizer of (5.3) over unit vectors; false:
    /// (5.5) as printed, Σ ω_j n_j / Σ ω_j, the minimizer over all vectors (Theorem 14).
    bool unit_proxy_normals = true;
  };

  /// Sets up the approximation of `points` with `normals` (any non-zero length; the plane metric
  /// normalizes them, the normal metric uses them as given, so pass unit normals for (5.3) to
  /// mean what it says) over the graph of
  /// `neighborhoods` (built on the same points, in the same order; only their indices are read,
  /// so lists computed with `Neighbor_distances::dropped` will do). `weights` are the ω_j (one
  /// per point, finite, >= 0; empty means all 1). No proxy exists until a seeding call.
  ///
  /// Throws `std::invalid_argument` if the sizes differ, there are no points, a normal is zero
  /// or not finite, a coordinate is not finite, a weight is negative or not finite, κ is
  /// negative or NaN, or h or τ is not positive. The vectors may have any allocator.
  template <typename Point_3, typename PointAllocator, typename Vector_3, typename VectorAllocator>
  Point_set_shape_approximation(const std::vector<Point_3, PointAllocator>& points,
                                const std::vector<Vector_3, VectorAllocator>& normals,
                                const Neighborhoods& neighborhoods, std::vector<double> weights = {},
                                const Options& options = Options())
    : m_options(options)
  {
    const std::size_t n = points.size();
    internal::require_data(n > 0, "points", "non-empty", "an empty range");
    internal::require(normals.size() == n, "normals", "one per point", normals.size());
    internal::require(neighborhoods.size() == n, "neighborhoods", "built on the same points", neighborhoods.size());
    internal::require(options.kappa >= 0., "kappa", ">= 0", options.kappa);
    internal::require(options.distance_scale >= 0. && std::isfinite(options.distance_scale), "vsa_distance_scale",
                      "finite and > 0 (0: the default)", options.distance_scale);
    internal::require(options.outlier_threshold > 0., "vsa_outlier_threshold", "> 0", options.outlier_threshold);
    if(weights.empty())
      weights.assign(n, 1.);
    internal::require(weights.size() == n, "weights", "one per point or none", weights.size());
    // The plane metric and the principal-direction split read the positions; the normal metric's
    // default split and flood need the normals alone, and at 10^7 points a copy of the positions
    // is 240 MB. They are kept relative to the first point, so that the planes' second moments
    // do not lose the digits of large coordinates (georeferenced scans).
    const bool keep_points = plane_metric() || options.split_rule == Vsa_split_rule::principal_direction;
    m_points.resize(keep_points ? n : 0);
    m_normals.resize(n);
    for(std::size_t i = 0; i < n; ++i)
      internal::require_finite_point(points[i], i);
    m_origin = internal::to_vec3(points[0]);
    std::array<double, 3> low = m_origin, high = m_origin;
    for(std::size_t i = 0; i < n; ++i) {
      const std::array<double, 3> p = internal::to_vec3(points[i]);
      for(int c = 0; c < 3; ++c) {
        low[c] = (std::min)(low[c], p[c]);
        high[c] = (std::max)(high[c], p[c]);
      }
      if(keep_points)
        m_points[i] = {p[0] - m_origin[0], p[1] - m_origin[1], p[2] - m_origin[2]};
      m_normals[i] = internal::to_vec3(normals[i]);
      const double length2 = internal::dot3(m_normals[i], m_normals[i]);
      if(!(length2 > 0.) || !std::isfinite(length2))
        internal::throw_invalid_data("normals", "non-zero and finite at every index", i);
      if(plane_metric()) // its sine term needs unit normals
        for(double& c : m_normals[i])
          c /= std::sqrt(length2);
      internal::require(weights[i] >= 0. && std::isfinite(weights[i]), "weights", "finite and >= 0", weights[i]);
    }
    m_weights = std::move(weights);
    const std::array<double, 3> extent = {high[0] - low[0], high[1] - low[1], high[2] - low[2]};
    const double diagonal = std::sqrt(internal::dot3(extent, extent));
    const double h = internal::vsa_resolved_distance_scale(options.distance_scale, diagonal);
    m_options.distance_scale = h;
    m_inverse_h2 = 1. / (h * h);
    m_flood_threshold = plane_metric() ? m_options.outlier_threshold : std::numeric_limits<double>::infinity();
    if(m_options.min_region_size == 0)
      m_options.min_region_size = (std::max)(std::size_t(3), std::size_t(std::ceil(defaults::vsa_min_region_share * double(n))));
    build_graph(neighborhoods);
    m_labels.assign(n, unassigned);
    m_flood.resize(n);
    if(plane_metric())
      compute_local_scatter();
  }

  /// The options in use, with h and the smallest region size resolved from their defaults.
  const Options& options() const { return m_options; }

  /// Number of points.
  std::size_t size() const { return m_normals.size(); }
  /// Number of connected components of the neighborhood graph.
  std::size_t number_of_components() const { return m_nb_components; }

  /// Chooses min(m, n) distinct seed points uniformly at random (a `std::mt19937_64` seeded with
  /// `seed`, so the choice is the same on every platform), then adds one random seed in every
  /// connected component that got none. The proxies start with their seeds' normals, as in
  /// §5.2.1. Throws `std::invalid_argument` if `m == 0`.
  void initialize_random_seeds(std::size_t m, std::uint64_t seed)
  {
    internal::require(m >= 1, "vsa_initial_proxies", ">= 1", m);
    std::mt19937_64 random(seed);
    const std::size_t n = size();
    std::vector<std::uint32_t> pool(n);
    std::iota(pool.begin(), pool.end(), 0u);
    const std::size_t count = (std::min)(m, n);
    std::vector<std::size_t> seeds;
    for(std::size_t s = 0; s < count; ++s) { // partial Fisher-Yates shuffle
      const std::size_t pick = s + std::size_t(random() % (n - s));
      std::swap(pool[s], pool[pick]);
      seeds.push_back(pool[s]);
    }
    cover_components(seeds, &random);
    set_seeds(seeds);
  }

  /// Uses the given seed points (distinct indices), adding the smallest index of every
  /// component without one. Throws `std::invalid_argument` if `seeds` is empty, holds an
  /// index out of range, or a repeated index.
  void initialize_seeds(std::vector<std::size_t> seeds)
  {
    internal::require(!seeds.empty(), "seeds", "non-empty", "none");
    std::vector<char> taken(size(), 0);
    for(std::size_t s : seeds) {
      internal::require(s < size(), "seeds", "indices of points", s);
      internal::require(!taken[s], "seeds", "distinct", s);
      taken[s] = 1;
    }
    cover_components(seeds, nullptr);
    set_seeds(seeds);
  }

  /// The flood of §5.2.2: every seed takes its point, then points are taken in increasing order
  /// of ||n_j - N_i||² through a priority queue over the graph, each by the proxy that pushed
  /// it. Ties are broken by point index, then proxy index, so the result is deterministic.
  /// Proxies become neighbors when an edge of the graph joins their regions (end of §5.2.4:
  /// the flood of one reaches a point the other holds). With `Vsa_metric::plane`, a point is
  /// not queued by a proxy it deviates from by more than τ, so points no proxy fits stay
  /// unassigned.
  void flood()
  {
    require_proxies();
    // A min-heap on a vector rather than std::priority_queue: prefetch_ahead() reads the
    // entries below the top. Keys are unique (a point is queued at most once per proxy), so the
    // pops come in the same order from any priority queue.
    std::vector<Flood_entry> heap;
    const auto push = [&heap](double error, std::uint32_t q, std::uint32_t proxy) {
      heap.emplace_back(error, q, proxy);
      std::push_heap(heap.begin(), heap.end(), std::greater<Flood_entry>());
    };
    // Each point's label during the flood, and the proxy of the best (error, proxy) queued for
    // it while unassigned. A point is taken by its best entry, so a worse one need not be
    // queued at all: this keeps the queue near one entry per point instead of one per edge, and
    // takes the same points in the same order.
    for(Flood_state& state : m_flood)
      state = Flood_state{unassigned, unassigned};
    const auto push_neighbors = [&](std::uint32_t p, std::uint32_t proxy) {
      for(std::size_t e = m_graph_offsets[p]; e < m_graph_offsets[p + 1]; ++e) {
        const std::uint32_t q = m_graph[e];
        Flood_state& state = m_flood[q];
        if(state.label != unassigned)
          continue;
        const double error = deviation(q, proxy);
        if(error > m_flood_threshold)
          continue;
        // The best entry's error is recomputed rather than stored: the normal is read anyway,
        // and the state stays 8 bytes a point (see Flood_state).
        if(state.best_proxy == unassigned ||
           std::make_pair(error, proxy) < std::make_pair(deviation(q, state.best_proxy), state.best_proxy)) {
          state.best_proxy = proxy;
          push(error, q, proxy);
        }
      }
    };
    for(std::uint32_t i = 0; i < m_proxies.size(); ++i)
      m_flood[m_proxies[i].seed].label = i;
    for(std::uint32_t i = 0; i < m_proxies.size(); ++i)
      push_neighbors(std::uint32_t(m_proxies[i].seed), i);
    while(!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<Flood_entry>());
      const std::uint32_t p = std::get<1>(heap.back()), proxy = std::get<2>(heap.back());
      heap.pop_back();
      if(m_flood[p].label != unassigned)
        continue;
      m_flood[p].label = proxy;
      prefetch_ahead(heap);
      push_neighbors(p, proxy);
    }
    for(std::size_t j = 0; j < size(); ++j)
      m_labels[j] = m_flood[j].label;
    find_adjacency();
  }

  /// The proxy update (5.5) for the current partition, then each region's energy (5.3). With
  /// `Vsa_metric::plane`, the proxy is the plane of least energy (see `Vsa_metric`). A region
  /// whose fit is undefined (its normals sum to zero) keeps its proxy.
  void update_proxies()
  {
    require_proxies();
    const std::vector<Region_sums> sums = region_sums();
    for(std::size_t i = 0; i < m_proxies.size(); ++i) {
      Vsa_proxy& proxy = m_proxies[i];
      if(plane_metric()) {
        if(const auto plane = internal::vsa_fitted_plane(sums[i], m_inverse_h2))
          set_plane(i, *plane);
      }
      else if(const auto fitted = fitted_normal(sums[i]))
        proxy.normal = *fitted;
      proxy.weight = sums[i].weight;
      proxy.size = sums[i].count;
      proxy.energy = 0.;
    }
    for(std::size_t j = 0; j < size(); ++j)
      if(m_labels[j] != unassigned)
        m_proxies[m_labels[j]].energy += m_weights[j] * deviation(j, m_labels[j]); // (5.3)
  }

  /// The seeding step of §5.2.2: each proxy's seed becomes the point of its region that
  /// deviates least from it (the smallest index among equals).
  void reseed()
  {
    require_proxies();
    std::vector<double> best(m_proxies.size(), std::numeric_limits<double>::infinity());
    for(std::size_t j = 0; j < size(); ++j) {
      const std::uint32_t i = m_labels[j];
      if(i == unassigned)
        continue;
      const double d = deviation(j, i);
      if(d < best[i]) {
        best[i] = d;
        m_proxies[i].seed = j;
      }
    }
  }

  /// Split and merge of §5.2.4 on the current partition (call after `flood()` and
  /// `update_proxies()`). With `Vsa_metric::plane`, regions below the smallest region size are
  /// released first (the largest stays if all are). Every region with more than one point
  /// whose measure exceeds κ (with `Vsa_kappa_measure::saving_per_point`: whose cut saves more
  /// than κ per unit weight of its smaller side) is cut in two by the split rule; then pairs of neighboring, unsplit
  /// proxies whose union passes κ's test are merged, the best union first, each proxy at most
  /// once. The union gets its own fitted proxy (the minimizer of its energy), not the mean of
  /// the two normals the thesis writes, so a merge never costs more energy than needed. With
  /// `Vsa_metric::plane`, every connected part of the unassigned points (never released ones)
  /// of at least the smallest region size then gets a proxy, seeded at its point whose normal
  /// agrees best with its neighbors'. Proxies are then renumbered, updated and re-seeded.
  /// Returns whether anything changed. With κ infinite, nothing does.
  bool split_and_merge()
  {
    require_proxies();
    if(!std::isfinite(m_options.kappa))
      return false;
    const bool any_release = plane_metric() && release_small_regions();
    const std::size_t m = m_proxies.size();
    m_regions.group(m_labels, m);
    const bool saving_per_point = m_options.kappa_measure == Vsa_kappa_measure::saving_per_point;

    // Split: the second half gets a new label.
    std::vector<char> split(m, 0);
    std::uint32_t next_label = std::uint32_t(m);
    std::vector<std::uint32_t> parent; // of the labels from m on
    for(std::size_t i = 0; i < m; ++i) {
      const Region_members region = m_regions.members(i);
      const double energy = m_proxies[i].energy;
      if(region.size() < 2 || !(saving_per_point ? energy > 0. : measure(energy, m_proxies[i].weight) > m_options.kappa))
        continue;
      const double halves_energy = split_region(region);
      const std::vector<char>& second = m_split.side;
      const std::size_t nb_second = std::size_t(std::count(second.begin(), second.end(), char(1)));
      const std::size_t smallest = plane_metric() ? m_options.min_region_size : 1;
      if(nb_second < smallest || second.size() - nb_second < smallest)
        continue;
      if(saving_per_point) {
        double second_weight = 0.;
        for(std::size_t k = 0; k < region.size(); ++k)
          second_weight += second[k] ? m_weights[region[k]] : 0.;
        const double smaller = (std::min)(second_weight, m_proxies[i].weight - second_weight);
        if(!(energy - halves_energy > m_options.kappa * smaller))
          continue;
      }
      for(std::size_t k = 0; k < region.size(); ++k)
        if(second[k])
          m_labels[region[k]] = next_label;
      ++next_label;
      parent.push_back(std::uint32_t(i));
      split[i] = 1;
    }

    // Merge: candidates among the flood's neighbors, both unsplit.
    std::vector<Region_sums> sums(m);
    for(std::size_t i = 0; i < m; ++i)
      for(std::uint32_t j : m_regions.members(i))
        add_to(sums[i], j);
    std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> candidates;
    for(const auto& [a, b] : m_adjacent) {
      if(split[a] || split[b])
        continue;
      Region_sums both = sums[a];
      both.merge(sums[b]);
      const std::optional<double> union_energy = plane_metric() ? fitted_energy(both) : normal_union_energy(both, a, b);
      if(!union_energy)
        continue;
      if(const auto key = merge_key(a, b, *union_energy, both.weight))
        candidates.emplace_back(*key, a, b);
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<char> merged(m, 0);
    std::vector<std::uint32_t> merged_into(m);
    std::iota(merged_into.begin(), merged_into.end(), 0u);
    bool any_merge = false;
    for(const auto& [key, a, b] : candidates) {
      if(merged[a] || merged[b])
        continue;
      merged[a] = merged[b] = 1;
      merged_into[b] = a;
      any_merge = true;
    }
    const bool any_split = next_label > m;
    if(any_split || any_merge) {
      std::vector<std::uint32_t> target(next_label);
      for(std::uint32_t label = 0; label < next_label; ++label)
        target[label] = label < m ? merged_into[label] : label;
      std::vector<Vsa_proxy> before = m_proxies;
      before.resize(next_label);
      for(std::uint32_t label = m; label < next_label; ++label)
        before[label] = m_proxies[parent[label - m]];
      relabel(target, before);
    }
    const bool any_new_part = plane_metric() && seed_unassigned_parts();
    if(!any_release && !any_split && !any_merge && !any_new_part)
      return false;
    update_proxies();
    reseed();
    return true;
  }

  /// With `Vsa_metric::plane`, merges proxies whose union is one plane, whether their regions
  /// touch or not (a wall cut in two by a recess, the floors of one level): every pair of
  /// proxies whose union passes κ's merge test, the best union first, each proxy at most once
  /// a pass, in passes until none merges; then updates the proxies and their adjacency. A
  /// proxy's region may then have several connected parts, so call it last: a flood after it
  /// grows each proxy from its one seed. `run()` calls it at the end. Returns the number of
  /// merges (0 with the normal metric or an infinite κ). O(m²) fits a pass for m proxies.
  std::size_t merge_coplanar_proxies()
  {
    require_proxies();
    if(!plane_metric() || !std::isfinite(m_options.kappa))
      return 0;
    std::size_t merges = 0;
    while(true) {
      const std::vector<Region_sums> sums = region_sums();
      const std::size_t m = m_proxies.size();
      std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> candidates;
      for(std::uint32_t a = 0; a < m; ++a)
        for(std::uint32_t b = a + 1; b < m; ++b) {
          Region_sums both = sums[a];
          both.merge(sums[b]);
          if(const auto union_energy = fitted_energy(both))
            if(const auto key = merge_key(a, b, *union_energy, both.weight))
              candidates.emplace_back(*key, a, b);
        }
      if(candidates.empty())
        break;
      std::sort(candidates.begin(), candidates.end());
      std::vector<std::uint32_t> target(m);
      std::iota(target.begin(), target.end(), 0u);
      std::vector<char> merged(m, 0);
      for(const auto& [key, a, b] : candidates) {
        if(merged[a] || merged[b])
          continue;
        merged[a] = merged[b] = 1;
        target[b] = a;
        ++merges;
      }
      relabel(target, m_proxies);
      update_proxies();
      reseed();
    }
    find_adjacency();
    return merges;
  }

  /// The whole procedure: flood and update, then rounds of split and merge, re-seeding, flood
  /// and update, until a flood reproduces the previous partition and split and merge changes
  /// nothing (`Vsa_stop::converged`), a flood repeats an earlier partition (`Vsa_stop::cycle`:
  /// the rounds are periodic from there; the run goes on to the period's partition of lowest
  /// energy, if that fits in the limit), or `max_floods` floods were done. Partitions are
  /// compared by a 64-bit hash of the labels, so a cycle is assumed on a hash collision (chance
  /// about 2^-64 per pair of floods). `callback(fraction)` is called before each round;
  /// returning false stops with `Vsa_stop::cancelled`, the last partition kept. Needs seeds (a
  /// seeding call first). With `Vsa_metric::plane`, a cycle does not end the run: at the
  /// period's best partition the proxies are frozen (no more split, merge, release or new
  /// part) and the floods go on until one reproduces the partition before it, so a scan whose
  /// borders flicker between splits and merges still settles; and `merge_coplanar_proxies()`
  /// ends the run (unless cancelled). Throws `std::invalid_argument` if `max_floods == 0`.
  Vsa_stop run(std::size_t max_floods, const std::function<bool(double)>& callback = {})
  {
    internal::require(max_floods >= 1, "number_of_iterations", ">= 1", max_floods);
    require_proxies();
    const Vsa_stop stop = rounds(max_floods, callback);
    if(stop != Vsa_stop::cancelled)
      merge_coplanar_proxies();
    return stop;
  }

  /// \cond SKIP_IN_MANUAL
private:
  Vsa_stop rounds(std::size_t max_floods, const std::function<bool(double)>& callback)
  {
    flood();
    update_proxies();
    m_floods = 1;
    std::vector<std::uint32_t> previous;
    std::unordered_map<std::uint64_t, std::size_t> first_flood_of; // partition hash -> flood
    std::vector<double> energy_after;                               // (5.4) after each flood
    std::size_t remaining = 0; // floods left to the best partition of a detected period
    // With the plane metric, a period is cut at its best partition, where the proxies are then
    // frozen (no split, merge, release or new part) and the floods settle the borders.
    bool frozen = false;
    const auto freeze = [&] {
      if(!plane_metric() || frozen)
        return false;
      frozen = true;
      first_flood_of.clear();
      return true;
    };
    while(true) {
      energy_after.push_back(energy());
      const bool settled = previous == m_labels;
      if(remaining > 0 && --remaining == 0 && !freeze())
        return Vsa_stop::cycle;
      if(!settled && remaining == 0) {
        const auto [entry, is_new] = first_flood_of.emplace(internal::partition_hash(m_proxies.size(), m_labels), m_floods);
        if(!is_new) { // the floods from entry->second on repeat: go to the period's best one
          const auto first = energy_after.begin() + std::ptrdiff_t(entry->second - 1);
          const std::size_t best = std::size_t(std::min_element(first, energy_after.end() - 1) - first);
          if(m_floods + best > max_floods || (best == 0 && !freeze()))
            return Vsa_stop::cycle;
          remaining = best;
        }
      }
      const bool topology_changed = !frozen && split_and_merge(); // re-seeds when it changes anything
      if(settled && !topology_changed)
        return Vsa_stop::converged;
      if(m_floods == max_floods)
        return Vsa_stop::max_iterations;
      if(callback && !callback(double(m_floods) / double(max_floods)))
        return Vsa_stop::cancelled;
      previous = m_labels;
      if(!topology_changed)
        reseed();
      flood();
      update_proxies();
      ++m_floods;
    }
  }
public:
  /// \endcond

  /// The proxy index of every point (after a flood).
  const std::vector<std::uint32_t>& labels() const { return m_labels; }
  /// The proxies.
  const std::vector<Vsa_proxy>& proxies() const { return m_proxies; }
  /// Pairs (i, j), i < j, of proxies found neighbors by the last flood, sorted.
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>& adjacency() const { return m_adjacent; }
  /// Floods done by the last `run()`.
  std::size_t floods() const { return m_floods; }
  /// The total energy (5.4): the sum of the regions' energies.
  double energy() const
  {
    double e = 0.;
    for(const Vsa_proxy& proxy : m_proxies)
      e += proxy.energy;
    return e;
  }
  /// The energy (5.4) of the current partition with the given proxy normals (one per proxy, unit
  /// with the plane metric, whose planes keep their centers): what `update_proxies()` minimizes
  /// (Theorem 14).
  double energy_with_normals(const std::vector<std::array<double, 3>>& normals) const
  {
    internal::require(normals.size() == m_proxies.size(), "normals", "one per proxy", normals.size());
    double e = 0.;
    for(std::size_t j = 0; j < size(); ++j) {
      const std::uint32_t i = m_labels[j];
      if(i == unassigned)
        continue;
      if(plane_metric())
        e += m_weights[j] * internal::plane_deviation(m_points[j], m_normals[j], normals[i],
                                                      internal::dot3(m_proxies[i].center, normals[i]) -
                                                        internal::dot3(m_origin, normals[i]),
                                                      m_inverse_h2);
      else
        e += m_weights[j] * squared_deviation(j, normals[i]);
    }
    return e;
  }
  /// κ's measure of a region with this energy and weight (see `Vsa_kappa_measure`).
  double measure(double energy, double weight) const
  {
    if(m_options.kappa_measure == Vsa_kappa_measure::sum)
      return energy;
    return weight > 0. ? energy / weight : 0.;
  }

  /// \cond SKIP_IN_MANUAL
private:
  using Region_sums = internal::Vsa_region_sums;
  using Region_members = internal::Regions_by_label::Members;

  std::optional<std::array<double, 3>> fitted_normal(const Region_sums& sums) const
  {
    return internal::vsa_fitted_normal(sums, m_options.unit_proxy_normals);
  }
  static double squared_deviation(const std::array<double, 3>& n, const std::array<double, 3>& normal)
  {
    return internal::squared_normal_deviation(n, normal);
  }

  double squared_deviation(std::size_t j, const std::array<double, 3>& normal) const
  {
    return squared_deviation(m_normals[j], normal);
  }

  bool plane_metric() const { return m_options.metric == Vsa_metric::plane; }

  // The deviation of point j from proxy i under the metric: a term of (5.3).
  double deviation(std::size_t j, std::uint32_t i) const
  {
    const Vsa_proxy& proxy = m_proxies[i];
    if(!plane_metric())
      return squared_deviation(j, proxy.normal);
    return internal::plane_deviation(m_points[j], m_normals[j], proxy.normal, plane_offset(proxy), m_inverse_h2);
  }

  // c_i . N_i with c_i relative to m_origin, as the positions are kept.
  double plane_offset(const Vsa_proxy& proxy) const
  {
    const std::array<double, 3> c = {proxy.center[0] - m_origin[0], proxy.center[1] - m_origin[1],
                                     proxy.center[2] - m_origin[2]};
    return internal::dot3(c, proxy.normal);
  }

  void set_plane(std::size_t i, const internal::Vsa_plane& plane)
  {
    m_proxies[i].normal = plane.normal;
    for(int c = 0; c < 3; ++c)
      m_proxies[i].center[c] = plane.center[c] + m_origin[c];
  }

  void add_to(Region_sums& sums, std::size_t j) const
  {
    if(plane_metric())
      sums.add(m_points[j], m_normals[j], m_weights[j]);
    else
      sums.add(m_normals[j], m_weights[j]);
  }

  std::vector<Region_sums> region_sums() const
  {
    std::vector<Region_sums> sums(m_proxies.size());
    for(std::size_t j = 0; j < size(); ++j)
      if(m_labels[j] != unassigned)
        add_to(sums[m_labels[j]], j);
    return sums;
  }

  // The plane metric's least energy of a region (closed form, see vsa_fitted_plane()).
  std::optional<double> fitted_energy(const Region_sums& sums) const
  {
    double energy = 0.;
    if(!internal::vsa_fitted_plane(sums, m_inverse_h2, &energy))
      return std::nullopt;
    return energy;
  }

  // The normal metric's energy of the union of regions a and b (sums `both`) at its fitted normal.
  std::optional<double> normal_union_energy(const Region_sums& both, std::uint32_t a, std::uint32_t b) const
  {
    const auto normal = fitted_normal(both);
    if(!normal)
      return std::nullopt;
    double energy = 0.;
    for(std::uint32_t r : {a, b})
      for(std::uint32_t j : m_regions.members(r))
        energy += m_weights[j] * squared_deviation(j, *normal);
    return energy;
  }

  // κ's merge test of proxies a and b, whose union has energy `union_energy` and weight
  // `union_weight`: the sort key of the merge (lower first), or none.
  std::optional<double> merge_key(std::uint32_t a, std::uint32_t b, double union_energy, double union_weight) const
  {
    if(m_options.kappa_measure == Vsa_kappa_measure::saving_per_point) {
      const double cost = union_energy - m_proxies[a].energy - m_proxies[b].energy;
      const double smaller = (std::min)(m_proxies[a].weight, m_proxies[b].weight);
      if(!(cost <= m_options.kappa * smaller))
        return std::nullopt;
      return smaller > 0. ? cost / smaller : 0.;
    }
    const double union_measure = measure(union_energy, union_weight);
    if(!(union_measure < m_options.kappa))
      return std::nullopt;
    return union_measure;
  }

  // Cuts a region in two by the split rule: writes m_split.side and returns the halves' energy
  // at their own fitted proxies.
  double split_region(const Region_members& members)
  {
    if(plane_metric() && m_options.split_rule == Vsa_split_rule::normal_two_means)
      return internal::split_by_plane_two_means(
        members.size(), [&](std::size_t k) { return m_points[members[k]]; },
        [&](std::size_t k) { return m_normals[members[k]]; }, [&](std::size_t k) { return m_weights[members[k]]; },
        m_inverse_h2, m_split.side);
    if(m_options.split_rule == Vsa_split_rule::normal_two_means)
      split_by_normals(members);
    else
      split_by_principal_direction(members);
    Region_sums halves[2];
    for(std::size_t k = 0; k < members.size(); ++k)
      add_to(halves[std::size_t(m_split.side[k])], members[k]);
    double energy = 0.;
    for(int h = 0; h < 2; ++h) {
      if(plane_metric()) {
        energy += fitted_energy(halves[h]).value_or(0.);
        continue;
      }
      const auto normal = fitted_normal(halves[h]);
      for(std::size_t k = 0; normal && k < members.size(); ++k)
        if(m_split.side[k] == h)
          energy += m_weights[members[k]] * squared_deviation(members[k], *normal);
    }
    return energy;
  }

  // Gives every label (below target.size()) the label of target[label], renumbered densely in
  // order of first use; unassigned points stay unassigned. The proxies become those of the
  // targets in `before` (the caller updates them).
  void relabel(const std::vector<std::uint32_t>& target, const std::vector<Vsa_proxy>& before)
  {
    std::vector<std::uint32_t> renumber(target.size(), unassigned);
    std::uint32_t count = 0;
    for(std::uint32_t label = 0; label < target.size(); ++label) {
      if(renumber[target[label]] == unassigned)
        renumber[target[label]] = count++;
      renumber[label] = renumber[target[label]];
    }
    std::vector<Vsa_proxy> proxies(count);
    for(std::uint32_t label = 0; label < target.size(); ++label)
      proxies[renumber[label]] = before[target[label]];
    for(std::uint32_t& label : m_labels)
      if(label != unassigned)
        label = renumber[label];
    m_proxies = std::move(proxies);
  }

  // Releases the regions below the smallest region size (all but the largest, if all are):
  // their points become unassigned and never seed a proxy again, which ends the rounds of
  // seeding clutter. The proxies keep their order. Returns whether any was released.
  bool release_small_regions()
  {
    const std::size_t m = m_proxies.size();
    std::size_t largest = 0;
    for(std::size_t i = 1; i < m; ++i)
      if(m_proxies[i].size > m_proxies[largest].size)
        largest = i;
    std::vector<std::uint32_t> index(m, unassigned);
    std::vector<Vsa_proxy> kept;
    for(std::size_t i = 0; i < m; ++i)
      if(m_proxies[i].size >= m_options.min_region_size || i == largest) {
        index[i] = std::uint32_t(kept.size());
        kept.push_back(m_proxies[i]);
      }
    if(kept.size() == m)
      return false;
    for(std::size_t j = 0; j < size(); ++j) {
      std::uint32_t& label = m_labels[j];
      if(label == unassigned)
        continue;
      if(index[label] == unassigned)
        m_released[j] = 1;
      label = index[label];
    }
    m_proxies = std::move(kept);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> adjacent;
    for(const auto& [a, b] : m_adjacent)
      if(index[a] != unassigned && index[b] != unassigned)
        adjacent.emplace_back(index[a], index[b]);
    m_adjacent = std::move(adjacent);
    return true;
  }

  // Seeds proxies in every connected part (in the graph) of the unassigned points that were
  // never released nor seeded, if the part has at least the smallest region size: one per run of
  // `seeding_stride` of the part's points in index order (at least one), at the run's point of
  // least local scatter (the smallest index among equals), with that point's tangent plane.
  // vsa_segment_point_set() numbers the points along a spatial order, so the runs are compact
  // patches and the seeds spread over the part; a scan is then covered in a few rounds, not in
  // one round per proxy. Returns whether it seeded any.
  bool seed_unassigned_parts()
  {
    const std::size_t n = size();
    const std::size_t seeding_stride = 16 * m_options.min_region_size;
    const auto is_free = [this](std::uint32_t j) { return m_labels[j] == unassigned && !m_released[j]; };
    std::vector<char> visited(n, 0);
    std::vector<std::uint32_t> stack, part;
    bool any = false;
    for(std::uint32_t first = 0; first < n; ++first) {
      if(visited[first] || !is_free(first))
        continue;
      visited[first] = 1;
      stack.push_back(first);
      part.clear();
      while(!stack.empty()) {
        const std::uint32_t p = stack.back();
        stack.pop_back();
        part.push_back(p);
        for(std::size_t e = m_graph_offsets[p]; e < m_graph_offsets[p + 1]; ++e) {
          const std::uint32_t q = m_graph[e];
          if(!visited[q] && is_free(q)) {
            visited[q] = 1;
            stack.push_back(q);
          }
        }
      }
      if(part.size() < m_options.min_region_size)
        continue;
      // A part is seeded once: its points that no proxy keeps stay unassigned after that.
      // Else the parts that the floods' shifting borders leave (a few hundred points a round on
      // a scan) would be seeded round after round, and the run would never settle.
      for(std::uint32_t p : part)
        m_released[p] = 1;
      std::sort(part.begin(), part.end());
      for(std::size_t run = 0; run < part.size(); run += seeding_stride) {
        const auto end = part.begin() + std::ptrdiff_t((std::min)(part.size(), run + seeding_stride));
        const std::uint32_t seed = *std::min_element(part.begin() + std::ptrdiff_t(run), end,
          [this](std::uint32_t p, std::uint32_t q) { return std::make_pair(m_scatter[p], p) < std::make_pair(m_scatter[q], q); });
        Vsa_proxy proxy;
        proxy.seed = seed;
        proxy.normal = m_normals[seed];
        for(int c = 0; c < 3; ++c)
          proxy.center[c] = m_points[seed][c] + m_origin[c];
        m_labels[seed] = std::uint32_t(m_proxies.size());
        m_proxies.push_back(proxy);
        any = true;
      }
    }
    return any;
  }

  // m_scatter: see internal::vsa_local_scatter(); low where the normals agree, where a new
  // proxy is seeded.
  void compute_local_scatter() { internal::vsa_local_scatter(m_graph_offsets, m_graph, m_normals, m_scatter); }

  // The pairs of proxies whose regions an edge of the graph joins.
  void find_adjacency()
  {
    m_adjacent.clear();
    for(std::uint32_t p = 0; p < size(); ++p)
      for(std::size_t e = m_graph_offsets[p]; e < m_graph_offsets[p + 1]; ++e) {
        const std::uint32_t q = m_graph[e];
        if(p < q && m_labels[p] != m_labels[q] && m_labels[p] != unassigned && m_labels[q] != unassigned)
          m_adjacent.emplace_back((std::min)(m_labels[p], m_labels[q]), (std::max)(m_labels[p], m_labels[q]));
      }
    std::sort(m_adjacent.begin(), m_adjacent.end());
    m_adjacent.erase(std::unique(m_adjacent.begin(), m_adjacent.end()), m_adjacent.end());
  }

  using Flood_entry = std::tuple<double, std::uint32_t, std::uint32_t>; // error, point, proxy

  // Asks for the data push_neighbors() will read in the next pops of the flood, whose heap is
  // `heap`. The front is long (the order of sqrt(n) points) and comes out of the heap in no
  // spatial order, so those reads miss the cache; but pushes seldom go before the top (at 10^6
  // points, 99.4% to 99.9% of pops took the top left by the pop before). So the data is asked
  // for in stages, each from addresses an earlier pop's stage made cheap to read: the labels
  // and normals of the top's neighbors; the graph rows and labels of the top's two children in
  // the heap (one is the pop after next); the row offsets of the four entries below those.
  void prefetch_ahead(const std::vector<Flood_entry>& heap) const
  {
    if(heap.empty())
      return;
    const std::uint32_t top = std::get<1>(heap.front());
    for(std::size_t e = m_graph_offsets[top]; e < m_graph_offsets[top + 1]; ++e) {
      const std::uint32_t q = m_graph[e];
      internal::prefetch(&m_flood[q]);
      internal::prefetch(&m_normals[q]);
    }
    for(std::size_t h = 1; h < 3 && h < heap.size(); ++h) {
      const std::uint32_t x = std::get<1>(heap[h]);
      internal::prefetch(&m_flood[x]);
      internal::prefetch(m_graph.data() + m_graph_offsets[x]); // one past the end for a last empty row
    }
    for(std::size_t h = 3; h < 7 && h < heap.size(); ++h)
      internal::prefetch(&m_graph_offsets[std::get<1>(heap[h])]);
  }

  void require_proxies() const
  {
    internal::require(!m_proxies.empty(), "seeds", "set by a seeding call first", "none");
  }

  void build_graph(const Neighborhoods& neighborhoods)
  {
    internal::build_symmetric_graph(neighborhoods, m_graph_offsets, m_graph);
    m_nb_components = internal::connected_components(m_graph_offsets, m_graph, m_component);
  }

  // Adds a seed to every component without one: a random member (with `random`) or the first.
  void cover_components(std::vector<std::size_t>& seeds, std::mt19937_64* random) const
  {
    std::vector<char> covered(m_nb_components, 0);
    for(std::size_t s : seeds)
      covered[m_component[s]] = 1;
    std::vector<std::vector<std::uint32_t>> uncovered(m_nb_components);
    for(std::uint32_t p = 0; p < size(); ++p)
      if(!covered[m_component[p]])
        uncovered[m_component[p]].push_back(p);
    for(const auto& members : uncovered)
      if(!members.empty())
        seeds.push_back(random ? members[std::size_t((*random)() % members.size())] : members.front());
  }

  void set_seeds(const std::vector<std::size_t>& seeds)
  {
    m_proxies.assign(seeds.size(), Vsa_proxy());
    for(std::size_t i = 0; i < seeds.size(); ++i) {
      m_proxies[i].seed = seeds[i];
      m_proxies[i].normal = m_normals[seeds[i]]; // N_i = n(C_i), §5.2.1
    }
    std::fill(m_labels.begin(), m_labels.end(), unassigned);
    m_released.assign(size(), 0);
    m_adjacent.clear();
  }

  // The normal two-means split (internal/vsa_metric.h) of a region, on its normals and weights
  // gathered once: the rounds read them in one contiguous array, not spread over all n points
  // (at 10^7 points those reads went to main memory in every round). Writes m_split.side.
  void split_by_normals(const Region_members& members)
  {
    m_split.normals.clear();
    m_split.weights.clear();
    for(std::uint32_t j : members) {
      m_split.normals.push_back(m_normals[j]);
      m_split.weights.push_back(m_weights[j]);
    }
    internal::split_by_normal_two_means(m_split.normals, m_split.weights, m_options.unit_proxy_normals, m_split.side);
  }

  // The thesis's split: at the weighted center, across the most spread direction of the
  // positions. Writes m_split.side.
  void split_by_principal_direction(const Region_members& members)
  {
    internal::split_by_principal_direction(
      members.size(), [&](std::size_t k) { return m_points[members[k]]; },
      [&](std::size_t k) { return m_weights[members[k]]; }, m_split.side);
  }

  // The per-point arrays are Uninitialized_vector for its allocator: arrays of 4 MiB and more
  // get transparent huge pages, which spare the flood's scattered reads most of their TLB misses.
  template <typename T>
  using Point_array = internal::Uninitialized_vector<T>;
  Options m_options;
  // m_points: relative to m_origin, for the plane metric and the principal-direction split only
  Point_array<std::array<double, 3>> m_points, m_normals;
  std::array<double, 3> m_origin{};
  double m_inverse_h2 = 1.;      // 1 / h² of the plane metric
  double m_flood_threshold = 0.; // τ with the plane metric, infinity with the normal metric
  std::vector<float> m_scatter;  // plane metric: see compute_local_scatter()
  std::vector<char> m_released;  // plane metric: points of released regions and seeded parts
  std::vector<double> m_weights; // moved in from the constructor's argument
  Point_array<std::size_t> m_graph_offsets;
  Point_array<std::uint32_t> m_graph, m_component;
  std::size_t m_nb_components = 0;
  std::vector<std::uint32_t> m_labels; // labels() hands it out
  std::vector<Vsa_proxy> m_proxies;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> m_adjacent;
  // The flood's per-point state. It is apart from the normals and kept small: the flood's front
  // holds the order of sqrt(n) points, taken in no spatial order, and what each step reads of
  // its neighbors decides how much of the front stays in the cache (design_notes.md).
  struct Flood_state
  {
    std::uint32_t label;      // proxy, or unassigned
    std::uint32_t best_proxy; // of the best entry queued, or unassigned
  };
  Point_array<Flood_state> m_flood;
  // The buffers of split_and_merge(), kept from round to round: at 10^7 points, fresh ones
  // cost more in page faults (the first touch of new memory, about 3 s/GiB on the machine of
  // the manual's measures) than the split's arithmetic.
  internal::Regions_by_label m_regions;
  struct Split_buffers
  {
    std::vector<std::array<double, 3>> normals; // of the region being split
    std::vector<double> weights;                // of the region being split
    std::vector<char> side;                     // the split's result: 1 for the second part
  };
  Split_buffers m_split;
  std::size_t m_floods = 0;
  /// \endcond
};

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H
