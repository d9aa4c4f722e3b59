// MLS from Python (ch. 4 and 7): the projection of a whole set, the surface object with its
// projections of arbitrary points and its local charts, and the feature measures.
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/internal/parallel_chunks.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>

#include <memory>

namespace psx_python {

namespace {

using Surface = psx::Mls_surface<Kernel>;
using Chart = psx::Mls_chart<Kernel>;

// The parameters of Mls_surface as they come from Python: None (an empty optional) leaves one
// out, so that the C++ layer resolves it (the automatic radius, the adaptive default).
struct Mls_arguments
{
  std::optional<double> neighbor_radius;
  long mls_min_neighbors;
  double mls_radius_quantile;
  bool mls_per_point_radius;
  std::optional<bool> mls_adaptive_radius;
  double mls_adaptive_confidence;
  long degree_fitting;
  bool shape_aware;
  double sigmoid_a, sigmoid_b, mls_tolerance;
  long number_of_iterations;
};

template <typename NamedParameters>
auto with_mls_arguments(const NamedParameters& np, const Mls_arguments& a)
{
  return np.neighbor_radius(optional(a.neighbor_radius))
    .mls_min_neighbors(non_negative(a.mls_min_neighbors, "mls_min_neighbors"))
    .mls_radius_quantile(a.mls_radius_quantile)
    .mls_per_point_radius(a.mls_per_point_radius)
    .mls_adaptive_radius(optional(a.mls_adaptive_radius))
    .mls_adaptive_confidence(a.mls_adaptive_confidence)
    .degree_fitting(a.degree_fitting)
    .shape_aware(a.shape_aware)
    .sigmoid_a(a.sigmoid_a)
    .sigmoid_b(a.sigmoid_b)
    .mls_tolerance(a.mls_tolerance)
    .number_of_iterations(a.number_of_iterations);
}

// The keyword arguments of Mls_arguments, with the package's defaults, in its order.
auto mls_argument_list()
{
  return std::make_tuple(
    py::arg("neighbor_radius") = py::none(), py::arg("mls_min_neighbors") = long(psx::defaults::mls_min_neighbors),
    py::arg("mls_radius_quantile") = psx::defaults::mls_radius_quantile, py::arg("mls_per_point_radius") = false,
    py::arg("mls_adaptive_radius") = py::none(), py::arg("mls_adaptive_confidence") = psx::defaults::mls_adaptive_confidence,
    py::arg("degree_fitting") = long(psx::defaults::mls_degree), py::arg("shape_aware") = false,
    py::arg("sigmoid_a") = psx::defaults::sigmoid_a, py::arg("sigmoid_b") = psx::defaults::sigmoid_b,
    py::arg("mls_tolerance") = psx::defaults::mls_tolerance,
    py::arg("number_of_iterations") = long(psx::defaults::mls_max_iterations));
}

const std::string mls_argument_help =
  "neighbor_radius: r of θ (4.3) in units of length; None: automatic (§7.3), the mls_radius_quantile\n"
  "quantile of the radii giving each point mls_min_neighbors neighbors of weight >= 0.1. mls_per_point_radius:\n"
  "each point its own radius. mls_adaptive_radius: None for the default (adapt with the automatic radius\n"
  "only), Γ = mls_adaptive_confidence. degree_fitting: of the polynomial (4.4), 0 to " +
  std::to_string(psx::defaults::mls_max_degree) +
  ". shape_aware: θ times the sigmoid w^sig(sigmoid_a, sigmoid_b) of the\n"
  "normals (needs normals). mls_tolerance: step one stops when q moves less than this times r;\n"
  "number_of_iterations: its limit. Defaults are the C++ layer's (see the signature).";

// Calls `body(np)` with the normal map of `rows` in the list, or without one for nullptr (the
// C++ layer tells the two apart at compile time).
template <typename NamedParameters, typename Body>
void with_normals(const NamedParameters& np, const double* rows, const Body& body)
{
  if(rows)
    body(np.normal_map(Array_vector_input_map{rows}));
  else
    body(np);
}

// The arrays of many projections, by row.
py::dict projection_arrays(const std::vector<psx::Mls_projection<Kernel>>& projections)
{
  const std::size_t m = projections.size();
  const py::ssize_t count = py::ssize_t(m);
  py::array_t<double> points = new_rows(m), normals = new_rows(m);
  py::array_t<std::int8_t> status{count};
  py::array_t<std::int64_t> iterations{count}, support{count};
  py::array_t<double> functional{count}, radius{count};
  for(std::size_t i = 0; i < m; ++i) {
    const auto& p = projections[i];
    put(Array_point_output_map{points.mutable_data()}, i, p.point);
    put(Array_vector_map{normals.mutable_data()}, i, p.normal);
    status.mutable_data()[i] = std::int8_t(p.status);
    iterations.mutable_data()[i] = std::int64_t(p.iterations);
    support.mutable_data()[i] = std::int64_t(p.support);
    functional.mutable_data()[i] = p.functional;
    radius.mutable_data()[i] = p.chart.radius();
  }
  py::dict result;
  result["points"] = points;
  result["normals"] = normals;
  result["status"] = status;
  result["iterations"] = iterations;
  result["support"] = support;
  result["functional"] = functional;
  result["radius"] = radius;
  return result;
}

const char* projection_help =
  "Returns a dict of arrays by row: points (m, 3) the projections p' (4.5) (the input point where\n"
  "not projected), normals (m, 3) unit normals of the local polynomials (zero where not projected),\n"
  "status (m,) int8 (MlsStatus: 0 converged, 1 not_converged, 2 too_few_neighbors), iterations and\n"
  "support (m,) int64 (step one's iterations, samples with θ > 0), functional (m,) float64 (I_p of\n"
  "(4.2), μ^Func), radius (m,) the radius used (adapted). Ctrl-C cancels (KeyboardInterrupt).";

// Projections of `count` items by `project(i)` on the threads asked for.
template <typename Project>
std::vector<psx::Mls_projection<Kernel>> project_all(std::size_t count, const Threads& threads, const Project& project)
{
  std::vector<psx::Mls_projection<Kernel>> projections(count);
  run_released(threads, [&](auto tag, const auto& callback) {
    psx::internal::for_each_chunk<decltype(tag)>(
      count,
      [&](std::size_t begin, std::size_t end) {
        for(std::size_t i = begin; i < end; ++i)
          projections[i] = project(i);
      },
      callback);
  });
  return projections;
}

std::unique_ptr<Surface> make_surface(const Coordinates& points, const std::optional<Coordinates>& normals,
                                      const Mls_arguments& arguments, long thread_count)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  const double* normal_rows = optional_rows(normals, "normals", n);
  const std::vector<std::size_t> range = index_range(n);
  std::unique_ptr<Surface> surface;
  run_released(Threads(thread_count), [&](auto tag, const auto&) {
    with_normals(with_mls_arguments(psx::parameters::point_map(Array_point_map{rows}), arguments), normal_rows,
                 [&](const auto& np) { surface = std::make_unique<Surface>(range, np, tag); });
  });
  return surface;
}

py::tuple project_point_set(const Coordinates& points, const std::optional<Coordinates>& normals,
                            const Mls_arguments& arguments, long thread_count)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  const double* normal_rows = optional_rows(normals, "normals", n);
  py::array_t<double> projected = new_rows(n), projected_normals = new_rows(n);
  std::copy(rows, rows + 3 * n, projected.mutable_data());
  const std::vector<std::size_t> range = index_range(n);
  psx::Mls_summary summary;
  run_released(Threads(thread_count), [&](auto tag, const auto& callback) {
    const auto np = with_mls_arguments(psx::parameters::point_map(Array_point_output_map{projected.mutable_data()}),
                                       arguments)
                      .mls_projected_normal_map(Array_vector_map{projected_normals.mutable_data()})
                      .callback(callback);
    with_normals(np, normal_rows, [&](const auto& with) {
      summary = psx::mls_project_point_set<decltype(tag)>(range, with);
    });
  });
  py::dict report;
  report["radius"] = summary.radius;
  report["own_radius"] = summary.own_radius;
  report["not_converged"] = summary.not_converged;
  report["too_few_neighbors"] = summary.too_few_neighbors;
  report["degree_lowered"] = summary.degree_lowered;
  report["noise_level"] = summary.noise_level;
  report["radius_factor_counts"] =
    std::vector<std::size_t>(summary.radius_factor_counts.begin(), summary.radius_factor_counts.end());
  report["mean_displacement"] = summary.mean_displacement;
  return py::make_tuple(projected, projected_normals, report);
}

