// Tests of the directional density weights and the operators they correct (thesis ch. 6).
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/pca_estimate_normals.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Offsets = std::vector<std::array<double, 3>>;

namespace {

constexpr double pi = 3.14159265358979323846;
const psx::Density_weight all_kinds[] = {psx::Density_weight::cov, psx::Density_weight::arc, psx::Density_weight::rbf};

Offsets regular_polygon(std::size_t k, double radius = 1., double phase = 0.3)
{
  Offsets offsets;
  for(std::size_t j = 0; j < k; ++j) {
    const double a = phase + 2. * pi * double(j) / double(k);
    offsets.push_back({radius * std::cos(a), radius * std::sin(a), 0.});
  }
  return offsets;
}

std::vector<double> weights(const Offsets& offsets, psx::Density_weight kind,
                            psx::Rbf_orientation orientation = psx::Rbf_orientation::reciprocal)
{
  return psx::directional_density_weights(offsets, psx::parameters::density_weight(kind).density_rbf_orientation(orientation));
}

double angle_between(const std::array<double, 3>& a, const Kernel::Vector_3& b)
{
  const double d = std::abs(a[0] * b.x() + a[1] * b.y() + a[2] * b.z()) /
                   std::sqrt((a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * b.squared_length());
  return std::acos(std::min(1., d));
}

} // namespace

TEST_CASE("every weight is 1 on regular k-gons, k = 3..20, to 1e-14", "[density]")
{
  // Exact answer 1 (the point is the k-gon's center); the closed forms reach it up to rounding:
  // at most 2.2e-15 measured, so 1e-14 leaves room for other compilers.
  for(std::size_t k = 3; k <= 20; ++k)
    for(psx::Density_weight kind : all_kinds)
      for(double radius : {1e-3, 1., 1e3}) {
        const std::vector<double> w = weights(regular_polygon(k, radius), kind);
        REQUIRE(w.size() == k);
        for(double x : w)
          REQUIRE(std::abs(x - 1.) < 1e-14);
        const std::vector<double> pu = psx::directional_density_weights(
          regular_polygon(k, radius),
          psx::parameters::density_weight(kind).density_weight_normalization(psx::Weight_normalization::partition_of_unity));
        double sum = 0.;
        for(double x : pu)
          sum += x;
        REQUIRE(sum == Approx(1.).epsilon(1e-14));
      }
}

TEST_CASE("weights are invariant under rotation, translation of the frame and uniform scaling", "[density]")
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1., 1.);
  Offsets flat;
  for(int j = 0; j < 11; ++j)
    flat.push_back({u(rng), 0.5 * u(rng), 0.01 * u(rng)});
  // Rotation about a generic axis, then scale by 7.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Offsets moved;
  for(const auto& p : flat) {
    const std::array<double, 3> r{c * p[0] - s * p[2], p[1], s * p[0] + c * p[2]};
    moved.push_back({7. * (c * r[0] - s * r[1]), 7. * (s * r[0] + c * r[1]), 7. * r[2]});
  }
  for(psx::Density_weight kind : all_kinds) {
    const std::vector<double> a = weights(flat, kind), b = weights(moved, kind);
    REQUIRE(a.size() == b.size());
    for(std::size_t j = 0; j < a.size(); ++j)
      REQUIRE(a[j] == Approx(b[j]).epsilon(1e-9));
  }
}

TEST_CASE("arc and reciprocal RBF weights grow toward sparse directions, printed RBF toward dense ones",
          "[density]")
{
  // Eight neighbors crowded in a quarter circle, one alone opposite them.
  Offsets offsets;
  for(int j = 0; j < 8; ++j)
    offsets.push_back({std::cos(0.1 * j), std::sin(0.1 * j), 0.});
  offsets.push_back({-1., -0.2, 0.});
  const std::size_t lone = 8, crowded = 4;
  for(psx::Density_weight kind : {psx::Density_weight::arc, psx::Density_weight::rbf}) {
    const std::vector<double> w = weights(offsets, kind);
    CHECK(w[lone] > 2. * w[crowded]);
  }
  const std::vector<double> printed = weights(offsets, psx::Density_weight::rbf, psx::Rbf_orientation::as_printed);
  CHECK(printed[lone] < printed[crowded]);
  // Arc: the lone neighbor gets the two long arcs, and Σ δ^Arc = 2π makes the mean 1.
  const std::vector<double> arc = weights(offsets, psx::Density_weight::arc);
  double sum = 0.;
  for(double x : arc)
    sum += x;
  CHECK(sum == Approx(9.).epsilon(1e-12));
}

