// The neighborhood grid (thesis ch. 3): the four building algorithms end in stable states,
// Theorem 4 by enumeration, the energy (3.4), the diagonal point set and standard Young
// tableaux, the unique stable states of Table 3.2, the extremal constructions of §3.6.1 and
// §3.6.2, the keyed direct build, Parallel_tag, queries and the input contract.
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Catch::Matchers::Contains;

namespace {

template <int D>
std::vector<std::array<double, D>> random_points(std::size_t n, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::vector<std::array<double, D>> points(n);
  for(auto& p : points)
    for(double& x : p)
      x = unit(random);
  return points;
}

const std::vector<psx::Grid_build> all_methods{psx::Grid_build::direct, psx::Grid_build::iterative_sort,
                                               psx::Grid_build::odd_even_steps,
                                               psx::Grid_build::largest_gain_exchange};

// The restricted point set of §3.2.1: point i is (i, sigma[i]).
std::vector<std::array<double, 2>> restricted(const std::vector<int>& sigma)
{
  std::vector<std::array<double, 2>> points;
  for(std::size_t i = 0; i < sigma.size(); ++i)
    points.push_back({double(i), double(sigma[i])});
  return points;
}

// Counts the stable placements of the grid's points, up to `limit`, by filling the cells in
// order under the two conditions of Definition 3 that involve the cells already filled (the
// left and the lower neighbor), with the grid's own order (3.3); the placements found are
// appended to `found`.
std::size_t count_stable_placements(const psx::Neighborhood_grid<2>& grid, std::size_t limit,
                                    std::vector<std::vector<std::uint32_t>>& found)
{
  const std::size_t n = grid.side(), cells = grid.number_of_cells();
  // A point in column c_0 has c_0 points before it in its row, so its rank along axis 0 is at
  // least c_0 and at most N - n + c_0; the same along axis 1. This prunes most branches.
  std::array<std::vector<std::size_t>, 2> rank;
  for(int axis = 0; axis < 2; ++axis) {
    std::vector<std::uint32_t> order(cells);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return grid.precedes(axis, a, b); });
    rank[std::size_t(axis)].resize(cells);
    for(std::size_t r = 0; r < cells; ++r)
      rank[std::size_t(axis)][order[r]] = r;
  }
  const auto fits = [&](std::uint32_t p, std::size_t c) {
    const std::size_t column = c % n, row = c / n;
    return rank[0][p] >= column && rank[0][p] <= cells - n + column && rank[1][p] >= row &&
           rank[1][p] <= cells - n + row;
  };
  std::vector<std::uint32_t> placement(cells);
  std::vector<char> used(cells, 0);
  std::size_t count = 0;
  const std::function<void(std::size_t)> fill = [&](std::size_t c) {
    if(count >= limit)
      return;
    if(c == cells) {
      ++count;
      found.push_back(placement);
      return;
    }
    for(std::uint32_t p = 0; p < cells; ++p)
      if(!used[p] && fits(p, c) && (c % n == 0 || grid.precedes(0, placement[c - 1], p)) &&
         (c < n || grid.precedes(1, placement[c - n], p))) {
        used[p] = 1;
        placement[c] = p;
        fill(c + 1);
        used[p] = 0;
      }
  };
  fill(0);
  return count;
}

} // namespace

TEST_CASE("Grid: every building algorithm ends in a stable state, in 2 and 3 dimensions, with auxiliary cells",
          "[grid]")
{
  for(const psx::Grid_build method : all_methods)
    for(unsigned seed = 0; seed < 3; ++seed) {
      psx::Neighborhood_grid<2> plane(random_points<2>(1000, seed)); // n = 32: 24 auxiliary cells
      REQUIRE(plane.side() == 32);
      plane.place_randomly(seed + 10);
      plane.build(method);
      CHECK(plane.is_stable());
      psx::Neighborhood_grid<3> space(random_points<3>(500, seed)); // n = 8: 12 auxiliary cells
      REQUIRE(space.side() == 8);
      space.place_randomly(seed + 20);
      space.build(method);
      CHECK(space.is_stable());
      // Every point is in the cell it is listed in, and no query returns an auxiliary point.
      for(std::size_t i = 0; i < space.size(); ++i) {
        CHECK(space.point_in(space.cell_of(i)) == i);
        for(std::uint32_t q : space.ring(i, 1))
          CHECK(q < space.size());
      }
    }
}

