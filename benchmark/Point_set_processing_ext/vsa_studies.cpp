// The studies of thesis ch. 5 (VSA on point sets and the simplified reconstruction), re-made:
//
//   vsa_studies [--study table5.1|kappa|pipeline|noise|nonconvex|scans|all] [--data DIR] [--out DIR]
//               [--samples N] [--kappa K] [--models NAME,NAME...]
//
// table5.1: our reconstruction against CGAL's Garland-Heckbert edge collapse at the same
//   triangle count and CGAL's mesh VSA at the same number of proxies, by two-sided surface
//   distances. Models: a regular octahedron and dodecahedron (circumradius 1; the points are
//   random samples of their faces with exact normals, the reference is the exact solid), and
//   CGAL's fandisk, anchor_dense and rotor from DIR/meshes (the points are the mesh vertices
//   with the mean face normals at them, the reference the mesh).
// kappa (Fig. 5.8): a sweep of κ on a bullet (a cylinder with a hemispherical cap, sampled
//   with exact normals) and on the fandisk: proxies, floods, energy, faces, distances; writes
//   OUT/kappa_<model>_<κ>.xyz (x y z proxy) and .off (the reconstruction) for
//   scripts/plot_vsa.py.
// pipeline: the steps on the fandisk (seeds, first flood, first split and merge, the final
//   segmentation) as OUT/pipeline_fandisk_<step>.xyz, and the reconstruction as
//   OUT/pipeline_fandisk_4_segmentation.off, for the figure of the manual (scripts/plot_vsa.py).
// noise: the dodecahedron and the cube with Gaussian noise of σ = 0, 0.1, 0.3, 0.5 ℓ along the
//   normal (ℓ the mean nearest-neighbor distance), with the exact normals and with PCA normals
//   (k = 10) of the noisy points: proxies and distances against σ.
// nonconvex: prisms over an L, a U and a plus sign, reconstructed with faces along the region
//   boundary (ours) and by angle around the centroid (the thesis's, star-shaped faces only).
//
// scans (issue 24): the package's defaults (the plane metric) on scans and scan-like samples,
//   next to what a CGAL user would pick: CGAL's region growing + PolyFit, PolyFit on the true
//   planes where a model has them, and on a mesh, CGAL's Garland-Heckbert and mesh VSA. Models:
//   CGAL's scanned building (DIR/points_3/building.ply, true planes in `segment_index`), the
//   fandisk, anchor and rotor (20,000 random samples of the mesh with PCA normals, k = 16),
//   kitten and hippo1 (scans with the files' normals), and the synthetic L-shaped building
//   (generate_l_building_scan(), PCA normals, k = 16). --models picks some of them.
//
// Distances: N random points on each surface measured to the other one (AABB tree); "max" is
// the two-sided Hausdorff distance; all relative to the reference's bounding-box diagonal.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/synthetic_scans.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>
#include <CGAL/Point_set_processing_ext/vsa_estimate_parameters.h>
#include <CGAL/Point_set_processing_ext/vsa_segmentation_from_labels.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing.h>
#include <CGAL/Shape_detection/Region_growing/Region_growing_on_point_set.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/property_map.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Point_set = CGAL::Point_set_3<Point>;