TEST_CASE("degenerate neighborhoods give documented, finite weights", "[density][degenerate]")
{
  for(psx::Density_weight kind : all_kinds) {
    CHECK(weights({}, kind).empty());
    CHECK(weights({{1., 0., 0.}}, kind) == std::vector<double>{1.});              // one neighbor
    CHECK(weights({{1., 0., 0.}, {2., 0., 0.}, {-1., 0., 0.}}, kind) ==
          std::vector<double>(3, 1.));                                             // collinear
    // A neighbor straight above the point, another at the point: finite weights.
    const std::vector<double> w = weights({{0., 0., 1.}, {0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}, {-1., 0.1, 0.}}, kind);
    for(double x : w)
      CHECK(std::isfinite(x));
  }
  CHECK(psx::tangent_frame({{1., 0., 0.}}).degenerate);
  CHECK(!psx::tangent_frame(regular_polygon(5)).degenerate);
}

TEST_CASE("uniform weighted PCA normals equal CGAL's pca_estimate_normals on the same neighborhoods",
          "[density][normals]")
{
  auto sphere = psx::generate_sphere(3000, 1., 5);
  psx::add_gaussian_noise(sphere, 0.5, psx::Noise_direction::random, 5);
  CGAL::Point_set_3<Point> point_set;
  point_set.add_normal_map();
  for(const Point& p : sphere.points)
    point_set.insert(p);
  const unsigned int k = 12;
  CGAL::pca_estimate_normals<CGAL::Sequential_tag>(point_set, k, CGAL::parameters::normal_map(point_set.normal_map()));

  const psx::Kd_tree_search<Kernel> search(sphere.points);
  const auto uniform = psx::compute_directional_density_weights<CGAL::Sequential_tag>(
    search, psx::parameters::density_weight(psx::Density_weight::uniform).neighborhood(psx::Neighborhood::k_nearest(k)));
  const auto normals = psx::estimate_weighted_pca_normals<CGAL::Sequential_tag>(search, uniform);
  double worst = 0.;
  std::size_t i = 0;
  for(auto item : point_set)
    worst = std::max(worst, angle_between(normals[i++], point_set.normal(item)));
  CHECK(worst < 1e-6);
}

// Fibonacci-spiral points on a sphere: nearly hexagonal neighborhoods.
std::vector<Point> fibonacci_sphere(std::size_t count, double radius)
{
  std::vector<Point> points;
  const double golden = pi * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < count; ++i) {
    const double z = 1. - (2. * double(i) + 1.) / double(count), r = std::sqrt(1. - z * z);
    points.emplace_back(radius * r * std::cos(golden * double(i)), radius * r * std::sin(golden * double(i)), radius * z);
  }
  return points;
}

TEST_CASE("shape operator curvatures of a sphere are in 1/length, whatever the sampling density",
          "[density][curvature]")
{
  const double radius = 2.;
  for(std::size_t count : {2000u, 8000u})
    for(bool random_sampling : {true, false}) {
      const std::vector<Point> points =
        random_sampling ? psx::generate_sphere(count, radius, 9).points : fibonacci_sphere(count, radius);
      const psx::Kd_tree_search<Kernel> search(points);
      std::vector<std::array<double, 3>> normals;
      for(const Point& p : points)
        normals.push_back({p.x() / radius, p.y() / radius, p.z() / radius});
      for(psx::Density_weight kind : {psx::Density_weight::uniform, psx::Density_weight::rbf}) {
        const auto w = psx::compute_directional_density_weights<CGAL::Parallel_tag>(search, psx::parameters::density_weight(kind));
        const auto curvatures = psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, w, normals);
        double mean_k1 = 0., worst_mean_curvature = 0.;
        for(const auto& c : curvatures) {
          REQUIRE(c.k1 >= c.k2);
          // κ_ij = 1/R exactly on a sphere and Σ ω = 2π, so κ1 + κ2 = 2 (m1 + m2) = 2/R exactly.
          worst_mean_curvature = std::max(worst_mean_curvature, std::abs((c.k1 + c.k2) / 2. - 1. / radius));
          mean_k1 += c.k1 / double(curvatures.size());
        }
        CHECK(worst_mean_curvature < 1e-9);
        // κ1 - κ2 = 4 (m1 - m2) measures how unevenly the neighbors' directions cover the circle:
        // measured κ1 = 1.2/R to 1.55/R here (Taubin's estimator overstates κ1 on irregular
        // neighborhoods; the weights change it little). The exact case is the next test.
        CHECK(mean_k1 >= 1. / radius);
        CHECK(mean_k1 < 1.6 / radius);
      }
    }
}