TEST_CASE("Grid: the energy (3.4) grows strictly with every step of (b), (c) and (d)", "[grid]")
{
  for(const psx::Grid_build method :
      {psx::Grid_build::iterative_sort, psx::Grid_build::odd_even_steps, psx::Grid_build::largest_gain_exchange}) {
    psx::Neighborhood_grid<2> grid(random_points<2>(400, 5)); // distinct coordinates
    grid.place_randomly(6);
    double last = grid.energy();
    std::size_t steps = 0, increases = 0;
    grid.build(method, [&] {
      const double e = grid.energy();
      ++steps;
      if(e > last)
        ++increases;
      last = e;
    });
    CHECK(steps > 0);
    CHECK(increases == steps);
    CHECK(grid.is_stable());
  }
}

TEST_CASE("Grid: Theorem 4 for n = 2 by exhaustive enumeration", "[grid]")
{
  // All (4!)^2 = 576 fillings: 24 restricted point sets in all 24 placements.
  std::vector<int> sigma{0, 1, 2, 3};
  std::size_t stable = 0;
  std::vector<std::size_t> stable_sets_per_placement(24, 0);
  do {
    psx::Neighborhood_grid<2> grid(restricted(sigma));
    std::vector<std::uint32_t> cells{0, 1, 2, 3};
    std::size_t placement = 0;
    do {
      grid.set_placement(cells);
      if(grid.is_stable()) {
        ++stable;
        ++stable_sets_per_placement[placement];
      }
      ++placement;
    } while(std::next_permutation(cells.begin(), cells.end()));
  } while(std::next_permutation(sigma.begin(), sigma.end()));
  CHECK(stable == 36); // ((4!)/(2!)^2)^2
  // Item 3: a placement whose x-values are row-sorted (6 of 24) is stable for 4!/(2!)^2 = 6
  // point sets, any other for none.
  std::vector<std::uint32_t> cells{0, 1, 2, 3};
  std::size_t placement = 0, row_sorted = 0;
  do {
    // Point i has x = i; cell c is in row c / 2: row-sorted when each row's x grow with c.
    std::vector<std::uint32_t> x_in(4);
    for(std::uint32_t c = 0; c < 4; ++c)
      x_in[c] = cells[c];
    const bool sorted = x_in[0] < x_in[1] && x_in[2] < x_in[3];
    row_sorted += sorted;
    CHECK(stable_sets_per_placement[placement] == (sorted ? 6u : 0u));
    ++placement;
  } while(std::next_permutation(cells.begin(), cells.end()));
  CHECK(row_sorted == 6);
}

TEST_CASE("Grid: Theorem 4 for n = 3: 1,680 row-sorted placements, each stable for 1,680 point sets", "[grid]")
{
  // Placements of the x-values 0..8 with every row increasing: 9!/(3!)^3.
  std::vector<std::uint32_t> cells(9);
  std::iota(cells.begin(), cells.end(), 0u);
  std::vector<std::vector<std::uint32_t>> row_sorted;
  do {
    bool sorted = true;
    for(std::size_t row = 0; row < 3 && sorted; ++row)
      sorted = cells[3 * row] < cells[3 * row + 1] && cells[3 * row + 1] < cells[3 * row + 2];
    if(sorted)
      row_sorted.push_back(cells);
  } while(std::next_permutation(cells.begin(), cells.end()));
  REQUIRE(row_sorted.size() == 1680);
  // For three of them, all 9! restricted point sets: exactly 1,680 make each stable, so the
  // stable fillings number 1,680 x 1,680 = 2,822,400 = ((9!)/(3!)^3)^2.
  for(const std::size_t pick : {std::size_t(0), std::size_t(777), std::size_t(1679)}) {
    std::vector<int> sigma(9);
    std::iota(sigma.begin(), sigma.end(), 0);
    std::size_t stable = 0;
    psx::Neighborhood_grid<2> grid(restricted(sigma));
    grid.set_placement(row_sorted[pick]);
    do {
      grid.update_points(restricted(sigma));
      stable += grid.is_stable();
    } while(std::next_permutation(sigma.begin(), sigma.end()));
    CHECK(stable == 1680);
  }
}