namespace {

struct Model
{
  std::string name;
  Point_set points; // with normals
  Mesh reference;   // triangulated
};

Model regular_solid(const std::string& name, psx::Regular_polyhedron shape)
{
  Model model{name, {}, {}};
  const auto solid = psx::generate_regular_polyhedron(shape, 0.02, 5);
  model.points.add_normal_map();
  std::vector<Point> corners;
  for(std::size_t i = 0; i < solid.size(); ++i) {
    if(solid.labels[i] == psx::Feature_label::face)
      model.points.insert(solid.points[i], solid.normals[i]);
    if(solid.labels[i] == psx::Feature_label::corner)
      corners.push_back(solid.points[i]);
  }
  CGAL::convex_hull_3(corners.begin(), corners.end(), model.reference);
  // Edges split down to about twice the sampling spacing, so that the mesh-based methods (GH,
  // CGAL's mesh VSA) work on many elements, as on a scanned mesh; splitting keeps the surface
  // the exact solid (CGAL's mesh VSA gives 3 anchors on the 8 triangles of an octahedron).
  PMP::triangulate_faces(model.reference);
  PMP::split_long_edges(edges(model.reference), 0.04, model.reference);
  return model;
}

bool mesh_model(const std::string& name, const std::string& path, Model& model)
{
  model.name = name;
  if(!PMP::IO::read_polygon_mesh(path, model.reference) || model.reference.is_empty())
    return false;
  PMP::triangulate_faces(model.reference);
  const auto normals = psx::compute_mean_face_normals_at_vertices(model.reference);
  model.points.add_normal_map();
  std::size_t i = 0;
  for(auto v : model.reference.vertices())
    model.points.insert(model.reference.point(v), normals[i++]);
  return true;
}

struct Two_sided
{
  double min = 0., max = 0., mean = 0., rms = 0.; // relative to the reference's diagonal
};

// N random points on each surface, measured to the other; the statistics of both sets pooled.
Two_sided compare(const Mesh& reference, const Mesh& simplified, std::size_t samples)
{
  std::vector<Point> on_reference, on_simplified;
  // Seeded, so that a study run twice prints the same distances: `random_seed` for the uniform
  // sampling, and CGAL's default generator (seeded from the clock) for what draws from it.
  CGAL::get_default_random() = CGAL::Random(1);
  const auto sampling = CGAL::parameters::number_of_points_on_faces(samples)
                          .do_sample_edges(false)
                          .do_sample_vertices(false)
                          .random_seed(1);
  PMP::sample_triangle_mesh(reference, std::back_inserter(on_reference), sampling);
  PMP::sample_triangle_mesh(simplified, std::back_inserter(on_simplified), sampling);
  const psx::Distance_statistics a = psx::distances_to_surface(on_reference, simplified);
  const psx::Distance_statistics b = psx::distances_to_surface(on_simplified, reference);
  const double diagonal = psx::internal::bbox_diagonal(PMP::bbox(reference));
  Two_sided d;
  d.min = std::min(a.min, b.min) / diagonal;
  d.max = std::max(a.max, b.max) / diagonal;
  const double na = double(a.count), nb = double(b.count);
  d.mean = (a.mean * na + b.mean * nb) / (na + nb) / diagonal;
  d.rms = std::sqrt((a.rms * a.rms * na + b.rms * b.rms * nb) / (na + nb)) / diagonal;
  return d;
}

void print_row(const std::string& model, const std::string& method, std::size_t faces, std::size_t triangles,
               const Two_sided& d, const std::string& flags, double seconds)
{
  std::cout << "| " << model << " | " << method << " | " << faces << " | " << triangles << " | " << std::scientific
            << std::setprecision(3) << d.min << " | " << d.max << " | " << d.mean << " | " << d.rms << std::defaultfloat
            << " | " << flags << " | " << std::setprecision(3) << seconds << " |" << std::endl;
}

// The studies below are of the thesis's rule: its L^{2,1} metric, κ on the mean measure, with
// κ = 0.1 unless --kappa says otherwise (the package's default before the plane metric).
constexpr double thesis_kappa = 0.1;

// One segmentation and reconstruction with the thesis's metric and mean measure, at κ.
struct Our_result
{
  psx::Vsa_segmentation segmentation;
  psx::Vsa_reconstruction reconstruction;
  double seconds = 0.;
};

Our_result segment_and_reconstruct(const Point_set& points, double kappa,
                                   psx::Vsa_face_ordering ordering = psx::Vsa_face_ordering::boundary_chain)
{
  Our_result r;
  const auto start = std::chrono::steady_clock::now();
  r.segmentation = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    points, psx::parameters::normal_map(points.normal_map())
              .vsa_kappa(kappa)
              .vsa_metric(psx::Vsa_metric::normal)
              .vsa_kappa_measure(psx::Vsa_kappa_measure::mean));
  r.reconstruction = psx::vsa_reconstruct_surface(
    points, r.segmentation,
    psx::parameters::vsa_face_ordering(ordering).vsa_reconstruction(psx::Vsa_reconstruction_method::thesis));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string flags_of(const Our_result& r)
{
  const psx::Vsa_reconstruction& m = r.reconstruction;
  return std::string(m.closed ? "closed" : "open") + (m.is_polygon_mesh ? ", manifold" : ", not a mesh") +
         (m.self_intersecting ? ", self-intersecting" : "") + ", " + std::to_string(r.segmentation.proxies.size()) +
         " proxies" + (r.segmentation.stop == psx::Vsa_stop::converged ? "" : std::string(" (") + psx::to_string(r.segmentation.stop) + ")") +
         (m.dropped_proxies.empty() ? "" : ", " + std::to_string(m.dropped_proxies.size()) + " dropped") +
         (m.far_vertex_triples.empty() ? "" : ", " + std::to_string(m.far_vertex_triples.size()) + " far vertices");
}

// A triangle mesh from a soup of polygons (triangulated).
Mesh mesh_from_soup(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons)
{
  Mesh mesh;
  PMP::orient_polygon_soup(points, polygons);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  PMP::triangulate_faces(mesh);
  return mesh;
}

// The bullet of Fig. 5.8 (the thesis's model is not available): a cylinder of radius 1 from
// z = 0 to 3 under a hemispherical cap, closed by the disk z = 0. Random samples with density
// 1/spacing^2 and exact normals; the reference is a tessellation with 256 segments around (its
// distance to the smooth surface is below 1e-4 of the radius).
Model bullet(double spacing, std::uint64_t seed)
{
  Model model{"bullet", {}, {}};
  model.points.add_normal_map();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::normal_distribution<double> gaussian(0., 1.);
  const double pi = psx::internal::pi, height = 3.;
  const auto count = [&](double area) { return std::size_t(std::lround(area / (spacing * spacing))); };
  for(std::size_t i = 0, n = count(2. * pi * height); i < n; ++i) {
    const double angle = 2. * pi * unit(rng), z = height * unit(rng);
    model.points.insert(Point(std::cos(angle), std::sin(angle), z), Vector(std::cos(angle), std::sin(angle), 0.));
  }
  for(std::size_t i = 0, n = count(2. * pi); i < n;) { // uniform on the upper half sphere
    const Vector d(gaussian(rng), gaussian(rng), gaussian(rng));
    const double length = std::sqrt(d.squared_length());
    if(length < 1e-12)
      continue;
    const Vector u = d / length * (d.z() < 0. ? -1. : 1.);
    model.points.insert(Point(u.x(), u.y(), height + u.z()), u);
    ++i;
  }
  for(std::size_t i = 0, n = count(pi); i < n;) { // the disk, by rejection
    const double x = 2. * unit(rng) - 1., y = 2. * unit(rng) - 1.;
    if(x * x + y * y > 1.)
      continue;
    model.points.insert(Point(x, y, 0.), Vector(0., 0., -1.));
    ++i;
  }
  const std::size_t segments = 256, latitudes = 64;
  std::vector<Point> vertices;
  std::vector<std::vector<std::size_t>> polygons;
  const auto ring_point = [&](std::size_t s, double radius, double z) {
    const double angle = 2. * pi * double(s % segments) / double(segments);
    return Point(radius * std::cos(angle), radius * std::sin(angle), z);
  };
  // Rings: z = 0, then the cap's latitudes from z = 3 up; the pole last.
  for(std::size_t s = 0; s < segments; ++s)
    vertices.push_back(ring_point(s, 1., 0.));
  for(std::size_t l = 0; l < latitudes; ++l) {
    const double polar = 0.5 * pi * double(l) / double(latitudes); // 0 at the equator
    for(std::size_t s = 0; s < segments; ++s)
      vertices.push_back(ring_point(s, std::cos(polar), height + std::sin(polar)));
  }
  const std::size_t pole = vertices.size();
  vertices.emplace_back(0., 0., height + 1.);
  const std::size_t bottom = vertices.size();
  vertices.emplace_back(0., 0., 0.);
  for(std::size_t ring = 0; ring < latitudes; ++ring)
    for(std::size_t s = 0; s < segments; ++s) {
      const std::size_t a = ring * segments + s, b = ring * segments + (s + 1) % segments;
      polygons.push_back({a, b, b + segments, a + segments});
    }
  for(std::size_t s = 0; s < segments; ++s) {
    const std::size_t top = latitudes * segments;
    polygons.push_back({top + s, top + (s + 1) % segments, pole});
    polygons.push_back({(s + 1) % segments, s, bottom});
  }
  model.reference = mesh_from_soup(vertices, polygons);
  return model;
}

// A prism over `outline` of height 1: face samples with exact normals, the exact prism.
Model prism(const std::string& name, const std::vector<std::array<double, 2>>& outline, double spacing)
{
  Model model{name, {}, {}};
  const auto sampled = psx::generate_prism(outline, 1., spacing, 5);
  model.points.add_normal_map();
  for(std::size_t i = 0; i < sampled.size(); ++i)
    if(sampled.labels[i] == psx::Feature_label::face)
      model.points.insert(sampled.points[i], sampled.normals[i]);
  std::vector<Point> vertices;
  for(double z : {0., 1.})
    for(const auto& c : outline)
      vertices.emplace_back(c[0], c[1], z);
  const std::size_t k = outline.size();
  std::vector<std::vector<std::size_t>> polygons(2);
  for(std::size_t i = 0; i < k; ++i) {
    polygons[0].push_back(k - 1 - i); // bottom, reversed
    polygons[1].push_back(k + i);
    polygons.push_back({i, (i + 1) % k, k + (i + 1) % k, k + i});
  }
  model.reference = mesh_from_soup(vertices, polygons);
  return model;
}

void print_header()
{
  std::cout << "| model | method | faces | triangles | min | max (Hausdorff) | mean | RMS | checks | time [s] |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
}

// Our row of a table, or a row of dashes when there is no surface to measure.
void print_ours(const Model& model, const std::string& method, const Our_result& r, std::size_t samples)
{
  const std::size_t triangles = r.reconstruction.triangle_mesh.number_of_faces();
  if(triangles == 0)
    std::cout << "| " << model.name << " | " << method << " | 0 | 0 | - | - | - | - | " << flags_of(r) << " | "
              << std::setprecision(3) << r.seconds << " |\n";
  else
    print_row(model.name, method, r.reconstruction.polygon_mesh.number_of_faces(), triangles,
              compare(model.reference, r.reconstruction.triangle_mesh, samples), flags_of(r), r.seconds);
}

void table_5_1(const std::string& data, std::size_t samples, double kappa)
{
  std::vector<Model> models;
  models.push_back(regular_solid("octahedron", psx::Regular_polyhedron::octahedron));
  models.push_back(regular_solid("dodecahedron", psx::Regular_polyhedron::dodecahedron));
  for(const std::string name : {"fandisk", "anchor_dense", "rotor"}) {
    Model model;
    if(mesh_model(name, data + "/meshes/" + name + ".off", model))
      models.push_back(std::move(model));
    else
      std::cerr << "vsa_studies: " << data << "/meshes/" << name << ".off not readable, skipped\n";
  }

  std::cout << "## Table 5.1 re-made: distances to the original surface (both ways, " << samples
            << " samples per side), relative to its bounding-box diagonal; kappa " << kappa << "\n\n";
  print_header();
  for(Model& model : models) {
    std::cerr << "vsa_studies: " << model.name << ", " << model.points.size() << " points, "
              << model.reference.number_of_faces() << " reference triangles\n";
    const Our_result ours = segment_and_reconstruct(model.points, kappa);
    const psx::Vsa_segmentation& segmentation = ours.segmentation;
    const std::size_t triangles = ours.reconstruction.triangle_mesh.number_of_faces();
    print_ours(model, "ours (point-set VSA)", ours, samples);
    if(triangles == 0)
      continue;

    // Garland-Heckbert edge collapse down to the same number of triangles (the collapse stops at
    // the first edge count below 3/2 of it, so it may end a few triangles under).
    Mesh collapsed = model.reference;
    const auto gh_start = std::chrono::steady_clock::now();
    {
      namespace SMS = CGAL::Surface_mesh_simplification;
      using GH = SMS::GarlandHeckbert_plane_policies<Mesh, Kernel>;
      const GH policies(collapsed);
      // A closed triangle mesh has 3F/2 edges: stop at the edge count of `triangles` faces.
      SMS::Count_stop_predicate<Mesh> stop(3 * triangles / 2);
      SMS::edge_collapse(collapsed, stop,
                         CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
    }
    const double gh_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - gh_start).count();
    print_row(model.name, "CGAL Garland-Heckbert", collapsed.number_of_faces(), collapsed.number_of_faces(),
              compare(model.reference, collapsed, samples), CGAL::is_closed(collapsed) ? "closed" : "open", gh_seconds);

    // CGAL's mesh VSA with the same number of proxies, on the reference mesh.
    const auto vsa_start = std::chrono::steady_clock::now();
    std::vector<Point> anchors;
    std::vector<std::array<std::size_t, 3>> triangles_out;
    CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
      model.reference, CGAL::parameters::max_number_of_proxies(segmentation.proxies.size())
                         .number_of_iterations(30)
                         .anchors(std::back_inserter(anchors))
                         .triangles(std::back_inserter(triangles_out)));
    const double vsa_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - vsa_start).count();
    std::vector<std::vector<std::size_t>> polygons;
    for(const auto& t : triangles_out)
      polygons.push_back({t[0], t[1], t[2]});
    Mesh cgal_vsa;
    bool is_mesh = PMP::is_polygon_soup_a_polygon_mesh(polygons);
    if(is_mesh)
      PMP::polygon_soup_to_polygon_mesh(anchors, polygons, cgal_vsa);
    if(cgal_vsa.number_of_faces() > 0)
      print_row(model.name, "CGAL mesh VSA", polygons.size(), polygons.size(), compare(model.reference, cgal_vsa, samples),
                std::string(CGAL::is_closed(cgal_vsa) ? "closed" : "open") + ", " +
                  std::to_string(segmentation.proxies.size()) + " proxies",
                vsa_seconds);
    else
      std::cout << "| " << model.name << " | CGAL mesh VSA | " << polygons.size() << " | " << polygons.size()
                << " | - | - | - | - | not a polygon mesh | " << vsa_seconds << " |\n";
  }
  std::cout << "\nThesis Table 5.1 (Metro, absolute units of its models): dodecahedron ours max 0.0776, mean "
               "0.0233, RMS 0.0297; octahedron ours max 0.0348, mean 0.0097, RMS 0.0117; Garland-Heckbert 0 on "
               "both (its simplification of a polyhedron is exact).\n";
}

