// psx: the command-line front end of Point_set_processing_ext, a thin layer over the headers.
//
//   psx normals IN OUT [--method pca|jet] [--k 16] [--orient mst|none] [--backend kd|grid]
//   psx neighborhoods IN OUT [--k-min 6] [--k-max 20] [--sigmoid-a A] [--sigmoid-b B|inf]
//                            [--normals mesh|pca|input] [--json]
//   psx density IN OUT [--weights uniform|tau|cov|arc|rbf] [--k 12] [--json]
//   psx denoise IN OUT [--iterations 20] [--tau 0.3 | --auto] [--rho 0.95] [--sigmoid-a A --sigmoid-b B] [--json]
//   psx compare IN REFERENCE [--sphere] [--json]
//   psx pipeline [IN] [--out DIR] [--skip STAGE,...] [--noise 0.2] [stage options] [--no-figures]
//
// Formats by extension (PLY/OFF/XYZ); per-point results as named PLY properties; progress on
// stderr; exit codes: 0 ok, 2 usage error, 3 unreadable or invalid input, 4 computation failed.
// The grid experiments are shared with the benchmark programs (benchmark/...).
#include "grid_experiments.h"
#include "psx_input.h"

#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/version.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using psx_cli::Kernel;
using psx_cli::Point;
using psx_cli::Vector;
using psx_cli::Point_set;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

using namespace psx_cli;

// Positional arguments and --options; flags listed in `flags` take no value.
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  Arguments(int argc, char** argv, int first, const std::vector<std::string>& allowed,
            const std::vector<std::string>& flags)
  {
    for(int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if(a.rfind("--", 0) != 0) {
        positional.push_back(a);
        continue;
      }
      const std::string name = a.substr(2);
      if(std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        throw Failure(usage_error, "unknown option " + a);
      if(std::find(flags.begin(), flags.end(), name) != flags.end())
        options[name] = "1";
      else if(i + 1 < argc)
        options[name] = argv[++i];
      else
        throw Failure(usage_error, "option " + a + " needs a value");
    }
  }
  bool has(const std::string& name) const { return options.count(name) > 0; }
  std::string text(const std::string& name, const std::string& fallback) const
  {
    auto it = options.find(name);
    return it == options.end() ? fallback : it->second;
  }
  double number(const std::string& name, double fallback) const
  {
    if(!has(name))
      return fallback;
    const std::string v = options.at(name);
    if(v == "inf" || v == "infinity")
      return std::numeric_limits<double>::infinity();
    try {
      std::size_t used = 0;
      const double d = std::stod(v, &used);
      if(used == v.size())
        return d;
    } catch(const std::exception&) {
    }
    throw Failure(usage_error, "--" + name + " expects a number, got '" + v + "'");
  }
  unsigned count(const std::string& name, unsigned fallback) const
  {
    const double d = number(name, fallback);
    if(!(d >= 0. && d == std::floor(d) && d < 1e9))
      throw Failure(usage_error, "--" + name + " expects a non-negative integer");
    return unsigned(d);
  }
};

void progress(const std::string& stage) { std::cerr << "psx: " << stage << "\n"; }

std::function<bool(double)> progress_bar(const std::string& stage)
{
  return [stage, last = -1](double fraction) mutable {
    const int percent = int(fraction * 100.);
    if(percent / 10 != last / 10) {
      std::cerr << "psx:   " << stage << " " << percent << "%\n";
      last = percent;
    }
    return true;
  };
}

void write_points(const std::string& path, Point_set& points)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if(!parent.empty())
    std::filesystem::create_directories(parent);
  if(!CGAL::IO::write_point_set(path, points, CGAL::parameters::stream_precision(17)))
    throw Failure(computation_error, "psx: cannot write " + path + " (PLY, OFF or XYZ, by extension)");
}

// PCA (through the package's layer, on the exact k-d tree or the neighborhood grid of ch. 3) or
// jet normals, optionally MST-oriented. Returns the number of normals MST could not orient.
std::size_t estimate_normals(Point_set& points, const std::string& method, unsigned k, bool orient,
                             const std::string& backend = "kd")
{
  if(!points.has_normal_map())
    points.add_normal_map();
  if(backend != "kd" && backend != "grid")
    throw Failure(usage_error, "--backend must be kd or grid, got '" + backend + "'");
  if(backend == "grid" && method != "pca")
    throw Failure(usage_error, "--backend grid works with --method pca only");
  if(method == "pca" && backend == "grid") {
    const psx::Grid_search<Kernel> grid(std::vector<Point>(points.points().begin(), points.points().end()));
    psx::estimate_pca_normals<CGAL::Parallel_tag>(points, grid, k, psx::parameters::normal_map(points.normal_map())
                                                                     .callback(progress_bar("PCA normals (grid)")));
  } else if(method == "pca")
    psx::estimate_pca_normals<CGAL::Parallel_tag>(points, k, psx::parameters::normal_map(points.normal_map())
                                                               .callback(progress_bar("PCA normals")));
  else if(method == "jet")
    CGAL::jet_estimate_normals<CGAL::Parallel_tag>(points, k, CGAL::parameters::normal_map(points.normal_map()));
  else
    throw Failure(usage_error, "--method must be pca or jet, got '" + method + "'");
  if(!orient)
    return 0;
  // mst_orient_normals moves the points it cannot orient to the end of the range: remember the
  // input order and restore it, so that every output keeps the input's order.
  auto input_index = points.add_property_map<std::size_t>("psx_input_index", 0).first;
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it)
    input_index[*it] = i++;
  const auto unoriented = CGAL::mst_orient_normals(
    points, k, CGAL::parameters::point_map(points.point_map()).normal_map(points.normal_map()));
  const std::size_t nb_unoriented = std::size_t(std::distance(unoriented, points.end()));
  std::sort(points.begin(), points.end(), [&](auto a, auto b) { return input_index[a] < input_index[b]; });
  points.remove_property_map(input_index);
  return nb_unoriented;
}

int run_normals(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"method", "k", "orient", "backend"}, {});
  if(args.positional.size() != 2)
    throw Failure(usage_error,
                  "usage: psx normals IN OUT [--method pca|jet] [--k 16] [--orient mst|none] [--backend kd|grid]");
  const unsigned k = args.count("k", 16);
  if(k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  const std::string orient = args.text("orient", "mst");
  if(orient != "mst" && orient != "none")
    throw Failure(usage_error, "--orient must be mst or none");
  Point_set points = read_points(args.positional[0]);
  progress("estimating normals (" + args.text("method", "pca") + ", k = " + std::to_string(k) + ")");
  const std::size_t unoriented =
    estimate_normals(points, args.text("method", "pca"), k, orient == "mst", args.text("backend", "kd"));
  if(unoriented > 0)
    std::cerr << "psx: warning: " << unoriented << " normals could not be oriented\n";
  write_points(args.positional[1], points);
  std::cout << "wrote " << args.positional[1] << " (" << points.size() << " points with normals)\n";
  return ok;
}

