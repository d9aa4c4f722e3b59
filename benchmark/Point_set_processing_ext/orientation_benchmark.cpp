// Normal orientation: orient_normals() against CGAL's mst_orient_normals(), for quality on CGAL's
// sample scans and for speed side by side in one process.
//
//   orientation_benchmark [--points N] [--json] [--data DIR] [--figure-data DIR]
//
// Samples (with --data, the folder holding CGAL's points_3/): every file that ships normals;
// unoriented PCA normals (k = 16) as psx estimates them, then each orientation with k = 16. The
// share of points whose sign agrees with the file's normal, and the normals CGAL leaves
// unoriented (they count as agreeing by chance, as they are). circles.ply and point_set_2.xyz are
// planar curves whose normals lie in their plane: no surface normal agrees with them, so they
// are left out.
//
// Speed: N points (default 10^6) uniformly random on a torus (R = 1, r = 0.3) in random order,
// Gaussian noise of 0.3 mean spacings along the normal, PCA normals (k = 16) computed once
// outside the timing. Each contender copies the points and normals and builds its own search
// structures inside the timing. Ours on 1 and 2 threads (TBB); CGAL's MST is sequential, timed
// once per thread count as the reference of that count. Best of 3, taking turns. Ratios are
// time(ours) / time(CGAL); the share of normals agreeing with the exact outward ones is printed
// beside them.
//
// --figure-data DIR writes, for oni and hippo1, x y z and whether each orientation agrees with
// the file (scripts/plot_orientation.py draws the manual's figure from them).
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;

namespace {

constexpr unsigned int k = 16;

Point_set with_pca_normals(const std::vector<Point>& points)
{
  Point_set set;
  set.add_normal_map();
  for(const Point& p : points)
    set.insert(p);
  psx::estimate_pca_normals<CGAL::Parallel_tag>(set, k, psx::parameters::normal_map(set.normal_map()));
  return set;
}

template <typename ConcurrencyTag>
psx::Normal_orientation_report oriented(Point_set& set, psx::Normal_orientation method)
{
  return psx::orient_normals<ConcurrencyTag>(set, k, psx::parameters::normal_map(set.normal_map()).normal_orientation(method));
}

std::vector<bool> agreement(const Point_set& set, const std::vector<Vector>& truth)
{
  std::vector<bool> agrees(truth.size());
  for(std::size_t i = 0; i < truth.size(); ++i)
    agrees[i] = set.normal(Point_set::Index(i)) * truth[i] > 0.;
  return agrees;
}

double share(const std::vector<bool>& agrees)
{
  return double(std::count(agrees.begin(), agrees.end(), true)) / double(agrees.size());
}

struct Sample_row
{
  std::string file;
  std::size_t points = 0, components = 0, cgal_unoriented = 0;
  double ours = 0., cgal = 0.;
};

std::vector<Sample_row> sample_rows(const std::string& data, const std::string& figure_data)
{
  std::vector<Sample_row> rows;
  for(const char* file : {"hippo1.ply", "hippo2.ply", "oni.ply", "kitten.xyz", "ball.ply", "spheres.ply", "building.ply",
                          "point_set_3.xyz", "sphere926.pwn", "sphere_1k.xyz", "before_upsample.xyz",
                          "fin90_with_PCA_normals.xyz"}) {
    Point_set input;
    if(!CGAL::IO::read_point_set(data + "/points_3/" + file, input) || !input.has_normal_map()) {
      std::cerr << "orientation_benchmark: cannot read " << data << "/points_3/" << file << " with normals\n";
      continue;
    }
    const std::vector<Vector> truth(input.normals().begin(), input.normals().end());
    const Point_set start = with_pca_normals({input.points().begin(), input.points().end()});
    Point_set ours = start, cgal = start;
    const auto ours_report = oriented<CGAL::Parallel_tag>(ours, psx::Normal_orientation::every_component);
    const auto cgal_report = oriented<CGAL::Parallel_tag>(cgal, psx::Normal_orientation::cgal_mst);
    const std::vector<bool> ours_agree = agreement(ours, truth), cgal_agree = agreement(cgal, truth);
    rows.push_back({file, truth.size(), ours_report.number_of_components, cgal_report.unoriented_points.size(),
                    share(ours_agree), share(cgal_agree)});
    if(!figure_data.empty() && (std::string(file) == "oni.ply" || std::string(file) == "hippo1.ply")) {
      std::ofstream out(figure_data + "/orientation_" + std::string(file).substr(0, std::string(file).find('.')) + ".txt");
      out << "# x y z ours_agrees cgal_agrees\n" << std::setprecision(9);
      for(std::size_t i = 0; i < truth.size(); ++i)
        out << input.point(Point_set::Index(i)) << ' ' << ours_agree[i] << ' ' << cgal_agree[i] << '\n';
    }
  }
  return rows;
}

} // namespace

