// Variational shape approximation on point sets (thesis §5.2): Theorem 14, the counterexample
// of Fig. 5.1, the regular polyhedra, split and merge, components and the input contract.
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>
#include <CGAL/Point_set_processing_ext/vsa_estimate_parameters.h>
#include <CGAL/Point_set_processing_ext/vsa_segmentation_from_labels.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/synthetic_scans.h>

#include <CGAL/Point_set_3.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Catch::Matchers::Contains;

namespace {
double distance_to_nearest(const Point& p, const std::vector<Point>& candidates)
{
  double nearest = std::numeric_limits<double>::infinity();
  for(const Point& c : candidates)
    nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(p, c)));
  return nearest;
}

// The thesis's metric with the mean measure: the defaults these tests were written for before
// the plane metric became the default (issue 24). They keep their exact results.
psx::Point_set_shape_approximation::Options thesis_options()
{
  psx::Point_set_shape_approximation::Options options;
  options.metric = psx::Vsa_metric::normal;
  options.kappa_measure = psx::Vsa_kappa_measure::mean;
  return options;
}

// Checks that the proxy normals minimize the energy of the current partition: any random
// perturbation of one of them (renormalized when `unit`) costs energy. Returns the normals.
std::vector<std::array<double, 3>> check_proxy_normals_minimize(const psx::Point_set_shape_approximation& vsa,
                                                                bool unit, std::mt19937& random)
{
  const double optimum = vsa.energy();
  std::vector<std::array<double, 3>> normals;
  for(const auto& proxy : vsa.proxies())
    normals.push_back(proxy.normal);
  REQUIRE(vsa.energy_with_normals(normals) == Approx(optimum).epsilon(1e-12));
  std::normal_distribution<double> step(0., 0.05);
  for(int trial = 0; trial < 200; ++trial) {
    auto perturbed = normals;
    auto& v = perturbed[std::size_t(trial) % perturbed.size()];
    for(double& c : v)
      c += step(random);
    if(unit) {
      const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for(double& c : v)
        c /= length;
    }
    CHECK(vsa.energy_with_normals(perturbed) > optimum);
  }
  return normals;
}

// The points of a synthetic scan with PCA normals (k = 16): a scan comes without normals.
Point_set with_pca_normals(const std::vector<Point>& points)
{
  Point_set set;
  set.add_normal_map();
  for(const Point& p : points)
    set.insert(p);
  REQUIRE(psx::estimate_pca_normals<CGAL::Sequential_tag>(set, 16, psx::parameters::normal_map(set.normal_map())));
  return set;
}

double diagonal_of(const std::vector<Point>& points)
{
  return psx::internal::bbox_diagonal(CGAL::bbox_3(points.begin(), points.end()));
}

psx::Neighborhoods graph_of(const std::vector<Point>& points, const psx::Neighborhood& definition)
{
  const psx::Kd_tree_search<Kernel> search(points);
  return psx::compute_neighborhoods<CGAL::Sequential_tag>(search, definition);
}

// The set-up of Fig. 5.1 on the x axis (spacing 1, the path graph from radius 1.5): n points with
// normal (-1, 1), n with (0, 1), one with (-1, 0), and one with the N solving
// N = (n (0, 1) + (-1, 0) + N) / (n + 2), that is N = (-1, n) / (n + 1). Normals not unit and
// proxies updated by (5.5) as printed, as in the thesis.
struct Figure_5_1
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  explicit Figure_5_1(int n)
  {
    for(int i = 0; i < 2 * n + 2; ++i)
      points.emplace_back(i, 0., 0.);
    for(int i = 0; i < n; ++i)
      normals.emplace_back(-1., 1., 0.);
    for(int i = 0; i < n; ++i)
      normals.emplace_back(0., 1., 0.);
    normals.emplace_back(-1., 0., 0.);
    normals.emplace_back(-1. / (n + 1), double(n) / (n + 1), 0.);
  }
};
} // namespace

TEST_CASE("VSA proxy update minimizes the energy of a fixed partition (Theorem 14)", "[vsa]")
{
  auto sphere = psx::generate_sphere(400, 1., 5);
  const psx::Neighborhoods graph = graph_of(sphere.points, psx::Neighborhood::k_nearest(8));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> weight(0.2, 2.);
  std::vector<double> weights(sphere.size());
  for(double& w : weights)
    w = weight(random);
  for(bool unit : {true, false}) {
    psx::Point_set_shape_approximation::Options options = thesis_options();
    options.unit_proxy_normals = unit;
    psx::Point_set_shape_approximation vsa(sphere.points, sphere.normals, graph, weights, options);
    vsa.initialize_random_seeds(6, 11);
    vsa.flood();
    vsa.update_proxies();
    // Any perturbation of any proxy normal (renormalized when unit) costs energy.
    check_proxy_normals_minimize(vsa, unit, random);
    for(const auto& proxy : vsa.proxies())
      if(unit)
        CHECK(std::hypot(proxy.normal[0], proxy.normal[1], proxy.normal[2]) == Approx(1.).epsilon(1e-12));
  }
}

TEST_CASE("VSA energy is not monotone: the counterexample of Fig. 5.1 with n = 100", "[vsa]")
{
  const int n = 100;
  const Figure_5_1 setup(n);
  const psx::Neighborhoods path = graph_of(setup.points, psx::Neighborhood::radius(1.5));
  psx::Point_set_shape_approximation::Options options = thesis_options();
  options.unit_proxy_normals = false; // (5.5) as printed
  psx::Point_set_shape_approximation vsa(setup.points, setup.normals, path, {}, options);
  vsa.initialize_seeds({std::size_t(n / 2), std::size_t(n + n / 2)}); // one seed on each line
  vsa.flood();
  // Fig. 5.1b: each line goes to its seed's proxy, the two single points to the (0, 1) proxy.
  for(int i = 0; i < 2 * n + 2; ++i)
    CHECK(vsa.labels()[std::size_t(i)] == (i < n ? 0u : 1u));
  vsa.update_proxies();
  // E1 = n ||(0,1) - N||² + ||(-1,0) - N||² with N = (-1, n)/(n+1): exactly 2n/(n+1)² + 2n²/(n+1)²
  // = 2n/(n+1) = 1.980198...; the thesis prints 1.9802.
  const double e1 = vsa.energy();
  CHECK(e1 == Approx(2. * n / (n + 1)).epsilon(1e-12));
  CHECK(std::round(e1 * 1e4) / 1e4 == 1.9802);
  const auto& blue = vsa.proxies()[1];
  CHECK(blue.normal[0] == Approx(-1. / (n + 1)).epsilon(1e-12));
  CHECK(blue.normal[1] == Approx(double(n) / (n + 1)).epsilon(1e-12));
  vsa.reseed();
  CHECK(vsa.proxies()[1].seed == std::size_t(2 * n + 1)); // the rightmost point fits N exactly
  vsa.flood();
  // Fig. 5.1c: all but the rightmost point go to the (-1, 1) proxy.
  for(int i = 0; i < 2 * n + 2; ++i)
    CHECK(vsa.labels()[std::size_t(i)] == (i < 2 * n + 1 ? 0u : 1u));
  vsa.update_proxies();
  // N' = (n (-1,1) + n (0,1) + (-1,0)) / (2n+1) = (-(n+1), 2n)/(2n+1); E2 with the squared norms
  // of (5.3) is n ||(-1,1) - N'||² + n ||(0,1) - N'||² + ||(-1,0) - N'||² = 51.24 for n = 100.
  // The thesis prints E2 = 39.395 for a formula without squares, which gives 101.1: neither
  // reading reproduces its number; the point of the example, E2 > E1, holds for both.
  const double a = -(n + 1.) / (2. * n + 1.), b = 2. * n / (2. * n + 1.);
  const double e2_expected = n * ((-1. - a) * (-1. - a) + (1. - b) * (1. - b)) + n * (a * a + (1. - b) * (1. - b)) +
                             ((-1. - a) * (-1. - a) + b * b);
  const double e2 = vsa.energy();
  CHECK(e2 == Approx(e2_expected).epsilon(1e-12));
  CHECK(e2 == Approx(51.24).margin(0.01));
  CHECK(e2 > e1);
}

