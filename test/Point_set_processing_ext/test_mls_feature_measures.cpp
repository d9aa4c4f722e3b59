// MLS feature measures of ch. 7 on the cube with ground-truth labels, the labeling helpers,
// the scores and the normalization (7.6).
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Catch::Matchers::Contains;

namespace {
std::vector<bool> feature_labels(const psx::Synthetic_point_set<Kernel>& set)
{
  std::vector<bool> positive;
  for(const psx::Feature_label label : set.labels)
    positive.push_back(label != psx::Feature_label::face);
  return positive;
}
// Distance of a point of the cube [-1/2, 1/2]^3's surface to the nearest edge.
double distance_to_cube_edge(const Point& p)
{
  std::array<double, 3> a{std::abs(p.x()), std::abs(p.y()), std::abs(p.z())};
  std::sort(a.begin(), a.end());
  return 0.5 - a[1];
}
// Mean distance to the nearest edge of the points with normalized measure >= 1/2.
double response_width(const std::vector<double>& measure, const psx::Synthetic_point_set<Kernel>& cube)
{
  double total = 0.;
  std::size_t count = 0;
  for(std::size_t i = 0; i < measure.size(); ++i)
    if(measure[i] >= 0.5) {
      total += distance_to_cube_edge(cube.points[i]);
      ++count;
    }
  return count ? total / double(count) : 0.;
}
} // namespace

TEST_CASE("ROC AUC, precision and labels on hand-made scores", "[features]")
{
  const std::vector<double> score{0.1, 0.9, 0.4, 0.8, 0.4};
  const std::vector<bool> positive{false, true, false, true, true};
  // Positives 0.9, 0.8, 0.4 against negatives 0.1, 0.4: pairs won 2 + 2 + (1 + 0.5) = 5.5 of 6.
  CHECK(psx::roc_auc(score, positive) == Approx(5.5 / 6.));
  CHECK(psx::roc_auc(score, {true, false, true, false, false}) == Approx(0.5 / 6.));
  CHECK(psx::precision_at(score, positive, 2) == 1.);
  CHECK(psx::precision_at(score, positive, 3) == Approx(2. / 3.)); // the tie at 0.4 goes to index 2
  CHECK(psx::label_top_fraction(score, 0.4) == std::vector<bool>{false, true, false, true, false});
  CHECK(psx::label_above(score, 0.4) == std::vector<bool>{false, true, true, true, true});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(psx::label_top_fraction({nan, 1., 2.}, 0.5) == std::vector<bool>{false, false, true});
  CHECK(psx::label_above({nan, 1.}, 0.) == std::vector<bool>{false, true});
  CHECK_THROWS_WITH(psx::roc_auc(score, {true, true, true, true, true}), Contains("`positive`"));
  CHECK_THROWS_WITH(psx::label_top_fraction(score, 1.5), Contains("`fraction`"));
  CHECK_THROWS_WITH(psx::precision_at(score, positive, 0), Contains("`count`"));
}

TEST_CASE("Normalization (7.6) maps to [0, 1], keeps NaN, and sends constant measures to 0", "[features]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> normalized = psx::normalize_measure({2., 4., nan, 3.});
  CHECK(normalized[0] == 0.);
  CHECK(normalized[1] == 1.);
  CHECK(std::isnan(normalized[2]));
  CHECK(normalized[3] == 0.5);
  CHECK(psx::normalize_measure({5., 5.}) == std::vector<double>{0., 0.});
}

TEST_CASE("MLS feature measures rank the cube's edges and corners above its faces", "[features]")
{
  const auto cube = psx::generate_cube(21); // 2,402 points (§7.3.1 had 2,306)
  const std::vector<bool> positive = feature_labels(cube);
  // The thesis's rule (the largest radius of §7.3, quantile 1) gives the thesis's radius.
  const psx::Mls_feature_measures measures =
    psx::compute_mls_feature_measures<CGAL::Parallel_tag>(cube.points, psx::parameters::mls_radius_quantile(1.));
  CHECK(measures.radius == Approx(0.2991).epsilon(1e-3)); // thesis: r = 0.3
  CHECK(measures.fewer_than_min_neighbors.empty());
  CHECK(measures.second_radius == Approx(measures.radius / 3.));
  CHECK(measures.not_projected == 0);
  const double auc_2rad = psx::roc_auc(measures.normalized.two_radii, positive);
  const double auc_double = psx::roc_auc(measures.normalized.double_projection, positive);
  const double auc_dist = psx::roc_auc(measures.normalized.distance, positive);
  const double auc_func = psx::roc_auc(measures.normalized.functional, positive);
  // Taubin's maximal principal curvature, for comparison (§7.3).
  const psx::Kd_tree_search<Kernel> search(cube.points);
  const auto weights = psx::compute_directional_density_weights<CGAL::Sequential_tag>(
    search, psx::parameters::density_weight(psx::Density_weight::uniform));
  std::vector<double> kappa_max;
  for(const auto& c : psx::estimate_principal_curvatures<CGAL::Sequential_tag>(search, weights))
    kappa_max.push_back(std::max(std::abs(c.k1), std::abs(c.k2)));
  const double auc_taubin = psx::roc_auc(kappa_max, positive);
  INFO("AUC 2rad " << auc_2rad << ", double " << auc_double << ", dist " << auc_dist << ", func " << auc_func
                   << ", Taubin " << auc_taubin << "; widths 2rad "
                   << response_width(measures.normalized.two_radii, cube) << ", double "
                   << response_width(measures.normalized.double_projection, cube) << ", dist "
                   << response_width(measures.normalized.distance, cube) << ", func "
                   << response_width(measures.normalized.functional, cube));
  CHECK(auc_2rad >= 0.9);
  CHECK(auc_dist >= 0.9);
  CHECK(auc_func >= 0.9);
  // μ^double responds over a wider band around the features (§7.3.1): its strong responses lie
  // farther from the edges than those of μ^dist.
  CHECK(response_width(measures.normalized.double_projection, cube) >
        response_width(measures.normalized.distance, cube));
  for(const auto* values : {&measures.normalized.two_radii, &measures.normalized.double_projection,
                            &measures.normalized.distance, &measures.normalized.functional}) {
    CHECK(*std::min_element(values->begin(), values->end()) == 0.);
    CHECK(*std::max_element(values->begin(), values->end()) == 1.);
  }
  // On a plane every measure vanishes: nothing to detect (up to rounding).
  std::vector<Point> plane;
  for(int i = 0; i < 20; ++i)
    for(int j = 0; j < 20; ++j)
      plane.emplace_back(0.05 * i, 0.05 * j, 0.);
  const auto flat = psx::compute_mls_feature_measures<CGAL::Sequential_tag>(plane);
  CHECK(*std::max_element(flat.raw.distance.begin(), flat.raw.distance.end()) < 1e-12);
  CHECK(*std::max_element(flat.raw.two_radii.begin(), flat.raw.two_radii.end()) < 1e-12);
}

