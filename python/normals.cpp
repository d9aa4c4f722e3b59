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
// and checks. With `with_reach`, also each point's reach (`neighborhood_reach_map`): returns
// (normals, reach) instead of the normals.
template <typename Estimate>
py::object normals_by(const Coordinates& points, long k, long thread_count, bool with_reach, const Estimate& estimate)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  psx::internal::require(k >= 2, "k", ">= 2", k);
  const Threads threads(thread_count);
  py::array_t<double> normals = new_rows(n);
  std::vector<std::size_t> range = index_range(n); // not const: CGAL's jet estimator takes a mutable range
  const auto maps =
    psx::parameters::point_map(Array_point_map{rows}).normal_map(Array_vector_map{normals.mutable_data()});
  if(!with_reach) {
    run_released(threads, [&](auto tag, const auto& callback) { estimate(tag, range, unsigned(k), maps, callback); });
    return std::move(normals);
  }
  py::array_t<double> reach = package_array<double>({py::ssize_t(n)});
  const auto with_reach_map = maps.neighborhood_reach_map(Array_value_map<double>{reach.mutable_data()});
  run_released(threads,
               [&](auto tag, const auto& callback) { estimate(tag, range, unsigned(k), with_reach_map, callback); });
  return py::make_tuple(normals, reach);
}

// `name(points, k=defaults::pca_k, threads=0)`: the normals of one estimator (see normals_by).
template <typename Estimate>
void def_estimator(py::module_& m, const char* name, const Estimate& estimate, const char* doc)
{
  m.def(
    name,
    [estimate](const Coordinates& points, long k, long threads) {
      return normals_by(points, k, threads, false, estimate);
    },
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

// The terms each point adds to the robust estimator's σ̂ (internal::noise_terms: its plane's
// mean squared residual and its nearest neighbor's distance) and their reach (the k-th nearest):
// a tiled run takes the median and the mean of all tiles' terms.
py::tuple robust_noise_terms(const Coordinates& points, long k, long thread_count)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  psx::internal::require(k >= 2, "k", ">= 2", k);
  const Threads threads(thread_count);
  py::array_t<double> residual = package_array<double>({py::ssize_t(n)});
  py::array_t<double> nearest = package_array<double>({py::ssize_t(n)});
  py::array_t<double> reach = package_array<double>({py::ssize_t(n)});
  double* r = residual.mutable_data();
  double* d = nearest.mutable_data();
  double* h = reach.mutable_data();
  const std::vector<std::size_t> range = index_range(n);
  run_released(threads, [&](auto tag, const auto& callback) {
    const auto search =
      psx::make_kd_tree_search<decltype(tag)>(range, psx::parameters::point_map(Array_point_map{rows}));
    psx::internal::for_each_neighborhood_in_spatial_order<decltype(tag)>(
      search, psx::Neighborhood::k_nearest(unsigned(k)),
      [&](std::size_t s, std::size_t i, const std::vector<psx::Neighbor>& neighbors) {
        const auto offset_at = [&](std::size_t j) {
          return psx::internal::offset_in_spatial_order(search, s, neighbors[j].position);
        };
        const psx::internal::Noise_terms terms = psx::internal::noise_terms(
          psx::internal::local_plane(neighbors.size(), offset_at), neighbors.size(), offset_at);
        r[i] = terms.residual;
        d[i] = terms.nearest;
        h[i] = psx::internal::k_nearest_reach(neighbors, std::size_t(k));
      },
      callback);
  });
  return py::make_tuple(residual, nearest, reach);
}

} // namespace

void bind_normals(py::module_& m)
{
  m.def(
    "estimate_pca_normals",
    [](const Coordinates& points, long k, long threads, bool reach) {
      return normals_by(points, k, threads, reach, [](auto tag, auto& range, unsigned k, const auto& np, const auto& callback) {
        psx::estimate_pca_normals<decltype(tag)>(range, k, np.callback(callback));
      });
    },
    py::arg("points"), py::arg("k") = psx::defaults::pca_k, py::arg("threads") = 0, py::arg("reach") = false,
    "Unoriented unit normals by PCA of each point and its k nearest neighbors (k + 1 points).\n\n"
    "points: (n, 3) float64 (other dtypes are converted). k: neighbors, >= 2 (default 16).\n"
    "Returns (n, 3) float64 in input order; zero where the neighborhood is degenerate. With\n"
    "reach=True, returns (normals, reach): reach (n,) float64 is each point's k-th neighbor\n"
    "distance, the farthest point its normal depends on (`neighborhood_reach_map`; infinite when\n"
    "the points are fewer than k + 1).\n"
    "Raises ValueError naming the parameter for k < 2 or a bad shape, and for empty or\n"
    "non-finite input; Ctrl-C cancels it (KeyboardInterrupt). threads: 0 every core (TBB),\n"
    "1 sequential, n at most n. Equals `psx normals --method pca --k K --orient none`.");
  m.def(
    "estimate_robust_normals",
    [](const Coordinates& points, long k, long threads, bool reach, std::optional<double> noise_scale) {
      return normals_by(points, k, threads, reach,
                        [noise_scale](auto tag, auto& range, unsigned k, const auto& np, const auto& callback) {
                          psx::estimate_robust_normals<decltype(tag)>(
                            range, k, np.robust_noise_scale(optional(noise_scale)).callback(callback));
                        });
    },
    py::arg("points"), py::arg("k") = psx::defaults::pca_k, py::arg("threads") = 0, py::arg("reach") = false,
    py::arg("noise_scale") = py::none(),
    "Unoriented unit normals that stay on one face near sharp edges: a point whose PCA plane fits\n"
    "badly takes the best-fitting plane of a nearby neighborhood lying on its face, refined by one\n"
    "reweighted fit. Shapes, errors, threads and reach as estimate_pca_normals (the reach: the\n"
    "farthest of its 2k nearest and of their k nearest). noise_scale: σ̂ (`robust_noise_scale`),\n"
    "None for the median over the points. Equals `psx normals --method robust --k K --orient none`.");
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
  m.def("_robust_noise_terms", &robust_noise_terms, py::arg("points"), py::arg("k") = psx::defaults::pca_k,
        py::arg("threads") = 0,
        "For tiled runs: (residual, nearest, reach), float64 (n,) each: the mean squared residual of each\n"
        "point's PCA plane, its nearest neighbor's distance, and its k-th neighbor's distance (infinite\n"
        "when the points are fewer than k + 1).");
  m.def(
    "_robust_noise_scale",
    [](double median_residual, double mean_nearest) {
      return psx::internal::noise_scale_of(median_residual, mean_nearest, psx::defaults::robust_normal_noise_floor);
    },
    py::arg("median_residual"), py::arg("mean_nearest"),
    "For tiled runs: the robust estimator's σ̂ from the median residual (the element of rank n // 2) and\n"
    "the mean nearest distance (summed in input order).");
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
