// orient_normals(): every component oriented and turned outward, CGAL's MST as the option, the
// floors on CGAL's sample scans, bad input and degenerate cases.
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Catch::Matchers::Contains;

namespace {

// Points with their exact outward normals, the shape each came from.
struct Scene
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  std::vector<int> shape;

  void add(const psx::Synthetic_point_set<Kernel>& set, const Vector& shift, int id)
  {
    for(std::size_t i = 0; i < set.size(); ++i) {
      points.push_back(set.points[i] + shift);
      normals.push_back(set.normals[i]);
      shape.push_back(id);
    }
  }
};

enum Shape_id { sphere_id, torus_id, box_id, cap_id };

// A sphere, a torus, a box and an open spherical cap, at least 1.5 apart (16-NN spacing ~0.05).
Scene separated_shapes()
{
  Scene scene;
  scene.add(psx::generate_sphere(3000, 1., 11), Vector(0, 0, 0), sphere_id);
  scene.add(psx::generate_torus(4000, 1., 0.3, 12), Vector(4, 0, 0), torus_id);
  scene.add(psx::generate_cube(24, 1.5), Vector(0, 4, 0), box_id);
  const auto sphere = psx::generate_sphere(6000, 1., 13);
  psx::Synthetic_point_set<Kernel> cap;
  for(std::size_t i = 0; i < sphere.size(); ++i)
    if(sphere.points[i].z() > 0.4) {
      cap.points.push_back(sphere.points[i]);
      cap.normals.push_back(sphere.normals[i]);
    }
  scene.add(cap, Vector(4, 4, 0), cap_id);
  return scene;
}

// The PCA normals (k = 16, arbitrary signs) of the scene's points.
Point_set with_pca_normals(const std::vector<Point>& points)
{
  Point_set set;
  set.add_normal_map();
  for(const Point& p : points)
    set.insert(p);
  psx::estimate_pca_normals<CGAL::Parallel_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  return set;
}

// Share of the points of `shape` (all if -1) whose normal points to the side of `truth`.
double share_agreeing(const Point_set& set, const std::vector<Vector>& truth, const std::vector<int>& shape, int id)
{
  std::size_t agree = 0, count = 0;
  for(std::size_t i = 0; i < truth.size(); ++i)
    if(id < 0 || shape[i] == id) {
      ++count;
      agree += set.normal(Point_set::Index(i)) * truth[i] > 0.;
    }
  return double(agree) / double(count);
}

std::vector<Vector> normals_of(const Point_set& set) { return {set.normals().begin(), set.normals().end()}; }

} // namespace

TEST_CASE("orient_normals turns every closed shape of a scene outward", "[orient_normals]")
{
  const Scene scene = separated_shapes();
  Point_set set = with_pca_normals(scene.points);
  const auto report = psx::orient_normals<CGAL::Parallel_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  REQUIRE(report.complete);
  CHECK(report.number_of_components == 4);
  CHECK(report.unoriented_points.empty());
  REQUIRE(report.component_sizes.size() == 4);
  CHECK(report.component_sizes[0] == 4000); // the torus, then the sphere: largest first
  CHECK(report.component_sizes[1] >= report.component_sizes[2]);
  // Every point of a closed shape: PCA normals of a smooth shape or of a box (diagonal at the
  // edges, still on the outer side) leave no excuse for a wrong sign.
  CHECK(share_agreeing(set, scene.normals, scene.shape, sphere_id) == 1.);
  CHECK(share_agreeing(set, scene.normals, scene.shape, torus_id) == 1.);
  CHECK(share_agreeing(set, scene.normals, scene.shape, box_id) == 1.);
  // The open cap is turned to its convex side, the sphere's outside.
  CHECK(share_agreeing(set, scene.normals, scene.shape, cap_id) == 1.);
}