TEST_CASE("Grid: the stable states of the diagonal point set are the standard Young tableaux", "[grid]")
{
  // Points (i, i): a placement is stable iff the indices grow along rows and columns, a
  // standard Young tableau of the n x n square; hook-length formula: 2, 42, 24,024.
  const auto diagonal = [](std::size_t n) {
    std::vector<std::array<double, 2>> points;
    for(std::size_t i = 0; i < n * n; ++i)
      points.push_back({double(i), double(i)});
    return points;
  };
  for(const auto& [n, expected] : {std::pair<std::size_t, std::size_t>{2, 2}, {3, 42}}) {
    psx::Neighborhood_grid<2> grid(diagonal(n));
    std::vector<std::uint32_t> cells(n * n);
    std::iota(cells.begin(), cells.end(), 0u);
    std::size_t stable = 0;
    do {
      grid.set_placement(cells);
      stable += grid.is_stable();
    } while(std::next_permutation(cells.begin(), cells.end()));
    CHECK(stable == expected);
  }
  // n = 4: 16! placements are too many; enumerate the tableaux by filling 0, 1, ... into cells
  // whose left and lower neighbors are filled, and check each with the grid.
  const std::size_t n = 4;
  psx::Neighborhood_grid<2> grid(diagonal(n));
  std::vector<std::uint32_t> cells(n * n, 0);
  std::vector<std::size_t> filled_in_row(n, 0); // a tableau fills each row from the left
  std::size_t tableaux = 0, stable = 0;
  std::function<void(std::uint32_t)> fill = [&](std::uint32_t value) {
    if(value == n * n) {
      ++tableaux;
      grid.set_placement(cells);
      stable += grid.is_stable();
      return;
    }
    for(std::size_t row = 0; row < n; ++row) {
      const std::size_t column = filled_in_row[row];
      if(column < n && (row == 0 || filled_in_row[row - 1] > column)) {
        cells[row * n + column] = value;
        ++filled_in_row[row];
        fill(value + 1);
        --filled_in_row[row];
      }
    }
  };
  fill(0);
  CHECK(tableaux == 24024);
  CHECK(stable == 24024);
}

TEST_CASE("Grid: the construction of §3.6.2 is stable and no point has its nearest neighbor in its one-ring",
          "[grid]")
{
  // n = 4: p_ij = (i, j), q_ij = (i + n, j + 0.5), r_ij = (i + 0.5, j + n), s_ij = (i + n + 0.5,
  // j + n + 0.5), i, j < n/2, placed as the thesis's matrix: row 2j holds p_0j r_0j p_1j r_1j,
  // row 2j + 1 holds q_0j s_0j q_1j s_1j.
  const std::size_t n = 4, h = n / 2;
  std::vector<std::array<double, 2>> points;
  std::vector<std::uint32_t> cells(n * n);
  for(std::size_t j = 0; j < h; ++j)
    for(std::size_t i = 0; i < h; ++i) {
      const double x = double(i), y = double(j), m = double(n);
      const std::array<std::array<double, 2>, 4> four{{{x, y}, {x + 0.5, y + m}, {x + m, y + 0.5}, {x + m + 0.5, y + m + 0.5}}};
      const std::array<std::size_t, 4> cell_of_four{(2 * j) * n + 2 * i, (2 * j) * n + 2 * i + 1,
                                                     (2 * j + 1) * n + 2 * i, (2 * j + 1) * n + 2 * i + 1};
      for(int k = 0; k < 4; ++k) {
        cells[cell_of_four[std::size_t(k)]] = std::uint32_t(points.size());
        points.push_back(four[std::size_t(k)]);
      }
    }
  psx::Neighborhood_grid<2> grid(points);
  grid.set_placement(cells);
  CHECK(grid.is_stable());
  for(std::size_t a = 0; a < grid.size(); ++a) {
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t b = 0; b < grid.size(); ++b)
      if(b != a)
        nearest = std::min(nearest, grid.squared_distance(a, b));
    for(std::uint32_t b : grid.ring(a, 1))
      CHECK(grid.squared_distance(a, b) > nearest);
  }
}

