// Denoising from Python: the normal-voting-tensor denoising of ch. 8.
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>

namespace psx_python {

namespace {

struct Nvt_arguments
{
  long number_of_iterations;
  std::optional<double> nvt_tau;
  bool nvt_automatic_tau;
  std::optional<double> nvt_rho;
  bool nvt_automatic_rho;
  double nvt_feature_threshold;
  std::optional<double> neighbor_radius, nvt_nu;
  double nvt_alpha, nvt_damping, nvt_normal_bandwidth, nvt_distance_bandwidth;
  psx::Nvt_initial_normals nvt_initial_normals;
  psx::Nvt_features nvt_features;
  double nvt_plane_band;
  bool shape_aware;
  std::optional<double> sigmoid_a;
  double sigmoid_b;
};

py::tuple denoise(const Coordinates& points, std::optional<Coordinates> normals, const Nvt_arguments& a,
                  long thread_count)
{
  const double* rows = rows_of(points, "points");
  const std::size_t n = std::size_t(points.shape(0));
  const double* normal_rows = optional_rows(normals, "normals", n);
  py::array_t<double> positions = new_rows(n);
  std::copy(rows, rows + 3 * n, positions.mutable_data());
  // The filtered normals replace the input ones: they are written into a copy.
  py::object filtered = py::none();
  double* filtered_rows = nullptr;
  if(normal_rows) {
    py::array_t<double> copy = new_rows(n);
    std::copy(normal_rows, normal_rows + 3 * n, copy.mutable_data());
    filtered_rows = copy.mutable_data();
    filtered = copy;
  }
  py::array_t<std::int8_t> features{py::ssize_t(n)};
  std::fill(features.mutable_data(), features.mutable_data() + n, std::int8_t(0));
  const std::vector<std::size_t> range = index_range(n);
  psx::Nvt_denoising_summary summary;
  run_released(Threads(thread_count), [&](auto tag, const auto& callback) {
    const auto np = psx::parameters::point_map(Array_point_output_map{positions.mutable_data()})
                      .nvt_feature_map(Array_value_map<std::int8_t>{features.mutable_data()})
                      .number_of_iterations(a.number_of_iterations)
                      .nvt_tau(optional(a.nvt_tau))
                      .nvt_automatic_tau(a.nvt_automatic_tau)
                      .nvt_rho(optional(a.nvt_rho))
                      .nvt_automatic_rho(a.nvt_automatic_rho)
                      .nvt_feature_threshold(a.nvt_feature_threshold)
                      .neighbor_radius(optional(a.neighbor_radius))
                      .nvt_nu(optional(a.nvt_nu))
                      .nvt_alpha(a.nvt_alpha)
                      .nvt_damping(a.nvt_damping)
                      .nvt_normal_bandwidth(a.nvt_normal_bandwidth)
                      .nvt_distance_bandwidth(a.nvt_distance_bandwidth)
                      .nvt_initial_normals(a.nvt_initial_normals)
                      .nvt_features(a.nvt_features)
                      .nvt_plane_band(a.nvt_plane_band)
                      .shape_aware(a.shape_aware)
                      .sigmoid_a(optional(a.sigmoid_a))
                      .sigmoid_b(a.sigmoid_b)
                      .callback(callback);
    if(filtered_rows)
      summary = psx::nvt_denoise_point_set<decltype(tag)>(range, np.normal_map(Array_vector_map{filtered_rows}));
    else
      summary = psx::nvt_denoise_point_set<decltype(tag)>(range, np);
  });
  py::dict report;
  report["iterations"] = summary.iterations;
  report["epsilon"] = summary.epsilon;
  report["nu"] = summary.nu;
  report["tau"] = summary.tau;
  report["rho"] = summary.rho;
  report["shape_aware"] = summary.shape_aware;
  report["sigmoid_a"] = summary.sigmoid_a;
  report["sigmoid_b"] = summary.sigmoid_b;
  report["corners"] = summary.corners;
  report["edges"] = summary.edges;
  report["flats"] = summary.flats;
  report["moved_mean"] = summary.moved_mean;
  report["estimated_normals"] = summary.estimated_normals;
  report["features"] = summary.features;
  report["noise"] = summary.noise;
  return py::make_tuple(positions, filtered, features, report);
}

} // namespace

void bind_denoising(py::module_& m)
{
  py::enum_<psx::Nvt_initial_normals>(m, "NvtInitialNormals", "The normals NVT starts from when none are given.")
    .value("robust", psx::Nvt_initial_normals::robust)
    .value("pca", psx::Nvt_initial_normals::pca);
  py::enum_<psx::Nvt_features>(m, "NvtFeatures", "How NVT finds corners and edges (stage 2).")
    .value("tangent_planes", psx::Nvt_features::tangent_planes)
    .value("covariance", psx::Nvt_features::covariance);
  py::enum_<psx::Feature_label>(m, "FeatureLabel", "A point's class: face 0, edge 1, corner 2.")
    .value("face", psx::Feature_label::face)
    .value("edge", psx::Feature_label::edge)
    .value("corner", psx::Feature_label::corner);
  m.def(
    "nvt_denoise_point_set",
    [](const Coordinates& points, std::optional<Coordinates> normals, long iterations, std::optional<double> tau,
       bool automatic_tau, std::optional<double> rho, bool automatic_rho, double feature_threshold,
       std::optional<double> neighbor_radius, std::optional<double> nu, double alpha, double damping,
       double normal_bandwidth, double distance_bandwidth, psx::Nvt_initial_normals initial_normals,
       psx::Nvt_features features, double plane_band, bool shape_aware, std::optional<double> sigmoid_a,
       double sigmoid_b, long threads) {
      return denoise(points, std::move(normals),
                     {iterations, tau, automatic_tau, rho, automatic_rho, feature_threshold, neighbor_radius, nu, alpha,
                      damping, normal_bandwidth, distance_bandwidth, initial_normals, features, plane_band, shape_aware,
                      sigmoid_a, sigmoid_b},
                     threads);
    },
    py::arg("points"), py::arg("normals") = py::none(),
    py::arg("number_of_iterations") = long(psx::defaults::nvt_iterations), py::arg("nvt_tau") = py::none(),
    py::arg("nvt_automatic_tau") = false, py::arg("nvt_rho") = py::none(), py::arg("nvt_automatic_rho") = false,
    py::arg("nvt_feature_threshold") = psx::defaults::nvt_feature_threshold, py::arg("neighbor_radius") = py::none(),
    py::arg("nvt_nu") = py::none(), py::arg("nvt_alpha") = psx::defaults::nvt_alpha,
    py::arg("nvt_damping") = psx::defaults::nvt_damping,
    py::arg("nvt_normal_bandwidth") = psx::defaults::nvt_normal_bandwidth,
    py::arg("nvt_distance_bandwidth") = psx::defaults::nvt_distance_bandwidth,
    py::arg("nvt_initial_normals") = psx::defaults::nvt_initial_normals,
    py::arg("nvt_features") = psx::defaults::nvt_features, py::arg("nvt_plane_band") = psx::defaults::nvt_plane_band,
    py::arg("shape_aware") = false, py::arg("sigmoid_a") = py::none(), py::arg("sigmoid_b") = psx::defaults::sigmoid_b,
    py::arg("threads") = 0,
    ("Denoises a point set while keeping its sharp features (Algorithm 5 of ch. 8). points: (n, 3)\n"
     "float64, at least 4, not modified; normals: (n, 3) oriented unit normals, or None (then\n"
     "nvt_initial_normals with k = " +
     std::to_string(psx::defaults::pca_k) +
     " are estimated and not returned). None leaves a parameter to the C++ layer:\n"
     "nvt_tau τ (" +
     text_of(psx::defaults::nvt_tau) + "; excluded by nvt_automatic_tau), nvt_rho ρ (" +
     text_of(psx::defaults::nvt_rho) +
     "; excluded by\n"
     "nvt_automatic_rho), neighbor_radius ε (2 × the mean distance to the 6 nearest), nvt_nu ν (2ε),\n"
     "sigmoid_a (ρ; with shape_aware). Lengths are in the input's units. Returns (points (n, 3),\n"
     "normals (n, 3) filtered or None, features (n,) int8 FeatureLabel, summary dict with the resolved\n"
     "epsilon, nu, tau, rho and the counts). Equals `psx denoise`. Ctrl-C cancels after an\n"
     "iteration (KeyboardInterrupt), the input untouched; ValueError names a bad parameter.")
      .c_str());
}

} // namespace psx_python
