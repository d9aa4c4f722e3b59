// Studies of the MLS chapter (thesis Table 1.2) and of MLS feature detection (ch. 7), printed
// next to the thesis's numbers where it has them.
//
//   mls_studies [--data DIR] [--out DIR] [--peers DIR] [--study table1.2|features|radius|all]
//
// table1.2: plain and shape-aware MLS (ours), CGAL's jet_smooth_point_set and, when
//   `scripts/run_mls_peers OUT` has left `<model>_rimls.ply` / `<model>_apss.ply` in --peers,
//   MeshLab's RIMLS and APSS, on the clean cube, the noisy cube and the noisy fandisk. Every
//   output point's distance to the clean surface (a triangle mesh, exact point-to-triangle
//   distances through CGAL's AABB tree) gives min / max / mean / RMS relative to the bounding
//   box diagonal. The inputs, with the normals every method gets, are written to --out as
//   `<model>_input.ply` for the peers.
// features: the four measures of §7.2 and Taubin's maximal principal curvature on the clean
//   cube, the noisy cube (σ = 0.1), fandisk and a scanned model (kitten): ROC AUC and precision
//   at the true feature count against ground-truth labels where they exist, and one
//   `<model>_features.xyz` per model for scripts/plot_point_values.py (Figs. 7.3-7.6).
// radius (not in all: minutes): the automatic radius of §7.3 (the maximum) against the 0.9
//   quantile, and the 0.9 quantile adapted per point, on CGAL's scanned building, a cube with
//   outliers, a noisy sphere and the models of Table 1.2.
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

struct Model
{
  std::string name;
  std::vector<Point> points;      // the input (possibly noisy)
  std::vector<Vector> normals;    // the normals every method gets
  std::vector<bool> is_feature;   // ground truth, empty when unknown
  Mesh clean;                     // the clean surface
};

Mesh cube_mesh()
{
  Mesh mesh;
  CGAL::make_hexahedron(Point(-0.5, -0.5, -0.5), Point(0.5, -0.5, -0.5), Point(0.5, 0.5, -0.5), Point(-0.5, 0.5, -0.5),
                        Point(-0.5, 0.5, 0.5), Point(-0.5, -0.5, 0.5), Point(0.5, -0.5, 0.5), Point(0.5, 0.5, 0.5), mesh);
  PMP::triangulate_faces(mesh);
  return mesh;
}

// PCA (k = 16) + MST orientation, as a user without normals would get them.
std::vector<Vector> estimated_normals(const std::vector<Point>& points)
{
  return psx::internal::oriented_pca_normals(points, 16);
}

Model cube_model(const std::string& name, double sigma, bool estimate)
{
  auto cube = psx::generate_cube(21);
  const double spacing = 1. / 20.;
  if(sigma > 0.)
    psx::add_gaussian_noise(cube, sigma / spacing, psx::Noise_direction::random, 71);
  Model model{name, cube.points, cube.normals, {}, cube_mesh()};
  for(const psx::Feature_label label : cube.labels)
    model.is_feature.push_back(label != psx::Feature_label::face);
  if(estimate)
    model.normals = estimated_normals(model.points);
  return model;
}

// Fandisk's vertices, their sharp-edge labels (dihedral angle above 40 degrees) and, with
// noise, displaced by σ l_nn in random directions with PCA + MST normals.
std::optional<Model> fandisk_model(const std::string& data, double sigma_in_spacing)
{
  Model model;
  model.name = sigma_in_spacing > 0. ? "fandisk_noisy" : "fandisk";
  if(!PMP::IO::read_polygon_mesh(data + "/meshes/fandisk.off", model.clean))
    return std::nullopt;
  auto sharp = model.clean.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(model.clean, 40., sharp);
  std::vector<bool> feature(model.clean.number_of_vertices(), false);
  for(auto e : model.clean.edges())
    if(sharp[e]) {
      feature[model.clean.vertex(e, 0).idx()] = true;
      feature[model.clean.vertex(e, 1).idx()] = true;
    }
  psx::Synthetic_point_set<Kernel> set;
  for(auto v : model.clean.vertices())
    set.add(model.clean.point(v), Vector(0., 0., 1.));
  if(sigma_in_spacing > 0.)
    psx::add_gaussian_noise(set, sigma_in_spacing, psx::Noise_direction::random, 72);
  model.points = set.points;
  model.is_feature = feature;
  model.normals = estimated_normals(model.points);
  return model;
}

