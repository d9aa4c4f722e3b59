// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H
#define CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H

/// \file Point_set_shape_approximation.h
/// Variational shape approximation on point sets (thesis ch. 5, §5.2), step by step: the
/// segmentation of a point set into flat proxies by flooding the neighborhood graph, proxy
/// update, re-seeding, and the split and merge steps of §5.2.4 driven by the threshold κ.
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
/// How a proxy whose region deviates more than κ is split (§5.2.4).
enum class Vsa_split_rule
{
  /// Two-means of the region's normals, started one standard deviation on either side of their
  /// weighted mean along their principal axis: the halves are the two normal clusters, wherever
  /// their points lie. The default: a region that covers parts of two faces is cut between the
  /// faces.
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
  /// L^{2,1}(R_i, P_i) / Σ_{p_j ∈ R_i} ω_j: the mean squared normal deviation of the region,
  /// about θ² for a spread of θ radians. The default: it does not grow with the sampling
  /// density or the region's size, so one κ means the same on every model.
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
/// What κ is compared with when `vsa_kappa_measure` is not given.
constexpr Vsa_kappa_measure vsa_kappa_measure = Vsa_kappa_measure::mean;
/// How a region is split when `vsa_split_rule` is not given.
constexpr Vsa_split_rule vsa_split_rule = Vsa_split_rule::normal_two_means;
/// The point weights ω_j when `vsa_weighting` is not given.
constexpr Vsa_weighting vsa_weighting = Vsa_weighting::uniform;
} // namespace defaults

/// \ingroup PkgPointSetProcessingExtVsa
/// Why a run stopped.
enum class Vsa_stop
{
  converged,      ///< a flood reproduced the previous partition and no split or merge happened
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
/// `initialize_random_seeds()`), so an isolated point becomes a proxy of its own.
///
/// The loop of `run()`: flood, proxy update, then, until the partition is stable, split and merge
/// (if κ is finite), re-seed, flood, update.
class Point_set_shape_approximation
{
public:
  /// The settings of the split and merge steps and of the proxy update.
  struct Options
  {
    /// κ of §5.2.4 (>= 0); infinity (the default) disables split and merge, and the number of
    /// proxies stays the number of seeds.
    double kappa = std::numeric_limits<double>::infinity();
    Vsa_kappa_measure kappa_measure = defaults::vsa_kappa_measure; ///< what κ is compared with
    Vsa_split_rule split_rule = defaults::vsa_split_rule; ///< how regions are split
    /// true: N_i = Σ ω_j n_j / ||Σ ω_j n_j||, the minimizer of (5.3) over unit vectors; false:
    /// (5.5) as printed, Σ ω_j n_j / Σ ω_j, the minimizer over all vectors (Theorem 14).
    bool unit_proxy_normals = true;
  };

  /// Sets up the approximation of `points` with `normals` (any non-zero length; they are used as
  /// given, so pass unit normals for (5.3) to mean what it says) over the graph of
  /// `neighborhoods` (built on the same points, in the same order; only their indices are read,
  /// so lists computed with `Neighbor_distances::dropped` will do). `weights` are the ω_j (one
  /// per point, finite, >= 0; empty means all 1). No proxy exists until a seeding call.
  ///
  /// Throws `std::invalid_argument` if the sizes differ, there are no points, a normal is zero
  /// or not finite, a coordinate is not finite, a weight is negative or not finite, or κ is
  /// negative or NaN. The vectors may have any allocator.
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
    if(weights.empty())
      weights.assign(n, 1.);
    internal::require(weights.size() == n, "weights", "one per point or none", weights.size());
    // Only the principal-direction split reads the positions: the default split and the flood
    // need the normals alone, and at 10^7 points a copy of the positions is 240 MB.
    const bool keep_points = options.split_rule == Vsa_split_rule::principal_direction;
    m_points.resize(keep_points ? n : 0);
    m_normals.resize(n);
    for(std::size_t i = 0; i < n; ++i) {
      internal::require_finite_point(points[i], i);
      if(keep_points)
        m_points[i] = internal::to_vec3(points[i]);
      m_normals[i] = internal::to_vec3(normals[i]);
      const double length2 = internal::dot3(m_normals[i], m_normals[i]);
      if(!(length2 > 0.) || !std::isfinite(length2))
        internal::throw_invalid_data("normals", "non-zero and finite at every index", i);
      internal::require(weights[i] >= 0. && std::isfinite(weights[i]), "weights", "finite and >= 0", weights[i]);
    }
    m_weights = std::move(weights);
    build_graph(neighborhoods);
    m_labels.assign(n, unassigned);
    m_flood.resize(n);
  }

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
  /// the flood of one reaches a point the other holds).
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
        const double error = squared_deviation(q, m_proxies[proxy].normal);
        // The best entry's error is recomputed rather than stored: the normal is read anyway,
        // and the state stays 8 bytes a point (see Flood_state).
        if(state.best_proxy == unassigned ||
           std::make_pair(error, proxy) <
             std::make_pair(squared_deviation(q, m_proxies[state.best_proxy].normal), state.best_proxy)) {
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
    m_adjacent.clear();
    for(std::uint32_t p = 0; p < size(); ++p)
      for(std::size_t e = m_graph_offsets[p]; e < m_graph_offsets[p + 1]; ++e) {
        const std::uint32_t q = m_graph[e];
        if(p < q && m_labels[p] != m_labels[q])
          m_adjacent.emplace_back((std::min)(m_labels[p], m_labels[q]), (std::max)(m_labels[p], m_labels[q]));
      }
    std::sort(m_adjacent.begin(), m_adjacent.end());
    m_adjacent.erase(std::unique(m_adjacent.begin(), m_adjacent.end()), m_adjacent.end());
  }

