// Algorithm 5 (thesis ch. 8) on a noisy cube and a noisy sphere against ground truth, its
// bounds, and its input contract.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/bilateral_smooth_point_set.h>

#include <catch2/catch.hpp>

#include <cmath>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Mesh = CGAL::Surface_mesh<Point>;
using Catch::Matchers::Contains;

namespace {
// Distance to the surface of the cube [-1/2, 1/2]^3.
double distance_to_cube(const Point& p)
{
  const double a[3] = {std::abs(p.x()) - 0.5, std::abs(p.y()) - 0.5, std::abs(p.z()) - 0.5};
  const double outside = std::sqrt(std::pow(std::max(a[0], 0.), 2) + std::pow(std::max(a[1], 0.), 2) +
                                   std::pow(std::max(a[2], 0.), 2));
  return outside > 0. ? outside : -std::max({a[0], a[1], a[2]});
}
std::vector<Vector> normals_of(const Point_set& set)
{
  return std::vector<Vector>(set.normals().begin(), set.normals().end());
}
Point_set with_normals(const std::vector<Point>& points, const std::vector<Vector>& normals)
{
  Point_set set;
  set.add_normal_map();
  for(std::size_t i = 0; i < points.size(); ++i)
    set.insert(points[i], normals[i]);
  return set;
}
} // namespace

TEST_CASE("NVT denoising of a noisy cube: closer to the surface, better normals away from edges", "[nvt_denoise]")
{
  auto cube = psx::generate_cube(21);
  const double spacing = psx::add_gaussian_noise(cube, 0.3, psx::Noise_direction::along_normal, 31);
  const std::vector<Point> noisy = cube.points;
  const std::vector<Vector> pca = psx::internal::oriented_pca_normals(noisy, 16);
  Point_set set = with_normals(noisy, pca);
  auto feature = set.add_property_map<int>("feature", -1).first;
  // The thesis's stages 2 and 3 (8.8)-(8.10), whose classes this test counts.
  const auto thesis = psx::parameters::nvt_features(psx::Nvt_features::covariance);
  const psx::Nvt_denoising_summary summary = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
    set, thesis.normal_map(set.normal_map()).nvt_feature_map(feature));
  REQUIRE(summary.completed);
  CHECK(set.size() == noisy.size());
  // Away from the edges (2 l from every edge) the exact normal is the face's.
  std::vector<bool> far_from_edges(noisy.size());
  for(std::size_t i = 0; i < noisy.size(); ++i) {
    std::array<double, 3> a{std::abs(cube.points[i].x()), std::abs(cube.points[i].y()), std::abs(cube.points[i].z())};
    std::sort(a.begin(), a.end());
    far_from_edges[i] = 0.5 - a[1] > 2. * spacing;
  }
  // The mean absolute distance to the cube, and the MAD (8.20) away from the edges.
  const auto mad_far_from_edges = [&](const std::vector<double>& degrees) {
    double sum = 0.;
    std::size_t count = 0;
    for(std::size_t i = 0; i < degrees.size(); ++i)
      if(far_from_edges[i]) {
        sum += degrees[i];
        ++count;
      }
    return sum / double(count);
  };
  const auto mean_distance = [](const auto& points) {
    double sum = 0.;
    for(const Point& p : points)
      sum += std::abs(distance_to_cube(p));
    return sum / double(points.size());
  };
  const auto score = [&](const Point_set& result) {
    return std::make_pair(mean_distance(result.points()),
                          mad_far_from_edges(psx::angular_deviations(result.normals(), cube.normals)));
  };
  const double before = mean_distance(noisy);
  const double mad_pca = mad_far_from_edges(psx::angular_deviations(pca, cube.normals));
  const auto [after, mad_ours] = score(set);
  std::size_t nb_edge_labels = 0, nb_corner_labels = 0;
  for(std::size_t i = 0; i < noisy.size(); ++i) {
    const Point_set::Index index(static_cast<Point_set::Index::size_type>(i));
    nb_edge_labels += feature[index] == int(psx::Feature_label::edge);
    nb_corner_labels += feature[index] == int(psx::Feature_label::corner);
    // ν holds: no point ends farther than ν from its input position.
    CHECK(std::sqrt(CGAL::squared_distance(noisy[i], set.point(index))) <= summary.nu * (1. + 1e-12));
  }
  // The written classes are the ones the summary counts.
  CHECK(nb_edge_labels == summary.edges);
  CHECK(nb_corner_labels == summary.corners);
  INFO("mean distance " << before << " -> " << after << "; MAD away from edges: PCA " << mad_pca << " deg, ours "
                        << mad_ours << " deg; eps " << summary.epsilon << ", corners " << summary.corners << ", edges "
                        << summary.edges);
  CHECK(after <= 0.6 * before);
  CHECK(mad_ours <= 0.7 * mad_pca);
  CHECK(summary.edges > 0);
  CHECK(summary.corners > 0);

  // The automatic τ (§8.3.1) lands in the thesis's range for synthetic data and keeps the floors.
  Point_set automatic = with_normals(noisy, pca);
  const auto chosen = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
    automatic, thesis.normal_map(automatic.normal_map()).nvt_automatic_tau(true));
  const auto [after_automatic, mad_automatic] = score(automatic);
  INFO("automatic tau " << chosen.tau << ": mean distance " << after_automatic << ", MAD away from edges "
                        << mad_automatic << " deg");
  CHECK(chosen.tau > 0.1);
  CHECK(chosen.tau < 0.4);
  CHECK(after_automatic <= 0.6 * before);
  CHECK(mad_automatic <= 0.7 * mad_pca);
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
                      automatic, psx::parameters::normal_map(automatic.normal_map()).nvt_automatic_tau(true).nvt_tau(0.2)),
                    Contains("`nvt_tau`"));

  // The automatic ρ: PCA normals spread by a few degrees here, so ρ comes out high (the CAD end
  // of §8.3.1), and the floors hold.
  Point_set both = with_normals(noisy, pca);
  const auto chosen_both = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
    both, thesis.normal_map(both.normal_map()).nvt_automatic_tau(true).nvt_automatic_rho(true));
  const auto [after_both, mad_both] = score(both);
  INFO("automatic rho " << chosen_both.rho << ", tau " << chosen_both.tau << ": mean distance " << after_both
                        << ", MAD away from edges " << mad_both << " deg");
  CHECK(chosen_both.rho > 0.9);
  CHECK(after_both <= 0.6 * before);
  CHECK(mad_both <= 0.7 * mad_pca);
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
                      both, psx::parameters::normal_map(both.normal_map()).nvt_automatic_rho(true).nvt_rho(0.9)),
                    Contains("`nvt_rho`"));
}

