// The Python module point_set_processing_ext._core: the package's functions on numpy arrays.
// Points come in as (n, 3) float64 arrays, read in place through a property map (no copy of the
// caller's array beyond the one the k-d tree makes of every input); the work runs without the GIL.
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/version.h>

#include <pybind11/numpy.h>
#include <tbb/task_arena.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;
namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

namespace {

// Float64 arrays, C order; numpy converts other dtypes and strides on the way in (forcecast).
using Coordinates = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Row i of an (n, 3) array as a point: the PointRange of the package's functions is the index
// range 0..n-1 with these maps.
struct Array_point_map
{
  using key_type = std::size_t;
  using value_type = Point;
  using reference = Point;
  using category = boost::readable_property_map_tag;
  const double* rows;
  friend Point get(const Array_point_map& map, std::size_t i)
  {
    return Point(map.rows[3 * i], map.rows[3 * i + 1], map.rows[3 * i + 2]);
  }
};

struct Array_vector_map
{
  using key_type = std::size_t;
  using value_type = Vector;
  using reference = Vector;
  using category = boost::read_write_property_map_tag;
  double* rows;
  friend Vector get(const Array_vector_map& map, std::size_t i)
  {
    return Vector(map.rows[3 * i], map.rows[3 * i + 1], map.rows[3 * i + 2]);
  }
  friend void put(const Array_vector_map& map, std::size_t i, const Vector& v)
  {
    map.rows[3 * i] = v.x();
    map.rows[3 * i + 1] = v.y();
    map.rows[3 * i + 2] = v.z();
  }
};

// The points of an (n, 3) array, checked: a wrong shape is the caller's error, named.
const double* rows_of(const Coordinates& points, const char* name)
{
  if(points.ndim() != 2 || points.shape(1) != 3)
    throw std::invalid_argument("`" + std::string(name) + "` must have shape (n, 3), got ndim " +
                                std::to_string(points.ndim()));
  return points.data();
}

std::vector<std::size_t> index_range(std::size_t n)
{
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  return indices;
}

// Ctrl-C during a long call. The package's progress callback polls Python's signal handlers and
// cancels the work when one raised (KeyboardInterrupt for SIGINT). It polls from the calling
// thread only: PyErr_CheckSignals does nothing on other threads, and the calling thread runs
// chunks of the parallel loops too, so it gets its turn.
class Interruption
{
public:
  Interruption() : m_caller(std::this_thread::get_id()) {}

  std::function<bool(double)> callback()
  {
    return [this](double) {
      if(!m_interrupted && std::this_thread::get_id() == m_caller) {
        py::gil_scoped_acquire gil;
        m_interrupted = PyErr_CheckSignals() != 0;
      }
      return !m_interrupted;
    };
  }