TEST_CASE("VSA finds one proxy per face of each regular polyhedron from any seeding, and its reconstruction is the "
          "polyhedron",
          "[vsa]")
{
  const std::vector<std::pair<psx::Regular_polyhedron, std::size_t>> solids{
    {psx::Regular_polyhedron::tetrahedron, 4}, {psx::Regular_polyhedron::cube, 6},
    {psx::Regular_polyhedron::octahedron, 8},  {psx::Regular_polyhedron::dodecahedron, 12},
    {psx::Regular_polyhedron::icosahedron, 20}};
  for(const auto& [shape, faces] : solids) {
    // Random samples of the faces with their exact normals. The generator's edge lines carry
    // the mean of two face normals, which belongs to no face: on the tetrahedron (54.7° off
    // either face) the points of one edge can hold a proxy of their own, because merging them
    // into a face would raise its mean deviation above κ (measured: 1 run of 30 ends with 5).
    const auto solid = psx::generate_regular_polyhedron(shape, 0.04, 7);
    Point_set set;
    set.add_normal_map();
    std::vector<Vector> face_normals;
    std::vector<std::size_t> face_of; // the face of each point of `set`
    for(std::size_t i = 0; i < solid.size(); ++i)
      if(solid.labels[i] == psx::Feature_label::face) {
        set.insert(solid.points[i], solid.normals[i]);
        std::size_t f = 0;
        while(f < face_normals.size() && face_normals[f] * solid.normals[i] < 1. - 1e-9)
          ++f;
        if(f == face_normals.size())
          face_normals.push_back(solid.normals[i]);
        face_of.push_back(f);
      }
    REQUIRE(face_normals.size() == faces);
    std::vector<Point> corners;
    for(std::size_t i = 0; i < solid.size(); ++i)
      if(solid.labels[i] == psx::Feature_label::corner)
        corners.push_back(solid.points[i]);
    const double diagonal = diagonal_of(corners);
    for(std::size_t m : {1u, 5u, 50u})
      for(unsigned seed = 0; seed < 10; ++seed) {
        const psx::Vsa_segmentation result = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
          set, psx::parameters::normal_map(set.normal_map()).vsa_initial_proxies(m).random_seed(seed).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean).vsa_kappa(0.1));
        INFO("faces " << faces << ", m " << m << ", seed " << seed << ": " << result.proxies.size()
                      << " proxies after " << result.floods << " floods, energy " << result.energy);
        CHECK(result.proxies.size() == faces);
        CHECK(result.stop == psx::Vsa_stop::converged);
        // Every face point lies in the proxy of its face: its normal is the proxy's.
        // Each proxy is one face: the faces of its points by majority are all different, and
        // almost every point is in its face's proxy. The exceptions (measured: 0 to 3 points per
        // solid, the same for every seeding) are small clusters near a face's corner whose
        // neighbors, apart from each other, all lie on the next faces: inside their face the
        // k-nearest graph does not join them to the rest, so only the next face's flood gets them.
        std::vector<std::map<std::size_t, std::size_t>> faces_of_proxy(result.proxies.size());
        for(std::size_t i = 0; i < set.size(); ++i)
          ++faces_of_proxy[result.labels[i]][face_of[i]];
        std::set<std::size_t> majority_faces;
        std::size_t in_majority = 0;
        for(const auto& counts : faces_of_proxy) {
          const auto best = std::max_element(counts.begin(), counts.end(),
                                             [](const auto& a, const auto& b) { return a.second < b.second; });
          majority_faces.insert(best->first);
          in_majority += best->second;
        }
        CHECK(majority_faces.size() == faces);
        CHECK(double(in_majority) >= 0.999 * double(set.size()));

        // The reconstruction (§5.3): a closed manifold with one face per proxy whose vertices
        // and the true corners are within 0.5 % of the diagonal of each other.
        const psx::Vsa_reconstruction mesh = psx::vsa_reconstruct_surface(set, result);
        INFO(mesh.triples.size() << " triples, " << mesh.dropped_proxies.size() << " dropped, "
                                 << mesh.far_vertex_triples.size() << " far");
        CHECK(mesh.is_polygon_mesh);
        CHECK(mesh.valid);
        CHECK(mesh.closed);
        CHECK_FALSE(mesh.self_intersecting);
        CHECK(mesh.dropped_proxies.empty());
        CHECK(mesh.far_vertex_triples.empty());
        CHECK(mesh.polygon_mesh.number_of_faces() == faces);
        CHECK(mesh.polygon_mesh.number_of_vertices() == corners.size());
        std::vector<Point> vertices(mesh.polygon_mesh.points().begin(), mesh.polygon_mesh.points().end());
        double worst = 0.;
        for(const Point& v : vertices)
          worst = std::max(worst, distance_to_nearest(v, corners));
        for(const Point& c : corners)
          worst = std::max(worst, distance_to_nearest(c, vertices));
        INFO("worst vertex-corner distance " << worst / diagonal << " of the diagonal");
        CHECK(worst <= 0.005 * diagonal);
      }
  }
}

