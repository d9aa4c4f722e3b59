// Robust normals against the true normals of a noisy cube (near and far from its edges) and of
// a noisy sphere, next to PCA, CGAL's jet fit and CGAL's VCM; exact on clean planes; the
// input contract.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/vcm_estimate_normals.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;

namespace {
constexpr double degree = 3.14159265358979323846 / 180.;

Point_set without_normals(const std::vector<Point>& points)
{
  Point_set set;
  set.add_normal_map();
  for(const Point& p : points)
    set.insert(p, CGAL::NULL_VECTOR);
  return set;
}
std::vector<Vector> normals_of(const Point_set& set)
{
  return std::vector<Vector>(set.normals().begin(), set.normals().end());
}
double unsigned_angle(const Vector& a, const Vector& b)
{
  const double c = std::abs(a * b) / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos(std::min(1., c));
}

// The noisy cube of the denoising issue: [-1/2, 1/2]^3 on a 21-point grid per edge, the two
// sides orthogonal to z at quarter density, Gaussian noise of 0.3 spacing along the normal.
struct Noisy_cube
{
  psx::Synthetic_point_set<Kernel> clean = psx::generate_cube(21, 1., true), noisy = clean;
  double spacing = psx::add_gaussian_noise(noisy, 0.3, psx::Noise_direction::along_normal, 44);

  // Within two spacings of an edge line (clean position).
  bool near_edge(std::size_t i) const
  {
    std::array<double, 3> a{std::abs(clean.points[i].x()), std::abs(clean.points[i].y()), std::abs(clean.points[i].z())};
    std::sort(a.begin(), a.end());
    return 0.5 - a[1] <= 2. * spacing;
  }
  // The angle to the nearest normal of the faces the clean point lies on (two at an edge).
  double angle_to_faces(std::size_t i, const Vector& v) const
  {
    const Point& p = clean.points[i];
    double best = std::numeric_limits<double>::infinity();
    for(int axis = 0; axis < 3; ++axis)
      if(std::abs(std::abs(p[axis]) - 0.5) < 1e-9)
        best = std::min(best, unsigned_angle(v, Vector(axis == 0, axis == 1, axis == 2)));
    return best;
  }
  struct Scores
  {
    double near_within_10_degrees = 0.; // share of the near-edge points
    double far_mad = 0.;                // mean angle (degrees) of the others
  };
  Scores scores(const std::vector<Vector>& normals) const
  {
    std::size_t nb_near = 0, nb_good = 0, nb_far = 0;
    double far = 0.;
    for(std::size_t i = 0; i < normals.size(); ++i) {
      const double a = angle_to_faces(i, normals[i]);
      if(near_edge(i)) {
        ++nb_near;
        nb_good += a <= 10. * degree;
      } else {
        ++nb_far;
        far += a / degree;
      }
    }
    return {double(nb_good) / double(nb_near), far / double(nb_far)};
  }
};
} // namespace

TEST_CASE("Robust normals of a noisy cube stay on their face near the edges, where PCA, jet and VCM blend",
          "[robust_normals]")
{
  const Noisy_cube cube;
  Point_set set = without_normals(cube.noisy.points);
  REQUIRE(psx::estimate_robust_normals<CGAL::Parallel_tag>(set, 16, psx::parameters::normal_map(set.normal_map())));
  const auto robust = cube.scores(normals_of(set));
  psx::estimate_pca_normals<CGAL::Parallel_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  const auto pca = cube.scores(normals_of(set));
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(set, 16, CGAL::parameters::normal_map(set.normal_map()));
  const auto jet = cube.scores(normals_of(set));
  // VCM: offset radius 0.1 (a tenth of the side), convolution radius 3 spacings.
  CGAL::vcm_estimate_normals(set, 0.1, 3. * cube.spacing, CGAL::parameters::normal_map(set.normal_map()));
  const auto vcm = cube.scores(normals_of(set));
  INFO("near-edge share within 10 degrees / far MAD (degrees): robust " << robust.near_within_10_degrees << " / "
       << robust.far_mad << ", PCA " << pca.near_within_10_degrees << " / " << pca.far_mad << ", jet "
       << jet.near_within_10_degrees << " / " << jet.far_mad << ", VCM " << vcm.near_within_10_degrees << " / "
       << vcm.far_mad);
  // Measured: robust 0.93 / 2.83, PCA 0.43 / 4.53, jet 0.42 / 4.79, VCM 0.29 / 2.10.
  CHECK(robust.near_within_10_degrees >= 0.85);
  CHECK(robust.near_within_10_degrees >= 2. * std::max({pca.near_within_10_degrees, jet.near_within_10_degrees,
                                                        vcm.near_within_10_degrees}));
  CHECK(robust.far_mad <= 0.7 * pca.far_mad); // the 2k-point refit averages more noise away
  CHECK(robust.far_mad <= 0.7 * jet.far_mad);
}