// Vertex normals of a mesh as the plain mean of the incident face normals (the thesis's choice
// for Tables B.1-B.4), in vertex order.
std::vector<Vector> mesh_vertex_normals(const std::string& path, std::size_t expected)
{
  CGAL::Surface_mesh<Point> mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.number_of_faces() == 0)
    throw Failure(input_error, "psx: invalid input " + path + ": --normals mesh needs a mesh with faces");
  if(mesh.number_of_vertices() != expected)
    throw Failure(input_error, "psx: invalid input " + path + ": mesh and point counts differ");
  const std::vector<Vector> normals = psx::compute_mean_face_normals_at_vertices(mesh);
  for(std::size_t i = 0; i < normals.size(); ++i)
    if(normals[i] == CGAL::NULL_VECTOR)
      throw Failure(input_error, "psx: invalid input " + path + ": isolated or degenerate vertex " + std::to_string(i));
  return normals;
}

struct Sizes_summary
{
  psx::Shape_aware_neighborhood_sizes sizes;
  std::string json;
};

// Runs the shape-aware size selection and stores k_dim, k_lambda, e_dim, e_lambda as properties.
Sizes_summary add_shape_aware_sizes(Point_set& points, const Arguments& args)
{
  const double a = args.number("sigmoid-a", psx::internal::defaults::sigmoid_a);
  const double b = args.number("sigmoid-b", psx::internal::defaults::sigmoid_b);
  const unsigned k_min = args.count("k-min", unsigned(psx::internal::defaults::k_min));
  const unsigned k_max = args.count("k-max", unsigned(psx::internal::defaults::k_max));
  progress("choosing shape-aware neighborhood sizes (a = " + std::to_string(a) + ", b = " + std::to_string(b) + ")");
  Sizes_summary summary;
  try {
    summary.sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
      points, psx::parameters::normal_map(points.normal_map())
                .sigmoid_a(a)
                .sigmoid_b(b)
                .k_min(std::size_t(k_min))
                .k_max(std::size_t(k_max))
                .callback(progress_bar("sizes")));
  } catch(const std::invalid_argument& e) {
    const std::string what = e.what();
    const bool about_data = what.find("`points`") != std::string::npos || what.find("`normal_map`") != std::string::npos;
    throw Failure(about_data ? input_error : usage_error,
                  std::string(about_data ? "psx: invalid input: " : "psx: ") + what);
  }
  const auto& s = summary.sizes;
  auto k_dim = points.add_property_map<int>("k_dim", 0).first;
  auto k_lambda = points.add_property_map<int>("k_lambda", 0).first;
  auto e_dim = points.add_property_map<double>("e_dim", 0.).first;
  auto e_lambda = points.add_property_map<double>("e_lambda", 0.).first;
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i) {
    k_dim[*it] = int(s.k_dim[i]);
    k_lambda[*it] = int(s.k_lambda[i]);
    e_dim[*it] = s.e_dim[i]; // NaN for failed points
    e_lambda[*it] = s.e_lambda[i];
  }
  const auto d = s.e_dim_statistics(), l = s.e_lambda_statistics();
  std::ostringstream json;
  json << std::setprecision(6) << "{\"points\": " << points.size() << ", \"e_dim_avg\": " << d.mean
       << ", \"e_lambda_avg\": " << l.mean << ", \"e_dim_std\": " << d.standard_deviation
       << ", \"e_lambda_std\": " << l.standard_deviation << ", \"failed_points\": " << s.failed_points.size() << "}";
  summary.json = json.str();
  if(!s.failed_points.empty())
    std::cerr << "psx: " << s.failed_points.size()
              << " points have no non-degenerate neighborhood for any k (k_dim = 0, e_dim = nan)\n";
  return summary;
}

int run_neighborhoods(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"k-min", "k-max", "sigmoid-a", "sigmoid-b", "normals", "json"}, {"json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx neighborhoods IN OUT [--k-min 6] [--k-max 20] [--sigmoid-a A] "
                               "[--sigmoid-b B|inf] [--normals mesh|pca|input] [--json]");
  const std::string source = args.text("normals", "input");
  if(source != "mesh" && source != "pca" && source != "input")
    throw Failure(usage_error, "--normals must be mesh, pca or input");
  Point_set points = read_points(args.positional[0]);
  if(source == "mesh") {
    const auto normals = mesh_vertex_normals(args.positional[0], points.size());
    points.add_normal_map();
    std::size_t i = 0;
    for(auto it = points.begin(); it != points.end(); ++it)
      points.normal(*it) = normals[i++];
  } else if(source == "pca" || !points.has_normal_map()) {
    if(source == "input")
      std::cerr << "psx: the input has no normals: estimating them (PCA, k = 16, MST orientation)\n";
    estimate_normals(points, "pca", 16, true);
  }
  const Sizes_summary summary = add_shape_aware_sizes(points, args);
  write_points(args.positional[1], points);
  if(args.has("json"))
    std::cout << summary.json << "\n";
  else
    std::cout << "wrote " << args.positional[1] << ": " << summary.json << "\n";
  return ok;
}