int main(int argc, char** argv)
{
  psx_benchmark::Options options;
  std::string data, figure_data;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--points") && i + 1 < argc)
      options.points = std::stoul(argv[++i]);
    else if(!std::strcmp(argv[i], "--json"))
      options.json = true;
    else if(!std::strcmp(argv[i], "--data") && i + 1 < argc)
      data = argv[++i];
    else if(!std::strcmp(argv[i], "--figure-data") && i + 1 < argc)
      figure_data = argv[++i];
    else {
      std::cerr << "usage: orientation_benchmark [--points N] [--json] [--data DIR] [--figure-data DIR]\n";
      return 2;
    }
  }

  const std::vector<Sample_row> rows = data.empty() ? std::vector<Sample_row>() : sample_rows(data, figure_data);

  const std::size_t n = options.points;
  auto torus = psx::generate_torus(n, 1., 0.3, 2026);
  psx::add_gaussian_noise(torus, 0.3, psx::Noise_direction::along_normal, 2026); // in mean spacings
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(2026));
  std::vector<Point> points(n);
  std::vector<Vector> truth(n);
  for(std::size_t i = 0; i < n; ++i) {
    points[i] = torus.points[order[i]];
    truth[i] = torus.normals[order[i]];
  }
  const Point_set start = with_pca_normals(points);

  const int repeats = 3;
  std::map<std::string, double> t, agree;
  for(int threads : {1, 2}) {
    const std::string T = std::to_string(threads);
    std::vector<std::pair<std::string, std::function<Point_set()>>> runs;
    const auto add_runs = [&](auto tag) {
      using Tag = decltype(tag);
      runs.push_back({"ours", [&] {
                        Point_set set = start;
                        oriented<Tag>(set, psx::Normal_orientation::every_component);
                        return set;
                      }});
      runs.push_back({"cgal", [&] {
                        Point_set set = start;
                        CGAL::mst_orient_normals(set, k, set.parameters());
                        return set;
                      }});
    };
    if(threads == 1)
      add_runs(CGAL::Sequential_tag());
    else
      add_runs(CGAL::Parallel_tag());
    std::vector<std::function<void()>> contenders;
    for(auto& [name, run] : runs)
      contenders.push_back([&, name = name, run = run] {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        const Point_set set = run();
        // CGAL's MST moves the points it cannot orient to the end; here all are in one component.
        std::size_t agreeing = 0;
        for(auto it = set.begin(); it != set.end(); ++it)
          agreeing += set.normal(*it) * truth[*it] > 0.;
        agree[name + T] = double(agreeing) / double(n);
      });
    const std::vector<double> best = psx_benchmark::best_seconds_taking_turns(contenders, repeats);
    for(std::size_t c = 0; c < runs.size(); ++c)
      t[runs[c].first + T] = best[c];
  }

  if(options.json) {
    std::cout << std::setprecision(4) << "{\"points\": " << n << ", \"vs_cgal_mst_1_thread\": " << t["ours1"] / t["cgal1"]
              << ", \"vs_cgal_mst_2_threads\": " << t["ours2"] / t["cgal2"]
              << ", \"two_thread_speedup\": " << t["ours1"] / t["ours2"] << ", \"ours_agreement\": " << agree["ours1"]
              << ", \"cgal_agreement\": " << agree["cgal1"];
    for(const Sample_row& row : rows)
      std::cout << ", \"" << row.file.substr(0, row.file.find('.')) << "\": {\"ours\": " << row.ours << ", \"cgal\": " << row.cgal
                << ", \"components\": " << row.components << "}";
    std::cout << "}\n";
    return 0;
  }
  if(!rows.empty()) {
    std::cout << "orientation_benchmark: CGAL's sample scans, PCA normals k = 16, orientation k = 16; share of signs "
                 "agreeing with the file's normals\n\n"
              << "| sample | points | components | orient_normals | CGAL mst_orient_normals | left unoriented by CGAL |\n"
              << "|---|---|---|---|---|---|\n";
    for(const Sample_row& row : rows)
      std::cout << "| " << row.file << " | " << row.points << " | " << row.components << " | " << std::fixed
                << std::setprecision(4) << row.ours << " | " << row.cgal << " | " << row.cgal_unoriented << " |\n";
    std::cout << "\n";
  }
  std::cout << std::defaultfloat << "orientation_benchmark: " << n << " points on a noisy torus, PCA normals k = 16, best of "
            << repeats << ", CGAL " << CGAL_VERSION_STR << "\n\n"
            << "| contender | threads | seconds | / CGAL | agreeing with the true normals |\n|---|---|---|---|---|\n";
  for(int threads : {1, 2})
    for(const char* name : {"ours", "cgal"}) {
      const std::string key = name + std::to_string(threads);
      std::cout << "| " << (std::string(name) == "ours" ? "orient_normals (every component)" : "CGAL mst_orient_normals")
                << " | " << threads << " | " << std::setprecision(3) << t[key] << " | " << t[key] / t["cgal" + std::to_string(threads)]
                << " | " << std::setprecision(5) << agree[key] << " |\n";
    }
  std::cout << "\ntwo-thread speed-up of ours: " << std::setprecision(3) << t["ours1"] / t["ours2"] << "\n";
  return 0;
}