py::dict feature_measures(const Coordinates& points, std::optional<double> neighbor_radius,
                          std::optional<double> mls_second_radius, long mls_min_neighbors, double mls_radius_quantile,
                          long degree_fitting, double mls_tolerance, long number_of_iterations, long thread_count)
{
  const double* rows = rows_of(points, "points");
  const std::vector<std::size_t> range = index_range(std::size_t(points.shape(0)));
  psx::Mls_feature_measures measures;
  run_released(Threads(thread_count), [&](auto tag, const auto& callback) {
    measures = psx::compute_mls_feature_measures<decltype(tag)>(
      range, psx::parameters::point_map(Array_point_map{rows})
               .neighbor_radius(optional(neighbor_radius))
               .mls_second_radius(optional(mls_second_radius))
               .mls_min_neighbors(non_negative(mls_min_neighbors, "mls_min_neighbors"))
               .mls_radius_quantile(mls_radius_quantile)
               .degree_fitting(degree_fitting)
               .mls_tolerance(mls_tolerance)
               .number_of_iterations(number_of_iterations)
               .callback(callback));
  });
  const auto values = [](const psx::Mls_feature_measures::Values& v) {
    py::dict d;
    d["two_radii"] = array_of(v.two_radii);
    d["double_projection"] = array_of(v.double_projection);
    d["distance"] = array_of(v.distance);
    d["functional"] = array_of(v.functional);
    return d;
  };
  py::dict result;
  result["raw"] = values(measures.raw);
  result["normalized"] = values(measures.normalized);
  result["radius"] = measures.radius;
  result["second_radius"] = measures.second_radius;
  result["not_projected"] = measures.not_projected;
  result["fewer_than_min_neighbors"] = array_of(
    std::vector<std::int64_t>(measures.fewer_than_min_neighbors.begin(), measures.fewer_than_min_neighbors.end()));
  return result;
}

