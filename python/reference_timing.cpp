// The C++ calls the binding benchmark compares the module with, timed in the same process: what a
// C++ user of the package pays for the same result on a std::vector of points (the module's
// submodule _reference, not part of the documented interface).
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/property_map.h>

#include <chrono>
#include <utility>

namespace psx_python {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

void bind_reference_timing(py::module_& m)
{
  py::module_ reference = m.def_submodule("_reference", "C++ reference timings of the binding benchmark.");
  reference.def(
    "pca_normals_seconds",
    [](const Coordinates& points, long k, long thread_count) {
      // The points as a C++ caller holds them (copied before the clock starts).
      using Item = std::pair<Point, Vector>;
      const std::vector<Point> positions = points_of(points);
      std::vector<Item> items(positions.size());
      for(std::size_t i = 0; i < positions.size(); ++i)
        items[i].first = positions[i];
      const Threads threads(thread_count);
      double seconds = 0.;
      py::gil_scoped_release release;
      threads.run([&] {
        const auto np = psx::parameters::point_map(CGAL::First_of_pair_property_map<Item>())
                          .normal_map(CGAL::Second_of_pair_property_map<Item>());
        const Clock::time_point start = Clock::now();
        if(threads.parallel())
          psx::estimate_pca_normals<CGAL::Parallel_tag>(items, unsigned(k), np);
        else
          psx::estimate_pca_normals<CGAL::Sequential_tag>(items, unsigned(k), np);
        seconds = seconds_since(start);
      });
      return seconds;
    },
    py::arg("points"), py::arg("k"), py::arg("threads") = 0,
    "Seconds of estimate_pca_normals on a std::vector of (point, normal) pairs.");
  reference.def(
    "k_nearest_seconds",
    [](const Coordinates& points, long k, long thread_count) {
      const std::vector<Point> positions = points_of(points);
      const Threads threads(thread_count);
      double seconds = 0.;
      py::gil_scoped_release release;
      threads.run([&] {
        const Clock::time_point start = Clock::now();
        const psx::Neighborhoods lists =
          threads.parallel()
            ? psx::compute_neighborhoods<CGAL::Parallel_tag>(psx::make_kd_tree_search<CGAL::Parallel_tag>(positions),
                                                             psx::Neighborhood::k_nearest(std::size_t(k)))
            : psx::compute_neighborhoods<CGAL::Sequential_tag>(psx::make_kd_tree_search<CGAL::Sequential_tag>(positions),
                                                               psx::Neighborhood::k_nearest(std::size_t(k)));
        seconds = seconds_since(start);
        if(lists.size() != positions.size())
          seconds = -1.;
      });
      return seconds;
    },
    py::arg("points"), py::arg("k"), py::arg("threads") = 0,
    "Seconds of building the k-d tree and computing every point's k nearest (with distances).");
}

} // namespace psx_python
