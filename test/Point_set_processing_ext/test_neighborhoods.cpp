// Tests of the neighborhood layer (thesis §1.1): every query against a brute-force oracle.
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/internal/neighborhood_reach.h>
#include <CGAL/Point_set_processing_ext/internal/spatial_order.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

namespace {

// Points on a coarse integer lattice: many exact distance ties and duplicates.
std::vector<Point> lattice_points(std::size_t n, unsigned seed, int extent = 4)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coordinate(0, extent);
  std::vector<Point> points;
  for(std::size_t i = 0; i < n; ++i)
    points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
  return points;
}

std::vector<Point> random_points(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::vector<Point> points;
  for(std::size_t i = 0; i < n; ++i)
    points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

// All other points sorted by (distance, index): the oracle of every query.
std::vector<psx::Neighbor> brute_force_sorted(const std::vector<Point>& points, std::size_t i)
{
  std::vector<psx::Neighbor> all;
  for(std::size_t j = 0; j < points.size(); ++j)
    if(j != i)
      all.push_back({std::uint32_t(j), 0, CGAL::squared_distance(points[i], points[j])}); // position unused
  std::sort(all.begin(), all.end(), psx::closer);
  return all;
}

std::vector<std::uint32_t> indices_of(const std::vector<psx::Neighbor>& neighbors)
{
  std::vector<std::uint32_t> indices;
  for(const auto& n : neighbors)
    indices.push_back(n.index);
  return indices;
}

// The documented reading of (1.7)/(6.1): k nearest among points at distance >= eps_m, then all
// points (at distance >= eps_m) within eps_r of the farthest of them.
std::vector<std::uint32_t> brute_force_relaxed_k(const std::vector<Point>& points, std::size_t i,
                                                 std::size_t k, double eps_r, double eps_m)
{
  std::vector<psx::Neighbor> valid;
  for(const auto& n : brute_force_sorted(points, i))
    if(std::sqrt(n.squared_distance) >= eps_m)
      valid.push_back(n);
  if(valid.empty())
    return {};
  const double farthest = std::sqrt(valid[std::min(k, valid.size()) - 1].squared_distance);
  std::vector<std::uint32_t> result;
  for(const auto& n : valid)
    if(std::sqrt(n.squared_distance) <= farthest + eps_r)
      result.push_back(n.index);
  return result;
}

} // namespace

TEST_CASE("k nearest equal brute force, with ties, duplicates and k >= n", "[neighborhoods]")
{
  for(unsigned seed : {1u, 2u, 3u}) {
    INFO("seed " << seed);
    const auto points = lattice_points(300, seed);
    const psx::Kd_tree_search<Kernel> search(points);
    std::vector<psx::Neighbor> found;
    for(std::size_t k : {1u, 6u, 16u, 299u, 500u})
      for(std::size_t i = 0; i < points.size(); i += 7) {
        auto expected = brute_force_sorted(points, i);
        expected.resize(std::min(k, expected.size()));
        search.k_nearest(i, k, found);
        INFO("k " << k << " point " << i);
        REQUIRE(indices_of(found) == indices_of(expected));
        for(std::size_t j = 0; j < found.size(); ++j) {
          REQUIRE(found[j].squared_distance == expected[j].squared_distance);
          // Where the back end stores the neighbor: the position of its index in spatial order.
          REQUIRE(search.spatial_order()[found[j].position] == found[j].index);
          REQUIRE(&search.point_in_spatial_order(found[j].position) == &search.point(found[j].index));
        }
        // The by-position form, which the batch loops use, answers the same.
        std::vector<psx::Neighbor> by_position;
        const auto s = std::find(search.spatial_order().begin(), search.spatial_order().end(), i) - search.spatial_order().begin();
        search.k_nearest_in_spatial_order(std::size_t(s), k, by_position);
        REQUIRE(indices_of(by_position) == indices_of(found));
      }
  }
}

