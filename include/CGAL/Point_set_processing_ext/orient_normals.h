// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_ORIENT_NORMALS_H
#define CGAL_POINT_SET_PROCESSING_EXT_ORIENT_NORMALS_H

/// \file orient_normals.h
/// Consistent signs for unoriented normals on every connected component of the k-nearest-neighbor
/// graph, each component turned outward by its extreme points.

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/vector3.h>
#include <CGAL/Point_set_processing_ext/internal/weighted_covariance.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/mst_orient_normals.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <queue>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtNormals
/// How `orient_normals()` chooses the signs (`normal_orientation`).
enum class Normal_orientation
{
  every_component, ///< every component of the k-NN graph, turned outward by its extreme points
  cgal_mst         ///< `CGAL::mst_orient_normals()`: only the component of the highest point
};

namespace defaults {
/// `normal_orientation`: CGAL's MST leaves every component but one unoriented (a scan of several
/// pieces), and its propagation crosses thin parts and folds (see the manual).
constexpr Normal_orientation normal_orientation = Normal_orientation::every_component;
} // namespace defaults

/// \ingroup PkgPointSetProcessingExtNormals
/// What `orient_normals()` did.
struct Normal_orientation_report
{
  /// Connected components of the symmetric k-nearest-neighbor graph (a point and its k nearest
  /// are joined both ways).
  std::size_t number_of_components = 0;
  std::vector<std::size_t> component_sizes; ///< their sizes, largest first
  /// Input indices of the normals left as they were, increasing: empty with
  /// `Normal_orientation::every_component`; with `cgal_mst`, the points outside the component of
  /// the highest point.
  std::vector<std::size_t> unoriented_points;
  bool complete = true; ///< false if the callback cancelled (then no normal was changed)
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The orientation normals are the PCA normals at the scale, from this many neighbors up to k,
// whose neighborhood is flattest: small enough not to bridge a fold or a thin part, large
// enough on flat noisy parts. Six neighbors are the fewest that still average out a noisy
// sample (PCA needs three); oni's folds need scales below the 16 of the input's normals.
constexpr std::size_t orientation_smallest_scale = 6;

// Votes at least this confident join their points before the regions vote as a whole (a 0.99
// vote means the reflected normals are 8 degrees apart at most), which leaves the agglomeration
// a few percent of the points as regions. Shares of the file's signs (orientation_benchmark's
// samples) at 0.99: ball 0.9967, building 0.837, oni 0.964; at 0.95: ball 0.9938, building
// 0.833; at 0.999: building 0.778.
constexpr double orientation_confident_vote = 0.99;

// A confident vote that contradicts the plain product n_i . n_j (a point seen across a thin
// part, or a near-duplicate that noise displaced along the normal) does not join its points
// beforehand; it still counts in its regions' sums. Joining crossings beyond twice a quadric
// fit's residual kept two touching spheres of CGAL's spheres.ply outward (0.99 of the file's
// signs instead of 0.75), but on 10^6 points of a noisy torus (σ = 0.3 spacings) it flipped
// patches holding 1.7 % of the points, against 0.001 % without. (A last pass flipping points
// whose tangent-plane neighbors disagree with them gained nothing once these are left out.)

// How consistently two unit normals n_i, n_j are signed, from -1 (one is flipped) to 1: n_j
// against n_i mirrored in the bisecting plane of the chord d = p_j - p_i. On a circle or a
// sphere the mirror image of one outward normal is exactly the other, however far apart the
// points are; the plain product n_i . n_j of Hoppe et al. says -1 for the two sides of a thin
// part, whose outward normals are opposite. Coincident points (d = 0) fall back to n_i . n_j.
inline double mirrored_normal_agreement(const Vec3& d, const Vec3& n_i, const Vec3& n_j)
{
  const double squared_length = dot3(d, d);
  if(!(squared_length > 0.))
    return dot3(n_i, n_j);
  return dot3(n_i, n_j) - 2. * dot3(n_i, d) * dot3(n_j, d) / squared_length;
}

// The unit normal of the flattest PCA neighborhood of one point: the point itself and its
// nearest neighbors (sorted by distance, `offset_at(j)` relative to the point), over the sizes
// m = min(smallest, count)..count; flattest means the least surface variation λ3 / (λ1 + λ2 + λ3)
// (Pauly et al. 2002). The zero vector when every size is degenerate.
template <typename OffsetAt>
Vec3 flattest_scale_normal(std::size_t count, OffsetAt offset_at, std::size_t smallest)
{
  Covariance_sums sums;
  sums.add({0., 0., 0.}, 1.);
  std::size_t best_size = 0;
  double best_variation = std::numeric_limits<double>::infinity();
  for(std::size_t m = 1; m <= count; ++m) {
    sums.add(offset_at(m - 1), 1.);
    if(m < (std::min)(smallest, count))
      continue;
    const std::array<double, 3> lambda = symmetric_eigenvalues(sums.covariance()); // decreasing
    const double total = lambda[0] + lambda[1] + lambda[2];
    if(!(total > 0.))
      continue;
    const double variation = (std::max)(lambda[2], 0.) / total;
    if(variation < best_variation) {
      best_variation = variation;
      best_size = m;
    }
  }
  if(best_size == 0)
    return {0., 0., 0.};
  return pca_normal(best_size + 1, with_origin_first(offset_at));
}

// Union-find whose elements carry a sign relative to their root: the sign a normal needs so
// that its region is consistent.
class Signed_regions
{
public:
  explicit Signed_regions(std::size_t n) : m_parent(n), m_sign(n, 1) { std::iota(m_parent.begin(), m_parent.end(), 0u); }
  bool is_root(std::uint32_t i) const { return m_parent[i] == i; }
  std::size_t size() const { return m_parent.size(); }
  // The root of i and the sign of i relative to it (path compressed).
  std::pair<std::uint32_t, int> find(std::uint32_t i)
  {
    std::uint32_t root = i;
    int sign = 1;
    while(m_parent[root] != root) {
      sign *= m_sign[root];
      root = m_parent[root];
    }
    for(int to_root = sign; m_parent[i] != i;) {
      const std::uint32_t next = m_parent[i];
      const int to_next = m_sign[i];
      m_parent[i] = root;
      m_sign[i] = static_cast<signed char>(to_root);
      to_root *= to_next;
      i = next;
    }
    return {root, sign};
  }
  // Makes root `child` a child of root `parent`, its members' signs multiplied by `sign`.
  void attach(std::uint32_t child, std::uint32_t parent, int sign)
  {
    m_parent[child] = parent;
    m_sign[child] = static_cast<signed char>(sign);
  }

private:
  std::vector<std::uint32_t> m_parent;
  std::vector<signed char> m_sign;
};

// The component index of every element of `regions`, components numbered in order of their
// smallest element; returns the number of components.
inline std::size_t component_indices(Signed_regions& regions, std::vector<std::uint32_t>& component)
{
  std::unordered_map<std::uint32_t, std::uint32_t> index_of_root;
  component.assign(regions.size(), 0);
  for(std::size_t i = 0; i < component.size(); ++i)
    component[i] = index_of_root.emplace(regions.find(std::uint32_t(i)).first, std::uint32_t(index_of_root.size())).first->second;
  return index_of_root.size();
}

// An edge of the symmetric k-NN graph and its vote (mirrored_normal_agreement of the
// orientation normals of its ends); `confident` joins its ends before the regions vote.
struct Orientation_edge
{
  std::uint32_t a, b;
  float vote;
  bool confident;
};

// Whether an edge's vote may join its points beforehand: at least `orientation_confident_vote`
// and of the sign of the plain product.
inline bool confident_vote(double vote, const Vec3& n_i, const Vec3& n_j)
{
  return std::abs(vote) >= orientation_confident_vote && dot3(n_i, n_j) * vote > 0.;
}

// Signs every region consistently by greedy agglomeration: the two regions whose edges between
// them sum to the largest |vote| join first, the smaller flipped if the sum is negative. Unlike
// a spanning tree, which trusts the single most confident edge between two regions, the sum lets
// a whole border outvote the few edges that cross a fold. Confident edges join their points
// beforehand, which leaves few regions to agglomerate. They join in the edge list's order, not
// by decreasing vote: two confident votes rarely disagree, and on CGAL's samples sorting them
// changed at most 0.05 % of the signs at 7 times the cost.
inline void agglomerate_signed_regions(const std::vector<Orientation_edge>& edges, Signed_regions& regions)
{
  for(const Orientation_edge& edge : edges) {
    if(!edge.confident)
      continue;
    const auto [root_a, sign_a] = regions.find(edge.a);
    const auto [root_b, sign_b] = regions.find(edge.b);
    if(root_a != root_b)
      regions.attach(root_b, root_a, (edge.vote >= 0.f ? 1 : -1) * sign_a * sign_b);
  }

  // The votes between regions, summed with the members' signs, then merged greedily.
  std::unordered_map<std::uint32_t, std::unordered_map<std::uint32_t, double>> border;
  for(const Orientation_edge& edge : edges) {
    const auto [root_a, sign_a] = regions.find(edge.a);
    const auto [root_b, sign_b] = regions.find(edge.b);
    if(root_a == root_b)
      continue;
    const double vote = double(edge.vote) * sign_a * sign_b;
    border[root_a][root_b] += vote;
    border[root_b][root_a] += vote;
  }
  using Candidate = std::tuple<double, std::uint32_t, std::uint32_t>; // |summed vote|, regions
  std::priority_queue<Candidate> candidates;
  for(const auto& [a, neighbors] : border)
    for(const auto& [b, vote] : neighbors)
      if(a < b)
        candidates.emplace(std::abs(vote), a, b);
  while(!candidates.empty()) {
    const auto [strength, a, b] = candidates.top();
    candidates.pop();
    if(!regions.is_root(a) || !regions.is_root(b))
      continue; // one of them joined another region since
    const auto found = border[a].find(b);
    if(found == border[a].end() || std::abs(found->second) != strength)
      continue; // the sum changed since: its current value is queued too
    const int sign = found->second >= 0. ? 1 : -1;
    // The region with the shorter border list joins the other: each entry moves O(log n) times.
    const std::uint32_t keep = border[a].size() >= border[b].size() ? a : b;
    const std::uint32_t join = keep == a ? b : a;
    regions.attach(join, keep, sign);
    auto& kept = border[keep];
    kept.erase(join);
    for(const auto& [other, vote] : border[join]) {
      if(other == keep)
        continue;
      auto& of_other = border[other];
      of_other.erase(join);
      double& sum = kept[other];
      sum += sign * vote;
      of_other[keep] = sum;
      candidates.emplace(std::abs(sum), (std::min)(keep, other), (std::max)(keep, other));
    }
    border.erase(join);
  }
}

// The 26 directions of a cube's faces, edges and corners, unit length.
inline std::array<Vec3, 26> extreme_point_directions()
{
  std::array<Vec3, 26> directions{};
  std::size_t d = 0;
  for(int x = -1; x <= 1; ++x)
    for(int y = -1; y <= 1; ++y)
      for(int z = -1; z <= 1; ++z)
        if(x != 0 || y != 0 || z != 0) {
          const double length = std::sqrt(double(x * x + y * y + z * z));
          directions[d++] = {x / length, y / length, z / length};
        }
  return directions;
}

// Consistent signs per component (every_component): `sign[i]` in {-1, 1} multiplies the input
// normal of point i. Returns false if cancelled.
template <typename ConcurrencyTag, typename NeighborSearch>
bool orient_every_component(const NeighborSearch& search, const std::vector<Vec3>& normals,
                            unsigned int k, const std::function<bool(double)>& callback,
                            std::vector<int>& sign, std::vector<std::uint32_t>& component)
{
  const std::size_t n = search.size();
  const auto part = [&](double from, double to) {
    return callback ? std::function<bool(double)>([&callback, from, to](double f) { return callback(from + f * (to - from)); })
                    : std::function<bool(double)>();
  };
  const Neighborhoods neighborhoods = compute_neighborhoods<ConcurrencyTag>(search, Neighborhood::k_nearest(k),
                                                                            part(0., 0.4), Neighbor_distances::dropped);
  if(neighborhoods.empty() && n > 0)
    return false;

  // The orientation normals, signed as the input's (their own sign is arbitrary).
  std::vector<Vec3> votes_normal(n);
  bool complete = for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      const auto list = neighborhoods.neighbors(i);
      const auto offset_at = [&](std::size_t j) { return offset(search, i, list.index(j)); };
      Vec3 h = flattest_scale_normal(list.size(), offset_at, orientation_smallest_scale);
      if(dot3(h, normals[i]) < 0.)
        h = {-h[0], -h[1], -h[2]};
      votes_normal[i] = h;
    }
  }, part(0.4, 0.8));
  if(!complete)
    return false;

  // Each undirected edge once: from i if i < j or if i is not among j's neighbors; the other
  // slots of the edge list are marked a == b and dropped.
  std::vector<Orientation_edge> edges(neighborhoods.total_size());
  complete = for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      std::size_t slot = neighborhoods.first_entry(i);
      for(const std::uint32_t j : neighborhoods.neighbors(i)) {
        const auto back = neighborhoods.neighbors(j);
        if(j == i || (j < i && std::find(back.begin(), back.end(), std::uint32_t(i)) != back.end())) {
          edges[slot++] = {std::uint32_t(i), std::uint32_t(i), 0.f, false};
          continue;
        }
        const Vec3 d = offset(search, i, j);
        const double vote = mirrored_normal_agreement(d, votes_normal[i], votes_normal[j]);
        edges[slot++] = {std::uint32_t(i), j, float(vote), confident_vote(vote, votes_normal[i], votes_normal[j])};
      }
    }
  }, part(0.8, 0.9));
  if(!complete)
    return false;
  edges.erase(std::remove_if(edges.begin(), edges.end(), [](const Orientation_edge& e) { return e.a == e.b; }), edges.end());

  Signed_regions regions(n);
  agglomerate_signed_regions(edges, regions);

  // Each component's outward side: its extreme points in 26 directions u vote n . u (an outward
  // normal at the extreme point of a closed surface in direction u is u).
  sign.assign(n, 1);
  for(std::size_t i = 0; i < n; ++i)
    sign[i] = regions.find(std::uint32_t(i)).second;
  const std::size_t number_of_components = component_indices(regions, component);
  const auto directions = extreme_point_directions();
  std::vector<std::array<std::pair<double, std::uint32_t>, 26>> extreme(number_of_components);
  for(auto& per_direction : extreme)
    per_direction.fill({-std::numeric_limits<double>::infinity(), 0});
  for(std::size_t i = 0; i < n; ++i) {
    const auto& p = search.point(i);
    for(std::size_t d = 0; d < 26; ++d) {
      const double height = p.x() * directions[d][0] + p.y() * directions[d][1] + p.z() * directions[d][2];
      auto& best = extreme[component[i]][d];
      if(height > best.first) // ties keep the smallest index
        best = {height, std::uint32_t(i)};
    }
  }
  std::vector<int> outward(extreme.size(), 1);
  for(std::size_t c = 0; c < extreme.size(); ++c) {
    double vote = 0.;
    for(std::size_t d = 0; d < 26; ++d) {
      const std::uint32_t e = extreme[c][d].second;
      vote += sign[e] * dot3(votes_normal[e], directions[d]);
    }
    outward[c] = vote < 0. ? -1 : 1;
  }
  for(std::size_t i = 0; i < n; ++i)
    sign[i] *= outward[component[i]];
  return !callback || callback(1.);
}

