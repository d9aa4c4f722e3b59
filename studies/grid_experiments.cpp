// The grid experiments of grid_experiments.h.
#include "grid_experiments.h"

#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>

#include <CGAL/Point_set_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace psx_studies {
namespace grid {

using psx_benchmark::best_seconds_taking_turns;

namespace {

using Grid = psx::Neighborhood_grid<3>;
using Search = psx::Grid_search<Kernel>;

using Point_map = CGAL::Pointer_property_map<Point_3>::const_type;
using Base_traits = CGAL::Search_traits_3<Kernel>;
using Traits = CGAL::Search_traits_adapter<std::uint32_t, Point_map, Base_traits>;
using Distance = CGAL::Distance_adapter<std::uint32_t, Point_map, CGAL::Euclidean_distance<Base_traits>>;
using Knn = CGAL::Orthogonal_k_neighbor_search<Traits, Distance>;
using Tree = Knn::Tree;

// N points in random order: uniform in [0,1]^3, or uniform on the torus of radii 1 and 0.4 (by
// rejection on the area element (R + r cos v)).
std::vector<Grid::Point> make_input(const std::string& kind, std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::vector<Grid::Point> points;
  points.reserve(n);
  const double pi = 3.14159265358979323846, R = 1., r = 0.4;
  while(points.size() < n) {
    if(kind == "uniform") {
      points.push_back({unit(random), unit(random), unit(random)});
      continue;
    }
    const double u = 2. * pi * unit(random), v = 2. * pi * unit(random);
    if(unit(random) * (R + r) > R + r * std::cos(v))
      continue;
    points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
  }
  return points;
}

std::vector<Point_3> to_points(const std::vector<Grid::Point>& arrays)
{
  std::vector<Point_3> points;
  points.reserve(arrays.size());
  for(const auto& a : arrays)
    points.emplace_back(a[0], a[1], a[2]);
  return points;
}

// The tree of a user of CGAL who needs indices: Kd_tree over indices through
// Search_traits_adapter.
struct Kd_reference
{
  const std::vector<Point_3>& points;
  std::vector<std::uint32_t> keys;
  explicit Kd_reference(const std::vector<Point_3>& p) : points(p), keys(p.size())
  {
    std::iota(keys.begin(), keys.end(), 0u);
  }
  template <typename ConcurrencyTag>
  std::unique_ptr<Tree> build() const
  {
    const Point_map map = CGAL::make_property_map(points);
    auto tree = std::make_unique<Tree>(keys.begin(), keys.end(), Tree::Splitter(), Traits(map));
    tree->template build<ConcurrencyTag>();
    return tree;
  }
};

// Runs body(s) for s in [0, n), on one thread or on TBB's.
template <typename Body>
void for_all(std::size_t n, bool parallel, const Body& body)
{
  if(!parallel) {
    for(std::size_t s = 0; s < n; ++s)
      body(s);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for(std::size_t s = range.begin(); s != range.end(); ++s)
      body(s);
  });
}

// The exact k nearest other points of every point, queried in `order`: the s-th point's k
// neighbors at [s k, s k + k).
void exact_knn(const Tree& tree, const std::vector<Point_3>& points, const std::vector<std::uint32_t>& order,
                      std::size_t k, bool parallel, std::vector<std::uint32_t>& out)
{
  const Point_map map = CGAL::make_property_map(points);
  for_all(order.size(), parallel, [&](std::size_t s) {
    const std::uint32_t i = order[s];
    Knn search(tree, points[i], unsigned(k + 1), 0, true, Distance(map));
    std::size_t j = 0;
    for(auto it = search.begin(); it != search.end() && j < k; ++it)
      if(it->first != i)
        out[s * k + j++] = it->first;
  });
}

// The grid back end's approximate k nearest of every point from its ring, queried in its
// spatial (cell) order, laid out as exact_knn() lays them out for that order.
void grid_knn(const Search& search, std::size_t k, bool parallel, std::vector<std::uint32_t>& out)
{
  const auto query = [&](std::size_t s, std::vector<psx::Neighbor>& found) {
    search.k_nearest_in_spatial_order(s, k, found);
    for(std::size_t j = 0; j < k; ++j)
      out[s * k + j] = found[j].index;
  };
  if(!parallel) {
    std::vector<psx::Neighbor> found;
    for(std::size_t s = 0; s < search.size(); ++s)
      query(s, found);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, search.size(), 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<psx::Neighbor> found;
    for(std::size_t s = range.begin(); s != range.end(); ++s)
      query(s, found);
  });
}