TEST_CASE("Grid: approximate k nearest neighbors come from the ring, nearest first", "[grid]")
{
  psx::Neighborhood_grid<2> grid(random_points<2>(1764, 3)); // the set-up of Fig. 3.17
  grid.build(psx::Grid_build::direct);
  REQUIRE(grid.is_stable());
  std::size_t found_nearest = 0;
  for(std::size_t i = 0; i < grid.size(); ++i) {
    const auto ring = grid.ring(i, 1);
    CHECK(ring.size() <= 8);
    const auto knn = grid.approximate_k_nearest(i, 4, 1);
    CHECK(knn.size() == std::min<std::size_t>(4, ring.size()));
    for(std::size_t k = 1; k < knn.size(); ++k)
      CHECK(knn[k - 1].second <= knn[k].second);
    for(const auto& [q, d] : knn) {
      CHECK(std::find(ring.begin(), ring.end(), q) != ring.end());
      CHECK(d == grid.squared_distance(i, q));
    }
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t b = 0; b < grid.size(); ++b)
      if(b != i)
        nearest = std::min(nearest, grid.squared_distance(i, b));
    found_nearest += !knn.empty() && knn[0].second == nearest;
  }
  // The direct build finds it for about 73 % of the points (the example prints 73.1 % on
  // another such set; (b)-(d) reach 86-89 %).
  CHECK(double(found_nearest) / double(grid.size()) > 0.7);
}

TEST_CASE("Grid: restabilizing after a small motion from the previous placement", "[grid]")
{
  auto points = random_points<2>(2500, 8);
  psx::Neighborhood_grid<2> grid(points);
  grid.build(psx::Grid_build::direct);
  std::mt19937_64 random(9);
  std::normal_distribution<double> jitter(0., 0.002); // 0.1 of the spacing 1/50
  for(auto& p : points)
    for(double& x : p)
      x += jitter(random);
  grid.update_points(points);
  const std::size_t rounds = grid.build(psx::Grid_build::odd_even_steps);
  CHECK(grid.is_stable());
  psx::Neighborhood_grid<2> fresh(points);
  fresh.place_randomly(4);
  const std::size_t rounds_from_random = fresh.build(psx::Grid_build::odd_even_steps);
  INFO(rounds << " rounds from the previous placement, " << rounds_from_random << " from a random one");
  CHECK(2 * rounds < rounds_from_random); // measured: 8 against 29
}

TEST_CASE("Grid: bad input", "[grid]")
{
  using Grid = psx::Neighborhood_grid<2>;
  CHECK_THROWS_WITH(Grid(std::vector<std::array<double, 2>>{}), Contains("points"));
  CHECK_THROWS_WITH(Grid(std::vector<std::array<double, 2>>{{0., 0.}}), Contains("points"));
  CHECK_THROWS_WITH(Grid(std::vector<std::array<double, 2>>{{0., 0.}, {std::nan(""), 1.}}), Contains("points"));
  CHECK_THROWS_WITH(Grid(std::vector<std::vector<double>>{{0., 0.}, {1., 2., 3.}}), Contains("points"));
  Grid grid(std::vector<std::array<double, 2>>{{0., 0.}, {1., 1.}, {2., 0.}});
  CHECK_THROWS_WITH(grid.set_placement({0, 1, 2}), Contains("cells"));       // 4 cells
  CHECK_THROWS_WITH(grid.set_placement({0, 1, 2, 2}), Contains("cells"));    // not a permutation
  CHECK_THROWS_WITH(grid.update_points({{0., 0.}}), Contains("points"));     // wrong count
  const std::vector<std::array<double, 2>> before{grid.point(0), grid.point(1), grid.point(2)};
  CHECK_THROWS_WITH(grid.update_points({{0., 0.}, {1., INFINITY}, {2., 0.}}), Contains("points"));
  CHECK(grid.point(1) == before[1]); // left unchanged
  // Equal points are ordered by index and still give a stable grid.
  Grid equal(std::vector<std::array<double, 2>>(10, {0.5, 0.5}));
  equal.place_randomly(1);
  equal.build(psx::Grid_build::odd_even_steps);
  CHECK(equal.is_stable());
}