TEST_CASE("NVT denoising of a cube with two sparse sides keeps its edges sharp", "[nvt_denoise]")
{
  // The thesis's cube (Fig. 8.10): a grid of vertices, two opposite sides coarser; noise of
  // 0.3 l along the normal; initial normals PCA (k = 16) + MST.
  auto cube = psx::generate_cube(21, 1., true);
  const std::vector<Point> clean = cube.points;
  const double spacing = psx::add_gaussian_noise(cube, 0.3, psx::Noise_direction::along_normal, 44);
  const std::vector<Point> noisy = cube.points;
  Point_set set = with_normals(noisy, psx::internal::oriented_pca_normals(noisy, 16));
  const auto summary =
    psx::nvt_denoise_point_set<CGAL::Parallel_tag>(set, psx::parameters::normal_map(set.normal_map()));
  REQUIRE(summary.completed);
  // Points within 2 l of an edge come closer to the surface: a rounded edge would leave it.
  double near_before = 0., near_after = 0.;
  std::size_t nb_near = 0;
  for(std::size_t i = 0; i < clean.size(); ++i) {
    std::array<double, 3> a{std::abs(clean[i].x()), std::abs(clean[i].y()), std::abs(clean[i].z())};
    std::sort(a.begin(), a.end());
    if(0.5 - a[1] <= 2. * spacing) {
      near_before += std::abs(distance_to_cube(noisy[i]));
      near_after += std::abs(distance_to_cube(set.point(Point_set::Index(static_cast<Point_set::Index::size_type>(i)))));
      ++nb_near;
    }
  }
  INFO(clean.size() << " points, l = " << spacing << "; " << nb_near << " points within 2 l of an edge, mean distance to the surface "
                    << near_before / nb_near << " -> " << near_after / nb_near);
  CHECK(near_after < 0.6 * near_before);
}

