// Time and memory from N to 10 N points for PCA normals, shape-aware neighborhood
// sizes, directional density weights, one NVT denoising iteration and VSA, on random samples of
// a torus with exact normals.
//
//   scaling_benchmark [--points 1000000] [--factor 10] [--threads 2] [--repeat 1] [--only NAME,...]
//                     [--json]
//
// Per function and size: seconds (the fastest of --repeat runs: on a shared machine a single
// run of a few seconds can be slowed by a fifth, enough to move a ratio by two), and the peak
// resident memory the first run added, in
// bytes per point (Linux: the peak is reset through /proc/self/clear_refs before each call, and
// the input is allocated before). The ratio columns are time(10 N) / time(N) and the same for
// memory: linear growth gives 10. VSA runs a fixed number of floods, so both sizes do the same
// number of passes. --only runs the named functions alone (names as printed).
//
// Page faults: glibc maps arrays above 32 MiB afresh on every allocation and may serve smaller
// ones from memory freed earlier, so at 10 N every array is faulted in page by page while at N
// many are not. Where faults are slow (a virtual machine with 4 KiB pages: the first line
// printed says how slow) that alone can push a ratio above 10. Running with
//   GLIBC_TUNABLES=glibc.malloc.hugetlb=1 scaling_benchmark ...
// (glibc 2.35 on, transparent huge pages on "madvise" or "always") faults 2 MiB at a time and
// shows the algorithms' own growth.
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3>;

namespace {

// A field of /proc/self/status in bytes ("VmRSS", "VmHWM"), or 0 where there is none.
double status_bytes(const std::string& field)
{
  std::ifstream status("/proc/self/status");
  for(std::string line; std::getline(status, line);)
    if(line.rfind(field + ":", 0) == 0)
      return 1024. * std::stod(line.substr(field.size() + 1)); // kB
  return 0.;
}

// Hands the memory the allocator keeps free back to the system, then restarts the peak count:
// the resident memory is then what is live, and a call's peak above it is what the call added
// (without the trim, a call reusing memory an earlier one freed looked cheaper at 10^6 points,
// where arrays stay on the heap, than at 10^7, where glibc maps every array afresh).
void reset_peak_memory()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  std::ofstream("/proc/self/clear_refs") << "5";
}

// Seconds per GiB to touch fresh memory, one byte a page: the page-fault cost, which weighs on
// the large size alone when the small one reuses memory (on a virtual machine with 4 KiB pages
// it can be three seconds per GiB; with transparent huge pages, see the top, a tenth of that).
double first_touch_seconds_per_gib()
{
  constexpr std::size_t bytes = std::size_t(256) << 20;
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<volatile char[]> block(new volatile char[bytes]);
  for(std::size_t i = 0; i < bytes; i += 4096)
    block[i] = 1;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * double(1 << 30) /
         double(bytes);
}

struct Measure
{
  double seconds = 0.;
  double bytes_per_point = 0.;
  std::string detail; // what the run did, where it can differ between sizes
};

// Times `body` and measures the peak memory it adds above the resident memory before it.
Measure measure(std::size_t n, const std::function<void()>& body)
{
  reset_peak_memory();
  const double before = status_bytes("VmRSS");
  const auto start = std::chrono::steady_clock::now();
  body();
  Measure m;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.bytes_per_point = std::max(0., status_bytes("VmHWM") - before) / double(n);
  return m;
}

constexpr std::size_t vsa_floods = 5;

const std::vector<std::string> function_names = {"pca_normals_k16", "shape_aware_sizes", "density_weights_rbf",
                                                  "vsa_5_floods", "nvt_one_iteration"};