struct Distance_stats
{
  double min = 0., max = 0., mean = 0., rms = 0.;
};

// Exact point-to-triangle distances (the package's metric, an AABB tree), relative to the
// diagonal of the clean surface's bounding box.
Distance_stats distances_to(const Mesh& clean, const std::vector<Point>& points)
{
  const psx::Distance_statistics d = psx::distances_to_surface(points, clean);
  return {d.relative_min(), d.relative_max(), d.relative_mean(), d.relative_rms()};
}

Point_set to_point_set(const Model& model)
{
  Point_set set;
  set.add_normal_map();
  for(std::size_t i = 0; i < model.points.size(); ++i)
    set.insert(model.points[i], model.normals[i]);
  return set;
}

std::vector<Point> points_of(const Point_set& set) { return std::vector<Point>(set.points().begin(), set.points().end()); }

std::optional<std::vector<Point>> read_peer(const std::filesystem::path& path)
{
  if(!std::filesystem::exists(path))
    return std::nullopt;
  Point_set set;
  if(!CGAL::IO::read_point_set(path.string(), set))
    return std::nullopt;
  return points_of(set);
}

// The thesis's Table 1.2 (RIMLS and Sigmoid rows), by model.
struct Thesis_row
{
  const char* model;
  const char* method;
  double min, max, mean, rms;
};
const Thesis_row thesis_table_1_2[] = {
  {"cube_clean", "RIMLS", 0, 0.014427, 0.002916, 0.003696},  {"cube_clean", "Sigmoid", 0, 0.018776, 0.002618, 0.003622},
  {"cube_noisy", "RIMLS", 0, 0.014427, 0.002890, 0.003704},  {"cube_noisy", "Sigmoid", 0, 0.029943, 0.003352, 0.004447},
  {"fandisk_noisy", "RIMLS", 0, 0.007133, 0.001227, 0.001541}, {"fandisk_noisy", "Sigmoid", 0, 0.024058, 0.002246, 0.003433}};

void table_1_2(const std::vector<Model>& models, const std::filesystem::path& out, const std::optional<std::string>& peers,
               std::ostream& md)
{
  md << "## Table 1.2: distance to the clean surface (relative to the bounding box diagonal)\n\n"
     << "Every method gets the same input and normals (exact on the clean cube, PCA k = 16 + MST otherwise).\n"
     << "MLS: the default automatic radius (the 0.9 quantile of the radii of §7.3, M = 30, adapted per point), degree 2; shape-aware: a = 0.75, b = 1. Jet: CGAL "
        "jet_smooth_point_set, k = 30, degree 2. RIMLS / APSS: MeshLab 2020.09 (scripts/run_mls_peers).\n\n"
     << "| model | method | min | max | mean | RMS |\n|---|---|---|---|---|---|\n";
  std::cout << std::scientific << std::setprecision(3);
  md << std::scientific << std::setprecision(3);
  for(const Model& model : models) {
    Point_set input = to_point_set(model);
    CGAL::IO::write_point_set((out / (model.name + "_input.ply")).string(), input,
                              CGAL::parameters::stream_precision(17));
    std::vector<std::pair<std::string, std::vector<Point>>> results;
    results.push_back({"input", model.points});
    Point_set plain = input;
    psx::mls_project_point_set<CGAL::Parallel_tag>(plain);
    results.push_back({"MLS (ours)", points_of(plain)});
    Point_set aware = input;
    psx::mls_project_point_set<CGAL::Parallel_tag>(aware, psx::parameters::normal_map(aware.normal_map()).shape_aware(true));
    results.push_back({"shape-aware MLS (ours)", points_of(aware)});
    std::vector<Point> jet = model.points;
    CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(jet, 30, CGAL::parameters::degree_fitting(2).degree_monge(2));
    results.push_back({"CGAL jet smoothing", jet});
    if(peers)
      for(const std::string peer : {"rimls", "apss"})
        if(auto points = read_peer(std::filesystem::path(*peers) / (model.name + "_" + peer + ".ply")))
          results.push_back({peer == "rimls" ? "RIMLS (MeshLab)" : "APSS (MeshLab)", *points});
    for(const auto& [method, points] : results) {
      const Distance_stats s = distances_to(model.clean, points);
      md << "| " << model.name << " | " << method << " | " << s.min << " | " << s.max << " | " << s.mean << " | " << s.rms
         << " |\n";
    }
    for(const Thesis_row& row : thesis_table_1_2)
      if(model.name == row.model)
        md << "| " << model.name << " | thesis: " << row.method << " | " << row.min << " | " << row.max << " | "
           << row.mean << " | " << row.rms << " |\n";
  }
  md << std::defaultfloat << "\n";
}

