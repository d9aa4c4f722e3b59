// psx compare: the error measures of thesis §8.4 between a result and a reference (a mesh, or
// points).
#include "commands.h"

#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/quality_metrics.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

void add_distances(psx_studies::Json_object& json, const psx::Distance_statistics& d)
{
  json.add("mean", d.mean)
    .add("rms", d.rms)
    .add("max", d.max)
    .add("relative_mean", d.relative_mean())
    .add("relative_rms", d.relative_rms());
}

int run_compare(const Arguments& args)
{
  Point_set points = read_points(args.operand(0));
  const std::string reference_path = args.operand(1);
  psx_studies::Json_object json;
  json.add("points", points.size());
  // A reference with faces is a surface; otherwise its points are the reference.
  CGAL::Surface_mesh<Point> mesh;
  bool is_mesh = false;
  try {
    is_mesh = CGAL::IO::read_polygon_mesh(reference_path, mesh) && !CGAL::is_empty(mesh) && faces(mesh).size() > 0;
  } catch(const std::exception&) {
    is_mesh = false;
  }
  if(is_mesh) {
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
    json.add("reference", "mesh");
    add_distances(json, psx::distances_to_surface(points, mesh));
  } else {
    const Point_set reference = read_points(reference_path);
    json.add("reference", "points");
    add_distances(json, psx::distances_to_points(points, reference.points()));
    if(points.has_normal_map() && reference.has_normal_map() && reference.size() == points.size())
      json.add("mad", psx::mean_angular_deviation(points.normals(), reference.normals()));
  }
  if(args.has("sphere"))
    json.add("e_v", psx::sphere_shrinkage_measure(points, Point(0., 0., 0.)));
  std::cout << json.str() << "\n";
  return ok;
}

} // namespace

Command compare_command()
{
  return {"compare",
          "IN REFERENCE",
          2,
          2,
          "Distances of IN's points to a reference mesh (a file with faces) or point set (§8.4), "
          "absolute and relative to the reference's bounding-box diagonal, and the MAD (8.20) of "
          "the normals against a point reference of the same size. Prints JSON.",
          {flag("sphere", "also E_v (8.18), the shrinkage against the unit sphere at the origin"),
           flag("json", "JSON output (always on: accepted for symmetry with the other commands)")},
          run_compare};
}

} // namespace psx_cli
