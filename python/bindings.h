// The parts every binding file of the Python module shares: the array property maps, the
// checks of array shapes and counts, `threads=` and Ctrl-C, and the conversions of results to
// numpy arrays.
#ifndef PSX_PYTHON_BINDINGS_H
#define PSX_PYTHON_BINDINGS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/internal/uninitialized_vector.h>
#include <CGAL/Point_set_processing_ext/internal/validation.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/task_arena.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace psx_python {

namespace py = pybind11;
namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;


// Float64 arrays, C order; numpy converts other dtypes and strides on the way in (forcecast).
using Coordinates = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Row i of an (n, 3) array as a Point or Vector (`Value`): the PointRange of the package's
// functions is the index range 0..n-1 with these maps. Read only: inputs, whose array may be read
// only (a memory map).
template <typename Value>
struct Array_row_input_map
{
  using key_type = std::size_t;
  using value_type = Value;
  using reference = Value;
  using category = boost::readable_property_map_tag;
  const double* rows;
  friend Value get(const Array_row_input_map& map, std::size_t i)
  {
    return Value(map.rows[3 * i], map.rows[3 * i + 1], map.rows[3 * i + 2]);
  }
};

// The same, writable: outputs, written into a new array (the caller's stays untouched).
template <typename Value>
struct Array_row_map
{
  using key_type = std::size_t;
  using value_type = Value;
  using reference = Value;
  using category = boost::read_write_property_map_tag;
  double* rows;
  friend Value get(const Array_row_map& map, std::size_t i) { return get(Array_row_input_map<Value>{map.rows}, i); }
  friend void put(const Array_row_map& map, std::size_t i, const Value& v)
  {
    map.rows[3 * i] = v.x();
    map.rows[3 * i + 1] = v.y();
    map.rows[3 * i + 2] = v.z();
  }
};

using Array_point_map = Array_row_input_map<Point>;
using Array_vector_input_map = Array_row_input_map<Vector>;
using Array_point_output_map = Array_row_map<Point>;
using Array_vector_map = Array_row_map<Vector>;

// One value per point into a 1-d array (labels).
template <typename T>
struct Array_value_map
{
  using key_type = std::size_t;
  using value_type = T;
  using reference = T&;
  using category = boost::lvalue_property_map_tag;
  T* values;
  friend T& get(const Array_value_map& map, std::size_t i) { return map.values[i]; }
  friend void put(const Array_value_map& map, std::size_t i, const T& value) { map.values[i] = value; }
};

// The points of an (n, 3) array, checked: a wrong shape is the caller's error, named.
inline const double* rows_of(const Coordinates& points, const char* name)
{
  if(points.ndim() != 2 || points.shape(1) != 3)
    throw std::invalid_argument("`" + std::string(name) + "` must have shape (n, 3), got ndim " +
                                std::to_string(points.ndim()));
  return points.data();
}

inline std::vector<std::size_t> index_range(std::size_t n)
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
inline std::size_t checked_count(long value, const char* name)
{
  psx::internal::require(value >= 1, name, ">= 1", value);
  return std::size_t(value);
}