// The points with their proxy (-1: none yet), for scripts/plot_vsa.py.
void write_labels(const std::string& path, const Point_set& points, const std::vector<std::uint32_t>& labels)
{
  std::ofstream xyz(path);
  xyz << "# x y z proxy\n";
  for(std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points.point(i);
    xyz << p.x() << " " << p.y() << " " << p.z() << " "
        << (labels[i] == std::numeric_limits<std::uint32_t>::max() ? -1 : long(labels[i])) << "\n";
  }
}

void write_mesh(const std::string& path, const psx::Vsa_reconstruction::Mesh& mesh)
{
  std::ofstream off(path);
  off << std::setprecision(17);
  CGAL::IO::write_OFF(off, mesh);
}

// The steps of the method on the fandisk, one file each: the figure of the manual.
void pipeline_steps(const std::string& data, const std::string& out, double kappa)
{
  Model model;
  if(!mesh_model("fandisk", data + "/meshes/fandisk.off", model)) {
    std::cerr << "vsa_studies: no fandisk in " << data << "/meshes, pipeline skipped\n";
    return;
  }
  std::filesystem::create_directories(out);
  const std::vector<Point> positions(model.points.points().begin(), model.points.points().end());
  const std::vector<Vector> normals(model.points.normals().begin(), model.points.normals().end());
  const psx::Kd_tree_search<Kernel> search(positions);
  psx::Point_set_shape_approximation::Options options;
  options.metric = psx::Vsa_metric::normal;
  options.kappa_measure = psx::Vsa_kappa_measure::mean;
  options.kappa = kappa;
  psx::Point_set_shape_approximation approximation(
    positions, normals,
    psx::compute_neighborhoods<CGAL::Sequential_tag>(search, psx::Neighborhood::k_nearest(psx::defaults::vsa_k)),
    {}, options);
  const std::string prefix = out + "/pipeline_fandisk_";
  approximation.initialize_random_seeds(5, 0);
  std::vector<std::uint32_t> seeds(positions.size(), std::numeric_limits<std::uint32_t>::max());
  for(std::uint32_t i = 0; i < approximation.proxies().size(); ++i)
    seeds[approximation.proxies()[i].seed] = i;
  write_labels(prefix + "1_seeds.xyz", model.points, seeds);
  approximation.flood();
  approximation.update_proxies();
  write_labels(prefix + "2_first_flood.xyz", model.points, approximation.labels());
  approximation.split_and_merge();
  approximation.flood();
  approximation.update_proxies();
  write_labels(prefix + "3_split_and_merge.xyz", model.points, approximation.labels());
  const psx::Vsa_stop stop = approximation.run(psx::defaults::vsa_max_floods);
  write_labels(prefix + "4_segmentation.xyz", model.points, approximation.labels());
  psx::Vsa_segmentation segmentation;
  segmentation.labels = approximation.labels();
  segmentation.proxies = approximation.proxies();
  segmentation.adjacency = approximation.adjacency();
  const psx::Vsa_reconstruction reconstruction = psx::vsa_reconstruct_surface(
    model.points, segmentation, psx::parameters::vsa_reconstruction(psx::Vsa_reconstruction_method::thesis));
  write_mesh(prefix + "4_segmentation.off", reconstruction.polygon_mesh);
  std::cout << "## Pipeline on the fandisk: 5 random seeds, kappa " << kappa << ", "
            << approximation.proxies().size() << " proxies after " << approximation.floods() << " more floods ("
            << psx::to_string(stop) << "), "
            << reconstruction.polygon_mesh.number_of_faces() << " faces; files " << prefix << "*\n\n";
}

