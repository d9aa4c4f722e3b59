// The MLS projection of §4.4.1 against analytic surfaces, Theorems 12 and 13, the shape-aware
// variant of §1.5.2, the charts of §4.4.2 and the automatic radius of §7.3.
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Point_2 = Kernel::Point_2;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Catch::Matchers::Contains;

namespace {
double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }
double radius_of(const Point& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()); }

// Quasi-uniform points on the unit sphere (Fibonacci lattice): spacing about sqrt(4π / n).
std::vector<Point> fibonacci_sphere(std::size_t n)
{
  std::vector<Point> points;
  const double golden = 3.14159265358979323846 * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < n; ++i) {
    const double z = 1. - (2. * double(i) + 1.) / double(n);
    const double rho = std::sqrt(1. - z * z);
    points.emplace_back(rho * std::cos(golden * double(i)), rho * std::sin(golden * double(i)), z);
  }
  return points;
}

Point_set to_point_set(const std::vector<Point>& points, const std::vector<Vector>& normals = {})
{
  Point_set set;
  if(!normals.empty())
    set.add_normal_map();
  for(std::size_t i = 0; i < points.size(); ++i)
    normals.empty() ? set.insert(points[i]) : set.insert(points[i], normals[i]);
  return set;
}
} // namespace

TEST_CASE("theta of (4.3) and the reach of the automatic radius", "[mls]")
{
  CHECK(psx::internal::mls_weight(0., 2.) == 1.);
  CHECK(psx::internal::mls_weight(2., 2.) == 0.);
  CHECK(psx::internal::mls_weight(3., 2.) == 0.);
  // x = r/2: exp(-(0.5/(-0.5))^2) = exp(-1).
  CHECK(psx::internal::mls_weight(1., 2.) == Approx(std::exp(-1.)).epsilon(1e-15));
  // θ(x) = 0.1 at x = r c/(1+c), c = sqrt(ln 10) = 1.5174271...: 0.6027690 r.
  const double reach = psx::internal::mls_weight_reach(0.1);
  CHECK(reach == Approx(0.6027690).epsilon(1e-6));
  CHECK(psx::internal::mls_weight(reach, 1.) == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("MLS on a plane projects orthogonally and keeps points on it in place", "[mls]")
{
  std::vector<Point> grid;
  for(int i = -10; i <= 10; ++i)
    for(int j = -10; j <= 10; ++j)
      grid.emplace_back(0.1 * i, 0.1 * j, 0.);
  const psx::Mls_surface<Kernel> surface(grid, psx::parameters::neighbor_radius(0.45));
  const auto above = surface.project(Point(0.23, -0.17, 0.3));
  CHECK(above.status == psx::Mls_status::converged);
  CHECK(distance(above.point, Point(0.23, -0.17, 0.)) < 1e-12);
  CHECK(std::abs(std::abs(above.normal.z()) - 1.) < 1e-12);
  // On the plane, s = 0: (4.5) as printed would divide by |p - q| = 0.
  const auto on = surface.project(Point(0.23, -0.17, 0.));
  CHECK(on.status == psx::Mls_status::converged);
  CHECK(distance(on.point, Point(0.23, -0.17, 0.)) < 1e-12);
  const auto sample = surface.project_sample(220); // the grid point (0, 0, 0)
  CHECK(distance(sample.point, grid[220]) < 1e-12);
}

TEST_CASE("Theorem 12: projecting a projected point again moves it by the iteration's accuracy", "[mls]")
{
  const std::vector<Point> sphere = fibonacci_sphere(4000);
  const auto torus = psx::generate_torus(8000, 1., 0.4, 5);
  for(int surface_kind = 0; surface_kind < 2; ++surface_kind) {
    const std::vector<Point>& samples = surface_kind == 0 ? sphere : torus.points;
    // Theorem 12 is about one radius: the adapted projection may choose another radius for p'
    // than for p (see Mls_surface).
    const psx::Mls_surface<Kernel> surface(samples, psx::parameters::mls_adaptive_radius(false));
    const double r = surface.radius();
    std::mt19937 random(3);
    std::normal_distribution<double> offset(0., 0.02);
    double worst = 0.;
    for(std::size_t i = 0; i < samples.size(); i += 37) {
      const Point p = samples[i] + Vector(offset(random), offset(random), offset(random));
      const auto once = surface.project(p);
      REQUIRE(once.status == psx::Mls_status::converged);
      const auto twice = surface.project(once.point);
      REQUIRE(twice.status == psx::Mls_status::converged);
      worst = std::max(worst, distance(once.point, twice.point));
    }
    INFO("surface " << surface_kind << ", r = " << r << ", worst re-projection move " << worst);
    // Step one stops when q moves less than 1e-10 r; the fixed point is then known to about
    // that accuracy (times the contraction's gain), and so is p'.
    CHECK(worst < 1e-8 * r);
  }
}

TEST_CASE("Theorem 13: the projection error decreases with order >= m + 0.5", "[mls]")
{
  for(unsigned int degree : {1u, 2u}) {
    std::vector<double> errors;
    for(std::size_t n : {2000u, 8000u, 32000u}) { // spacing h, h/2, h/4
      const std::vector<Point> samples = fibonacci_sphere(n);
      const psx::Mls_surface<Kernel> surface(samples, psx::parameters::degree_fitting(degree).mls_adaptive_radius(false));
      // Points off the surface by a fraction of the spacing, projected onto the MLS surface.
      const double h = std::sqrt(4. * 3.14159265358979323846 / double(n));
      double worst = 0.;
      for(std::size_t i = 0; i < n; i += n / 200) {
        const Point p = CGAL::ORIGIN + (samples[i] - CGAL::ORIGIN) * (1. + 0.3 * h);
        const auto projection = surface.project(p);
        REQUIRE(projection.status == psx::Mls_status::converged);
        REQUIRE(projection.chart.degree() == degree);
        worst = std::max(worst, std::abs(radius_of(projection.point) - 1.));
      }
      errors.push_back(worst);
    }
    const double order = std::log(errors.front() / errors.back()) / std::log(4.); // least squares
    INFO("degree " << degree << ": errors " << errors[0] << " " << errors[1] << " " << errors[2] << ", order "
                   << order);
    CHECK(errors[1] < errors[0]);
    CHECK(errors[2] < errors[1]);
    CHECK(order >= degree + 0.5);
  }
}

// A unit sphere of n random points with 1 % radial noise; returns the RMS distance to the sphere
// before and after the projection with `np`, and the summary.
template <typename NamedParameters>
std::tuple<double, double, psx::Mls_summary> noisy_sphere_projection(std::size_t n, const NamedParameters& np)
{
  auto sphere = psx::generate_sphere(n, 1., 11);
  std::mt19937 random(11);
  std::normal_distribution<double> noise(0., 0.01);
  Point_set points;
  double before = 0.;
  for(const Point& p : sphere.points) {
    const Point noisy = CGAL::ORIGIN + (p - CGAL::ORIGIN) * (1. + noise(random));
    points.insert(noisy);
    before += std::pow(radius_of(noisy) - 1., 2);
  }
  const psx::Mls_summary summary = psx::mls_project_point_set<CGAL::Parallel_tag>(points, np);
  double after = 0.;
  for(const Point& p : points.points())
    after += std::pow(radius_of(p) - 1., 2);
  return {std::sqrt(before / double(n)), std::sqrt(after / double(n)), summary};
}

TEST_CASE("Noisy 20,000-point sphere: the adapted automatic radius reduces the RMS distance 4.2 times, the thesis's 3.9",
          "[mls]")
{
  const auto [before, after, summary] = noisy_sphere_projection(20000, psx::parameters::default_values());
  INFO("RMS before " << before << ", after " << after << ", r = " << summary.radius << ", σ = " << summary.noise_level);
  CHECK(summary.not_converged == 0);
  CHECK(summary.too_few_neighbors == 0);
  CHECK(after * 4.2 <= before); // the floor (an independent crude MLS: 4.3)
  // σ comes from the fits' residuals: the noise's own 0.01, give or take the fits' bias.
  CHECK(summary.noise_level > 0.008);
  CHECK(summary.noise_level < 0.012);
  // A smooth surface: the intervals agree, most points take the widest radius.
  std::size_t counted = 0;
  for(const std::size_t c : summary.radius_factor_counts)
    counted += c;
  CHECK(counted == 20000);
  CHECK(summary.radius_factor_counts.back() > 10000);
  // The thesis's rule (the largest radius, not adapted) and the plain 0.9 quantile fall short.
  const auto [before_thesis, after_thesis, thesis] =
    noisy_sphere_projection(20000, psx::parameters::mls_radius_quantile(1.).mls_adaptive_radius(false));
  INFO("thesis: RMS after " << after_thesis << ", r = " << thesis.radius);
  CHECK(after_thesis * 4.2 > before_thesis);
  CHECK(thesis.noise_level == 0.);
  CHECK(thesis.radius_factor_counts.back() == 0);
}

TEST_CASE("The adapted radius stays small at a noisy cube's edges and grows on its faces", "[mls]")
{
  auto cube = psx::generate_cube(21);
  psx::add_gaussian_noise(cube, 0.26, psx::Noise_direction::random, 71);
  const psx::Mls_surface<Kernel> surface(cube.points);
  REQUIRE(surface.adaptive_radius());
  double edge_sum = 0., face_sum = 0.;
  std::size_t edges = 0, faces = 0;
  for(std::size_t i = 0; i < cube.size(); ++i) {
    const double factor = surface.project_sample(i).chart.radius() / surface.radius(i);
    if(cube.labels[i] == psx::Feature_label::face) {
      face_sum += factor;
      ++faces;
    } else {
      edge_sum += factor;
      ++edges;
    }
  }
  INFO("mean factor on edges " << edge_sum / double(edges) << ", on faces " << face_sum / double(faces));
  CHECK(edge_sum / double(edges) < 0.8 * face_sum / double(faces));
  // The batch projection equals the surface's, point by point.
  Point_set points = to_point_set(cube.points);
  psx::mls_project_point_set<CGAL::Parallel_tag>(points);
  for(std::size_t i = 0; i < cube.size(); i += 13)
    CHECK(points.point(Point_set::Index(i)) == surface.project_sample(i).point);
}

TEST_CASE("The adaptive radius: a noise-free plane projects exactly; parameters that contradict it are refused",
          "[mls]")
{
  std::vector<Point> plane;
  for(int x = 0; x < 30; ++x)
    for(int y = 0; y < 30; ++y)
      plane.push_back(Point(x / 29., y / 29., 0.25));
  const psx::Mls_surface<Kernel> surface(plane);
  CHECK(surface.noise_level() < 1e-12);
  for(std::size_t i = 0; i < plane.size(); i += 31)
    CHECK(std::abs(surface.project_sample(i).point.z() - 0.25) < 1e-12);
  namespace np = psx::parameters;
  CHECK_THROWS_WITH(psx::Mls_surface<Kernel>(plane, np::neighbor_radius(0.2).mls_adaptive_radius(true)),
                    Catch::Contains("mls_adaptive_radius"));
  CHECK_THROWS_WITH(psx::Mls_surface<Kernel>(plane, np::mls_per_point_radius(true).mls_adaptive_radius(true)),
                    Catch::Contains("mls_adaptive_radius"));
  for(const double bad : {0., -1., std::nan(""), std::numeric_limits<double>::infinity()})
    CHECK_THROWS_WITH(psx::Mls_surface<Kernel>(plane, np::mls_adaptive_confidence(bad)),
                      Catch::Contains("mls_adaptive_confidence"));
  // A given radius is not adapted, and needs no mls_adaptive_radius(false).
  const psx::Mls_surface<Kernel> fixed(plane, np::neighbor_radius(0.2));
  CHECK(!fixed.adaptive_radius());
  CHECK(fixed.query_radius(0) == 0.2);
}

TEST_CASE("Noisy sphere: MLS with the thesis's automatic radius reduces the RMS distance at least 4 times", "[mls]")
{
  // The reduction grows with the number of points at a fixed σ (σ/h grows, and so do the
  // M-th neighbor distances the radius comes from): measured 3.64 / 3.77 / 4.12 / 5.86 for
  // 5,000 / 20,000 / 50,000 / 200,000 points. 50,000 is the smallest of these meeting 4.
  const auto [before, after, summary] =
    noisy_sphere_projection(50000, psx::parameters::mls_radius_quantile(1.).mls_adaptive_radius(false));
  INFO("RMS before " << before << ", after " << after << ", r = " << summary.radius);
  CHECK(summary.not_converged == 0);
  CHECK(summary.too_few_neighbors == 0);
  CHECK(after * 4. <= before);
}

TEST_CASE("Two close parallel planes: plain MLS merges them, shape-aware MLS keeps them apart", "[mls]")
{
  const double gap = 0.05;
  const auto planes = psx::generate_parallel_planes(20, gap); // spacing 1/19 > gap
  const auto worst_offset = [&](const Point_set& set) {
    double worst = 0.;
    for(std::size_t i = 0; i < set.size(); ++i) {
      const double own_z = i < 400 ? 0. : gap;
      worst = std::max(worst, std::abs(set.point(Point_set::Index(i)).z() - own_z));
    }
    return worst;
  };
  Point_set plain = to_point_set(planes.points, planes.normals);
  psx::mls_project_point_set<CGAL::Sequential_tag>(plain, psx::parameters::neighbor_radius(0.2));
  Point_set aware = to_point_set(planes.points, planes.normals);
  psx::mls_project_point_set<CGAL::Sequential_tag>(
    aware, psx::parameters::neighbor_radius(0.2).shape_aware(true).normal_map(aware.normal_map()));
  // Plain MLS fits one plane through both layers: points end about halfway.
  CHECK(worst_offset(plain) > 0.4 * gap);
  CHECK(worst_offset(aware) <= 0.1 * gap);
}

TEST_CASE("Charts: the lift inverts the coordinates and transition maps agree on the overlap", "[mls]")
{
  const std::vector<Point> samples = fibonacci_sphere(4000);
  const psx::Mls_surface<Kernel> surface(samples);
  const auto chart_i = surface.chart(100);
  // φ_i(φ_i^-1(u, v)) = (u, v), exactly up to rounding.
  for(const Point_2 uv : {Point_2(0., 0.), Point_2(0.05, -0.02), Point_2(-0.08, 0.07)}) {
    const Point_2 back = chart_i.coordinates(chart_i.point(uv));
    CHECK(std::hypot(back.x() - uv.x(), back.y() - uv.y()) < 1e-14);
  }
  // The chart's origin is the foot point q; its lift at 0 is the projection of the sample.
  CHECK(distance(chart_i.projection(), surface.project_sample(100).point) == 0.);
  // A neighbor's chart: the transition map lands where the other chart lifts to the same
  // surface point, up to the O(h^3) difference of the two local approximations.
  std::vector<psx::Neighbor> near;
  surface.search().k_nearest(100, 5, near);
  const auto chart_j = surface.chart(near.back().index);
  double worst = 0.;
  for(const Point_2 uv : {Point_2(0., 0.), Point_2(0.03, 0.01), Point_2(-0.02, 0.04)}) {
    const Point x = chart_i.point(uv);
    const Point_2 uv_j = psx::transition_map(chart_i, chart_j, uv);
    worst = std::max(worst, distance(chart_j.point(uv_j), x));
    CHECK(std::abs(radius_of(x) - 1.) < 1e-4); // h^3 = 1.8e-4 for 4,000 points
  }
  INFO("worst disagreement of the two charts " << worst);
  CHECK(worst < 1e-4);
  // A chart's transition map to itself is the identity.
  const Point_2 same = psx::transition_map(chart_i, chart_i, Point_2(0.02, 0.03));
  CHECK(std::hypot(same.x() - 0.02, same.y() - 0.03) < 1e-14);
}

TEST_CASE("Automatic radius: every point gets M neighbors with theta >= 0.1, and r is the smallest", "[mls]")
{
  const auto cube = psx::generate_cube(21); // 2,402 points, the grid nearest the 2,306 of §7.3.1
  const psx::Kd_tree_search<Kernel> search(cube.points);
  const std::vector<double> radii = psx::mls_support_radii<CGAL::Sequential_tag>(search, 30);
  const double r = *std::max_element(radii.begin(), radii.end());
  const auto count_weighted = [&](std::size_t i, double radius) {
    std::size_t count = 0;
    for(std::size_t j = 0; j < cube.size(); ++j)
      count += j != i && psx::internal::mls_weight(distance(cube.points[i], cube.points[j]), radius) >= 0.1 * (1. - 1e-12);
    return count;
  };
  std::size_t fewest = cube.size(), fewest_smaller = cube.size();
  for(std::size_t i = 0; i < cube.size(); i += 7) {
    fewest = std::min(fewest, count_weighted(i, radii[i]));
    fewest_smaller = std::min(fewest_smaller, count_weighted(i, 0.999 * radii[i]));
  }
  CHECK(fewest >= 30);
  CHECK(fewest_smaller < 30);
  INFO("global r = " << r << " (thesis, 2,306 points: 0.3)");
  CHECK(r > 0.25);
  CHECK(r < 0.35);
  // Per-point radii: each sample gets its own (at most the global one), and a query point the
  // radius of its nearest sample. The thesis's global radius is the largest (quantile 1).
  const psx::Mls_surface<Kernel> global(cube.points, psx::parameters::mls_radius_quantile(1.)),
    per_point(cube.points, psx::parameters::mls_per_point_radius(true));
  CHECK(global.radius() == r);
  CHECK(global.samples_beyond_radius().empty());
  for(std::size_t i = 0; i < cube.size(); i += 101)
    CHECK(per_point.radius(i) == radii[i]);
  const std::size_t face_center = std::size_t(std::min_element(radii.begin(), radii.end()) - radii.begin());
  CHECK(cube.labels[face_center] == psx::Feature_label::face);
  CHECK(radii[face_center] < r);
  const auto near_center = per_point.project(cube.points[face_center]);
  CHECK(near_center.chart.radius() == radii[face_center]);
}

TEST_CASE("The automatic radius is a quantile of the samples' radii, the samples above it keep their own",
          "[mls]")
{
  auto cube = psx::generate_cube(21);
  const psx::Kd_tree_search<Kernel> search(cube.points);
  const std::vector<double> radii = psx::mls_support_radii<CGAL::Sequential_tag>(search, 30);
  for(const double q : {0.5, 0.9, 0.99}) {
    const psx::Mls_surface<Kernel> surface(cube.points, psx::parameters::mls_radius_quantile(q));
    const double r = surface.radius();
    // The q-quantile: at least a fraction q of the radii are <= r, and fewer are < r.
    const auto at_most = std::size_t(std::count_if(radii.begin(), radii.end(), [&](double x) { return x <= r; }));
    const auto below = std::size_t(std::count_if(radii.begin(), radii.end(), [&](double x) { return x < r; }));
    CHECK(double(at_most) >= q * double(radii.size()));
    CHECK(double(below) < q * double(radii.size()));
    std::vector<std::size_t> beyond;
    for(std::size_t i = 0; i < radii.size(); ++i) {
      if(radii[i] > r)
        beyond.push_back(i);
      CHECK(surface.radius(i) == std::max(r, radii[i])); // every sample keeps its M neighbors
    }
    CHECK(surface.samples_beyond_radius() == beyond);
  }
  // The default is the 0.9 quantile; the thesis's rule, quantile 1, is the largest radius.
  const psx::Mls_surface<Kernel> by_default(cube.points), thesis(cube.points, psx::parameters::mls_radius_quantile(1.));
  CHECK(thesis.radius() == *std::max_element(radii.begin(), radii.end()));
  // With 0.9 on the grid cube: the face points' radius; the points near the edges (fewer
  // neighbors on one side) keep their larger own radius.
  const psx::Mls_surface<Kernel> robust(cube.points, psx::parameters::mls_radius_quantile(0.9));
  CHECK(by_default.radius() == robust.radius());
  CHECK(robust.radius() < thesis.radius());
  CHECK(!robust.samples_beyond_radius().empty());
  for(const std::size_t i : robust.samples_beyond_radius()) {
    std::array<double, 3> a{std::abs(cube.points[i].x()), std::abs(cube.points[i].y()), std::abs(cube.points[i].z())};
    std::sort(a.begin(), a.end());
    CHECK(0.5 - a[1] < robust.radius()); // distance to the nearest edge
  }
  Point_set points = to_point_set(cube.points);
  const auto summary = psx::mls_project_point_set<CGAL::Sequential_tag>(points, psx::parameters::mls_radius_quantile(0.9));
  CHECK(summary.radius == robust.radius());
  CHECK(summary.own_radius == robust.samples_beyond_radius().size());
  CHECK(summary.too_few_neighbors == 0);
  // A parameter out of (0, 1] is refused, naming it.
  for(const double bad : {0., -0.5, 1.5, std::nan("")})
    CHECK_THROWS_WITH(psx::Mls_surface<Kernel>(cube.points, psx::parameters::mls_radius_quantile(bad)),
                      Catch::Contains("mls_radius_quantile"));
}

TEST_CASE("One percent of outliers leave the 0.9-quantile radius of a cube as it was, the thesis's rule grows 2.5x",
          "[mls]")
{
  auto cube = psx::generate_cube(21);
  std::vector<Point> with_outliers = cube.points;
  for(const Point& p : psx::uniform_outliers(cube.points, cube.size() / 100, 3)) // 24, in the cube's box
    with_outliers.push_back(p);
  const auto robust = psx::parameters::mls_radius_quantile(0.9);
  const psx::Mls_surface<Kernel> clean(cube.points, robust), dirty(with_outliers, robust);
  CHECK(dirty.radius() <= 1.15 * clean.radius()); // the floor; measured 1.0
  const auto thesis = psx::parameters::mls_radius_quantile(1.);
  const psx::Mls_surface<Kernel> clean_thesis(cube.points, thesis), dirty_thesis(with_outliers, thesis);
  CHECK(dirty_thesis.radius() > 2. * clean_thesis.radius()); // measured 2.51x
  // The outliers are reported: beyond the radius, with their own.
  const auto& beyond = dirty.samples_beyond_radius();
  const auto outliers_beyond = std::count_if(beyond.begin(), beyond.end(), [&](std::size_t i) { return i >= cube.size(); });
  CHECK(outliers_beyond >= 12); // measured 16 of 24; the others lie within r of a face
}

TEST_CASE("Per-point radii smooth a noisy sphere too", "[mls]")
{
  auto sphere = psx::generate_sphere(20000, 1., 12);
  psx::add_gaussian_noise(sphere, 0.3, psx::Noise_direction::along_normal, 12);
  Point_set points = to_point_set(sphere.points);
  double before = 0.;
  for(const Point& p : sphere.points)
    before += std::pow(radius_of(p) - 1., 2);
  const auto summary = psx::mls_project_point_set<CGAL::Parallel_tag>(points, psx::parameters::mls_per_point_radius(true));
  double after = 0.;
  for(const Point& p : points.points())
    after += std::pow(radius_of(p) - 1., 2);
  INFO("RMS before " << std::sqrt(before / 20000.) << ", after " << std::sqrt(after / 20000.));
  CHECK(summary.not_converged == 0);
  CHECK(after * 2. < before);
}

TEST_CASE("mls_project_point_set equals the surface's projections, in parallel too", "[mls]")
{
  const auto torus = psx::generate_torus(3000, 1., 0.4, 9);
  Point_set sequential = to_point_set(torus.points), parallel = to_point_set(torus.points);
  const psx::Mls_surface<Kernel> surface(torus.points);
  const auto a = psx::mls_project_point_set<CGAL::Sequential_tag>(sequential);
  const auto b = psx::mls_project_point_set<CGAL::Parallel_tag>(parallel);
  CHECK(a.radius == surface.radius());
  CHECK(a.mean_displacement == b.mean_displacement);
  for(std::size_t i = 0; i < torus.size(); i += 11) {
    const Point expected = surface.project_sample(i).point;
    CHECK(sequential.point(Point_set::Index(i)) == expected);
    CHECK(parallel.point(Point_set::Index(i)) == expected);
  }
}

TEST_CASE("MLS reach: the samples within it, with the set's radius and noise level given, project a point the same",
          "[mls]")
{
  // What a tiled run relies on. A noisy torus with a few points pushed off it (their foot
  // points drift, so step one re-queries): each point's projection computed on the samples
  // within its reach alone, given the whole set's automatic radius and noise level, is the
  // whole set's, bit for bit, with the adaptive radius and without.
  auto torus = psx::generate_torus(2500, 1., 0.4, 13);
  psx::add_gaussian_noise(torus, 0.2, psx::Noise_direction::along_normal, 13);
  for(std::size_t i = 0; i < torus.size(); i += 97)
    torus.points[i] = torus.points[i] + 0.08 * torus.normals[i];
  for(const bool adaptive : {true, false}) {
    INFO("adaptive " << adaptive);
    const psx::Mls_surface<Kernel> surface(torus.points, psx::parameters::mls_adaptive_radius(adaptive));
    Point_set whole = to_point_set(torus.points);
    auto reach = whole.add_property_map<double>("reach", -1.).first;
    psx::mls_project_point_set<CGAL::Parallel_tag>(
      whole, psx::parameters::mls_adaptive_radius(adaptive).neighborhood_reach_map(reach));
    double farthest = 0.;
    for(std::size_t i = 0; i < torus.size(); i += 23) {
      const auto item = Point_set::Index(std::uint32_t(i));
      REQUIRE(std::isfinite(reach[item]));
      REQUIRE(reach[item] >= surface.radius(i));
      farthest = std::max(farthest, reach[item] / surface.radius(i));
      std::vector<Point> ball;
      std::size_t at = 0;
      for(std::size_t j = 0; j < torus.size(); ++j)
        if(distance(torus.points[i], torus.points[j]) <= reach[item] * (1. + 1e-12)) {
          if(j == i)
            at = ball.size();
          ball.push_back(torus.points[j]);
        }
      Point_set part = to_point_set(ball);
      if(adaptive)
        psx::mls_project_point_set<CGAL::Sequential_tag>(
          part, psx::parameters::mls_automatic_radius(surface.radius()).mls_noise_level(surface.noise_level()));
      else
        psx::mls_project_point_set<CGAL::Sequential_tag>(
          part, psx::parameters::mls_automatic_radius(surface.radius()).mls_adaptive_radius(false));
      REQUIRE(part.point(Point_set::Index(std::uint32_t(at))) == whole.point(item));
    }
    // The pushed points' foot points drift: some reach beyond the largest radius tried.
    CHECK(farthest > (adaptive ? psx::defaults::mls_adaptive_radius_factors.back() : 1.));
  }
  // Fewer samples than mls_min_neighbors + 1: the radius would change with any sample added.
  Point_set few = to_point_set(std::vector<Point>(torus.points.begin(), torus.points.begin() + 20));
  auto few_reach = few.add_property_map<double>("reach", -1.).first;
  psx::mls_project_point_set<CGAL::Sequential_tag>(few, psx::parameters::neighborhood_reach_map(few_reach));
  for(const auto item : few)
    REQUIRE(few_reach[item] == std::numeric_limits<double>::infinity());
  // The given quantities are checked, naming them; the points stay.
  Point_set bad = to_point_set(torus.points);
  for(const double r : {0., -1., std::numeric_limits<double>::quiet_NaN()})
    REQUIRE_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(bad, psx::parameters::mls_automatic_radius(r)),
                        Contains("mls_automatic_radius"));
  REQUIRE_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(
                        bad, psx::parameters::neighbor_radius(0.1).mls_automatic_radius(0.1)),
                      Contains("mls_automatic_radius"));
  REQUIRE_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(
                        bad, psx::parameters::mls_adaptive_radius(false).mls_noise_level(0.01)),
                      Contains("mls_noise_level"));
  REQUIRE_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(bad, psx::parameters::mls_noise_level(-1.)),
                      Contains("mls_noise_level"));
  for(std::size_t i = 0; i < torus.size(); ++i)
    REQUIRE(bad.point(Point_set::Index(std::uint32_t(i))) == torus.points[i]);
}

