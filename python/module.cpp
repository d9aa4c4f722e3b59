// The Python module point_set_processing_ext._core: the package's functions on numpy arrays.
// Points come in as (n, 3) float64 arrays, read in place through a property map (no copy of the
// caller's array beyond the one the k-d tree makes of every input); the work runs without the GIL.
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/version.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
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

// k of the Python call, checked as the C++ layer names it.
unsigned int checked_k(long k)
{
  if(k < 1)
    throw std::invalid_argument("`k` must be >= 1, got " + std::to_string(k));
  return unsigned(k);
}

py::array_t<double> estimate_pca_normals(const Coordinates& points, long k, bool parallel)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  if(k < 2)
    throw std::invalid_argument("`k` must be >= 2, got " + std::to_string(k));
  py::array_t<double> normals({py::ssize_t(n), py::ssize_t(3)});
  double* out = normals.mutable_data();
  {
    py::gil_scoped_release release;
    std::vector<std::size_t> range = index_range(n);
    const auto np = psx::parameters::point_map(Array_point_map{rows}).normal_map(Array_vector_map{out});
    if(parallel)
      psx::estimate_pca_normals<CGAL::Parallel_tag>(range, unsigned(k), np);
    else
      psx::estimate_pca_normals<CGAL::Sequential_tag>(range, unsigned(k), np);
  }
  return normals;
}

py::tuple k_nearest_neighbors(const Coordinates& points, long k, bool parallel)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  const unsigned int count = checked_k(k);
  std::vector<Point> positions;
  psx::Neighborhoods lists;
  {
    py::gil_scoped_release release;
    positions.reserve(n);
    for(std::size_t i = 0; i < n; ++i)
      positions.push_back(get(Array_point_map{rows}, i));
    if(parallel) {
      const psx::Kd_tree_search<Kernel> search(positions, psx::defaults::bucket_size, psx::Point_layout::spatial_order,
                                               CGAL::Parallel_tag());
      lists = psx::compute_neighborhoods<CGAL::Parallel_tag>(search, psx::Neighborhood::k_nearest(count));
    } else {
      const psx::Kd_tree_search<Kernel> search(positions);
      lists = psx::compute_neighborhoods<CGAL::Sequential_tag>(search, psx::Neighborhood::k_nearest(count));
    }
  }
  py::array_t<std::int64_t> offsets(py::ssize_t(n + 1));
  py::array_t<std::int64_t> indices(py::ssize_t(lists.total_size()));
  py::array_t<double> distances(py::ssize_t(lists.total_size()));
  std::int64_t* o = offsets.mutable_data();
  std::int64_t* ix = indices.mutable_data();
  double* d = distances.mutable_data();
  {
    py::gil_scoped_release release;
    std::size_t at = 0;
    for(std::size_t i = 0; i < n; ++i) { // rows in input order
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

} // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "Point_set_processing_ext: point-set-surface processing on numpy arrays.";
  m.attr("__version__") = PSX_VERSION_STRING;
  m.def("estimate_pca_normals", &estimate_pca_normals, py::arg("points"), py::arg("k") = psx::defaults::pca_k,
        py::arg("parallel") = true,
        "Unoriented unit normals by PCA of each point and its k nearest neighbors (k + 1 points).\n\n"
        "points: (n, 3) float64 (other dtypes are converted). k: neighbors, >= 2 (default 16).\n"
        "Returns (n, 3) float64 in input order; zero where the neighborhood is degenerate.\n"
        "Raises ValueError naming the parameter for k < 2 or a bad shape, and for empty or\n"
        "non-finite input. Equals `psx normals --method pca --k K --orient none`.");
  m.def("k_nearest_neighbors", &k_nearest_neighbors, py::arg("points"), py::arg("k"), py::arg("parallel") = true,
        "Each point's k nearest neighbors, itself excluded, nearest first, as CSR arrays.\n\n"
        "Returns (offsets (n + 1,) int64, indices (n k,) int64, distances (n k,) float64): the\n"
        "neighbors of point i are indices[offsets[i]:offsets[i + 1]], at Euclidean distances\n"
        "distances[...]. Fewer than k when the set has fewer than k + 1 points.");
}