TEST_CASE("the shape operator of a regular ring of neighbors on a sphere gives 1/R exactly", "[density][curvature]")
{
  // p_i at the north pole of a sphere of radius R, k neighbors on a circle of latitude.
  const double radius = 3., polar = 0.2;
  for(std::size_t k = 4; k <= 16; k += 4) {
    Offsets offsets;
    for(std::size_t j = 0; j < k; ++j) {
      const double a = 0.1 + 2. * pi * double(j) / double(k);
      offsets.push_back({radius * std::sin(polar) * std::cos(a), radius * std::sin(polar) * std::sin(a),
                         radius * (std::cos(polar) - 1.)});
    }
    const std::vector<double> sigma(k, 1.);
    const psx::Principal_curvatures c = psx::internal::shape_operator_curvatures(
      {0., 0., 1.}, k, [&](std::size_t j) { return offsets[j]; }, sigma.data(), psx::Omega_normalization::sum_two_pi);
    CHECK(c.k1 == Approx(1. / radius).epsilon(1e-12));
    CHECK(c.k2 == Approx(1. / radius).epsilon(1e-12));
    // The inward normal flips the sign.
    const psx::Principal_curvatures flipped = psx::internal::shape_operator_curvatures(
      {0., 0., -1.}, k, [&](std::size_t j) { return offsets[j]; }, sigma.data(), psx::Omega_normalization::sum_two_pi);
    CHECK(flipped.k1 == Approx(-1. / radius).epsilon(1e-12));
  }
  // On a cylinder of radius R (axis y), eight neighbors at tangent distance s in evenly spaced
  // directions: κ1 = 1/R across the axis, κ2 = 0 along it, up to O(s/R). Eight, not four:
  // Taubin's κ1 = 3 m1 - m2 needs the directions' fourth moments to be those of the circle,
  // which four directions at right angles miss (they give 1.5/R and -0.5/R).
  const double r = 2., s = 0.01;
  Offsets ring;
  for(int j = 0; j < 8; ++j) {
    const double u = s * std::cos(0.3 + pi * j / 4.), v = s * std::sin(0.3 + pi * j / 4.);
    ring.push_back({r * std::sin(u / r), v, r * (std::cos(u / r) - 1.)});
  }
  const std::vector<double> sigma(8, 1.);
  const psx::Principal_curvatures c = psx::internal::shape_operator_curvatures(
    {0., 0., 1.}, 8, [&](std::size_t j) { return ring[j]; }, sigma.data(), psx::Omega_normalization::sum_two_pi);
  CHECK(c.k1 == Approx(1. / r).epsilon(1e-3));
  CHECK(std::abs(c.k2) < 1e-3 / r);
  CHECK(std::abs(c.d1[0]) == Approx(1.).epsilon(1e-6));
  CHECK(std::abs(c.d2[1]) == Approx(1.).epsilon(1e-6));
}

// A shape with its analytic principal curvatures (κ1 >= κ2, positive where the surface bends
// away from the outward normal) and the points away from its boundary.
struct Curved_sample
{
  std::string name;
  psx::Synthetic_point_set<Kernel> set;
  std::vector<std::array<double, 2>> curvatures;
  std::vector<bool> measured;
};