TEST_CASE("MLS writes the polynomial normals, oriented like the input normals", "[mls]")
{
  auto sphere = psx::generate_sphere(3000, 1., 4);
  Point_set points = to_point_set(sphere.points, sphere.normals);
  auto projected_normals = points.add_property_map<Vector>("mls_normal", Vector(0, 0, 0)).first;
  psx::mls_project_point_set<CGAL::Sequential_tag>(
    points, psx::parameters::normal_map(points.normal_map()).mls_projected_normal_map(projected_normals));
  double worst = 0., total = 0.;
  for(auto index : points) {
    const Vector exact = (points.point(index) - CGAL::ORIGIN) / radius_of(points.point(index));
    const double angle = std::acos(std::min(1., projected_normals[index] * exact));
    worst = std::max(worst, angle);
    total += angle;
  }
  INFO("worst " << worst << " rad, mean " << total / double(points.size()));
  CHECK(worst < 5e-3); // O(h^2), h = 0.065
  CHECK(total / double(points.size()) < 1e-3);
}

TEST_CASE("MLS degenerate input: too few neighbors, lines, duplicates", "[mls]")
{
  SECTION("an isolated point stays in place and is reported")
  {
    std::vector<Point> points = fibonacci_sphere(500);
    points.emplace_back(10., 10., 10.);
    Point_set set = to_point_set(points);
    const auto summary = psx::mls_project_point_set<CGAL::Sequential_tag>(set, psx::parameters::neighbor_radius(0.4));
    CHECK(summary.too_few_neighbors == 1);
    CHECK(set.point(Point_set::Index(500)) == Point(10., 10., 10.));
  }
  SECTION("collinear points cannot define a plane")
  {
    std::vector<Point> line;
    for(int i = 0; i < 50; ++i)
      line.emplace_back(0.01 * i, 0., 0.);
    const psx::Mls_surface<Kernel> surface(line, psx::parameters::neighbor_radius(0.1));
    const auto projection = surface.project(Point(0.2, 0.01, 0.));
    CHECK(projection.status == psx::Mls_status::too_few_neighbors);
    CHECK(projection.point == Point(0.2, 0.01, 0.));
  }
  SECTION("all points equal: the automatic radius is 0 and nothing moves")
  {
    Point_set set = to_point_set(std::vector<Point>(40, Point(1., 2., 3.)));
    const auto summary = psx::mls_project_point_set<CGAL::Sequential_tag>(set);
    CHECK(summary.too_few_neighbors == 40);
    CHECK(summary.radius == 0.);
  }
  SECTION("duplicated samples project like the set without duplicates, at degree 2 or lower")
  {
    std::vector<Point> points = fibonacci_sphere(2000);
    std::vector<Point> doubled = points;
    doubled.insert(doubled.end(), points.begin(), points.end());
    const psx::Mls_surface<Kernel> single(points, psx::parameters::neighbor_radius(0.25));
    const psx::Mls_surface<Kernel> twice(doubled, psx::parameters::neighbor_radius(0.25));
    const Point query(0.3, 0.4, 0.9);
    CHECK(distance(single.project(query).point, twice.project(query).point) < 1e-12);
  }
  SECTION("planar input fits exactly at degree 4")
  {
    std::vector<Point> grid;
    for(int i = 0; i < 15; ++i)
      for(int j = 0; j < 15; ++j)
        grid.emplace_back(0.1 * i, 0.1 * j, 1.);
    const psx::Mls_surface<Kernel> surface(grid, psx::parameters::neighbor_radius(0.5).degree_fitting(4));
    const auto projection = surface.project(Point(0.7, 0.7, 1.2));
    CHECK(projection.chart.degree() == 4);
    CHECK(distance(projection.point, Point(0.7, 0.7, 1.)) < 1e-12);
  }
  SECTION("too few samples for the degree: it is lowered")
  {
    std::vector<Point> few{{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0.1, 0.1, 0.01}};
    const psx::Mls_surface<Kernel> surface(few, psx::parameters::neighbor_radius(1.).degree_fitting(2));
    const auto projection = surface.project(Point(0.05, 0.05, 0.1));
    CHECK(projection.status == psx::Mls_status::converged);
    CHECK(projection.chart.degree() == 1); // 4 points: 3 unknowns of degree 1 fit, 6 of degree 2 not
  }
}

