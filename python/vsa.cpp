// Variational shape approximation from Python (ch. 5): the segmentation, its parameters from the
// data, a segmentation from given labels, and the polygonal reconstruction with its report.
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/vsa_estimate_parameters.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/vsa_segmentation_from_labels.h>

namespace psx_python {

namespace {

using Segmentation = psx::Vsa_segmentation;
using Mesh = psx::Vsa_reconstruction::Mesh;

// The point and normal maps of a segmentation call, the normals checked against the points.
struct Oriented_points
{
  const double* rows;
  std::vector<std::size_t> range;
  const double* normal_rows;

  Oriented_points(const Coordinates& points, const Coordinates& normals)
    : rows(rows_of(points, "points")), range(index_range(std::size_t(points.shape(0)))),
      normal_rows(optional_rows(normals, "normals", range.size()))
  {
  }
  auto parameters() const
  {
    return psx::parameters::point_map(Array_point_map{rows}).normal_map(Array_vector_input_map{normal_rows});
  }
};

// A labels array of a segmentation: the proxy of each point, -1 for unassigned.
py::array_t<std::int64_t> labels_of(const Segmentation& s)
{
  py::array_t<std::int64_t> labels{py::ssize_t(s.labels.size())};
  for(std::size_t i = 0; i < s.labels.size(); ++i)
    labels.mutable_data()[i] = s.labels[i] == Segmentation::unassigned ? -1 : std::int64_t(s.labels[i]);
  return labels;
}

// A Surface_mesh as (vertices (v, 3) float64, faces): a list of index lists, or a (f, 3) int64
// array for a triangle mesh.
py::tuple mesh_arrays(const Mesh& mesh, bool triangles)
{
  std::vector<Point> vertices;
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for(const auto v : mesh.vertices()) {
    index[std::size_t(v)] = vertices.size();
    vertices.push_back(mesh.point(v));
  }
  std::vector<std::vector<std::int64_t>> faces;
  for(const auto f : mesh.faces()) {
    std::vector<std::int64_t> face;
    for(const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      face.push_back(std::int64_t(index[std::size_t(v)]));
    faces.push_back(std::move(face));
  }
  if(!triangles)
    return py::make_tuple(rows_array(vertices), faces);
  py::array_t<std::int64_t> table({py::ssize_t(faces.size()), py::ssize_t(3)});
  for(std::size_t f = 0; f < faces.size(); ++f)
    std::copy(faces[f].begin(), faces[f].end(), table.mutable_data() + 3 * f);
  return py::make_tuple(rows_array(vertices), table);
}

py::dict reconstruction_report(const psx::Vsa_reconstruction& r)
{
  py::dict report;
  report["polygon_mesh"] = mesh_arrays(r.polygon_mesh, false);
  report["triangle_mesh"] = mesh_arrays(r.triangle_mesh, true);
  report["method"] = r.method;
  report["failure"] = r.failure;
  report["usable"] = r.usable();
  report["is_polygon_mesh"] = r.is_polygon_mesh;
  report["valid"] = r.valid;
  report["closed"] = r.closed;
  report["self_intersecting"] = r.self_intersecting;
  py::dict mip;
  mip["status"] = std::string(psx::to_string(r.mip.status));
  mip["solver"] = r.mip.solver;
  mip["seconds"] = r.mip.seconds;
  mip["variables"] = r.mip.variables;
  mip["integer_variables"] = r.mip.integer_variables;
  mip["constraints"] = r.mip.constraints;
  mip["objective"] = r.mip.objective;
  mip["message"] = r.mip.message;
  report["mip"] = mip;
  py::array_t<std::int64_t> triples({py::ssize_t(r.triples.size()), py::ssize_t(3)});
  for(std::size_t t = 0; t < r.triples.size(); ++t)
    std::copy(r.triples[t].begin(), r.triples[t].end(), triples.mutable_data() + 3 * t);
  report["triples"] = triples;
  report["vertices"] = rows_array(r.vertices);
  report["dropped_proxies"] = std::vector<std::int64_t>(r.dropped_proxies.begin(), r.dropped_proxies.end());
  report["far_vertex_triples"] = std::vector<std::int64_t>(r.far_vertex_triples.begin(), r.far_vertex_triples.end());
  return report;
}

} // namespace

void bind_vsa(py::module_& m)
{
  py::enum_<psx::Vsa_metric>(m, "VsaMetric", "The proxy metric: plane (scans) or normal (the thesis's L^{2,1}).")
    .value("plane", psx::Vsa_metric::plane)
    .value("normal", psx::Vsa_metric::normal);
  py::enum_<psx::Vsa_split_rule>(m, "VsaSplitRule", "How a proxy is split.")
    .value("normal_two_means", psx::Vsa_split_rule::normal_two_means)
    .value("principal_direction", psx::Vsa_split_rule::principal_direction);
  py::enum_<psx::Vsa_kappa_measure>(m, "VsaKappaMeasure", "What κ is compared with.")
    .value("saving_per_point", psx::Vsa_kappa_measure::saving_per_point)
    .value("mean", psx::Vsa_kappa_measure::mean)
    .value("sum", psx::Vsa_kappa_measure::sum);
  py::enum_<psx::Vsa_weighting>(m, "VsaWeighting", "The points' weights ω_j.")
    .value("uniform", psx::Vsa_weighting::uniform)
    .value("area", psx::Vsa_weighting::area);
  py::enum_<psx::Vsa_stop>(m, "VsaStop", "Why the VSA loop ended.")
    .value("converged", psx::Vsa_stop::converged)
    .value("cycle", psx::Vsa_stop::cycle)
    .value("max_iterations", psx::Vsa_stop::max_iterations)
    .value("cancelled", psx::Vsa_stop::cancelled);
  py::enum_<psx::Vsa_reconstruction_method>(m, "VsaReconstructionMethod", "Which surface is built.")
    .value("automatic", psx::Vsa_reconstruction_method::automatic)
    .value("thesis", psx::Vsa_reconstruction_method::thesis)
    .value("polyfit", psx::Vsa_reconstruction_method::polyfit);
  py::enum_<psx::Vsa_face_ordering>(m, "VsaFaceOrdering", "How a face's corners are ordered.")
    .value("boundary_chain", psx::Vsa_face_ordering::boundary_chain)
    .value("angle_around_center", psx::Vsa_face_ordering::angle_around_center);
  py::enum_<psx::Mip_solver>(m, "MipSolver", "PolyFit's mixed-integer solver.")
    .value("cbc", psx::Mip_solver::cbc)
    .value("glpk", psx::Mip_solver::glpk);

  py::class_<Segmentation>(m, "VsaSegmentation",
                           "A partition of the points into flat proxies (vsa_segment_point_set, "
                           "vsa_segmentation_from_labels); pass it to vsa_reconstruct_surface.")
    .def_property_readonly("labels", &labels_of, "(n,) int64: the proxy of each point, -1 for unassigned")
    .def_property_readonly(
      "proxies",
      [](const Segmentation& s) {
        py::list proxies;
        for(const psx::Vsa_proxy& p : s.proxies) {
          py::dict proxy;
          proxy["seed"] = p.seed;
          proxy["normal"] = std::vector<double>(p.normal.begin(), p.normal.end());
          proxy["center"] = std::vector<double>(p.center.begin(), p.center.end());
          proxy["energy"] = p.energy;
          proxy["weight"] = p.weight;
          proxy["size"] = p.size;
          proxies.append(proxy);
        }
        return proxies;
      },
      "list of dicts: seed (index), normal N_i, center c_i (plane metric), energy (5.3), weight, size")
    .def_property_readonly(
      "adjacency",
      [](const Segmentation& s) {
        py::array_t<std::int64_t> pairs({py::ssize_t(s.adjacency.size()), py::ssize_t(2)});
        for(std::size_t e = 0; e < s.adjacency.size(); ++e) {
          pairs.mutable_data()[2 * e] = s.adjacency[e].first;
          pairs.mutable_data()[2 * e + 1] = s.adjacency[e].second;
        }
        return pairs;
      },
      "(e, 2) int64: neighboring proxies i < j")
    .def_readonly("energy", &Segmentation::energy, "(5.4)")
    .def_readonly("floods", &Segmentation::floods, "floods done (iterations)")
    .def_readonly("stop", &Segmentation::stop, "why the loop ended (VsaStop)")
    .def_readonly("components", &Segmentation::components, "connected components of the neighborhood graph")
    .def_readonly("unassigned_points", &Segmentation::unassigned_points, "points labelled -1")
    .def_readonly("distance_scale", &Segmentation::distance_scale, "h of the plane metric, as resolved")
    .def_readonly("min_region_size", &Segmentation::min_region_size, "the smallest region, as resolved");

  m.def(
    "vsa_segment_point_set",
    [](const Coordinates& points, Coordinates normals, std::optional<psx::Neighborhood> neighborhood,
       psx::Vsa_metric metric, std::optional<double> distance_scale, double outlier_threshold,
       std::optional<long> min_region_size, double kappa, psx::Vsa_kappa_measure kappa_measure,
       psx::Vsa_split_rule split_rule, psx::Vsa_weighting weighting, long initial_proxies, long seed,
       long iterations, long threads) {
      const Oriented_points input(points, normals);
      Segmentation segmentation;
      run_released(Threads(threads), [&](auto tag, const auto& callback) {
        segmentation = psx::vsa_segment_point_set<decltype(tag)>(
          input.range, input.parameters()
                         .neighborhood(optional(neighborhood))
                         .vsa_metric(metric)
                         .vsa_distance_scale(optional(distance_scale))
                         .vsa_outlier_threshold(outlier_threshold)
                         .vsa_min_region_size(optional(min_region_size))
                         .vsa_kappa(kappa)
                         .vsa_kappa_measure(kappa_measure)
                         .vsa_split_rule(split_rule)
                         .vsa_weighting(weighting)
                         .vsa_initial_proxies(non_negative(initial_proxies, "vsa_initial_proxies"))
                         .random_seed(std::uint64_t(non_negative(seed, "random_seed")))
                         .number_of_iterations(iterations)
                         .callback(callback));
      });
      return segmentation;
    },
    py::arg("points"), py::arg("normals"), py::arg("neighborhood") = py::none(),
    py::arg("vsa_metric") = psx::defaults::vsa_metric, py::arg("vsa_distance_scale") = py::none(),
    py::arg("vsa_outlier_threshold") = psx::defaults::vsa_outlier_threshold,
    py::arg("vsa_min_region_size") = py::none(), py::arg("vsa_kappa") = psx::defaults::vsa_kappa,
    py::arg("vsa_kappa_measure") = psx::defaults::vsa_kappa_measure,
    py::arg("vsa_split_rule") = psx::defaults::vsa_split_rule, py::arg("vsa_weighting") = psx::defaults::vsa_weighting,
    py::arg("vsa_initial_proxies") = long(psx::defaults::vsa_initial_proxies), py::arg("random_seed") = 0,
    py::arg("number_of_iterations") = long(psx::defaults::vsa_max_floods), py::arg("threads") = 0,
    ("Segments points with normals into flat proxies: VSA on point sets with split and merge\n"
     "(§5.2.2-§5.2.4), seeded at random. points, normals: (n, 3) float64 (normals of either sign).\n"
     "None leaves a parameter to the C++ layer: neighborhood (Neighborhood.k_nearest(" +
     std::to_string(psx::defaults::vsa_k) +
     "), symmetrized), vsa_distance_scale (h, " +
     text_of(psx::defaults::vsa_distance_scale) +
     " of the bounding-box diagonal), vsa_min_region_size\n"
     "(" +
     text_of(psx::defaults::vsa_min_region_share) +
     " of the points, at least 3). vsa_outlier_threshold τ: inf assigns every reached point;\n"
     "vsa_kappa κ: inf disables split and merge. Returns a VsaSegmentation. Equals `psx vsa`'s\n"
     "segmentation. ValueError names a bad parameter; Ctrl-C cancels (KeyboardInterrupt).")
      .c_str());

  m.def(
    "vsa_segmentation_from_labels",
    [](const Coordinates& points, Coordinates normals, const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& labels,
       std::optional<psx::Neighborhood> neighborhood, std::optional<double> distance_scale, long threads) {
      const Oriented_points input(points, normals);
      psx::internal::require(labels.ndim() == 1, "labels", "a 1-d array", labels.ndim());
      const std::vector<std::int64_t> values(labels.data(), labels.data() + labels.shape(0));
      Segmentation segmentation;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        segmentation = psx::vsa_segmentation_from_labels<decltype(tag)>(
          input.range, values,
          input.parameters().neighborhood(optional(neighborhood)).vsa_distance_scale(optional(distance_scale)));
      });
      return segmentation;
    },
    py::arg("points"), py::arg("normals"), py::arg("labels"), py::arg("neighborhood") = py::none(),
    py::arg("vsa_distance_scale") = py::none(), py::arg("threads") = 0,
    "The segmentation a labelling into planes stands for (label >= 0: that proxy, < 0: unassigned):\n"
    "each proxy the least-energy plane of its points, the adjacency of the neighborhood graph. For\n"
    "vsa_reconstruct_surface on given planes. labels: (n,) integers. Returns a VsaSegmentation.");