TEST_CASE("a search keeping the given layout answers as the sorted one, with the identity order", "[neighborhoods]")
{
  const auto points = lattice_points(400, 5, 9); // ties and duplicates
  const psx::Kd_tree_search<Kernel> sorted(points);
  const psx::Kd_tree_search<Kernel> given(points, 3, psx::Point_layout::as_given, CGAL::Parallel_tag());
  REQUIRE(given.size() == points.size());
  for(std::size_t i = 0; i < points.size(); ++i) {
    REQUIRE(given.spatial_order()[i] == i);
    REQUIRE(given.point(i) == points[i]);
    REQUIRE(&given.point_in_spatial_order(i) == &given.point(i));
  }
  // The sorted layout is not the identity here, so the comparison below crosses layouts.
  REQUIRE_FALSE(std::is_sorted(sorted.spatial_order().begin(), sorted.spatial_order().end()));
  std::vector<psx::Neighbor> expected, found;
  for(std::size_t i = 0; i < points.size(); i += 3) {
    sorted.k_nearest(i, 12, expected);
    given.k_nearest(i, 12, found);
    REQUIRE(indices_of(found) == indices_of(expected));
    for(const auto& n : found)
      REQUIRE(n.position == n.index);
    sorted.within_radius(i, 2.5, expected);
    given.within_radius(i, 2.5, found);
    REQUIRE(indices_of(found) == indices_of(expected));
  }
}

