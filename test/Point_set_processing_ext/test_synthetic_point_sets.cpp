// Ground truth of the synthetic generators: unit outward normals, right labels, right counts.
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/synthetic_scans.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;

namespace {
template <typename Set>
void require_unit_normals(const Set& set)
{
  REQUIRE(set.normals.size() == set.points.size());
  REQUIRE(set.labels.size() == set.points.size());
  for(const auto& n : set.normals)
    REQUIRE(n.squared_length() == Approx(1.).epsilon(1e-12));
}
std::size_t count(const std::vector<psx::Feature_label>& labels, psx::Feature_label l)
{
  return std::size_t(std::count(labels.begin(), labels.end(), l));
}
} // namespace

TEST_CASE("cube: counts, labels and outward normals", "[synthetic]")
{
  const std::size_t r = 20;
  const auto cube = psx::generate_cube(r, 2.);
  REQUIRE(cube.size() == 6 * r * r - 12 * r + 8);
  require_unit_normals(cube);
  REQUIRE(count(cube.labels, psx::Feature_label::corner) == 8);
  REQUIRE(count(cube.labels, psx::Feature_label::edge) == 12 * (r - 2));
  for(std::size_t i = 0; i < cube.size(); ++i) {
    const Vector p = cube.points[i] - CGAL::ORIGIN;
    REQUIRE(p * cube.normals[i] > 0.); // outward
    const double extent = std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
    REQUIRE(extent == Approx(1.));
    if(cube.labels[i] == psx::Feature_label::corner)
      REQUIRE(std::abs(cube.normals[i].x()) == Approx(1. / std::sqrt(3.)));
  }
}

TEST_CASE("cube with two low-density sides has a quarter of the points there", "[synthetic]")
{
  const std::size_t r = 21;
  const auto cube = psx::generate_cube(r, 1., true);
  std::size_t top = 0, front = 0;
  for(const auto& p : cube.points) {
    top += (p.z() == 0.5 && std::abs(p.x()) < 0.5 && std::abs(p.y()) < 0.5);
    front += (p.x() == 0.5 && std::abs(p.y()) < 0.5 && std::abs(p.z()) < 0.5);
  }
  REQUIRE(front == (r - 2) * (r - 2));
  REQUIRE(top == 9 * 9); // inner points of an 11 x 11 grid
  REQUIRE(count(cube.labels, psx::Feature_label::edge) == 12 * (r - 2)); // edges keep full density
}

TEST_CASE("sphere, cylinder, bump and planes have exact normals", "[synthetic]")
{
  const auto sphere = psx::generate_sphere(500, 2., 3);
  require_unit_normals(sphere);
  for(std::size_t i = 0; i < sphere.size(); ++i) {
    REQUIRE(std::sqrt((sphere.points[i] - CGAL::ORIGIN).squared_length()) == Approx(2.));
    REQUIRE((sphere.points[i] - CGAL::ORIGIN) * sphere.normals[i] == Approx(2.));
  }
  // Uniform on the sphere: the mean of the points is near the center (500 samples: s.d. ~0.05).
  Vector mean(0, 0, 0);
  for(const auto& p : sphere.points)
    mean = mean + (p - CGAL::ORIGIN) / 500.;
  REQUIRE(std::sqrt(mean.squared_length()) < 0.25);

  const auto cylinder = psx::generate_cylinder();
  REQUIRE(cylinder.size() == 2000);
  require_unit_normals(cylinder);
  for(std::size_t i = 0; i < cylinder.size(); ++i) {
    REQUIRE(cylinder.normals[i].z() == 0.);
    REQUIRE(cylinder.normals[i].x() == Approx(cylinder.points[i].x()));
  }
  REQUIRE(cylinder.points.back().z() == Approx(1.9));

  const auto bump = psx::generate_gaussian_bump(30, 0.5, 0.25);
  require_unit_normals(bump);
  // The normal is orthogonal to the surface: check against a finite-difference tangent.
  for(std::size_t i = 0; i < bump.size(); i += 37) {
    const Point p = bump.points[i];
    const double h = 1e-6;
    auto f = [](double x, double y) { return 0.5 * std::exp(-(x * x + y * y) / (2 * 0.0625)); };
    const Vector tx(2 * h, 0, f(p.x() + h, p.y()) - f(p.x() - h, p.y()));
    REQUIRE(std::abs(tx * bump.normals[i]) < 1e-8);
    REQUIRE(bump.normals[i].z() > 0.);
  }

  const auto planes = psx::generate_parallel_planes(10, 0.1);
  REQUIRE(planes.size() == 200);
  REQUIRE(planes.normals.front().z() == -1.);
  REQUIRE(planes.normals.back().z() == 1.);
  REQUIRE(planes.points.back().z() == 0.1);
}