  m.def(
    "estimate_vsa_parameters",
    [](const Coordinates& points, Coordinates normals, std::optional<psx::Neighborhood> neighborhood,
       std::optional<double> distance_scale, long threads) {
      const Oriented_points input(points, normals);
      psx::Vsa_parameter_estimate estimate;
      run_released(Threads(threads), [&](auto tag, const auto&) {
        estimate = psx::estimate_vsa_parameters<decltype(tag)>(
          input.range,
          input.parameters().neighborhood(optional(neighborhood)).vsa_distance_scale(optional(distance_scale)));
      });
      py::dict result;
      result["plane_deviation"] = estimate.plane_deviation;
      result["clutter_share"] = estimate.clutter_share;
      result["kappa"] = estimate.kappa;
      result["outlier_threshold"] = estimate.outlier_threshold;
      return result;
    },
    py::arg("points"), py::arg("normals"), py::arg("neighborhood") = py::none(),
    py::arg("vsa_distance_scale") = py::none(), py::arg("threads") = 0,
    "κ and τ of vsa_segment_point_set chosen from the data (`psx vsa --auto`). Returns a dict:\n"
    "plane_deviation, clutter_share, kappa (for vsa_kappa), outlier_threshold (for\n"
    "vsa_outlier_threshold); pass them with the same neighborhood and vsa_distance_scale.");