py::array_t<double> vector_array(const Vector& v)
{
  py::array_t<double> result(3);
  put(Array_vector_map{result.mutable_data()}, 0, v);
  return result;
}

py::array_t<double> point_array(const Point& p)
{
  py::array_t<double> result(3);
  put(Array_point_output_map{result.mutable_data()}, 0, p);
  return result;
}

// Rows of an (m, width) array, checked.
const double* table_of(const Coordinates& values, py::ssize_t width, const char* name)
{
  if(values.ndim() != 2 || values.shape(1) != width)
    throw std::invalid_argument("`" + std::string(name) + "` must have shape (m, " + std::to_string(width) + ")");
  return values.data();
}

// `f(uv)` for every row of an (m, 2) array of chart coordinates, as an (m, width) array.
template <typename F>
py::array_t<double> over_coordinates(const Coordinates& uv, py::ssize_t width, const F& f)
{
  const double* rows = table_of(uv, 2, "uv");
  const py::ssize_t m = uv.shape(0);
  py::array_t<double> result = width == 1 ? py::array_t<double>(m) : py::array_t<double>({m, width});
  double* out = result.mutable_data();
  for(py::ssize_t i = 0; i < m; ++i)
    f(Kernel::Point_2(rows[2 * i], rows[2 * i + 1]), out + i * width);
  return result;
}

} // namespace