TEST_CASE("Grid_search: the grid as a back end of the neighborhood layer", "[grid]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> points;
  for(const auto& p : random_points<3>(4096, 11)) // a 16^3 grid
    points.emplace_back(p[0], p[1], p[2]);
  const psx::Grid_search<Kernel> grid(points);
  const psx::Kd_tree_search<Kernel> exact(points);
  REQUIRE(grid.grid().is_stable());
  // The spatial order lists every point once, and positions agree with it.
  std::vector<std::uint32_t> sorted = grid.spatial_order();
  std::sort(sorted.begin(), sorted.end());
  for(std::uint32_t i = 0; i < sorted.size(); ++i)
    CHECK(sorted[i] == i);
  const psx::Neighborhoods approximate = psx::compute_neighborhoods<CGAL::Sequential_tag>(grid, psx::Neighborhood::k_nearest(8));
  const psx::Neighborhoods reference = psx::compute_neighborhoods<CGAL::Sequential_tag>(exact, psx::Neighborhood::k_nearest(8));
  std::size_t shared = 0;
  for(std::size_t i = 0; i < points.size(); ++i) {
    const auto a = approximate.neighbors(i), b = reference.neighbors(i);
    REQUIRE(a.size() == 8);
    for(std::size_t j = 1; j < a.size(); ++j)
      CHECK(a.squared_distance(j - 1) <= a.squared_distance(j));
    for(std::uint32_t q : a) {
      CHECK(q != i);
      shared += std::find(b.begin(), b.end(), q) != b.end();
    }
  }
  // recall@8 of the one-ring: the grid misses many true neighbors in 3D, but finds some.
  const double recall = double(shared) / double(8 * points.size());
  INFO("recall@8 " << recall);
  CHECK(recall > 0.3);
  CHECK(recall < 1.);
  // A ring that holds fewer than k points grows: 30 neighbors of a corner point.
  std::vector<psx::Neighbor> many;
  grid.k_nearest(grid.grid().point_in(0), 30, many);
  CHECK(many.size() == 30);
  CHECK_THROWS_WITH(psx::Grid_search<Kernel>(points, 0), Contains("ring"));
}

TEST_CASE("Grid_search: PCA normals of a sphere from grid neighborhoods", "[grid]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_set = CGAL::Point_set_3<Kernel::Point_3>;
  const auto sphere = psx::generate_sphere(8000, 1., 3);
  Point_set points;
  points.add_normal_map();
  for(const auto& p : sphere.points)
    points.insert(p);
  const auto mean_angle = [&] {
    double sum = 0.;
    for(std::size_t i = 0; i < points.size(); ++i) {
      const double c = std::abs(points.normal(i) * sphere.normals[i]) / std::sqrt(points.normal(i).squared_length());
      sum += std::acos(std::min(1., c));
    }
    return sum / double(points.size());
  };
  const psx::Grid_search<Kernel> grid(sphere.points);
  REQUIRE(psx::estimate_pca_normals<CGAL::Sequential_tag>(points, grid, 10, psx::parameters::normal_map(points.normal_map())));
  const double from_grid = mean_angle();
  REQUIRE(psx::estimate_pca_normals<CGAL::Sequential_tag>(points, 10, psx::parameters::normal_map(points.normal_map())));
  const double from_tree = mean_angle();
  INFO("mean angle to the exact normals: " << from_grid << " rad from the grid, " << from_tree << " from the k-d tree");
  // The grid's 10 nearest of the one-ring are not the true 10 nearest, but most lie on the
  // sphere nearby (measured: 0.075 rad on average; a few points whose ring holds a line of
  // points get normals far off).
  CHECK(from_grid < 0.1);
  CHECK(from_grid > from_tree);
  CHECK_THROWS_WITH(psx::estimate_pca_normals<CGAL::Sequential_tag>(
                      points, psx::Grid_search<Kernel>(std::vector<Kernel::Point_3>(sphere.points.begin(), sphere.points.begin() + 10)), 10,
                      psx::parameters::normal_map(points.normal_map())),
                    Contains("search"));
}

TEST_CASE("Grid: the direct build's keyed sorts give exactly the order (3.3), ties and extreme ranges included",
          "[grid]")
{
  // 70,000 points (long ranges take the counting pass) on a lattice of 20 values per axis, so
  // keys and coordinates tie everywhere, plus a few points far out that squeeze all others
  // into key 0 of their axis.
  std::mt19937_64 random(3);
  std::vector<std::array<double, 3>> points(70000);
  for(auto& p : points)
    for(double& x : p)
      x = double(random() % 20);
  points[5] = {1e300, -1e300, 0.};
  points[77] = {-1e300, 1e-300, 1e300};
  // Differences beyond the largest double (found by the fuzzer: the key was once NaN).
  points[901] = {1.7e308, 1.7e308, -1.7e308};
  points[902] = {-1.7e308, -1.7e308, 1.7e308};
  psx::Neighborhood_grid<3> grid(points);
  grid.build(psx::Grid_build::direct);
  REQUIRE(grid.is_stable());
  // The reference: Theorem 3 by std::sort with the grid's own order, entry e to its cell.
  std::vector<std::uint32_t> order(grid.number_of_cells());
  std::iota(order.begin(), order.end(), 0u);
  std::size_t slab = order.size();
  for(int l = 0; l < 3; ++l) {
    for(std::size_t begin = 0; begin < order.size(); begin += slab)
      std::sort(order.begin() + std::ptrdiff_t(begin), order.begin() + std::ptrdiff_t(begin + slab),
                [&](std::uint32_t a, std::uint32_t b) { return grid.precedes(l, a, b); });
    slab /= grid.side();
  }
  const std::size_t n = grid.side();
  std::size_t mismatches = 0;
  for(std::size_t e = 0; e < order.size(); ++e) {
    const std::size_t c = (e / (n * n)) + n * ((e / n) % n) + n * n * (e % n);
    mismatches += grid.point_in(c) != order[e];
  }
  CHECK(mismatches == 0);
}