void features_study(const std::vector<Model>& models, const std::filesystem::path& out, std::ostream& md)
{
  md << "## Chapter 7: MLS feature measures against ground truth\n\n"
     << "Degree 2, r2 = r/3 unless said; Taubin: the largest |κ| of Taubin's shape operator on the relaxed 12 "
        "nearest neighbors (uniform ω^Tau (6.17)). AUC: ROC area against the labels (edges and corners, or "
        "fandisk's vertices on edges sharper than 40°); P@n: precision among the n highest, n = number of true "
        "feature points; width: mean distance to the nearest true feature point of the points with normalized "
        "measure >= 0.5, relative to the radius r. Radius rules: §7.3, the largest radius giving every point "
        "M = 30 neighbors of weight >= 0.1 (mls_radius_quantile(1)); 0.9 quantile, the default: the 0.9 "
        "quantile of the points' radii; fixed: given.\n\n"
     << "| model | rule | r | r2 | measure | AUC | P@n | width / r |\n|---|---|---|---|---|---|---|---|\n";
  md << std::setprecision(4);
  struct Radius_rule
  {
    std::string name;
    double quantile, r1, r2; // r1 > 0: fixed radii
  };
  for(const Model& model : models) {
    std::vector<Radius_rule> rules{{"§7.3", 1., 0., 0.}, {"0.9 quantile", psx::defaults::mls_radius_quantile, 0., 0.}};
    if(model.name == "cube_noisy_features")
      rules.push_back({"fixed (thesis)", 1., 0.3, 0.15}); // the thesis's radii for its noisy cube
    for(const Radius_rule& rule : rules) {
      const double r1 = rule.r1;
      const psx::Mls_feature_measures m =
        r1 > 0. ? psx::compute_mls_feature_measures<CGAL::Parallel_tag>(
                    model.points, psx::parameters::neighbor_radius(r1).mls_second_radius(rule.r2))
                : psx::compute_mls_feature_measures<CGAL::Parallel_tag>(model.points,
                                                                         psx::parameters::mls_radius_quantile(rule.quantile));
      const psx::Kd_tree_search<Kernel> search(model.points);
      const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
        search, psx::parameters::density_weight(psx::Density_weight::uniform));
      std::vector<double> taubin;
      for(const auto& c : psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, weights))
        taubin.push_back(std::isnan(c.k1) ? c.k1 : std::max(std::abs(c.k1), std::abs(c.k2)));
      const std::vector<std::pair<std::string, std::vector<double>>> measures{
        {"mu_2rad", m.normalized.two_radii},       {"mu_double", m.normalized.double_projection},
        {"mu_dist", m.normalized.distance},        {"mu_func", m.normalized.functional},
        {"taubin_kmax", psx::normalize_measure(taubin)}};
      // Distance of each point to the nearest true feature point (brute force over features).
      std::vector<double> to_feature(model.points.size(), 0.);
      if(!model.is_feature.empty()) {
        std::vector<Point> features;
        for(std::size_t i = 0; i < model.points.size(); ++i)
          if(model.is_feature[i])
            features.push_back(model.points[i]);
        const psx::Kd_tree_search<Kernel> feature_search(features);
        std::vector<psx::Neighbor> nearest;
        for(std::size_t i = 0; i < model.points.size(); ++i) {
          feature_search.k_nearest(model.points[i], 1, nearest);
          to_feature[i] = std::sqrt(nearest.front().squared_distance);
        }
      }
      const std::size_t nb_features = std::size_t(std::count(model.is_feature.begin(), model.is_feature.end(), true));
      for(const auto& [name, values] : measures) {
        md << "| " << model.name << " | " << rule.name << " | " << m.radius << " | " << m.second_radius << " | " << name
           << " | ";
        if(model.is_feature.empty()) {
          md << "- | - | - |\n";
          continue;
        }
        double width = 0.;
        std::size_t strong = 0;
        for(std::size_t i = 0; i < values.size(); ++i)
          if(values[i] >= 0.5) {
            width += to_feature[i];
            ++strong;
          }
        md << psx::roc_auc(values, model.is_feature) << " | " << psx::precision_at(values, model.is_feature, nb_features)
           << " | " << (strong ? width / double(strong) / m.radius : 0.) << " |\n";
      }
      if(rule.name == "§7.3") { // the figure data, for the thesis's automatic radius
        std::ofstream xyz(out / (model.name + "_features.xyz"));
        xyz << "# x y z";
        for(const auto& measure : measures)
          xyz << " " << measure.first;
        xyz << "\n" << std::setprecision(9);
        for(std::size_t i = 0; i < model.points.size(); ++i) {
          xyz << model.points[i].x() << " " << model.points[i].y() << " " << model.points[i].z();
          for(const auto& measure : measures)
            xyz << " " << measure.second[i];
          xyz << "\n";
        }
      }
    }
  }
  md << "\n";
}