TEST_CASE("the query point is excluded, its duplicates are not", "[neighborhoods]")
{
  const std::vector<Point> points{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  const psx::Kd_tree_search<Kernel> search(points);
  std::vector<psx::Neighbor> found;
  search.k_nearest(1, 2, found);
  REQUIRE(indices_of(found) == std::vector<std::uint32_t>{0, 2});
  search.within_radius(3, 1., found);
  REQUIRE(indices_of(found) == std::vector<std::uint32_t>{0, 1, 2});
}

TEST_CASE("radius queries are closed balls and equal brute force", "[neighborhoods]")
{
  const auto points = lattice_points(250, 7);
  const psx::Kd_tree_search<Kernel> search(points);
  std::vector<psx::Neighbor> found;
  for(double r : {0.5, 1., std::sqrt(2.), 2.}) // lattice distances hit 1 and sqrt(2) exactly
    for(std::size_t i = 0; i < points.size(); i += 5) {
      std::vector<std::uint32_t> expected;
      for(const auto& n : brute_force_sorted(points, i))
        if(n.squared_distance <= r * r)
          expected.push_back(n.index);
      search.within_radius(i, r, found);
      INFO("r " << r << " point " << i);
      REQUIRE(indices_of(found) == expected);
      for(const psx::Neighbor& n : found)
        REQUIRE(search.spatial_order()[n.position] == n.index);
      std::vector<psx::Neighbor> by_position;
      const auto s = std::find(search.spatial_order().begin(), search.spatial_order().end(), i) - search.spatial_order().begin();
      search.within_radius_in_spatial_order(std::size_t(s), r, by_position);
      REQUIRE(indices_of(by_position) == expected);
    }
}

TEST_CASE("queries from arbitrary points exclude nothing", "[neighborhoods]")
{
  const auto points = random_points(200, 11);
  const psx::Kd_tree_search<Kernel> search(points);
  const Point query(0.1, -0.2, 0.3);
  std::vector<psx::Neighbor> all;
  for(std::size_t j = 0; j < points.size(); ++j)
    all.push_back({std::uint32_t(j), 0, CGAL::squared_distance(query, points[j])}); // position unused
  std::sort(all.begin(), all.end(), psx::closer);
  std::vector<psx::Neighbor> found;
  search.k_nearest(query, 10, found);
  all.resize(10);
  REQUIRE(indices_of(found) == indices_of(all));
  search.within_radius(query, std::sqrt(all.back().squared_distance), found);
  REQUIRE(indices_of(found) == indices_of(all));
}

TEST_CASE("combined and relaxed neighborhoods follow their definitions", "[neighborhoods]")
{
  const auto points = lattice_points(200, 5, 3);
  const psx::Kd_tree_search<Kernel> search(points);
  std::vector<psx::Neighbor> found;
  for(std::size_t i = 0; i < points.size(); i += 3) {
    INFO("point " << i);
    const auto sorted = brute_force_sorted(points, i);

    // (1.6): the k nearest, cut at the radius.
    psx::find_neighbors(search, i, psx::Neighborhood::k_nearest_in_radius(8, 1.), found);
    std::vector<std::uint32_t> expected;
    for(std::size_t j = 0; j < 8 && j < sorted.size(); ++j)
      if(sorted[j].squared_distance <= 1.)
        expected.push_back(sorted[j].index);
    REQUIRE(indices_of(found) == expected);

    // (1.7): duplicates (distance 0 < eps_m) are dropped, ties at the k-th distance all kept.
    for(double eps_r : {0., 0.3, 1.})
      for(std::size_t k : {1u, 5u, 12u}) {
        psx::find_neighbors(search, i, psx::Neighborhood::relaxed_k_nearest(k, eps_r, 1e-9), found);
        REQUIRE(indices_of(found) == brute_force_relaxed_k(points, i, k, eps_r, 1e-9));
        const auto nb_valid = std::count_if(sorted.begin(), sorted.end(),
                                            [](const psx::Neighbor& n) { return n.squared_distance > 0.; });
        REQUIRE(found.size() >= std::min<std::size_t>(k, std::size_t(nb_valid)));
      }

    // (1.8): the radius neighborhood without too-close points, relaxed past its farthest point.
    psx::find_neighbors(search, i, psx::Neighborhood::relaxed_radius(1.2, 0.3, 1e-9), found);
    double farthest = -1.;
    for(const auto& n : sorted)
      if(n.squared_distance <= 1.2 * 1.2)
        farthest = std::max(farthest, std::sqrt(n.squared_distance));
    expected.clear();
    if(farthest >= 0.)
      for(const auto& n : sorted)
        if(std::sqrt(n.squared_distance) >= 1e-9 && std::sqrt(n.squared_distance) <= farthest + 0.3)
          expected.push_back(n.index);
    REQUIRE(indices_of(found) == expected);
  }
}

TEST_CASE("a neighborhood's reach: any set holding that ball gives the same list", "[neighborhoods]")
{
  // What a tiled run relies on: the points within a point's reach (and a hair more, the tile's
  // strict margin) give it the same neighborhood as the whole set, for every kind; inside a
  // ball slightly smaller, some points of a random set get another list (the reach is not
  // loose; on a lattice the relaxation may reach past every member). Lattice points tie
  // everywhere; random ones do not.
  const std::vector<psx::Neighborhood> kinds{
    psx::Neighborhood::k_nearest(8), psx::Neighborhood::radius(0.45), psx::Neighborhood::k_nearest_in_radius(8, 0.3),
    psx::Neighborhood::relaxed_k_nearest(8, 0.05, 1e-9), psx::Neighborhood::relaxed_radius(0.3, 0.05, 1e-9)};
  for(const bool lattice : {false, true}) {
    const std::vector<Point> points = lattice ? lattice_points(300, 17, 6) : random_points(400, 17);
    const psx::Kd_tree_search<Kernel> search(points);
    for(const auto& kind : kinds) {
      INFO("kind " << int(kind.kind()));
      const psx::Neighborhoods lists = psx::compute_neighborhoods<CGAL::Sequential_tag>(search, kind);
      const std::vector<double> reach = psx::internal::neighborhood_reaches(lists, kind);
      std::size_t changed_inside_less = 0;
      for(std::size_t i = 0; i < points.size(); i += 7) {
        REQUIRE(std::isfinite(reach[i]));
        const auto list_within = [&](double radius) {
          std::vector<Point> ball;
          std::vector<std::uint32_t> index_of;
          std::size_t query = 0;
          for(std::size_t j = 0; j < points.size(); ++j)
            if(std::sqrt(CGAL::squared_distance(points[i], points[j])) <= radius) {
              if(j == i)
                query = ball.size();
              ball.push_back(points[j]);
              index_of.push_back(std::uint32_t(j));
            }
          std::vector<psx::Neighbor> found;
          psx::find_neighbors(psx::Kd_tree_search<Kernel>(ball), query, kind, found);
          std::vector<std::uint32_t> indices;
          for(const auto& n : found)
            indices.push_back(index_of[n.index]);
          return indices;
        };
        const psx::Neighborhoods::Range whole = lists.neighbors(i);
        const std::vector<std::uint32_t> expected(whole.begin(), whole.end());
        REQUIRE(list_within(reach[i] * (1. + 1e-12)) == expected);
        changed_inside_less += list_within(reach[i] * 0.98) != expected;
      }
      if(!lattice)
        CHECK(changed_inside_less > 0);
    }
  }
  // Fewer points than k: the k-nearest kinds' lists would change with any point added.
  const auto few = random_points(5, 3);
  const psx::Kd_tree_search<Kernel> small(few);
  for(const auto& kind : {psx::Neighborhood::k_nearest(8), psx::Neighborhood::relaxed_k_nearest(8)})
    for(const double r : psx::internal::neighborhood_reaches(psx::compute_neighborhoods<CGAL::Sequential_tag>(small, kind), kind))
      REQUIRE(r == std::numeric_limits<double>::infinity());
  const auto within = psx::Neighborhood::k_nearest_in_radius(8, 0.5);
  for(const double r : psx::internal::neighborhood_reaches(psx::compute_neighborhoods<CGAL::Sequential_tag>(small, within), within))
    REQUIRE(r == 0.5); // fewer than k within r: the ball of r decides
}

TEST_CASE("relaxed k nearest keeps k neighbors when duplicates hide among the nearest", "[neighborhoods]")
{
  std::vector<Point> points(10, Point(0, 0, 0)); // ten copies of the origin
  for(int x = 1; x <= 6; ++x)
    points.emplace_back(x, 0, 0);
  const psx::Kd_tree_search<Kernel> search(points);
  std::vector<psx::Neighbor> found;
  psx::find_neighbors(search, 0, psx::Neighborhood::relaxed_k_nearest(3, 0., 1e-9), found);
  REQUIRE(indices_of(found) == std::vector<std::uint32_t>{10, 11, 12});
  // The plain k nearest of a duplicate are its copies, at distance 0.
  psx::find_neighbors(search, 0, psx::Neighborhood::k_nearest(3), found);
  REQUIRE(found.back().squared_distance == 0.);
}

TEST_CASE("relaxation on a regular grid adds the whole ring of equidistant points", "[neighborhoods]")
{
  std::vector<Point> grid;
  for(int x = -2; x <= 2; ++x)
    for(int y = -2; y <= 2; ++y)
      grid.emplace_back(0.1 * x, 0.1 * y, 0.);
  const psx::Kd_tree_search<Kernel> search(grid);
  std::vector<psx::Neighbor> found;
  const std::size_t center = 12;
  // k = 5 cuts the ring of the 4 diagonal neighbors; relaxing with a tiny eps_r takes all of it.
  psx::find_neighbors(search, center, psx::Neighborhood::k_nearest(5), found);
  REQUIRE(found.size() == 5);
  psx::find_neighbors(search, center, psx::Neighborhood::relaxed_k_nearest(5, 1e-12), found);
  REQUIRE(found.size() == 8);
}

TEST_CASE("batch neighborhoods equal single queries, sequential and parallel", "[neighborhoods]")
{
  const auto points = random_points(5000, 3);
  const psx::Kd_tree_search<Kernel> search(points, 10, psx::Point_layout::spatial_order, CGAL::Parallel_tag());
  for(const auto& definition : {psx::Neighborhood::k_nearest(16), psx::Neighborhood::radius(0.15),
                                psx::Neighborhood::relaxed_k_nearest(12)}) {
    const auto sequential = psx::compute_neighborhoods<CGAL::Sequential_tag>(search, definition);
    const auto parallel = psx::compute_neighborhoods<CGAL::Parallel_tag>(search, definition);
    REQUIRE(sequential.size() == points.size());
    REQUIRE(parallel.total_size() == sequential.total_size());
    std::size_t expected_first = 0; // the lists follow each other in row order
    for(std::uint32_t i : sequential.order()) {
      REQUIRE(sequential.first_entry(i) == expected_first);
      expected_first += sequential.neighbors(i).size();
    }
    REQUIRE(expected_first == sequential.total_size());
    for(std::size_t i = 0; i < points.size(); ++i) {
      const auto p = parallel.neighbors(i), s = sequential.neighbors(i);
      REQUIRE(parallel.first_entry(i) == sequential.first_entry(i));
      REQUIRE(std::vector<std::uint32_t>(p.begin(), p.end()) == std::vector<std::uint32_t>(s.begin(), s.end()));
      for(std::size_t j = 0; j < p.size(); ++j)
        REQUIRE(p.squared_distance(j) == s.squared_distance(j));
    }
    std::vector<psx::Neighbor> single;
    for(std::size_t i = 0; i < points.size(); i += 97) {
      psx::find_neighbors(search, i, definition, single);
      const auto range = sequential.neighbors(i);
      REQUIRE(std::vector<std::uint32_t>(range.begin(), range.end()) == indices_of(single));
    }
    // Without the distances: the same lists, at the same places.
    REQUIRE(sequential.has_squared_distances());
    const auto indices_only =
      psx::compute_neighborhoods<CGAL::Parallel_tag>(search, definition, {}, psx::Neighbor_distances::dropped);
    REQUIRE_FALSE(indices_only.has_squared_distances());
    REQUIRE(indices_only.total_size() == sequential.total_size());
    for(std::size_t i = 0; i < points.size(); ++i) {
      const auto d = indices_only.neighbors(i), s = sequential.neighbors(i);
      REQUIRE(indices_only.first_entry(i) == sequential.first_entry(i));
      REQUIRE(std::vector<std::uint32_t>(d.begin(), d.end()) == std::vector<std::uint32_t>(s.begin(), s.end()));
      REQUIRE(d.squared_distance_begin == nullptr);
    }
  }
}

TEST_CASE("a callback returning false cancels the batch", "[neighborhoods]")
{
  const auto points = random_points(20000, 4);
  const psx::Kd_tree_search<Kernel> search(points);
  int calls = 0;
  const auto result = psx::compute_neighborhoods<CGAL::Sequential_tag>(
    search, psx::Neighborhood::k_nearest(8), [&](double) { return ++calls < 2; });
  REQUIRE(result.empty());
  REQUIRE(calls == 2);
}

TEST_CASE("mean spacing of a regular grid is its step", "[neighborhoods]")
{
  std::vector<Point> grid;
  for(int x = 0; x < 10; ++x)
    for(int y = 0; y < 10; ++y)
      grid.emplace_back(0.25 * x, 0.25 * y, 0.);
  const psx::Kd_tree_search<Kernel> search(grid);
  REQUIRE(psx::compute_mean_spacing<CGAL::Sequential_tag>(search, 1) == Approx(0.25).epsilon(1e-12));
  REQUIRE(psx::compute_mean_spacing<CGAL::Parallel_tag>(search, 1) == Approx(0.25).epsilon(1e-12));
  REQUIRE(psx::compute_mean_spacing<CGAL::Sequential_tag>(psx::Kd_tree_search<Kernel>(std::vector<Point>{{1, 2, 3}})) == 0.);
}

TEST_CASE("bad input to the neighborhood layer throws, naming the parameter", "[neighborhoods][errors]")
{
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_WITH(psx::Kd_tree_search<Kernel>(std::vector<Point>{}), Contains("`points`"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(psx::Kd_tree_search<Kernel>(std::vector<Point>{{0, 0, 0}, {nan, 0, 0}}),
                      Contains("`points`") && Contains("index 1"));
  REQUIRE_THROWS_WITH(psx::Kd_tree_search<Kernel>(std::vector<Point>{{0, 0, 0}}, 0), Contains("`bucket_size`"));
  REQUIRE_THROWS_WITH(psx::Neighborhood::k_nearest(0), Contains("`k`"));
  REQUIRE_THROWS_WITH(psx::Neighborhood::radius(0.), Contains("`radius`"));
  REQUIRE_THROWS_WITH(psx::Neighborhood::radius(-1.), Contains("`radius`"));
  REQUIRE_THROWS_WITH(psx::Neighborhood::radius(nan), Contains("`radius`"));
  REQUIRE_THROWS_WITH(psx::Neighborhood::relaxed_k_nearest(3, -1.), Contains("`epsilon_r`"));
  REQUIRE_THROWS_WITH(psx::Neighborhood::relaxed_radius(1., 0., -1.), Contains("`epsilon_m`"));
  const psx::Kd_tree_search<Kernel> one(std::vector<Point>{{0, 0, 0}});
  REQUIRE_THROWS_WITH(psx::compute_mean_spacing<CGAL::Sequential_tag>(one, 0), Contains("`k`"));
}

TEST_CASE("a single point has empty neighborhoods", "[neighborhoods][degenerate]")
{
  const psx::Kd_tree_search<Kernel> search(std::vector<Point>{{1, 1, 1}});
  std::vector<psx::Neighbor> found{{7, 7, 1.}};
  search.k_nearest(0, 5, found);
  REQUIRE(found.empty());
  psx::find_neighbors(search, 0, psx::Neighborhood::relaxed_k_nearest(5), found);
  REQUIRE(found.empty());
  const auto all = psx::compute_neighborhoods<CGAL::Sequential_tag>(search, psx::Neighborhood::k_nearest(4));
  REQUIRE(all.size() == 1);
  REQUIRE(all.neighbors(0).empty());
}

TEST_CASE("Morton keys interleave the coordinates' bits, x the most significant", "[neighborhoods][spatial_order]")
{
  using psx::internal::morton_key;
  CHECK(morton_key({0, 0, 0}) == 0u);
  CHECK(morton_key({1, 0, 0}) == 4u);
  CHECK(morton_key({0, 1, 0}) == 2u);
  CHECK(morton_key({0, 0, 1}) == 1u);
  CHECK(morton_key({3, 5, 6}) == 0b011'101'110u); // bits of x, y, z per level: 0 1 1 / 1 0 1 / 1 1 0
  const std::uint32_t top = (1u << psx::internal::spatial_key_bits) - 1;
  CHECK(morton_key({top, top, top}) == (std::uint64_t(1) << 63) - 1);
  // On the cells of a 2^m cube, the keys are exactly 0 .. 8^m - 1.
  std::vector<std::uint64_t> keys;
  for(std::uint32_t x = 0; x < 4; ++x)
    for(std::uint32_t y = 0; y < 4; ++y)
      for(std::uint32_t z = 0; z < 4; ++z)
        keys.push_back(morton_key({x, y, z}));
  std::sort(keys.begin(), keys.end());
  for(std::size_t i = 0; i < keys.size(); ++i)
    REQUIRE(keys[i] == i);
}

TEST_CASE("the spatial order is a permutation sorted by key, ties by index, the same in parallel",
          "[neighborhoods][spatial_order]")
{
  std::vector<Point> points = lattice_points(3000, 11, 40); // duplicates share a cell
  points.push_back(points.front());
  const auto order = psx::internal::spatial_order<CGAL::Sequential_tag>(points);
  REQUIRE(order.size() == points.size());
  std::vector<std::uint32_t> sorted_indices = order;
  std::sort(sorted_indices.begin(), sorted_indices.end());
  for(std::size_t i = 0; i < sorted_indices.size(); ++i)
    REQUIRE(sorted_indices[i] == i);
  // The lattice spans [0, 40] on every axis (checked below), so a point's cell is its
  // coordinate scaled by 2^21 / 40: keys recomputed here must come out non-decreasing.
  double low = 1e300, high = -1e300;
  for(const Point& p : points)
    for(int axis = 0; axis < 3; ++axis) {
      low = (std::min)(low, p[axis]);
      high = (std::max)(high, p[axis]);
    }
  REQUIRE(low == 0.);
  REQUIRE(high == 40.);
  auto key_of = [&](std::uint32_t i) {
    std::array<std::uint32_t, 3> cell;
    for(int axis = 0; axis < 3; ++axis)
      cell[axis] = std::uint32_t(
        (std::min)(points[i][axis] * double(1u << psx::internal::spatial_key_bits) / 40.,
                   double((1u << psx::internal::spatial_key_bits) - 1)));
    return psx::internal::morton_key(cell);
  };
  for(std::size_t s = 1; s < order.size(); ++s) {
    const auto previous = key_of(order[s - 1]), current = key_of(order[s]);
    REQUIRE(previous <= current);
    if(previous == current)
      REQUIRE(order[s - 1] < order[s]);
  }
  CHECK(psx::internal::spatial_order<CGAL::Parallel_tag>(points) == order);
  // All points equal: one cell, the identity.
  const std::vector<Point> same(50, Point(1, 2, 3));
  const auto identity = psx::internal::spatial_order<CGAL::Sequential_tag>(same);
  for(std::size_t i = 0; i < identity.size(); ++i)
    REQUIRE(identity[i] == i);
}

TEST_CASE("coordinates whose differences overflow or underflow: the spatial order and the k-d tree still work",
          "[neighborhoods][spatial_order][degenerate]")
{
  // ±1.7e308: the extent overflows to infinity; subnormal steps: the scale overflows instead.
  // Either once produced a NaN cell, converted to an integer (UB; found by the fuzzer).
  const double huge = 0.95 * std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  for(const std::vector<Point>& points :
      {std::vector<Point>{{-huge, 0., 0.}, {huge, 0., 0.}, {0., 0., 0.}, {1., 0., 0.}, {0., huge, -huge}},
       std::vector<Point>{{0., 0., 0.}, {tiny, 0., 0.}, {2. * tiny, 0., 0.}, {0., 3. * tiny, 0.}, {0., 0., 0.}}}) {
    const auto order = psx::internal::spatial_order<CGAL::Sequential_tag>(points);
    std::vector<std::uint32_t> sorted_indices = order;
    std::sort(sorted_indices.begin(), sorted_indices.end());
    for(std::size_t i = 0; i < points.size(); ++i)
      REQUIRE(sorted_indices[i] == i);
    const psx::Kd_tree_search<Kernel> search(points);
    for(std::size_t i = 0; i < points.size(); ++i) {
      std::vector<psx::Neighbor> found;
      search.k_nearest(i, 2, found);
      const auto expected = brute_force_sorted(points, i);
      REQUIRE(found.size() == 2);
      CHECK(found[0].squared_distance == expected[0].squared_distance);
      CHECK(found[1].squared_distance == expected[1].squared_distance);
    }
  }
}

namespace {
// A back end that lacks one member of the concept: the queries by position.
struct Search_without_positions
{
  std::vector<psx::Neighbor> none;
  std::vector<std::uint32_t> order;
  std::size_t size() const { return 0; }
  Kernel::Point_3 point(std::size_t) const { return Kernel::Point_3(0., 0., 0.); }
  const std::vector<std::uint32_t>& spatial_order() const { return order; }
  Kernel::Point_3 point_in_spatial_order(std::size_t) const { return Kernel::Point_3(0., 0., 0.); }
  void k_nearest(std::size_t, std::size_t, std::vector<psx::Neighbor>&) const {}
  void k_nearest_in_spatial_order(std::size_t, std::size_t, std::vector<psx::Neighbor>&) const {}
  void within_radius(std::size_t, double, std::vector<psx::Neighbor>&) const {}
};
// The same with every member: a model.
struct Complete_search : Search_without_positions
{
  void within_radius_in_spatial_order(std::size_t, double, std::vector<psx::Neighbor>&) const {}
};
} // namespace

TEST_CASE("is_neighbor_search checks every member of the NeighborSearch concept", "[neighborhoods]")
{
  STATIC_REQUIRE(psx::is_neighbor_search_v<psx::Kd_tree_search<Kernel>>);
  STATIC_REQUIRE(psx::is_neighbor_search_v<psx::Grid_search<Kernel>>);
  STATIC_REQUIRE(psx::is_neighbor_search_v<Complete_search>);
  STATIC_REQUIRE_FALSE(psx::is_neighbor_search_v<Search_without_positions>);
  STATIC_REQUIRE_FALSE(psx::is_neighbor_search_v<std::vector<Kernel::Point_3>>);
  // A model runs through the layer: no point, so no neighborhood.
  const Complete_search empty;
  CHECK(psx::compute_neighborhoods<CGAL::Sequential_tag>(empty, psx::Neighborhood::k_nearest(4)).size() == 0);
}