TEST_CASE("MLS rejects bad parameters and leaves the points untouched", "[mls]")
{
  const std::vector<Point> sphere = fibonacci_sphere(300);
  Point_set set = to_point_set(sphere);
  const auto untouched = [&] {
    for(std::size_t i = 0; i < sphere.size(); ++i)
      if(set.point(Point_set::Index(i)) != sphere[i])
        return false;
    return true;
  };
  namespace np = psx::parameters;
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::neighbor_radius(0.)),
                    Contains("`neighbor_radius`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::neighbor_radius(-1.)),
                    Contains("`neighbor_radius`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::degree_fitting(5)),
                    Contains("`degree_fitting`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::mls_min_neighbors(0)),
                    Contains("`mls_min_neighbors`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::mls_tolerance(0.)),
                    Contains("`mls_tolerance`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::number_of_iterations(0)),
                    Contains("`number_of_iterations`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::shape_aware(true)),
                    Contains("`normal_map`"));
  CHECK_THROWS_WITH(psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::sigmoid_a(1.).shape_aware(true)),
                    Contains("`sigmoid_a`"));
  CHECK_THROWS_WITH(
    psx::mls_project_point_set<CGAL::Sequential_tag>(set, np::neighbor_radius(0.2).mls_per_point_radius(true)),
    Contains("`mls_per_point_radius`"));
  CHECK(untouched());
  // Cancelling through the callback leaves the points untouched too.
  const auto summary = psx::mls_project_point_set<CGAL::Parallel_tag>(set, np::callback([](double) { return false; }));
  CHECK_FALSE(summary.completed);
  CHECK(untouched());
}

TEST_CASE("Chart accessors: the frame of a sphere's chart, its degree, radius and normals", "[mls]")
{
  const std::vector<Point> samples = fibonacci_sphere(4000);
  // r = 0.25: about 60 samples weigh in, enough for the 10 coefficients of a cubic.
  const psx::Mls_surface<Kernel> surface(samples, psx::parameters::neighbor_radius(0.25).degree_fitting(3));
  const auto chart = surface.chart(1234);
  const Vector radial = chart.origin() - CGAL::ORIGIN;
  const Vector a = chart.plane_normal(), e1 = chart.first_axis(), e2 = chart.second_axis();
  // An orthonormal, right-handed frame (e2 = a x e1) whose normal is radial: on the unit sphere
  // the local plane's normal tilts by O(h) at most, h the spacing 0.056.
  CHECK(std::abs(a.squared_length() - 1.) < 1e-12);
  CHECK(std::abs(e1.squared_length() - 1.) < 1e-12);
  CHECK(std::abs(a * e1) < 1e-12);
  CHECK(std::sqrt((CGAL::cross_product(a, e1) - e2).squared_length()) < 1e-12);
  CHECK(std::abs(std::abs(a * radial) / std::sqrt(radial.squared_length()) - 1.) < 1e-3);
  CHECK(chart.degree() == 3u);
  CHECK(chart.radius() == 0.25);
  // The origin q is the foot point, within the plane's offset of the sphere; the graph's normal at
  // the chart's own projection is the sphere's there, to the fit's O(h^3).
  CHECK(std::abs(radius_of(chart.origin()) - 1.) < 0.01);
  const Point on_surface = chart.projection();
  const Vector n = chart.normal(chart.coordinates(on_surface));
  const Vector outward = (on_surface - CGAL::ORIGIN) / radius_of(on_surface);
  CHECK(std::sqrt((n - (n * outward > 0. ? outward : -outward)).squared_length()) < 1e-3);
  CHECK(std::abs(radius_of(on_surface) - 1.) < 1e-4);
  // The height over H at (0, 0) is the lift's offset from q along a.
  CHECK(std::abs(chart.height(Point_2(0., 0.)) - (on_surface - chart.origin()) * a) < 1e-14);
}

TEST_CASE("Shape-aware project(x, n): the query's normal picks the sheet it lands on", "[mls]")
{
  // Two parallel planes 0.05 apart whose normals point away from each other (a thin plate, -z
  // below, +z above): a query between them goes to the sheet whose normals agree with its own;
  // plain MLS lands between the sheets.
  const double gap = 0.05;
  const auto planes = psx::generate_parallel_planes(20, gap);
  const Point_set set = to_point_set(planes.points, planes.normals);
  const auto np = psx::parameters::neighbor_radius(0.2).normal_map(set.normal_map());
  const psx::Mls_surface<Kernel> aware(set, np.shape_aware(true)), plain(set, np);
  const Point query(0.5, 0.5, 0.3 * gap);
  const Vector up(0., 0., 1.);
  REQUIRE(planes.normals.front() == -up);
  const auto to_lower = aware.project(query, -up), to_upper = aware.project(query, up);
  REQUIRE(to_lower.status == psx::Mls_status::converged);
  REQUIRE(to_upper.status == psx::Mls_status::converged);
  CHECK(std::abs(to_lower.point.z() - 0.) < 0.05 * gap);
  CHECK(std::abs(to_upper.point.z() - gap) < 0.05 * gap);
  const double merged = plain.project(query).point.z();
  CHECK(merged > 0.2 * gap);
  CHECK(merged < 0.8 * gap);
  // A zero normal cannot weigh anything: refused as data.
  CHECK_THROWS_AS(aware.project(query, Vector(0., 0., 0.)), psx::Invalid_input_data);
}
