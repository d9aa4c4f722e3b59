// Normals from Python: PCA and the robust estimator, and their orientation.
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/jet_estimate_normals.h>

namespace psx_python {

namespace {

// Unoriented normals by one of the estimators, `estimate(tag, range, k, np, callback)` with the
// Sequential_tag or Parallel_tag value, the maps in `np`: the estimators share their signature
// and checks.
template <typename Estimate>
py::array_t<double> normals_by(const Coordinates& points, long k, long thread_count, const Estimate& estimate)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  psx::internal::require(k >= 2, "k", ">= 2", k);
  const Threads threads(thread_count);
  py::array_t<double> normals = new_rows(n);
  std::vector<std::size_t> range = index_range(n); // not const: CGAL's jet estimator takes a mutable range
  run_released(threads, [&](auto tag, const auto& callback) {
    estimate(tag, range, unsigned(k),
             psx::parameters::point_map(Array_point_map{rows}).normal_map(Array_vector_map{normals.mutable_data()}),
             callback);
  });
  return normals;
}

// `name(points, k=defaults::pca_k, threads=0)`: the normals of one estimator (see normals_by).
template <typename Estimate>
void def_estimator(py::module_& m, const char* name, const Estimate& estimate, const char* doc)
{
  m.def(
    name, [estimate](const Coordinates& points, long k, long threads) { return normals_by(points, k, threads, estimate); },
    py::arg("points"), py::arg("k") = psx::defaults::pca_k, py::arg("threads") = 0, doc);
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
  py::array_t<double> oriented = new_rows(n);
  std::copy(normals.data(), normals.data() + 3 * n, oriented.mutable_data());
  double* out = oriented.mutable_data();
  const std::vector<std::size_t> range = index_range(n);
  const psx::Normal_orientation orientation =
    method == "mst" ? psx::Normal_orientation::cgal_mst : psx::Normal_orientation::every_component;
  psx::Normal_orientation_report report;
  run_released(threads, [&](auto tag, const auto& callback) {
    report = psx::orient_normals<decltype(tag)>(range, unsigned(k),
                                                psx::parameters::point_map(Array_point_map{rows})
                                                  .normal_map(Array_vector_map{out})
                                                  .normal_orientation(orientation)
                                                  .callback(callback));
  });
  py::dict summary;
  summary["number_of_components"] = report.number_of_components;
  summary["component_sizes"] = report.component_sizes;
  summary["unoriented_points"] = report.unoriented_points;
  return py::make_tuple(oriented, summary);
}

} // namespace

void bind_normals(py::module_& m)
{
  def_estimator(
    m, "estimate_pca_normals",
    [](auto tag, auto& range, unsigned k, const auto& np, const auto& callback) {
      psx::estimate_pca_normals<decltype(tag)>(range, k, np.callback(callback));
    },
    "Unoriented unit normals by PCA of each point and its k nearest neighbors (k + 1 points).\n\n"
    "points: (n, 3) float64 (other dtypes are converted). k: neighbors, >= 2 (default 16).\n"
    "Returns (n, 3) float64 in input order; zero where the neighborhood is degenerate.\n"
    "Raises ValueError naming the parameter for k < 2 or a bad shape, and for empty or\n"
    "non-finite input; Ctrl-C cancels it (KeyboardInterrupt). threads: 0 every core (TBB),\n"
    "1 sequential, n at most n. Equals `psx normals --method pca --k K --orient none`.");
  def_estimator(
    m, "estimate_robust_normals",
    [](auto tag, auto& range, unsigned k, const auto& np, const auto& callback) {
      psx::estimate_robust_normals<decltype(tag)>(range, k, np.callback(callback));
    },
    "Unoriented unit normals that stay on one face near sharp edges: a point whose PCA plane fits\n"
    "badly takes the best-fitting plane of a nearby neighborhood lying on its face, refined by one\n"
    "reweighted fit. Shapes, errors and threads as estimate_pca_normals.\n"
    "Equals `psx normals --method robust --k K --orient none`.");
  def_estimator(
    m, "estimate_jet_normals",
    [](auto tag, auto& range, unsigned k, const auto& np, const auto& callback) {
      // By reference: CGAL 5.5's jet_estimate_normals binds a reference to the copy of the
      // callback that get_parameter() returns, a temporary gone by the next statement
      // (AddressSanitizer: stack-use-after-scope); a reference_wrapper's copy still refers to ours.
      CGAL::jet_estimate_normals<decltype(tag)>(range, k, np.callback(std::cref(callback)));
    },
    "Unoriented unit normals of CGAL's jet_estimate_normals (a degree-2 jet fitted to each point's\n"
    "k nearest neighbors, CGAL's defaults): the reference the package's estimators are checked\n"
    "against. Shapes, errors and threads as estimate_pca_normals.\n"
    "Equals `psx normals --method jet --k K --orient none`.");
  m.def("orient_normals", &orient_normals, py::arg("points"), py::arg("normals"), py::arg("k") = psx::defaults::pca_k,
        py::arg("method") = "components", py::arg("threads") = 0,
        "Consistent signs for unoriented normals. method \"components\" (the default) orients every\n"
        "connected component of the symmetric k-NN graph, outward by its extreme points; \"mst\" is\n"
        "CGAL's mst_orient_normals (the component of the highest point only). normals: (n, 3), not\n"
        "modified. Returns (oriented (n, 3) float64, report dict: number_of_components,\n"
        "component_sizes (largest first), unoriented_points (indices)). ValueError names a bad\n"
        "parameter; Ctrl-C cancels (KeyboardInterrupt).");
}

} // namespace psx_python
