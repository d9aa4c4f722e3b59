// Table 5.1 of the thesis re-made: the simplified polygonal reconstruction from point-set VSA
// (ours) against CGAL's Garland-Heckbert edge collapse at the same triangle count and CGAL's
// mesh VSA at the same number of proxies, by two-sided surface distances.
//
//   vsa_studies [--data DIR] [--samples N] [--kappa K]
//
// Models: a regular octahedron and dodecahedron (circumradius 1; the points are random samples
// of their faces with exact normals, the reference is the exact solid), and CGAL's fandisk,
// anchor_dense and rotor from DIR/meshes (the points are the mesh vertices with the mean face
// normals at them, the reference the mesh). Distances: N random points on each surface to the
// other one (AABB tree); "max" is the two-sided Hausdorff distance; all relative to the
// reference's bounding-box diagonal.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/convex_hull_3.h>

#include <chrono>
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
  PMP::sample_triangle_mesh(reference, std::back_inserter(on_reference),
                            CGAL::parameters::number_of_points_on_faces(samples).do_sample_edges(false).do_sample_vertices(false));
  PMP::sample_triangle_mesh(simplified, std::back_inserter(on_simplified),
                            CGAL::parameters::number_of_points_on_faces(samples).do_sample_edges(false).do_sample_vertices(false));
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

} // namespace

int main(int argc, char** argv)
{
  std::string data = "data";
  std::size_t samples = 100000;
  double kappa = psx::internal::defaults::vsa_kappa;
  for(int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if(a == "--data")
      data = argv[i + 1];
    else if(a == "--samples")
      samples = std::size_t(std::stoul(argv[i + 1]));
    else if(a == "--kappa")
      kappa = std::stod(argv[i + 1]);
    else {
      std::cerr << "usage: vsa_studies [--data DIR] [--samples N] [--kappa K]\n";
      return 2;
    }
  }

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
            << " samples per side), relative to its bounding-box diagonal; kappa " << kappa << "\n\n"
            << "| model | method | faces | triangles | min | max (Hausdorff) | mean | RMS | checks | time [s] |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
  for(Model& model : models) {
    std::cerr << "vsa_studies: " << model.name << ", " << model.points.size() << " points, "
              << model.reference.number_of_faces() << " reference triangles\n";
    const auto start = std::chrono::steady_clock::now();
    const psx::Vsa_segmentation segmentation = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
      model.points, psx::parameters::normal_map(model.points.normal_map()).vsa_kappa(kappa));
    const psx::Vsa_reconstruction ours = psx::vsa_reconstruct_surface(model.points, segmentation);
    const double our_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t triangles = ours.triangle_mesh.number_of_faces();
    std::string flags = std::string(ours.closed ? "closed" : "open") + (ours.is_polygon_mesh ? ", manifold" : ", not a mesh") +
                        (ours.self_intersecting ? ", self-intersecting" : "") + ", " +
                        std::to_string(segmentation.proxies.size()) + " proxies" +
                        (segmentation.stop == psx::Vsa_stop::converged ? "" : " (iteration limit)") +
                        (ours.dropped_proxies.empty() ? "" : ", " + std::to_string(ours.dropped_proxies.size()) + " dropped");
    if(triangles == 0) {
      std::cout << "| " << model.name << " | ours | 0 | 0 | - | - | - | - | " << flags << " | " << our_seconds << " |\n";
      continue;
    }
    print_row(model.name, "ours (point-set VSA)", ours.polygon_mesh.number_of_faces(), triangles,
              compare(model.reference, ours.triangle_mesh, samples), flags, our_seconds);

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
  return 0;
}
