// The error measures of thesis §8.4 on configurations with hand-computed values.
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Catch::Matchers::Contains;

namespace {
// The cube [-1/2, 1/2]^3 as 12 triangles.
Mesh cube_mesh()
{
  Mesh mesh;
  CGAL::make_hexahedron(Point(-0.5, -0.5, -0.5), Point(0.5, -0.5, -0.5), Point(0.5, 0.5, -0.5), Point(-0.5, 0.5, -0.5),
                        Point(-0.5, 0.5, 0.5), Point(-0.5, -0.5, 0.5), Point(0.5, -0.5, 0.5), Point(0.5, 0.5, 0.5), mesh);
  CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
  return mesh;
}
} // namespace

TEST_CASE("angular deviations and MAD (8.20) match hand-computed angles", "[metrics]")
{
  const std::vector<Vector> normals{Vector(1, 0, 0), Vector(2, 2, 0), Vector(-1, 0, 0), Vector(0, 0, 3)};
  const std::vector<Vector> reference{Vector(0, 1, 0), Vector(1, 0, 0), Vector(1, 0, 0), Vector(0, 0, 1)};
  const std::vector<double> degrees = psx::angular_deviations(normals, reference);
  REQUIRE(degrees.size() == 4);
  CHECK(degrees[0] == Approx(90.));
  CHECK(degrees[1] == Approx(45.));
  CHECK(degrees[2] == Approx(180.)); // oriented: a flipped normal is the worst
  CHECK(degrees[3] == 0.);
  CHECK(psx::mean_angular_deviation(normals, reference) == Approx((90. + 45. + 180.) / 4.));
  // Small angles stay accurate (acos of the cosine would round 1e-9 rad to 0 or 2.1e-8).
  const double tiny = 1e-9;
  const std::vector<Vector> tilted{Vector(1, std::tan(tiny), 0)};
  CHECK(psx::angular_deviations(tilted, std::vector<Vector>{Vector(1, 0, 0)})[0] ==
        Approx(tiny * 180. / CGAL_PI).epsilon(1e-6));
}

TEST_CASE("angular deviations reject mismatched, empty and zero input", "[metrics]")
{
  const std::vector<Vector> two{Vector(1, 0, 0), Vector(0, 1, 0)};
  const std::vector<Vector> one{Vector(1, 0, 0)};
  CHECK_THROWS_WITH(psx::angular_deviations(two, one), Contains("`reference_normals`"));
  CHECK_THROWS_WITH(psx::angular_deviations(std::vector<Vector>{}, std::vector<Vector>{}), Contains("`normals`"));
  CHECK_THROWS_WITH(psx::angular_deviations(std::vector<Vector>{Vector(0, 0, 0)}, one), Contains("`normals`"));
  CHECK_THROWS_WITH(psx::angular_deviations(one, std::vector<Vector>{Vector(NAN, 0, 0)}), Contains("`reference_normals`"));
}

TEST_CASE("E_v (8.18) is 1 on the sphere and the squared radius ratio inside it", "[metrics]")
{
  const auto sphere = psx::generate_sphere(500, 2., 3);
  std::vector<Point> moved, shrunk;
  for(const Point& p : sphere.points) {
    moved.push_back(p + Vector(1, -2, 3));
    shrunk.push_back(CGAL::ORIGIN + 0.9 * (p - CGAL::ORIGIN));
  }
  CHECK(psx::sphere_shrinkage_measure(moved, Point(1, -2, 3), 2.) == Approx(1.).epsilon(1e-12));
  CHECK(psx::sphere_shrinkage_measure(shrunk, CGAL::ORIGIN + Vector(0, 0, 0), 2.) == Approx(0.81).epsilon(1e-12));
  CGAL::Point_set_3<Point> set;
  set.insert(Point(0, 0, 0.5));
  CHECK(psx::sphere_shrinkage_measure(set, Point(0, 0, 0)) == Approx(0.25));
  CHECK_THROWS_WITH(psx::sphere_shrinkage_measure(std::vector<Point>{}, Point(0, 0, 0)), Contains("`points`"));
  CHECK_THROWS_WITH(psx::sphere_shrinkage_measure(moved, Point(0, 0, 0), 0.), Contains("`radius`"));
}