// A default for a docstring, as short as it prints (0.3, not 0.300000).
inline std::string text_of(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

// A count from Python that the C++ layer checks further: negative values are refused here, named
// (they would not convert to an unsigned type).
inline std::size_t non_negative(long value, const char* name)
{
  psx::internal::require(value >= 0, name, ">= 0", value);
  return std::size_t(value);
}

inline std::vector<Point> points_of(const Coordinates& points)
{
  const double* rows = rows_of(points, "points");
  std::vector<Point> positions;
  positions.reserve(std::size_t(points.shape(0)));
  for(std::size_t i = 0; i < std::size_t(points.shape(0)); ++i)
    positions.push_back(get(Array_point_map{rows}, i));
  return positions;
}

// Runs `work(tag, callback)` without the GIL on the threads `threads` asks for, with the
// Sequential_tag or Parallel_tag value and the Ctrl-C callback; raises KeyboardInterrupt (with the
// GIL again) if the user interrupted it. C++ exceptions pass through (ValueError for
// std::invalid_argument).
template <typename Work>
void run_released(const Threads& threads, const Work& work)
{
  Interruption interruption;
  {
    py::gil_scoped_release release;
    threads.run([&] {
      if(threads.parallel())
        work(CGAL::Parallel_tag(), interruption.callback());
      else
        work(CGAL::Sequential_tag(), interruption.callback());
    });
  }
  interruption.raise_if_interrupted();
}

// A named parameter's value from Python, None for "left out" (the package's default applies).
template <typename T>
psx::Optional_parameter<T> optional(const std::optional<T>& value)
{
  return psx::Optional_parameter<T>{value};
}

// The rows of an optional (n, 3) array, checked against the number of points; nullptr for None.
inline const double* optional_rows(const std::optional<Coordinates>& values, const char* name, std::size_t n)
{
  if(!values)
    return nullptr;
  rows_of(*values, name);
  psx::internal::require(std::size_t(values->shape(0)) == n, name, "as many rows as `points`", values->shape(0));
  return values->data();
}

// A new, uninitialized numpy array of `shape` whose memory comes from the package's allocator of
// large arrays (2 MiB aligned, huge pages on Linux, as the C++ layer's own) and is freed with the
// array. In numpy's own memory the first-touch page faults of the outputs of 16 nearest neighbors
// at 10^6 points (256 MB) took up to 0.35 s, a third of the query time.
template <typename T>
py::array_t<T> package_array(const std::vector<py::ssize_t>& shape)
{
  std::size_t count = 1;
  for(const py::ssize_t extent : shape)
    count *= std::size_t(extent);
  using Storage = psx::internal::Uninitialized_vector<T>;
  auto storage = std::make_unique<Storage>((std::max)(count, std::size_t(1))); // a non-null pointer for numpy
  T* data = storage->data();
  py::capsule owner(storage.get(), [](void* p) { delete static_cast<Storage*>(p); });
  storage.release();
  return py::array_t<T>(shape, data, owner);
}

// Results as numpy arrays (copies of the C++ vectors).
template <typename T>
py::array_t<T> array_of(const std::vector<T>& values)
{
  py::array_t<T> result(py::ssize_t(values.size()));
  std::copy(values.begin(), values.end(), result.mutable_data());
  return result;
}

inline py::array_t<double> rows_array(const std::vector<std::array<double, 3>>& rows)
{
  py::array_t<double> result({py::ssize_t(rows.size()), py::ssize_t(3)});
  double* out = result.mutable_data();
  for(const auto& row : rows)
    out = std::copy(row.begin(), row.end(), out);
  return result;
}

// Points or vectors (n, 3).
template <typename Value>
py::array_t<double> rows_array(const std::vector<Value>& values)
{
  py::array_t<double> result({py::ssize_t(values.size()), py::ssize_t(3)});
  for(std::size_t i = 0; i < values.size(); ++i)
    put(Array_row_map<Value>{result.mutable_data()}, i, values[i]);
  return result;
}

// A new (n, 3) float64 array.
inline py::array_t<double> new_rows(std::size_t n) { return package_array<double>({py::ssize_t(n), py::ssize_t(3)}); }

// Neighborhood lists as CSR arrays in input order: (offsets (n + 1,) int64, indices (m,) int64,
// values (m,) float64), where values[e] = value_at(i, neighbors, j) for the j-th neighbor of i.
// The offsets are summed first; the rows are then filled on the threads asked for (at 10^6
// points and k = 16 the 16 million entries cost a tenth of the query time on one thread).
template <typename ValueAt>
py::tuple csr_arrays(const psx::Neighborhoods& lists, const ValueAt& value_at, const Threads& threads = Threads(1))
{
  const std::size_t n = lists.size();
  py::array_t<std::int64_t> offsets = package_array<std::int64_t>({py::ssize_t(n + 1)});
  py::array_t<std::int64_t> indices = package_array<std::int64_t>({py::ssize_t(lists.total_size())});
  py::array_t<double> values = package_array<double>({py::ssize_t(lists.total_size())});
  std::int64_t* o = offsets.mutable_data();
  std::int64_t* ix = indices.mutable_data();
  double* v = values.mutable_data();
  {
    py::gil_scoped_release release;
    o[0] = 0;
    for(std::size_t i = 0; i < n; ++i)
      o[i + 1] = o[i] + std::int64_t(lists.neighbors(i).size());
    const auto fill = [&](std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end; ++i) {
        const psx::Neighborhoods::Range neighbors = lists.neighbors(i);
        for(std::size_t j = 0, at = std::size_t(o[i]); j < neighbors.size(); ++j, ++at) {
          ix[at] = neighbors.index(j);
          v[at] = value_at(i, neighbors, j);
        }
      }
    };
    threads.run([&] {
      if(threads.parallel())
        psx::internal::for_each_chunk<CGAL::Parallel_tag>(n, fill);
      else
        fill(0, n);
    });
  }
  return py::make_tuple(offsets, indices, values);
}

// The families of the module, one file each.
void bind_neighborhoods(py::module_& m);
void bind_normals(py::module_& m);
void bind_estimation(py::module_& m);
void bind_mls(py::module_& m);
void bind_denoising(py::module_& m);
void bind_vsa(py::module_& m);
void bind_metrics(py::module_& m);
void bind_reference_timing(py::module_& m);

} // namespace psx_python

#endif // PSX_PYTHON_BINDINGS_H