TEST_CASE("VSA reconstructs a U prism, whose caps are not star-shaped, only when faces follow the region boundary",
          "[vsa]")
{
  // The U: a 3 x 3 square without the 1 x 2 notch above (1, 1)-(2, 3). Its centroid
  // (1.5, 1.357) lies in the notch, so the thesis's angular order around it folds the caps.
  const std::vector<std::array<double, 2>> outline{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  const auto prism = psx::generate_prism(outline, 1., 0.05, 3);
  Point_set set;
  set.add_normal_map();
  std::vector<Point> corners;
  for(std::size_t i = 0; i < prism.size(); ++i)
    if(prism.labels[i] == psx::Feature_label::face)
      set.insert(prism.points[i], prism.normals[i]);
    else
      corners.push_back(prism.points[i]);
  REQUIRE(corners.size() == 16);
  // Area 2 * 7 + 16 (perimeter) * 1 = 30, at 400 points per unit area.
  CHECK(set.size() == 12000);
  const double diagonal = diagonal_of(corners);
  for(unsigned seed = 0; seed < 5; ++seed) {
    const psx::Vsa_segmentation result = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
      set, psx::parameters::normal_map(set.normal_map()).random_seed(seed).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean).vsa_kappa(0.1));
    INFO("seed " << seed << ": " << result.proxies.size() << " proxies after " << result.floods << " floods");
    // The walls x = 1 and x = 3 face the same way but are apart: the split in normal space
    // still finds both, since the one without a seed first joins a neighbor and raises its κ.
    REQUIRE(result.proxies.size() == 10);
    CHECK(result.stop == psx::Vsa_stop::converged);

    const psx::Vsa_reconstruction chained = psx::vsa_reconstruct_surface(set, result);
    CHECK(chained.is_polygon_mesh);
    CHECK(chained.valid);
    CHECK(chained.closed);
    CHECK_FALSE(chained.self_intersecting);
    CHECK(chained.dropped_proxies.empty());
    CHECK(chained.polygon_mesh.number_of_faces() == 10);
    REQUIRE(chained.polygon_mesh.number_of_vertices() == 16);
    double worst = 0.;
    for(const Point& v : chained.polygon_mesh.points())
      worst = std::max(worst, distance_to_nearest(v, corners));
    CHECK(worst <= 0.005 * diagonal);

    CHECK(chained.method == psx::Vsa_reconstruction_method::thesis);
    CHECK(chained.usable());

    // The thesis's order: the caps' eight corners sorted by angle around the centroid in the
    // notch are not the U's boundary, and the surface crosses itself or does not close.
    const auto angular_order = psx::parameters::vsa_face_ordering(psx::Vsa_face_ordering::angle_around_center);
    const psx::Vsa_reconstruction angular = psx::vsa_reconstruct_surface(
      set, result, angular_order.vsa_reconstruction(psx::Vsa_reconstruction_method::thesis));
    INFO("angular: mesh " << angular.is_polygon_mesh << ", closed " << angular.closed << ", self-intersecting "
                          << angular.self_intersecting << ", dropped " << angular.dropped_proxies.size());
    CHECK((!angular.is_polygon_mesh || !angular.closed || angular.self_intersecting));
    CHECK_FALSE(angular.usable());
    CHECK_THAT(angular.failure, Catch::Matchers::StartsWith("thesis: "));

#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC) || defined(CGAL_USE_GLPK)
    // automatic (the default): that broken surface is replaced by PolyFit's, a closed U prism
    // whose 16 corners are the true ones (its faces: the candidate faces PolyFit kept).
    const psx::Vsa_reconstruction fallback = psx::vsa_reconstruct_surface(set, result, angular_order);
    INFO("automatic: " << fallback.failure << ", MIP " << psx::to_string(fallback.mip.status));
    CHECK(fallback.method == psx::Vsa_reconstruction_method::polyfit);
    REQUIRE(fallback.usable());
    CHECK(fallback.mip.status == psx::Mip_status::optimal);
    CHECK(fallback.closed);
    CHECK(fallback.valid);
    CHECK_FALSE(fallback.self_intersecting);
    CHECK(fallback.triples.empty());
    std::vector<Point> fitted(fallback.polygon_mesh.points().begin(), fallback.polygon_mesh.points().end());
    double fitted_worst = 0.;
    for(const Point& c : corners)
      fitted_worst = std::max(fitted_worst, distance_to_nearest(c, fitted));
    CHECK(fitted_worst <= 0.005 * diagonal);
#endif
  }
}

TEST_CASE("generate_prism samples the faces of a prism and checks its input", "[vsa][synthetic]")
{
  // A clockwise triangle: reversed inside, so the wall normals still point outward.
  const auto prism = psx::generate_prism({{0, 0}, {0, 1}, {1, 0}}, 2., 0.1, 1);
  std::size_t on_caps = 0, on_walls = 0;
  for(std::size_t i = 0; i < prism.size(); ++i) {
    if(prism.labels[i] != psx::Feature_label::face)
      continue;
    const Point& p = prism.points[i];
    const Vector& n = prism.normals[i];
    if(std::abs(n.z()) > 0.5) {
      ++on_caps;
      CHECK(p.z() == (n.z() > 0. ? 2. : 0.));
      CHECK(p.x() + p.y() <= 1.);
    } else {
      ++on_walls;
      // The outward normal points away from the triangle's centroid (1/3, 1/3).
      CHECK(n * Vector(p.x() - 1. / 3., p.y() - 1. / 3., 0.) > 0.);
    }
  }
  CHECK(on_caps == 2 * 50);                                   // 0.5 / 0.01 each
  CHECK(on_walls == 200 + 200 + std::size_t(std::lround(std::sqrt(2.) * 200.))); // length * 2 / 0.01
  CHECK_THROWS_WITH(psx::generate_prism({{0, 0}, {1, 0}}, 1.), Contains("outline"));
  CHECK_THROWS_WITH(psx::generate_prism({{0, 0}, {1, 0}, {2, 0}}, 1.), Contains("outline"));
  CHECK_THROWS_WITH(psx::generate_prism({{0, 0}, {1, 0}, {0, 1}}, 0.), Contains("height"));
  CHECK_THROWS_WITH(psx::generate_prism({{0, 0}, {1, 0}, {0, 1}}, 1., -1.), Contains("spacing"));
}