TEST_CASE("thinning of the cylinder keeps about 55 % (thesis: 1,093 of 2,000)", "[synthetic]")
{
  double total = 0.;
  for(std::uint64_t seed = 1; seed <= 50; ++seed)
    total += double(psx::thin_along_x(psx::generate_cylinder(), seed).size());
  // Expected kept fraction: mean over the circle of min(1, (cos t + 1)/2 + 0.05) = 0.5468...;
  // 50 runs of 2,000 points have a s.d. of the mean of ~3 points.
  REQUIRE(total / 50. == Approx(1093.).margin(15.));
  // Density grows with x.
  const auto thinned = psx::thin_along_x(psx::generate_cylinder(), 7);
  const auto positive = std::count_if(thinned.points.begin(), thinned.points.end(), [](const Point& p) { return p.x() > 0; });
  REQUIRE(double(positive) > 0.65 * double(thinned.size()));
}

TEST_CASE("uniform outliers: as many as asked, inside the bounding box, the same for the same seed", "[synthetic]")
{
  const auto torus = psx::generate_torus(2000, 1., 0.4, 2);
  const auto outliers = psx::uniform_outliers(torus.points, 500, 7);
  REQUIRE(outliers.size() == 500);
  const CGAL::Bbox_3 box = CGAL::bbox_3(torus.points.begin(), torus.points.end());
  double mean_z = 0.;
  for(const auto& p : outliers) {
    CHECK(box.xmin() <= p.x());
    CHECK(p.x() <= box.xmax());
    CHECK(box.ymin() <= p.y());
    CHECK(p.y() <= box.ymax());
    CHECK(box.zmin() <= p.z());
    CHECK(p.z() <= box.zmax());
    mean_z += p.z() / 500.;
  }
  // Uniform in z over [-0.4, 0.4]: the mean is 0 within 4 standard errors (0.8 / sqrt(12 * 500)).
  CHECK(std::abs(mean_z) < 4. * 0.8 / std::sqrt(12. * 500.));
  CHECK(psx::uniform_outliers(torus.points, 500, 7) == outliers);
  CHECK(psx::uniform_outliers(torus.points, 500, 8) != outliers);
  CHECK(psx::uniform_outliers(torus.points, 0).empty());
  CHECK_THROWS_WITH(psx::uniform_outliers(std::vector<Point>{}, 3), Catch::Contains("points"));
}

TEST_CASE("unit square samplings match the thesis's counts", "[synthetic]")
{
  const auto grid = psx::generate_unit_square(psx::Square_sampling::grid, 22);
  REQUIRE(grid.size() == 484);
  auto inner = [](const auto& set) {
    return std::count_if(set.points.begin(), set.points.end(), [](const Point& p) {
      return p.x() >= 0.2 && p.x() <= 0.8 && p.y() >= 0.2 && p.y() <= 0.8;
    });
  };
  REQUIRE(inner(grid) == 144);
  double uniform = 0., gaussian = 0.;
  for(std::uint64_t seed = 1; seed <= 40; ++seed) {
    uniform += double(inner(psx::generate_unit_square(psx::Square_sampling::uniform, 500, seed)));
    gaussian += double(inner(psx::generate_unit_square(psx::Square_sampling::gaussian, 500, seed)));
  }
  // Thesis: 179.9 and 296.6 points on average; binomial s.d. of a 40-run mean is ~1.7 and ~1.7.
  REQUIRE(uniform / 40. == Approx(179.9).margin(7.));
  REQUIRE(gaussian / 40. == Approx(296.6).margin(7.));
}