TEST_CASE("distances to a cube mesh equal the analytic distances", "[metrics]")
{
  const Mesh cube = cube_mesh();
  // Outside a face, outside an edge, outside a corner, the center, on a face.
  const std::vector<Point> points{Point(0.1, 0, 0.7), Point(0.7, 0.7, 0), Point(0.6, 0.6, 0.6), Point(0, 0, 0),
                                  Point(0.1, 0.2, 0.5)};
  const std::vector<double> expected{0.2, 0.2 * std::sqrt(2.), 0.1 * std::sqrt(3.), 0.5, 0.};
  const psx::Distance_statistics s = psx::distances_to_surface(points, cube);
  double mean = 0., squares = 0.;
  for(double d : expected) {
    mean += d / 5.;
    squares += d * d / 5.;
  }
  CHECK(s.count == 5);
  CHECK(s.mean == Approx(mean).epsilon(1e-12));
  CHECK(s.rms == Approx(std::sqrt(squares)).epsilon(1e-12));
  CHECK(s.max == Approx(0.5).epsilon(1e-12));
  CHECK(s.min == 0.);
  CHECK(s.reference_diagonal == Approx(std::sqrt(3.)));
  CHECK(s.relative_mean() == Approx(mean / std::sqrt(3.)).epsilon(1e-12));
  CHECK_THROWS_WITH(psx::distances_to_surface(std::vector<Point>{}, cube), Contains("`points`"));
  CHECK_THROWS_WITH(psx::distances_to_surface(points, Mesh()), Contains("`reference`"));
}

TEST_CASE("distances to points are nearest-neighbor distances", "[metrics]")
{
  std::vector<Point> grid;
  for(int i = 0; i <= 10; ++i)
    for(int j = 0; j <= 10; ++j)
      grid.emplace_back(0.1 * i, 0.1 * j, 0.);
  std::vector<Point> lifted;
  for(const Point& p : grid)
    lifted.push_back(p + Vector(0., 0., 0.03));
  const psx::Distance_statistics s = psx::distances_to_points(lifted, grid);
  CHECK(s.mean == Approx(0.03).epsilon(1e-12));
  CHECK(s.max == Approx(0.03).epsilon(1e-12));
  CHECK(s.reference_diagonal == Approx(std::sqrt(2.)));
  CHECK_THROWS_WITH(psx::distances_to_points(lifted, std::vector<Point>{}), Contains("`reference_points`"));
}