TEST_CASE("Robust normals of a noisy sphere are at least as accurate as PCA's", "[robust_normals]")
{
  auto sphere = psx::generate_sphere(5000, 1., 7);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::along_normal, 3);
  Point_set set = without_normals(sphere.points);
  psx::estimate_robust_normals<CGAL::Sequential_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  const auto robust = normals_of(set);
  psx::estimate_pca_normals<CGAL::Sequential_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  const auto pca = normals_of(set);
  double robust_mad = 0., pca_mad = 0.;
  for(std::size_t i = 0; i < sphere.size(); ++i) {
    robust_mad += unsigned_angle(robust[i], sphere.normals[i]) / degree / double(sphere.size());
    pca_mad += unsigned_angle(pca[i], sphere.normals[i]) / degree / double(sphere.size());
  }
  INFO("MAD robust " << robust_mad << ", PCA " << pca_mad << " degrees"); // measured 1.96 and 2.76
  CHECK(robust_mad <= pca_mad);
}

TEST_CASE("The noise scale of the tangent-plane features: a sample's median is the whole set's within 2 %",
          "[robust_normals][nvt]")
{
  // σ̂ of nvt_denoise_point_set() is the median plane residual of at most
  // defaults::nvt_noise_sample points; on a noisy sphere of 20,000 points, 2,000 spread over the
  // spatial order give the median of all 20,000 within 2 % (about 4 standard errors of a median
  // of 2,000), and a sample larger than the set is the whole set.
  auto sphere = psx::generate_sphere(20000, 1., 9);
  const double noise = 0.3 * psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::along_normal, 9);
  const psx::Kd_tree_search<Kernel> search(sphere.points);
  const double all = psx::internal::plane_noise_scale<CGAL::Sequential_tag>(search, 16, 20000);
  const double sampled = psx::internal::plane_noise_scale<CGAL::Parallel_tag>(search, 16, 2000);
  INFO("sigma of all points " << all << ", of 2,000 " << sampled << "; the noise's standard deviation " << noise);
  CHECK(all > 0.);
  CHECK(std::abs(sampled - all) < 0.02 * all);
  CHECK(psx::internal::plane_noise_scale<CGAL::Sequential_tag>(search, 16, 1u << 20) == all);
  // A plane fitted to 17 points takes up 3 of their degrees of freedom: the mean squared
  // residual of Gaussian noise has a median of roughly 13.3 / 17 of its variance (χ² with 14
  // degrees), so σ̂ is close to 0.89 times the noise's standard deviation (measured 0.89).
  CHECK(all > 0.8 * noise);
  CHECK(all < 1.0 * noise);
}

TEST_CASE("Robust normals: exact on a clean plane, the same with one thread or two, orthogonal to a line",
          "[robust_normals]")
{
  // A tilted 20 x 20 grid: every neighborhood is flat, σ̂ is the floor, every normal exact to
  // the accuracy of the eigen-solve.
  const Vector u(1., 2., 0.5), v(-2., 1., 0.), expected = CGAL::cross_product(u, v);
  std::vector<Point> grid;
  for(int a = 0; a < 20; ++a)
    for(int b = 0; b < 20; ++b)
      grid.push_back(Point(3., -1., 7.) + 0.01 * a * u + 0.01 * b * v);
  Point_set sequential = without_normals(grid), parallel = without_normals(grid);
  psx::estimate_robust_normals<CGAL::Sequential_tag>(sequential, 12, psx::parameters::normal_map(sequential.normal_map()));
  psx::estimate_robust_normals<CGAL::Parallel_tag>(parallel, 12, psx::parameters::normal_map(parallel.normal_map()));
  for(std::size_t i = 0; i < grid.size(); ++i) {
    const Vector n = sequential.normal(Point_set::Index(std::uint32_t(i)));
    REQUIRE(std::abs(std::sqrt(n.squared_length()) - 1.) < 1e-12);
    REQUIRE(unsigned_angle(n, expected) < 1e-7); // the closed-form 3x3 eigen-solve: 2e-8 measured
    REQUIRE(n == parallel.normal(Point_set::Index(std::uint32_t(i))));
  }
  // Collinear points span no plane: a unit normal orthogonal to the line, as PCA gives.
  std::vector<Point> line;
  for(int a = 0; a < 30; ++a)
    line.push_back(Point(0.1 * a, 0.2 * a, -0.1 * a));
  Point_set on_line = without_normals(line);
  psx::estimate_robust_normals<CGAL::Sequential_tag>(on_line, 8, psx::parameters::normal_map(on_line.normal_map()));
  for(const Vector& n : on_line.normals()) {
    REQUIRE(std::abs(std::sqrt(n.squared_length()) - 1.) < 1e-12);
    REQUIRE(std::abs(n * Vector(1., 2., -1.)) < 1e-9);
  }
  // All points at one place: no plane anywhere, zero normals.
  Point_set coincident = without_normals(std::vector<Point>(10, Point(1., 1., 1.)));
  psx::estimate_robust_normals<CGAL::Sequential_tag>(coincident, 4, psx::parameters::normal_map(coincident.normal_map()));
  for(const Vector& n : coincident.normals())
    REQUIRE(n == CGAL::NULL_VECTOR);
}