TEST_CASE("orient_normals with cgal_mst is CGAL's mst_orient_normals in input order", "[orient_normals]")
{
  const Scene scene = separated_shapes();
  const Point_set input = with_pca_normals(scene.points);
  Point_set ours = input;
  const auto report = psx::orient_normals<CGAL::Sequential_tag>(
    ours, 16, psx::parameters::normal_map(ours.normal_map()).normal_orientation(psx::Normal_orientation::cgal_mst));
  CHECK(report.number_of_components == 4);
  // CGAL orients the component of the highest point only: the same call on a copy says which.
  Point_set theirs = input;
  auto index = theirs.add_property_map<std::size_t>("index", 0).first;
  for(std::size_t i = 0; i < theirs.size(); ++i)
    index[Point_set::Index(i)] = i;
  const auto unoriented = CGAL::mst_orient_normals(theirs, 16, theirs.parameters());
  std::vector<std::size_t> expected_unoriented;
  for(auto it = unoriented; it != theirs.end(); ++it)
    expected_unoriented.push_back(index[*it]);
  std::sort(expected_unoriented.begin(), expected_unoriented.end());
  CHECK(!expected_unoriented.empty());
  CHECK(report.unoriented_points == expected_unoriented);
  for(auto it = theirs.begin(); it != theirs.end(); ++it)
    REQUIRE(ours.normal(Point_set::Index(index[*it])) == theirs.normal(*it));
}

TEST_CASE("orient_normals gives the same signs with either concurrency tag", "[orient_normals]")
{
  const Scene scene = separated_shapes();
  Point_set sequential = with_pca_normals(scene.points), parallel = sequential;
  psx::orient_normals<CGAL::Sequential_tag>(sequential, 12, psx::parameters::normal_map(sequential.normal_map()));
  psx::orient_normals<CGAL::Parallel_tag>(parallel, 12, psx::parameters::normal_map(parallel.normal_map()));
  CHECK(normals_of(sequential) == normals_of(parallel));
}

TEST_CASE("orient_normals changes signs only", "[orient_normals]")
{
  auto torus = psx::generate_torus(2000, 1., 0.4, 5);
  Point_set set = with_pca_normals(torus.points);
  const std::vector<Vector> before = normals_of(set);
  psx::orient_normals<CGAL::Sequential_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  for(std::size_t i = 0; i < before.size(); ++i)
    REQUIRE((set.normal(Point_set::Index(i)) == before[i] || set.normal(Point_set::Index(i)) == -before[i]));
  CHECK(share_agreeing(set, torus.normals, {}, -1) == 1.);
}

TEST_CASE("orient_normals keeps both sides of a thin plate outward, where the MST flips one", "[orient_normals]")
{
  // A 1 x 1 x 0.04 plate sampled every 0.02 (its rim one row high): a face point's 16 nearest
  // reach 0.045 and so across the plate, and the two faces' outward normals are opposite, which
  // Hoppe's n_i . n_j reads as "flip". Measured: ours 1, CGAL's MST 0.53.
  std::vector<Point> points;
  std::vector<Vector> truth;
  const double step = 0.02, thickness = 0.04;
  for(int i = 0; i <= 50; ++i)
    for(int j = 0; j <= 50; ++j) {
      points.emplace_back(i * step, j * step, 0.);
      truth.emplace_back(0, 0, -1);
      points.emplace_back(i * step, j * step, thickness);
      truth.emplace_back(0, 0, 1);
    }
  for(int i = 0; i <= 50; ++i)
    for(int l = 1; l * step < thickness - 1e-9; ++l)
      for(const auto& [p, n] : {std::pair<Point, Vector>(Point(i * step, 0., l * step), Vector(0, -1, 0)),
                                std::pair<Point, Vector>(Point(i * step, 1., l * step), Vector(0, 1, 0)),
                                std::pair<Point, Vector>(Point(0., i * step, l * step), Vector(-1, 0, 0)),
                                std::pair<Point, Vector>(Point(1., i * step, l * step), Vector(1, 0, 0))}) {
        points.push_back(p);
        truth.push_back(n);
      }
  const Point_set input = with_pca_normals(points);
  Point_set ours = input, theirs = input;
  psx::orient_normals<CGAL::Parallel_tag>(ours, 16, psx::parameters::normal_map(ours.normal_map()));
  psx::orient_normals<CGAL::Parallel_tag>(
    theirs, 16, psx::parameters::normal_map(theirs.normal_map()).normal_orientation(psx::Normal_orientation::cgal_mst));
  const double ours_share = share_agreeing(ours, truth, {}, -1), mst_share = share_agreeing(theirs, truth, {}, -1);
  INFO("ours " << ours_share << ", CGAL's MST " << mst_share);
  CHECK(ours_share >= 0.99);
  CHECK(mst_share < 0.9);
}