TEST_CASE("VSA split and merge: κ sets the number of proxies; the thesis's split rule is kept", "[vsa]")
{
  const auto cube = psx::generate_regular_polyhedron(psx::Regular_polyhedron::cube, 0.04, 3);
  Point_set set;
  set.add_normal_map();
  for(std::size_t i = 0; i < cube.size(); ++i)
    set.insert(cube.points[i], cube.normals[i]);
  auto proxy = set.add_property_map<std::size_t>("proxy", 0).first;
  // Without split and merge the number of proxies is the number of seeds.
  const auto fixed = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).vsa_initial_proxies(3).vsa_kappa(
           std::numeric_limits<double>::infinity()).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean));
  CHECK(fixed.proxies.size() == 3);
  // A κ above the union measure of two faces merges everything that touches: fewer than 6.
  const auto coarse = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).vsa_initial_proxies(50).vsa_kappa(0.7).vsa_proxy_map(proxy).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean));
  CHECK(coarse.proxies.size() < 6);
  for(std::size_t i = 0; i < cube.size(); ++i)
    CHECK(proxy[Point_set::Index(static_cast<Point_set::Index::size_type>(i))] == coarse.labels[i]);
  // The sum measure on the same data: κ scales with the region's size.
  const auto summed = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).vsa_initial_proxies(1).vsa_kappa(5.).vsa_kappa_measure(
           psx::Vsa_kappa_measure::sum).vsa_metric(psx::Vsa_metric::normal));
  CHECK(summed.proxies.size() >= 6);
  // The thesis's split by the principal direction of the positions also separates the faces.
  const auto thesis_rule = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).vsa_initial_proxies(1).vsa_split_rule(
           psx::Vsa_split_rule::principal_direction).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean).vsa_kappa(0.1));
  INFO("principal-direction split: " << thesis_rule.proxies.size() << " proxies, " << thesis_rule.floods << " floods");
  CHECK(thesis_rule.proxies.size() >= 6);
  // Area weights on uniform samples change little.
  const auto area = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).vsa_weighting(psx::Vsa_weighting::area).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean).vsa_kappa(0.1));
  CHECK(area.proxies.size() == 6);
  // Adjacency: every face of a cube touches four others.
  const auto faces = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean).vsa_kappa(0.1));
  REQUIRE(faces.proxies.size() == 6);
  CHECK(faces.adjacency.size() == 12);
  // The defaults (plane metric, κ = 0.5 on the saving per point) find the same faces.
  const auto plane = psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(set.normal_map()));
  CHECK(plane.proxies.size() == 6);
  CHECK(plane.adjacency.size() == 12);
  CHECK(plane.stop == psx::Vsa_stop::converged);
}

TEST_CASE("VSA stops on a repeated partition with the lowest energy of its period", "[vsa]")
{
  // 1,000 points on a sphere with κ = 0.005: splits and merges alternate forever (measured:
  // a period is found after 18 floods, for every seed tried).
  const auto sphere = psx::generate_sphere(1000, 1., 7);
  const psx::Neighborhoods graph = graph_of(sphere.points, psx::Neighborhood::k_nearest(10));
  psx::Point_set_shape_approximation::Options options = thesis_options();
  options.kappa = 0.005;
  psx::Point_set_shape_approximation vsa(sphere.points, sphere.normals, graph, {}, options);
  vsa.initialize_random_seeds(1, 0);
  REQUIRE(vsa.run(100) == psx::Vsa_stop::cycle);
  CHECK(vsa.floods() < 100);
  const std::vector<std::uint32_t> final_labels = vsa.labels();
  const double final_energy = vsa.energy();
  // The rounds of run() from here come back to the same partition, and none on the way has a
  // lower energy.
  std::size_t period = 0;
  double lowest = final_energy;
  for(std::size_t round = 1; round <= 100 && period == 0; ++round) {
    if(!vsa.split_and_merge())
      vsa.reseed();
    vsa.flood();
    vsa.update_proxies();
    lowest = std::min(lowest, vsa.energy());
    if(vsa.labels() == final_labels)
      period = round;
  }
  INFO("period " << period << ", energy " << final_energy << ", lowest on the way " << lowest);
  CHECK(period > 1);
  CHECK(lowest == final_energy);
}

TEST_CASE("VSA segments each connected component on its own", "[vsa]")
{
  // Two parallel squares far apart under a radius graph: two components, each flat.
  const auto planes = psx::generate_parallel_planes(12, 5.);
  Point_set set;
  set.add_normal_map();
  for(std::size_t i = 0; i < planes.size(); ++i)
    set.insert(planes.points[i], planes.normals[i]);
  const auto result = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).neighborhood(psx::Neighborhood::radius(0.2)).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean));
  CHECK(result.components == 2);
  CHECK(result.proxies.size() == 2);
  CHECK(result.labels.front() != result.labels.back());
  // An isolated point is a proxy of its own, with zero energy.
  set.insert(Point(100., 100., 100.), Vector(0., 0., 1.));
  const auto with_outlier = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).neighborhood(psx::Neighborhood::radius(0.2)).vsa_metric(psx::Vsa_metric::normal).vsa_kappa_measure(psx::Vsa_kappa_measure::mean));
  CHECK(with_outlier.components == 3);
  CHECK(with_outlier.proxies.size() == 3);
  CHECK(with_outlier.proxies[with_outlier.labels.back()].size == 1);
  // The plane metric releases it (below the smallest region, 3 points): it stays unassigned.
  const auto plane = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map()).neighborhood(psx::Neighborhood::radius(0.2)));
  CHECK(plane.components == 3);
  CHECK(plane.proxies.size() == 2);
  CHECK(plane.unassigned_points == 1);
  CHECK(plane.labels.back() == psx::Vsa_segmentation::unassigned);
}