std::vector<Curved_sample> curved_samples()
{
  std::vector<Curved_sample> samples;
  auto add = [&](const std::string& name, const psx::Synthetic_point_set<Kernel>& set, auto truth, auto inside) {
    for(const bool thinned : {false, true}) {
      Curved_sample sample{name + (thinned ? ", thinned" : ""), thinned ? psx::thin_along_x(set, 5) : set, {}, {}};
      for(const Point& p : sample.set.points) {
        sample.curvatures.push_back(truth(p));
        sample.measured.push_back(inside(p));
      }
      samples.push_back(std::move(sample));
    }
  };
  add("sphere R = 1", psx::generate_sphere(6000, 1., 3), [](const Point&) { return std::array<double, 2>{1., 1.}; },
      [](const Point&) { return true; });
  const double spacing = 2. * pi / 100.; // square cells on the circles of 100 points
  add("cylinder r = 1", psx::generate_cylinder(60, 100, spacing, 1.), [](const Point&) { return std::array<double, 2>{1., 0.}; },
      [=](const Point& p) { return p.z() > 3. * spacing && p.z() < 56. * spacing; });
  const double R = 1., r = 0.4;
  add("torus R = 1, r = 0.4", psx::generate_torus(12000, R, r, 3),
      [=](const Point& p) {
        const double cos_v = (std::hypot(p.x(), p.y()) - R) / r;
        const double across = 1. / r, along = cos_v / (R + r * cos_v);
        return std::array<double, 2>{std::max(across, along), std::min(across, along)};
      },
      [](const Point&) { return true; });
  return samples;
}

// Mean |κ1 - true| and |κ2 - true| over the measured points, in % of the larger true |κ|.
std::array<double, 2> mean_errors(const Curved_sample& sample, const std::vector<psx::Principal_curvatures>& estimate)
{
  std::array<double, 2> sum{0., 0.};
  std::size_t count = 0;
  for(std::size_t i = 0; i < sample.set.size(); ++i) {
    if(!sample.measured[i])
      continue;
    const auto& truth = sample.curvatures[i];
    const double scale = std::max(std::abs(truth[0]), std::abs(truth[1]));
    sum[0] += 100. * std::abs(estimate[i].k1 - truth[0]) / scale; // NaN fails every comparison below
    sum[1] += 100. * std::abs(estimate[i].k2 - truth[1]) / scale;
    ++count;
  }
  return {sum[0] / double(count), sum[1] / double(count)};
}

TEST_CASE("the fit of the second fundamental form gives 1/R exactly on a randomly sampled sphere",
          "[density][curvature]")
{
  const double radius = 2.;
  const auto sphere = psx::generate_sphere(5000, radius, 11);
  const psx::Kd_tree_search<Kernel> search(sphere.points);
  std::vector<std::array<double, 3>> normals, inward;
  for(const auto& n : sphere.normals) {
    normals.push_back({n.x(), n.y(), n.z()});
    inward.push_back({-n.x(), -n.y(), -n.z()});
  }
  for(psx::Density_weight kind : {psx::Density_weight::uniform, psx::Density_weight::rbf}) {
    const auto w = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
      search, psx::parameters::density_weight(kind).neighborhood(psx::Neighborhood::relaxed_k_nearest(12)));
    for(psx::Curvature_fit fit : {psx::Curvature_fit::noise_tolerant, psx::Curvature_fit::through_point}) {
      // Every chord of a sphere gives h / |e|² = -1/(2R): the rows are exact, so is II, up to
      // the rounding of the 6 x 6 solve.
      const auto outward = psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, w, normals, fit);
      const auto flipped = psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, w, inward, fit);
      double worst = 0., worst_flipped = 0.;
      for(std::size_t i = 0; i < outward.size(); ++i) {
        worst = std::max({worst, std::abs(outward[i].k1 - 1. / radius), std::abs(outward[i].k2 - 1. / radius)});
        worst_flipped = std::max(worst_flipped, std::abs(flipped[i].k1 + 1. / radius));
      }
      CHECK(worst < 1e-9);
      CHECK(worst_flipped < 1e-9);
      // The frame normal (PCA of the neighborhood, sign arbitrary): the tilt term absorbs its
      // error; measured 0.011 % mean, so 0.1 %.
      const auto unsigned_normals = psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, w, {}, fit);
      double mean_abs = 0.;
      for(const auto& c : unsigned_normals)
        mean_abs += std::abs(std::abs(c.k1) - 1. / radius) / double(unsigned_normals.size());
      CHECK(mean_abs < 1e-3 / radius);
    }
  }
}

