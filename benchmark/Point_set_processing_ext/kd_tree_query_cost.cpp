// Study (thesis ch. 2): records examined per k-nearest query in CGAL's Kd_tree, against the
// bound (k^(1/d) + b^(1/d))^d of (2.6) (the bucket form before b = 1), and query time against
// log n. Compares the thesis's Algorithm 1 (median split along the most spread dimension, CGAL's
// Median_of_max_spread) with CGAL's default Sliding_midpoint.
//
//   kd_tree_query_cost [--max-points N] [--queries Q] [--out DIR]
//
// Grid: n = 10^3 .. N (default 10^6) by powers of 10, k in {1, 8, 16}, bucket size b in
// {1, 4, 10, 32}, d in {2, 3}, points uniform in the unit cube (square) or on the unit sphere
// (circle); Q (default 2000) query points drawn from the same distribution, not in the set.
// Writes kd_tree_query_cost.md and .csv to --out; scripts/plot_kd_tree_query_cost.py draws the
// PNG from the CSV.
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Splitters.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <type_traits>

using K = CGAL::Simple_cartesian<double>;

namespace {

// Exposes the visit counter CGAL keeps for every k-neighbor search.
template <typename Base>
struct Counting_search : Base
{
  using Base::Base;
  int items_examined() const { return this->number_of_items_visited; }
};

template <int D>
struct Space;
template <>
struct Space<2>
{
  using Point = K::Point_2;
  using Traits = CGAL::Search_traits_2<K>;
  static Point make(const double* c) { return Point(c[0], c[1]); }
};
template <>
struct Space<3>
{
  using Point = K::Point_3;
  using Traits = CGAL::Search_traits_3<K>;
  static Point make(const double* c) { return Point(c[0], c[1], c[2]); }
};

template <int D>
typename Space<D>::Point draw(bool on_surface, std::mt19937_64& rng)
{
  double c[3] = {0, 0, 0};
  if(on_surface) { // uniform on the unit sphere / circle: a normalized Gaussian vector
    std::normal_distribution<double> g(0., 1.);
    double l2 = 0.;
    do {
      l2 = 0.;
      for(int i = 0; i < D; ++i) {
        c[i] = g(rng);
        l2 += c[i] * c[i];
      }
    } while(l2 < 1e-20);
    for(int i = 0; i < D; ++i)
      c[i] /= std::sqrt(l2);
  } else {
    std::uniform_real_distribution<double> u(0., 1.);
    for(int i = 0; i < D; ++i)
      c[i] = u(rng);
  }
  return Space<D>::make(c);
}

struct Result
{
  int d;
  std::string distribution, splitter;
  std::size_t n;
  unsigned k, b;
  double records, bound, microseconds;
};

template <int D, typename Splitter>
void measure(const std::vector<typename Space<D>::Point>& points,
             const std::vector<typename Space<D>::Point>& queries, const std::string& distribution,
             const std::string& splitter_name, std::vector<Result>& results)
{
  using Traits = typename Space<D>::Traits;
  using Tree = CGAL::Kd_tree<Traits, Splitter>;
  using Search = Counting_search<CGAL::Orthogonal_k_neighbor_search<Traits, typename CGAL::Orthogonal_k_neighbor_search<Traits>::Distance, Splitter, Tree>>;
  constexpr bool is_median = std::is_same<Splitter, CGAL::Median_of_max_spread<Traits>>::value;
  for(unsigned b : {1u, 4u, 10u, 32u}) {
    // CGAL 5.5.1's Median_of_max_spread crashes (segmentation fault in create_internal_node)
    // with one point per leaf, e.g. on 10^4 points on a circle: use 2, the nearest that works.
    if(is_median && b == 1)
      b = 2;
    Tree tree(points.begin(), points.end(), Splitter(b));
    tree.build();
    for(unsigned k : {1u, 8u, 16u}) {
      double examined = 0.;
      const auto start = std::chrono::steady_clock::now();
      for(const auto& q : queries) {
        Search search(tree, q, k);
        examined += search.items_examined();
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double bound = std::pow(std::pow(double(k), 1. / D) + std::pow(double(b), 1. / D), D); // (2.6), bucket form
      results.push_back({D, distribution, splitter_name, points.size(), k, b, examined / double(queries.size()),
                         bound, 1e6 * seconds / double(queries.size())});
    }
  }
}

template <int D>
void run(std::size_t max_points, std::size_t nb_queries, std::vector<Result>& results)
{
  using Traits = typename Space<D>::Traits;
  for(bool on_surface : {false, true}) {
    const std::string distribution = on_surface ? (D == 3 ? "sphere" : "circle") : (D == 3 ? "cube" : "square");
    std::mt19937_64 rng(1977 + D + (on_surface ? 10 : 0)); // [FBF77]
    std::vector<typename Space<D>::Point> queries;
    for(std::size_t q = 0; q < nb_queries; ++q)
      queries.push_back(draw<D>(on_surface, rng));
    for(std::size_t n = 1000; n <= max_points; n *= 10) {
      std::vector<typename Space<D>::Point> points;
      points.reserve(n);
      for(std::size_t i = 0; i < n; ++i)
        points.push_back(draw<D>(on_surface, rng));
      measure<D, CGAL::Sliding_midpoint<Traits>>(points, queries, distribution, "sliding_midpoint", results);
      measure<D, CGAL::Median_of_max_spread<Traits>>(points, queries, distribution, "median_of_max_spread", results);
      std::cerr << "kd_tree_query_cost: d = " << D << ", " << distribution << ", n = " << n << " done\n";
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t max_points = 1000000, nb_queries = 2000;
  std::string out = ".";
  for(int i = 1; i + 1 < argc; i += 2) {
    if(!std::strcmp(argv[i], "--max-points"))
      max_points = std::stoul(argv[i + 1]);
    else if(!std::strcmp(argv[i], "--queries"))
      nb_queries = std::stoul(argv[i + 1]);
    else if(!std::strcmp(argv[i], "--out"))
      out = argv[i + 1];
    else {
      std::cerr << "usage: kd_tree_query_cost [--max-points N] [--queries Q] [--out DIR]\n";
      return 2;
    }
  }
  std::vector<Result> results;
  run<2>(max_points, nb_queries, results);
  run<3>(max_points, nb_queries, results);

  std::filesystem::create_directories(out);
  std::ofstream csv(std::filesystem::path(out) / "kd_tree_query_cost.csv");
  csv << "d,distribution,splitter,n,k,b,records_examined,bound_2_6,query_microseconds\n";
  std::ostringstream md;
  md << std::fixed << std::setprecision(1)
     << "Records examined per k-NN query (CGAL Kd_tree), mean over the queries; bound = (k^(1/d) + b^(1/d))^d.\n\n"
     << "| d | points | splitter | n | k | b | records | bound | ratio | us/query |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::size_t above = 0;
  for(const Result& r : results) {
    csv << r.d << "," << r.distribution << "," << r.splitter << "," << r.n << "," << r.k << "," << r.b << ","
        << r.records << "," << r.bound << "," << r.microseconds << "\n";
    md << "| " << r.d << " | " << r.distribution << " | " << r.splitter << " | " << r.n << " | " << r.k << " | " << r.b
       << " | " << r.records << " | " << r.bound << " | " << std::setprecision(2) << r.records / r.bound
       << std::setprecision(1) << " | " << std::setprecision(2) << r.microseconds << std::setprecision(1) << " |\n";
    above += r.records > r.bound;
  }
  md << "\n" << above << " of " << results.size() << " configurations examine more records than the bound.\n";
  std::ofstream(std::filesystem::path(out) / "kd_tree_query_cost.md") << md.str();
  std::cout << md.str();
  return 0;
}