  /// With the GIL held again: raises the pending Python exception if a handler raised one.
  void raise_if_interrupted() const
  {
    if(m_interrupted)
      throw py::error_already_set();
  }

private:
  std::thread::id m_caller;
  std::atomic<bool> m_interrupted{false};
};

// `threads=` of the calls: 1 runs the Sequential_tag path; 0 (the default) the Parallel_tag path
// on every core; n > 1 the Parallel_tag path on at most n threads (a TBB arena of n).
class Threads
{
public:
  explicit Threads(long count) : m_count(count)
  {
    psx::internal::require(count >= 0, "threads", ">= 0 (0: every core, 1: sequential)", count);
  }
  bool parallel() const { return m_count != 1; }
  template <typename Work>
  void run(const Work& work) const
  {
    if(m_count <= 1) {
      work();
      return;
    }
    tbb::task_arena arena{static_cast<int>(m_count)};
    arena.execute(work);
  }

private:
  long m_count;
};

// A count from Python (a signed integer), checked as the C++ layer names it.
std::size_t checked_count(long value, const char* name)
{
  psx::internal::require(value >= 1, name, ">= 1", value);
  return std::size_t(value);
}

std::vector<Point> points_of(const Coordinates& points)
{
  const double* rows = rows_of(points, "points");
  std::vector<Point> positions;
  positions.reserve(std::size_t(points.shape(0)));
  for(std::size_t i = 0; i < std::size_t(points.shape(0)); ++i)
    positions.push_back(get(Array_point_map{rows}, i));
  return positions;
}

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

// One neighborhood definition over a whole search, as CSR arrays in input order: offsets
// (n + 1), indices and Euclidean distances (one per neighbor, nearest first).
template <typename Search>
py::tuple csr_neighborhoods(const Search& search, const psx::Neighborhood& definition, const Threads& threads)
{
  const std::size_t n = search.size();
  psx::Neighborhoods lists;
  Interruption interruption;
  {
    py::gil_scoped_release release;
    threads.run([&] {
      lists = threads.parallel()
                ? psx::compute_neighborhoods<CGAL::Parallel_tag>(search, definition, interruption.callback())
                : psx::compute_neighborhoods<CGAL::Sequential_tag>(search, definition, interruption.callback());
    });
  }
  interruption.raise_if_interrupted();
  py::array_t<std::int64_t> offsets(py::ssize_t(n + 1));
  py::array_t<std::int64_t> indices(py::ssize_t(lists.total_size()));
  py::array_t<double> distances(py::ssize_t(lists.total_size()));
  std::int64_t* o = offsets.mutable_data();
  std::int64_t* ix = indices.mutable_data();
  double* d = distances.mutable_data();
  {
    py::gil_scoped_release release;
    std::size_t at = 0;
    for(std::size_t i = 0; i < n; ++i) {
      o[i] = std::int64_t(at);
      const auto neighbors = lists.neighbors(i);
      for(std::size_t j = 0; j < neighbors.size(); ++j, ++at) {
        ix[at] = neighbors.index(j);
        d[at] = std::sqrt(neighbors.squared_distance(j));
      }
    }
    o[n] = std::int64_t(at);
  }
  return py::make_tuple(offsets, indices, distances);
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
    py::arg("k"), py::arg("threads") = 0, (std::string("The k nearest neighbors (1.3). ") + csr).c_str());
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

// Unoriented normals by one of the package's estimators, `estimate(tag, range, k, np)` with the
// Sequential_tag or Parallel_tag value: the estimators share their signature and checks.
template <typename Estimate>
py::array_t<double> normals_by(const Coordinates& points, long k, long thread_count, const Estimate& estimate)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  psx::internal::require(k >= 2, "k", ">= 2", k);
  const Threads threads(thread_count);
  py::array_t<double> normals({py::ssize_t(n), py::ssize_t(3)});
  double* out = normals.mutable_data();
  Interruption interruption;
  {
    py::gil_scoped_release release;
    std::vector<std::size_t> range = index_range(n);
    const auto np = psx::parameters::point_map(Array_point_map{rows})
                      .normal_map(Array_vector_map{out})
                      .callback(interruption.callback());
    threads.run([&] {
      if(threads.parallel())
        estimate(CGAL::Parallel_tag(), range, unsigned(k), np);
      else
        estimate(CGAL::Sequential_tag(), range, unsigned(k), np);
    });
  }
  interruption.raise_if_interrupted();
  return normals;
}