TEST_CASE("the fit of II is at least as accurate as CGAL's Monge jet fit on random and thinned samples",
          "[density][curvature]")
{
  // The floors of the curvature issue: mean error <= 1.5x Monge's on the same neighborhoods and
  // normals, and <= 1 % of the largest curvature with exact normals. Measured worst: 0.97 %
  // (κ2 of the thinned torus, noise_tolerant), Monge 1.09 % there.
  for(const Curved_sample& sample : curved_samples()) {
    INFO(sample.name);
    const psx::Kd_tree_search<Kernel> search(sample.set.points);
    const auto w = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
      search, psx::parameters::density_weight(psx::Density_weight::uniform).neighborhood(psx::Neighborhood::relaxed_k_nearest(12)));
    std::vector<std::array<double, 3>> exact, pca;
    for(std::size_t i = 0; i < sample.set.size(); ++i) {
      const auto& n = sample.set.normals[i];
      exact.push_back({n.x(), n.y(), n.z()});
      const auto& f = w.frames[i].normal; // the PCA normal of the neighborhood, turned outward
      const double side = f[0] * n.x() + f[1] * n.y() + f[2] * n.z() < 0. ? -1. : 1.;
      pca.push_back({side * f[0], side * f[1], side * f[2]});
    }
    for(const bool with_exact : {true, false}) {
      INFO((with_exact ? "exact normals" : "PCA normals"));
      const auto& normals = with_exact ? exact : pca;
      const auto monge = mean_errors(sample, psx::estimate_monge_principal_curvatures<CGAL::Parallel_tag>(search, w, normals));
      for(psx::Curvature_fit fit : {psx::Curvature_fit::noise_tolerant, psx::Curvature_fit::through_point}) {
        INFO("fit " << int(fit));
        const auto ours = mean_errors(sample, psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, w, normals, fit));
        for(int c = 0; c < 2; ++c) {
          INFO("kappa" << c + 1 << ": ours " << ours[c] << " %, Monge " << monge[c] << " %");
          // Monge's error is 0.05 % or more on every sample (the cylinder's κ2): a floor of
          // 0.02 % keeps the ratio meaningful where both are nearly exact.
          CHECK(ours[c] <= 1.5 * std::max(monge[c], 0.02));
          if(with_exact)
            CHECK(ours[c] <= 1.);
        }
      }
    }
  }
}

TEST_CASE("Monge curvatures on the weights' neighborhoods are CGAL's Monge_via_jet_fitting, signed as Taubin's",
          "[density][curvature]")
{
  const auto torus = psx::generate_torus(3000, 1., 0.4, 8);
  const psx::Kd_tree_search<Kernel> search(torus.points);
  const auto w = psx::compute_directional_density_weights<CGAL::Sequential_tag>(search);
  std::vector<std::array<double, 3>> normals;
  for(const auto& n : torus.normals)
    normals.push_back({n.x(), n.y(), n.z()});
  const auto sequential = psx::estimate_monge_principal_curvatures<CGAL::Sequential_tag>(search, w, normals);
  const auto parallel = psx::estimate_monge_principal_curvatures<CGAL::Parallel_tag>(search, w, normals);
  double mean_error = 0.;
  std::size_t nb_checked = 0;
  for(std::size_t i = 0; i < torus.size(); i += 97) {
    std::vector<Point> local{torus.points[i]};
    const auto neighbors = w.neighborhoods.neighbors(i);
    for(std::size_t j = 0; j < neighbors.size(); ++j)
      local.push_back(torus.points[neighbors.index(j)]);
    CGAL::Monge_via_jet_fitting<Kernel> fitting;
    auto monge = fitting(local.begin(), local.end(), 2, 2);
    monge.comply_wrt_given_normal(torus.normals[i]);
    CHECK(sequential[i].k1 == -monge.principal_curvatures(1));
    CHECK(sequential[i].k2 == -monge.principal_curvatures(0));
    CHECK(parallel[i].k1 == sequential[i].k1);
    // Across the tube, 1/r = 2.5, is the larger curvature everywhere on this torus; a jet fit
    // to 13 of its 3,000 points is off by up to 11 % (measured).
    CHECK(sequential[i].k1 == Approx(2.5).epsilon(0.2));
    mean_error += std::abs(sequential[i].k1 - 2.5) / 2.5;
    ++nb_checked;
  }
  CHECK(mean_error / double(nb_checked) < 0.05); // measured 2.7 %
  CHECK_THROWS_WITH(psx::estimate_monge_principal_curvatures<CGAL::Sequential_tag>(search, w, normals, 1),
                    Catch::Contains("degree"));
  CHECK_THROWS_WITH(psx::estimate_monge_principal_curvatures<CGAL::Sequential_tag>(search, w, {{0., 0., 1.}}),
                    Catch::Contains("normals"));
}