// Fig. 5.8: the κ sweep, with the files for the figure.
void kappa_sweep(const std::string& data, const std::string& out, std::size_t samples)
{
  std::vector<Model> models;
  models.push_back(bullet(0.04, 11));
  Model fandisk;
  if(mesh_model("fandisk", data + "/meshes/fandisk.off", fandisk))
    models.push_back(std::move(fandisk));
  std::filesystem::create_directories(out);
  std::cout << "## Fig. 5.8 re-made: the effect of kappa (mean measure), random seeding from one proxy\n\n"
            << "| model | kappa | proxies | floods | energy (5.4) | faces | max (Hausdorff) | mean | checks |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  for(const Model& model : models)
    for(const double kappa : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2}) {
      const Our_result r = segment_and_reconstruct(model.points, kappa);
      std::ostringstream tag;
      tag << out << "/kappa_" << model.name << "_" << kappa;
      write_labels(tag.str() + ".xyz", model.points, r.segmentation.labels);
      write_mesh(tag.str() + ".off", r.reconstruction.polygon_mesh);
      std::cout << "| " << model.name << " | " << kappa << " | " << r.segmentation.proxies.size() << " | "
                << r.segmentation.floods << " | " << std::setprecision(4) << r.segmentation.energy << " | "
                << r.reconstruction.polygon_mesh.number_of_faces() << " | ";
      if(r.reconstruction.triangle_mesh.number_of_faces() > 0) {
        const Two_sided d = compare(model.reference, r.reconstruction.triangle_mesh, samples);
        std::cout << std::scientific << std::setprecision(3) << d.max << " | " << d.mean << std::defaultfloat;
      } else
        std::cout << "- | -";
      std::cout << " | " << flags_of(r) << " |" << std::endl;
    }
}