TEST_CASE("regular polyhedra: face counts, labels and normals", "[synthetic]")
{
  const std::map<psx::Regular_polyhedron, std::pair<std::size_t, std::size_t>> expected{
    {psx::Regular_polyhedron::tetrahedron, {4, 4}},   {psx::Regular_polyhedron::cube, {6, 8}},
    {psx::Regular_polyhedron::octahedron, {8, 6}},    {psx::Regular_polyhedron::dodecahedron, {12, 20}},
    {psx::Regular_polyhedron::icosahedron, {20, 12}}};
  for(const auto& [shape, faces_vertices] : expected) {
    const auto set = psx::generate_regular_polyhedron(shape, 0.05, 2);
    require_unit_normals(set);
    REQUIRE(count(set.labels, psx::Feature_label::corner) == faces_vertices.second);
    std::set<std::tuple<long, long, long>> face_normals;
    for(std::size_t i = 0; i < set.size(); ++i) {
      const Vector p = set.points[i] - CGAL::ORIGIN;
      REQUIRE(std::sqrt(p.squared_length()) <= 1. + 1e-12); // inside the circumsphere
      if(set.labels[i] == psx::Feature_label::face) {
        const auto& n = set.normals[i];
        face_normals.insert({std::lround(n.x() * 1e6), std::lround(n.y() * 1e6), std::lround(n.z() * 1e6)});
      }
      if(set.labels[i] == psx::Feature_label::corner)
        REQUIRE(p * set.normals[i] == Approx(std::sqrt(p.squared_length()))); // normal along p
    }
    REQUIRE(face_normals.size() == faces_vertices.first);
    // All face points of one face lie in its plane: <p, n> is the inradius for every face point.
    double inradius = -1.;
    for(std::size_t i = 0; i < set.size(); ++i)
      if(set.labels[i] == psx::Feature_label::face) {
        const double d = (set.points[i] - CGAL::ORIGIN) * set.normals[i];
        if(inradius < 0.)
          inradius = d;
        REQUIRE(d == Approx(inradius).epsilon(1e-9));
      }
  }
}

TEST_CASE("noise has the requested standard deviation in units of the spacing", "[synthetic]")
{
  auto square = psx::generate_unit_square(psx::Square_sampling::grid, 60);
  const double spacing = psx::add_gaussian_noise(square, 0.5, psx::Noise_direction::along_normal, 4);
  REQUIRE(spacing == Approx(1. / 59.).epsilon(1e-9));
  double sum_sq = 0.;
  for(const auto& p : square.points) {
    sum_sq += p.z() * p.z();
  }
  // 3,600 samples: the sample s.d. is within ~3 % of sigma with high probability.
  REQUIRE(std::sqrt(sum_sq / 3600.) == Approx(0.5 * spacing).epsilon(0.06));
  auto other = psx::generate_unit_square(psx::Square_sampling::grid, 60);
  psx::add_gaussian_noise(other, 0.5, psx::Noise_direction::random, 4);
  double tangential = 0.;
  for(std::size_t i = 0; i < other.size(); ++i)
    tangential += std::abs(other.points[i].x() - square.points[i].x());
  REQUIRE(tangential > 0.); // random directions move points within the plane too
  REQUIRE_THROWS_WITH(psx::add_gaussian_noise(other, -1.), Catch::Matchers::Contains("`sigma_in_spacing`"));
}

TEST_CASE("Poisson-disk samples keep their distance and fill the rectangle", "[synthetic]")
{
  const auto points = psx::poisson_disk_sample_rectangle(500., 500., 10., 30, 5);
  for(const auto& p : points) {
    REQUIRE(p.x() >= 0.);
    REQUIRE(p.x() <= 500.);
  }
  std::size_t violations = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
    for(std::size_t j = i + 1; j < points.size(); ++j)
      violations += CGAL::squared_distance(points[i], points[j]) < 100.;
  REQUIRE(violations == 0);
  // Maximal Bridson samplings cover 500^2 at density ~0.6-0.7 / r^2 (about 1,500-1,750 points).
  REQUIRE(points.size() > 1400);
  REQUIRE(points.size() < 1900);
  REQUIRE_THROWS_WITH(psx::poisson_disk_sample_rectangle(1., 1., 0.), Catch::Matchers::Contains("`radius`"));
}

TEST_CASE("generators reject bad parameters", "[synthetic][errors]")
{
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_WITH(psx::generate_cube(1), Contains("`resolution`"));
  REQUIRE_THROWS_WITH(psx::generate_cube(10, 1., true), Contains("`resolution`"));
  REQUIRE_THROWS_WITH(psx::generate_sphere(0), Contains("`nb_points`"));
  REQUIRE_THROWS_WITH(psx::generate_sphere(10, -1.), Contains("`radius`"));
  REQUIRE_THROWS_WITH(psx::generate_cylinder(0), Contains("`nb_circles`"));
  REQUIRE_THROWS_WITH(psx::generate_parallel_planes(10, 0.), Contains("`gap`"));
  REQUIRE_THROWS_WITH(psx::generate_regular_polyhedron(psx::Regular_polyhedron::cube, 0.), Contains("`spacing`"));
  REQUIRE_THROWS_WITH(psx::generate_torus(0), Contains("`nb_points`"));
  REQUIRE_THROWS_WITH(psx::generate_torus(10, 1., 1.), Contains("`major_radius`"));
  REQUIRE_THROWS_WITH(psx::generate_torus(10, 1., 0.), Contains("`minor_radius`"));
}