TEST_CASE("VSA rejects bad input", "[vsa]")
{
  Point_set set;
  set.add_normal_map();
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(set.normal_map())),
                    Contains("`points`"));
  const auto cube = psx::generate_regular_polyhedron(psx::Regular_polyhedron::cube, 0.1, 3);
  for(std::size_t i = 0; i < cube.size(); ++i)
    set.insert(cube.points[i], cube.normals[i]);
  const auto nm = set.normal_map();
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_kappa(-1.)),
                    Contains("`vsa_kappa`"));
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_kappa(NAN)),
                    Contains("`vsa_kappa`"));
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_initial_proxies(0)),
                    Contains("`vsa_initial_proxies`"));
  CHECK_THROWS_WITH(
    psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).number_of_iterations(0)),
    Contains("`number_of_iterations`"));
  Point_set without_normals;
  without_normals.insert(Point(0., 0., 0.));
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(without_normals), Contains("`normal_map`"));
  set.normal(*set.begin()) = Vector(0., 0., 0.);
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm)),
                    Contains("`normal_map`"));
  // The class: seeds must exist, be in range and distinct.
  const psx::Neighborhoods graph = graph_of(cube.points, psx::Neighborhood::k_nearest(6));
  psx::Point_set_shape_approximation vsa(cube.points, cube.normals, graph);
  CHECK_THROWS_WITH(vsa.flood(), Contains("`seeds`"));
  CHECK_THROWS_WITH(vsa.initialize_seeds({0, 0}), Contains("`seeds`"));
  CHECK_THROWS_WITH(vsa.initialize_seeds({cube.size()}), Contains("`seeds`"));
  // The reconstruction: the segmentation must be of these points, the bounds valid.
  Point_set faces_only;
  faces_only.add_normal_map();
  for(std::size_t i = 0; i < cube.size(); ++i)
    faces_only.insert(cube.points[i], cube.normals[i]);
  const auto segmentation =
    psx::vsa_segment_point_set<CGAL::Sequential_tag>(faces_only, psx::parameters::normal_map(faces_only.normal_map()));
  Point_set fewer = faces_only;
  fewer.remove(*fewer.begin());
  fewer.collect_garbage();
  CHECK_THROWS_WITH(psx::vsa_reconstruct_surface(fewer, segmentation), Contains("`segmentation`"));
  CHECK_THROWS_WITH(psx::vsa_reconstruct_surface(faces_only, segmentation, psx::parameters::vsa_max_vertex_offset(0.)),
                    Contains("`vsa_max_vertex_offset`"));
  CHECK_THROWS_WITH(psx::vsa_reconstruct_surface(faces_only, segmentation, psx::parameters::vsa_vertex_merge_distance(-1.)),
                    Contains("`vsa_vertex_merge_distance`"));
  std::vector<double> negative(cube.size(), 1.);
  negative[3] = -1.;
  CHECK_THROWS_WITH(psx::Point_set_shape_approximation(cube.points, cube.normals, graph, negative), Contains("`weights`"));
}


TEST_CASE("VSA plane metric: the fitted planes minimize the energy of a fixed partition, in closed form too", "[vsa]")
{
  // A box whose normals have random signs: the plane metric does not see them.
  const auto box = psx::generate_prism({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, 1., 0.05, 7);
  std::vector<Vector> normals = box.normals;
  std::mt19937 random(5);
  for(Vector& n : normals)
    if(random() % 2)
      n = -n;
  const psx::Neighborhoods graph = graph_of(box.points, psx::Neighborhood::k_nearest(10));
  psx::Point_set_shape_approximation vsa(box.points, normals, graph);
  REQUIRE(vsa.options().metric == psx::Vsa_metric::plane);
  CHECK(vsa.options().distance_scale == Approx(0.01 * std::sqrt(6.)).epsilon(1e-12)); // 1 % of the diagonal
  // The smallest region by default: 0.1 % of the points, at least 3.
  CHECK(vsa.options().min_region_size == std::max<std::size_t>(3, std::size_t(std::ceil(0.001 * double(box.size())))));
  vsa.initialize_random_seeds(6, 2);
  vsa.flood();
  vsa.update_proxies();
  check_proxy_normals_minimize(vsa, true, random);
  // The closed form of the merges (Σ ω + the least eigenvalue) is the sum over the points.
  const double h2 = vsa.options().distance_scale * vsa.options().distance_scale;
  for(std::uint32_t i = 0; i < vsa.proxies().size(); ++i) {
    psx::internal::Vsa_region_sums sums;
    for(std::size_t j = 0; j < box.size(); ++j)
      if(vsa.labels()[j] == i) {
        const Vector n = normals[j] / std::sqrt(normals[j].squared_length());
        sums.add({box.points[j].x(), box.points[j].y(), box.points[j].z()}, {n.x(), n.y(), n.z()}, 1.);
      }
    double closed_form = 0.;
    REQUIRE(psx::internal::vsa_fitted_plane(sums, 1. / h2, &closed_form));
    CHECK(closed_form == Approx(vsa.proxies()[i].energy).epsilon(1e-9).margin(1e-9));
  }
}

namespace {
// A scan-like sample of the U prism of the test above: noise along the normals, normals of
// random sign, and clutter (points anywhere in the bounding box, with random normals).
struct Noisy_u_prism
{
  Point_set set;
  // The true plane of each point, -1 for clutter: the U's 10 faces lie on 9 planes, its walls
  // y = 3 on either side of the notch on one.
  std::vector<int> face;
  std::size_t planes = 0;
  std::vector<Point> corners;
  std::size_t clutter = 0;
  Noisy_u_prism(double noise, double clutter_share, std::uint64_t seed)
  {
    const std::vector<std::array<double, 2>> outline{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
    const double spacing = 0.05;
    const auto prism = psx::generate_prism(outline, 1., spacing, seed);
    std::mt19937_64 random(seed);
    std::normal_distribution<double> offset(0., noise * spacing);
    std::uniform_real_distribution<double> unit(0., 1.);
    set.add_normal_map();
    std::vector<Vector> face_normals;
    std::vector<double> face_offsets;
    for(std::size_t i = 0; i < prism.size(); ++i) {
      if(prism.labels[i] != psx::Feature_label::face) {
        corners.push_back(prism.points[i]);
        continue;
      }
      const Vector& n = prism.normals[i];
      const double d = (prism.points[i] - CGAL::ORIGIN) * n;
      std::size_t f = 0;
      while(f < face_normals.size() && !(face_normals[f] * n > 1. - 1e-9 && std::abs(face_offsets[f] - d) < 1e-9))
        ++f;
      if(f == face_normals.size()) {
        face_normals.push_back(n);
        face_offsets.push_back(d);
      }
      set.insert(prism.points[i] + offset(random) * n, unit(random) < 0.5 ? n : -n);
      face.push_back(int(f));
    }
    planes = face_normals.size();
    clutter = std::size_t(clutter_share * double(set.size()));
    std::normal_distribution<double> gaussian(0., 1.);
    for(std::size_t c = 0; c < clutter; ++c) {
      const Vector n(gaussian(random), gaussian(random), gaussian(random));
      set.insert(Point(3. * unit(random), 3. * unit(random), unit(random)), n / std::sqrt(n.squared_length()));
      face.push_back(-1);
    }
  }
};
} // namespace

TEST_CASE("VSA on a scan-like sample: noise, normals of either sign and clutter give one proxy per plane",
          "[vsa]")
{
  const Noisy_u_prism scan(0.3, 0.03, 11);
  REQUIRE(scan.corners.size() == 16);
  REQUIRE(scan.planes == 9);
  Point_set set = scan.set;
  auto proxy = set.add_property_map<int>("proxy", 0).first;
  for(unsigned seed = 0; seed < 3; ++seed) {
    const psx::Vsa_segmentation result = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
      set, psx::parameters::normal_map(set.normal_map()).random_seed(seed).vsa_proxy_map(proxy));
    INFO("seed " << seed << ": " << result.proxies.size() << " proxies after " << result.floods << " floods, "
                 << result.unassigned_points << " unassigned");
    // The U has 10 faces on 9 planes: its walls y = 3 on either side of the notch are one plane,
    // one proxy although their regions do not touch.
    CHECK(result.proxies.size() == 9);
    CHECK(result.stop == psx::Vsa_stop::converged);
    // Each true plane lies in one proxy (all but 1 % of its points), the two coplanar walls
    // too, and the clutter mostly stays unassigned (-1 in the proxy map).
    std::vector<std::map<int, std::size_t>> proxies_of_face(scan.planes);
    std::size_t clutter_unassigned = 0, face_unassigned = 0, i = 0;
    for(const auto item : set) {
      const int label = proxy[item];
      CHECK(label == (result.labels[i] == psx::Vsa_segmentation::unassigned ? -1 : int(result.labels[i])));
      if(scan.face[i] < 0)
        clutter_unassigned += label < 0;
      else {
        face_unassigned += label < 0;
        ++proxies_of_face[std::size_t(scan.face[i])][label];
      }
      ++i;
    }
    CHECK(result.unassigned_points == clutter_unassigned + face_unassigned);
    CHECK(double(clutter_unassigned) >= 0.8 * double(scan.clutter));
    CHECK(double(face_unassigned) <= 0.01 * double(set.size() - scan.clutter));
    std::vector<int> main_proxy;
    for(const auto& counts : proxies_of_face) {
      std::size_t total = 0;
      for(const auto& [label, count] : counts)
        total += count;
      REQUIRE_FALSE(counts.empty());
      const auto best = std::max_element(counts.begin(), counts.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
      CHECK(best->first >= 0);
      CHECK(double(best->second) >= 0.99 * double(total));
      main_proxy.push_back(best->first);
    }
    std::set<int> distinct(main_proxy.begin(), main_proxy.end());
    CHECK(distinct.size() == 9);
  }
  // The thesis's metric on the same points: oriented normals of random sign and clutter break
  // the faces into many proxies.
  const psx::Vsa_segmentation thesis = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(set.normal_map())
           .vsa_metric(psx::Vsa_metric::normal)
           .vsa_kappa_measure(psx::Vsa_kappa_measure::mean)
           .vsa_kappa(0.1));
  CHECK(thesis.unassigned_points == 0);
  CHECK(thesis.proxies.size() > 30);
}

TEST_CASE("VSA plane metric: parameters are checked, degenerate inputs have a documented result", "[vsa]")
{
  const auto box = psx::generate_prism({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1., 0.1, 3);
  Point_set set;
  set.add_normal_map();
  for(std::size_t i = 0; i < box.size(); ++i)
    set.insert(box.points[i], box.normals[i]);
  const auto nm = set.normal_map();
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_distance_scale(0.)),
                    Contains("`vsa_distance_scale`"));
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_distance_scale(NAN)),
                    Contains("`vsa_distance_scale`"));
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_outlier_threshold(0.)),
                    Contains("`vsa_outlier_threshold`"));
  CHECK_THROWS_WITH(psx::vsa_segment_point_set<CGAL::Sequential_tag>(set, psx::parameters::normal_map(nm).vsa_min_region_size(0)),
                    Contains("`vsa_min_region_size`"));
  // Every point at one place: h falls back to 1, the one proxy holds them all.
  Point_set same;
  same.add_normal_map();
  for(int i = 0; i < 20; ++i)
    same.insert(Point(1., 2., 3.), Vector(0., 0., i % 2 ? 1. : -1.));
  const auto one = psx::vsa_segment_point_set<CGAL::Sequential_tag>(same, psx::parameters::normal_map(same.normal_map()));
  CHECK(one.proxies.size() == 1);
  CHECK(one.unassigned_points == 0);
  CHECK(one.distance_scale == 1.);
  CHECK(one.stop == psx::Vsa_stop::converged);
  // A region below the smallest size is released unless it is the last one: with a smallest
  // size above the point count, one proxy stays and keeps its points.
  const auto last = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(nm).vsa_min_region_size(set.size() + 1));
  CHECK(last.proxies.size() == 1);
  CHECK(last.proxies[0].size + last.unassigned_points == set.size());
  // τ = infinity: every point the flood reaches is taken.
  const auto all = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    set, psx::parameters::normal_map(nm).vsa_outlier_threshold(std::numeric_limits<double>::infinity()));
  CHECK(all.unassigned_points == 0);
  CHECK(all.proxies.size() == 6);
}

