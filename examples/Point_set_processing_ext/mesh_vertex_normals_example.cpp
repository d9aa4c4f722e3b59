// Vertex normals of a mesh as the plain mean of the incident face normals (the thesis's choice
// for its mesh models), then shape-aware sizes on the vertices.
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

int main(int argc, char** argv)
{
  CGAL::Surface_mesh<Point> mesh;
  if(argc > 1) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
      std::cerr << "cannot read " << argv[1] << "\n";
      return 1;
    }
  } else { // an icosahedron refined by nothing: 12 vertices, 5 faces each
    CGAL::make_icosahedron(mesh, Point(0, 0, 0), 1.);
  }
  const auto normals = psx::compute_mean_face_normals_at_vertices(mesh);
  const std::vector<Point> points(mesh.points().begin(), mesh.points().end());
  const psx::Kd_tree_search<Kernel> search(points);
  // k_min = k_max = 6 on the 12 icosahedron vertices; use the defaults (6..20) on real meshes.
  const std::size_t k = argc > 1 ? 20 : 6;
  const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    search, normals, psx::parameters::k_min(std::size_t(6)).k_max(k).sigmoid_a(0.).sigmoid_b(1.));
  std::cout << points.size() << " vertices, first normal " << normals.front() << ", E_dim average "
            << sizes.e_dim_statistics().mean << "\n";
  return sizes.failed_points.empty() ? 0 : 1;
}
