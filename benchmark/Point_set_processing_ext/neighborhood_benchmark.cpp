// Speed of the neighborhood layer against raw CGAL and nanoflann, side by side in one process.
//
//   neighborhood_benchmark [--points N] [--json]
//
// Input: N points (default 10^6) on a noisy unit sphere (Gaussian noise 0.3 l_nn in random
// directions), stored in random order. Each timing is the best of `repeats` runs, one thread
// unless said otherwise. "ours" always includes building the search (spatial sort + tree).
// Printed ratios are time(ours) / time(theirs); the two-thread figure is a speed-up.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/pca_estimate_normals.h>

#include <nanoflann.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

namespace {

// Every contender produces the same fresh output: k neighbor indices and squared distances per
// point, in flat arrays allocated by the run (as psx::Neighborhoods are).
struct Flat_neighbors
{
  std::vector<std::uint32_t> indices;
  std::vector<double> squared_distances;
  explicit Flat_neighbors(std::size_t size) : indices(size), squared_distances(size) {}
};

// Raw CGAL, as Point_set_processing_3 uses it: Kd_tree over indices through
// Search_traits_adapter, one Orthogonal_k_neighbor_search per point (k + 1: the point itself
// comes first), in input order.
Flat_neighbors cgal_all_knn(const std::vector<Point>& points, unsigned k)
{
  using Map = CGAL::Pointer_property_map<Point>::const_type;
  using Base = CGAL::Search_traits_3<Kernel>;
  using Traits = CGAL::Search_traits_adapter<std::uint32_t, Map, Base>;
  using Distance = CGAL::Distance_adapter<std::uint32_t, Map, CGAL::Euclidean_distance<Base>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits, Distance>;
  using Tree = Search::Tree;
  const Map map = CGAL::make_property_map(points);
  std::vector<std::uint32_t> keys(points.size());
  std::iota(keys.begin(), keys.end(), 0u);
  Tree tree(keys.begin(), keys.end(), Tree::Splitter(), Traits(map));
  tree.build();
  Flat_neighbors out(points.size() * k);
  for(std::size_t i = 0; i < points.size(); ++i) {
    Search search(tree, points[i], k + 1, 0, true, Distance(map));
    std::size_t j = 0;
    for(auto it = search.begin(); it != search.end() && j < k; ++it)
      if(it->first != i) {
        out.indices[i * k + j] = it->first;
        out.squared_distances[i * k + j++] = it->second;
      }
  }
  return out;
}

struct Cloud
{
  const std::vector<Point>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][int(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

Flat_neighbors nanoflann_all_knn(const std::vector<Point>& points, unsigned k)
{
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::uint32_t>;
  const Cloud cloud{&points};
  Index index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  index.buildIndex();
  Flat_neighbors out(points.size() * k);
  std::vector<std::uint32_t> ids(k + 1);
  std::vector<double> d2(k + 1);
  for(std::size_t i = 0; i < points.size(); ++i) {
    const double q[3] = {points[i].x(), points[i].y(), points[i].z()};
    const std::size_t found = index.knnSearch(q, k + 1, ids.data(), d2.data());
    std::size_t j = 0;
    for(std::size_t f = 0; f < found && j < k; ++f)
      if(ids[f] != i) {
        out.indices[i * k + j] = ids[f];
        out.squared_distances[i * k + j++] = d2[f];
      }
  }
  return out;
}

template <typename ConcurrencyTag>
psx::Neighborhoods our_all_knn(const std::vector<Point>& points, unsigned k)
{
  const psx::Kd_tree_search<Kernel> search(points, psx::defaults::bucket_size, psx::Point_layout::spatial_order, ConcurrencyTag());
  return psx::compute_neighborhoods<ConcurrencyTag>(search, psx::Neighborhood::k_nearest(k));
}

} // namespace

int main(int argc, char** argv)
{
  const psx_benchmark::Options options = psx_benchmark::parse_options(argc, argv, "neighborhood_benchmark");
  if(!options.valid)
    return 2;
  const std::size_t n = options.points;
  const bool json = options.json;
  // Best of 5 for every contender, taking turns: on this virtual machine the first run of
  // anything touching fresh memory pays the host's page backing (up to 25 % more), whoever runs
  // it, and the speed of the same program drifts by 10-20 % over a run (with best of 3, the
  // same contender run twice in one round came out up to 20 % apart).
  const int repeats = 5;

  auto sphere = psx::generate_sphere(n, 1., 2024);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::random, 2024);
  std::vector<Point> random_order = sphere.points; // generate_sphere already draws in random order
  std::vector<Point> sorted = random_order;
  CGAL::hilbert_sort(sorted.begin(), sorted.end());

  std::map<std::string, double> t;
  for(unsigned k : {6u, 16u}) {
    const std::string K = std::to_string(k);
    std::vector<std::function<void()>> contenders{[&] { our_all_knn<CGAL::Sequential_tag>(random_order, k); },
                                                  [&] { cgal_all_knn(random_order, k); },
                                                  [&] { cgal_all_knn(sorted, k); },
                                                  [&] { nanoflann_all_knn(random_order, k); },
                                                  [&] { nanoflann_all_knn(sorted, k); }};
    const std::vector<double> best = psx_benchmark::best_seconds_taking_turns(contenders, repeats);
    t["ours_knn" + K] = best[0];
    t["cgal_knn" + K + "_random"] = best[1];
    t["cgal_knn" + K + "_sorted"] = best[2];
    t["nanoflann_knn" + K + "_random"] = best[3];
    t["nanoflann_knn" + K + "_sorted"] = best[4];
  }
  // The speed-up from its own pair of back-to-back runs, so that both meet the same phase.
  const std::vector<double> threads = psx_benchmark::best_seconds_taking_turns(
    {[&] { our_all_knn<CGAL::Sequential_tag>(random_order, 16); },
     [&] {
       // TBB takes the minimum over all live controls: this one lives in the run only.
       tbb::global_control two_threads(tbb::global_control::max_allowed_parallelism, 2);
       our_all_knn<CGAL::Parallel_tag>(random_order, 16);
     }},
    repeats);
  t["ours_knn16_sequential_pair"] = threads[0];
  t["ours_knn16_parallel"] = threads[1];

  // PCA normals, k = 16, both on a Point_set_3 in random order.
  CGAL::Point_set_3<Point> point_set;
  point_set.add_normal_map();
  for(const Point& p : random_order)
    point_set.insert(p);
  const std::vector<double> pca = psx_benchmark::best_seconds_taking_turns(
    {[&] { psx::estimate_pca_normals<CGAL::Sequential_tag>(point_set, 16, psx::parameters::normal_map(point_set.normal_map())); },
     [&] { CGAL::pca_estimate_normals<CGAL::Sequential_tag>(point_set, 16, CGAL::parameters::normal_map(point_set.normal_map())); }},
    repeats);
  t["ours_pca16"] = pca[0];
  t["cgal_pca16"] = pca[1];

  // Size selection over k = 6..20 against one plain 20-NN pass on the same (prebuilt) search.
  const psx::Kd_tree_search<Kernel> search(random_order);
  const std::vector<double> selection = psx_benchmark::best_seconds_taking_turns(
    {[&] { psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(search, sphere.normals); },
     [&] { psx::compute_neighborhoods<CGAL::Sequential_tag>(search, psx::Neighborhood::k_nearest(20)); }},
    repeats);
  t["ours_size_selection"] = selection[0];
  t["ours_knn20_pass"] = selection[1];

  const double knn16_vs_cgal_random = t["ours_knn16"] / t["cgal_knn16_random"];
  const double knn16_vs_nanoflann_sorted = t["ours_knn16"] / t["nanoflann_knn16_sorted"];
  const double pca_vs_cgal = t["ours_pca16"] / t["cgal_pca16"];
  const double size_selection_vs_knn20 = t["ours_size_selection"] / t["ours_knn20_pass"];
  const double two_thread_speedup = t["ours_knn16_sequential_pair"] / t["ours_knn16_parallel"];

  if(json) {
    std::cout << std::setprecision(4) << "{\"points\": " << n << ", \"knn16_vs_cgal_random\": " << knn16_vs_cgal_random
              << ", \"knn16_vs_nanoflann_sorted\": " << knn16_vs_nanoflann_sorted << ", \"pca_vs_cgal\": " << pca_vs_cgal
              << ", \"size_selection_vs_knn20\": " << size_selection_vs_knn20
              << ", \"two_thread_speedup\": " << two_thread_speedup << "}\n";
    return 0;
  }
  std::cout << "neighborhood_benchmark: " << n << " points on a noisy sphere, random order, best of " << repeats
            << ", CGAL " << CGAL_VERSION_STR << ", nanoflann 0x" << std::hex << NANOFLANN_VERSION << std::dec << "\n\n"
            << "| task | ours [s] | reference | reference [s] | ratio | floor |\n|---|---|---|---|---|---|\n"
            << std::fixed << std::setprecision(3);
  auto row = [&](const std::string& task, double ours, const std::string& ref, double theirs, const std::string& floor) {
    std::cout << "| " << task << " | " << ours << " | " << ref << " | " << theirs << " | " << ours / theirs << " | "
              << floor << " |\n";
  };
  for(const char* k : {"6", "16"}) {
    const std::string K = k;
    row(K + "-NN all points", t["ours_knn" + K], "raw CGAL, random order", t["cgal_knn" + K + "_random"],
        K == "16" ? "<= 0.6" : "");
    row(K + "-NN all points", t["ours_knn" + K], "raw CGAL, Hilbert-sorted input", t["cgal_knn" + K + "_sorted"], "");
    row(K + "-NN all points", t["ours_knn" + K], "nanoflann, random order", t["nanoflann_knn" + K + "_random"], "");
    row(K + "-NN all points", t["ours_knn" + K], "nanoflann, Hilbert-sorted input", t["nanoflann_knn" + K + "_sorted"],
        K == "16" ? "<= 1.3" : "");
  }
  row("PCA normals k = 16", t["ours_pca16"], "CGAL pca_estimate_normals", t["cgal_pca16"], "<= 0.5");
  row("size selection k = 6..20", t["ours_size_selection"], "one plain 20-NN pass (ours)", t["ours_knn20_pass"], "<= 2");
  std::cout << "\n16-NN all points with 2 threads: " << t["ours_knn16_parallel"] << " s, speed-up "
            << two_thread_speedup << " (floor >= 1.7)\n";
  return 0;
}