// Gaussian noise along the normal, exact and PCA normals.
void noise_study(std::size_t samples, double kappa)
{
  std::cout << "## Noise: sigma in mean nearest-neighbor spacings along the normal; kappa " << kappa << "\n\n";
  print_header();
  for(const auto& [name, shape] : {std::pair<std::string, psx::Regular_polyhedron>{"cube", psx::Regular_polyhedron::cube},
                                   {"dodecahedron", psx::Regular_polyhedron::dodecahedron}}) {
    const Model clean = regular_solid(name, shape);
    for(const double sigma : {0., 0.1, 0.3, 0.5}) {
      psx::Synthetic_point_set<Kernel> noisy;
      for(std::size_t i = 0; i < clean.points.size(); ++i)
        noisy.add(clean.points.point(i), clean.points.normal(i));
      psx::add_gaussian_noise(noisy, sigma, psx::Noise_direction::along_normal, 3);
      for(const bool pca : {false, true}) {
        Model model{name, {}, clean.reference};
        model.points.add_normal_map();
        for(std::size_t i = 0; i < noisy.size(); ++i)
          model.points.insert(noisy.points[i], noisy.normals[i]);
        if(pca) { // oriented by the exact normals: the study is about their directions
          psx::estimate_pca_normals<CGAL::Parallel_tag>(model.points, 10, psx::parameters::normal_map(model.points.normal_map()));
          for(std::size_t i = 0; i < noisy.size(); ++i)
            if(model.points.normal(i) * noisy.normals[i] < 0.)
              model.points.normal(i) = -model.points.normal(i);
        }
        std::ostringstream method;
        method << "sigma " << sigma << ", " << (pca ? "PCA normals (k = 10)" : "exact normals");
        print_ours(model, method.str(), segment_and_reconstruct(model.points, kappa), samples);
      }
    }
  }
}

