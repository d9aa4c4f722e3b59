// Shape-aware neighborhoods (thesis §1.3-1.4): sigmoid, weights, covariance, measures, selection.
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
constexpr double inf = std::numeric_limits<double>::infinity();

TEST_CASE("cosine sigmoid: values, limits and continuity (Definition 1)", "[shape_aware]")
{
  // a = 0.5, b = 2: a' = 0.75, the cosine reaches 1/2 halfway at 0.625.
  REQUIRE(psx::cosine_sigmoid(0.4, 0.5, 2.) == 0.);
  REQUIRE(psx::cosine_sigmoid(0.5, 0.5, 2.) == Approx(0.).margin(1e-15));
  REQUIRE(psx::cosine_sigmoid(0.625, 0.5, 2.) == Approx(0.5).epsilon(1e-12));
  REQUIRE(psx::cosine_sigmoid(0.75, 0.5, 2.) == 1.);
  REQUIRE(psx::cosine_sigmoid(1.0, 0.5, 2.) == 1.);
  // b = infinity: a sharp step at a.
  REQUIRE(psx::cosine_sigmoid(0.8999, 0.9, inf) == 0.);
  REQUIRE(psx::cosine_sigmoid(0.9, 0.9, inf) == 1.);
  // a = 0, b = 1: the full half wave over [0, 1].
  REQUIRE(psx::cosine_sigmoid(0.25, 0., 1.) == Approx(0.5 - 0.5 * std::cos(M_PI / 4)).epsilon(1e-12));
  // Continuity at a and a' and monotonicity, for several (a, b).
  for(double a : {0., 0.25, 0.75, 0.9})
    for(double b : {1., 2., 4.}) {
      const double a_prime = (1. - a) / b + a;
      INFO("a " << a << " b " << b);
      REQUIRE(psx::cosine_sigmoid(std::min(1., a + 1e-9), a, b) == Approx(0.).margin(1e-6));
      REQUIRE(psx::cosine_sigmoid(a_prime - 1e-9, a, b) == Approx(1.).margin(1e-6));
      double previous = 0.;
      for(int s = 0; s <= 1000; ++s) {
        const double v = psx::cosine_sigmoid(s / 1000., a, b);
        REQUIRE(v >= previous - 1e-15);
        previous = v;
      }
      // The cosine ramp of Definition 1 is symmetric about the middle of [a, a'].
      if(a_prime > a)
        REQUIRE(psx::cosine_sigmoid(0.5 * (a + a_prime), a, b) == Approx(0.5).margin(1e-12));
    }
}

TEST_CASE("shape-aware weights (1.13) of equal, orthogonal and opposite normals", "[shape_aware]")
{
  const Vector up(0, 0, 1), side(1, 0, 0), down(0, 0, -1);
  REQUIRE(psx::shape_aware_weight(up, up, 0.75, 1.) == 1.);
  REQUIRE(psx::shape_aware_weight(up, down, 0., 1.) == 0.);
  // Orthogonal normals map to x = 1/2: below a = 0.75 so weight 0; with a = 0, b = 1: 1/2.
  REQUIRE(psx::shape_aware_weight(up, side, 0.75, 1.) == 0.);
  REQUIRE(psx::shape_aware_weight(up, side, 0., 1.) == Approx(0.5).epsilon(1e-12));
  // a = 0, b = infinity: every neighbor weighs 1 (the unweighted case of [WJM14]).
  REQUIRE(psx::shape_aware_weight(up, down, 0., inf) == 1.);
}

TEST_CASE("bad sigmoid parameters throw, naming them", "[shape_aware][errors]")
{
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_WITH(psx::cosine_sigmoid(0.5, 1., 1.), Contains("`sigmoid_a`"));
  REQUIRE_THROWS_WITH(psx::cosine_sigmoid(0.5, -0.1, 1.), Contains("`sigmoid_a`"));
  REQUIRE_THROWS_WITH(psx::cosine_sigmoid(0.5, 0.5, 0.5), Contains("`sigmoid_b`"));
  REQUIRE_THROWS_WITH(psx::cosine_sigmoid(0.5, 0.5, std::nan("")), Contains("`sigmoid_b`"));
  REQUIRE_THROWS_WITH(psx::cosine_sigmoid(1.5, 0.5, 1.), Contains("`x`"));
}

