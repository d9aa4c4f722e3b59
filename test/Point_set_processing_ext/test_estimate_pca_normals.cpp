// PCA normals through the layer equal CGAL's pca_estimate_normals on the same neighborhoods.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/pca_estimate_normals.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;

namespace {
Point_set to_point_set(const psx::Synthetic_point_set<Kernel>& set)
{
  Point_set points;
  points.add_normal_map();
  for(std::size_t i = 0; i < set.size(); ++i)
    points.insert(set.points[i], Vector(0, 0, 0));
  return points;
}
double angle(const Vector& a, const Vector& b)
{
  const double c = std::abs(a * b) / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos(std::min(1., c));
}
} // namespace

TEST_CASE("PCA normals equal CGAL's pca_estimate_normals (< 1e-6 rad)", "[pca_normals]")
{
  auto sphere = psx::generate_sphere(3000, 1., 8);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::random, 8);
  for(unsigned k : {6u, 16u}) {
    Point_set ours = to_point_set(sphere), theirs = to_point_set(sphere);
    REQUIRE(psx::estimate_pca_normals<CGAL::Parallel_tag>(ours, k, psx::parameters::normal_map(ours.normal_map())));
    CGAL::pca_estimate_normals<CGAL::Sequential_tag>(theirs, k, CGAL::parameters::normal_map(theirs.normal_map()));
    double worst = 0.;
    auto t = theirs.begin();
    for(auto o = ours.begin(); o != ours.end(); ++o, ++t)
      worst = std::max(worst, angle(ours.normal(*o), theirs.normal(*t)));
    INFO("k " << k);
    REQUIRE(worst < 1e-6);
  }
}

TEST_CASE("PCA normals of a clean sphere match the true normals", "[pca_normals]")
{
  const auto sphere = psx::generate_sphere(5000, 1., 2);
  Point_set points = to_point_set(sphere);
  psx::estimate_pca_normals<CGAL::Sequential_tag>(points, 10, psx::parameters::normal_map(points.normal_map()));
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i)
    REQUIRE(angle(points.normal(*it), sphere.normals[i]) < 0.1); // one-sided 10-point patches (radius ~0.09) tilt by up to ~r/R
}

TEST_CASE("PCA normals: bad k throws, cancellation leaves normals untouched", "[pca_normals][errors]")
{
  const auto cube = psx::generate_cube(30);
  Point_set points = to_point_set(cube);
  REQUIRE_THROWS_WITH(psx::estimate_pca_normals<CGAL::Sequential_tag>(points, 1, psx::parameters::normal_map(points.normal_map())),
                      Catch::Matchers::Contains("`k`"));
  const bool done = psx::estimate_pca_normals<CGAL::Sequential_tag>(
    points, 8, psx::parameters::normal_map(points.normal_map()).callback(std::function<bool(double)>([](double) { return false; })));
  REQUIRE_FALSE(done);
  for(auto it = points.begin(); it != points.end(); ++it)
    REQUIRE(points.normal(*it) == Vector(0, 0, 0));
}

TEST_CASE("PCA normals: bad data throws Invalid_input_data, bad parameters invalid_argument, input untouched",
          "[pca_normals][errors]")
{
  using Data_error = psx::Invalid_input_data;
  SECTION("an empty range")
  {
    Point_set empty;
    empty.add_normal_map();
    REQUIRE_THROWS_AS(psx::estimate_pca_normals<CGAL::Sequential_tag>(empty, 8, psx::parameters::normal_map(empty.normal_map())),
                      Data_error);
  }
  SECTION("a NaN coordinate: named, and no normal written")
  {
    Point_set points = to_point_set(psx::generate_cube(10));
    const auto nan = std::numeric_limits<double>::quiet_NaN();
    points.point(*(points.begin() + 5)) = Point(nan, 0., 0.);
    REQUIRE_THROWS_MATCHES(psx::estimate_pca_normals<CGAL::Parallel_tag>(points, 8, psx::parameters::normal_map(points.normal_map())),
                           Data_error, Catch::Matchers::Message("`points` must have finite coordinates, got (nan, 0, 0) at index 5"));
    for(auto it = points.begin(); it != points.end(); ++it)
      REQUIRE(points.normal(*it) == Vector(0, 0, 0));
  }
  SECTION("a Point_set_3 without a normal map")
  {
    Point_set points;
    for(const Point& p : psx::generate_cube(10).points)
      points.insert(p);
    REQUIRE_THROWS_MATCHES(psx::estimate_pca_normals<CGAL::Sequential_tag>(points, 8),
                           Data_error, Catch::Matchers::Message("`normal_map` must be present (Point_set_3::add_normal_map()), got none"));
    REQUIRE_FALSE(points.has_normal_map());
  }
  SECTION("k = 1 is a parameter error, not a data error")
  {
    Point_set points = to_point_set(psx::generate_cube(10));
    bool data_error = false, parameter_error = false;
    try {
      psx::estimate_pca_normals<CGAL::Sequential_tag>(points, 1, psx::parameters::normal_map(points.normal_map()));
    } catch(const Data_error&) {
      data_error = true;
    } catch(const std::invalid_argument&) {
      parameter_error = true;
    }
    REQUIRE(parameter_error);
    REQUIRE_FALSE(data_error);
  }
}

TEST_CASE("PCA normals: the reach map holds each point's k-th neighbor distance", "[pca_normals]")
{
  // The reach a tiled run checks its halo with: against all distances sorted, the normals the
  // same with and without the map.
  auto sphere = psx::generate_sphere(600, 1., 12);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::random, 12);
  const unsigned k = 10;
  Point_set plain = to_point_set(sphere), mapped = to_point_set(sphere);
  auto reach = mapped.add_property_map<double>("reach", -1.).first;
  REQUIRE(psx::estimate_pca_normals<CGAL::Sequential_tag>(plain, k, psx::parameters::normal_map(plain.normal_map())));
  REQUIRE(psx::estimate_pca_normals<CGAL::Parallel_tag>(
    mapped, k, psx::parameters::normal_map(mapped.normal_map()).neighborhood_reach_map(reach)));
  for(std::size_t i = 0; i < sphere.size(); ++i) {
    std::vector<double> distances;
    for(std::size_t j = 0; j < sphere.size(); ++j)
      if(j != i)
        distances.push_back(std::sqrt(CGAL::squared_distance(sphere.points[i], sphere.points[j])));
    std::nth_element(distances.begin(), distances.begin() + (k - 1), distances.end());
    const auto index = Point_set::Index(std::uint32_t(i));
    REQUIRE(reach[index] == Approx(distances[k - 1]).epsilon(1e-14));
    REQUIRE(plain.normal(index) == mapped.normal(index));
  }
  // k points hold k - 1 others each: the normal would change with any point added, however far.
  Point_set few;
  few.add_normal_map();
  for(std::size_t i = 0; i < k; ++i)
    few.insert(sphere.points[i]);
  auto few_reach = few.add_property_map<double>("reach", -1.).first;
  REQUIRE(psx::estimate_pca_normals<CGAL::Sequential_tag>(
    few, k, psx::parameters::normal_map(few.normal_map()).neighborhood_reach_map(few_reach)));
  for(const auto item : few)
    REQUIRE(few_reach[item] == std::numeric_limits<double>::infinity());
}
