// The neighborhood layer from Python: the search objects (k-d tree and grid back ends) with the
// five definitions of §1.1, and the one-call k nearest neighbors, as CSR arrays.
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <cmath>
#include <memory>

namespace psx_python {

namespace {

// The k-d tree of `positions`, built on both cores or one.
std::unique_ptr<psx::Kd_tree_search<Kernel>> make_kd_search(const std::vector<Point>& positions, const Threads& threads)
{
  using Search = psx::Kd_tree_search<Kernel>;
  std::unique_ptr<Search> search;
  threads.run([&] {
    search = threads.parallel() ? std::make_unique<Search>(positions, psx::defaults::bucket_size,
                                                           psx::Point_layout::spatial_order, CGAL::Parallel_tag())
                                : std::make_unique<Search>(positions);
  });
  return search;
}

// The k nearest, whose lists all have min(k, n - 1) entries (as compute_neighborhoods() lays them
// out): written straight into the numpy arrays, row i at i k. Through Neighborhoods the lists
// would be written twice, and the binding took 1.09-1.16 times the C++ call at 10^6 points.
template <typename Search>
py::tuple fixed_size_csr(const Search& search, const psx::Neighborhood& definition, const Threads& threads)
{
  const std::size_t n = search.size();
  const std::size_t k = (std::min)(definition.k(), n - 1);
  py::array_t<std::int64_t> offsets = package_array<std::int64_t>({py::ssize_t(n + 1)});
  py::array_t<std::int64_t> indices = package_array<std::int64_t>({py::ssize_t(n * k)});
  py::array_t<double> distances = package_array<double>({py::ssize_t(n * k)});
  std::int64_t* o = offsets.mutable_data();
  std::int64_t* ix = indices.mutable_data();
  double* d = distances.mutable_data();
  run_released(threads, [&](auto tag, const auto& callback) {
    for(std::size_t i = 0; i <= n; ++i)
      o[i] = std::int64_t(i * k);
    // The points are visited in the search's spatial order and their rows written in input
    // order, all over the arrays: the rows of the next point are prefetched while this one's
    // neighbors are found (without, the stores' cache misses cost 0.19 s of 2.4 at 10^6
    // random points on one thread).
    const auto& order = search.spatial_order();
    const auto prefetch_row = [&](std::size_t i) {
      for(std::size_t byte = 0; byte < k * 8; byte += 64) {
        __builtin_prefetch(reinterpret_cast<const char*>(ix + i * k) + byte, 1);
        __builtin_prefetch(reinterpret_cast<const char*>(d + i * k) + byte, 1);
      }
    };
    psx::internal::for_each_neighborhood_in_spatial_order<decltype(tag)>(
      search, definition,
      [&](std::size_t s, std::size_t i, const std::vector<psx::Neighbor>& neighbors) {
        if(s + 1 < n)
          prefetch_row(order[s + 1]);
        for(std::size_t j = 0; j < k; ++j) {
          ix[i * k + j] = neighbors[j].index;
          d[i * k + j] = std::sqrt(neighbors[j].squared_distance);
        }
      },
      callback);
  });
  return py::make_tuple(offsets, indices, distances);
}

// One neighborhood definition over a whole search, as CSR arrays in input order: offsets
// (n + 1), indices and Euclidean distances (one per neighbor, nearest first).
template <typename Search>
py::tuple csr_neighborhoods(const Search& search, const psx::Neighborhood& definition, const Threads& threads)
{
  if(definition.has_fixed_size())
    return fixed_size_csr(search, definition, threads);
  psx::Neighborhoods lists;
  run_released(threads, [&](auto tag, const auto& callback) {
    lists = psx::compute_neighborhoods<decltype(tag)>(search, definition, callback);
  });
  return csr_arrays(
    lists,
    [](std::size_t, const psx::Neighborhoods::Range& neighbors, std::size_t j) {
      return std::sqrt(neighbors.squared_distance(j));
    },
    threads);
}

// The five definitions of §1.1 as methods of a search class (KdTreeSearch, GridSearch).
template <typename Search, typename Class>
void add_neighborhood_methods(Class& c)
{
  const char* csr = "Returns (offsets, indices, distances): int64 (n + 1,), int64 (m,), float64 (m,); the "
                    "neighbors of point i are indices[offsets[i]:offsets[i + 1]], nearest first, itself "
                    "excluded. Ctrl-C cancels (KeyboardInterrupt).";
  c.def_property_readonly("size", [](const Search& s) { return s.size(); }, "number of points");
  c.def(
    "k_nearest",
    [](const Search& s, long k, long threads) {
      return csr_neighborhoods(s, psx::Neighborhood::k_nearest(checked_count(k, "k")), Threads(threads));
    },
    py::arg("k"), py::arg("threads") = 0, (std::string("The k nearest neighbors (1.1). ") + csr).c_str());
  c.def(
    "radius",
    [](const Search& s, double radius, long threads) {
      return csr_neighborhoods(s, psx::Neighborhood::radius(radius), Threads(threads));
    },
    py::arg("radius"), py::arg("threads") = 0,
    (std::string("All points within the closed ball of `radius` (1.4). ") + csr).c_str());
  c.def(
    "k_nearest_in_radius",
    [](const Search& s, long k, double radius, long threads) {
      return csr_neighborhoods(s, psx::Neighborhood::k_nearest_in_radius(checked_count(k, "k"), radius), Threads(threads));
    },
    py::arg("k"), py::arg("radius"), py::arg("threads") = 0,
    (std::string("The k nearest within `radius` (1.6), 0 to k per point. ") + csr).c_str());
  c.def(
    "relaxed_k_nearest",
    [](const Search& s, long k, double epsilon_r, double epsilon_m, long threads) {
      return csr_neighborhoods(s, psx::Neighborhood::relaxed_k_nearest(checked_count(k, "k"), epsilon_r, epsilon_m),
                               Threads(threads));
    },
    py::arg("k"), py::arg("epsilon_r") = psx::defaults::relaxation_epsilon,
    py::arg("epsilon_m") = psx::defaults::machine_epsilon, py::arg("threads") = 0,
    (std::string("The relaxed k nearest (1.7): ties within epsilon_r of the k-th distance join. ") + csr).c_str());
  c.def(
    "relaxed_radius",
    [](const Search& s, double radius, double epsilon_r, double epsilon_m, long threads) {
      return csr_neighborhoods(s, psx::Neighborhood::relaxed_radius(radius, epsilon_r, epsilon_m), Threads(threads));
    },
    py::arg("radius"), py::arg("epsilon_r") = psx::defaults::relaxation_epsilon,
    py::arg("epsilon_m") = psx::defaults::machine_epsilon, py::arg("threads") = 0,
    (std::string("The relaxed radius neighborhood (1.8). ") + csr).c_str());
}

} // namespace

void bind_neighborhoods(py::module_& m)
{
  // A definition as a value, for the functions that take one (`neighborhood=`).
  py::class_<psx::Neighborhood>(m, "Neighborhood",
                                "One of the five neighborhood definitions of §1.1, as a value for `neighborhood=`.")
    .def_static(
      "k_nearest", [](long k) { return psx::Neighborhood::k_nearest(checked_count(k, "k")); }, py::arg("k"),
      "The k nearest (1.1).")
    .def_static(
      "radius", [](double radius) { return psx::Neighborhood::radius(radius); }, py::arg("radius"),
      "The closed ball of `radius` (1.4).")
    .def_static(
      "k_nearest_in_radius",
      [](long k, double radius) { return psx::Neighborhood::k_nearest_in_radius(checked_count(k, "k"), radius); },
      py::arg("k"), py::arg("radius"), "The k nearest within `radius` (1.6).")
    .def_static(
      "relaxed_k_nearest",
      [](long k, double epsilon_r, double epsilon_m) {
        return psx::Neighborhood::relaxed_k_nearest(checked_count(k, "k"), epsilon_r, epsilon_m);
      },
      py::arg("k"), py::arg("epsilon_r") = psx::defaults::relaxation_epsilon,
      py::arg("epsilon_m") = psx::defaults::machine_epsilon, "The relaxed k nearest (1.7).")
    .def_static("relaxed_radius", &psx::Neighborhood::relaxed_radius, py::arg("radius"),
                py::arg("epsilon_r") = psx::defaults::relaxation_epsilon,
                py::arg("epsilon_m") = psx::defaults::machine_epsilon, "The relaxed radius neighborhood (1.8).")
    .def_property_readonly("k", &psx::Neighborhood::k, "k (0 for the radius kinds)")
    .def_property_readonly(
      "radius_value", [](const psx::Neighborhood& n) { return n.radius(); }, "the radius (0 for the k-only kinds)")
    .def("__repr__", [](const psx::Neighborhood& n) {
      static const char* names[] = {"k_nearest", "radius", "k_nearest_in_radius", "relaxed_k_nearest", "relaxed_radius"};
      return "Neighborhood." + std::string(names[int(n.kind())]) + "(k=" + std::to_string(n.k()) +
             ", radius=" + std::to_string(n.radius()) + ")";
    });
  using Kd_search = psx::Kd_tree_search<Kernel>;
  py::class_<Kd_search> kd(m, "KdTreeSearch",
                           "The exact back end: CGAL's Kd_tree over a copy of the points, in a spatial order. "
                           "Build once, query many times.");
  kd.def(py::init([](const Coordinates& points, long threads) {
           std::vector<Point> positions = points_of(points);
           py::gil_scoped_release release;
           return make_kd_search(positions, Threads(threads));
         }),
         py::arg("points"), py::arg("threads") = 0, "points: (n, 3) float64 (copied).");
  add_neighborhood_methods<Kd_search>(kd);
  using Grid = psx::Grid_search<Kernel>;
  py::class_<Grid> grid(m, "GridSearch",
                        "The neighborhood grid of ch. 3 as a back end: approximate neighborhoods from the "
                        "`ring` cells around each point's cell.");
  grid.def(py::init([](const Coordinates& points, long ring) {
             std::vector<Point> positions = points_of(points);
             const std::size_t rings = checked_count(ring, "ring");
             py::gil_scoped_release release;
             return std::make_unique<Grid>(positions, rings);
           }),
           py::arg("points"), py::arg("ring") = 1, "points: (n, 3) float64, at least 2 (copied); ring >= 1.");
  add_neighborhood_methods<Grid>(grid);
  m.def(
    "k_nearest_neighbors",
    [](const Coordinates& points, long k, long thread_count) {
      const std::size_t count = checked_count(k, "k");
      const Threads threads(thread_count);
      std::vector<Point> positions = points_of(points);
      std::unique_ptr<Kd_search> search;
      {
        py::gil_scoped_release release;
        search = make_kd_search(positions, threads);
      }
      return csr_neighborhoods(*search, psx::Neighborhood::k_nearest(count), threads);
    },
    py::arg("points"), py::arg("k"), py::arg("threads") = 0,
    "Each point's k nearest neighbors, itself excluded, nearest first, as CSR arrays.\n\n"
    "Returns (offsets (n + 1,) int64, indices (n k,) int64, distances (n k,) float64): the\n"
    "neighbors of point i are indices[offsets[i]:offsets[i + 1]], at Euclidean distances\n"
    "distances[...]. Fewer than k when the set has fewer than k + 1 points. Raises ValueError\n"
    "for k < 1; Ctrl-C cancels it (KeyboardInterrupt).");
}

} // namespace psx_python