// Faces that are not star-shaped about their centroids.
void nonconvex_study(std::size_t samples, double kappa)
{
  std::cout << "## Non-star-shaped faces: prisms of height 1, faces along the region boundary or by angle\n\n";
  print_header();
  const std::vector<Model> models{
    prism("L prism", {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, 0.05),
    prism("U prism", {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, 0.05),
    prism("plus prism", {{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}}, 0.05)};
  for(const Model& model : models) {
    print_ours(model, "ours (boundary chain)", segment_and_reconstruct(model.points, kappa), samples);
    print_ours(model, "thesis (angle around centroid)",
               segment_and_reconstruct(model.points, kappa, psx::Vsa_face_ordering::angle_around_center), samples);
  }
}


// ---------------------------------------------------------------------------------------------
// The scans study (issue 24 §3).

struct Scan_model
{
  std::string name;
  Point_set points;              // with normals
  std::vector<int> truth;        // true plane per point (-1: none), or empty
  Mesh reference;                // the mesh the points sample, or empty
  double diagonal = 0.;          // of the points' bounding box: the unit of every distance
};

double points_diagonal(const Point_set& points)
{
  return psx::internal::bbox_diagonal(CGAL::bbox_3(points.points().begin(), points.points().end()));
}

bool read_scan(const std::string& name, const std::string& path, Scan_model& model)
{
  std::ifstream in(path, std::ios::binary);
  model.name = name;
  if(!in || !CGAL::IO::read_point_set(path, model.points) || model.points.empty())
    return false;
  if(!model.points.has_normal_map()) {
    model.points.add_normal_map();
    psx::estimate_pca_normals<CGAL::Parallel_tag>(model.points, 16,
                                                  psx::parameters::normal_map(model.points.normal_map()));
  }
  const auto plane = model.points.property_map<int>("segment_index");
  if(plane.second)
    for(const auto item : model.points)
      model.truth.push_back(plane.first[item]);
  model.diagonal = points_diagonal(model.points);
  return true;
}

std::vector<Scan_model> scan_models(const std::string& data, const std::set<std::string>& wanted)
{
  const auto want = [&](const std::string& name) { return wanted.empty() || wanted.count(name) > 0; };
  std::vector<Scan_model> models;
  const auto add = [&](bool ok, Scan_model&& model, const std::string& path) {
    if(ok)
      models.push_back(std::move(model));
    else
      std::cerr << "vsa_studies: " << path << " not readable, skipped\n";
  };
  if(want("building")) {
    Scan_model m;
    add(read_scan("building", data + "/points_3/building.ply", m), std::move(m), data + "/points_3/building.ply");
  }
  for(const std::string name : {"fandisk", "anchor", "rotor"})
    if(want(name)) {
      // A scan of the mesh: 20,000 uniform random samples of its faces (the anchor and rotor
      // have 519 and 600 vertices), with PCA normals (k = 16), as `psx vsa` estimates them.
      Scan_model m;
      m.name = name;
      const std::string path = data + "/meshes/" + name + ".off";
      const bool ok = PMP::IO::read_polygon_mesh(path, m.reference) && !m.reference.is_empty();
      if(ok) {
        PMP::triangulate_faces(m.reference);
        std::vector<Point> samples;
        CGAL::get_default_random() = CGAL::Random(1); // the sampling draws from it too (seeded from the clock)
        PMP::sample_triangle_mesh(m.reference, std::back_inserter(samples),
                                  CGAL::parameters::number_of_points_on_faces(20000)
                                    .do_sample_edges(false)
                                    .do_sample_vertices(false)
                                    .random_seed(1));
        m.points.add_normal_map();
        for(const Point& p : samples)
          m.points.insert(p);
        psx::estimate_pca_normals<CGAL::Parallel_tag>(m.points, 16, psx::parameters::normal_map(m.points.normal_map()));
        m.diagonal = points_diagonal(m.points);
      }
      add(ok, std::move(m), path);
    }
  for(const std::string name : {"kitten", "hippo1"})
    if(want(name)) {
      Scan_model m;
      const std::string path = data + "/points_3/" + name + (name == "kitten" ? ".xyz" : ".ply");
      add(read_scan(name, path, m), std::move(m), path);
    }
  if(want("L")) {
    // The floors' case: noise 0.3 spacing, density 3:1, 3 % clutter, PCA normals (k = 16).
    const auto scan = psx::generate_l_building_scan(0.1, 0.3, 3., 0.03, 5);
    Scan_model m;
    m.name = "synthetic L";
    m.points.add_normal_map();
    for(const Point& p : scan.points)
      m.points.insert(p);
    psx::estimate_pca_normals<CGAL::Parallel_tag>(m.points, 16, psx::parameters::normal_map(m.points.normal_map()));
    m.truth = scan.plane;
    m.diagonal = points_diagonal(m.points);
    models.push_back(std::move(m));
  }
  return models;
}

// The adjusted Rand index of `labels` on the points of a true plane (an unassigned point is
// one more cluster, -1), or NaN without truth.
double ari_on_planes(const std::vector<std::uint32_t>& labels, const std::vector<int>& truth)
{
  if(truth.empty())
    return std::numeric_limits<double>::quiet_NaN();
  std::vector<long> ours, reference;
  for(std::size_t i = 0; i < truth.size(); ++i)
    if(truth[i] >= 0) {
      ours.push_back(labels[i] == psx::Vsa_segmentation::unassigned ? -1 : long(labels[i]));
      reference.push_back(truth[i]);
    }
  return psx::adjusted_rand_index(ours, reference);
}

std::size_t planes_of(const psx::Vsa_segmentation& s)
{
  return std::size_t(std::count_if(s.proxies.begin(), s.proxies.end(), [](const psx::Vsa_proxy& p) { return p.size >= 3; }));
}

// CGAL's Shape_detection region growing on planes, as a CGAL user sets it up for a scan: a
// sphere of 2 % of the diagonal, 0.2 % of it off the plane, 25 degrees, and regions of at
// least 0.2 % of the points (200 of the building's 100,000; 10 at least). Labels per point.
std::vector<int> cgal_region_growing(const Scan_model& model)
{
  using Item = std::pair<Point, Vector>;
  using Items = std::vector<Item>;
  using Point_map = CGAL::First_of_pair_property_map<Item>;
  using Normal_map = CGAL::Second_of_pair_property_map<Item>;
  namespace SD = CGAL::Shape_detection::Point_set;
  using Neighbor_query = SD::Sphere_neighbor_query<Kernel, Items, Point_map>;
  using Region_type = SD::Least_squares_plane_fit_region<Kernel, Items, Point_map, Normal_map>;
  using Sorting = SD::Least_squares_plane_fit_sorting<Kernel, Items, Neighbor_query, Point_map>;
  using Region_growing = CGAL::Shape_detection::Region_growing<Items, Neighbor_query, Region_type, typename Sorting::Seed_map>;
  Items items;
  for(const auto item : model.points)
    items.emplace_back(model.points.point(item), model.points.normal(item));
  Neighbor_query neighbors(items, 0.02 * model.diagonal);
  const std::size_t min_region = std::max<std::size_t>(10, items.size() / 500);
  Region_type region(items, 0.002 * model.diagonal, 25., min_region);
  Sorting sorting(items, neighbors);
  sorting.sort();
  Region_growing growing(items, neighbors, region, sorting.seed_map());
  std::vector<std::vector<std::size_t>> regions;
  growing.detect(std::back_inserter(regions));
  std::vector<int> labels(items.size(), -1);
  for(std::size_t r = 0; r < regions.size(); ++r)
    for(std::size_t i : regions[r])
      labels[i] = int(r);
  return labels;
}

struct Scan_row
{
  std::string method;
  std::size_t planes = 0;
  double ari = std::numeric_limits<double>::quiet_NaN();
  std::string checks;
  const Mesh* triangles = nullptr; // the model measured, or none
  std::size_t faces = 0;
  double seconds = 0.;
};

std::string checks_of(const psx::Vsa_reconstruction& r)
{
  if(r.polygon_mesh.is_empty())
    return "no model: " + r.failure;
  return std::string(r.closed ? "closed" : "open") + (r.is_polygon_mesh ? ", manifold" : ", not manifold") +
         (r.self_intersecting ? ", self-intersecting" : ", no self-intersection");
}

std::string fixed(double v, int digits)
{
  if(std::isnan(v))
    return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

std::string relative(double v)
{
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << v;
  return out.str();
}

void print_scan_row(const Scan_model& model, const Scan_row& row, std::size_t samples)
{
  std::cout << "| " << model.name << " | " << row.method << " | " << row.planes << " | " << fixed(row.ari, 3) << " | "
            << row.faces << " | " << (row.triangles ? row.triangles->number_of_faces() : 0) << " | " << row.checks
            << " | ";
  if(row.triangles && row.triangles->number_of_faces() > 0) {
    const psx::Distance_statistics to_model = psx::distances_to_surface(model.points, *row.triangles);
    std::vector<Point> on_model;
    CGAL::get_default_random() = CGAL::Random(1);
    PMP::sample_triangle_mesh(*row.triangles, std::back_inserter(on_model),
                              CGAL::parameters::number_of_points_on_faces(samples).random_seed(1));
    const psx::Distance_statistics to_points = psx::distances_to_points(on_model, model.points.points());
    std::cout << relative(to_model.mean / model.diagonal) << " | " << relative(to_model.rms / model.diagonal) << " | "
              << relative(to_model.max / model.diagonal) << " | " << relative(to_points.max / model.diagonal) << " | ";
    if(model.reference.is_empty())
      std::cout << "- | ";
    else
      std::cout << relative(compare(model.reference, *row.triangles, samples).max) << " | ";
  }
  else
    std::cout << "- | - | - | - | - | ";
  std::cout << fixed(row.seconds, 2) << " |" << std::endl;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The study's PolyFit: up to 100 planes (the default stops at 64), the default budget. The
// budget bounds the program's solve, not the candidate faces' making: on the kitten's region
// growing (213 planes), that ran for more than 10 minutes and took 7 GB.
psx::Vsa_reconstruction reconstruct(const Point_set& points, const psx::Vsa_segmentation& segmentation,
                                    psx::Vsa_reconstruction_method method)
{
  return psx::vsa_reconstruct_surface(
    points, segmentation,
    psx::parameters::normal_map(points.normal_map()).vsa_reconstruction(method).vsa_polyfit_max_planes(100));
}

void scans_study(const std::string& data, std::size_t samples, const std::set<std::string>& wanted)
{
  std::cout << "## Scans: the defaults against CGAL's region growing + PolyFit, PolyFit on the true planes, and "
               "Garland-Heckbert and mesh VSA on meshes\n\n"
            << "Distances relative to the points' bounding-box diagonal: points to model (mean, RMS, max), the "
               "model's "
            << samples << " samples to the nearest point (max: its side of the Hausdorff distance), and the "
                          "two-sided Hausdorff distance to the mesh where the points sample one. One thread.\n\n"
            << "| model | method | planes | ARI | faces | triangles | checks | points to model, mean | RMS | max | "
               "model to points, max | Hausdorff to mesh | time [s] |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Scan_model& model : scan_models(data, wanted)) {
    std::cerr << "vsa_studies: " << model.name << ", " << model.points.size() << " points\n";
    const auto start = std::chrono::steady_clock::now();
    const psx::Vsa_segmentation ours = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
      model.points, psx::parameters::normal_map(model.points.normal_map()));
    const double segmentation_seconds = seconds_since(start);
    const std::string stop = std::string(", ") + psx::to_string(ours.stop) + " after " + std::to_string(ours.floods) + " floods, " +
                             std::to_string(ours.unassigned_points) + " unassigned";
    psx::Vsa_reconstruction chosen;
    for(const auto method : {psx::Vsa_reconstruction_method::thesis, psx::Vsa_reconstruction_method::polyfit}) {
      const auto reconstruction_start = std::chrono::steady_clock::now();
      const psx::Vsa_reconstruction r = reconstruct(model.points, ours, method);
      const double seconds = segmentation_seconds + seconds_since(reconstruction_start);
      print_scan_row(model,
                     {std::string("ours, ") + psx::to_string(method) + (method == psx::Vsa_reconstruction_method::polyfit ? std::string(" (") + psx::to_string(r.mip.status) + ")" : std::string()),
                      planes_of(ours), ari_on_planes(ours.labels, model.truth), checks_of(r) + stop,
                      &r.triangle_mesh, r.polygon_mesh.number_of_faces(), seconds},
                     samples);
      // The default, automatic: Algorithm 4's model when usable, else PolyFit's.
      if(chosen.polygon_mesh.is_empty() && r.usable())
        chosen = r;
    }

    // --auto: κ and τ from the data; a row of its own where they differ from the defaults.
    psx::Vsa_reconstruction automatic;
    const auto auto_start = std::chrono::steady_clock::now();
    const psx::Vsa_parameter_estimate estimate =
      psx::estimate_vsa_parameters<CGAL::Sequential_tag>(model.points, psx::parameters::normal_map(model.points.normal_map()));
    std::ostringstream estimated_text;
    estimated_text << "median deviation " << std::setprecision(2) << estimate.plane_deviation << ", clutter share "
                   << estimate.clutter_share << ": kappa "
                   << estimate.kappa << ", tau " << estimate.outlier_threshold;
    const std::string estimated = estimated_text.str();
    if(estimate.kappa == psx::defaults::vsa_kappa && estimate.outlier_threshold == psx::defaults::vsa_outlier_threshold)
      std::cout << "| " << model.name << " | ours, --auto (" << estimated << "): the defaults, as above | | | | | | | | | | | |\n";
    else {
      const psx::Vsa_segmentation tuned = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
        model.points, psx::parameters::normal_map(model.points.normal_map())
                        .vsa_kappa(estimate.kappa)
                        .vsa_outlier_threshold(estimate.outlier_threshold));
      automatic = reconstruct(model.points, tuned, psx::Vsa_reconstruction_method::automatic);
      print_scan_row(model,
                     {"ours, --auto (" + estimated + "), " + psx::to_string(automatic.method) + " (" +
                        psx::to_string(automatic.mip.status) + ")",
                      planes_of(tuned), ari_on_planes(tuned.labels, model.truth),
                      checks_of(automatic) + ", " + psx::to_string(tuned.stop) + " after " + std::to_string(tuned.floods) +
                        " floods, " + std::to_string(tuned.unassigned_points) + " unassigned",
                      &automatic.triangle_mesh, automatic.polygon_mesh.number_of_faces(), seconds_since(auto_start)},
                     samples);
    }

    {
      const auto rg_start = std::chrono::steady_clock::now();
      const std::vector<int> labels = cgal_region_growing(model);
      const psx::Vsa_segmentation regions = psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(
        model.points, labels, psx::parameters::normal_map(model.points.normal_map()));
      const psx::Vsa_reconstruction r = reconstruct(model.points, regions, psx::Vsa_reconstruction_method::polyfit);
      print_scan_row(model,
                     {std::string("CGAL region growing + PolyFit (") + psx::to_string(r.mip.status) + ")", planes_of(regions),
                      ari_on_planes(regions.labels, model.truth),
                      checks_of(r) + ", " + std::to_string(regions.unassigned_points) + " unassigned", &r.triangle_mesh,
                      r.polygon_mesh.number_of_faces(), seconds_since(rg_start)},
                     samples);
    }
    if(!model.truth.empty()) {
      const auto truth_start = std::chrono::steady_clock::now();
      const psx::Vsa_segmentation given = psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(
        model.points, model.truth, psx::parameters::normal_map(model.points.normal_map()));
      const psx::Vsa_reconstruction r = reconstruct(model.points, given, psx::Vsa_reconstruction_method::polyfit);
      print_scan_row(model,
                     {std::string("PolyFit on the true planes (") + psx::to_string(r.mip.status) + ")", planes_of(given), 1.,
                      checks_of(r), &r.triangle_mesh, r.polygon_mesh.number_of_faces(), seconds_since(truth_start)},
                     samples);
    }
    // Garland-Heckbert at the triangle count of the defaults' model, and of --auto's.
    for(const psx::Vsa_reconstruction* compared : {&chosen, &automatic}) {
      if(model.reference.is_empty() || compared->triangle_mesh.is_empty())
        continue;
      const std::size_t triangles = compared->triangle_mesh.number_of_faces();
      Mesh collapsed = model.reference;
      const auto gh_start = std::chrono::steady_clock::now();
      {
        namespace SMS = CGAL::Surface_mesh_simplification;
        using GH = SMS::GarlandHeckbert_plane_policies<Mesh, Kernel>;
        const GH policies(collapsed);
        SMS::Count_stop_predicate<Mesh> stop_at(3 * triangles / 2); // the edges of a closed mesh of that many triangles
        SMS::edge_collapse(collapsed, stop_at,
                           CGAL::parameters::get_cost(policies.get_cost()).get_placement(policies.get_placement()));
      }
      const double gh_seconds = seconds_since(gh_start);
      print_scan_row(model,
                     {std::string("CGAL Garland-Heckbert, as many triangles as ours") +
                        (compared == &automatic ? " --auto (" : " (") + psx::to_string(compared->method) + ")", 0,
                      std::numeric_limits<double>::quiet_NaN(),
                      std::string(CGAL::is_closed(collapsed) ? "closed" : "open") +
                        (PMP::does_self_intersect(collapsed) ? ", self-intersecting" : ", no self-intersection"),
                      &collapsed, collapsed.number_of_faces(), gh_seconds},
                     samples);

      if(compared != &chosen)
        continue;
      const auto vsa_start = std::chrono::steady_clock::now();
      std::vector<Point> anchors;
      std::vector<std::array<std::size_t, 3>> out_triangles;
      CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
        model.reference, CGAL::parameters::max_number_of_proxies(planes_of(ours))
                           .number_of_iterations(30)
                           .anchors(std::back_inserter(anchors))
                           .triangles(std::back_inserter(out_triangles)));
      const double vsa_seconds = seconds_since(vsa_start);
      std::vector<std::vector<std::size_t>> polygons;
      for(const auto& t : out_triangles)
        polygons.push_back({t[0], t[1], t[2]});
      Mesh cgal_vsa;
      if(PMP::is_polygon_soup_a_polygon_mesh(polygons))
        PMP::polygon_soup_to_polygon_mesh(anchors, polygons, cgal_vsa);
      const std::string checks =
        cgal_vsa.is_empty() ? "not a polygon mesh"
                            : std::string(CGAL::is_closed(cgal_vsa) ? "closed" : "open") +
                                (PMP::does_self_intersect(cgal_vsa) ? ", self-intersecting" : ", no self-intersection");
      print_scan_row(model,
                     {"CGAL mesh VSA, as many proxies as ours", planes_of(ours), std::numeric_limits<double>::quiet_NaN(),
                      checks, &cgal_vsa, polygons.size(), vsa_seconds},
                     samples);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "data", out = "vsa_study", study = "all";
  std::size_t samples = 100000;
  double kappa = thesis_kappa;
  std::set<std::string> models; // of the scans study; empty: all
  for(int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if(a == "--data")
      data = argv[i + 1];
    else if(a == "--out")
      out = argv[i + 1];
    else if(a == "--study")
      study = argv[i + 1];
    else if(a == "--samples")
      samples = std::size_t(std::stoul(argv[i + 1]));
    else if(a == "--kappa")
      kappa = std::stod(argv[i + 1]);
    else if(a == "--models") {
      std::stringstream list(argv[i + 1]);
      for(std::string name; std::getline(list, name, ',');)
        models.insert(name);
    }
    else {
      study = "";
      break;
    }
  }
  const std::set<std::string> studies{"table5.1", "kappa", "pipeline", "noise", "nonconvex", "scans", "all"};
  if(argc % 2 == 0 || !studies.count(study)) {
    std::cerr << "usage: vsa_studies [--study table5.1|kappa|pipeline|noise|nonconvex|scans|all] [--data DIR] "
                 "[--out DIR] [--samples N] [--kappa K] [--models building,fandisk,anchor,rotor,kitten,hippo1,L]\n";
    return 2;
  }
  if(study == "table5.1" || study == "all")
    table_5_1(data, samples, kappa);
  if(study == "kappa" || study == "all")
    kappa_sweep(data, out, samples);
  if(study == "pipeline" || study == "all")
    pipeline_steps(data, out, kappa);
  if(study == "noise" || study == "all")
    noise_study(samples, kappa);
  if(study == "nonconvex" || study == "all")
    nonconvex_study(samples, kappa);
  if(study == "scans" || study == "all")
    scans_study(data, samples, models);
  return 0;
}