TEST_CASE("MLS feature measures with the automatic radius keep ranking a cube's features among 1 % outliers",
          "[features]")
{
  const auto cube = psx::generate_cube(21);
  std::vector<Point> points = cube.points;
  for(const Point& p : psx::uniform_outliers(cube.points, cube.size() / 100, 3))
    points.push_back(p);
  const auto clean = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(cube.points);
  const auto dirty = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(points);
  CHECK(dirty.radius <= 1.15 * clean.radius); // the quantile ignores the outliers (measured 1.0x)
  // The default is defaults::mls_radius_quantile, 0.9.
  const auto explicit_default =
    psx::compute_mls_feature_measures<CGAL::Parallel_tag>(points, psx::parameters::mls_radius_quantile(0.9));
  CHECK(explicit_default.radius == dirty.radius);
  for(std::size_t i = 0; i < points.size(); ++i) // NaN where an outlier could not be projected
    CHECK((explicit_default.raw.distance[i] == dirty.raw.distance[i] ||
           (std::isnan(explicit_default.raw.distance[i]) && std::isnan(dirty.raw.distance[i]))));
  const std::vector<bool> positive = feature_labels(cube);
  auto on_cube = [&](const std::vector<double>& measure) {
    return std::vector<double>(measure.begin(), measure.begin() + std::ptrdiff_t(cube.size()));
  };
  // The floor 0.9; measured 1.0 for both (the thesis's rule: 0.99 and 0.96).
  CHECK(psx::roc_auc(on_cube(dirty.normalized.distance), positive) >= 0.9);
  CHECK(psx::roc_auc(on_cube(dirty.normalized.two_radii), positive) >= 0.9);
  // The report names the points short of M neighbors: outliers, and points within r of the
  // cube's edges (part of their neighborhood is missing), never a face point farther inside.
  CHECK(!dirty.fewer_than_min_neighbors.empty());
  for(const std::size_t i : dirty.fewer_than_min_neighbors)
    CHECK((i >= cube.size() || distance_to_cube_edge(cube.points[i]) < dirty.radius));
}

TEST_CASE("MLS feature measures: parameters and cancellation", "[features]")
{
  const auto cube = psx::generate_cube(8);
  namespace np = psx::parameters;
  CHECK_THROWS_WITH(psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points, np::neighbor_radius(0.3).mls_second_radius(0.5)),
                    Contains("`mls_second_radius`"));
  CHECK_THROWS_WITH(psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points, np::mls_per_point_radius(true)),
                    Contains("`mls_per_point_radius`"));
  // The radii of §7.3 are the measures' own: the projection's adaptive radius is refused, its
  // default does not apply, and false is the same as nothing.
  CHECK_THROWS_WITH(psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points, np::mls_adaptive_radius(true)),
                    Contains("`mls_adaptive_radius`"));
  const auto not_adapted = psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points, np::mls_adaptive_radius(false));
  const auto by_default = psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points);
  CHECK(not_adapted.raw.two_radii == by_default.raw.two_radii);
  CHECK_THROWS_WITH(psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points, np::degree_fitting(-1)),
                    Contains("`degree_fitting`"));
  const auto explicit_radii =
    psx::compute_mls_feature_measures<CGAL::Sequential_tag>(cube.points, np::neighbor_radius(0.4).mls_second_radius(0.2));
  CHECK(explicit_radii.radius == 0.4);
  CHECK(explicit_radii.second_radius == 0.2);
  // Coincident samples: the automatic radius is 0, nothing is projected, every measure is NaN.
  const std::vector<Point> equal(40, Point(1., 2., 3.));
  const auto degenerate = psx::compute_mls_feature_measures<CGAL::Sequential_tag>(equal);
  CHECK(degenerate.completed);
  CHECK(degenerate.radius == 0.);
  CHECK(degenerate.not_projected == equal.size());
  for(const auto* values : {&degenerate.normalized.two_radii, &degenerate.normalized.double_projection,
                            &degenerate.normalized.distance, &degenerate.normalized.functional}) {
    REQUIRE(values->size() == equal.size());
    CHECK(std::all_of(values->begin(), values->end(), [](double v) { return std::isnan(v); }));
  }
  const auto cancelled =
    psx::compute_mls_feature_measures<CGAL::Parallel_tag>(cube.points, np::callback([](double f) { return f < 0.5; }));
  CHECK_FALSE(cancelled.completed);
  CHECK(cancelled.normalized.distance.empty());
}