TEST_CASE("Grid: Parallel_tag builds the same grid as Sequential_tag", "[grid]")
{
  const auto points = random_points<3>(30000, 8);
  for(const psx::Grid_build method : {psx::Grid_build::direct, psx::Grid_build::iterative_sort}) {
    psx::Neighborhood_grid<3> sequential(points), parallel(points);
    sequential.place_randomly(4);
    parallel.place_randomly(4);
    const std::size_t work = sequential.build(method);
    CHECK(parallel.build<CGAL::Parallel_tag>(method) == work);
    REQUIRE(parallel.is_stable());
    std::size_t differ = 0;
    for(std::size_t c = 0; c < sequential.number_of_cells(); ++c)
      differ += sequential.point_in(c) != parallel.point_in(c);
    CHECK(differ == 0);
    // Without its work space the grid builds as well: a stable grid takes one round of (b).
    parallel.release_work_space();
    CHECK(parallel.build(psx::Grid_build::iterative_sort) == 1);
    CHECK(parallel.is_stable());
  }
  psx::Neighborhood_grid<3> grid(points);
  CHECK_THROWS_WITH(grid.build<CGAL::Parallel_tag>(psx::Grid_build::iterative_sort, [] {}), Contains("after_step"));
}

TEST_CASE("Grid_search: queries by position in the spatial order equal queries by index", "[grid]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto arrays = random_points<3>(3000, 9);
  std::vector<Kernel::Point_3> points;
  for(const auto& a : arrays)
    points.emplace_back(a[0], a[1], a[2]);
  const psx::Grid_search<Kernel> search(points, 1, psx::Grid_build::direct, CGAL::Parallel_tag());
  REQUIRE(search.size() == points.size());
  std::vector<psx::Neighbor> by_index, by_position;
  for(std::size_t s = 0; s < search.size(); s += 7) {
    const std::uint32_t i = search.spatial_order()[s];
    CHECK(search.point_in_spatial_order(s) == points[i]);
    CHECK(search.point(i) == points[i]);
    search.k_nearest(i, 12, by_index);
    search.k_nearest_in_spatial_order(s, 12, by_position);
    REQUIRE(by_index.size() == 12);
    REQUIRE(by_position.size() == 12);
    for(std::size_t j = 0; j < 12; ++j) {
      CHECK(by_index[j].index == by_position[j].index);
      CHECK(search.spatial_order()[by_index[j].position] == by_index[j].index);
      CHECK(by_index[j].squared_distance == CGAL::squared_distance(points[i], points[by_index[j].index]));
    }
  }
}