// The fraction of the exact lists' entries that the approximate lists hold.
double recall(const std::vector<std::uint32_t>& exact, const std::vector<std::uint32_t>& approximate, std::size_t k)
{
  std::size_t found = 0;
  for(std::size_t i = 0; i * k < exact.size(); ++i)
    for(std::size_t j = 0; j < k; ++j)
      found += std::count(approximate.begin() + std::ptrdiff_t(i * k), approximate.begin() + std::ptrdiff_t(i * k + k),
                          exact[i * k + j]) > 0;
  return double(found) / double(exact.size());
}

struct Input_result
{
  std::string input;
  double kd_build[2], grid_build[2];           // [1 thread, 2 threads]
  double exact_seconds[2][2];                  // [k = 8, 16][threads]
  double ring_seconds[2][2][2], ring_recall[2][2]; // [k][ring 1, 2][threads], [k][ring]
  double kd_rebuild[2], restabilize[2], direct_rebuild[2];
  std::size_t restabilize_rounds = 0;
  double spacing = 0.;
};

Input_result run_input(const std::string& kind, std::size_t n, int repeats)
{
  Input_result result;
  result.input = kind;
  const std::vector<Grid::Point> arrays = make_input(kind, n, 7);
  const std::vector<Point_3> points = to_points(arrays);
  const Kd_reference kd(points);

  // The tree reads the caller's points through a property map; the grid takes its points by
  // value, and gets them moved in from copies made before the timing.
  std::vector<std::vector<Grid::Point>> copies(std::size_t(2 * repeats), arrays);
  const auto grid_build = [&copies](auto tag) {
    Grid g(std::move(copies.back()));
    copies.pop_back();
    g.build<decltype(tag)>(psx::Grid_build::direct);
  };
  auto timed = best_seconds_taking_turns(
    {[&] { kd.build<CGAL::Sequential_tag>(); }, [&] { kd.build<CGAL::Parallel_tag>(); },
     [&] { grid_build(CGAL::Sequential_tag()); }, [&] { grid_build(CGAL::Parallel_tag()); }},
    repeats);
  result.kd_build[0] = timed[0]; result.kd_build[1] = timed[1];
  result.grid_build[0] = timed[2]; result.grid_build[1] = timed[3];

  const Search ring_1(points, 1), ring_2(points, 2);
  const std::vector<std::uint32_t>& order = ring_1.spatial_order();
  const std::unique_ptr<Tree> tree_holder = kd.build<CGAL::Sequential_tag>();
  const Tree& tree = *tree_holder;
  const std::size_t ks[2] = {8, 16};
  for(int kk = 0; kk < 2; ++kk) {
    const std::size_t k = ks[kk];
    // Each contender writes its own output, allocated (and touched) before the timing.
    std::vector<std::vector<std::uint32_t>> lists(6, std::vector<std::uint32_t>(n * k, 0));
    const std::vector<std::uint32_t>&exact = lists[0], &ring1 = lists[2], &ring2 = lists[4];
    timed = best_seconds_taking_turns(
      {[&] { exact_knn(tree, points, order, k, false, lists[0]); }, [&] { exact_knn(tree, points, order, k, true, lists[1]); },
       [&] { grid_knn(ring_1, k, false, lists[2]); }, [&] { grid_knn(ring_1, k, true, lists[3]); },
       [&] { grid_knn(ring_2, k, false, lists[4]); }, [&] { grid_knn(ring_2, k, true, lists[5]); }},
      repeats);
    for(int t = 0; t < 2; ++t) {
      result.exact_seconds[kk][t] = timed[std::size_t(t)];
      result.ring_seconds[kk][0][t] = timed[std::size_t(2 + t)];
      result.ring_seconds[kk][1][t] = timed[std::size_t(4 + t)];
    }
    result.ring_recall[kk][0] = recall(exact, ring1, k);
    result.ring_recall[kk][1] = recall(exact, ring2, k);
    if(k == 8) { // ℓ: the mean distance to the exact nearest neighbor
      double sum = 0.;
      for(std::size_t i = 0; i < n; ++i)
        sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(points[order[i]], points[exact[i * k]])));
      result.spacing = sum / double(n);
    }
  }

  // The motion: σ = 0.1 ℓ per coordinate.
  std::mt19937_64 random(11);
  std::normal_distribution<double> gauss(0., 0.1 * result.spacing);
  const auto move = [&](std::vector<Grid::Point> points) {
    for(auto& p : points)
      for(double& x : p)
        x += gauss(random);
    return points;
  };
  const std::vector<Grid::Point> moved = move(arrays);
  const std::vector<Point_3> moved_points = to_points(moved);
  const Kd_reference kd_moved(moved_points);
  // Re-stabilization changes the grid, so every run starts from a copy of a stable one, made
  // outside the timing. That grid has run (b) once (one round, on its own stable placement), so
  // the copy holds the work space of (b), as the grid of a denoising loop does from its second
  // iteration on.
  Grid base(arrays);
  base.build(psx::Grid_build::direct);
  base.build(psx::Grid_build::iterative_sort);
  for(int t = 0; t < 2; ++t) {
    result.restabilize[t] = 1e300;
    for(int r = 0; r < repeats; ++r) {
      Grid copy = base;
      const auto start = std::chrono::steady_clock::now();
      copy.update_points(moved);
      result.restabilize_rounds = t == 0 ? copy.build(psx::Grid_build::iterative_sort)
                                         : copy.build<CGAL::Parallel_tag>(psx::Grid_build::iterative_sort);
      result.restabilize[t] = std::min(result.restabilize[t],
                                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  copies.assign(std::size_t(2 * repeats), moved);
  timed = best_seconds_taking_turns(
    {[&] { kd_moved.build<CGAL::Sequential_tag>(); }, [&] { kd_moved.build<CGAL::Parallel_tag>(); },
     [&] { grid_build(CGAL::Sequential_tag()); }, [&] { grid_build(CGAL::Parallel_tag()); }},
    repeats);
  result.kd_rebuild[0] = timed[0]; result.kd_rebuild[1] = timed[1];
  result.direct_rebuild[0] = timed[2]; result.direct_rebuild[1] = timed[3];
  return result;
}

} // namespace

// Runs both inputs, prints the table (or JSON, with the floors' four figures first); returns
// whether the floors are met.
bool run_benchmark(std::size_t n, bool json, int repeats, std::ostream& out)
{
  std::vector<Input_result> results;
  for(const char* kind : {"uniform", "torus"})
    results.push_back(run_input(kind, n, repeats));
  const Input_result& u = results.front();
  const double build_speedup = u.kd_build[0] / u.grid_build[0];
  const double query_speedup = u.exact_seconds[0][0] / u.ring_seconds[0][0][0];
  const double restabilize_speedup = u.kd_rebuild[0] / u.restabilize[0];
  out << std::setprecision(4);
  if(json) {
    out << "{\"points\": " << n << ", \"build_speedup_vs_kdtree\": " << build_speedup
        << ", \"query_speedup_vs_knn\": " << query_speedup << ", \"recall_at_8_ring1\": " << u.ring_recall[0][0]
        << ", \"restabilize_speedup_vs_rebuild\": " << restabilize_speedup << ", \"inputs\": [";
    for(std::size_t r = 0; r < results.size(); ++r) {
      const Input_result& x = results[r];
      out << (r ? ", " : "") << "{\"input\": \"" << x.input << "\", \"kd_build_s\": [" << x.kd_build[0] << ", "
          << x.kd_build[1] << "], \"grid_build_s\": [" << x.grid_build[0] << ", " << x.grid_build[1] << "]";
      for(int kk = 0; kk < 2; ++kk) {
        const int k = kk ? 16 : 8;
        out << ", \"exact_" << k << "nn_s\": [" << x.exact_seconds[kk][0] << ", " << x.exact_seconds[kk][1] << "]";
        for(int ring = 0; ring < 2; ++ring)
          out << ", \"ring" << ring + 1 << "_" << k << "nn_s\": [" << x.ring_seconds[kk][ring][0] << ", "
              << x.ring_seconds[kk][ring][1] << "], \"ring" << ring + 1 << "_recall_at_" << k
              << "\": " << x.ring_recall[kk][ring];
      }
      out << ", \"kd_rebuild_s\": [" << x.kd_rebuild[0] << ", " << x.kd_rebuild[1] << "], \"restabilize_s\": ["
          << x.restabilize[0] << ", " << x.restabilize[1] << "], \"restabilize_rounds\": " << x.restabilize_rounds
          << ", \"direct_rebuild_s\": [" << x.direct_rebuild[0] << ", " << x.direct_rebuild[1] << "]}";
    }
    out << "]}\n";
  }
  else {
    out << "Neighborhood grid against CGAL Kd_tree, " << n << " points, seconds (1 thread / 2 threads)\n\n"
        << "| input | operation | CGAL Kd_tree | grid | speed-up (1 / 2 threads) | recall |\n"
        << "|---|---|---|---|---|---|\n";
    const auto row = [&](const std::string& input, const std::string& what, const double* theirs,
                         const double* ours, const std::string& recall_text) {
      out << "| " << input << " | " << what << " | " << theirs[0] << " / " << theirs[1] << " | " << ours[0]
          << " / " << ours[1] << " | " << theirs[0] / ours[0] << " / " << theirs[1] / ours[1] << " | "
          << recall_text << " |\n";
    };
    for(const Input_result& x : results) {
      row(x.input, "build", x.kd_build, x.grid_build, "");
      for(int kk = 0; kk < 2; ++kk)
        for(int ring = 0; ring < 2; ++ring) {
          std::ostringstream what, r;
          what << (kk ? 16 : 8) << "-NN of all points, exact vs ring " << ring + 1;
          r << x.ring_recall[kk][ring];
          row(x.input, what.str(), x.exact_seconds[kk], x.ring_seconds[kk][ring], r.str());
        }
      std::ostringstream what;
      what << "after σ = 0.1 ℓ: kd rebuild vs (b) re-stabilization (" << x.restabilize_rounds << " rounds)";
      row(x.input, what.str(), x.kd_rebuild, x.restabilize, "");
      row(x.input, "after σ = 0.1 ℓ: kd rebuild vs direct grid rebuild", x.kd_rebuild, x.direct_rebuild, "");
    }
    out << "\nfloors (uniform, 1 thread): build " << build_speedup << " >= 3, one-ring 8-NN " << query_speedup
        << " >= 5, re-stabilization " << restabilize_speedup << " >= 5; recall@8 of the one-ring "
        << u.ring_recall[0][0] << "; floors "
        << (build_speedup >= 3. && query_speedup >= 5. && restabilize_speedup >= 5. ? "met" : "not all met") << "\n";
  }
  return build_speedup >= 3. && query_speedup >= 5. && restabilize_speedup >= 5.;
}


// ---------------------------------------------------------------------------------------------
// Figure 3.17: `sets` random sets of 42 x 42 = 1,764 points in [0,1]^2, `placements` random
// initial placements each, methods (a)-(d): the percentage of points whose 1st, 1st-2nd, ...,
// 1st-8th nearest neighbors all lie in their one-ring of 8 cells, and each method's mean time.


const char* method_name(int method)
{
  static const char* names[] = {"(a) direct, Theorem 3", "(b) Algorithm 3, sorting lines",
                                "(c) odd-even steps", "(d) largest energy gain"};
  return names[method];
}


// n uniform random points of the unit square.
std::vector<Grid_2D::Point> random_square(std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::vector<Grid_2D::Point> points(n);
  for(auto& p : points)
    p = {unit(random), unit(random)};
  return points;
}

Figure_3_17 figure_3_17(std::size_t sets, std::size_t placements, std::uint64_t seed)
{
  constexpr std::size_t side = 42, n = side * side, nearest = 8;
  Figure_3_17 result;
  result.sets = sets;
  result.placements = placements;
  result.points = n;
  std::array<std::array<std::size_t, 8>, Figure_3_17::methods> count{};
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::vector<std::uint8_t> in_ring(n);
  for(std::size_t set = 0; set < sets; ++set) {
    std::vector<Grid_2D::Point> points(n);
    for(auto& p : points)
      p = {unit(random), unit(random)};
    // The exact 8 nearest of every point, by brute force (ties have probability 0).
    std::vector<std::uint32_t> exact(n * nearest);
    {
      std::vector<std::pair<double, std::uint32_t>> all(n);
      for(std::size_t i = 0; i < n; ++i) {
        for(std::size_t j = 0; j < n; ++j) {
          const double dx = points[i][0] - points[j][0], dy = points[i][1] - points[j][1];
          all[j] = {j == i ? std::numeric_limits<double>::infinity() : dx * dx + dy * dy, std::uint32_t(j)};
        }
        std::partial_sort(all.begin(), all.begin() + nearest, all.end());
        for(std::size_t m = 0; m < nearest; ++m)
          exact[i * nearest + m] = all[m].second;
      }
    }
    const Grid_2D start(points);
    for(std::size_t placement = 0; placement < placements; ++placement) {
      const std::uint64_t placement_seed = random();
      for(int method = 0; method < Figure_3_17::methods; ++method) {
        Grid_2D grid = start;
        grid.place_randomly(placement_seed);
        const auto begin = std::chrono::steady_clock::now();
        result.work[std::size_t(method)] += double(grid.build(psx::Grid_build(method)));
        result.seconds[std::size_t(method)] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        for(std::size_t i = 0; i < n; ++i) {
          const auto ring = grid.ring(i, 1);
          for(std::uint32_t q : ring)
            in_ring[q] = 1;
          for(std::size_t m = 0; m < nearest && in_ring[exact[i * nearest + m]]; ++m)
            ++count[std::size_t(method)][m];
          for(std::uint32_t q : ring)
            in_ring[q] = 0;
        }
      }
    }
  }
  const double runs = double(sets * placements);
  for(int method = 0; method < Figure_3_17::methods; ++method) {
    for(std::size_t m = 0; m < nearest; ++m)
      result.percent[std::size_t(method)][m] = 100. * double(count[std::size_t(method)][m]) / (runs * double(n));
    result.seconds[std::size_t(method)] /= runs;
    result.work[std::size_t(method)] /= runs;
  }
  return result;
}

void print_figure_3_17(const Figure_3_17& f, bool json, std::ostream& out)
{
  out << std::setprecision(4);
  if(json) {
    out << "{\"sets\": " << f.sets << ", \"placements\": " << f.placements << ", \"points\": " << f.points
        << ", \"methods\": [";
    for(int method = 0; method < Figure_3_17::methods; ++method) {
      out << (method ? ", " : "") << "{\"method\": \"" << "abcd"[method] << "\", \"percent\": [";
      for(std::size_t m = 0; m < 8; ++m)
        out << (m ? ", " : "") << f.percent[std::size_t(method)][m];
      out << "], \"seconds\": " << f.seconds[std::size_t(method)] << ", \"work\": " << f.work[std::size_t(method)] << "}";
    }
    out << "]}\n";
    return;
  }
  out << "Figure 3.17: " << f.sets << " random sets of " << f.points << " points in [0,1]^2, " << f.placements
      << " random placements each. Percentage of points whose 1st..m-th nearest neighbors all lie in the one-ring.\n\n"
      << "| method | m = 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | ms per build | rounds or exchanges |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(int method = 0; method < Figure_3_17::methods; ++method) {
    out << "| " << method_name(method);
    for(std::size_t m = 0; m < 8; ++m)
      out << " | " << f.percent[std::size_t(method)][m];
    out << " | " << 1e3 * f.seconds[std::size_t(method)] << " | " << f.work[std::size_t(method)] << " |\n";
  }
  // The thesis's ordering: (d) best, (a) fastest and worst.
  const auto& p = f.percent;
  bool d_best = true, a_worst = true, a_fastest = true;
  for(int method = 0; method < 3; ++method)
    d_best = d_best && p[3][0] >= p[std::size_t(method)][0];
  for(int method = 1; method < 4; ++method) {
    a_worst = a_worst && p[0][0] <= p[std::size_t(method)][0];
    a_fastest = a_fastest && f.seconds[0] <= f.seconds[std::size_t(method)];
  }
  out << "\nthe thesis's ordering, on the 1st nearest neighbor: (d) best " << (d_best ? "holds" : "does not hold")
      << "; (a) worst " << (a_worst ? "holds" : "does not hold") << "; (a) fastest "
      << (a_fastest ? "holds" : "does not hold") << "\n";
}