// Fig. 1.7: two parallel planes 0.05 apart with opposite normals (spacing 1/19), projected by
// plain and by shape-aware MLS (r = 0.2). Writes the results for scripts/plot_point_values.py
// and the largest distance of a point from its own plane, relative to the gap.
void two_planes_figure(const std::filesystem::path& out, std::ostream& md)
{
  const double gap = 0.05;
  const auto planes = psx::generate_parallel_planes(20, gap);
  md << "## Fig. 1.7: two parallel planes, gap 0.05, spacing 0.053, opposite normals, r = 0.2\n\n"
     << "| method | largest distance from the own plane / gap |\n|---|---|\n";
  for(const bool aware : {false, true}) {
    Point_set set;
    set.add_normal_map();
    for(std::size_t i = 0; i < planes.size(); ++i)
      set.insert(planes.points[i], planes.normals[i]);
    psx::mls_project_point_set<CGAL::Sequential_tag>(
      set, psx::parameters::neighbor_radius(0.2).shape_aware(aware).normal_map(set.normal_map()));
    const std::string name = aware ? "two_planes_shape_aware" : "two_planes_plain";
    std::ofstream xyz(out / (name + ".xyz"));
    xyz << "# x y z height\n" << std::setprecision(9);
    double worst = 0.;
    std::size_t i = 0;
    for(auto it = set.begin(); it != set.end(); ++it, ++i) {
      const Point& p = set.point(*it);
      xyz << p.x() << " " << p.y() << " " << p.z() << " " << p.z() << "\n";
      worst = std::max(worst, std::abs(p.z() - planes.points[i].z()));
    }
    md << "| " << (aware ? "shape-aware MLS" : "plain MLS") << " | " << std::setprecision(3) << worst / gap << " |\n";
  }
  md << "\n";
}

