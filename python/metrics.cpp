// The quality metrics of §8.4 and the synthetic point sets with their ground truth, from Python.
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/synthetic_scans.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace psx_python {

namespace {

using Mesh = CGAL::Surface_mesh<Point>;
using Synthetic = psx::Synthetic_point_set<Kernel>;
using Indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// The rows of an (m, 3) index array, checked against `count` vertices.
std::vector<std::array<std::size_t, 3>> triangles_of(const Indices& faces, std::size_t count, const char* name)
{
  if(faces.ndim() != 2 || faces.shape(1) != 3)
    throw std::invalid_argument("`" + std::string(name) + "` must have shape (f, 3)");
  std::vector<std::array<std::size_t, 3>> triangles(std::size_t(faces.shape(0)));
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(std::size_t c = 0; c < 3; ++c) {
      const std::int64_t v = faces.data()[3 * f + c];
      psx::internal::require(v >= 0 && std::size_t(v) < count, name, "indices of the vertices", v);
      triangles[f][c] = std::size_t(v);
    }
  return triangles;
}

// A triangle mesh of (vertices (v, 3), faces (f, 3)).
Mesh mesh_of(const Coordinates& vertices, const Indices& faces)
{
  std::vector<Point> points = points_of(vertices);
  const auto triangles = triangles_of(faces, points.size(), "reference_faces");
  std::vector<std::vector<std::size_t>> polygons;
  for(const auto& t : triangles)
    polygons.push_back({t[0], t[1], t[2]});
  Mesh mesh;
  psx::internal::require(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons), "reference_faces",
                         "an oriented manifold polygon mesh", "not one");
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

py::dict statistics_of(const psx::Distance_statistics& s)
{
  py::dict d;
  d["count"] = s.count;
  d["min"] = s.min;
  d["mean"] = s.mean;
  d["rms"] = s.rms;
  d["max"] = s.max;
  d["reference_diagonal"] = s.reference_diagonal;
  return d;
}

std::vector<Vector> vectors_of(const Coordinates& rows, const char* name)
{
  const double* data = rows_of(rows, name);
  std::vector<Vector> vectors;
  for(std::size_t i = 0; i < std::size_t(rows.shape(0)); ++i)
    vectors.push_back(get(Array_vector_input_map{data}, i));
  return vectors;
}

std::vector<std::int64_t> labels_of(const Indices& labels, const char* name)
{
  psx::internal::require(labels.ndim() == 1, name, "a 1-d array", labels.ndim());
  return std::vector<std::int64_t>(labels.data(), labels.data() + labels.shape(0));
}

py::dict synthetic_arrays(const Synthetic& set)
{
  py::dict d;
  d["points"] = rows_array(set.points);
  d["normals"] = rows_array(set.normals);
  py::array_t<std::int8_t> labels{py::ssize_t(set.size())};
  for(std::size_t i = 0; i < set.size(); ++i)
    labels.mutable_data()[i] = std::int8_t(set.labels[i]);
  d["labels"] = labels;
  return d;
}

// A synthetic set of given points and normals (labels face), for the functions that take one.
Synthetic synthetic_of(const Coordinates& points, const Coordinates& normals)
{
  Synthetic set;
  set.points = points_of(points);
  set.normals = vectors_of(normals, "normals");
  psx::internal::require(set.normals.size() == set.points.size(), "normals", "as many rows as `points`",
                         set.normals.size());
  set.labels.assign(set.points.size(), psx::Feature_label::face);
  return set;
}

const char* synthetic_returns =
  " Returns a dict: points (n, 3), normals (n, 3) exact unit outward normals (at edges and corners\n"
  "the normalized sum of the faces'), labels (n,) int8 FeatureLabel.";

// The generators' defaults are written as in their C++ declarations (synthetic_point_sets.h and
// synthetic_scans.h): default arguments, which a binding cannot read, unlike the named parameters'
// defaults:: constants.
void bind_synthetic(py::module_& m)
{
  py::enum_<psx::Square_sampling>(m, "SquareSampling", "How generate_unit_square samples.")
    .value("grid", psx::Square_sampling::grid)
    .value("uniform", psx::Square_sampling::uniform)
    .value("gaussian", psx::Square_sampling::gaussian);
  py::enum_<psx::Regular_polyhedron>(m, "RegularPolyhedron", "The five Platonic solids.")
    .value("tetrahedron", psx::Regular_polyhedron::tetrahedron)
    .value("cube", psx::Regular_polyhedron::cube)
    .value("octahedron", psx::Regular_polyhedron::octahedron)
    .value("dodecahedron", psx::Regular_polyhedron::dodecahedron)
    .value("icosahedron", psx::Regular_polyhedron::icosahedron);
  py::enum_<psx::Noise_direction>(m, "NoiseDirection", "Along the true normal or a random direction.")
    .value("along_normal", psx::Noise_direction::along_normal)
    .value("random", psx::Noise_direction::random);

  m.def(
    "generate_cube",
    [](long resolution, double side, bool low_density_sides) {
      return synthetic_arrays(psx::generate_cube<Kernel>(non_negative(resolution, "resolution"), side, low_density_sides));
    },
    py::arg("resolution"), py::arg("side") = 1., py::arg("low_density_sides") = false,
    (std::string("The cube [-side/2, side/2]^3 on a regular grid of `resolution` points per edge.") +
     synthetic_returns)
      .c_str());
  m.def(
    "generate_sphere",
    [](long count, double radius, std::uint64_t seed) {
      return synthetic_arrays(psx::generate_sphere<Kernel>(non_negative(count, "nb_points"), radius, seed));
    },
    py::arg("nb_points"), py::arg("radius") = 1., py::arg("seed") = 1,
    (std::string("nb_points uniformly random on a sphere of `radius` at the origin.") + synthetic_returns).c_str());
  m.def(
    "generate_torus",
    [](long count, double major_radius, double minor_radius, std::uint64_t seed) {
      return synthetic_arrays(
        psx::generate_torus<Kernel>(non_negative(count, "nb_points"), major_radius, minor_radius, seed));
    },
    py::arg("nb_points"), py::arg("major_radius") = 1., py::arg("minor_radius") = 0.4, py::arg("seed") = 1,
    (std::string("nb_points uniformly random (by area) on a torus around z.") + synthetic_returns).c_str());
  m.def(
    "generate_cylinder",
    [](long circles, long per_circle, double spacing, double radius) {
      return synthetic_arrays(psx::generate_cylinder<Kernel>(non_negative(circles, "nb_circles"),
                                                             non_negative(per_circle, "nb_per_circle"), spacing, radius));
    },
    py::arg("nb_circles") = 20, py::arg("nb_per_circle") = 100, py::arg("spacing") = 0.1, py::arg("radius") = 1.,
    (std::string("Circles of a cylinder around z, `spacing` apart (the set-up of §6.3.2).") + synthetic_returns).c_str());
  m.def(
    "thin_along_x",
    [](const Coordinates& points, const Coordinates& normals, std::uint64_t seed) {
      return synthetic_arrays(psx::thin_along_x(synthetic_of(points, normals), seed));
    },
    py::arg("points"), py::arg("normals"), py::arg("seed") = 1,
    "Keeps each point with a probability falling linearly along x (the thinned sets of ch. 6).\n"
    "Returns the kept points, normals and labels (labels face) as the generators do.");
  m.def(
    "generate_gaussian_bump",
    [](long resolution, double height, double width) {
      return synthetic_arrays(psx::generate_gaussian_bump<Kernel>(non_negative(resolution, "resolution"), height, width));
    },
    py::arg("resolution") = 40, py::arg("height") = 0.5, py::arg("width") = 0.25,
    (std::string("A Gaussian bump z = height exp(-r^2 / width^2) over a grid of the unit square.") +
     synthetic_returns)
      .c_str());
  m.def(
    "generate_unit_square",
    [](psx::Square_sampling sampling, long count, std::uint64_t seed) {
      return synthetic_arrays(psx::generate_unit_square<Kernel>(sampling, non_negative(count, "count"), seed));
    },
    py::arg("sampling"), py::arg("count"), py::arg("seed") = 1,
    (std::string("The unit square z = 0: a count x count grid, or count uniform or Gaussian points.") +
     synthetic_returns)
      .c_str());
  m.def(
    "generate_parallel_planes",
    [](long resolution, double gap) {
      return synthetic_arrays(psx::generate_parallel_planes<Kernel>(non_negative(resolution, "resolution"), gap));
    },
    py::arg("resolution") = 20, py::arg("gap") = 0.05,
    (std::string("Two parallel unit squares `gap` apart, normals facing away.") + synthetic_returns).c_str());
  m.def(
    "generate_regular_polyhedron",
    [](psx::Regular_polyhedron shape, double spacing, std::uint64_t seed) {
      return synthetic_arrays(psx::generate_regular_polyhedron<Kernel>(shape, spacing, seed));
    },
    py::arg("shape"), py::arg("spacing") = 0.05, py::arg("seed") = 1,
    (std::string("The surface of a Platonic solid (circumradius 1) sampled at about `spacing`.") + synthetic_returns)
      .c_str());
  m.def(
    "generate_prism",
    [](const std::vector<std::array<double, 2>>& outline, double height, double spacing, std::uint64_t seed) {
      return synthetic_arrays(psx::generate_prism<Kernel>(outline, height, spacing, seed));
    },
    py::arg("outline"), py::arg("height"), py::arg("spacing") = 0.05, py::arg("seed") = 1,
    (std::string("A prism over a simple polygon `outline` (list of (x, y), counterclockwise) from z = 0 to\n"
                 "`height`, sampled at about `spacing`.") +
     synthetic_returns)
      .c_str());
  m.def(
    "add_gaussian_noise",
    [](const Coordinates& points, const Coordinates& normals, double sigma, psx::Noise_direction direction,
       std::uint64_t seed) {
      Synthetic set = synthetic_of(points, normals);
      const double spacing = psx::add_gaussian_noise(set, sigma, direction, seed);
      return py::make_tuple(rows_array(set.points), spacing);
    },
    py::arg("points"), py::arg("normals"), py::arg("sigma_in_spacing"),
    py::arg("direction") = psx::Noise_direction::along_normal, py::arg("seed") = 1,
    "Gaussian noise of standard deviation sigma_in_spacing × ℓ, ℓ the mean nearest-neighbor distance\n"
    "of the clean points. Returns (noisy points (n, 3), ℓ); the input is not modified.");
  m.def(
    "uniform_outliers",
    [](const Coordinates& points, long count, std::uint64_t seed) {
      return rows_array(psx::uniform_outliers(points_of(points), non_negative(count, "nb_outliers"), seed));
    },
    py::arg("points"), py::arg("nb_outliers"), py::arg("seed") = 1,
    "nb_outliers points (m, 3) uniform in the bounding box of `points`: outliers to append to a sample.");
  m.def(
    "poisson_disk_sample_rectangle",
    [](double width, double height, double radius, long tries, std::uint64_t seed) {
      return rows_array(psx::poisson_disk_sample_rectangle<Kernel>(width, height, radius,
                                                                   non_negative(tries, "nb_tries"), seed));
    },
    py::arg("width"), py::arg("height"), py::arg("radius"), py::arg("nb_tries") = 30, py::arg("seed") = 1,
    "Bridson's Poisson-disk (blue noise) sample of [0, width] x [0, height] at z = 0, no two points\n"
    "closer than `radius` (§6.2, Fig. 6.6): (m, 3) float64.");
  m.def(
    "generate_l_building_scan",
    [](double spacing, double noise, double density_ratio, double clutter_share, std::uint64_t seed) {
      const auto scan = psx::generate_l_building_scan<Kernel>(spacing, noise, density_ratio, clutter_share, seed);
      py::dict d;
      d["points"] = rows_array(scan.points);
      d["normals"] = rows_array(scan.normals);
      d["plane"] = array_of(std::vector<std::int64_t>(scan.plane.begin(), scan.plane.end()));
      py::list planes;
      for(const auto& [normal, offset] : scan.planes)
        planes.append(py::make_tuple(std::vector<double>{normal.x(), normal.y(), normal.z()}, offset));
      d["planes"] = planes;
      d["corners"] = rows_array(scan.corners);
      return d;
    },
    py::arg("spacing") = 0.1, py::arg("noise") = 0.3, py::arg("density_ratio") = 3., py::arg("clutter_share") = 0.03,
    py::arg("seed") = 1,
    "A synthetic scan of an L-shaped building: 8 planes, 12 corners, density falling 3:1 along y,\n"
    "noise × spacing along the normals, clutter. Returns a dict: points (n, 3), normals (n, 3) true\n"
    "(zero for clutter), plane (n,) int64 (-1 clutter), planes [(normal, d) with n·p = d], corners (12, 3).");
}

} // namespace

void bind_metrics(py::module_& m)
{
  m.def(
    "adjusted_rand_index",
    [](const Indices& labels, const Indices& reference_labels) {
      return psx::adjusted_rand_index(labels_of(labels, "labels"), labels_of(reference_labels, "reference_labels"));
    },
    py::arg("labels"), py::arg("reference_labels"),
    "The adjusted Rand index of two labelings (1: the same partition, 0: chance); -1 is a label too.");
  m.def(
    "angular_deviations",
    [](const Coordinates& normals, const Coordinates& reference_normals) {
      return array_of(psx::angular_deviations(vectors_of(normals, "normals"),
                                              vectors_of(reference_normals, "reference_normals")));
    },
    py::arg("normals"), py::arg("reference_normals"),
    "The angle in degrees between each normal and its reference, (n,) float64 (signs count).");
  m.def(
    "mean_angular_deviation",
    [](const Coordinates& normals, const Coordinates& reference_normals) {
      return psx::mean_angular_deviation(vectors_of(normals, "normals"),
                                         vectors_of(reference_normals, "reference_normals"));
    },
    py::arg("normals"), py::arg("reference_normals"), "MAD (8.20) in degrees.");
  m.def(
    "sphere_shrinkage_measure",
    [](const Coordinates& points, const std::array<double, 3>& center, double radius) {
      const std::vector<Point> positions = points_of(points);
      return psx::sphere_shrinkage_measure(positions, Point(center[0], center[1], center[2]), radius);
    },
    py::arg("points"), py::arg("center"), py::arg("radius"),
    "E_v (8.18): the mean squared distance to `center` over radius²; 1 on the sphere itself.");
  m.def(
    "distances_to_surface",
    [](const Coordinates& points, const Coordinates& reference_vertices, const Indices& reference_faces) {
      const std::vector<Point> positions = points_of(points);
      const Mesh reference = mesh_of(reference_vertices, reference_faces);
      psx::Distance_statistics statistics;
      {
        py::gil_scoped_release release;
        statistics = psx::distances_to_surface(positions, reference);
      }
      return statistics_of(statistics);
    },
    py::arg("points"), py::arg("reference_vertices"), py::arg("reference_faces"),
    "Distances of the points to a triangle mesh (vertices (v, 3), faces (f, 3) int): a dict count,\n"
    "min, mean, rms, max (units of length) and reference_diagonal (of the mesh's bounding box).");
  m.def(
    "distances_to_points",
    [](const Coordinates& points, const Coordinates& reference_points) {
      const std::vector<Point> positions = points_of(points), reference = points_of(reference_points);
      psx::Distance_statistics statistics;
      {
        py::gil_scoped_release release;
        statistics = psx::distances_to_points(positions, reference);
      }
      return statistics_of(statistics);
    },
    py::arg("points"), py::arg("reference_points"),
    "Distances of the points to their nearest reference point: the statistics dict of\n"
    "distances_to_surface (reference_diagonal of the reference points).");
  m.def(
    "vertex_distance_error",
    [](const Coordinates& points, const Indices& triangles, const Coordinates& reference_vertices,
       const Indices& reference_faces) {
      const std::vector<Point> positions = points_of(points);
      const auto faces = triangles_of(triangles, positions.size(), "triangles");
      const Mesh reference = mesh_of(reference_vertices, reference_faces);
      py::gil_scoped_release release;
      return psx::vertex_distance_error(positions, faces, reference);
    },
    py::arg("points"), py::arg("triangles"), py::arg("reference_vertices"), py::arg("reference_faces"),
    "D_v (8.19): the area-weighted RMS distance of the vertices of a triangulation (points,\n"
    "triangles (t, 3)) to the reference mesh, in units of length.");
  m.def(
    "advancing_front_triangles",
    [](const Coordinates& points) {
      const std::vector<Point> positions = points_of(points);
      std::vector<std::array<std::size_t, 3>> triangles;
      {
        py::gil_scoped_release release;
        triangles = psx::advancing_front_triangles(positions);
      }
      py::array_t<std::int64_t> table({py::ssize_t(triangles.size()), py::ssize_t(3)});
      for(std::size_t t = 0; t < triangles.size(); ++t)
        std::copy(triangles[t].begin(), triangles[t].end(), table.mutable_data() + 3 * t);
      return table;
    },
    py::arg("points"),
    "A triangulation through the points by CGAL's advancing front (for vertex_distance_error):\n"
    "(t, 3) int64 indices, consistently oriented.");
  bind_synthetic(m);
}

} // namespace psx_python