void bind_mls(py::module_& m)
{
  py::enum_<psx::Mls_status>(m, "MlsStatus", "How one MLS projection ended (the `status` arrays hold its value).")
    .value("converged", psx::Mls_status::converged)
    .value("not_converged", psx::Mls_status::not_converged)
    .value("too_few_neighbors", psx::Mls_status::too_few_neighbors);

  std::apply(
    [&](auto... arguments) {
      m.def(
        "mls_project_point_set",
        [](const Coordinates& points, std::optional<Coordinates> normals, std::optional<double> neighbor_radius,
           long min_neighbors, double quantile, bool per_point, std::optional<bool> adaptive, double confidence,
           long degree, bool shape_aware, double a, double b, double tolerance, long iterations, long threads) {
          return project_point_set(points, std::move(normals),
                                   {neighbor_radius, min_neighbors, quantile, per_point, adaptive, confidence, degree,
                                    shape_aware, a, b, tolerance, iterations},
                                   threads);
        },
        py::arg("points"), py::arg("normals") = py::none(), arguments..., py::arg("threads") = 0,
        ("Moves every point onto the MLS surface of the set (4.5), all projected with respect to the\n"
         "input (Jacobi style). points: (n, 3) float64, not modified; normals: (n, 3) or None (needed\n"
         "with shape_aware; they orient the output normals). " +
         mls_argument_help +
         "\nReturns (projected (n, 3), normals (n, 3) of the local polynomials, summary dict: radius,\n"
         "own_radius, not_converged, too_few_neighbors, degree_lowered, noise_level,\n"
         "radius_factor_counts, mean_displacement). Equals `psx mls`. ValueError names a bad parameter;\n"
         "Ctrl-C cancels (KeyboardInterrupt), the input untouched.")
          .c_str());
    },
    mls_argument_list());

  py::class_<Chart>(m, "MlsChart",
                    "The local chart φ of one point (§4.4.2): origin q, frame (first_axis, second_axis,\n"
                    "plane_normal), and the polynomial P of step two. Accurate within about r of q.")
    .def_property_readonly("origin", [](const Chart& c) { return point_array(c.origin()); }, "q, (3,)")
    .def_property_readonly("plane_normal", [](const Chart& c) { return vector_array(c.plane_normal()); },
                           "a, the unit normal of H_p, (3,)")
    .def_property_readonly("first_axis", [](const Chart& c) { return vector_array(c.first_axis()); }, "e1, (3,)")
    .def_property_readonly("second_axis", [](const Chart& c) { return vector_array(c.second_axis()); },
                           "e2 = a x e1, (3,)")
    .def_property_readonly("degree", &Chart::degree, "degree of the polynomial actually fitted")
    .def_property_readonly("radius", &Chart::radius, "r of θ (4.3)")
    .def(
      "coordinates",
      [](const Chart& c, const Coordinates& x) {
        const double* rows = table_of(x, 3, "x");
        const py::ssize_t count = x.shape(0);
        py::array_t<double> uv({count, py::ssize_t(2)});
        for(py::ssize_t i = 0; i < count; ++i) {
          const Kernel::Point_2 p = c.coordinates(get(Array_point_map{rows}, std::size_t(i)));
          uv.mutable_data()[2 * i] = p.x();
          uv.mutable_data()[2 * i + 1] = p.y();
        }
        return uv;
      },
      py::arg("x"), "φ: chart coordinates (m, 2) of the points x (m, 3), their projection onto H_p.")
    .def(
      "height",
      [](const Chart& c, const Coordinates& uv) {
        return over_coordinates(uv, 1, [&](const Kernel::Point_2& p, double* out) { *out = c.height(p); });
      },
      py::arg("uv"), "P(u, v) over H_p for uv (m, 2): (m,).")
    .def(
      "point",
      [](const Chart& c, const Coordinates& uv) {
        return over_coordinates(uv, 3, [&](const Kernel::Point_2& p, double* out) {
          put(Array_point_output_map{out}, 0, c.point(p));
        });
      },
      py::arg("uv"), "φ^-1: q + u e1 + v e2 + P(u, v) a for uv (m, 2): (m, 3).")
    .def(
      "normal",
      [](const Chart& c, const Coordinates& uv) {
        return over_coordinates(uv, 3, [&](const Kernel::Point_2& p, double* out) {
          put(Array_vector_map{out}, 0, c.normal(p));
        });
      },
      py::arg("uv"), "Unit normals (m, 3) of the graph of P at uv (m, 2), on the side of plane_normal.")
    .def("projection", [](const Chart& c) { return point_array(c.projection()); },
         "The MLS projection p' of the chart's point: point((0, 0)), (3,).");
  m.def(
    "transition_map",
    [](const Chart& from, const Chart& to, const Coordinates& uv) {
      return over_coordinates(uv, 2, [&](const Kernel::Point_2& p, double* out) {
        const Kernel::Point_2 q = psx::transition_map(from, to, p);
        out[0] = q.x();
        out[1] = q.y();
      });
    },
    py::arg("from_chart"), py::arg("to_chart"), py::arg("uv"),
    "The transition map φ_to ∘ φ_from^-1 of §4.4.2: coordinates uv (m, 2) of from_chart to to_chart's.");

  py::class_<Surface> surface(m, "MlsSurface",
                              "The MLS surface of a point set (§4.4.1): projects arbitrary points and builds local "
                              "charts. Build once, query many times.");
  std::apply(
    [&](auto... arguments) {
      surface.def(py::init([](const Coordinates& points, std::optional<Coordinates> normals,
                              std::optional<double> neighbor_radius, long min_neighbors, double quantile,
                              bool per_point, std::optional<bool> adaptive, double confidence, long degree,
                              bool shape_aware, double a, double b, double tolerance, long iterations, long threads) {
                    return make_surface(points, std::move(normals),
                                        {neighbor_radius, min_neighbors, quantile, per_point, adaptive, confidence,
                                         degree, shape_aware, a, b, tolerance, iterations},
                                        threads);
                  }),
                  py::arg("points"), py::arg("normals") = py::none(), arguments..., py::arg("threads") = 0,
                  ("points: (n, 3) float64 (copied); normals: (n, 3) or None (needed with shape_aware). " +
                   mls_argument_help)
                    .c_str());
    },
    mls_argument_list());
  surface.def_property_readonly("size", &Surface::size, "number of samples")
    .def_property_readonly("radius", [](const Surface& s) { return s.radius(); },
                           "the global radius (given, quantile or maximum of the automatic rule)")
    .def(
      "radii",
      [](const Surface& s) {
        std::vector<double> radii(s.size());
        for(std::size_t i = 0; i < s.size(); ++i)
          radii[i] = s.radius(i);
        return array_of(radii);
      },
      "r of every sample (n,): the global radius or the sample's own")
    .def_property_readonly(
      "samples_beyond_radius",
      [](const Surface& s) {
        return array_of(std::vector<std::int64_t>(s.samples_beyond_radius().begin(), s.samples_beyond_radius().end()));
      },
      "samples keeping their own, larger radius (int64 indices)")
    .def_property_readonly("adaptive_radius", &Surface::adaptive_radius, "whether projections adapt the radius")
    .def_property_readonly("noise_level", &Surface::noise_level, "σ of the adaptive radius (0 without adaptation)")
    .def(
      "project",
      [](const Surface& s, const Coordinates& x, std::optional<Coordinates> normals, long threads) {
        const double* rows = table_of(x, 3, "x");
        const std::size_t count = std::size_t(x.shape(0));
        const double* normal_rows = optional_rows(normals, "normals", count);
        return projection_arrays(project_all(count, Threads(threads), [&](std::size_t i) {
          const Point p = get(Array_point_map{rows}, i);
          return normal_rows ? s.project(p, get(Array_vector_input_map{normal_rows}, i)) : s.project(p);
        }));
      },
      py::arg("x"), py::arg("normals") = py::none(), py::arg("threads") = 0,
      (std::string("Projects arbitrary points x (m, 3) onto the surface (normals (m, 3) with shape_aware).\n") +
       projection_help)
        .c_str())
    .def(
      "project_samples",
      [](const Surface& s, long threads) {
        return projection_arrays(project_all(s.size(), Threads(threads), [&](std::size_t i) { return s.project_sample(i); }));
      },
      py::arg("threads") = 0,
      (std::string("Projects every sample with its own radius (adapted), as mls_project_point_set.\n") + projection_help)
        .c_str())
    .def(
      "chart",
      [](const Surface& s, long i) {
        psx::internal::require(i >= 0 && std::size_t(i) < s.size(), "i", "a sample index in [0, size)", i);
        return s.chart(std::size_t(i));
      },
      py::arg("i"), "The chart (MlsChart) of sample i (§4.4.2).");

  m.def("compute_mls_feature_measures", &feature_measures, py::arg("points"), py::arg("neighbor_radius") = py::none(),
        py::arg("mls_second_radius") = py::none(), py::arg("mls_min_neighbors") = long(psx::defaults::mls_min_neighbors),
        py::arg("mls_radius_quantile") = psx::defaults::mls_radius_quantile,
        py::arg("degree_fitting") = long(psx::defaults::mls_degree), py::arg("mls_tolerance") = psx::defaults::mls_tolerance,
        py::arg("number_of_iterations") = long(psx::defaults::mls_max_iterations), py::arg("threads") = 0,
        "The four MLS feature measures of §7.2 for every point. points: (n, 3) float64, not modified.\n"
        "neighbor_radius: r1, None for the automatic radius (as MlsSurface, never adapted);\n"
        "mls_second_radius: r2 in (0, r1], None for r1/3 (§7.3). Returns a dict: raw and normalized\n"
        "(each a dict of (n,) float64 two_radii μ^2rad (7.1), double_projection μ^double (7.3), distance\n"
        "μ^dist (7.4), functional μ^Func (7.5); raw in units of length, normalized by (7.6); NaN where\n"
        "not projected), radius, second_radius, not_projected, fewer_than_min_neighbors (int64).\n"
        "Equals `psx features`. Ctrl-C cancels (KeyboardInterrupt).");
}

} // namespace psx_python