// Directional density weights (thesis ch. 6) and what they correct: principal curvatures from
// Taubin's shape operator, weighted PCA normals, and how far the weights are from uniform.
int run_density(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"weights", "k", "json"}, {"json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx density IN OUT [--weights uniform|tau|cov|arc|rbf] [--k 12] [--json]");
  // σ ≡ 1 turns (6.18) into Taubin's ω^Tau (6.17): "tau" is the thesis's name for that column.
  const std::map<std::string, psx::Density_weight> kinds{{"uniform", psx::Density_weight::uniform},
                                                         {"tau", psx::Density_weight::uniform},
                                                         {"cov", psx::Density_weight::cov},
                                                         {"arc", psx::Density_weight::arc},
                                                         {"rbf", psx::Density_weight::rbf}};
  const std::string kind_name = args.text("weights", "rbf");
  if(kinds.count(kind_name) == 0)
    throw Failure(usage_error, "--weights must be uniform, tau, cov, arc or rbf, got '" + kind_name + "'");
  const unsigned k = args.count("k", unsigned(psx::internal::defaults::density_k));
  if(k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  Point_set points = read_points(args.positional[0]);
  if(!points.has_normal_map()) {
    std::cerr << "psx: the input has no normals: estimating them for the curvature signs (PCA, k = 16, MST)\n";
    estimate_normals(points, "pca", 16, true);
  }

  progress("density weights (" + kind_name + ", relaxed " + std::to_string(k) + " nearest)");
  const auto search = psx::make_kd_tree_search<CGAL::Parallel_tag>(points);
  const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
    search, psx::parameters::density_weight(kinds.at(kind_name))
              .neighborhood(psx::Neighborhood::relaxed_k_nearest(k))
              .callback(progress_bar("weights")));
  std::vector<std::array<double, 3>> input_normals;
  for(auto it = points.begin(); it != points.end(); ++it) {
    const Vector& n = points.normal(*it);
    input_normals.push_back({n.x(), n.y(), n.z()});
  }
  progress("shape operator and weighted PCA normals");
  const auto curvatures = psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, weights, input_normals);
  const auto normals = psx::estimate_weighted_pca_normals<CGAL::Parallel_tag>(search, weights);

  auto k1 = points.add_property_map<double>("k1", 0.).first;
  auto k2 = points.add_property_map<double>("k2", 0.).first;
  auto max_curvature = points.add_property_map<double>("max_curvature", 0.).first;
  auto deviation = points.add_property_map<double>("mean_weight_deviation", 0.).first;
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, deviation_sum = 0.;
  std::size_t i = 0, nb_without_curvature = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i) {
    k1[*it] = curvatures[i].k1; // NaN where no neighbor has a tangential offset
    k2[*it] = curvatures[i].k2;
    // The maximum principal curvature of Table 6.2 and Figs. 6.7-6.10: max{κ1, κ2} = κ1.
    const double kmax = curvatures[i].k1;
    max_curvature[*it] = kmax;
    if(std::isnan(kmax))
      ++nb_without_curvature;
    else {
      lowest = std::min(lowest, kmax);
      highest = std::max(highest, kmax);
    }
    const std::size_t size = weights.neighborhoods.neighbors(i).size();
    const double* sigma = weights.weights_of(i);
    double sum = 0.;
    for(std::size_t j = 0; j < size; ++j)
      sum += std::abs(sigma[j] - 1.);
    deviation[*it] = size > 0 ? sum / double(size) : 0.;
    deviation_sum += deviation[*it];
    // The weighted PCA normal, turned to the side of the input (or MST) normal.
    const auto& n = normals[i];
    const double side = n[0] * input_normals[i][0] + n[1] * input_normals[i][1] + n[2] * input_normals[i][2];
    if(n[0] != 0. || n[1] != 0. || n[2] != 0.)
      points.normal(*it) = side < 0. ? Vector(-n[0], -n[1], -n[2]) : Vector(n[0], n[1], n[2]);
  }
  if(nb_without_curvature > 0)
    std::cerr << "psx: " << nb_without_curvature << " points have no curvature (no tangential neighbor): k1 = k2 = nan\n";
  write_points(args.positional[1], points);
  std::ostringstream json;
  json << std::setprecision(6) << "{\"points\": " << points.size() << ", \"max_curvature_range\": [" << lowest << ", "
       << highest << "], \"mean_abs_weight_deviation\": " << deviation_sum / double(points.size()) << "}";
  if(args.has("json"))
    std::cout << json.str() << "\n";
  else
    std::cout << "wrote " << args.positional[1] << " (properties k1 k2 max_curvature mean_weight_deviation nx ny nz): "
              << json.str() << "\n";
  return ok;
}

// The MLS radius options shared by `mls` and `features`: --radius R, or --auto (the default,
// the rule of §7.3 with --min-neighbors M).
struct Mls_radius_choice
{
  bool automatic = true;
  double radius = 0.;
  unsigned min_neighbors = unsigned(psx::internal::defaults::mls_min_neighbors);
};

Mls_radius_choice mls_radius_choice(const Arguments& args)
{
  Mls_radius_choice choice;
  if(args.has("radius") && args.has("auto"))
    throw Failure(usage_error, "--radius and --auto exclude each other");
  if(args.has("radius")) {
    choice.automatic = false;
    choice.radius = args.number("radius", 0.);
    if(!(choice.radius > 0.) || !std::isfinite(choice.radius))
      throw Failure(usage_error, "--radius must be a positive number");
  }
  choice.min_neighbors = args.count("min-neighbors", choice.min_neighbors);
  if(choice.min_neighbors < 1)
    throw Failure(usage_error, "--min-neighbors must be >= 1");
  return choice;
}

int mls_degree(const Arguments& args)
{
  const unsigned degree = args.count("degree", psx::internal::defaults::mls_degree);
  if(degree > psx::internal::defaults::mls_max_degree)
    throw Failure(usage_error, "--degree must be in [0, 4]");
  return int(degree);
}

// MLS projection of every point (thesis §4.4.1; shape-aware §1.5.2 with --sigmoid-a/-b).
int run_mls(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"radius", "auto", "min-neighbors", "degree", "sigmoid-a", "sigmoid-b", "json"},
                       {"auto", "json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx mls IN OUT [--radius R | --auto] [--min-neighbors 30] [--degree 2] "
                               "[--sigmoid-a A --sigmoid-b B] [--json]");
  const Mls_radius_choice radius = mls_radius_choice(args);
  const int degree = mls_degree(args);
  const bool shape_aware = args.has("sigmoid-a") || args.has("sigmoid-b");
  const double a = args.number("sigmoid-a", psx::internal::defaults::sigmoid_a);
  const double b = args.number("sigmoid-b", psx::internal::defaults::sigmoid_b);
  psx::internal::check_sigmoid(a, b); // a usage error before the input is read
  Point_set points = read_points(args.positional[0]);
  if(shape_aware && !points.has_normal_map()) {
    std::cerr << "psx: the input has no normals: estimating them for the shape-aware weights (PCA, k = 16, MST)\n";
    estimate_normals(points, "pca", 16, true);
  }
  auto mls_normals = points.add_property_map<Vector>("psx_mls_normal", Vector(0., 0., 0.)).first;
  const auto np = psx::parameters::degree_fitting(degree)
                    .mls_min_neighbors(std::size_t(radius.min_neighbors))
                    .shape_aware(shape_aware)
                    .sigmoid_a(a)
                    .sigmoid_b(b)
                    .projected_normal_map(mls_normals)
                    .callback(progress_bar("MLS projection"));
  progress(std::string(shape_aware ? "shape-aware " : "") + "MLS projection, degree " + std::to_string(degree) + ", " +
           (radius.automatic ? "automatic radius (M = " + std::to_string(radius.min_neighbors) + ")"
                             : "radius " + std::to_string(radius.radius)));
  // The input normals (if any) orient the output ones and feed the shape-aware weights; a new
  // normal map (zero: orientation arbitrary) receives the output otherwise.
  if(!points.has_normal_map())
    points.add_normal_map();
  psx::Mls_summary summary;
  const auto with_normals = np.normal_map(points.normal_map());
  if(radius.automatic)
    summary = psx::mls_project_point_set<CGAL::Parallel_tag>(points, with_normals);
  else
    summary = psx::mls_project_point_set<CGAL::Parallel_tag>(points, with_normals.neighbor_radius(radius.radius));
  for(auto it = points.begin(); it != points.end(); ++it)
    points.normal(*it) = mls_normals[*it];
  points.remove_property_map(mls_normals);
  write_points(args.positional[1], points);
  std::ostringstream json;
  json << std::setprecision(6) << "{\"points\": " << points.size() << ", \"radius\": " << summary.radius
       << ", \"not_converged\": " << summary.not_converged << ", \"too_few_neighbors\": " << summary.too_few_neighbors
       << ", \"mean_displacement\": " << summary.mean_displacement << "}";
  if(args.has("json"))
    std::cout << json.str() << "\n";
  else
    std::cout << "wrote " << args.positional[1] << " (projected points, nx ny nz of the local polynomials): " << json.str()
              << "\n";
  return ok;
}