TEST_CASE("weighted covariance with unit weights equals Eigen's covariance", "[shape_aware]")
{
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0., 1.);
  std::vector<Point> points;
  Eigen::MatrixXd m(40, 3);
  for(int i = 0; i < 40; ++i) {
    points.emplace_back(100. + g(rng), -50. + 2. * g(rng), 0.1 * g(rng));
    m.row(i) << points.back().x(), points.back().y(), points.back().z();
  }
  const Eigen::MatrixXd centered = m.rowwise() - m.colwise().mean();
  const Eigen::Matrix3d expected = centered.transpose() * centered; // (1.9), unnormalized
  const auto c = psx::shape_aware_covariance(points, std::vector<double>(40, 1.));
  for(int r = 0; r < 3; ++r)
    for(int col = 0; col < 3; ++col)
      REQUIRE(c[3 * r + col] == Approx(expected(r, col)).margin(1e-9 * expected.norm()));
  // Weights scale the outer products but not the (plain) barycenter of (1.14).
  std::vector<double> w(40, 0.);
  w[0] = 2.;
  const auto single = psx::shape_aware_covariance(points, w);
  const Eigen::Vector3d d = centered.row(0).transpose();
  REQUIRE(single[0] == Approx(2. * d.x() * d.x()).epsilon(1e-9));
  REQUIRE(single[5] == Approx(2. * d.y() * d.z()).epsilon(1e-9));
}

TEST_CASE("eigen-entropy measures on configurations with known answers", "[shape_aware]")
{
  // Collinear: λ = (1, 0, 0): L = 1, P = S = 0, both entropies 0.
  auto line = psx::eigen_entropy_measures({1., 0., 0.});
  REQUIRE(line.linearity == 1.);
  REQUIRE(line.e_dim == 0.);
  REQUIRE(line.e_lambda == 0.);
  // Isotropic flat patch: λ = (1, 1, 0): P = 1, E^dim = 0, E^λ = ln 2.
  auto flat = psx::eigen_entropy_measures({1., 1., 0.});
  REQUIRE(flat.planarity == 1.);
  REQUIRE(flat.e_dim == 0.);
  REQUIRE(flat.e_lambda == Approx(std::log(2.)).epsilon(1e-14));
  // Isotropic cluster: S = 1, E^dim = 0, E^λ = ln 3 (its maximum).
  auto ball = psx::eigen_entropy_measures({2., 2., 2.});
  REQUIRE(ball.scattering == 1.);
  REQUIRE(ball.e_dim == 0.);
  REQUIRE(ball.e_lambda == Approx(std::log(3.)).epsilon(1e-14));
  // A generic case by hand: λ = (4, 2, 1): L = P = 1/2, S = 1/4.
  auto generic = psx::eigen_entropy_measures({1., 4., 2.});
  REQUIRE(generic.e_dim == Approx(std::log(2.) + 0.25 * std::log(4.)).epsilon(1e-14));
  REQUIRE(generic.e_lambda ==
          Approx(-(4. / 7) * std::log(4. / 7) - (2. / 7) * std::log(2. / 7) - (1. / 7) * std::log(1. / 7)).epsilon(1e-14));
  // Scale invariance, and the degenerate all-zero case.
  REQUIRE(psx::eigen_entropy_measures({4e6, 2e6, 1e6}).e_dim == Approx(generic.e_dim).epsilon(1e-14));
  REQUIRE(psx::eigen_entropy_measures({0., 0., 0.}).degenerate);
  REQUIRE(psx::eigen_entropy_measures({1., 1e-17, -1e-17}).e_lambda == Approx(0.).margin(1e-14));
}

