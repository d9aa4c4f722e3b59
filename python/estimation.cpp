// Per-point estimation from Python: the shape-aware neighborhood sizes of ch. 1, the directional
// density weights of ch. 6 and the operators on them (curvatures, weighted PCA, Laplacian).
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/internal/neighborhood_reach.h>

namespace psx_python {

namespace {

using Kd_search = psx::Kd_tree_search<Kernel>;
using Grid = psx::Grid_search<Kernel>;
using Weights = psx::Directional_density_weights;

py::dict shape_aware_sizes(const Coordinates& points, const Coordinates& normals, long k_min, long k_max,
                           double sigmoid_a, double sigmoid_b, long thread_count, bool with_reach)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  const double* normal_rows = optional_rows(normals, "normals", n);
  const Threads threads(thread_count);
  const std::vector<std::size_t> range = index_range(n);
  psx::Shape_aware_neighborhood_sizes sizes;
  py::array_t<double> reach = package_array<double>({py::ssize_t(with_reach ? n : 0)});
  double* reach_rows = reach.mutable_data();
  run_released(threads, [&](auto tag, const auto& callback) {
    const auto np = psx::parameters::point_map(Array_point_map{rows})
                      .normal_map(Array_vector_input_map{normal_rows})
                      .sigmoid_a(sigmoid_a)
                      .sigmoid_b(sigmoid_b)
                      .k_min(non_negative(k_min, "k_min"))
                      .k_max(non_negative(k_max, "k_max"))
                      .callback(callback);
    if(with_reach)
      sizes = psx::select_shape_aware_neighborhood_sizes<decltype(tag)>(
        range, np.neighborhood_reach_map(Array_value_map<double>{reach_rows}));
    else
      sizes = psx::select_shape_aware_neighborhood_sizes<decltype(tag)>(range, np);
  });
  py::dict result;
  if(with_reach)
    result["reach"] = reach;
  result["k_dim"] = array_of(sizes.k_dim);
  result["k_lambda"] = array_of(sizes.k_lambda);
  result["e_dim"] = array_of(sizes.e_dim);
  result["e_lambda"] = array_of(sizes.e_lambda);
  result["failed_points"] = array_of(std::vector<std::int64_t>(sizes.failed_points.begin(), sizes.failed_points.end()));
  return result;
}

// Optional per-point unit normals as the operators take them: empty for None.
std::vector<std::array<double, 3>> normal_list(const std::optional<Coordinates>& normals, std::size_t n)
{
  std::vector<std::array<double, 3>> list;
  if(!normals)
    return list;
  const double* rows = rows_of(*normals, "normals");
  psx::internal::require(std::size_t(normals->shape(0)) == n, "normals", "as many rows as the search's points",
                         normals->shape(0));
  list.resize(n);
  for(std::size_t i = 0; i < n; ++i)
    list[i] = {rows[3 * i], rows[3 * i + 1], rows[3 * i + 2]};
  return list;
}

py::dict curvature_arrays(const std::vector<psx::Principal_curvatures>& curvatures)
{
  std::vector<double> k1, k2;
  std::vector<std::array<double, 3>> d1, d2;
  for(const auto& c : curvatures) {
    k1.push_back(c.k1);
    k2.push_back(c.k2);
    d1.push_back(c.d1);
    d2.push_back(c.d2);
  }
  py::dict result;
  result["k1"] = array_of(k1);
  result["k2"] = array_of(k2);
  result["d1"] = rows_array(d1);
  result["d2"] = rows_array(d2);
  return result;
}

// One row per point of a field of the tangent frames.
py::array_t<double> frame_rows(const Weights& weights, std::array<double, 3> psx::Tangent_frame::*field)
{
  std::vector<std::array<double, 3>> rows;
  for(const auto& frame : weights.frames)
    rows.push_back(frame.*field);
  return rows_array(rows);
}

const char* curvature_returns =
  "Returns a dict: k1, k2 (n,) float64 (k1 >= k2, positive where the surface bends away from the\n"
  "normal; NaN where the neighborhood cannot give them), d1, d2 (n, 3) unit principal directions\n"
  "(zero where NaN). normals: (n, 3) unit normals giving the sign, or None (each point's frame\n"
  "normal: arbitrary sign). ValueError if `weights` were not computed on `search`.";

// The weights and their operators on one search type (pybind11 picks the overload by the type
// of `search`).
template <typename Search>
void bind_weighted(py::module_& m)
{
  m.def(
    "compute_directional_density_weights",
    [](const Search& search, std::optional<psx::Neighborhood> neighborhood, psx::Density_weight density_weight,
       psx::Weight_normalization density_weight_normalization, psx::Rbf_orientation density_rbf_orientation,
       long threads) {
      Weights weights;
      run_released(Threads(threads), [&](auto tag, const auto& callback) {
        weights = psx::compute_directional_density_weights<decltype(tag)>(
          search, psx::parameters::neighborhood(optional(neighborhood))
                    .density_weight(density_weight)
                    .density_weight_normalization(density_weight_normalization)
                    .density_rbf_orientation(density_rbf_orientation)
                    .callback(callback));
      });
      return weights;
    },
    py::arg("search"), py::arg("neighborhood") = py::none(), py::arg("density_weight") = psx::defaults::density_weight,
    py::arg("density_weight_normalization") = psx::defaults::density_weight_normalization,
    py::arg("density_rbf_orientation") = psx::defaults::density_rbf_orientation, py::arg("threads") = 0,
    ("The directional density weights σ_ij of §6.2 of every point's neighborhood on `search`\n"
     "(KdTreeSearch or GridSearch), with the tangent frames. neighborhood: a Neighborhood, None for\n"
     "the package's default, Neighborhood.relaxed_k_nearest(" +
     std::to_string(psx::defaults::density_k) +
     ") (6.1). Returns DirectionalDensityWeights. Ctrl-C cancels (KeyboardInterrupt).")
      .c_str());
  m.def(
    "fit_principal_curvatures",
    [](const Search& search, const Weights& weights, const std::optional<Coordinates>& normals, psx::Curvature_fit fit,
       long threads) {
      const auto list = normal_list(normals, search.size());
      std::vector<psx::Principal_curvatures> curvatures;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        curvatures = psx::fit_principal_curvatures<decltype(tag)>(search, weights, list, fit);
      });
      return curvature_arrays(curvatures);
    },
    py::arg("search"), py::arg("weights"), py::arg("normals") = py::none(), py::arg("fit") = psx::defaults::curvature_fit,
    py::arg("threads") = 0,
    (std::string("Principal curvatures from a weighted least-squares fit of the second fundamental form to\n"
                 "the neighbors' chord curvatures (rows weighted by the σ_ij of `weights`).\n") +
     curvature_returns)
      .c_str());
  m.def(
    "estimate_principal_curvatures",
    [](const Search& search, const Weights& weights, const std::optional<Coordinates>& normals,
       std::optional<psx::Omega_normalization> normalization, long threads) {
      const auto list = normal_list(normals, search.size());
      std::vector<psx::Principal_curvatures> curvatures;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        curvatures = normalization
                       ? psx::estimate_principal_curvatures<decltype(tag)>(search, weights, list, *normalization)
                       : psx::estimate_principal_curvatures<decltype(tag)>(search, weights, list);
      });
      return curvature_arrays(curvatures);
    },
    py::arg("search"), py::arg("weights"), py::arg("normals") = py::none(), py::arg("normalization") = py::none(),
    py::arg("threads") = 0,
    (std::string("Principal curvatures by Taubin's shape operator (6.16) with the weights ω_ij of (6.17)/(6.18).\n"
                 "normalization: OmegaNormalization, None for the C++ default (sum_two_pi).\n") +
     curvature_returns)
      .c_str());
  m.def(
    "estimate_monge_principal_curvatures",
    [](const Search& search, const Weights& weights, const std::optional<Coordinates>& normals,
       std::optional<long> degree, long threads) {
      const auto list = normal_list(normals, search.size());
      std::vector<psx::Principal_curvatures> curvatures;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        curvatures = degree ? psx::estimate_monge_principal_curvatures<decltype(tag)>(search, weights, list,
                                                                                           unsigned(non_negative(*degree, "degree")))
                            : psx::estimate_monge_principal_curvatures<decltype(tag)>(search, weights, list);
      });
      return curvature_arrays(curvatures);
    },
    py::arg("search"), py::arg("weights"), py::arg("normals") = py::none(), py::arg("degree") = py::none(),
    py::arg("threads") = 0,
    (std::string("Principal curvatures from CGAL's Monge_via_jet_fitting on the same neighborhoods (the\n"
                 "reference; the σ_ij are not used). degree: of the jet, 2 to 4, None for the C++ default (2).\n") +
     curvature_returns)
      .c_str());
  m.def(
    "estimate_weighted_pca_normals",
    [](const Search& search, const Weights& weights, long threads) {
      std::vector<std::array<double, 3>> normals;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        normals = psx::estimate_weighted_pca_normals<decltype(tag)>(search, weights);
      });
      return rows_array(normals);
    },
    py::arg("search"), py::arg("weights"), py::arg("threads") = 0,
    "Weighted PCA normals (§6.3.2): (n, 3) unit normals of arbitrary sign, zero where the weighted\n"
    "points span less than a plane. Uniform weights on k_nearest(k) equal CGAL's pca_estimate_normals.");
  m.def(
    "compute_weighted_laplacian",
    [](const Search& search, const Weights& weights, long threads) {
      std::vector<std::array<double, 3>> laplacian;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        laplacian = psx::compute_weighted_laplacian<decltype(tag)>(search, weights);
      });
      return rows_array(laplacian);
    },
    py::arg("search"), py::arg("weights"), py::arg("threads") = 0,
    "The weighted graph Laplacian Σ_j σ_ij (p_j - p_i) of every point (§6.3.3): (n, 3) float64,\n"
    "in units of length; zero for a point without neighbors.");
}

} // namespace