// MLS feature measures (thesis ch. 7), normalized by (7.6), as PLY properties.
int run_features(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"measure", "radius", "auto", "min-neighbors", "degree", "json"}, {"auto", "json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx features IN OUT [--measure 2rad|double|dist|func|all] [--radius R | --auto] "
                               "[--min-neighbors 30] [--degree 2] [--json]");
  const std::string measure = args.text("measure", "all");
  const std::vector<std::string> names{"2rad", "double", "dist", "func"};
  if(measure != "all" && std::find(names.begin(), names.end(), measure) == names.end())
    throw Failure(usage_error, "--measure must be 2rad, double, dist, func or all, got '" + measure + "'");
  const Mls_radius_choice radius = mls_radius_choice(args);
  const int degree = mls_degree(args);
  Point_set points = read_points(args.positional[0]);
  progress("MLS feature measures, degree " + std::to_string(degree));
  const auto np = psx::parameters::degree_fitting(degree)
                    .mls_min_neighbors(std::size_t(radius.min_neighbors))
                    .callback(progress_bar("features"));
  const psx::Mls_feature_measures measures =
    radius.automatic ? psx::compute_mls_feature_measures<CGAL::Parallel_tag>(points, np)
                     : psx::compute_mls_feature_measures<CGAL::Parallel_tag>(points, np.neighbor_radius(radius.radius));
  const std::vector<const std::vector<double>*> values{&measures.normalized.two_radii,
                                                       &measures.normalized.double_projection,
                                                       &measures.normalized.distance, &measures.normalized.functional};
  std::ostringstream json;
  json << std::setprecision(6) << "{\"points\": " << points.size() << ", \"radius\": " << measures.radius
       << ", \"second_radius\": " << measures.second_radius << ", \"not_projected\": " << measures.not_projected;
  std::string written;
  for(std::size_t m = 0; m < names.size(); ++m) {
    if(measure != "all" && measure != names[m])
      continue;
    auto property = points.add_property_map<double>("mu_" + names[m], 0.).first;
    double sum = 0.;
    std::size_t i = 0, finite = 0;
    for(auto it = points.begin(); it != points.end(); ++it, ++i) {
      property[*it] = (*values[m])[i]; // NaN where the point could not be projected
      if(!std::isnan((*values[m])[i])) {
        sum += (*values[m])[i];
        ++finite;
      }
    }
    json << ", \"mu_" << names[m] << "_mean\": " << (finite ? sum / double(finite) : 0.);
    written += " mu_" + names[m];
  }
  json << "}";
  write_points(args.positional[1], points);
  if(args.has("json"))
    std::cout << json.str() << "\n";
  else
    std::cout << "wrote " << args.positional[1] << " (properties" << written << "): " << json.str() << "\n";
  return ok;
}

// Feature-preserving denoising (thesis ch. 8, Algorithm 5; sigmoid votes of §1.5.1).
int run_denoise(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"iterations", "tau", "rho", "auto", "sigmoid-a", "sigmoid-b", "json"},
                       {"auto", "json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx denoise IN OUT [--iterations 20] [--tau 0.3 | --auto] [--rho 0.95] "
                               "[--sigmoid-a A --sigmoid-b B] [--json]");
  if(args.has("auto") && args.has("tau"))
    throw Failure(usage_error, "--tau and --auto exclude each other (--auto chooses tau)");
  const unsigned iterations = args.count("iterations", unsigned(psx::internal::defaults::nvt_iterations));
  const double tau = args.number("tau", psx::internal::defaults::nvt_tau);
  const double rho = args.number("rho", psx::internal::defaults::nvt_rho);
  const bool shape_aware = args.has("sigmoid-a") || args.has("sigmoid-b");
  const double a = args.number("sigmoid-a", rho); // checked here, passed on only when given
  const double b = args.number("sigmoid-b", psx::internal::defaults::sigmoid_b);
  if(shape_aware)
    psx::internal::check_sigmoid(a, b); // a usage error before the input is read
  try {
    psx::internal::nvt_options(psx::parameters::number_of_iterations(iterations).nvt_tau(tau).nvt_rho(rho));
  } catch(const std::invalid_argument& e) {
    throw Failure(usage_error, std::string("psx: ") + e.what());
  }
  Point_set points = read_points(args.positional[0]);
  if(!points.has_normal_map()) {
    std::cerr << "psx: the input has no normals: estimating them (PCA, k = 16, MST)\n";
    estimate_normals(points, "pca", psx::internal::defaults::nvt_normal_k, true);
  }
  // The output's `feature` property: an input one of that name (as from an earlier run) is
  // overwritten.
  auto feature = points.add_property_map<int>("feature", 0).first;
  const auto np = psx::parameters::normal_map(points.normal_map())
                    .feature_map(feature)
                    .number_of_iterations(iterations)
                    .shape_aware(shape_aware)
                    .sigmoid_b(b)
                    .callback(progress_bar("denoising"));
  progress(std::string(shape_aware ? "shape-aware " : "") + "NVT denoising, " + std::to_string(iterations) +
           " iterations");
  // --auto chooses τ, and ρ unless --rho gives it; the sigmoid's a follows ρ unless given.
  const auto run = [&](auto with_rho) {
    const auto with_tau = [&](auto p) {
      return args.has("auto") ? psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points, p.nvt_automatic_tau(true))
                              : psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points, p.nvt_tau(tau));
    };
    return args.has("sigmoid-a") ? with_tau(with_rho.sigmoid_a(a)) : with_tau(with_rho);
  };
  const psx::Nvt_denoising_summary summary = args.has("auto") && !args.has("rho") ? run(np.nvt_automatic_rho(true))
                                                                                   : run(np.nvt_rho(rho));
  write_points(args.positional[1], points);
  std::ostringstream json;
  json << std::setprecision(6) << "{\"points\": " << points.size() << ", \"iterations\": " << summary.iterations
       << ", \"tau\": " << summary.tau << ", \"rho\": " << summary.rho << ", \"epsilon\": " << summary.epsilon
       << ", \"moved_mean\": " << summary.moved_mean << ", \"corners\": " << summary.corners
       << ", \"edges\": " << summary.edges << "}";
  if(args.has("json"))
    std::cout << json.str() << "\n";
  else
    std::cout << "wrote " << args.positional[1] << " (denoised points, filtered normals, feature 0 flat 1 edge 2 corner): "
              << json.str() << "\n";
  return ok;
}