TEST_CASE("VSA on a synthetic scan of an L-shaped building: its 8 planes from PCA normals, and its corners",
          "[vsa]")
{
  // Noise 0.3 spacing along the normals, density 3:1, 3 % clutter, no input normals.
  const auto scan = psx::generate_l_building_scan(0.1, 0.3, 3., 0.03, 5);
  REQUIRE(scan.planes.size() == 8);
  REQUIRE(scan.corners.size() == 12);
  const Point_set set = with_pca_normals(scan.points);
  const double diagonal = diagonal_of(scan.corners);
  for(unsigned seed = 0; seed < 3; ++seed) {
    const psx::Vsa_segmentation result = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
      set, psx::parameters::normal_map(set.normal_map()).random_seed(seed));
    std::vector<int> ours, truth;
    for(std::size_t i = 0; i < set.size(); ++i)
      if(scan.plane[i] >= 0) {
        ours.push_back(result.labels[i] == psx::Vsa_segmentation::unassigned ? -1 : int(result.labels[i]));
        truth.push_back(scan.plane[i]);
      }
    const double ari = psx::adjusted_rand_index(ours, truth);
    INFO("seed " << seed << ": " << result.proxies.size() << " proxies after " << result.floods << " floods ("
                 << psx::to_string(result.stop) << "), " << result.unassigned_points << " unassigned, ARI " << ari);
    CHECK(result.proxies.size() >= 8);
    CHECK(result.proxies.size() <= 10);
    CHECK(result.stop == psx::Vsa_stop::converged);
    CHECK(ari >= 0.9);
#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC) || defined(CGAL_USE_GLPK)
    const psx::Vsa_reconstruction model =
      psx::vsa_reconstruct_surface(set, result, psx::parameters::normal_map(set.normal_map()));
    INFO("reconstruction: " << psx::to_string(model.method) << ", " << model.failure);
    REQUIRE(model.usable());
    CHECK(model.closed);
    CHECK_FALSE(model.self_intersecting);
    double worst = 0.;
    for(const Point& corner : scan.corners) {
      const std::vector<Point> vertices(model.polygon_mesh.points().begin(), model.polygon_mesh.points().end());
      worst = std::max(worst, distance_to_nearest(corner, vertices));
    }
    CHECK(worst <= 0.01 * diagonal);
#endif
  }
}