TEST_CASE("D_v (8.19) of a scaled cube is its vertex distance, of a sampled cube zero", "[metrics]")
{
  const Mesh cube = cube_mesh();
  // The reference cube's own triangles around its vertices scaled by 1.2: every vertex is at
  // 0.1 sqrt(3) from the cube, so the area-weighted RMS is that, whatever the weights.
  std::vector<Point> scaled;
  for(auto v : cube.vertices())
    scaled.push_back(CGAL::ORIGIN + 1.2 * (cube.point(v) - CGAL::ORIGIN));
  std::vector<std::array<std::size_t, 3>> triangles;
  for(auto f : cube.faces()) {
    std::array<std::size_t, 3> t{};
    int c = 0;
    for(auto v : CGAL::vertices_around_face(cube.halfedge(f), cube))
      t[c++] = std::size_t(v);
    triangles.push_back(t);
  }
  CHECK(psx::vertex_distance_error(scaled, triangles, cube) == Approx(0.1 * std::sqrt(3.)).epsilon(1e-12));
  // Weights: two triangles sharing no vertex, one at distance 0.1 (area 0.08), one at 0.3 (area
  // 0.02): D_v = sqrt((0.08 * 0.01 + 0.02 * 0.09) / 0.1).
  const std::vector<Point> two{Point(0, 0, 0.6),  Point(0.4, 0, 0.6),   Point(0, 0.4, 0.6),
                               Point(0, 0, -0.8), Point(0.2, 0, -0.8),  Point(0, 0.2, -0.8)};
  const double expected = std::sqrt((0.08 * 0.01 + 0.02 * 0.09) / 0.1);
  CHECK(psx::vertex_distance_error(two, std::vector<std::array<std::size_t, 3>>{{0, 1, 2}, {3, 4, 5}}, cube) ==
        Approx(expected).epsilon(1e-12));
  CHECK_THROWS_WITH(psx::vertex_distance_error(two, std::vector<std::array<std::size_t, 3>>{{0, 1, 9}}, cube),
                    Contains("`triangles`"));
  CHECK_THROWS_WITH(psx::vertex_distance_error(two, std::vector<std::array<std::size_t, 3>>{}, cube),
                    Contains("`triangles`"));

  // The advancing front through exact samples of the cube: a closed surface (2n - 4 triangles
  // for n vertices) whose vertices lie on the reference, so D_v vanishes. The face samples are
  // moved within their faces by a seeded jitter: on the regular grid many candidate triangles
  // tie, and CGAL's advancing front breaks such ties differently from one call to the next in
  // one process (the count depended on which tests ran before).
  auto sampled = psx::generate_cube(9);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for(std::size_t i = 0; i < sampled.size(); ++i) {
    if(sampled.labels[i] != psx::Feature_label::face)
      continue;
    double c[3] = {sampled.points[i].x(), sampled.points[i].y(), sampled.points[i].z()};
    for(double& x : c)
      if(std::abs(x) != 0.5)
        x += jitter(random);
    sampled.points[i] = Point(c[0], c[1], c[2]);
  }
  CGAL::Point_set_3<Point> set;
  for(const Point& p : sampled.points)
    set.insert(p);
  const auto reconstructed = psx::advancing_front_triangles(set);
  CHECK(reconstructed.size() == 2 * sampled.size() - 4);
  CHECK(psx::vertex_distance_error(sampled.points, reconstructed, cube) < 1e-12);
  CHECK_THROWS_WITH(psx::advancing_front_triangles(std::vector<Point>{Point(0, 0, 0)}), Contains("`points`"));
}

TEST_CASE("adjusted Rand index: hand-computed cases, invariance to renaming, the degenerate cases", "[metrics]")
{
  // {0,0,1,1} against {0,0,1,2}: 1 pair together in both, 2 and 1 pairs together in each, 6
  // pairs: expected 2 * 1 / 6 = 1/3, maximum 3/2, so (1 - 1/3) / (3/2 - 1/3) = 4/7.
  CHECK(psx::adjusted_rand_index(std::vector<int>{0, 0, 1, 1}, std::vector<int>{0, 0, 1, 2}) ==
        Approx(4. / 7.).epsilon(1e-15));
  // Renaming the clusters changes nothing; -1 is a cluster like any other.
  CHECK(psx::adjusted_rand_index(std::vector<int>{5, 5, -1, -1}, std::vector<long>{7, 7, 1, 2}) ==
        Approx(4. / 7.).epsilon(1e-15));
  CHECK(psx::adjusted_rand_index(std::vector<int>{3, 3, 1, 1, 2}, std::vector<unsigned>{0, 0, 9, 9, 4}) == 1.);
  // Two labelings that disagree on every pair they could: the index is negative.
  CHECK(psx::adjusted_rand_index(std::vector<int>{0, 0, 1, 1}, std::vector<int>{0, 1, 0, 1}) ==
        Approx(-0.5).epsilon(1e-15));
  // Undefined cases give 1: one item, both one cluster, both all singletons.
  CHECK(psx::adjusted_rand_index(std::vector<int>{4}, std::vector<int>{2}) == 1.);
  CHECK(psx::adjusted_rand_index(std::vector<int>{1, 1, 1}, std::vector<int>{0, 0, 0}) == 1.);
  CHECK(psx::adjusted_rand_index(std::vector<int>{0, 1, 2}, std::vector<int>{2, 0, 1}) == 1.);
  // One cluster against singletons: no agreement beyond chance.
  CHECK(psx::adjusted_rand_index(std::vector<int>{0, 0, 0}, std::vector<int>{0, 1, 2}) == 0.);
  CHECK_THROWS_WITH(psx::adjusted_rand_index(std::vector<int>{0, 1}, std::vector<int>{0}),
                    Catch::Matchers::Contains("`reference_labels`"));
}