// Error measures of §8.4 between a result and a reference (a mesh, or points).
int run_compare(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"sphere", "json"}, {"sphere", "json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx compare IN REFERENCE [--sphere] [--json]");
  Point_set points = read_points(args.positional[0]);
  const std::string reference_path = args.positional[1];
  std::ostringstream json;
  json << std::setprecision(6) << "{\"points\": " << points.size();
  // A reference with faces is a surface; otherwise its points are the reference.
  Mesh mesh;
  bool is_mesh = false;
  try {
    is_mesh = CGAL::IO::read_polygon_mesh(reference_path, mesh) && !CGAL::is_empty(mesh) && faces(mesh).size() > 0;
  } catch(const std::exception&) {
    is_mesh = false;
  }
  if(is_mesh) {
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
    const psx::Distance_statistics d = psx::distances_to_surface(points, mesh);
    json << ", \"reference\": \"mesh\", \"mean\": " << d.mean << ", \"rms\": " << d.rms << ", \"max\": " << d.max
         << ", \"relative_mean\": " << d.relative_mean() << ", \"relative_rms\": " << d.relative_rms();
  } else {
    const Point_set reference = read_points(reference_path);
    const psx::Distance_statistics d = psx::distances_to_points(points, reference.points());
    json << ", \"reference\": \"points\", \"mean\": " << d.mean << ", \"rms\": " << d.rms << ", \"max\": " << d.max
         << ", \"relative_mean\": " << d.relative_mean() << ", \"relative_rms\": " << d.relative_rms();
    if(points.has_normal_map() && reference.has_normal_map() && reference.size() == points.size())
      json << ", \"mad\": " << psx::mean_angular_deviation(points.normals(), reference.normals());
  }
  if(args.has("sphere"))
    json << ", \"e_v\": " << psx::sphere_shrinkage_measure(points, Point(0., 0., 0.));
  json << "}";
  std::cout << json.str() << "\n";
  return ok;
}

// The pipeline's report: one row per stage, the figures, and what was skipped and why.
struct Pipeline_report
{
  struct Row
  {
    std::string stage, what;
    double seconds = 0.;
    std::string metrics, figure;
  };
  std::vector<Row> rows;
  std::vector<std::string> notes;
  std::string figure_jobs; // the renderer's job list: points, png, property, title

  // Times `body` (which returns the metrics text) as stage `stage`.
  template <typename Body>
  void run(const std::string& stage, const std::string& what, Body&& body)
  {
    progress("stage " + std::to_string(rows.size() + 1) + ": " + stage + " (" + what + ")");
    const auto start = std::chrono::steady_clock::now();
    Row row{stage, what, 0., body(), ""};
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rows.push_back(row);
  }
  void skip(const std::string& stage, const std::string& why)
  {
    progress("stage " + std::to_string(rows.size() + 1) + ": " + stage + " skipped (" + why + ")");
    rows.push_back(Row{stage, "skipped: " + why, 0., "", ""});
  }
  // A figure of the last stage: `points` colored by `property` ("-": none; "mesh" for an OFF).
  void figure(const std::filesystem::path& points, const std::string& property, const std::string& title)
  {
    const std::string png = points.stem().string() + (property == "-" || property == "mesh" ? "" : "_" + property) + ".png";
    figure_jobs += points.string() + "\t" + (points.parent_path() / png).string() + "\t" + property + "\t" + title + "\n";
    rows.back().figure += (rows.back().figure.empty() ? "" : " ") + png;
  }
};

// The renderer of figures (scripts/psx_figures.py): $PSX_FIGURES, else installed next to psx
// (../share/Point_set_processing_ext), else the source tree's. Empty if none is found.
std::string find_figure_renderer(const char* argv0)
{
  if(const char* given = std::getenv("PSX_FIGURES"))
    return given;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::canonical(std::filesystem::path(argv0), error);
  const std::vector<std::filesystem::path> candidates{
    error ? std::filesystem::path() : exe.parent_path().parent_path() / "share" / "Point_set_processing_ext" / "psx_figures.py",
    std::filesystem::path(PSX_SOURCE_DIR) / "scripts" / "psx_figures.py"};
  for(const auto& c : candidates)
    if(!c.empty() && std::filesystem::is_regular_file(c))
      return c.string();
  return {};
}

