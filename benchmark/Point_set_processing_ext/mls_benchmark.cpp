// Speed of the MLS projection of all points (thesis §4.4.1) against PCL's MovingLeastSquares and
// CGAL's jet_smooth_point_set, side by side in one process.
//
//   mls_benchmark [--points N] [--json]
//
// Input: N points (default 10^6) on a unit sphere, Gaussian noise of 0.3 mean spacings along
// the normal, random order. Everyone smooths the whole set with a local polynomial of degree 2:
// ours and PCL at the radius r = 3 spacings (about 30 neighbors), CGAL's jet smoothing with its
// k = 30 nearest neighbors (it has no radius). Each contender builds its own search structure
// inside the timing. 1 thread and 2 threads (PCL through OpenMP, ours and CGAL through TBB); each
// timing is the best of 3, the contenders taking turns. Ratios are time(ours) / time(theirs) at
// the same number of threads. The RMS distance to the sphere before and after is printed for
// each, so that speed is not bought with quality; at the same r our θ is half as wide as PCL's
// Gaussian, so "ours at 2 r" is the equal-smoothing comparison. Built with PCL when CMake finds it
// (libpcl-dev; benchmark only, not a dependency of the package).
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/jet_smooth_point_set.h>

#ifdef PSX_WITH_PCL
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>
#endif

#include <tbb/global_control.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Point_set = CGAL::Point_set_3<Point>;

namespace {

template <typename ConcurrencyTag>
std::vector<Point> ours(const std::vector<Point>& input, double radius)
{
  Point_set points;
  for(const Point& p : input)
    points.insert(p);
  psx::mls_project_point_set<ConcurrencyTag>(points, psx::parameters::neighbor_radius(radius).degree_fitting(2));
  return std::vector<Point>(points.points().begin(), points.points().end());
}

template <typename ConcurrencyTag>
std::vector<Point> jet(const std::vector<Point>& input)
{
  std::vector<Point> points = input;
  CGAL::jet_smooth_point_set<ConcurrencyTag>(points, 30, CGAL::parameters::degree_fitting(2).degree_monge(2));
  return points;
}

#ifdef PSX_WITH_PCL
std::vector<Point> pcl_mls(const std::vector<Point>& input, double radius, int threads)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(input.size());
  for(const Point& p : input)
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(2);
  mls.setComputeNormals(true);
  mls.setNumberOfThreads(unsigned(threads));
  pcl::PointCloud<pcl::PointNormal> output;
  mls.process(output);
  std::vector<Point> points;
  points.reserve(output.size());
  for(const auto& q : output)
    points.emplace_back(q.x, q.y, q.z);
  return points;
}
#endif

} // namespace

int main(int argc, char** argv)
{
  const psx_benchmark::Options options = psx_benchmark::parse_options(argc, argv, "mls_benchmark");
  if(!options.valid)
    return 2;
  const std::size_t n = options.points;
  auto sphere = psx::generate_sphere(n, 1., 2026);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::along_normal, 2026);
  const std::vector<Point>& input = sphere.points;
  const double spacing = std::sqrt(4. * 3.14159265358979323846 / double(n));
  const double radius = 3. * spacing;
  const int repeats = 3;

  std::map<std::string, double> t, rms;
  std::map<std::string, std::size_t> sizes;
  for(int threads : {1, 2}) {
    const std::string T = std::to_string(threads);
    std::vector<std::pair<std::string, std::function<std::vector<Point>()>>> runs;
    if(threads == 1) {
      runs.push_back({"ours", [&] { return ours<CGAL::Sequential_tag>(input, radius); }});
      // θ falls to 1/e at r/2, PCL's Gaussian exp(-d²/r²) at r: at twice the radius our kernel
      // is as wide as PCL's and smooths as much (compare the RMS column).
      runs.push_back({"ours_wide", [&] { return ours<CGAL::Sequential_tag>(input, 2. * radius); }});
      runs.push_back({"jet", [&] { return jet<CGAL::Sequential_tag>(input); }});
    } else {
      runs.push_back({"ours", [&] { return ours<CGAL::Parallel_tag>(input, radius); }});
      runs.push_back({"jet", [&] { return jet<CGAL::Parallel_tag>(input); }});
    }
#ifdef PSX_WITH_PCL
    runs.push_back({"pcl", [&, threads] { return pcl_mls(input, radius, threads); }});
#endif
    std::vector<std::function<void()>> contenders;
    for(auto& [name, run] : runs)
      contenders.push_back([&, name = name, run = run] {
        // TBB takes the minimum over all live controls: this one lives in the run only.
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        const std::vector<Point> result = run();
        rms[name + T] = psx_benchmark::rms_to_unit_sphere(result);
        sizes[name + T] = result.size();
      });
    const std::vector<double> best = psx_benchmark::best_seconds_taking_turns(contenders, repeats);
    for(std::size_t c = 0; c < runs.size(); ++c)
      t[runs[c].first + T] = best[c];
  }

  const double input_rms = psx_benchmark::rms_to_unit_sphere(input);
#ifdef PSX_WITH_PCL
  const std::string pcl_version = ", PCL " PCL_VERSION_PRETTY;
#else
  const std::string pcl_version = ", without PCL (libpcl-dev not found at configuration)";
#endif
  const bool with_pcl = t.count("pcl1") > 0;
  if(options.json) {
    std::cout << std::setprecision(4) << "{\"points\": " << n << ", \"radius\": " << radius;
    if(with_pcl)
      std::cout << ", \"vs_pcl_1_thread\": " << t["ours1"] / t["pcl1"] << ", \"vs_pcl_2_threads\": "
                << t["ours2"] / t["pcl2"];
    if(with_pcl)
      std::cout << ", \"vs_pcl_equal_kernel_1_thread\": " << t["ours_wide1"] / t["pcl1"];
    std::cout << ", \"vs_jet_1_thread\": " << t["ours1"] / t["jet1"] << ", \"vs_jet_2_threads\": " << t["ours2"] / t["jet2"]
              << ", \"two_thread_speedup\": " << t["ours1"] / t["ours2"] << "}\n";
    return 0;
  }
  std::cout << "mls_benchmark: " << n << " points on a noisy unit sphere (RMS distance " << std::setprecision(3)
            << input_rms << "), degree 2, r = " << radius << " (3 spacings), best of " << repeats << ", CGAL "
            << CGAL_VERSION_STR << pcl_version << "\n\n"
            << "| contender | threads | seconds | ours / it | RMS after | points out |\n|---|---|---|---|---|---|\n";
  for(int threads : {1, 2})
    for(const std::string name : {"ours", "ours_wide", "pcl", "jet"}) {
      const std::string key = name + std::to_string(threads);
      if(!t.count(key))
        continue;
      const std::map<std::string, std::string> titles{{"ours", "ours (mls_project_point_set)"},
                                                      {"ours_wide", "ours at 2 r (kernel as wide as PCL's)"},
                                                      {"pcl", "PCL MovingLeastSquares"},
                                                      {"jet", "CGAL jet_smooth_point_set (k = 30)"}};
      std::cout << "| " << titles.at(name)
                << " | " << threads << " | " << std::setprecision(4) << t[key] << " | "
                << t["ours" + std::to_string(threads)] / t[key] << " | " << std::setprecision(3) << rms[key] << " | "
                << sizes[key] << " |\n";
    }
  std::cout << "\nours: two-thread speed-up " << std::setprecision(3) << t["ours1"] / t["ours2"] << "\n";
  return 0;
}