// The component index of every point (components numbered in order of their smallest index),
// without orienting: for the report of cgal_mst.
template <typename ConcurrencyTag, typename NeighborSearch>
void k_nearest_components(const NeighborSearch& search, unsigned int k, std::vector<std::uint32_t>& component)
{
  const std::size_t n = search.size();
  const Neighborhoods neighborhoods =
    compute_neighborhoods<ConcurrencyTag>(search, Neighborhood::k_nearest(k), {}, Neighbor_distances::dropped);
  Signed_regions regions(n);
  for(std::size_t i = 0; i < n; ++i)
    for(const std::uint32_t j : neighborhoods.neighbors(i)) {
      const std::uint32_t a = regions.find(std::uint32_t(i)).first, b = regions.find(j).first;
      if(a != b)
        regions.attach((std::max)(a, b), (std::min)(a, b), 1);
    }
  component_indices(regions, component);
}

inline void fill_component_report(const std::vector<std::uint32_t>& component, Normal_orientation_report& report)
{
  std::vector<std::size_t> sizes;
  for(const std::uint32_t c : component) {
    if(c >= sizes.size())
      sizes.resize(c + 1, 0);
    ++sizes[c];
  }
  std::sort(sizes.begin(), sizes.end(), std::greater<std::size_t>());
  report.number_of_components = sizes.size();
  report.component_sizes = std::move(sizes);
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetProcessingExtNormals
/// Orients unoriented normals (PCA, robust, jet, ...) consistently on every connected component
/// of the symmetric k-nearest-neighbor graph, each component outward.
///
/// With `Normal_orientation::every_component` (the default):
/// 1. Votes. For every edge (i, j) of the graph, how consistently the two normals are signed:
///    n_j against n_i mirrored in the bisecting plane of the chord p_j - p_i, in [-1, 1] (the
///    mirror image of an outward normal on a sphere is the other outward normal; Hoppe et al.'s
///    n_i . n_j, which `CGAL::mst_orient_normals()` uses, says "flip" across a thin part). The
///    votes use normals of their own: each point's PCA normal at the size, from 6 neighbors to k,
///    whose neighborhood is flattest, so that they do not bridge folds; the input normals only
///    lend them their signs.
/// 2. Signs within a component. Votes of at least 0.99 that agree in sign with n_i . n_j first
///    join their two points (a confident vote against it may be a thin part's crossing as well
///    as noise along the normal, and is left to the sums). Then greedy agglomeration: the two
///    regions whose summed votes are the most decided join, the smaller one flipped if the sum is
///    negative, until every component is one region. A whole border between two regions
///    outvotes the few edges that cross a fold, where a spanning tree follows the single most
///    confident edge.
/// 3. The outward side of a component. Its extreme points in the 26 directions u of a cube's
///    faces, edges and corners vote with n . u. A closed surface's outward normal at its extreme
///    point in direction u is u, so the vote is decided on closed shapes; an open patch is turned
///    to its convex side; a flat patch, whose extreme points all lie on its border, gets a weak
///    vote that may go either way.
///
/// `Normal_orientation::cgal_mst` runs `CGAL::mst_orient_normals()` on a copy (the input order
/// stays): the component of the highest point is oriented, its normal there pointing up, and the
/// other components are left as they were and listed in `unoriented_points`.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag` (the neighbor queries
///         and the orientation normals; the agglomeration is sequential)
/// \param points the input; only the signs of the normals change
/// \param k number of neighbors of the graph (>= 2), the largest scale of the orientation
///        normals; `defaults::pca_k` = 16 is the k of the package's normals
/// \param np `point_map`, `normal_map` (required), `geom_traits`, `normal_orientation` (default
///        `defaults::normal_orientation`), `callback` (progress in [0, 1]; returning false
///        cancels, and then no normal changes; `cgal_mst` runs without progress).
///
/// Zero normals stay zero. A component of a single point (k >= n - 1 cannot give one) keeps its
/// sign, since its extreme-point vote is zero.
/// \returns the number and sizes of the components and the normals left unoriented.
/// \throws std::invalid_argument if `k < 2`; `Invalid_input_data` (a `std::invalid_argument`) if
///         the range is empty, a coordinate is not finite or a `Point_set_3` has no normal map.
///
/// Two touching closed surfaces are one component, and the votes across the contact decide the
/// second one's side, which may come out inward: on CGAL's spheres.ply the smaller of two
/// touching spheres does (0.75 of the file's signs; the other seven spheres are right).
///
/// Complexity: the k-d tree and n k-nearest queries, O(n k^2) for the votes, and the
/// agglomeration O(r log r) over the r regions left by the confident votes (a few percent of n on
/// scans); O(n k) memory.
template <typename ConcurrencyTag, typename PointRange, typename NamedParameters = parameters::Default_named_parameters>
Normal_orientation_report orient_normals(PointRange& points, unsigned int k, const NamedParameters& np = parameters::default_values())
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  using Vector_3 = typename NP_helper::Geom_traits::Vector_3;
  static_assert(NP_helper::has_normal_map(), "orient_normals requires a normal_map");
  internal::require(k >= 2, "k", ">= 2", k);
  internal::require_data(internal::has_normals(points, np), "normal_map", "present (Point_set_3::add_normal_map())", "none");
  const Normal_orientation method =
    internal::parameter_or(np, internal_np::normal_orientation, defaults::normal_orientation);
  const std::function<bool(double)> callback =
    internal::parameter_or(np, CGAL::internal_np::callback, std::function<bool(double)>());
  const auto search = make_kd_tree_search<ConcurrencyTag>(points, np);
  auto normal_map = NP_helper::get_normal_map(points, np);

  Normal_orientation_report report;
  std::vector<std::uint32_t> component;
  if(method == Normal_orientation::cgal_mst) {
    internal::k_nearest_components<ConcurrencyTag>(search, k, component);
    using Point_3 = typename NP_helper::Geom_traits::Point_3;
    CGAL::Point_set_3<Point_3, Vector_3> copy;
    copy.add_normal_map();
    auto index = copy.template add_property_map<std::size_t>("psx_index", 0).first;
    std::size_t i = 0;
    for(const auto& item : points) {
      index[*copy.insert(search.point(i), get(normal_map, item))] = i;
      ++i;
    }
    const auto first_unoriented = CGAL::mst_orient_normals(
      copy, k, CGAL::parameters::point_map(copy.point_map()).normal_map(copy.normal_map()));
    std::vector<Vector_3> oriented(copy.size());
    for(auto it = copy.begin(); it != copy.end(); ++it)
      oriented[index[*it]] = copy.normal(*it);
    for(auto it = first_unoriented; it != copy.end(); ++it)
      report.unoriented_points.push_back(index[*it]);
    std::sort(report.unoriented_points.begin(), report.unoriented_points.end());
    i = 0;
    for(auto& item : points)
      put(normal_map, item, oriented[i++]);
  } else {
    std::vector<std::array<double, 3>> normals;
    normals.reserve(search.size());
    for(const auto& item : points) {
      const Vector_3 v = get(normal_map, item);
      normals.push_back({v.x(), v.y(), v.z()});
    }
    std::vector<int> sign;
    if(!internal::orient_every_component<ConcurrencyTag>(search, normals, k, callback, sign, component)) {
      report.complete = false;
      return report;
    }
    std::size_t i = 0;
    for(auto& item : points) {
      if(sign[i] < 0)
        put(normal_map, item, -get(normal_map, item));
      ++i;
    }
  }
  internal::fill_component_report(component, report);
  return report;
}