std::string shell_quoted(const std::string& text)
{
  std::string quoted = "'";
  for(char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string fixed(double value, int digits = 3)
{
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

// The stages of `psx pipeline`, in order; each can be skipped with --skip.
const std::vector<std::string> pipeline_stages{"normals", "sizes", "denoise", "features", "vsa", "reconstruction"};

int run_pipeline(int argc, char** argv)
{
  const Arguments args(argc, argv, 2,
                       {"out", "skip", "noise", "k", "k-min", "k-max", "sigmoid-a", "sigmoid-b", "iterations", "tau",
                        "kappa", "no-figures"},
                       {"no-figures"});
  if(args.positional.size() > 1)
    throw Failure(usage_error, "usage: psx pipeline [IN] [--out DIR] [--skip STAGE,...] [--noise 0.2] [--k 16] "
                               "[--k-min 6] [--k-max 20] [--sigmoid-a A] [--sigmoid-b B] [--iterations 20] "
                               "[--tau T] [--kappa 0.1] [--no-figures]");
  // Options first (exit code 2), then the input (3).
  std::vector<std::string> skipped;
  {
    std::stringstream list(args.text("skip", ""));
    for(std::string stage; std::getline(list, stage, ',');) {
      if(std::find(pipeline_stages.begin(), pipeline_stages.end(), stage) == pipeline_stages.end())
        throw Failure(usage_error, "--skip takes stages among normals,sizes,denoise,features,vsa,reconstruction; got '" +
                                     stage + "'");
      skipped.push_back(stage);
    }
  }
  const auto is_on = [&](const std::string& stage) {
    return std::find(skipped.begin(), skipped.end(), stage) == skipped.end();
  };
  if(!args.positional.empty() && args.has("noise"))
    throw Failure(usage_error, "--noise applies to the embedded model only (no IN)");
  const double noise = args.number("noise", 0.2);
  if(!(noise >= 0. && noise <= 10.))
    throw Failure(usage_error, "--noise must be in [0, 10] (in units of the sample spacing)");
  const unsigned k = args.count("k", 16);
  if(k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  const unsigned iterations = args.count("iterations", unsigned(psx::internal::defaults::nvt_iterations));
  const double kappa = args.number("kappa", psx::internal::defaults::vsa_kappa);
  if(!(kappa >= 0.))
    throw Failure(usage_error, "--kappa must be >= 0 (inf: no split or merge)");
  try {
    psx::internal::nvt_options(psx::parameters::number_of_iterations(iterations)
                                 .nvt_tau(args.number("tau", psx::internal::defaults::nvt_tau)));
    psx::internal::check_sigmoid(args.number("sigmoid-a", psx::internal::defaults::sigmoid_a),
                                 args.number("sigmoid-b", psx::internal::defaults::sigmoid_b));
  } catch(const std::invalid_argument& e) {
    throw Failure(usage_error, std::string("psx: ") + e.what());
  }
  const unsigned k_min = args.count("k-min", unsigned(psx::internal::defaults::k_min));
  if(k_min < 2 || args.count("k-max", unsigned(psx::internal::defaults::k_max)) < k_min)
    throw Failure(usage_error, "--k-min must be >= 2 and --k-max >= --k-min");
  const std::filesystem::path out_dir = args.text("out", "out");
  std::filesystem::create_directories(out_dir);
  const auto start = std::chrono::steady_clock::now();

  // Stage 0: the input. The embedded model is a cube sampled on a 40 x 40 grid per face (the
  // noisy cube of thesis §1.5.1), whose surface, normals and feature labels are the ground truth.
  Point_set points;
  std::vector<Vector> true_normals;
  std::vector<Point> clean_points;
  Mesh cube;
  std::string input_name;
  Pipeline_report report;
  const bool has_truth = args.positional.empty();
  if(has_truth) {
    auto model = psx::generate_cube(40, 1.);
    clean_points = model.points;
    input_name = "the embedded cube (40 x 40 samples per face, side 1)";
    report.run("noise", "Gaussian, along the normals", [&] {
      if(noise > 0.)
        psx::add_gaussian_noise(model, noise, psx::Noise_direction::along_normal, 2019);
      auto label = points.add_property_map<int>("true_label", 0).first;
      for(std::size_t i = 0; i < model.size(); ++i)
        label[*points.insert(model.points[i])] = int(model.labels[i]);
      return "sigma " + fixed(noise) + " l_nn, " + std::to_string(points.size()) + " points";
    });
    true_normals = model.normals;
    CGAL::make_hexahedron(Point(-0.5, -0.5, -0.5), Point(0.5, -0.5, -0.5), Point(0.5, 0.5, -0.5), Point(-0.5, 0.5, -0.5),
                          Point(-0.5, 0.5, 0.5), Point(-0.5, -0.5, 0.5), Point(0.5, -0.5, 0.5), Point(0.5, 0.5, 0.5), cube);
    CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  } else {
    input_name = args.positional[0];
    report.run("input", "read " + input_name, [&] {
      points = read_points(input_name);
      return std::to_string(points.size()) + " points" + (points.has_normal_map() ? " with normals" : "");
    });
    report.notes.push_back("No ground truth for a user's file: the normal errors, distances to the true surface, "
                           "MAD and ROC AUC are skipped.");
  }
  const auto write_stage = [&](const std::string& name) {
    const std::filesystem::path path = out_dir / (name + ".ply");
    write_points(path.string(), points);
    return path;
  };
  report.figure(write_stage("stage0_input"), has_truth ? "true_label" : "-", "input");
  const auto distance_to_cube = [&] { return psx::distances_to_surface(points, cube).relative_mean(); };
  const double noisy_distance = has_truth ? distance_to_cube() : 0.;

  if(is_on("normals")) {
    report.run("normals", "PCA, k = " + std::to_string(k) + ", MST orientation", [&] {
      if(points.has_normal_map())
        points.remove_normal_map();
      const std::size_t unoriented = estimate_normals(points, "pca", k, true);
      std::string metrics = std::to_string(unoriented) + " not oriented";
      if(has_truth) {
        // The error up to orientation, and the normals MST turned inward counted apart.
        const std::vector<double> degrees = psx::angular_deviations(points.normals(), true_normals);
        auto error = points.add_property_map<double>("normal_error", 0.).first;
        double sum = 0., worst = 0.;
        std::size_t inward = 0, i = 0;
        for(auto it = points.begin(); it != points.end(); ++it, ++i) {
          inward += degrees[i] > 90.;
          error[*it] = std::min(degrees[i], 180. - degrees[i]);
          sum += error[*it];
          worst = std::max(worst, error[*it]);
        }
        metrics += "; error against the true normals: mean " + fixed(sum / double(points.size())) + " deg, max " +
                   fixed(worst) + " deg, " + std::to_string(inward) + " inward";
      }
      return metrics;
    });
    report.figure(write_stage("stage1_normals"), has_truth ? "normal_error" : "-", "normals (error in degrees)");
  } else if(!points.has_normal_map())
    throw Failure(usage_error, "--skip normals needs an input with normals");
  else
    report.skip("normals", "--skip normals: the input's normals are kept");

  if(is_on("sizes")) {
    Sizes_summary summary;
    report.run("sizes", "shape-aware neighborhood sizes (§1.5)", [&] {
      summary = add_shape_aware_sizes(points, args);
      const auto d = summary.sizes.e_dim_statistics(), l = summary.sizes.e_lambda_statistics();
      return "mean E^dim " + fixed(d.mean) + ", mean E^lambda " + fixed(l.mean) + ", " +
             std::to_string(summary.sizes.failed_points.size()) + " points without a size";
    });
    std::ofstream(out_dir / "summary.json") << summary.json << "\n";
    report.figure(write_stage("stage2_sizes"), "e_dim", "eigen-entropy E^dim at the chosen size");
  } else
    report.skip("sizes", "--skip sizes");

  if(is_on("denoise")) {
    report.run("denoise", "NVT, Algorithm 5, " + std::string(args.has("tau") ? "tau " + args.text("tau", "") : "automatic tau"),
               [&] {
                 auto feature = points.add_property_map<int>("feature", 0).first;
                 const auto np = psx::parameters::normal_map(points.normal_map())
                                   .feature_map(feature)
                                   .number_of_iterations(iterations)
                                   .callback(progress_bar("denoising"));
                 const psx::Nvt_denoising_summary d =
                   args.has("tau") ? psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points, np.nvt_tau(args.number("tau", 0.)))
                                   : psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points, np.nvt_automatic_tau(true));
                 std::string metrics = std::to_string(d.iterations) + " iterations, tau " + fixed(d.tau) + ", rho " +
                                       fixed(d.rho) + ", " + std::to_string(d.edges) + " edge and " +
                                       std::to_string(d.corners) + " corner points";
                 if(has_truth)
                   metrics += "; mean distance to the true cube / diagonal " + fixed(noisy_distance) + " -> " +
                              fixed(distance_to_cube()) + ", MAD against the true normals " +
                              fixed(psx::mean_angular_deviation(points.normals(), true_normals)) + " deg";
                 return metrics;
               });
    report.figure(write_stage("stage3_denoised"), "feature", "denoised: 0 flat, 1 edge, 2 corner");
  } else
    report.skip("denoise", "--skip denoise");

  if(is_on("features")) {
    report.run("features", "MLS feature measures (ch. 7), automatic radius, degree 2", [&] {
      const psx::Mls_feature_measures features = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(
        points, psx::parameters::callback(progress_bar("features")));
      const std::vector<std::pair<std::string, const std::vector<double>*>> measures{
        {"mu_2rad", &features.normalized.two_radii},
        {"mu_double", &features.normalized.double_projection},
        {"mu_dist", &features.normalized.distance},
        {"mu_func", &features.normalized.functional}};
      std::vector<bool> is_feature;
      if(has_truth) {
        auto label = points.property_map<int>("true_label").first;
        for(auto it = points.begin(); it != points.end(); ++it)
          is_feature.push_back(label[*it] != int(psx::Feature_label::face));
      }
      std::string metrics = "r " + fixed(features.radius, 4) + ", r2 " + fixed(features.second_radius, 4) + ", " +
                            std::to_string(features.not_projected) + " not projected" +
                            (has_truth ? "; ROC AUC against the true edges and corners:" : "");
      for(const auto& [name, values] : measures) {
        auto property = points.add_property_map<double>(name, 0.).first;
        std::size_t i = 0;
        for(auto it = points.begin(); it != points.end(); ++it, ++i)
          property[*it] = (*values)[i];
        if(has_truth)
          metrics += " " + name + " " + fixed(psx::roc_auc(*values, is_feature));
      }
      return metrics;
    });
    const auto path = write_stage("stage4_features");
    report.figure(path, "mu_dist", "MLS feature measure mu_dist (7.4)");
    report.figure(path, "mu_2rad", "MLS feature measure mu_2rad (7.1)");
  } else
    report.skip("features", "--skip features");

  std::optional<psx::Vsa_segmentation> segmentation;
  if(is_on("vsa")) {
    report.run("vsa", "variational shape approximation (§5.2), kappa " + fixed(kappa), [&] {
      auto proxy = points.add_property_map<int>("proxy", 0).first;
      segmentation = psx::vsa_segment_point_set<CGAL::Parallel_tag>(
        points, psx::parameters::normal_map(points.normal_map()).proxy_map(proxy).vsa_kappa(kappa)
                  .callback(progress_bar("flooding")));
      return std::to_string(segmentation->proxies.size()) + " proxies after " + std::to_string(segmentation->floods) +
             " floods (" + psx::to_string(segmentation->stop) + "), energy " + fixed(segmentation->energy) +
             (has_truth ? " (the cube has 6 faces)" : "");
    });
    report.figure(write_stage("stage5_vsa"), "proxy", "VSA segmentation: one color per proxy");
  } else
    report.skip("vsa", "--skip vsa");

  if(is_on("reconstruction") && segmentation) {
    const std::filesystem::path off = out_dir / "stage6_reconstruction.off";
    bool written = false;
    report.run("reconstruction", "polygonal surface from the proxies (§5.3)", [&] {
      const psx::Vsa_reconstruction r = psx::vsa_reconstruct_surface(points, *segmentation);
      written = r.is_polygon_mesh &&
                CGAL::IO::write_polygon_mesh(off.string(), r.polygon_mesh, CGAL::parameters::stream_precision(17));
      std::string metrics = std::to_string(r.polygon_mesh.number_of_faces()) + " faces, " +
                            (r.closed ? "closed" : "not closed") + ", " +
                            (r.self_intersecting ? "self-intersecting" : "no self-intersection") + ", " +
                            std::to_string(r.dropped_proxies.size()) + " proxies dropped";
      if(has_truth && r.is_polygon_mesh && !CGAL::is_empty(r.triangle_mesh)) {
        const psx::Distance_statistics d = psx::distances_to_surface(clean_points, r.triangle_mesh);
        metrics += "; clean model to the reconstruction / diagonal: mean " + fixed(d.relative_mean()) + ", max " +
                   fixed(d.relative_max());
      }
      return metrics;
    });
    if(written)
      report.figure(off, "mesh", "reconstruction: one polygon per proxy");
  } else
    report.skip("reconstruction", segmentation ? "--skip reconstruction" : "needs the vsa stage");

  progress("writing results and figures");
  const std::string ply = (out_dir / "pipeline.ply").string();
  write_points(ply, points);
  std::string figures_status = "not rendered (--no-figures)";
  if(!args.has("no-figures")) {
    const std::string renderer = find_figure_renderer(argv[0]);
    const std::filesystem::path jobs = out_dir / "figures.tsv", log = out_dir / "figures.log";
    std::ofstream(jobs) << report.figure_jobs;
    // Debian's interpreter, which has python3-matplotlib, before another python3 on the PATH.
    const char* given_python = std::getenv("PSX_PYTHON");
    const std::string python =
      given_python ? given_python : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string command = shell_quoted(python) + " " + shell_quoted(renderer) + " --jobs " +
                                shell_quoted(jobs.string()) + " > " + shell_quoted(log.string()) + " 2>&1";
    if(renderer.empty())
      figures_status = "not rendered: scripts/psx_figures.py not found (set PSX_FIGURES)";
    else if(std::system(command.c_str()) != 0)
      figures_status = "not rendered: the renderer failed (python3 with matplotlib needed; see " + log.string() + ")";
    else
      figures_status = "rendered by " + renderer;
    if(figures_status.rfind("rendered", 0) != 0)
      std::cerr << "psx: warning: figures " << figures_status << "\n";
  }
  const bool rendered = figures_status.rfind("rendered", 0) == 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::ofstream md(out_dir / "report.md");
  md << "# psx pipeline report\n\n"
     << "Point_set_processing_ext " << CGAL_POINT_SET_PROCESSING_EXT_VERSION_MAJOR << "."
     << CGAL_POINT_SET_PROCESSING_EXT_VERSION_MINOR << "." << CGAL_POINT_SET_PROCESSING_EXT_VERSION_PATCH
     << ". Input: " << input_name << ", " << points.size() << " points. Total " << fixed(seconds, 3) << " s.\n\n"
     << "| stage | what | seconds | metrics |\n|---|---|---|---|\n";
  for(const auto& row : report.rows)
    md << "| " << row.stage << " | " << row.what << " | " << (row.seconds > 0. ? fixed(row.seconds, 3) : "-") << " | "
       << (row.metrics.empty() ? "-" : row.metrics) << " |\n";
  md << "\n";
  for(const auto& note : report.notes)
    md << note << "\n\n";
  md << "Figures " << figures_status << ".\n\n";
  if(rendered)
    for(const auto& row : report.rows)
      if(!row.figure.empty()) {
        md << "## " << row.stage << "\n\n";
        std::stringstream pngs(row.figure);
        for(std::string png; pngs >> png;)
          md << "![" << row.stage << "](" << png << ")\n";
        md << "\n";
      }
  md << "Files: pipeline.ply (every stage's properties on the final points), stageN_*.ply (each stage's output), "
        "stage6_reconstruction.off, summary.json.\n";
  md.close();

  std::cout << "psx pipeline: " << input_name << ", " << points.size() << " points\n";
  for(const auto& row : report.rows)
    std::cout << "  " << row.stage << ": " << (row.metrics.empty() ? row.what : row.metrics) << "\n";
  std::cout << "wrote " << (out_dir / "report.md").string() << " and " << ply << " in " << fixed(seconds, 2) << " s\n";
  return ok;
}

// psx vsa: segmentation into flat proxies (§5.2) and the polygonal reconstruction (§5.3).
int run_vsa(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"kappa", "initial-proxies", "seed", "max-iterations", "labels", "json"}, {"json"});
  if(args.positional.size() != 2)
    throw Failure(usage_error, "usage: psx vsa IN OUT.off [--kappa 0.1] [--initial-proxies 1] [--seed 0] "
                               "[--max-iterations 100] [--labels LABELS.ply] [--json]");
  const double kappa = args.number("kappa", psx::internal::defaults::vsa_kappa);
  if(!(kappa >= 0.))
    throw Failure(usage_error, "--kappa must be >= 0 (inf: no split or merge)");
  const unsigned m = args.count("initial-proxies", unsigned(psx::internal::defaults::vsa_initial_proxies));
  const unsigned seed = args.count("seed", 0);
  const unsigned iterations = args.count("max-iterations", unsigned(psx::internal::defaults::vsa_max_floods));
  if(m == 0 || iterations == 0)
    throw Failure(usage_error, "--initial-proxies and --max-iterations must be >= 1");
  Point_set points = read_points(args.positional[0]);
  if(!points.has_normal_map()) {
    std::cerr << "psx: the input has no normals: estimating them (PCA, k = 16, MST)\n";
    estimate_normals(points, "pca", 16, true);
  }
  progress("VSA segmentation, kappa " + args.text("kappa", "0.1") + " (mean squared normal deviation)");
  auto proxy = points.add_property_map<int>("proxy", 0).first;
  const psx::Vsa_segmentation segmentation = psx::vsa_segment_point_set<CGAL::Parallel_tag>(
    points, psx::parameters::normal_map(points.normal_map())
              .vsa_kappa(kappa)
              .initial_proxies(m)
              .random_seed(seed)
              .number_of_iterations(iterations)
              .proxy_map(proxy)
              .callback(progress_bar("flooding")));
  progress("reconstruction from " + std::to_string(segmentation.proxies.size()) + " proxies");
  const psx::Vsa_reconstruction reconstruction = psx::vsa_reconstruct_surface(points, segmentation);
  if(args.has("labels"))
    write_points(args.text("labels", ""), points);
  if(reconstruction.is_polygon_mesh &&
     !CGAL::IO::write_polygon_mesh(args.positional[1], reconstruction.polygon_mesh, CGAL::parameters::stream_precision(17)))
    throw Failure(computation_error, "psx: cannot write " + args.positional[1]);
  std::ostringstream json;
  json << std::setprecision(6) << "{\"proxies\": " << segmentation.proxies.size() << ", \"energy\": " << segmentation.energy
       << ", \"iterations\": " << segmentation.floods
       << ", \"converged\": " << (segmentation.stop == psx::Vsa_stop::converged ? "true" : "false")
       << ", \"stop\": \"" << psx::to_string(segmentation.stop) << "\""
       << ", \"faces\": " << reconstruction.polygon_mesh.number_of_faces()
       << ", \"closed\": " << (reconstruction.closed ? "true" : "false")
       << ", \"manifold\": " << (reconstruction.is_polygon_mesh ? "true" : "false")
       << ", \"self_intersecting\": " << (reconstruction.self_intersecting ? "true" : "false") << ", \"dropped_proxies\": [";
  for(std::size_t i = 0; i < reconstruction.dropped_proxies.size(); ++i)
    json << (i ? ", " : "") << reconstruction.dropped_proxies[i];
  json << "]}";
  if(args.has("json"))
    std::cout << json.str() << "\n";
  else
    std::cout << (reconstruction.is_polygon_mesh ? "wrote " + args.positional[1] + " (one polygon per proxy): "
                                                 : std::string("the faces do not form a polygon mesh, nothing written: "))
              << json.str() << "\n";
  return reconstruction.is_polygon_mesh ? ok : computation_error;
}