TEST_CASE("orient_normals meets the floors on CGAL's sample scans", "[orient_normals][data]")
{
  // The files' own normals are the reference; PCA normals with k = 16 as psx estimates them.
  // oni's mouth and horns are folds sampled a few points across, where 4 % of the PCA normals
  // are more than 60 degrees off: 0.95 is the floor (measured 0.964).
  struct Sample { const char* file; std::size_t components; double floor; };
  for(const Sample& sample : {Sample{"hippo1.ply", 4, 0.99}, Sample{"hippo2.ply", 5, 0.99}, Sample{"oni.ply", 1, 0.95},
                              Sample{"kitten.xyz", 1, 0.99}, Sample{"ball.ply", 1, 0.99},
                              // two of its spheres touch, and the smaller comes out inward (0.748)
                              Sample{"spheres.ply", 9, 0.74}}) {
    INFO(sample.file);
    Point_set file;
    REQUIRE(CGAL::IO::read_point_set(std::string(PSX_DATA_DIR) + "/points_3/" + sample.file, file));
    REQUIRE(file.has_normal_map());
    const std::vector<Vector> truth = normals_of(file);
    Point_set set = with_pca_normals({file.points().begin(), file.points().end()});
    const auto report = psx::orient_normals<CGAL::Parallel_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
    CHECK(report.number_of_components == sample.components);
    CHECK(report.unoriented_points.empty());
    CHECK(share_agreeing(set, truth, {}, -1) >= sample.floor);
  }
}

TEST_CASE("orient_normals on degenerate input", "[orient_normals]")
{
  SECTION("one point: one component, its normal kept")
  {
    Point_set set;
    set.add_normal_map();
    set.insert(Point(1, 2, 3), Vector(0, 0, -1));
    const auto report = psx::orient_normals<CGAL::Sequential_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
    CHECK(report.number_of_components == 1);
    CHECK(set.normal(*set.begin()) == Vector(0, 0, -1));
  }
  SECTION("zero normals stay zero, coincident points do not break the votes")
  {
    Point_set set = with_pca_normals(psx::generate_sphere(500, 1., 3).points);
    set.insert(Point(0, 0, 1), Vector(0, 0, 0));
    set.insert(Point(0, 0, 1), Vector(0, 0, 0));
    const auto report = psx::orient_normals<CGAL::Sequential_tag>(set, 8, psx::parameters::normal_map(set.normal_map()));
    CHECK(report.number_of_components == 1);
    CHECK(set.normal(Point_set::Index(500)) == CGAL::NULL_VECTOR);
    CHECK(set.normal(Point_set::Index(501)) == CGAL::NULL_VECTOR);
    const auto sphere = psx::generate_sphere(500, 1., 3);
    CHECK(share_agreeing(set, sphere.normals, {}, -1) == 1.);
  }
  SECTION("k larger than the point count: one component")
  {
    Point_set set = with_pca_normals(psx::generate_sphere(40, 1., 4).points);
    const auto report = psx::orient_normals<CGAL::Sequential_tag>(set, 100, psx::parameters::normal_map(set.normal_map()));
    CHECK(report.number_of_components == 1);
    CHECK(report.component_sizes == std::vector<std::size_t>{40});
  }
}

TEST_CASE("orient_normals refuses bad input and leaves it untouched", "[orient_normals]")
{
  Point_set set = with_pca_normals(psx::generate_sphere(200, 1., 6).points);
  const std::vector<Vector> before = normals_of(set);
  REQUIRE_THROWS_WITH(psx::orient_normals<CGAL::Sequential_tag>(set, 1, psx::parameters::normal_map(set.normal_map())),
                      Contains("`k`"));
  CHECK(normals_of(set) == before);
  Point_set no_normals;
  no_normals.insert(Point(0, 0, 0));
  REQUIRE_THROWS_WITH(psx::orient_normals<CGAL::Sequential_tag>(no_normals, 16), Contains("`normal_map`"));
  Point_set empty;
  empty.add_normal_map();
  REQUIRE_THROWS_WITH(psx::orient_normals<CGAL::Sequential_tag>(empty, 16), Contains("`points`"));
  Point_set with_nan = set;
  with_nan.insert(Point(std::numeric_limits<double>::quiet_NaN(), 0, 0), Vector(0, 0, 1));
  const std::vector<Vector> nan_before = normals_of(with_nan);
  REQUIRE_THROWS_AS(psx::orient_normals<CGAL::Sequential_tag>(with_nan, 16), std::invalid_argument);
  CHECK(normals_of(with_nan) == nan_before);
}