TEST_CASE("closed-form eigenvalues agree with Eigen's solver", "[shape_aware]")
{
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0., 1.);
  for(int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d a;
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 3; ++c)
        a(r, c) = g(rng);
    Eigen::Matrix3d s = a * a.transpose();
    if(trial % 4 == 0) // rank-deficient, like a flat neighborhood
      s = a.col(0) * a.col(0).transpose() + a.col(1) * a.col(1).transpose();
    psx::internal::Symmetric_3x3 m{s(0, 0), s(0, 1), s(0, 2), s(1, 1), s(1, 2), s(2, 2)};
    const auto ours = psx::internal::symmetric_eigenvalues(m);
    const Eigen::Vector3d reference = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s).eigenvalues();
    for(int l = 0; l < 3; ++l)
      REQUIRE(ours[l] == Approx(reference(2 - l)).margin(1e-12 * reference(2)));
  }
}

TEST_CASE("size selection on a flat grid prefers planar neighborhoods", "[shape_aware]")
{
  const auto square = psx::generate_unit_square(psx::Square_sampling::grid, 15);
  const psx::Kd_tree_search<Kernel> search(square.points);
  const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(search, square.normals);
  REQUIRE(sizes.failed_points.empty());
  // Inner points of a grid: a k whose neighbors form a symmetric ring makes λ1 = λ2, λ3 = 0,
  // so E^dim = 0 exactly (k = 8: the first two rings).
  const std::size_t center = 7 * 15 + 7;
  REQUIRE(sizes.e_dim[center] == Approx(0.).margin(1e-12));
  REQUIRE(sizes.k_dim[center] == 8);
  REQUIRE(sizes.k_lambda[center] >= 6);
}

TEST_CASE("range overload on Point_set_3 equals the search overload and the documented defaults",
          "[shape_aware]")
{
  auto cube = psx::generate_cube(9);
  CGAL::Point_set_3<Point> points;
  points.add_normal_map();
  for(std::size_t i = 0; i < cube.size(); ++i)
    points.insert(cube.points[i], cube.normals[i]);
  const auto from_range = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    points, psx::parameters::normal_map(points.normal_map()));
  const psx::Kd_tree_search<Kernel> search(cube.points);
  const auto explicit_defaults = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
    search, cube.normals, psx::parameters::sigmoid_a(0.75).sigmoid_b(1.).k_min(6u).k_max(20u));
  REQUIRE(from_range.k_dim == explicit_defaults.k_dim);
  REQUIRE(from_range.e_lambda == explicit_defaults.e_lambda);
  // Another sigmoid changes the result exactly where the weights differ: a point whose 20
  // nearest all share its normal weighs them all 1 under either sigmoid, a point with a
  // neighbor across an edge (normals 90 degrees apart: weight 0 at a = 0.75, 1 at a = 0) not.
  const auto other = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    search, cube.normals, psx::parameters::sigmoid_a(0.).sigmoid_b(inf));
  std::vector<psx::Neighbor> nearest;
  std::size_t one_face = 0, across = 0, across_changed = 0;
  for(std::size_t i = 0; i < cube.size(); ++i) {
    search.k_nearest(i, 20, nearest);
    const bool same_normal = std::all_of(nearest.begin(), nearest.end(), [&](const psx::Neighbor& q) {
      return cube.normals[q.index] == cube.normals[i];
    });
    if(same_normal) {
      ++one_face;
      CHECK(other.e_dim[i] == from_range.e_dim[i]);
      CHECK(other.k_dim[i] == from_range.k_dim[i]);
    } else if(cube.labels[i] == psx::Feature_label::face) {
      ++across;
      across_changed += other.e_dim[i] != from_range.e_dim[i];
    }
  }
  REQUIRE(one_face > 0);
  REQUIRE(across > 0);
  CHECK(across_changed > across / 2);
}