void print_usage()
{
  std::cerr << "usage: psx <command> [options]\n"
               "  normals IN OUT [--method pca|jet] [--k 16] [--orient mst|none] [--backend kd|grid]\n"
               "  neighborhoods IN OUT [--k-min 6] [--k-max 20] [--sigmoid-a A] [--sigmoid-b B|inf]\n"
               "                       [--normals mesh|pca|input] [--json]\n"
               "  density IN OUT [--weights uniform|tau|cov|arc|rbf] [--k 12] [--json]\n"
               "  mls IN OUT [--radius R | --auto] [--min-neighbors 30] [--degree 2] [--sigmoid-a A --sigmoid-b B] [--json]\n"
               "  features IN OUT [--measure 2rad|double|dist|func|all] [--radius R | --auto] [--degree 2] [--json]\n"
               "  denoise IN OUT [--iterations 20] [--tau 0.3 | --auto] [--rho 0.95] [--sigmoid-a A --sigmoid-b B] [--json]\n"
               "  compare IN REFERENCE [--sphere] [--json]\n"
               "  vsa IN OUT.off [--kappa 0.1] [--initial-proxies 1] [--seed 0] [--max-iterations 100]\n"
               "                 [--labels LABELS.ply] [--json]\n"
               "  pipeline [IN] [--out DIR] [--skip normals,sizes,denoise,features,vsa,reconstruction]\n"
               "           [--noise 0.2] [--k 16] [--k-min 6] [--k-max 20] [--sigmoid-a A] [--sigmoid-b B]\n"
               "           [--iterations 20] [--tau T] [--kappa 0.1] [--no-figures]\n"
               "  grid-study [--sets 70] [--placements 30] [--json]\n"
               "  grid-bench [--points 1000000] [--json]\n";
}