void bind_estimation(py::module_& m)
{
  m.def("select_shape_aware_neighborhood_sizes", &shape_aware_sizes, py::arg("points"), py::arg("normals"),
        py::arg("k_min") = long(psx::defaults::k_min), py::arg("k_max") = long(psx::defaults::k_max),
        py::arg("sigmoid_a") = psx::defaults::sigmoid_a, py::arg("sigmoid_b") = psx::defaults::sigmoid_b,
        py::arg("threads") = 0, py::arg("reach") = false,
        "The shape-aware neighborhood size of every point (§1.4-§1.5): the k in [k_min, k_max]\n"
        "minimizing the eigen-entropies E^dim (1.11) and E^λ (1.12) of the covariance weighted by the\n"
        "sigmoid w^sig(a, b) (1.13) of the normals. points, normals: (n, 3) float64 (normals unit,\n"
        "sign free). Returns a dict: k_dim, k_lambda (n,) uint32, e_dim, e_lambda (n,) float64, and\n"
        "failed_points (int64 indices: no non-degenerate k; k 0, measures NaN); with reach=True also\n"
        "reach (n,) float64, each point's k_max-th neighbor distance (`neighborhood_reach_map`;\n"
        "infinite when the points are fewer than k_max + 1). Equals `psx neighborhoods --normals\n"
        "input`. ValueError names a bad parameter; Ctrl-C cancels.");

  py::enum_<psx::Density_weight>(m, "DensityWeight", "Which directional density weight σ of §6.2.")
    .value("uniform", psx::Density_weight::uniform)
    .value("cov", psx::Density_weight::cov)
    .value("arc", psx::Density_weight::arc)
    .value("rbf", psx::Density_weight::rbf);
  py::enum_<psx::Weight_normalization>(m, "WeightNormalization", "Σ_j σ_ij = |N_i| (mean_one) or 1 (partition_of_unity).")
    .value("mean_one", psx::Weight_normalization::mean_one)
    .value("partition_of_unity", psx::Weight_normalization::partition_of_unity);
  py::enum_<psx::Rbf_orientation>(m, "RbfOrientation", "σ^RBF toward sparse (reciprocal) or dense directions.")
    .value("reciprocal", psx::Rbf_orientation::reciprocal)
    .value("as_printed", psx::Rbf_orientation::as_printed);
  py::enum_<psx::Omega_normalization>(m, "OmegaNormalization", "The scale of Taubin's weights ω_ij.")
    .value("sum_two_pi", psx::Omega_normalization::sum_two_pi)
    .value("as_printed", psx::Omega_normalization::as_printed);
  py::enum_<psx::Curvature_fit>(m, "CurvatureFit", "The fit of fit_principal_curvatures.")
    .value("noise_tolerant", psx::Curvature_fit::noise_tolerant)
    .value("through_point", psx::Curvature_fit::through_point);

  py::class_<Weights>(m, "DirectionalDensityWeights",
                      "The neighborhoods, tangent frames and σ_ij of compute_directional_density_weights.")
    .def_property_readonly("size", [](const Weights& w) { return w.neighborhoods.size(); }, "number of points")
    .def_property_readonly(
      "csr",
      [](const Weights& w) {
        return csr_arrays(w.neighborhoods, [&](std::size_t i, const psx::Neighborhoods::Range&, std::size_t j) {
          return w.weights_of(i)[j];
        });
      },
      "(offsets (n + 1,) int64, indices (m,) int64, weights (m,) float64) in input order: the\n"
      "neighbors of point i are indices[offsets[i]:offsets[i + 1]] with the weights σ_ij alongside.")
    .def_property_readonly(
      "frame_normals", [](const Weights& w) { return frame_rows(w, &psx::Tangent_frame::normal); },
      "(n, 3): the unit eigenvector of the smallest eigenvalue of each frame (sign arbitrary)")
    .def_property_readonly(
      "frame_eigenvalues", [](const Weights& w) { return frame_rows(w, &psx::Tangent_frame::eigenvalues); },
      "(n, 3): λ1 >= λ2 >= λ3 of each frame's covariance")
    .def_property_readonly(
      "degenerate",
      [](const Weights& w) {
        std::vector<bool> flags;
        for(const auto& frame : w.frames)
          flags.push_back(frame.degenerate);
        py::array_t<bool> result(py::ssize_t(flags.size()));
        std::copy(flags.begin(), flags.end(), result.mutable_data());
        return result;
      },
      "(n,) bool: no tangent plane (uniform weights there)");
  m.def(
    "_neighborhood_reach",
    [](const Weights& weights, const psx::Neighborhood& neighborhood) {
      return array_of(psx::internal::neighborhood_reaches(weights.neighborhoods, neighborhood));
    },
    py::arg("weights"), py::arg("neighborhood"),
    "For tiled runs: (n,) float64, the reach of each point's neighborhood in `weights`, computed\n"
    "with `neighborhood`: the radius of the ball that holds every point it depends on (infinite\n"
    "for a k-nearest kind with fewer than k neighbors).");
  bind_weighted<Kd_search>(m);
  bind_weighted<Grid>(m);
}

} // namespace psx_python