// The automatic radius on scans: §7.3's maximum (quantile 1), the 0.9 quantile, and the 0.9
// quantile adapted per point (the projection's default), on CGAL's scanned building (radius
// against the median distance to the 30th neighbor, feature measures and projection timed on one
// thread), a grid cube with 1 % uniform outliers, a noisy sphere and the noisy models of
// Table 1.2. The feature measures never adapt: their third column repeats the second.
void radius_study(const std::vector<Model>& table_models, const std::string& data, std::ostream& md)
{
  struct Rule
  {
    double quantile;
    bool adaptive;
  };
  const Rule rules[3] = {{1., false}, {psx::defaults::mls_radius_quantile, false}, {psx::defaults::mls_radius_quantile, true}};
  const auto parameters = [](const Rule& rule) {
    return psx::parameters::mls_radius_quantile(rule.quantile).mls_adaptive_radius(rule.adaptive);
  };
  const auto feature_parameters = [](const Rule& rule) { return psx::parameters::mls_radius_quantile(rule.quantile); };
  md << "## The automatic radius: the maximum of §7.3 (q = 1), the 0.9 quantile, and the 0.9 quantile adapted\n\n"
     << "| input | measure | q = 1 | q = 0.9 | q = 0.9, adaptive (projection default) |\n|---|---|---|---|---|\n"
     << std::setprecision(4);
  const auto row = [&md](const std::string& input, const std::string& measure, const std::string values[3]) {
    md << "| " << input << " | " << measure << " | " << values[0] << " | " << values[1] << " | " << values[2] << " |\n";
  };
  const auto text = [](double value) {
    std::ostringstream out;
    out << std::setprecision(4) << value;
    return out.str();
  };
  Point_set building;
  if(CGAL::IO::read_point_set(data + "/points_3/building.ply", building)) {
    const std::vector<Point> points = points_of(building);
    const psx::Kd_tree_search<Kernel> search(points);
    const psx::Neighborhoods nearest =
      psx::compute_neighborhoods<CGAL::Parallel_tag>(search, psx::Neighborhood::k_nearest(30));
    std::vector<double> thirtieth;
    for(std::size_t i = 0; i < points.size(); ++i) {
      const auto neighbors = nearest.neighbors(i);
      thirtieth.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(points[i], points[neighbors.index(neighbors.size() - 1)]))));
    }
    const double median = psx::internal::quantile_of(thirtieth, 0.5);
    std::string ratio[3], features[3], projection[3];
    for(int q = 0; q < 3; ++q) {
      if(q < 2) {
        const auto start = std::chrono::steady_clock::now();
        const auto m = psx::compute_mls_feature_measures<CGAL::Sequential_tag>(points, feature_parameters(rules[q]));
        features[q] = text(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        ratio[q] = text(m.radius / median);
      } else {
        features[q] = features[1] + " (not adapted)";
        ratio[q] = ratio[1];
      }
      std::vector<Point> projected = points;
      const auto start = std::chrono::steady_clock::now();
      psx::mls_project_point_set<CGAL::Sequential_tag>(projected, parameters(rules[q]));
      projection[q] = text(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    const std::string input = "building (" + std::to_string(points.size()) + " points)";
    row(input, "r / median distance to the 30th neighbor (" + text(median) + ")", ratio);
    row("building", "feature measures, one thread [s]", features);
    row("building", "MLS projection, one thread [s]", projection);
  } else
    std::cerr << "mls_studies: no building under " << data << "/points_3: skipped\n";

  const auto cube = psx::generate_cube(21);
  std::vector<Point> with_outliers = cube.points;
  for(const Point& p : psx::uniform_outliers(cube.points, cube.size() / 100, 3))
    with_outliers.push_back(p);
  std::vector<bool> is_feature;
  for(const psx::Feature_label label : cube.labels)
    is_feature.push_back(label != psx::Feature_label::face);
  std::string ratio[3], aucs[3];
  for(int q = 0; q < 2; ++q) {
    const auto clean = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(cube.points, feature_parameters(rules[q]));
    const auto dirty = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(with_outliers, feature_parameters(rules[q]));
    auto on_cube = [&](const std::vector<double>& v) { return std::vector<double>(v.begin(), v.begin() + std::ptrdiff_t(cube.size())); };
    ratio[q] = text(dirty.radius / clean.radius);
    aucs[q] = text(psx::roc_auc(on_cube(dirty.normalized.distance), is_feature)) + ", " +
              text(psx::roc_auc(on_cube(dirty.normalized.two_radii), is_feature));
  }
  ratio[2] = ratio[1] + " (not adapted)";
  aucs[2] = aucs[1] + " (not adapted)";
  row("grid cube + 1 % uniform outliers", "feature measures: r / the clean cube's", ratio);
  row("grid cube + 1 % uniform outliers", "ROC AUC of mu_dist, mu_2rad on the cube's points", aucs);

  const auto sphere = psx::generate_sphere(20000, 1., 5);
  std::mt19937_64 noise_random(3);
  std::normal_distribution<double> radial(0., 0.01);
  std::vector<Point> noisy;
  for(const Point& p : sphere.points)
    noisy.push_back(CGAL::ORIGIN + (p - CGAL::ORIGIN) * (1. + radial(noise_random)));
  auto rms_off_sphere = [](const std::vector<Point>& points) {
    double sum = 0.;
    for(const Point& p : points)
      sum += std::pow(std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) - 1., 2);
    return std::sqrt(sum / double(points.size()));
  };
  std::string reduction[3];
  for(int q = 0; q < 3; ++q) {
    std::vector<Point> projected = noisy;
    psx::mls_project_point_set<CGAL::Parallel_tag>(projected, parameters(rules[q]));
    reduction[q] = text(rms_off_sphere(noisy) / rms_off_sphere(projected));
  }
  row("unit sphere, 20,000 points, radial noise 1 %", "MLS projection: RMS error of the input / of the output", reduction);

  for(const Model& model : table_models) {
    std::string means[3];
    for(int q = 0; q < 3; ++q) {
      Point_set a = to_point_set(model), b = to_point_set(model);
      psx::mls_project_point_set<CGAL::Parallel_tag>(a, parameters(rules[q]));
      psx::mls_project_point_set<CGAL::Parallel_tag>(b, parameters(rules[q]).normal_map(b.normal_map()).shape_aware(true));
      std::ostringstream out;
      out << std::scientific << std::setprecision(3) << distances_to(model.clean, points_of(a)).mean << ", "
          << distances_to(model.clean, points_of(b)).mean;
      means[q] = out.str();
    }
    std::ostringstream input;
    input << model.name << " (Table 1.2; input " << std::scientific << std::setprecision(3)
          << distances_to(model.clean, model.points).mean << ")";
    row(input.str(), "mean distance to the clean surface / diagonal: MLS, shape-aware MLS", means);
  }

  // Γ of the adapted radius: the half-width of the confidence intervals, in σ_f.
  md << "\n### Γ of the adapted radius (mls_adaptive_confidence)\n\n"
     << "| Γ | sphere: RMS input / output | cube_noisy: MLS, shape-aware MLS | fandisk_noisy: MLS, shape-aware MLS |\n"
     << "|---|---|---|---|\n";
  for(const double confidence : {0.5, psx::defaults::mls_adaptive_confidence, 2.}) {
    const auto adapted = psx::parameters::mls_adaptive_confidence(confidence);
    std::vector<Point> projected = noisy;
    psx::mls_project_point_set<CGAL::Parallel_tag>(projected, adapted);
    md << "| " << confidence << (confidence == psx::defaults::mls_adaptive_confidence ? " (default)" : "") << " | "
       << text(rms_off_sphere(noisy) / rms_off_sphere(projected));
    for(const Model& model : table_models) {
      if(model.name == "cube_clean")
        continue;
      Point_set a = to_point_set(model), b = to_point_set(model);
      psx::mls_project_point_set<CGAL::Parallel_tag>(a, adapted);
      psx::mls_project_point_set<CGAL::Parallel_tag>(b, adapted.normal_map(b.normal_map()).shape_aware(true));
      std::ostringstream out;
      out << std::scientific << std::setprecision(3) << distances_to(model.clean, points_of(a)).mean << ", "
          << distances_to(model.clean, points_of(b)).mean;
      md << " | " << out.str();
    }
    md << " |\n";
  }
  md << std::defaultfloat << "\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "build/data", out = "out/studies/mls", study = "all";
  std::optional<std::string> peers;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if(a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if(a == "--peers" && i + 1 < argc)
      peers = argv[++i];
    else if(a == "--study" && i + 1 < argc)
      study = argv[++i];
    else {
      std::cerr << "usage: mls_studies [--data DIR] [--out DIR] [--peers DIR] [--study table1.2|features|radius|all]\n";
      return 2;
    }
  }
  std::filesystem::create_directories(out);
  std::ostringstream md;
  md << "# MLS studies (thesis Table 1.2, ch. 7)\n\n";
  std::vector<Model> table_models;
  if(study == "table1.2" || study == "radius" || study == "all") {
    table_models = {cube_model("cube_clean", 0., false), cube_model("cube_noisy", 0.26 / 20., true)};
    if(auto fandisk = fandisk_model(data, 0.26))
      table_models.push_back(std::move(*fandisk));
    else
      std::cerr << "mls_studies: no fandisk under " << data << "/meshes: skipped\n";
  }
  if(study == "table1.2" || study == "all")
    table_1_2(table_models, out, peers, md);
  if(study == "table1.2" || study == "all")
    two_planes_figure(out, md);
  if(study == "features" || study == "all") {
    std::vector<Model> models{cube_model("cube_clean", 0., false), cube_model("cube_noisy_features", 0.1, false)};
    if(auto fandisk = fandisk_model(data, 0.))
      models.push_back(std::move(*fandisk));
    Point_set kitten;
    if(CGAL::IO::read_point_set(data + "/points_3/kitten.xyz", kitten)) {
      Model scanned;
      scanned.name = "kitten";
      scanned.points = points_of(kitten);
      models.push_back(std::move(scanned));
    }
    features_study(models, out, md);
  }
  if(study == "radius") // not in "all": the thesis's radius on the building takes minutes
    radius_study(table_models, data, md);
  std::cout << md.str();
  std::ofstream(std::filesystem::path(out) / "mls_studies.md") << md.str();
  return 0;
}