  /// The proxy update (5.5) for the current partition, then each region's energy (5.3). A
  /// region whose normals sum to zero keeps its normal (no direction is better than another).
  void update_proxies()
  {
    require_proxies();
    std::vector<Region_sums> sums(m_proxies.size());
    for(std::size_t j = 0; j < size(); ++j)
      sums[m_labels[j]].add(m_normals[j], m_weights[j]);
    for(std::size_t i = 0; i < m_proxies.size(); ++i) {
      Vsa_proxy& proxy = m_proxies[i];
      if(const auto fitted = fitted_normal(sums[i]))
        proxy.normal = *fitted;
      proxy.weight = sums[i].weight;
      proxy.size = sums[i].count;
      proxy.energy = 0.;
    }
    for(std::size_t j = 0; j < size(); ++j) {
      Vsa_proxy& proxy = m_proxies[m_labels[j]];
      proxy.energy += m_weights[j] * squared_deviation(j, proxy.normal); // (5.3)
    }
  }

  /// The seeding step of §5.2.2: each proxy's seed becomes the point of its region whose normal
  /// deviates least from N_i (the smallest index among equals).
  void reseed()
  {
    require_proxies();
    std::vector<double> best(m_proxies.size(), std::numeric_limits<double>::infinity());
    for(std::size_t j = 0; j < size(); ++j) {
      const std::uint32_t i = m_labels[j];
      const double d = squared_deviation(j, m_proxies[i].normal);
      if(d < best[i]) {
        best[i] = d;
        m_proxies[i].seed = j;
      }
    }
  }