TEST_CASE("NVT denoising of the thesis's noisy cube mesh pulls edge points onto their edge lines",
          "[nvt_denoise]")
{
  // The set-up of Fig. 8.10 and Table 8.1: a noisy mesh (connectivity of the clean grid, here
  // from the advancing front), its vertex normals (the mean face normals, blended only at
  // edges) as input, (tau, rho, I) = (0.3, 0.95, 150).
  auto cube = psx::generate_cube(21, 1., true);
  const std::vector<Point> clean = cube.points;
  const auto triangles = psx::advancing_front_triangles(clean);
  const double spacing = psx::add_gaussian_noise(cube, 0.3, psx::Noise_direction::along_normal, 44);
  const std::vector<Point> noisy = cube.points;
  std::vector<std::vector<std::size_t>> polygons;
  for(const auto& t : triangles)
    polygons.push_back({t[0], t[1], t[2]});
  Mesh mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(noisy, polygons, mesh);
  REQUIRE(mesh.number_of_vertices() == noisy.size());
  std::vector<Vector> normals = psx::compute_mean_face_normals_at_vertices(mesh);
  if(normals.front() * cube.normals.front() < 0.) // the advancing front orients inward or outward
    for(Vector& v : normals)
      v = -v;
  Point_set set = with_normals(noisy, normals);
  psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
    set, psx::parameters::normal_map(set.normal_map()).nvt_tau(0.3).nvt_rho(0.95).number_of_iterations(150)
           .nvt_features(psx::Nvt_features::covariance));
  const auto denoised = [&](std::size_t i) {
    return set.point(Point_set::Index(static_cast<Point_set::Index::size_type>(i)));
  };
  const auto distance_to_edge_line = [](const Point& p, const Point& on_edge) {
    double squared = 0.;
    for(int a = 0; a < 3; ++a)
      if(std::abs(on_edge[a]) == 0.5)
        squared += std::pow(p[a] - on_edge[a], 2);
    return std::sqrt(squared);
  };
  double before = 0., after = 0.;
  std::size_t nb_edge = 0;
  for(std::size_t i = 0; i < clean.size(); ++i)
    if(cube.labels[i] == psx::Feature_label::edge) {
      before += distance_to_edge_line(noisy[i], clean[i]);
      after += distance_to_edge_line(denoised(i), clean[i]);
      ++nb_edge;
    }
  double corner_mean = 0.;
  for(double x : {-0.5, 0.5})
    for(double y : {-0.5, 0.5})
      for(double z : {-0.5, 0.5}) {
        double nearest = 1e300;
        for(std::size_t i = 0; i < clean.size(); ++i)
          nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(denoised(i), Point(x, y, z))));
        corner_mean += nearest / spacing / 8.;
      }
  // MAD over all points with both reference conventions: the exact normals of the generator
  // (the face's, the diagonal at edges) and the clean mesh's vertex normals (blended at edges,
  // the thesis's).
  Mesh clean_mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(clean, polygons, clean_mesh);
  std::vector<Vector> mesh_normals = psx::compute_mean_face_normals_at_vertices(clean_mesh);
  if(mesh_normals.front() * cube.normals.front() < 0.)
    for(Vector& v : mesh_normals)
      v = -v;
  const double mad_exact_before = psx::mean_angular_deviation(normals, cube.normals);
  const double mad_exact_after = psx::mean_angular_deviation(set.normals(), cube.normals);
  const double mad_mesh_before = psx::mean_angular_deviation(normals, mesh_normals);
  const double mad_mesh_after = psx::mean_angular_deviation(set.normals(), mesh_normals);
  INFO("edge points to their lines " << before / nb_edge << " -> " << after / nb_edge
                                     << "; mean distance of the corners to their nearest point " << corner_mean << " l"
                                     << "; MAD over all points against the exact normals " << mad_exact_before << " -> "
                                     << mad_exact_after << " deg, against the mesh vertex normals " << mad_mesh_before
                                     << " -> " << mad_mesh_after << " deg");
  CHECK(after < 0.75 * before); // measured 0.66x
  CHECK(corner_mean < 0.35);    // measured 0.24 l (one corner of eight at 0.60 l)
  CHECK(mad_exact_after < 0.4 * mad_exact_before);
  CHECK(mad_mesh_after < 0.4 * mad_mesh_before);
}