TEST_CASE("the reach map holds each point's k_max-th neighbor distance, infinite in too small a set",
          "[shape_aware]")
{
  // What a tiled run checks its halos with. Brute force on a noisy sphere, through both
  // overloads (the search's map is keyed by the index); the sizes do not change with the map.
  auto sphere = psx::generate_sphere(400, 1., 31);
  psx::add_gaussian_noise(sphere, 0.2, psx::Noise_direction::random, 31);
  const std::size_t k_max = 12, n = sphere.size();
  CGAL::Point_set_3<Point> points;
  points.add_normal_map();
  for(std::size_t i = 0; i < n; ++i)
    points.insert(sphere.points[i], sphere.normals[i]);
  auto by_item = points.add_property_map<double>("reach", -1.).first;
  const auto from_range = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
    points, psx::parameters::normal_map(points.normal_map()).k_max(k_max).neighborhood_reach_map(by_item));
  const psx::Kd_tree_search<Kernel> search(sphere.points);
  std::vector<double> by_index(n, -1.);
  const auto from_search = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    search, sphere.normals, psx::parameters::k_max(k_max).neighborhood_reach_map(CGAL::make_property_map(by_index)));
  const auto plain = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    search, sphere.normals, psx::parameters::k_max(k_max));
  REQUIRE(from_range.k_dim == plain.k_dim);
  REQUIRE(from_search.e_lambda == plain.e_lambda);
  for(std::size_t i = 0; i < n; ++i) {
    std::vector<double> distances;
    for(std::size_t j = 0; j < n; ++j)
      if(j != i)
        distances.push_back(std::sqrt(CGAL::squared_distance(sphere.points[i], sphere.points[j])));
    std::nth_element(distances.begin(), distances.begin() + std::ptrdiff_t(k_max - 1), distances.end());
    REQUIRE(by_index[i] == Approx(distances[k_max - 1]).epsilon(1e-14));
    REQUIRE(by_item[CGAL::Point_set_3<Point>::Index(std::uint32_t(i))] == by_index[i]);
  }
  // k_max points hold k_max - 1 others: the choice would change with any point added.
  std::vector<Point> few(sphere.points.begin(), sphere.points.begin() + std::ptrdiff_t(k_max));
  std::vector<double> few_reach(k_max, -1.);
  psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    psx::Kd_tree_search<Kernel>(few), std::vector<Vector>(sphere.normals.begin(), sphere.normals.begin() + std::ptrdiff_t(k_max)),
    psx::parameters::k_max(k_max).neighborhood_reach_map(CGAL::make_property_map(few_reach)));
  REQUIRE(std::all_of(few_reach.begin(), few_reach.end(), [](double r) { return r == inf; }));
}

TEST_CASE("points whose neighborhoods all degenerate are reported", "[shape_aware][degenerate]")
{
  // Two planes with opposite normals: with a high cut-off only same-side neighbors count, and a
  // single stray point with a normal unlike any other has no neighbor of positive weight.
  auto planes = psx::generate_parallel_planes(8, 0.05);
  planes.points.emplace_back(0.5, 0.5, 0.025);
  planes.normals.emplace_back(1., 0., 0.);
  const psx::Kd_tree_search<Kernel> search(planes.points);
  const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    search, planes.normals, psx::parameters::sigmoid_a(0.9).sigmoid_b(inf));
  REQUIRE(sizes.failed_points == std::vector<std::size_t>{planes.points.size() - 1});
  REQUIRE(sizes.k_dim.back() == 0);
  REQUIRE(std::isnan(sizes.e_dim.back()));
  REQUIRE(sizes.e_dim_statistics().count == planes.points.size() - 1);
  // Fewer points than k_min + 1: every point fails.
  const psx::Kd_tree_search<Kernel> tiny(std::vector<Point>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const auto none = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    tiny, std::vector<Vector>(3, Vector(0, 0, 1)));
  REQUIRE(none.failed_points.size() == 3);
}