TEST_CASE("torus: points on the surface, outward unit normals, area-uniform", "[synthetic]")
{
  const double R = 1., r = 0.4;
  const auto torus = psx::generate_torus(20000, R, r, 5);
  REQUIRE(torus.size() == 20000);
  std::size_t outer = 0;
  for(std::size_t i = 0; i < torus.size(); ++i) {
    const Point& p = torus.points[i];
    const double ring = std::hypot(p.x(), p.y());
    // Distance to the tube's center circle is r; the normal points from that circle to p.
    REQUIRE(std::hypot(ring - R, p.z()) == Approx(r).epsilon(1e-12));
    const Vector from_center(p.x() - R * p.x() / ring, p.y() - R * p.y() / ring, p.z());
    REQUIRE(torus.normals[i] * from_center / r == Approx(1.).epsilon(1e-12));
    outer += ring > R;
  }
  // By area the outer half (cos v > 0) holds (π R + 2 r) / (2 π R) of the surface: 62.7 %.
  REQUIRE(double(outer) / 20000. == Approx((3.14159265358979 * R + 2. * r) / (2. * 3.14159265358979 * R)).margin(0.01));
}

TEST_CASE("generate_l_building_scan: 8 planes, samples within the noise of their plane, density and clutter as asked",
          "[synthetic]")
{
  const double spacing = 0.1, noise = 0.3;
  const auto scan = psx::generate_l_building_scan(spacing, noise, 3., 0.03, 2);
  REQUIRE(scan.planes.size() == 8);
  REQUIRE(scan.corners.size() == 12);
  REQUIRE(scan.normals.size() == scan.size());
  REQUIRE(scan.plane.size() == scan.size());
  std::vector<std::size_t> count(8, 0);
  std::size_t clutter = 0, ground_front = 0, ground_back = 0;
  double squared_offsets = 0.;
  for(std::size_t i = 0; i < scan.size(); ++i) {
    if(scan.plane[i] < 0) {
      ++clutter;
      continue;
    }
    const auto& [n, d] = scan.planes[std::size_t(scan.plane[i])];
    CHECK(scan.normals[i] == n);
    const double offset = (scan.points[i] - CGAL::ORIGIN) * n - d;
    squared_offsets += offset * offset;
    CHECK(std::abs(offset) < 6. * noise * spacing);
    ++count[std::size_t(scan.plane[i])];
    if(scan.plane[i] == 6) { // the ground: density 1/3 of the densest at y = 0, all of it at y = 8
      const double y = scan.points[i].y();
      ground_front += y < 2.;
      ground_back += y > 6. && scan.points[i].x() < 4.; // the same area, 4 x 2, at either end
    }
  }
  for(std::size_t c : count)
    CHECK(c > 500);
  const std::size_t on_planes = scan.size() - clutter;
  CHECK(double(clutter) == Approx(0.03 * double(on_planes)).margin(1.));
  CHECK(std::sqrt(squared_offsets / double(on_planes)) == Approx(noise * spacing).epsilon(0.03));
  // The ground at y < 2 (x in [0, 10], 20 m²) against y > 6 (x in [0, 4], 8 m²): the density
  // (1 + 2 y / 8) / 3 of the densest averages 0.417 over the first and 0.917 over the second.
  const double front_density = double(ground_front) / 20., back_density = double(ground_back) / 8.;
  CHECK(back_density / front_density == Approx(0.917 / 0.417).epsilon(0.1));
  // Each corner lies on three planes.
  for(const auto& corner : scan.corners) {
    int on = 0;
    for(const auto& [n, d] : scan.planes)
      on += std::abs((corner - CGAL::ORIGIN) * n - d) < 1e-12;
    CHECK(on == 3);
  }
  CHECK_THROWS_WITH(psx::generate_l_building_scan(0.), Catch::Matchers::Contains("`spacing`"));
  CHECK_THROWS_WITH(psx::generate_l_building_scan(0.1, -1.), Catch::Matchers::Contains("`noise`"));
  CHECK_THROWS_WITH(psx::generate_l_building_scan(0.1, 0.3, 0.5), Catch::Matchers::Contains("`density_ratio`"));
  CHECK_THROWS_WITH(psx::generate_l_building_scan(0.1, 0.3, 3., NAN), Catch::Matchers::Contains("`clutter_share`"));
}