std::vector<std::pair<std::string, Measure>> run_all(std::size_t n, std::size_t repeat,
                                                     const std::vector<std::string>& only)
{
  const auto torus = psx::generate_torus(n, 1., 0.4, 11);
  Point_set points;
  points.add_normal_map();
  points.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
    points.insert(torus.points[i], torus.normals[i]);
  const auto normal_map = points.normal_map();
  std::vector<std::pair<std::string, Measure>> results;
  // `prepare` (not timed) runs before each repetition.
  const auto run = [&](const std::string& name, const std::function<void()>& body,
                       const std::function<void()>& prepare = {}) {
    if(!only.empty() && std::find(only.begin(), only.end(), name) == only.end())
      return;
    Measure best;
    for(std::size_t r = 0; r < repeat; ++r) {
      if(prepare)
        prepare();
      const Measure m = measure(n, body);
      if(r == 0)
        best = m;
      best.seconds = (std::min)(best.seconds, m.seconds);
    }
    results.emplace_back(name, best);
  };

  auto scratch = points.add_property_map<Kernel::Vector_3>("scratch_normal", CGAL::NULL_VECTOR).first; // PCA writes here, not over the exact normals
  run("pca_normals_k16",
      [&] { psx::estimate_pca_normals<CGAL::Parallel_tag>(points, 16, psx::parameters::normal_map(scratch)); });
  points.remove_property_map(scratch);
  run("shape_aware_sizes", [&] {
                         const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
                           points, psx::parameters::normal_map(normal_map));
                         if(sizes.k_dim.size() != n)
                           throw std::runtime_error("shape-aware sizes incomplete");
                       });
  run("density_weights_rbf", [&] {
                         const auto search = psx::make_kd_tree_search<CGAL::Parallel_tag>(points);
                         const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(search);
                         if(weights.frames.size() != n)
                           throw std::runtime_error("density weights incomplete");
                       });
  std::string vsa_detail;
  run("vsa_5_floods", [&] {
                         const auto segmentation = psx::vsa_segment_point_set<CGAL::Parallel_tag>(
                           points, psx::parameters::normal_map(normal_map)
                                     .number_of_iterations(long(vsa_floods))
                                     // the thesis's metric and κ, as the manual's figures were measured
                                     .vsa_metric(psx::Vsa_metric::normal)
                                     .vsa_kappa_measure(psx::Vsa_kappa_measure::mean)
                                     .vsa_kappa(0.1));
                         if(segmentation.labels.size() != n)
                           throw std::runtime_error("VSA incomplete");
                         vsa_detail = std::to_string(segmentation.proxies.size()) + " proxies, " +
                                      std::to_string(segmentation.floods) + " floods";
                       });
  if(!vsa_detail.empty())
    results.back().second.detail = vsa_detail;
  // Last: it moves the points (put back before each repetition).
  run(
    "nvt_one_iteration",
    [&] {
      psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points,
                                                     psx::parameters::normal_map(normal_map).number_of_iterations(1));
    },
    [&] {
      std::size_t i = 0;
      for(const auto item : points)
        points.point(item) = torus.points[i++];
    });
  return results;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t points = 1000000, factor = 10, repeat = 1;
  int threads = 2;
  bool json = false;
  std::vector<std::string> only;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--points" && i + 1 < argc)
      points = std::stoul(argv[++i]);
    else if(a == "--factor" && i + 1 < argc)
      factor = std::stoul(argv[++i]);
    else if(a == "--threads" && i + 1 < argc)
      threads = std::stoi(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc)
      repeat = std::stoul(argv[++i]);
    else if(a == "--only" && i + 1 < argc) {
      std::stringstream list(argv[++i]);
      for(std::string name; std::getline(list, name, ',');) {
        if(std::find(function_names.begin(), function_names.end(), name) == function_names.end()) {
          std::cerr << "scaling_benchmark: unknown function '" << name << "'\n";
          return 2;
        }
        only.push_back(name);
      }
    }
    else if(a == "--json")
      json = true;
    else {
      std::cerr << "usage: scaling_benchmark [--points 1000000] [--factor 10] [--threads 2] [--repeat 1] "
                   "[--only NAME,...] [--json]\n";
      return 2;
    }
  }
  if(points < 1000 || factor < 2 || threads < 1 || repeat < 1) {
    std::cerr << "scaling_benchmark: --points >= 1000, --factor >= 2, --threads >= 1 and --repeat >= 1\n";
    return 2;
  }
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  const auto small = run_all(points, repeat, only);
  const auto large = run_all(points * factor, repeat, only);
  if(json) {
    std::cout << "{\"points\": " << points << ", \"factor\": " << factor << ", \"threads\": " << threads
              << ", \"repeat\": " << repeat
              << ", \"first_touch_s_per_gib\": " << first_touch_seconds_per_gib() << ", \"results\": [";
    for(std::size_t f = 0; f < small.size(); ++f)
      std::cout << (f ? ", " : "") << "{\"function\": \"" << small[f].first << "\", \"seconds\": ["
                << small[f].second.seconds << ", " << large[f].second.seconds << "], \"bytes_per_point\": ["
                << small[f].second.bytes_per_point << ", " << large[f].second.bytes_per_point << "], \"time_ratio\": "
                << large[f].second.seconds / small[f].second.seconds << ", \"detail\": [\"" << small[f].second.detail
                << "\", \"" << large[f].second.detail << "\"]}";
    std::cout << "]}\n";
    return 0;
  }
  std::cout << "scaling from " << points << " to " << points * factor << " points on a torus, " << threads
            << " threads, best of " << repeat << "; first touch of fresh memory " << std::setprecision(2) << first_touch_seconds_per_gib()
            << " s/GiB\n"
            << std::left << std::setw(22) << "function" << std::right << std::setw(10) << "s (N)" << std::setw(12)
            << "s (" << factor << "N)" << std::setw(9) << "ratio" << std::setw(12) << "B/pt (N)" << std::setw(13)
            << "B/pt (" << factor << "N)" << std::setw(12) << "mem ratio\n";
  for(std::size_t f = 0; f < small.size(); ++f) {
    const Measure& s = small[f].second;
    const Measure& l = large[f].second;
    std::cout << std::left << std::setw(22) << small[f].first << std::right << std::fixed << std::setprecision(2)
              << std::setw(10) << s.seconds << std::setw(14) << l.seconds << std::setw(9) << l.seconds / s.seconds
              << std::setprecision(0) << std::setw(12) << s.bytes_per_point << std::setw(13) << l.bytes_per_point
              << std::setprecision(2) << std::setw(11)
              << (s.bytes_per_point > 0. ? double(factor) * l.bytes_per_point / s.bytes_per_point : 0.)
              << (s.detail.empty() ? "" : "   " + s.detail + " / " + l.detail) << "\n";
  }
  return 0;
}