TEST_CASE("Grid: restricted point sets with a unique stable state (§3.3.3, Table 3.2)", "[grid]")
{
  // Table 3.2: 12 for n = 2, 966 for n = 3, none from n = 4 on. (n = 1 is a single point,
  // which the grid refuses.) Every placement the search finds is checked by is_stable().
  for(const std::size_t n : {std::size_t(2), std::size_t(3)}) {
    std::vector<int> sigma(n * n);
    std::iota(sigma.begin(), sigma.end(), 0);
    std::size_t unique = 0, sets = 0, checked = 0;
    do {
      psx::Neighborhood_grid<2> grid(restricted(sigma));
      std::vector<std::vector<std::uint32_t>> found;
      const std::size_t states = count_stable_placements(grid, 2, found);
      REQUIRE(states >= 1); // Theorem 3: every set has a stable state
      unique += states == 1;
      ++sets;
      if(states == 1 || sets % 97 == 0)
        for(const auto& placement : found) {
          grid.set_placement(placement);
          CHECK(grid.is_stable());
          ++checked;
        }
    } while(std::next_permutation(sigma.begin(), sigma.end()));
    INFO("n = " << n << ": " << sets << " restricted sets, " << checked << " placements checked");
    CHECK(unique == (n == 2 ? 12u : 966u));
  }
  // n = 4: none of 1,000 random restricted sets has exactly one stable state.
  std::mt19937_64 random(17);
  std::vector<int> sigma(16);
  std::iota(sigma.begin(), sigma.end(), 0);
  std::size_t unique = 0;
  for(int trial = 0; trial < 1000; ++trial) {
    std::shuffle(sigma.begin(), sigma.end(), random);
    const psx::Neighborhood_grid<2> grid(restricted(sigma));
    std::vector<std::vector<std::uint32_t>> found;
    unique += count_stable_placements(grid, 2, found) == 1;
  }
  CHECK(unique == 0);
}

TEST_CASE("Grid: the construction of §3.6.1 puts two nearest neighbors in opposite corners", "[grid]")
{
  // p = (0, 0), q = (1, 1), p_i = (0, a + i/n), q_i = (1, -2 - i/n), r_ij = (1 - 1/i, a + j/n),
  // placed as the thesis's matrix: row k holds p_k (p_0 = p), r_2,k+1 .. r_n-1,k+1, then
  // q_n-1-k, and q in the top right corner. The thesis has a = 2; then from n = 4 on
  // r_n-1,1 is closer to q than p is ((1/(n-1))^2 + (1 + 1/n)^2 < 2), and only p's nearest
  // neighbor is q. With a = 3 every r and p_i is farther than 2 from q, and p and q are each
  // other's nearest neighbors for every n.
  for(const double a : {2., 3.})
    for(std::size_t n = 2; n <= 7; ++n) {
      std::vector<std::array<double, 2>> points;
      std::vector<std::uint32_t> cells(n * n);
      const auto place = [&](std::size_t column, std::size_t row, std::array<double, 2> point) {
        cells[row * n + column] = std::uint32_t(points.size());
        points.push_back(point);
      };
      const double m = double(n);
      for(std::size_t k = 0; k < n; ++k) {
        place(0, k, {0., k == 0 ? 0. : a + double(k) / m});
        for(std::size_t i = 2; i <= n - 1; ++i)
          place(i - 1, k, {1. - 1. / double(i), a + double(k + 1) / m});
        place(n - 1, k, k + 1 == n ? std::array<double, 2>{1., 1.} : std::array<double, 2>{1., -2. - double(n - 1 - k) / m});
      }
      psx::Neighborhood_grid<2> grid(points);
      grid.set_placement(cells);
      CHECK(grid.is_stable());
      const std::uint32_t p = cells[0], q = cells[n * n - 1];
      const auto nearest_of = [&](std::uint32_t x) {
        std::uint32_t best = x == 0 ? 1 : 0;
        for(std::uint32_t y = 0; y < grid.size(); ++y)
          if(y != x && grid.squared_distance(x, y) < grid.squared_distance(x, best))
            best = y;
        return best;
      };
      INFO("a = " << a << ", n = " << n);
      CHECK(nearest_of(p) == q);
      CHECK(nearest_of(q) == (a == 3. || n <= 3 ? p : cells[n - 2])); // cells[n - 2]: r_n-1,1
      // Opposite corners: only the n-ring (all cells) reaches from p to q.
      const auto ring = grid.ring(p, n - 2);
      CHECK(std::find(ring.begin(), ring.end(), q) == ring.end());
    }
}