TEST_CASE("NVT denoising of a noisy sphere shrinks it little (E_v of (8.18))", "[nvt_denoise]")
{
  auto sphere = psx::generate_sphere(5000, 1., 17);
  psx::add_gaussian_noise(sphere, 0.25, psx::Noise_direction::random, 17);
  Point_set set;
  for(const Point& p : sphere.points)
    set.insert(p);
  const auto summary = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(set);
  CHECK(summary.estimated_normals);
  double e_v = 0., rms_before = 0., rms_after = 0.;
  for(std::size_t i = 0; i < set.size(); ++i) {
    const Point& p = set.point(Point_set::Index(static_cast<Point_set::Index::size_type>(i)));
    e_v += (p - CGAL::ORIGIN).squared_length(); // (8.18)
    rms_after += std::pow(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1., 2);
    rms_before += std::pow(std::sqrt((sphere.points[i] - CGAL::ORIGIN).squared_length()) - 1., 2);
  }
  e_v /= double(set.size());
  INFO("E_v " << e_v << ", RMS " << std::sqrt(rms_before / 5000.) << " -> " << std::sqrt(rms_after / 5000.));
  CHECK(e_v >= 0.97);
  CHECK(rms_after < rms_before);
}

TEST_CASE("NVT denoising with sigmoid votes (§1.5.1): b = inf reproduces the cut-off, b = 1 denoises too",
          "[nvt_denoise]")
{
  auto cube = psx::generate_cube(15);
  psx::add_gaussian_noise(cube, 0.3, psx::Noise_direction::along_normal, 9);
  const std::vector<Vector> pca = psx::internal::oriented_pca_normals(cube.points, 16);
  namespace np = psx::parameters;
  Point_set hard = with_normals(cube.points, pca), sharp = hard, soft = hard;
  psx::nvt_denoise_point_set<CGAL::Sequential_tag>(hard, np::normal_map(hard.normal_map()).number_of_iterations(5));
  const auto summary = psx::nvt_denoise_point_set<CGAL::Sequential_tag>(
    sharp, np::normal_map(sharp.normal_map()).number_of_iterations(5).shape_aware(true).sigmoid_a(0.975).sigmoid_b(HUGE_VAL));
  CHECK(summary.shape_aware);
  double largest_difference = 0., before = 0., after = 0.;
  const auto soft_summary = psx::nvt_denoise_point_set<CGAL::Sequential_tag>(
    soft, np::normal_map(soft.normal_map()).shape_aware(true));
  CHECK(soft_summary.sigmoid_a == 0.95); // a = rho by default
  CHECK(soft_summary.sigmoid_b == 1.);
  for(std::size_t i = 0; i < cube.size(); ++i) {
    const Point_set::Index index(static_cast<Point_set::Index::size_type>(i));
    largest_difference = std::max(largest_difference, std::sqrt(CGAL::squared_distance(hard.point(index), sharp.point(index))));
    before += std::abs(distance_to_cube(cube.points[i]));
    after += std::abs(distance_to_cube(soft.point(index)));
  }
  CHECK(largest_difference < 1e-12);
  INFO("mean distance " << before / cube.size() << " -> " << after / cube.size() << " with a = 0.95, b = 1");
  CHECK(after < 0.6 * before);
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(soft, np::normal_map(soft.normal_map()).shape_aware(true).sigmoid_b(0.5)),
                    Contains("`sigmoid_b`"));
}