// ---------------------------------------------------------------------------------------------
// Conjecture 2: rounds of the step-wise odd-even sort (c) until stable, for N = n^2 points in
// [0,1]^2: random points in random placements, and slow inputs: the placement that reverses
// both axes of a stable one (a stable grid rotated by 180 degrees, every line reversed), and
// for N <= 4096 the slowest placement a local search finds from it.


namespace {

// The slowest placement a local search finds for one point set: from the reversed stable
// placement, exchange two random cells and keep the exchange when (c) needs at least as many
// rounds; `steps` exchanges tried.
double slowest_by_search(const Grid_2D& start, std::size_t steps, std::mt19937_64& random)
{
  std::vector<std::uint32_t> cells(start.number_of_cells());
  for(std::size_t c = 0; c < cells.size(); ++c)
    cells[c] = start.point_in(c);
  const auto rounds_of = [&](const std::vector<std::uint32_t>& placement) {
    Grid_2D grid = start;
    grid.set_placement(placement);
    return grid.build(psx::Grid_build::odd_even_steps);
  };
  std::size_t best = rounds_of(cells);
  for(std::size_t step = 0; step < steps; ++step) {
    const std::size_t a = std::size_t(random() % cells.size()), b = std::size_t(random() % cells.size());
    std::swap(cells[a], cells[b]);
    const std::size_t rounds = rounds_of(cells);
    if(rounds >= best)
      best = rounds;
    else
      std::swap(cells[a], cells[b]);
  }
  return double(best);
}

} // namespace

