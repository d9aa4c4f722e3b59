// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H
#define CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H

/// \file Point_set_shape_approximation.h
/// Variational shape approximation on point sets (thesis ch. 5, §5.2): the segmentation of a
/// point set into flat proxies by flooding the neighborhood graph, proxy update, re-seeding, and
/// the split and merge steps of §5.2.4 driven by the threshold κ.

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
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
  /// Two-means of the region's normals, started from the proxy normal and the normal of the
  /// worst-fitting point: the halves are the two normal clusters, wherever their points lie.
  /// The default: a region that covers parts of two faces is cut between the faces.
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
    internal::require(m >= 1, "initial_proxies", ">= 1", m);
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
    group_members_by_region();

    // Split: the second half gets a new label.
    std::vector<char> split(m, 0);
    std::uint32_t next_label = std::uint32_t(m);
    std::vector<std::uint32_t> parent; // of the labels from m on
    for(std::size_t i = 0; i < m; ++i) {
      const Region_members region = region_members(i);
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
      for(std::uint32_t j : region_members(i))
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
        for(std::uint32_t j : region_members(r))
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
        const auto [entry, is_new] = first_flood_of.emplace(partition_hash(), m_floods);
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

  struct Region_sums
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
    void merge(const Region_sums& other)
    {
      for(int c = 0; c < 3; ++c)
        weighted_normal[c] += other.weighted_normal[c];
      weight += other.weight;
      count += other.count;
    }
  };

  // (5.5), normalized to unit length or divided by Σ ω; empty when it is undefined.
  std::optional<std::array<double, 3>> fitted_normal(const Region_sums& s) const
  {
    const auto& v = s.weighted_normal;
    const double length = std::sqrt(internal::dot3(v, v));
    if(!(length > 0.) || !(s.weight > 0.))
      return std::nullopt;
    const double scale = m_options.unit_proxy_normals ? 1. / length : 1. / s.weight;
    return std::array<double, 3>{v[0] * scale, v[1] * scale, v[2] * scale};
  }

  static double squared_deviation(const std::array<double, 3>& n, const std::array<double, 3>& normal)
  {
    const double d0 = n[0] - normal[0], d1 = n[1] - normal[1], d2 = n[2] - normal[2];
    return d0 * d0 + d1 * d1 + d2 * d2; // ||n_j - N_i||²
  }
  double squared_deviation(std::size_t j, const std::array<double, 3>& normal) const
  {
    return squared_deviation(m_normals[j], normal);
  }

  // SplitMix64 over the labels and the number of proxies.
  std::uint64_t partition_hash() const
  {
    const auto mix = [](std::uint64_t z) {
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return z ^ (z >> 31);
    };
    std::uint64_t h = mix(m_proxies.size());
    for(std::uint32_t label : m_labels)
      h = mix(h + 0x9E3779B97F4A7C15ull + label);
    return h;
  }

  using Flood_entry = std::tuple<double, std::uint32_t, std::uint32_t>; // error, point, proxy

  // Asks for the data push_neighbors() will read in the next pops of the flood, whose heap is
  // `heap`. The front is long (the order of sqrt(n) points) and comes out of the heap in no
  // spatial order, so those reads miss the cache; but pushes seldom go before the top (at 10^6
  // points, 99.4% to 99.9% of pops took the top left by the pop before). So the data is asked
  // for in stages, each from addresses an earlier pop's stage made cheap to read: the labels
  // and normals of the top's neighbors; the graph rows and labels of the top's two children in
  // the heap (one is the pop after next); the row offsets of the four entries below those.
  // One flood of 32 proxies, one thread: 0.44 s -> 0.27 s at 10^6 points, 7.8 s -> 3.2 s at 10^7.
  void prefetch_ahead(const std::vector<Flood_entry>& heap) const
  {
    if(heap.empty())
      return;
    const std::uint32_t top = std::get<1>(heap.front());
    for(std::size_t e = m_graph_offsets[top]; e < m_graph_offsets[top + 1]; ++e) {
      const std::uint32_t q = m_graph[e];
      prefetch(&m_flood[q]);
      prefetch(&m_normals[q]);
    }
    for(std::size_t h = 1; h < 3 && h < heap.size(); ++h) {
      const std::uint32_t x = std::get<1>(heap[h]);
      prefetch(&m_flood[x]);
      prefetch(m_graph.data() + m_graph_offsets[x]); // one past the end for a last empty row
    }
    for(std::size_t h = 3; h < 7 && h < heap.size(); ++h)
      prefetch(&m_graph_offsets[std::get<1>(heap[h])]);
  }

  // A hint to load the cache line of `address`. GCC 12 at -O2 deletes loops whose only work is
  // prefetching (it counts a prefetch free of side effects, and C++ lets it assume that such a
  // loop ends): without the signal fence, which emits no instruction, none of the loops above
  // was compiled.
  static void prefetch(const void* address)
  {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(address);
    std::atomic_signal_fence(std::memory_order_seq_cst);
#else
    (void)address;
#endif
  }

  void require_proxies() const
  {
    internal::require(!m_proxies.empty(), "seeds", "set by a seeding call first", "none");
  }

  // Symmetric closure of the lists, as offsets + targets, and its connected components.
  // Row i is i's own list, then every p that lists i but is not in i's list: the reverse edges
  // not already there. Sized exactly by a counting pass and written in place, with no sort and
  // no duplicate to remove (writing both directions of every edge and removing the duplicates
  // after wrote 2k entries a point, 800 MB at 10^7 points, for about 1.3k kept). Rows are not
  // sorted: the flood takes the same points in the same order whatever the order of a row,
  // since its heap's keys are unique. Rows are free of duplicates as long as each list holds
  // distinct points, as every back end's does. The membership test is run in both passes rather
  // than stored: a flag per entry would be a fresh array of kn bytes, and both passes of the
  // test together were 3% of a VSA run of 10^6 or 10^7 points in perf.
  void build_graph(const Neighborhoods& neighborhoods)
  {
    const std::size_t n = size();
    const auto lists = [&neighborhoods](std::uint32_t p, std::uint32_t q) {
      const auto nbrs = neighborhoods.neighbors(p);
      return std::find(nbrs.begin(), nbrs.end(), q) != nbrs.end();
    };
    auto& start = m_graph_offsets;
    start.assign(n + 1, 0);
    for(std::uint32_t i = 0; i < n; ++i)
      for(const std::uint32_t q : neighborhoods.neighbors(i))
        if(q != i) {
          ++start[i + 1];
          if(!lists(q, i))
            ++start[q + 1];
        }
    for(std::size_t i = 0; i < n; ++i)
      start[i + 1] += start[i];
    m_graph.resize(start[n]); // every entry is written below
    // start[i] is row i's write cursor, so that it ends at row i + 1's start; shifted back below.
    for(std::uint32_t i = 0; i < n; ++i)
      for(const std::uint32_t q : neighborhoods.neighbors(i))
        if(q != i) {
          m_graph[start[i]++] = q;
          if(!lists(q, i))
            m_graph[start[q]++] = i;
        }
    for(std::size_t i = n; i > 0; --i)
      start[i] = start[i - 1];
    start[0] = 0;
    m_component.assign(n, unassigned);
    m_nb_components = 0;
    std::vector<std::uint32_t> stack;
    for(std::uint32_t start = 0; start < n; ++start) {
      if(m_component[start] != unassigned)
        continue;
      const std::uint32_t c = std::uint32_t(m_nb_components++);
      m_component[start] = c;
      stack.push_back(start);
      while(!stack.empty()) {
        const std::uint32_t p = stack.back();
        stack.pop_back();
        for(std::size_t e = m_graph_offsets[p]; e < m_graph_offsets[p + 1]; ++e)
          if(m_component[m_graph[e]] == unassigned) {
            m_component[m_graph[e]] = c;
            stack.push_back(m_graph[e]);
          }
      }
    }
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

  // The points of one region, in increasing index order: a slice of m_split.members.
  struct Region_members
  {
    const std::uint32_t* first;
    std::size_t count;
    std::size_t size() const { return count; }
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return first + count; }
    std::uint32_t operator[](std::size_t k) const { return first[k]; }
  };

  // Groups the points by label (a counting sort, stable: increasing index within a region).
  void group_members_by_region()
  {
    std::vector<std::size_t>& begin = m_split.region_begin;
    begin.assign(m_proxies.size() + 1, 0);
    for(std::uint32_t label : m_labels)
      ++begin[label + 1];
    for(std::size_t i = 1; i < begin.size(); ++i)
      begin[i] += begin[i - 1];
    m_split.members.resize(size());
    std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
    for(std::uint32_t j = 0; j < size(); ++j)
      m_split.members[next[m_labels[j]]++] = j;
  }

  Region_members region_members(std::size_t i) const
  {
    const std::size_t first = m_split.region_begin[i];
    return Region_members{m_split.members.data() + first, m_split.region_begin[i + 1] - first};
  }

  // Normal two-means of a region: 1 marks the second cluster. Started one standard deviation on
  // either side of the mean normal along the normals' principal axis: the worst-fitting normal
  // as a start (tried first) is often a lone corner point, and the split then cuts off that
  // point alone, which the next merge undoes, round after round.
  // Writes the sides to m_split.side.
  void split_by_normals(const Region_members& members)
  {
    // The region's normals and weights, gathered once: the rounds below read them in one
    // contiguous array, not spread over all n points (at 10^7 points those reads went to main
    // memory in every round).
    std::vector<std::array<double, 3>>& normals = m_split.normals;
    std::vector<double>& weights = m_split.weights;
    normals.clear();
    weights.clear();
    for(std::uint32_t j : members) {
      normals.push_back(m_normals[j]);
      weights.push_back(m_weights[j]);
    }
    Region_sums all;
    for(std::size_t k = 0; k < members.size(); ++k)
      all.add(normals[k], weights[k]);
    std::vector<char>& side = m_split.side;
    side.assign(members.size(), 0);
    if(!(all.weight > 0.))
      return;
    const Eigen::Vector3d mean =
      Eigen::Vector3d(all.weighted_normal[0], all.weighted_normal[1], all.weighted_normal[2]) / all.weight;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for(std::size_t k = 0; k < members.size(); ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d(normals[k][0], normals[k][1], normals[k][2]) - mean;
      covariance += weights[k] * d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance / all.weight);
    const Eigen::Vector3d offset = std::sqrt((std::max)(0., solver.eigenvalues()(2))) * solver.eigenvectors().col(2);
    std::array<std::array<double, 3>, 2> centers;
    for(int c = 0; c < 2; ++c) {
      const Eigen::Vector3d v = c == 0 ? Eigen::Vector3d(mean + offset) : Eigen::Vector3d(mean - offset);
      centers[std::size_t(c)] = {v.x(), v.y(), v.z()};
    }
    // Lloyd on normals. From the second round on (both centers fitted) every round lowers the
    // clusters' energy Σ ω ||n - center||²; the rounds stop when no normal changes side, or when
    // a round lowers that energy by less than a relative `tolerance`. Without the tolerance,
    // large curved regions ran to the cap: on half a torus (5·10^5 points) the cut drifted by a
    // few boundary points a round, centers moving 1e-3 and the energy a few 1e-6 of itself per
    // round for 30 rounds, and such regions took more rounds the more points they held. The
    // split only seeds the next flood, which reassigns every point, so those last digits buy
    // nothing.
    constexpr int max_rounds = 32;
    constexpr double tolerance = 1e-5;
    double previous_energy = std::numeric_limits<double>::infinity();
    for(int round = 0; round < max_rounds; ++round) {
      bool changed = false;
      double energy = 0.;
      // Two named sums, not an array indexed by the side: the compiler keeps them in registers
      // (the split rounds of five floods at 10^6 points took 0.40 s instead of 0.48 s).
      Region_sums first_sums, second_sums;
      for(std::size_t k = 0; k < members.size(); ++k) {
        const double d0 = squared_deviation(normals[k], centers[0]), d1 = squared_deviation(normals[k], centers[1]);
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
      if(const auto fitted = fitted_normal(first_sums))
        centers[0] = *fitted;
      if(const auto fitted = fitted_normal(second_sums))
        centers[1] = *fitted;
    }
  }

  // The thesis's split: weighted principal direction of the positions, cut at the weighted
  // center. Writes the sides to m_split.side.
  void split_by_principal_direction(const Region_members& members)
  {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double total = 0.;
    for(std::uint32_t j : members) {
      const double w = m_weights[j] > 0. ? m_weights[j] : 0.;
      center += w * Eigen::Vector3d(m_points[j][0], m_points[j][1], m_points[j][2]);
      total += w;
    }
    std::vector<char>& side = m_split.side;
    side.assign(members.size(), 0);
    if(!(total > 0.))
      return;
    center /= total;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for(std::uint32_t j : members) {
      const Eigen::Vector3d d = Eigen::Vector3d(m_points[j][0], m_points[j][1], m_points[j][2]) - center;
      covariance += m_weights[j] * d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Vector3d direction = solver.eigenvectors().col(2); // the most spread direction
    for(std::size_t k = 0; k < members.size(); ++k) {
      const auto& p = m_points[members[k]];
      side[k] = (Eigen::Vector3d(p[0], p[1], p[2]) - center).dot(direction) > 0. ? 1 : 0;
    }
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
  // its neighbors decides how much of the front stays in the cache (at 10^7 points on one
  // thread, a first flood took 5.6 s with 16 bytes of (error, proxy) in place of best_proxy,
  // 4.5 s with this; packing the normals in too gained nothing measurable).
  struct Flood_state
  {
    std::uint32_t label;      // proxy, or unassigned
    std::uint32_t best_proxy; // of the best entry queued, or unassigned
  };
  Point_array<Flood_state> m_flood;
  // The buffers of split_and_merge(), kept from round to round: at 10^7 points, fresh ones
  // cost more in page faults (the first touch of new memory, about 3 s/GiB on the machine of
  // the manual's measures) than the split's arithmetic.
  struct Split_buffers
  {
    std::vector<std::uint32_t> members;    // point indices grouped by region (see region_members())
    std::vector<std::size_t> region_begin; // one per proxy, and the end
    std::vector<std::array<double, 3>> normals; // of the region being split
    std::vector<double> weights;                // of the region being split
    std::vector<char> side;                     // the split's result: 1 for the second part
  };
  Split_buffers m_split;
  std::size_t m_floods = 0;
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The ω_j of `weighting` for the points of `neighborhoods`; empty means all 1 (the uniform
// weights, which the approximation fills in itself).
inline std::vector<double> vsa_point_weights(const Neighborhoods& neighborhoods, Vsa_weighting weighting)
{
  if(weighting == Vsa_weighting::uniform)
    return {};
  const std::size_t n = neighborhoods.size();
  std::vector<double> weights(n, 0.);
  double total = 0.;
  std::size_t with_neighbors = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const auto nbrs = neighborhoods.neighbors(i);
    if(nbrs.empty())
      continue;
    double sum = 0.;
    for(std::size_t j = 0; j < nbrs.size(); ++j)
      sum += nbrs.squared_distance(j);
    weights[i] = sum / double(nbrs.size());
    total += weights[i];
    ++with_neighbors;
  }
  const double fallback = with_neighbors > 0 ? total / double(with_neighbors) : 1.;
  for(std::size_t i = 0; i < n; ++i)
    if(neighborhoods.neighbors(i).empty() || !(weights[i] > 0.))
      weights[i] = fallback > 0. ? fallback : 1.;
  return weights;
}
} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtVsa
/// The result of `vsa_segment_point_set()`.
struct Vsa_segmentation
{
  std::vector<std::uint32_t> labels; ///< proxy index per point, in the input's order
  std::vector<Vsa_proxy> proxies;    ///< the proxies; `seed` indexes the input
  std::vector<std::pair<std::uint32_t, std::uint32_t>> adjacency; ///< neighboring proxies (i < j)
  double energy = 0.;                ///< (5.4)
  std::size_t floods = 0;            ///< floods done (iterations)
  Vsa_stop stop = Vsa_stop::converged; ///< why the loop ended
  std::size_t components = 0;        ///< connected components of the neighborhood graph
};

/// \ingroup PkgPointSetProcessingExtVsa
/// Segments a point set with normals into flat proxies: variational shape approximation on
/// point sets with split and merge (thesis §5.2.2-§5.2.4), seeded at random.
///
/// The points are numbered along a spatial order (`internal::spatial_order()`, the same with
/// either tag) while they are segmented, so the random seeds and the flood's ties follow that
/// numbering; everything returned is in the input's numbering.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the neighborhood
///         queries; the flood itself is sequential)
/// \param points the input, read only
/// \param np `point_map`; `normal_map` (required; normals are normalized); `neighborhood` (the
///        graph, default `Neighborhood::k_nearest(10)`, symmetrized); `vsa_kappa` (κ, 0.1;
///        infinity disables split and merge); `vsa_kappa_measure` (`Vsa_kappa_measure::mean`);
///        `vsa_split_rule` (`Vsa_split_rule::normal_two_means`); `vsa_weighting`
///        (`Vsa_weighting::uniform`); `initial_proxies` (m, 1); `random_seed` (0);
///        `number_of_iterations` (the most floods, 100); `proxy_map` (optional output, per item,
///        an integer property map receiving the proxy index); `callback` (see
///        `Point_set_shape_approximation::run()`).
/// \returns the partition, proxies, adjacency, energy and stopping reason.
/// \throws std::invalid_argument (nothing written) for an empty range, a missing normal map,
///         zero or non-finite normals, non-finite coordinates, κ negative or NaN, m = 0, or
///         `number_of_iterations` = 0.
///
/// Complexity: per flood O(E log E) for the E edges of the graph.
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = parameters::Default_named_parameters>
Vsa_segmentation vsa_segment_point_set(const PointRange& points, const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Kernel = typename NP_helper::Geom_traits;
  using Point_3 = typename Kernel::Point_3;
  using Vector_3 = typename Kernel::Vector_3;
  static_assert(NP_helper::has_normal_map(), "vsa_segment_point_set requires a normal_map");
  internal::require_data(internal::has_normals(points, np), "normal_map", "present", "none");

  Point_set_shape_approximation::Options options;
  options.kappa = double(internal::parameter_or(np, internal_np::vsa_kappa, defaults::vsa_kappa));
  internal::require(options.kappa >= 0., "vsa_kappa", ">= 0", options.kappa);
  options.kappa_measure = internal::parameter_or(np, internal_np::vsa_kappa_measure, defaults::vsa_kappa_measure);
  options.split_rule = internal::parameter_or(np, internal_np::vsa_split_rule, defaults::vsa_split_rule);
  const Vsa_weighting weighting = internal::parameter_or(np, internal_np::vsa_weighting, defaults::vsa_weighting);
  const std::size_t m = std::size_t(internal::parameter_or(np, internal_np::initial_proxies, defaults::vsa_initial_proxies));
  internal::require(m >= 1, "initial_proxies", ">= 1", m);
  const std::uint64_t seed = std::uint64_t(internal::parameter_or(np, CGAL::internal_np::random_seed, 0u));
  const long max_floods =
    long(internal::parameter_or(np, CGAL::internal_np::number_of_iterations, long(defaults::vsa_max_floods)));
  internal::require(max_floods >= 1, "number_of_iterations", ">= 1", max_floods);
  const Neighborhood definition =
    internal::parameter_or(np, internal_np::neighborhood, Neighborhood::k_nearest(defaults::vsa_k));
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());

  const auto point_map = NP_helper::get_const_point_map(points, np);
  const auto normal_map = NP_helper::get_normal_map(points, np);
  // Reserved, and in the package's allocator (huge pages): at 10^7 points, growing both by
  // doubling touched 480 MB of fresh memory more, and in 4 KiB pages each first touch is a fault.
  internal::Uninitialized_vector<Point_3> positions;
  internal::Uninitialized_vector<Vector_3> normals;
  positions.reserve(std::size_t(std::distance(points.begin(), points.end())));
  normals.reserve(positions.capacity());
  for(const auto& item : points) {
    positions.push_back(get(point_map, item));
    const std::array<double, 3> unit = internal::unit_normal(get(normal_map, item), normals.size());
    normals.emplace_back(unit[0], unit[1], unit[2]);
  }
  internal::require_data(!positions.empty(), "points", "non-empty", "an empty range");
  for(std::size_t i = 0; i < positions.size(); ++i)
    internal::require_finite_point(positions[i], i);

  // The approximation numbers the points along a spatial order, not the input's: a flood then
  // walks memory the way it walks the surface. On a shuffled input the input's numbering made
  // every graph step a cache miss, and the time from 10^6 to 10^7 points grew 16.6 times. The
  // search keeps this numbering (Point_layout::as_given) instead of sorting the points again.
  const std::vector<std::uint32_t> order = internal::spatial_order<ConcurrencyTag>(positions);
  positions = internal::permuted<ConcurrencyTag>(positions, order);
  normals = internal::permuted<ConcurrencyTag>(normals, order);

  // The search, the lists and the inputs live only while the approximation is set up: it keeps
  // what it needs (the graph, the normals), and the peak memory of the floods is its own.
  Point_set_shape_approximation approximation = [&] {
    const Kd_tree_search<Kernel> search(positions, defaults::bucket_size, ConcurrencyTag(),
                                        Point_layout::as_given);
    // Only the area weights read the distances; uniform weights need the graph alone.
    const Neighborhoods neighborhoods = compute_neighborhoods<ConcurrencyTag>(
      search, definition, {}, weighting == Vsa_weighting::area ? Neighbor_distances::kept : Neighbor_distances::dropped);
    return Point_set_shape_approximation(positions, normals, neighborhoods,
                                         internal::vsa_point_weights(neighborhoods, weighting), options);
  }();
  decltype(positions)().swap(positions);
  decltype(normals)().swap(normals);

  approximation.initialize_random_seeds(m, seed);
  Vsa_segmentation result;
  result.stop = approximation.run(std::size_t(max_floods), callback);
  result.labels.resize(order.size());
  for(std::size_t s = 0; s < order.size(); ++s)
    result.labels[order[s]] = approximation.labels()[s];
  result.proxies = approximation.proxies();
  for(Vsa_proxy& proxy : result.proxies)
    proxy.seed = order[proxy.seed];
  result.adjacency = approximation.adjacency();
  result.energy = approximation.energy();
  result.floods = approximation.floods();
  result.components = approximation.number_of_components();
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::proxy_map_t>::value) {
    const auto proxy_map = CGAL::parameters::get_parameter(np, internal_np::proxy_map);
    std::size_t i = 0;
    for(const auto& item : points)
      put(proxy_map, item, result.labels[i++]);
  }
  return result;
}

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_POINT_SET_SHAPE_APPROXIMATION_H