// The neighborhood grid's Figure 3.17 study (thesis ch. 3).
int run_grid_study(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"sets", "placements", "json"}, {"json"});
  if(!args.positional.empty())
    throw Failure(usage_error, "usage: psx grid-study [--sets 70] [--placements 30] [--json]");
  const unsigned sets = args.count("sets", 70), placements = args.count("placements", 30);
  if(sets == 0 || placements == 0)
    throw Failure(usage_error, "--sets and --placements must be at least 1");
  progress("Figure 3.17: " + std::to_string(sets) + " sets x " + std::to_string(placements) + " placements");
  psx_benchmark::grid::print_figure_3_17(psx_benchmark::grid::figure_3_17(sets, placements), args.has("json"),
                                         std::cout);
  return ok;
}

// The neighborhood grid against CGAL's Kd_tree: build, queries, re-stabilization.
int run_grid_bench(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, {"points", "json"}, {"json"});
  if(!args.positional.empty())
    throw Failure(usage_error, "usage: psx grid-bench [--points 1000000] [--json]");
  const unsigned points = args.count("points", 1000000);
  if(points < 1000)
    throw Failure(usage_error, "--points must be at least 1000");
  progress("grid benchmark on " + std::to_string(points) + " points (uniform and torus)");
  psx_benchmark::grid::run_benchmark(points, args.has("json"), points >= 500000 ? 3 : 5, std::cout);
  return ok;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    print_usage();
    return usage_error;
  }
  const std::string command = argv[1];
  try {
    if(command == "normals")
      return run_normals(argc, argv);
    if(command == "neighborhoods")
      return run_neighborhoods(argc, argv);
    if(command == "density")
      return run_density(argc, argv);
    if(command == "mls")
      return run_mls(argc, argv);
    if(command == "features")
      return run_features(argc, argv);
    if(command == "denoise")
      return run_denoise(argc, argv);
    if(command == "compare")
      return run_compare(argc, argv);
    if(command == "vsa")
      return run_vsa(argc, argv);
    if(command == "pipeline")
      return run_pipeline(argc, argv);
    if(command == "grid-study")
      return run_grid_study(argc, argv);
    if(command == "grid-bench")
      return run_grid_bench(argc, argv);
    if(command == "--help" || command == "help") {
      print_usage();
      return ok;
    }
    std::cerr << "psx: unknown command '" << command << "'\n";
    print_usage();
    return usage_error;
  } catch(const Failure& f) {
    std::cerr << f.what() << "\n";
    return f.code;
  } catch(const std::invalid_argument& e) {
    // psx checks its options before it reads the input: what the package refuses afterwards is
    // the data (too few points, all equal, ...).
    if(input_was_read()) {
      std::cerr << "psx: invalid input: " << e.what() << "\n";
      return input_error;
    }
    std::cerr << "psx: " << e.what() << "\n";
    return usage_error;
  } catch(const std::exception& e) {
    std::cerr << "psx: computation failed: " << e.what() << "\n";
    return computation_error;
  }
}