// Consistent signs for `normals` (not modified): the oriented copy and the report.
py::tuple orient_normals(const Coordinates& points, const Coordinates& normals, long k, const std::string& method,
                         long thread_count)
{
  const double* rows = rows_of(points, "points");
  rows_of(normals, "normals");
  const std::size_t n = std::size_t(points.shape(0));
  psx::internal::require(std::size_t(normals.shape(0)) == n, "normals", "as many rows as `points`", normals.shape(0));
  psx::internal::require(k >= 2, "k", ">= 2", k);
  psx::internal::require(method == "components" || method == "mst", "method", "\"components\" or \"mst\"", method);
  const Threads threads(thread_count);
  py::array_t<double> oriented({py::ssize_t(n), py::ssize_t(3)});
  std::copy(normals.data(), normals.data() + 3 * n, oriented.mutable_data());
  double* out = oriented.mutable_data();
  Interruption interruption;
  psx::Normal_orientation_report report;
  {
    py::gil_scoped_release release;
    std::vector<std::size_t> range = index_range(n);
    const auto np = psx::parameters::point_map(Array_point_map{rows})
                      .normal_map(Array_vector_map{out})
                      .normal_orientation(method == "mst" ? psx::Normal_orientation::cgal_mst
                                                          : psx::Normal_orientation::every_component)
                      .callback(interruption.callback());
    threads.run([&] {
      report = threads.parallel() ? psx::orient_normals<CGAL::Parallel_tag>(range, unsigned(k), np)
                                  : psx::orient_normals<CGAL::Sequential_tag>(range, unsigned(k), np);
    });
  }
  interruption.raise_if_interrupted();
  py::dict summary;
  summary["number_of_components"] = report.number_of_components;
  summary["component_sizes"] = report.component_sizes;
  summary["unoriented_points"] = report.unoriented_points;
  return py::make_tuple(oriented, summary);
}

} // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "Point_set_processing_ext: point-set-surface processing on numpy arrays.";
  m.attr("__version__") = PSX_VERSION_STRING;
  m.def(
    "estimate_pca_normals",
    [](const Coordinates& points, long k, long threads) {
      return normals_by(points, k, threads, [](auto tag, auto& range, unsigned count, const auto& np) {
        psx::estimate_pca_normals<decltype(tag)>(range, count, np);
      });
    },
    py::arg("points"), py::arg("k") = psx::defaults::pca_k, py::arg("threads") = 0,
    "Unoriented unit normals by PCA of each point and its k nearest neighbors (k + 1 points).\n\n"
    "points: (n, 3) float64 (other dtypes are converted). k: neighbors, >= 2 (default 16).\n"
    "Returns (n, 3) float64 in input order; zero where the neighborhood is degenerate.\n"
    "Raises ValueError naming the parameter for k < 2 or a bad shape, and for empty or\n"
    "non-finite input; Ctrl-C cancels it (KeyboardInterrupt). threads: 0 every core (TBB),\n"
    "1 sequential, n at most n. Equals `psx normals --method pca --k K --orient none`.");
  m.def(
    "estimate_robust_normals",
    [](const Coordinates& points, long k, long threads) {
      return normals_by(points, k, threads, [](auto tag, auto& range, unsigned count, const auto& np) {
        psx::estimate_robust_normals<decltype(tag)>(range, count, np);
      });
    },
    py::arg("points"), py::arg("k") = psx::defaults::pca_k, py::arg("threads") = 0,
    "Unoriented unit normals that stay on one face near sharp edges: a point whose PCA plane fits\n"
    "badly takes the best-fitting plane of a nearby neighborhood lying on its face, refined by one\n"
    "reweighted fit. Shapes, errors and threads as estimate_pca_normals.\n"
    "Equals `psx normals --method robust --k K --orient none`.");
  m.def("orient_normals", &orient_normals, py::arg("points"), py::arg("normals"), py::arg("k") = psx::defaults::pca_k,
        py::arg("method") = "components", py::arg("threads") = 0,
        "Consistent signs for unoriented normals. method \"components\" (the default) orients every\n"
        "connected component of the symmetric k-NN graph, outward by its extreme points; \"mst\" is\n"
        "CGAL's mst_orient_normals (the component of the highest point only). normals: (n, 3), not\n"
        "modified. Returns (oriented (n, 3) float64, report dict: number_of_components,\n"
        "component_sizes (largest first), unoriented_points (indices)). ValueError names a bad\n"
        "parameter; Ctrl-C cancels (KeyboardInterrupt).");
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