TEST_CASE("Robust normals: bad input is refused, a cancel writes nothing", "[robust_normals]")
{
  Point_set set = without_normals(psx::generate_sphere(500, 1., 4).points);
  const std::vector<Vector> before = normals_of(set);
  const auto np = psx::parameters::normal_map(set.normal_map());
  REQUIRE_THROWS_WITH(psx::estimate_robust_normals<CGAL::Sequential_tag>(set, 1, np), Catch::Contains("k"));
  Point_set empty;
  empty.add_normal_map();
  REQUIRE_THROWS_AS(psx::estimate_robust_normals<CGAL::Sequential_tag>(empty, 16, psx::parameters::normal_map(empty.normal_map())),
                    std::invalid_argument);
  Point_set no_normals;
  no_normals.insert(Point(0., 0., 0.));
  REQUIRE_THROWS_WITH(psx::estimate_robust_normals<CGAL::Sequential_tag>(no_normals, 16), Catch::Contains("normal_map"));
  Point_set with_nan = set;
  with_nan.point(*with_nan.begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.);
  REQUIRE_THROWS_AS(psx::estimate_robust_normals<CGAL::Sequential_tag>(with_nan, 16,
                                                                       psx::parameters::normal_map(with_nan.normal_map())),
                    std::invalid_argument);
  std::size_t calls = 0;
  const bool completed = psx::estimate_robust_normals<CGAL::Parallel_tag>(
    set, 16, np.callback([&](double) { return ++calls < 2; }));
  CHECK_FALSE(completed);
  CHECK(normals_of(set) == before);
}

TEST_CASE("Robust normals: a given noise scale, and the reach of each normal", "[robust_normals]")
{
  // What a tiled run relies on: σ̂ given as the set's own gives the same normals, another σ̂
  // other normals; the reach is the farthest of the 2k nearest and of their k nearest (brute
  // force, ties by index as the layer breaks them).
  auto sphere = psx::generate_sphere(500, 1., 21);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::along_normal, 21);
  const unsigned k = 8;
  const std::size_t n = sphere.size();
  Point_set plain = without_normals(sphere.points), given = plain, wider = plain;
  psx::estimate_robust_normals<CGAL::Sequential_tag>(plain, k, psx::parameters::normal_map(plain.normal_map()));
  const double sigma =
    psx::internal::plane_noise_scale<CGAL::Sequential_tag>(psx::Kd_tree_search<Kernel>(sphere.points), k, n);
  auto reach = given.add_property_map<double>("reach", -1.).first;
  psx::estimate_robust_normals<CGAL::Parallel_tag>(
    given, k, psx::parameters::normal_map(given.normal_map()).robust_noise_scale(sigma).neighborhood_reach_map(reach));
  CHECK(normals_of(given) == normals_of(plain));
  psx::estimate_robust_normals<CGAL::Sequential_tag>(
    wider, k, psx::parameters::normal_map(wider.normal_map()).robust_noise_scale(20. * sigma));
  CHECK(normals_of(wider) != normals_of(plain));

  // The m nearest of point i, itself excluded, by distance then index.
  const auto nearest = [&](std::size_t i, std::size_t m) {
    std::vector<std::pair<double, std::size_t>> all;
    for(std::size_t j = 0; j < n; ++j)
      if(j != i)
        all.emplace_back(CGAL::squared_distance(sphere.points[i], sphere.points[j]), j);
    std::sort(all.begin(), all.end());
    all.resize(m);
    return all;
  };
  std::vector<double> plane_reach(n);
  for(std::size_t i = 0; i < n; ++i)
    plane_reach[i] = std::sqrt(nearest(i, k).back().first);
  for(std::size_t i = 0; i < n; ++i) {
    double expected = 0.;
    for(const auto& [squared, j] : nearest(i, 2 * k))
      expected = std::max(expected, std::sqrt(squared) + plane_reach[j]);
    REQUIRE(reach[Point_set::Index(std::uint32_t(i))] == Approx(expected).epsilon(1e-14));
  }
  // 2k points hold 2k - 1 candidates each: the reach is infinite (the normal would change with
  // any point added).
  Point_set few = without_normals(std::vector<Point>(sphere.points.begin(), sphere.points.begin() + 2 * k));
  auto few_reach = few.add_property_map<double>("reach", -1.).first;
  psx::estimate_robust_normals<CGAL::Sequential_tag>(
    few, k, psx::parameters::normal_map(few.normal_map()).robust_noise_scale(sigma).neighborhood_reach_map(few_reach));
  for(const auto item : few)
    REQUIRE(few_reach[item] == std::numeric_limits<double>::infinity());

  // A noise scale that is no length is refused, the normals untouched.
  const std::vector<Vector> before = normals_of(wider);
  for(double bad : {0., -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    REQUIRE_THROWS_WITH(psx::estimate_robust_normals<CGAL::Sequential_tag>(
                          wider, k, psx::parameters::normal_map(wider.normal_map()).robust_noise_scale(bad)),
                        Catch::Contains("robust_noise_scale"));
  CHECK(normals_of(wider) == before);
}
