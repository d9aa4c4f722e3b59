// Vertex normals as the plain mean of incident face normals.
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

TEST_CASE("mean face normals of a quad cube point along the diagonals", "[mesh_vertex_normals]")
{
  Mesh cube;
  CGAL::make_hexahedron(Point(-1, -1, -1), Point(1, -1, -1), Point(1, 1, -1), Point(-1, 1, -1),
                        Point(-1, 1, 1), Point(-1, -1, 1), Point(1, -1, 1), Point(1, 1, 1), cube);
  const auto normals = psx::compute_mean_face_normals_at_vertices(cube);
  REQUIRE(normals.size() == 8);
  std::size_t i = 0;
  for(auto v : cube.vertices()) {
    const auto p = cube.point(v) - CGAL::ORIGIN;
    // Three unit face normals +-e_x, +-e_y, +-e_z: the mean is p / sqrt(3) (outward).
    REQUIRE(normals[i].x() == Approx(p.x() / std::sqrt(3.)));
    REQUIRE(normals[i].y() == Approx(p.y() / std::sqrt(3.)));
    REQUIRE(normals[i].z() == Approx(p.z() / std::sqrt(3.)));
    ++i;
  }
}

TEST_CASE("faces count equally, whatever their size", "[mesh_vertex_normals]")
{
  // A vertex shared by a large face in z = 0 and a tiny face in x = 0: the mean is (e_z + e_x)/√2
  // up to orientation, where area weighting would give almost e_z.
  Mesh mesh;
  const auto o = mesh.add_vertex(Point(0, 0, 0));
  const auto a = mesh.add_vertex(Point(10, 0, 0)), b = mesh.add_vertex(Point(0, 10, 0));
  const auto c = mesh.add_vertex(Point(0, 0, 0.01)), d = mesh.add_vertex(Point(0, -0.01, 0));
  mesh.add_face(o, a, b);
  mesh.add_face(o, c, d);
  const auto isolated = mesh.add_vertex(Point(5, 5, 5));
  const auto normals = psx::compute_mean_face_normals_at_vertices(mesh);
  REQUIRE(std::abs(normals[o.idx()].z()) == Approx(1. / std::sqrt(2.)));
  REQUIRE(std::abs(normals[o.idx()].x()) == Approx(1. / std::sqrt(2.)));
  REQUIRE(normals[isolated.idx()] == CGAL::NULL_VECTOR); // documented degenerate result
}