TEST_CASE("NVT denoising rejects bad input and leaves it untouched, also when cancelled", "[nvt_denoise]")
{
  const auto cube = psx::generate_cube(6);
  Point_set set = with_normals(cube.points, cube.normals);
  const auto untouched = [&] {
    for(std::size_t i = 0; i < cube.size(); ++i)
      if(set.point(Point_set::Index(static_cast<Point_set::Index::size_type>(i))) != cube.points[i])
        return false;
    return true;
  };
  namespace np = psx::parameters;
  const auto nm = set.normal_map();
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_tau(0.)), Contains("`nvt_tau`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_rho(1.5)), Contains("`nvt_rho`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).neighbor_radius(0.)),
                    Contains("`neighbor_radius`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_nu(-1.)), Contains("`nvt_nu`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_alpha(0.)), Contains("`nvt_alpha`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).number_of_iterations(0)),
                    Contains("`number_of_iterations`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_normal_bandwidth(-1.)),
                    Contains("`nvt_normal_bandwidth`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_distance_bandwidth(NAN)),
                    Contains("`nvt_distance_bandwidth`"));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(set, np::normal_map(nm).nvt_plane_band(0.)),
                    Contains("`nvt_plane_band`"));
  Point_set few;
  few.insert(Point(0, 0, 0));
  few.insert(Point(1, 0, 0));
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(few), Contains("`points`"));
  Point_set with_nan = set;
  with_nan.point(*with_nan.begin()) = Point(std::nan(""), 0., 0.);
  CHECK_THROWS_WITH(psx::nvt_denoise_point_set<CGAL::Sequential_tag>(with_nan, np::normal_map(with_nan.normal_map())),
                    Contains("`points`"));
  CHECK(untouched());
  const auto cancelled = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
    set, np::normal_map(nm).number_of_iterations(5).callback([](double f) { return f < 0.5; }));
  CHECK_FALSE(cancelled.completed);
  CHECK(cancelled.iterations == 3);
  CHECK(untouched());
}