std::vector<Rounds_row> conjecture_2(const std::vector<std::size_t>& sides, std::size_t trials)
{
  std::vector<Rounds_row> rows;
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0., 1.);
  for(std::size_t side : sides) {
    Rounds_row row;
    row.side = side;
    row.points = side * side;
    std::vector<Grid_2D::Point> points(row.points);
    for(std::size_t t = 0; t < trials; ++t) {
      for(auto& p : points)
        p = {unit(random), unit(random)};
      Grid_2D grid(points);
      grid.place_randomly(random());
      const double rounds = double(grid.build(psx::Grid_build::odd_even_steps));
      row.random_mean += rounds / double(trials);
      row.random_max = std::max(row.random_max, rounds);
      if(t == 0) { // the reversed placement of the same points
        grid.build(psx::Grid_build::direct);
        std::vector<std::uint32_t> cells(grid.number_of_cells());
        for(std::size_t c = 0; c < cells.size(); ++c)
          cells[cells.size() - 1 - c] = grid.point_in(c);
        grid.set_placement(cells);
        const Grid_2D reversed = grid;
        row.reversed = double(grid.build(psx::Grid_build::odd_even_steps));
        if(row.points <= 4096)
          row.searched = slowest_by_search(reversed, 2000, random);
      }
    }
    rows.push_back(row);
  }
  return rows;
}