TEST_CASE("bad input to the size selection throws and leaves the input alone", "[shape_aware][errors]")
{
  using Catch::Matchers::Contains;
  const auto cube = psx::generate_cube(5);
  const psx::Kd_tree_search<Kernel> search(cube.points);
  auto select = [&](const auto& np) {
    return psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(search, cube.normals, np);
  };
  REQUIRE_THROWS_WITH(select(psx::parameters::sigmoid_a(1.)), Contains("`sigmoid_a`"));
  REQUIRE_THROWS_WITH(select(psx::parameters::sigmoid_b(0.9)), Contains("`sigmoid_b`"));
  REQUIRE_THROWS_WITH(select(psx::parameters::k_min(1u)), Contains("`k_min`"));
  REQUIRE_THROWS_WITH(select(psx::parameters::k_min(8u).k_max(7u)), Contains("`k_max`"));
  auto normals = cube.normals;
  normals[3] = Vector(0, 0, 0);
  REQUIRE_THROWS_WITH(psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(search, normals),
                      Contains("`normal_map`") && Contains("index 3"));
  REQUIRE_THROWS_WITH(psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
                        search, std::vector<Vector>(2, Vector(0, 0, 1))),
                      Contains("`normals`"));
  CGAL::Point_set_3<Point> points;
  points.add_normal_map();
  points.insert(Point(0, 0, 0), Vector(0, 0, 1));
  points.insert(Point(std::nan(""), 0, 0), Vector(0, 0, 1));
  REQUIRE_THROWS_WITH(psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
                        points, psx::parameters::normal_map(points.normal_map())),
                      Contains("`points`"));
  REQUIRE(std::isnan(points.point(*(points.begin() + 1)).x())); // untouched
  CGAL::Point_set_3<Point> empty;
  empty.add_normal_map();
  REQUIRE_THROWS_WITH(psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
                        empty, psx::parameters::normal_map(empty.normal_map())),
                      Contains("`points`"));
}

TEST_CASE("fandisk reproduces thesis Table B.2 within 1 %", "[shape_aware][thesis]")
{
  // CGAL's fandisk.off is the thesis's model (6,475 vertices); vertex normals are the plain mean
  // of the incident face normals.
  const std::string path = std::string(PSX_DATA_DIR) + "/meshes/fandisk.off";
  CGAL::Surface_mesh<Point> mesh;
  REQUIRE(CGAL::IO::read_polygon_mesh(path, mesh));
  REQUIRE(mesh.number_of_vertices() == 6475);
  const std::vector<Vector> normals = psx::compute_mean_face_normals_at_vertices(mesh);
  const std::vector<Point> points(mesh.points().begin(), mesh.points().end());
  const psx::Kd_tree_search<Kernel> search(points);
  struct Row { double a, b, e_dim_avg, e_dim_sd, e_lambda_avg, e_lambda_sd; };
  // Averages and standard deviations of Table B.2.
  for(const Row& row : {Row{0., inf, 0.3549, 0.2262, 0.6527, 0.0747},
                        Row{0.75, 1., 0.3113, 0.1744, 0.6334, 0.0489},
                        Row{0.9, 1., 0.2776, 0.138, 0.5875, 0.1021}}) {
    INFO("a " << row.a << " b " << row.b);
    const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
      search, normals, psx::parameters::sigmoid_a(row.a).sigmoid_b(row.b));
    REQUIRE(sizes.failed_points.empty());
    const auto dim = sizes.e_dim_statistics();
    const auto lambda = sizes.e_lambda_statistics();
    REQUIRE(dim.mean == Approx(row.e_dim_avg).epsilon(0.01));
    REQUIRE(lambda.mean == Approx(row.e_lambda_avg).epsilon(0.01));
    REQUIRE(lambda.standard_deviation == Approx(row.e_lambda_sd).epsilon(0.03)); // 4 printed digits
    REQUIRE(dim.standard_deviation == Approx(row.e_dim_sd).epsilon(0.03));
  }
}