  /// Split and merge of §5.2.4 on the current partition (call after `flood()` and
  /// `update_proxies()`): every region with more than one point whose measure exceeds κ is cut
  /// in two by the split rule; then pairs of neighboring, unsplit proxies whose union's measure
  /// is below κ are merged, the smallest union measure first, each proxy at most once. The union
  /// gets its own fitted normal (the minimizer of its energy), not the mean of the two normals
  /// the thesis writes, so a merge never costs more energy than needed. Proxies are then
  /// renumbered, updated and re-seeded. Returns whether anything changed. With κ infinite,
  /// nothing does.
  bool split_and_merge()
  {
    require_proxies();
    if(!std::isfinite(m_options.kappa))
      return false;
    const std::size_t m = m_proxies.size();
    m_regions.group(m_labels, m);

    // Split: the second half gets a new label.
    std::vector<char> split(m, 0);
    std::uint32_t next_label = std::uint32_t(m);
    std::vector<std::uint32_t> parent; // of the labels from m on
    for(std::size_t i = 0; i < m; ++i) {
      const Region_members region = m_regions.members(i);
      if(region.size() < 2 || !(measure(m_proxies[i].energy, m_proxies[i].weight) > m_options.kappa))
        continue;
      if(m_options.split_rule == Vsa_split_rule::normal_two_means)
        split_by_normals(region);
      else
        split_by_principal_direction(region);
      const std::vector<char>& second = m_split.side;
      const std::size_t nb_second = std::size_t(std::count(second.begin(), second.end(), char(1)));
      if(nb_second == 0 || nb_second == second.size())
        continue;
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
        sums[i].add(m_normals[j], m_weights[j]);
    std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> candidates;
    for(const auto& [a, b] : m_adjacent) {
      if(split[a] || split[b])
        continue;
      Region_sums both = sums[a];
      both.merge(sums[b]);
      const auto normal = fitted_normal(both);
      if(!normal)
        continue;
      double energy = 0.;
      for(std::uint32_t r : {a, b})
        for(std::uint32_t j : m_regions.members(r))
          energy += m_weights[j] * squared_deviation(j, *normal);
      const double union_measure = measure(energy, both.weight);
      if(union_measure < m_options.kappa)
        candidates.emplace_back(union_measure, a, b);
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<char> merged(m, 0);
    std::vector<std::uint32_t> merged_into(m);
    std::iota(merged_into.begin(), merged_into.end(), 0u);
    bool any_merge = false;
    for(const auto& [union_measure, a, b] : candidates) {
      if(merged[a] || merged[b])
        continue;
      merged[a] = merged[b] = 1;
      merged_into[b] = a;
      any_merge = true;
    }
    const bool any_split = next_label > m;
    if(!any_split && !any_merge)
      return false;

    // Renumber the labels densely, in order of first use by the old proxies, and rebuild.
    std::vector<std::uint32_t> renumber(next_label, unassigned);
    std::uint32_t count = 0;
    for(std::uint32_t label = 0; label < next_label; ++label) {
      const std::uint32_t target = label < m ? merged_into[label] : label;
      if(renumber[target] == unassigned)
        renumber[target] = count++;
      renumber[label] = renumber[target];
    }
    for(std::uint32_t& label : m_labels)
      label = renumber[label];
    std::vector<Vsa_proxy> proxies(count);
    for(std::uint32_t label = 0; label < next_label; ++label) // replaced by the update, unless degenerate
      proxies[renumber[label]].normal = m_proxies[label < m ? label : parent[label - m]].normal;
    m_proxies = std::move(proxies);
    update_proxies();
    reseed();
    return true;
  }

  /// The whole procedure: flood and update, then rounds of split and merge, re-seeding, flood
  /// and update, until a flood reproduces the previous partition and split and merge changes
  /// nothing (`Vsa_stop::converged`), a flood repeats an earlier partition (`Vsa_stop::cycle`:
  /// the rounds are periodic from there; the run goes on to the period's partition of lowest
  /// energy, if that fits in the limit), or `max_floods` floods were done. Partitions are
  /// compared by a 64-bit hash of the labels, so a cycle is assumed on a hash collision (chance
  /// about 2^-64 per pair of floods). `callback(fraction)` is called before each round;
  /// returning false stops with `Vsa_stop::cancelled`, the last partition kept. Needs seeds (a
  /// seeding call first). Throws `std::invalid_argument` if `max_floods == 0`.
  Vsa_stop run(std::size_t max_floods, const std::function<bool(double)>& callback = {})
  {
    internal::require(max_floods >= 1, "number_of_iterations", ">= 1", max_floods);
    require_proxies();
    flood();
    update_proxies();
    m_floods = 1;
    std::vector<std::uint32_t> previous;
    std::unordered_map<std::uint64_t, std::size_t> first_flood_of; // partition hash -> flood
    std::vector<double> energy_after;                               // (5.4) after each flood
    std::size_t remaining = 0; // floods left to the best partition of a detected period
    while(true) {
      energy_after.push_back(energy());
      const bool settled = previous == m_labels;
      if(remaining > 0 && --remaining == 0)
        return Vsa_stop::cycle;
      if(!settled && remaining == 0) {
        const auto [entry, is_new] = first_flood_of.emplace(internal::partition_hash(m_proxies.size(), m_labels), m_floods);
        if(!is_new) { // the floods from entry->second on repeat: go to the period's best one
          const auto first = energy_after.begin() + std::ptrdiff_t(entry->second - 1);
          const std::size_t best = std::size_t(std::min_element(first, energy_after.end() - 1) - first);
          if(best == 0 || m_floods + best > max_floods)
            return Vsa_stop::cycle;
          remaining = best;
        }
      }
      const bool topology_changed = split_and_merge(); // re-seeds when it changes anything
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
  /// The energy (5.4) of the current partition with the given proxy normals (one per proxy):
  /// what `update_proxies()` minimizes (Theorem 14).
  double energy_with_normals(const std::vector<std::array<double, 3>>& normals) const
  {
    internal::require(normals.size() == m_proxies.size(), "normals", "one per proxy", normals.size());
    double e = 0.;
    for(std::size_t j = 0; j < size(); ++j)
      e += m_weights[j] * squared_deviation(j, normals[m_labels[j]]);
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
  static constexpr std::uint32_t unassigned = std::numeric_limits<std::uint32_t>::max();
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
  Point_array<std::array<double, 3>> m_points, m_normals; // m_points: principal-direction split only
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