TEST_CASE("the fit of II on degenerate neighborhoods gives NaN, documented, and no crash", "[density][curvature][degenerate]")
{
  const std::vector<double> sigma(12, 1.);
  auto fit = [&](const Offsets& offsets, const std::array<double, 3>& normal, psx::Curvature_fit how) {
    return psx::internal::second_fundamental_form_fit(normal, offsets.size(), [&](std::size_t j) { return offsets[j]; },
                                                      sigma.data(), how);
  };
  for(psx::Curvature_fit how : {psx::Curvature_fit::noise_tolerant, psx::Curvature_fit::through_point}) {
    // Neighbors on one line through the point: the directions t are ±u, II(t, t) fixes one entry.
    Offsets line;
    for(int j = 1; j <= 12; ++j)
      line.push_back({0.1 * (j % 2 == 0 ? j : -j), 0., -0.001 * j * j});
    CHECK(std::isnan(fit(line, {0., 0., 1.}, how).k1));
    // Too few neighbors for the unknowns (4 < 5).
    const Offsets few{{0.1, 0., 0.}, {0., 0.1, 0.}, {-0.1, 0., 0.}, {0., -0.1, 0.}};
    CHECK(std::isnan(fit(few, {0., 0., 1.}, how).k2));
    // No normal.
    CHECK(std::isnan(fit(regular_polygon(12, 0.1), {0., 0., 0.}, how).k1));
    // Flat: zero curvature, on two rings (one ring at one distance cannot tell the point's
    // offset h0 from the mean curvature; the next check).
    Offsets rings = regular_polygon(6, 0.1);
    for(const auto& e : regular_polygon(6, 0.17, 0.5))
      rings.push_back(e);
    const auto flat = fit(rings, {0., 0., 1.}, how);
    CHECK(std::abs(flat.k1) < 1e-12);
    CHECK(std::abs(flat.k2) < 1e-12);
  }
  CHECK(std::isnan(fit(regular_polygon(12, 0.1), {0., 0., 1.}, psx::Curvature_fit::noise_tolerant).k1));
  CHECK(fit(regular_polygon(12, 0.1), {0., 0., 1.}, psx::Curvature_fit::through_point).k1 == Approx(0.).margin(1e-12));
  const std::vector<Point> points{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0)};
  const psx::Kd_tree_search<Kernel> search(points);
  const auto w = psx::compute_directional_density_weights<CGAL::Sequential_tag>(search);
  for(const auto& c : psx::fit_principal_curvatures<CGAL::Sequential_tag>(search, w))
    CHECK(std::isnan(c.k1)); // three neighbors each
  for(const auto& c : psx::estimate_monge_principal_curvatures<CGAL::Sequential_tag>(search, w))
    CHECK(std::isnan(c.k1)); // four points, fewer than the six coefficients of a quadric
}

TEST_CASE("the Laplacian vanishes inside a regular grid for every weight", "[density][laplacian]")
{
  std::vector<Point> grid;
  for(int x = 0; x < 12; ++x)
    for(int y = 0; y < 12; ++y)
      grid.emplace_back(0.1 * x, 0.1 * y, 0.);
  const psx::Kd_tree_search<Kernel> search(grid);
  for(psx::Density_weight kind : {psx::Density_weight::uniform, psx::Density_weight::cov, psx::Density_weight::arc,
                                  psx::Density_weight::rbf}) {
    // k = 8 relaxed: the four axis neighbors and the four diagonal ones, a symmetric ring.
    const auto w = psx::compute_directional_density_weights<CGAL::Sequential_tag>(
      search, psx::parameters::density_weight(kind).neighborhood(psx::Neighborhood::relaxed_k_nearest(8)));
    const auto laplacian = psx::compute_weighted_laplacian<CGAL::Sequential_tag>(search, w);
    for(std::size_t i = 0; i < grid.size(); ++i) {
      const double x = grid[i].x(), y = grid[i].y();
      if(x < 0.05 || x > 1.05 || y < 0.05 || y > 1.05)
        continue; // the boundary rows
      for(double c : laplacian[i])
        REQUIRE(std::abs(c) < 1e-12);
    }
  }
}