TEST_CASE("NVT denoising of raw points keeps the cube's edges and corners sharp, better than CGAL's bilateral "
          "smoothing", "[nvt_denoise]")
{
  // The set-up of the scans issue: the thesis's cube with two sides at quarter density, noise of
  // 0.3 spacings along the normal, no input normals. The defaults: robust initial normals,
  // corners and edges from the tangent planes through each point.
  auto cube = psx::generate_cube(21, 1., true);
  const std::vector<Point> clean = cube.points;
  const double spacing = psx::add_gaussian_noise(cube, 0.3, psx::Noise_direction::along_normal, 44);
  const std::vector<Point> noisy = cube.points;
  Point_set raw;
  for(const Point& p : noisy)
    raw.insert(p);
  const auto raw_summary = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(raw);
  REQUIRE(raw_summary.estimated_normals);
  CHECK(raw_summary.features == psx::Nvt_features::tangent_planes);
  CHECK(raw_summary.noise > 0.);
  // The same run with the initial normals it estimated given, to read the filtered normals.
  Point_set ours = with_normals(noisy, psx::internal::oriented_robust_normals(noisy, psx::defaults::pca_k));
  psx::nvt_denoise_point_set<CGAL::Parallel_tag>(ours, psx::parameters::normal_map(ours.normal_map()));
  for(std::size_t i = 0; i < noisy.size(); ++i)
    REQUIRE(ours.point(Point_set::Index(std::uint32_t(i))) == raw.point(Point_set::Index(std::uint32_t(i))));
  // CGAL's bilateral smoothing from PCA normals (k = 16, MST), 3 passes of k = 16.
  const std::vector<Vector> pca = psx::internal::oriented_pca_normals(noisy, 16);
  std::vector<std::pair<Point, Vector>> bilateral;
  for(std::size_t i = 0; i < noisy.size(); ++i)
    bilateral.emplace_back(noisy[i], pca[i]);
  for(int pass = 0; pass < 3; ++pass)
    CGAL::bilateral_smooth_point_set<CGAL::Parallel_tag>(
      bilateral, 16,
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, Vector>>())
        .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point, Vector>>()));
  Point_set theirs;
  theirs.add_normal_map();
  for(const auto& [p, n] : bilateral)
    theirs.insert(p, n);

  struct Figures
  {
    double near_normals = 0., near_distance = 0., all_distance = 0., far_mad = 0., corner_distance = 0.;
    std::size_t corners_within = 0;
  };
  const auto angle_to_faces = [&](std::size_t i, const Vector& v) {
    double best = 180.;
    for(int axis = 0; axis < 3; ++axis)
      if(std::abs(std::abs(clean[i][axis]) - 0.5) < 1e-9) {
        const double c = std::abs(v[axis]) / std::sqrt(v.squared_length());
        best = std::min(best, std::acos(std::min(1., c)) * 180. / M_PI);
      }
    return best;
  };
  const auto figures = [&](const Point_set& result, const std::vector<Vector>& normals) {
    Figures f;
    std::size_t nb_near = 0, nb_far = 0;
    double near_before = 0., all_before = 0., far_pca = 0.;
    for(std::size_t i = 0; i < noisy.size(); ++i) {
      std::array<double, 3> a{std::abs(clean[i].x()), std::abs(clean[i].y()), std::abs(clean[i].z())};
      std::sort(a.begin(), a.end());
      const Point& p = result.point(Point_set::Index(std::uint32_t(i)));
      all_before += std::abs(distance_to_cube(noisy[i]));
      f.all_distance += std::abs(distance_to_cube(p));
      if(0.5 - a[1] <= 2. * spacing) {
        ++nb_near;
        f.near_normals += angle_to_faces(i, normals[i]) <= 10.;
        near_before += std::abs(distance_to_cube(noisy[i]));
        f.near_distance += std::abs(distance_to_cube(p));
      } else {
        ++nb_far;
        f.far_mad += std::acos(std::min(1., std::abs(normals[i] * cube.normals[i]) / std::sqrt(normals[i].squared_length()))) * 180. / M_PI;
        far_pca += std::acos(std::min(1., std::abs(pca[i] * cube.normals[i]) / std::sqrt(pca[i].squared_length()))) * 180. / M_PI;
      }
    }
    f.near_normals /= double(nb_near);
    f.near_distance /= near_before;
    f.all_distance /= all_before;
    f.far_mad /= far_pca; // relative to PCA's normals
    for(int c = 0; c < 8; ++c) {
      const Point corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
      double nearest = std::numeric_limits<double>::infinity();
      for(const Point& p : result.points())
        nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(corner, p)));
      f.corners_within += nearest <= 0.75 * spacing;
      f.corner_distance += nearest / spacing / 8.;
    }
    return f;
  };
  const Figures a = figures(ours, normals_of(ours)), b = figures(theirs, normals_of(theirs));
  INFO("ours / bilateral: near-edge normals within 10 degrees " << a.near_normals << " / " << b.near_normals
       << ", near-edge distance " << a.near_distance << " / " << b.near_distance << ", all points' distance "
       << a.all_distance << " / " << b.all_distance << ", MAD away from edges (x PCA) " << a.far_mad << " / "
       << b.far_mad << ", corners within 0.75 spacing " << a.corners_within << " / " << b.corners_within
       << ", mean corner distance (spacings) " << a.corner_distance << " / " << b.corner_distance);
  CHECK(a.near_normals >= 0.75);
  CHECK(a.near_distance <= 0.6);
  CHECK(a.all_distance <= 0.5);
  CHECK(a.far_mad <= 0.7);
  CHECK(a.corners_within >= 8 * 9 / 10 + 1); // at least 90 % of the 8 corners
  CHECK(a.near_normals > b.near_normals);
  CHECK(a.near_distance < b.near_distance);
  CHECK(a.all_distance < b.all_distance);
  CHECK(a.far_mad < b.far_mad);
  CHECK(a.corners_within >= b.corners_within);
  CHECK(a.corner_distance < b.corner_distance);
}