/// \cond SKIP_IN_MANUAL
namespace internal {

// Normals from `estimate(set, k)` (an estimator writing the normal map of a Point_set_3 with k
// neighbors), oriented by `orient_normals()` with k, in input order: what the package's
// algorithms use when the input has no normals.
template <typename Point_3, typename Estimate>
std::vector<typename CGAL::Kernel_traits<Point_3>::Kernel::Vector_3> oriented_normals(const std::vector<Point_3>& points,
                                                                                     unsigned int k, Estimate estimate)
{
  using Vector_3 = typename CGAL::Kernel_traits<Point_3>::Kernel::Vector_3;
  CGAL::Point_set_3<Point_3, Vector_3> set;
  set.add_normal_map();
  for(const Point_3& p : points)
    set.insert(p);
  estimate(set, k);
  orient_normals<CGAL::Parallel_tag>(set, k, parameters::normal_map(set.normal_map()));
  return {set.normals().begin(), set.normals().end()};
}

// PCA normals (k neighbors), oriented, in input order.
template <typename Point_3>
std::vector<typename CGAL::Kernel_traits<Point_3>::Kernel::Vector_3> oriented_pca_normals(const std::vector<Point_3>& points,
                                                                                         unsigned int k)
{
  return oriented_normals(points, k, [](auto& set, unsigned int nb_neighbors) {
    estimate_pca_normals<CGAL::Parallel_tag>(set, nb_neighbors, parameters::normal_map(set.normal_map()));
  });
}

} // namespace internal
/// \endcond

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_ORIENT_NORMALS_H