TEST_CASE("all points of a set: rows, frames and weights agree with the per-neighborhood function, in parallel too",
          "[density]")
{
  auto cube = psx::generate_cube(9, 1., true);
  CGAL::Point_set_3<Point> point_set;
  for(const Point& p : cube.points)
    point_set.insert(p);
  const auto sequential = psx::compute_directional_density_weights<CGAL::Sequential_tag>(point_set);
  const auto parallel = psx::compute_directional_density_weights<CGAL::Parallel_tag>(point_set);
  REQUIRE(sequential.weights == parallel.weights);
  const psx::Kd_tree_search<Kernel> search(cube.points);
  for(std::size_t i = 0; i < cube.size(); i += 17) {
    const auto neighbors = sequential.neighborhoods.neighbors(i);
    Offsets offsets;
    for(std::size_t j = 0; j < neighbors.size(); ++j)
      offsets.push_back(psx::internal::offset(search, i, neighbors.index(j)));
    const std::vector<double> expected = psx::directional_density_weights(offsets);
    for(std::size_t j = 0; j < neighbors.size(); ++j)
      REQUIRE(sequential.weights_of(i)[j] == Approx(expected[j]).epsilon(1e-12));
  }
}

TEST_CASE("bad input to the density operators throws, naming the parameter", "[density][errors]")
{
  const std::vector<Point> points{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0)};
  const psx::Kd_tree_search<Kernel> search(points);
  const auto w = psx::compute_directional_density_weights<CGAL::Sequential_tag>(search);
  CHECK_THROWS_WITH(psx::estimate_principal_curvatures<CGAL::Sequential_tag>(search, w, {{0., 0., 1.}}),
                    Catch::Contains("normals"));
  CHECK_THROWS_WITH(psx::fit_principal_curvatures<CGAL::Sequential_tag>(search, w, {{0., 0., 1.}}),
                    Catch::Contains("normals"));
  CHECK_THROWS_WITH(psx::compute_directional_density_weights<CGAL::Sequential_tag>(std::vector<Point>{}),
                    Catch::Contains("points"));
}

TEST_CASE("Weighted operators refuse weights computed on another search", "[density][errors]")
{
  const auto sphere = psx::generate_sphere(2000, 1., 21);
  const auto other = psx::generate_sphere(1500, 1., 22);
  const psx::Kd_tree_search<Kernel> search(sphere.points), other_search(other.points);
  const auto weights = psx::compute_directional_density_weights<CGAL::Sequential_tag>(search);
  const auto foreign = psx::compute_directional_density_weights<CGAL::Sequential_tag>(other_search);
  // Fewer points than the search: reading them would run past the lists.
  CHECK_THROWS_WITH(psx::estimate_principal_curvatures<CGAL::Sequential_tag>(search, foreign),
                    Catch::Matchers::Contains("`weights`"));
  CHECK_THROWS_WITH(psx::fit_principal_curvatures<CGAL::Sequential_tag>(search, foreign),
                    Catch::Matchers::Contains("`weights`"));
  CHECK_THROWS_WITH(psx::estimate_monge_principal_curvatures<CGAL::Sequential_tag>(search, foreign),
                    Catch::Matchers::Contains("`weights`"));
  CHECK_THROWS_WITH(psx::estimate_weighted_pca_normals<CGAL::Sequential_tag>(search, foreign),
                    Catch::Matchers::Contains("`weights`"));
  CHECK_THROWS_WITH(psx::compute_weighted_laplacian<CGAL::Sequential_tag>(search, foreign),
                    Catch::Matchers::Contains("`weights`"));
  // As many points, in another order: another spatial order, so another search.
  std::vector<Point> reversed(sphere.points.rbegin(), sphere.points.rend());
  const psx::Kd_tree_search<Kernel> reversed_search(reversed);
  CHECK_THROWS_WITH(psx::compute_weighted_laplacian<CGAL::Sequential_tag>(reversed_search, weights),
                    Catch::Matchers::Contains("computed on `search`"));
  // A search built the same way on the same points is the same search: accepted, same result.
  const psx::Kd_tree_search<Kernel> same(sphere.points);
  const auto laplacian = psx::compute_weighted_laplacian<CGAL::Sequential_tag>(same, weights);
  CHECK(laplacian == psx::compute_weighted_laplacian<CGAL::Sequential_tag>(search, weights));
}