TEST_CASE("vsa_segmentation_from_labels: the true planes of a synthetic scan, fitted, with their adjacency", "[vsa]")
{
  const auto scan = psx::generate_l_building_scan(0.1, 0.3, 3., 0.03, 7);
  const Point_set set = with_pca_normals(scan.points);
  const psx::Vsa_segmentation given = psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(
    set, scan.plane, psx::parameters::normal_map(set.normal_map()));

  REQUIRE(given.proxies.size() == scan.planes.size());
  CHECK(given.unassigned_points == std::size_t(std::count(scan.plane.begin(), scan.plane.end(), -1)));
  CHECK(given.floods == 0);
  CHECK(given.stop == psx::Vsa_stop::converged);
  CHECK(given.distance_scale == Approx(0.01 * psx::internal::bbox_diagonal(
                                         CGAL::bbox_3(scan.points.begin(), scan.points.end()))));
  for(std::size_t l = 0; l < scan.planes.size(); ++l) {
    const auto& [normal, offset] = scan.planes[l];
    const psx::Vsa_proxy& proxy = given.proxies[l];
    const Vector fitted(proxy.normal[0], proxy.normal[1], proxy.normal[2]);
    const Point center(proxy.center[0], proxy.center[1], proxy.center[2]);
    INFO("plane " << l << ": fitted normal " << fitted << ", center " << center);
    CHECK(std::abs(fitted * normal) >= std::cos(0.5 * psx::internal::pi / 180.));
    // The noise is 0.03 along the normal: the centroid of thousands of samples is far closer.
    CHECK(std::abs(normal * (center - CGAL::ORIGIN) - offset) <= 0.005);
    CHECK(proxy.size == std::size_t(std::count(scan.plane.begin(), scan.plane.end(), int(l))));
    CHECK(proxy.energy > 0.);
  }
  // The true adjacency: two planes are neighbors when they share an edge, i.e. two corners.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> shared_corners;
  for(const Point& corner : scan.corners) {
    std::vector<std::uint32_t> on;
    for(std::uint32_t l = 0; l < scan.planes.size(); ++l)
      if(std::abs(scan.planes[l].first * (corner - CGAL::ORIGIN) - scan.planes[l].second) < 1e-9)
        on.push_back(l);
    for(std::size_t a = 0; a < on.size(); ++a)
      for(std::size_t b = a + 1; b < on.size(); ++b)
        ++shared_corners[{on[a], on[b]}];
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> truth;
  for(const auto& [pair, count] : shared_corners)
    if(count >= 2)
      truth.push_back(pair);
  CHECK(truth.size() == 18); // 6 walls in a ring, each on the ground and under the roof
  CHECK(given.adjacency == truth);
}

TEST_CASE("vsa_segmentation_from_labels: empty labels, negative labels, and bad input", "[vsa]")
{
  Point_set set;
  set.add_normal_map();
  for(int i = 0; i < 5; ++i)
    for(int j = 0; j < 5; ++j)
      set.insert(Point(i, j, 0.), Vector(0., 0., 2.));
  // Label 1 has no point; the first row is unassigned.
  std::vector<int> labels(set.size(), 2);
  std::fill(labels.begin(), labels.begin() + 5, -3);
  const auto np = psx::parameters::normal_map(set.normal_map());
  const psx::Vsa_segmentation s = psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(set, labels, np);
  REQUIRE(s.proxies.size() == 3);
  CHECK(s.proxies[0].size == 0);
  CHECK(s.proxies[1].size == 0);
  CHECK(s.proxies[1].normal == std::array<double, 3>{0., 0., 0.});
  CHECK(s.proxies[2].size == 20);
  CHECK(s.proxies[2].seed == 5);
  CHECK(s.proxies[2].normal[2] == Approx(1.));
  CHECK(s.proxies[2].energy == Approx(0.).margin(1e-12));
  CHECK(s.unassigned_points == 5);
  CHECK(s.labels[0] == psx::Vsa_segmentation::unassigned);
  CHECK(s.adjacency.empty());
  CHECK(s.components == 1);

  labels.pop_back();
  CHECK_THROWS_WITH(psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(set, labels, np), Contains("labels"));
  labels.push_back(0);
  CHECK_THROWS_WITH(psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(
                      set, labels, np.vsa_distance_scale(-1.)), Contains("vsa_distance_scale"));
  const std::vector<long long> huge(set.size(), 1ll << 40);
  CHECK_THROWS_WITH(psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(set, huge, np), Contains("labels"));
}

TEST_CASE("merge_coplanar_faces: a cube cut into 24 quads is 6 quads again; an annulus stays cut", "[vsa]")
{
  // The unit cube's faces, each cut into 2 x 2 quads: 26 points (corners, edge midpoints, face
  // centers), 24 quads, oriented outward.
  std::vector<Point> points;
  std::map<std::array<int, 3>, std::size_t> index; // doubled coordinates
  const auto at = [&](std::array<int, 3> c) {
    const auto found = index.find(c);
    if(found != index.end())
      return found->second;
    points.emplace_back(0.5 * c[0], 0.5 * c[1], 0.5 * c[2]);
    return index[c] = points.size() - 1;
  };
  std::vector<std::vector<std::size_t>> polygons;
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for(int i = 0; i < 2; ++i)
        for(int j = 0; j < 2; ++j) {
          std::vector<std::size_t> quad;
          for(const auto& [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
            std::array<int, 3> c{};
            c[axis] = 2 * side;
            c[u] = i + du;
            c[v] = j + dv;
            quad.push_back(at(c));
          }
          if(side == 0)
            std::reverse(quad.begin(), quad.end());
          polygons.push_back(quad);
        }
    }
  REQUIRE(points.size() == 26);
  REQUIRE(polygons.size() == 24);
  psx::internal::merge_coplanar_faces(points, polygons);
  REQUIRE(polygons.size() == 6);
  std::set<std::size_t> used;
  for(const auto& face : polygons) {
    CHECK(face.size() == 4); // the edge midpoints, straight between two faces, are dropped
    used.insert(face.begin(), face.end());
  }
  CHECK(used.size() == 8);
  for(std::size_t v : used) // the cube's corners only
    for(double c : {points[v].x(), points[v].y(), points[v].z()})
      CHECK((c == 0. || c == 1.));

  // A 3 x 3 grid of unit squares without its middle one: one plane, but an annulus, which one
  // polygon cannot be: kept as it was.
  std::vector<Point> grid;
  for(int y = 0; y < 4; ++y)
    for(int x = 0; x < 4; ++x)
      grid.emplace_back(x, y, 0.);
  std::vector<std::vector<std::size_t>> ring;
  for(std::size_t y = 0; y < 3; ++y)
    for(std::size_t x = 0; x < 3; ++x)
      if(x != 1 || y != 1)
        ring.push_back({4 * y + x, 4 * y + x + 1, 4 * (y + 1) + x + 1, 4 * (y + 1) + x});
  const auto before = ring;
  psx::internal::merge_coplanar_faces(grid, ring);
  CHECK(ring == before);
}

TEST_CASE("vsa_reconstruct_surface with PolyFit: one polygon per plane, the same model call after call", "[vsa][mip]")
{
  const auto scan = psx::generate_l_building_scan(0.2, 0.3, 3., 0.03, 3);
  const Point_set set = with_pca_normals(scan.points);
  const auto given = psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(
    set, scan.plane, psx::parameters::normal_map(set.normal_map()));
  const auto first = psx::vsa_reconstruct_surface(
    set, given, psx::parameters::normal_map(set.normal_map()).vsa_reconstruction(psx::Vsa_reconstruction_method::polyfit));
  std::vector<std::vector<int>> heap(7, std::vector<int>(1000)); // the second call sees other addresses
  const auto second = psx::vsa_reconstruct_surface(
    set, given, psx::parameters::normal_map(set.normal_map()).vsa_reconstruction(psx::Vsa_reconstruction_method::polyfit));
#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC) || defined(CGAL_USE_GLPK)
  INFO(first.failure);
  REQUIRE(first.usable());
  CHECK(first.polygon_mesh.number_of_faces() == 8); // one polygon per plane of the L building
  CHECK(second.polygon_mesh.number_of_faces() == first.polygon_mesh.number_of_faces());
  // The same 12 corners, up to rounding: PolyFit numbers and constructs them in an order of
  // its own (its containers are keyed by addresses), which may differ from call to call.
  const std::vector<Point> a(first.polygon_mesh.points().begin(), first.polygon_mesh.points().end());
  const std::vector<Point> b(second.polygon_mesh.points().begin(), second.polygon_mesh.points().end());
  CHECK(a.size() == 12);
  REQUIRE(b.size() == a.size());
  for(const Point& p : a)
    CHECK(distance_to_nearest(p, b) <= 1e-9);
#endif
}

TEST_CASE("estimate_vsa_parameters: no clutter on a plane, clutter in a cloud, kappa above a face's noise", "[vsa]")
{
  const auto np_of = [](const Point_set& set) { return psx::parameters::normal_map(set.normal_map()); };
  // A grid plane with exact normals: every neighborhood plane is exact, no normal scatters.
  Point_set plane;
  plane.add_normal_map();
  for(int i = 0; i < 40; ++i)
    for(int j = 0; j < 40; ++j)
      plane.insert(Point(0.1 * i, 0.1 * j, 0.), Vector(0., 0., (i + j) % 2 ? 1. : -3.)); // either sign, any length
  const psx::Vsa_parameter_estimate flat = psx::estimate_vsa_parameters<CGAL::Sequential_tag>(plane, np_of(plane));
  CHECK(flat.plane_deviation == Approx(0.).margin(1e-12));
  CHECK(flat.clutter_share == 0.);
  CHECK(flat.kappa == psx::defaults::vsa_kappa);
  CHECK(flat.outlier_threshold == std::numeric_limits<double>::infinity());

  // The plane with 30 % more points at random in its box, with random normals: clutter.
  Point_set cluttered = plane;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1., 1.);
  for(int c = 0; c < 480; ++c)
    cluttered.insert(Point(2. + 2. * unit(random), 2. + 2. * unit(random), unit(random)),
                     Vector(unit(random), unit(random), unit(random) + 1e-3));
  const psx::Vsa_parameter_estimate mixed = psx::estimate_vsa_parameters<CGAL::Sequential_tag>(cluttered, np_of(cluttered));
  INFO("clutter share " << mixed.clutter_share);
  CHECK(mixed.clutter_share > psx::defaults::vsa_auto_clutter_share);
  CHECK(mixed.clutter_share < 0.3); // at most the clutter itself
  CHECK(mixed.outlier_threshold == psx::defaults::vsa_outlier_threshold);

  // A face with Gaussian noise of 3 h along its exact normal: the default κ cuts it into
  // layers, the estimated one keeps it one proxy.
  Point_set noisy;
  noisy.add_normal_map();
  std::normal_distribution<double> offset(0., 0.03);
  for(int i = 0; i < 60; ++i)
    for(int j = 0; j < 60; ++j)
      noisy.insert(Point(0.1 * i, 0.1 * j, offset(random)), Vector(0., 0., 1.));
  const auto np = np_of(noisy).vsa_distance_scale(0.01);
  const psx::Vsa_parameter_estimate rough = psx::estimate_vsa_parameters<CGAL::Sequential_tag>(noisy, np);
  INFO("median deviation " << rough.plane_deviation << ", kappa " << rough.kappa);
  // Hand-computed: 9 (the mean squared offset in units of h) x 0.455 x 8/11, about 3.
  CHECK(rough.plane_deviation == Approx(3.).epsilon(0.25));
  CHECK(rough.kappa == Approx(psx::defaults::vsa_auto_kappa_per_deviation * rough.plane_deviation));
  CHECK(rough.clutter_share == 0.);
  CHECK(rough.outlier_threshold == psx::defaults::vsa_outlier_threshold); // noisy: not a CAD sample
  // κ alone compared (every point assigned in both runs).
  const auto all_assigned = np.vsa_outlier_threshold(std::numeric_limits<double>::infinity());
  const psx::Vsa_segmentation by_default = psx::vsa_segment_point_set<CGAL::Sequential_tag>(noisy, all_assigned);
  const psx::Vsa_segmentation estimated =
    psx::vsa_segment_point_set<CGAL::Sequential_tag>(noisy, all_assigned.vsa_kappa(rough.kappa));
  INFO("default: " << by_default.proxies.size() << " proxies, estimated: " << estimated.proxies.size());
  CHECK(by_default.proxies.size() > 1);
  CHECK(estimated.proxies.size() == 1);
  CHECK(estimated.unassigned_points == 0);

  Point_set empty;
  empty.add_normal_map();
  CHECK_THROWS_AS(psx::estimate_vsa_parameters<CGAL::Sequential_tag>(empty, np_of(empty)), psx::Invalid_input_data);
  CHECK_THROWS_WITH(psx::estimate_vsa_parameters<CGAL::Sequential_tag>(plane, np_of(plane).vsa_distance_scale(0.)),
                    Contains("vsa_distance_scale"));
}