TEST_CASE("Grid_search: shape-aware neighborhood sizes run on grid neighborhoods", "[grid]")
{
  // The back end serves any algorithm that takes a search: here the size selection of §1.4 on
  // a sphere with exact normals. Grid neighbors are farther than the true ones, so the chosen
  // neighborhoods are a little less regular: E^dim grows by a few percent.
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto sphere = psx::generate_sphere(4000, 1., 5);
  const psx::Grid_search<Kernel> grid(sphere.points);
  const psx::Kd_tree_search<Kernel> tree(sphere.points);
  const auto np = psx::parameters::k_min(6).k_max(30);
  const auto from_grid = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(grid, sphere.normals, np);
  const auto from_tree = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(tree, sphere.normals, np);
  CHECK(from_grid.failed_points.empty());
  REQUIRE(from_grid.k_dim.size() == sphere.points.size());
  for(std::size_t i = 0; i < sphere.points.size(); ++i) {
    CHECK(from_grid.k_dim[i] >= 6);
    CHECK(from_grid.k_dim[i] <= 30);
  }
  const double grid_mean = from_grid.e_dim_statistics().mean, tree_mean = from_tree.e_dim_statistics().mean;
  INFO("mean E_dim: " << grid_mean << " from the grid, " << tree_mean << " from the k-d tree");
  CHECK(grid_mean > tree_mean);
  CHECK(grid_mean < 1.25 * tree_mean); // measured: 0.350 against 0.340
}

TEST_CASE("Grid: after a point moves beyond the old largest coordinates, (d) still raises the energy at every step",
          "[grid]")
{
  // 10 points in a 4 x 4 grid: 6 auxiliary cells. Their coordinates in (3.4) follow the moved
  // points (largest coordinates plus 1), so no exchange moves a point past an auxiliary one.
  std::vector<std::array<double, 2>> points;
  for(int i = 0; i < 10; ++i)
    points.push_back({double(i % 4), double(i / 4)});
  psx::Neighborhood_grid<2> grid(points);
  grid.build(psx::Grid_build::direct);
  points[0] = {100., 100.};
  grid.update_points(points);
  double last = grid.energy();
  std::size_t not_raising = 0;
  grid.build(psx::Grid_build::largest_gain_exchange, [&] {
    not_raising += !(grid.energy() > last);
    last = grid.energy();
  });
  CHECK(not_raising == 0);
  CHECK(grid.is_stable());
}

TEST_CASE("Grid_search::within_radius: the ring's points within the radius, against brute force", "[grid]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> points;
  for(const auto& p : random_points<3>(1728, 5)) // a 12^3 grid
    points.emplace_back(p[0], p[1], p[2]);
  const double radius = 0.12; // about 1.4 cells: the one-ring misses some, the two-ring fewer
  for(std::size_t ring : {std::size_t(1), std::size_t(2)}) {
    const psx::Grid_search<Kernel> search(points, ring);
    const auto& grid = search.grid();
    std::vector<psx::Neighbor> found, by_position;
    std::size_t missed = 0;
    for(std::size_t i = 0; i < points.size(); ++i) {
      search.within_radius(i, radius, found);
      // The oracle: every other point within the radius whose cell is within `ring` of i's on
      // every axis, by brute force over all points.
      std::vector<std::uint32_t> expected;
      const auto center = grid.cell_coordinates(grid.cell_of(i));
      for(std::size_t j = 0; j < points.size(); ++j) {
        if(j == i || CGAL::squared_distance(points[i], points[j]) > radius * radius)
          continue;
        const auto cell = grid.cell_coordinates(grid.cell_of(j));
        bool in_ring = true;
        for(int axis = 0; axis < 3; ++axis)
          in_ring = in_ring && std::max(cell[axis], center[axis]) - std::min(cell[axis], center[axis]) <= ring;
        if(in_ring)
          expected.push_back(std::uint32_t(j));
        else
          ++missed;
      }
      std::vector<std::uint32_t> got;
      for(std::size_t j = 0; j < found.size(); ++j) {
        got.push_back(found[j].index);
        CHECK(found[j].squared_distance == CGAL::squared_distance(points[i], points[found[j].index]));
        if(j > 0)
          CHECK(found[j - 1].squared_distance <= found[j].squared_distance);
        CHECK(search.spatial_order()[found[j].position] == found[j].index);
      }
      std::sort(got.begin(), got.end());
      REQUIRE(got == expected);
    }
    // The same queries by position in the spatial order.
    for(std::size_t s = 0; s < points.size(); s += 97) {
      search.within_radius_in_spatial_order(s, radius, by_position);
      search.within_radius(search.spatial_order()[s], radius, found);
      REQUIRE(by_position.size() == found.size());
      for(std::size_t j = 0; j < found.size(); ++j)
        CHECK(by_position[j].index == found[j].index);
    }
    INFO("ring " << ring << ": " << missed << " neighbors within the radius lie beyond the ring");
    if(ring == 1)
      CHECK(missed > 0); // the radius reaches past the one-ring: the documented approximation
  }
}
