// Speed of one iteration of the NVT denoising (thesis Algorithm 5) against one iteration of
// CGAL's bilateral_smooth_point_set (k = 16), side by side in one process.
//
//   nvt_benchmark [--points N] [--json]
//
// Input: N points (default 10^6) on a unit sphere with their exact normals, Gaussian noise of
// 0.3 mean spacings along the normal, random order. Ours runs one iteration with its defaults
// (ε = 2 ℓ_a, found from the 6 nearest neighbors inside the timing; the tangent-plane features,
// whose band σ̂ comes from the 16-neighbor planes of at most `defaults::nvt_noise_sample`
// points, also inside), once with the thesis's
// stage 2 (`Nvt_features::covariance`), and once from the positions alone, the robust initial
// normals and their MST orientation inside the timing (what a raw scan costs). Bilateral
// smoothing runs once with k = 16 and its default sharpness angle. Each contender copies the
// input and builds its own search structures inside the timing. 1 thread and 2 threads (TBB);
// best of 3, the contenders taking turns. Ratios are time(contender) / time(bilateral) at the
// same number of threads. The RMS distance to the sphere after the step is printed, so that
// speed is not bought with quality.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/bilateral_smooth_point_set.h>

#include <tbb/global_control.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Point_with_normal = std::pair<Point, Vector>;

namespace {

enum class Start { input_normals, raw_points };

template <typename ConcurrencyTag>
std::vector<Point> ours(const psx::Synthetic_point_set<Kernel>& input, psx::Nvt_features features, Start start)
{
  const bool with_normals = start == Start::input_normals;
  Point_set points(with_normals);
  for(std::size_t i = 0; i < input.size(); ++i) {
    if(with_normals)
      points.insert(input.points[i], input.normals[i]);
    else
      points.insert(input.points[i]);
  }
  const auto np = psx::parameters::number_of_iterations(1).nvt_features(features);
  if(with_normals)
    psx::nvt_denoise_point_set<ConcurrencyTag>(points, np.normal_map(points.normal_map()));
  else
    psx::nvt_denoise_point_set<ConcurrencyTag>(points, np);
  return std::vector<Point>(points.points().begin(), points.points().end());
}

template <typename ConcurrencyTag>
std::vector<Point> bilateral(const psx::Synthetic_point_set<Kernel>& input)
{
  std::vector<Point_with_normal> points;
  points.reserve(input.size());
  for(std::size_t i = 0; i < input.size(); ++i)
    points.emplace_back(input.points[i], input.normals[i]);
  CGAL::bilateral_smooth_point_set<ConcurrencyTag>(
    points, 16,
    CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  std::vector<Point> result;
  result.reserve(points.size());
  for(const auto& p : points)
    result.push_back(p.first);
  return result;
}

} // namespace

int main(int argc, char** argv)
{
  const psx_benchmark::Options options = psx_benchmark::parse_options(argc, argv, "nvt_benchmark");
  if(!options.valid)
    return 2;
  const std::size_t n = options.points;
  auto sphere = psx::generate_sphere(n, 1., 2026);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::along_normal, 2026);
  const int repeats = 3;

  std::map<std::string, double> t, rms;
  for(int threads : {1, 2}) {
    const std::string T = std::to_string(threads);
    std::vector<std::pair<std::string, std::function<std::vector<Point>()>>> runs;
    const auto add_runs = [&](auto tag) {
      using Tag = decltype(tag);
      runs.push_back({"ours", [&] { return ours<Tag>(sphere, psx::Nvt_features::tangent_planes, Start::input_normals); }});
      runs.push_back({"thesis", [&] { return ours<Tag>(sphere, psx::Nvt_features::covariance, Start::input_normals); }});
      runs.push_back({"raw", [&] { return ours<Tag>(sphere, psx::Nvt_features::tangent_planes, Start::raw_points); }});
      runs.push_back({"bilateral", [&] { return bilateral<Tag>(sphere); }});
    };
    if(threads == 1)
      add_runs(CGAL::Sequential_tag());
    else
      add_runs(CGAL::Parallel_tag());
    std::vector<std::function<void()>> contenders;
    for(auto& [name, run] : runs)
      contenders.push_back([&, name = name, run = run] {
        // TBB takes the minimum over all live controls: this one lives in the run only.
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        rms[name + T] = psx_benchmark::rms_to_unit_sphere(run());
      });
    const std::vector<double> best = psx_benchmark::best_seconds_taking_turns(contenders, repeats);
    for(std::size_t c = 0; c < runs.size(); ++c)
      t[runs[c].first + T] = best[c];
  }

  if(options.json) {
    std::cout << std::setprecision(4) << "{\"points\": " << n << ", \"vs_bilateral_1_thread\": "
              << t["ours1"] / t["bilateral1"] << ", \"vs_bilateral_2_threads\": " << t["ours2"] / t["bilateral2"]
              << ", \"thesis_vs_bilateral_1_thread\": " << t["thesis1"] / t["bilateral1"]
              << ", \"raw_vs_bilateral_1_thread\": " << t["raw1"] / t["bilateral1"]
              << ", \"two_thread_speedup\": " << t["ours1"] / t["ours2"] << "}\n";
    return 0;
  }
  std::cout << "nvt_benchmark: one iteration, " << n << " points on a noisy unit sphere (RMS distance "
            << std::setprecision(3) << psx_benchmark::rms_to_unit_sphere(sphere.points) << "), best of " << repeats << ", CGAL "
            << CGAL_VERSION_STR << "\n\n"
            << "| contender | threads | seconds | / bilateral | RMS after |\n|---|---|---|---|---|\n";
  const std::map<std::string, std::string> titles{
    {"ours", "ours (nvt_denoise_point_set, 1 iteration, defaults)"},
    {"thesis", "ours, the thesis's stage 2 (Nvt_features::covariance)"},
    {"raw", "ours from positions alone (robust normals + 1 iteration)"},
    {"bilateral", "CGAL bilateral_smooth_point_set (k = 16)"}};
  for(int threads : {1, 2})
    for(const std::string name : {"ours", "thesis", "raw", "bilateral"}) {
      const std::string T = std::to_string(threads);
      std::cout << "| " << titles.at(name) << " | " << threads << " | " << std::setprecision(4) << t[name + T] << " | "
                << t[name + T] / t["bilateral" + T] << " | " << std::setprecision(3) << rms[name + T] << " |\n";
    }
  std::cout << "\nours: two-thread speed-up " << std::setprecision(3) << t["ours1"] / t["ours2"]
            << " (floors: <= 0.5x bilateral, two threads >= 1.7x)\n";
  return 0;
}
