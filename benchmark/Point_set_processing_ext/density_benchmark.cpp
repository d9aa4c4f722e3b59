// Speed of the directional density weights with Taubin's shape operator (thesis ch. 6), and of
// the fit of the second fundamental form (psx curvature's default), against CGAL's jet and PCA
// normal estimators, side by side in one process.
//
//   density_benchmark [--points N] [--json]
//
// Input: N points (default 10^6) on a unit sphere with Gaussian noise 0.1 l_nn, in random
// order, as a CGAL::Point_set_3 with a normal map. "ours" is the whole chain a user runs:
// building the search (spatial sort + tree), relaxed 12 nearest neighborhoods (6.1), tangent
// frames, σ^RBF, then principal curvatures and directions from the shape operator (6.16).
// "fit" is the same chain with uniform weights and fit_principal_curvatures() (noise_tolerant)
// in place of the shape operator.
// The references: CGAL::jet_estimate_normals and CGAL::pca_estimate_normals with k = 12, each
// building its own tree. Every contender runs with 1 thread (Sequential_tag) and with 2 threads
// (Parallel_tag); each timing is the best of 3, the contenders taking turns.
// Printed ratios are time(ours) / time(theirs) at the same number of threads.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/pca_estimate_normals.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Point_set = CGAL::Point_set_3<Point>;

namespace {

template <typename ConcurrencyTag>
std::size_t our_curvatures(const Point_set& points)
{
  const auto search = psx::make_kd_tree_search<ConcurrencyTag>(points);
  const auto weights = psx::compute_directional_density_weights<ConcurrencyTag>(search);
  const auto curvatures = psx::estimate_principal_curvatures<ConcurrencyTag>(search, weights);
  return curvatures.size();
}

template <typename ConcurrencyTag>
std::size_t fitted_curvatures(const Point_set& points)
{
  const auto search = psx::make_kd_tree_search<ConcurrencyTag>(points);
  const auto weights = psx::compute_directional_density_weights<ConcurrencyTag>(
    search, psx::parameters::density_weight(psx::defaults::curvature_weight));
  const auto curvatures = psx::fit_principal_curvatures<ConcurrencyTag>(search, weights);
  return curvatures.size();
}

struct Timings
{
  double ours, fit, jet, pca;
};

template <typename ConcurrencyTag>
Timings time_all(Point_set& points, int threads, int repeats)
{
  auto with_threads = [threads](const std::function<void()>& run) {
    return [threads, run] {
      // TBB takes the minimum over all live controls: this one lives in the run only.
      tbb::global_control control(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
      run();
    };
  };
  const auto normal_map = CGAL::parameters::normal_map(points.normal_map());
  const std::vector<double> best = psx_benchmark::best_seconds_taking_turns(
    {with_threads([&] { our_curvatures<ConcurrencyTag>(points); }),
     with_threads([&] { fitted_curvatures<ConcurrencyTag>(points); }),
     with_threads([&] { CGAL::jet_estimate_normals<ConcurrencyTag>(points, 12, normal_map); }),
     with_threads([&] { CGAL::pca_estimate_normals<ConcurrencyTag>(points, 12, normal_map); })},
    repeats);
  return {best[0], best[1], best[2], best[3]};
}

} // namespace

int main(int argc, char** argv)
{
  const psx_benchmark::Options options = psx_benchmark::parse_options(argc, argv, "density_benchmark");
  if(!options.valid)
    return 2;
  const std::size_t n = options.points;
  const bool json = options.json;
  const int repeats = 3;
  auto sphere = psx::generate_sphere(n, 1., 2026); // drawn in random order
  psx::add_gaussian_noise(sphere, 0.1, psx::Noise_direction::random, 2026);
  Point_set points;
  points.add_normal_map();
  for(const Point& p : sphere.points)
    points.insert(p);

  const Timings one = time_all<CGAL::Sequential_tag>(points, 1, repeats);
  const Timings two = time_all<CGAL::Parallel_tag>(points, 2, repeats);

  if(json) {
    std::cout << std::setprecision(4) << "{\"points\": " << n << ", \"vs_jet_1_thread\": " << one.ours / one.jet
              << ", \"vs_pca_1_thread\": " << one.ours / one.pca << ", \"vs_jet_2_threads\": " << two.ours / two.jet
              << ", \"vs_pca_2_threads\": " << two.ours / two.pca << ", \"two_thread_speedup\": " << one.ours / two.ours
              << ", \"fit_vs_jet_1_thread\": " << one.fit / one.jet << ", \"fit_vs_jet_2_threads\": " << two.fit / two.jet
              << "}\n";
    return 0;
  }
  std::cout << "density_benchmark: " << n << " points on a noisy sphere, random order, k = 12, best of " << repeats
            << ", CGAL " << CGAL_VERSION_STR << "\n"
            << "ours = search + relaxed 12-NN + frames + sigma^RBF + shape operator (principal curvatures)\n"
            << "fit = search + relaxed 12-NN + frames + uniform weights + fit of II (principal curvatures)\n\n"
            << "| threads | ours [s] | fit [s] | CGAL jet normals [s] | CGAL PCA normals [s] | ours / jet | fit / jet | "
               "ours / PCA | floor |\n"
            << "|---|---|---|---|---|---|---|---|---|\n"
            << std::fixed << std::setprecision(3);
  for(const auto& [threads, t] : {std::pair<int, Timings>{1, one}, std::pair<int, Timings>{2, two}})
    std::cout << "| " << threads << " | " << t.ours << " | " << t.fit << " | " << t.jet << " | " << t.pca << " | "
              << t.ours / t.jet << " | " << t.fit / t.jet << " | " << t.ours / t.pca << " | ours, fit / jet <= 0.5 |\n";
  std::cout << "\nTwo-thread speed-up of ours: " << one.ours / two.ours << "\n";
  return 0;
}