  m.def(
    "vsa_reconstruct_surface",
    [](const Coordinates& points, const Segmentation& segmentation, std::optional<Coordinates> normals,
       std::optional<psx::Neighborhood> neighborhood, double max_vertex_offset,
       std::optional<double> merge_distance, psx::Vsa_face_ordering ordering, psx::Vsa_reconstruction_method method,
       psx::Mip_solver solver, double time_limit, long max_planes) {
      const double* rows = rows_of(points, "points");
      const std::vector<std::size_t> range = index_range(std::size_t(points.shape(0)));
      const double* normal_rows = optional_rows(normals, "normals", range.size());
      psx::Vsa_reconstruction reconstruction;
      {
        py::gil_scoped_release release;
        const auto np = psx::parameters::point_map(Array_point_map{rows})
                          .neighborhood(optional(neighborhood))
                          .vsa_max_vertex_offset(max_vertex_offset)
                          .vsa_vertex_merge_distance(optional(merge_distance))
                          .vsa_face_ordering(ordering)
                          .vsa_reconstruction(method)
                          .vsa_mip_solver(solver)
                          .vsa_mip_time_limit(time_limit)
                          .vsa_polyfit_max_planes(non_negative(max_planes, "vsa_polyfit_max_planes"));
        reconstruction = normal_rows ? psx::vsa_reconstruct_surface(range, segmentation,
                                                                    np.normal_map(Array_vector_input_map{normal_rows}))
                                     : psx::vsa_reconstruct_surface(range, segmentation, np);
      }
      return reconstruction_report(reconstruction);
    },
    py::arg("points"), py::arg("segmentation"), py::arg("normals") = py::none(), py::arg("neighborhood") = py::none(),
    py::arg("vsa_max_vertex_offset") = psx::defaults::vsa_max_vertex_offset,
    py::arg("vsa_vertex_merge_distance") = py::none(), py::arg("vsa_face_ordering") = psx::defaults::vsa_face_ordering,
    py::arg("vsa_reconstruction") = psx::defaults::vsa_reconstruction,
    py::arg("vsa_mip_solver") = psx::defaults::vsa_mip_solver,
    py::arg("vsa_mip_time_limit") = psx::defaults::vsa_mip_time_limit,
    py::arg("vsa_polyfit_max_planes") = long(psx::defaults::vsa_polyfit_max_planes),
    ("The polygonal surface of a segmentation of `points`: Algorithm 4 (§5.3) with exact predicates,\n"
     "PolyFit where it fails (vsa_reconstruction automatic). neighborhood: the witnesses, None for\n"
     "Neighborhood.k_nearest(" +
     std::to_string(psx::defaults::vsa_witness_k) +
     "); vsa_vertex_merge_distance: a length, None for half the mean\n"
     "nearest-neighbor distance; vsa_mip_time_limit in seconds. normals: PolyFit's (None: each\n"
     "point its proxy's). Returns a dict: polygon_mesh (vertices (v, 3), faces as index lists),\n"
     "triangle_mesh (vertices, (f, 3) int64), method, failure ('' when usable), usable,\n"
     "is_polygon_mesh, valid, closed, self_intersecting, mip (PolyFit's report), triples, vertices,\n"
     "dropped_proxies, far_vertex_triples. Not cancellable (PolyFit stops at its time limit).")
      .c_str());
}

} // namespace psx_python