// The least-squares slope of log(rounds) against log(N), over the rows that have the figure.
double fitted_exponent(const std::vector<Rounds_row>& rows, double Rounds_row::*rounds)
{
  double sx = 0., sy = 0., sxx = 0., sxy = 0., m = 0.;
  for(const Rounds_row& r : rows) {
    if(!(r.*rounds > 0.))
      continue;
    m += 1.;
    const double x = std::log(double(r.points)), y = std::log(r.*rounds);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}


// ---------------------------------------------------------------------------------------------
// Neighborhood quality in 3D on models' vertices: recall@k of the r-ring (r = 1, 2) against the
// exact k nearest neighbors (k = 8, 16), and the mean angle between PCA normals (k = 16) from
// grid neighborhoods and from exact ones.


Quality_row quality_3d(const std::string& model, const std::vector<Point_3>& points)
{
  Quality_row row;
  row.model = model;
  row.points = points.size();
  using Point_set = CGAL::Point_set_3<Point_3>;
  const psx::Kd_tree_search<Kernel> exact(points);
  const Search ring_1(points, 1), ring_2(points, 2);
  const Search* rings[2] = {&ring_1, &ring_2};
  const std::size_t ks[2] = {8, 16};
  std::vector<psx::Neighbor> truth, approximate;
  for(int kk = 0; kk < 2; ++kk)
    for(int r = 0; r < 2; ++r) {
      std::size_t found = 0;
      for(std::size_t i = 0; i < points.size(); ++i) {
        exact.k_nearest(i, ks[kk], truth);
        rings[r]->k_nearest(i, ks[kk], approximate);
        for(const psx::Neighbor& t : truth)
          found += std::any_of(approximate.begin(), approximate.end(),
                               [&](const psx::Neighbor& a) { return a.index == t.index; });
      }
      row.recall[kk][r] = double(found) / double(points.size() * ks[kk]);
    }
  const auto normals = [&](const auto& search) {
    Point_set set;
    set.add_normal_map();
    for(const Point_3& p : points)
      set.insert(p);
    psx::estimate_pca_normals<CGAL::Sequential_tag>(set, search, 16, psx::parameters::normal_map(set.normal_map()));
    std::vector<Kernel::Vector_3> n;
    for(std::size_t i = 0; i < set.size(); ++i)
      n.push_back(set.normal(i));
    return n;
  };
  const auto reference = normals(exact);
  for(int r = 0; r < 2; ++r) {
    const auto from_grid = normals(*rings[r]);
    double sum = 0.;
    for(std::size_t i = 0; i < points.size(); ++i) {
      const double c = std::abs(reference[i] * from_grid[i]) /
                       std::sqrt(reference[i].squared_length() * from_grid[i].squared_length());
      sum += std::acos(std::min(1., c));
    }
    row.normal_angle[r] = sum / double(points.size());
  }
  return row;
}

} // namespace grid
} // namespace psx_studies

