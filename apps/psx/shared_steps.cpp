#include "shared_steps.h"

#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/jet_estimate_normals.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "json_writer.h"

namespace psx_cli {

namespace psx = CGAL::Point_set_processing_ext;

Normal_estimation default_normal_estimation()
{
  Normal_estimation how;
  how.k = psx::defaults::pca_k;
  return how;
}

Orientation_summary estimate_normals(Point_set& points, const Normal_estimation& how)
{
  if(!points.has_normal_map())
    points.add_normal_map();
  const auto normals = psx::parameters::normal_map(points.normal_map());
  if(how.method != "jet" && how.backend == "grid") {
    const psx::Grid_search<Kernel> grid(std::vector<Point>(points.points().begin(), points.points().end()));
    if(how.method == "robust")
      psx::estimate_robust_normals<CGAL::Parallel_tag>(points, grid, how.k,
                                                       normals.callback(progress_bar("robust normals (grid)")));
    else
      psx::estimate_pca_normals<CGAL::Parallel_tag>(points, grid, how.k, normals.callback(progress_bar("PCA normals (grid)")));
  } else if(how.method == "pca")
    psx::estimate_pca_normals<CGAL::Parallel_tag>(points, how.k, normals.callback(progress_bar("PCA normals")));
  else if(how.method == "robust")
    psx::estimate_robust_normals<CGAL::Parallel_tag>(points, how.k, normals.callback(progress_bar("robust normals")));
  else
    CGAL::jet_estimate_normals<CGAL::Parallel_tag>(points, how.k, CGAL::parameters::normal_map(points.normal_map()));
  if(how.orientation == "none")
    return {"not oriented", 0};
  const auto method =
    how.orientation == "mst" ? psx::Normal_orientation::cgal_mst : psx::Normal_orientation::every_component;
  const psx::Normal_orientation_report report = psx::orient_normals<CGAL::Parallel_tag>(
    points, how.k, normals.normal_orientation(method).callback(progress_bar("orientation")));
  Orientation_summary summary;
  summary.unoriented = report.unoriented_points.size();
  const std::size_t components = report.number_of_components;
  summary.text = std::to_string(components) + (components == 1 ? " component, " : " components, ") +
                 (summary.unoriented == 0 ? std::string("all oriented") : std::to_string(summary.unoriented) + " not oriented");
  return summary;
}

std::string orientation_name(const Normal_estimation& how)
{
  return how.orientation == "mst" ? "CGAL's MST orientation"
         : how.orientation == "none" ? "no orientation" : "every component oriented";
}

void ensure_normals(Point_set& points, const std::string& for_what, const Normal_estimation& how)
{
  if(points.has_normal_map())
    return;
  std::cerr << "psx: the input has no normals: estimating them for " << for_what << " (" << how.method
            << ", k = " << how.k << ", " << orientation_name(how) << ")\n";
  const Orientation_summary summary = estimate_normals(points, how);
  if(summary.unoriented > 0)
    std::cerr << "psx: warning: " << summary.unoriented << " normals could not be oriented\n";
}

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

std::vector<Option> shape_aware_size_options()
{
  return {{"k-min", "K", std::to_string(psx::defaults::k_min), "smallest neighborhood size scanned (§1.4)"},
          {"k-max", "K", std::to_string(psx::defaults::k_max), "largest neighborhood size scanned"},
          {"sigmoid-a", "A", default_text(psx::defaults::sigmoid_a), "sigmoid shift a of Definition 1, in [0, 1)"},
          {"sigmoid-b", "B", default_text(psx::defaults::sigmoid_b), "sigmoid steepness b, >= 1 or inf"}};
}

void check_shape_aware_size_options(const Arguments& args)
{
  const unsigned k_min = args.count("k-min");
  if(k_min < 2 || args.count("k-max") < k_min)
    throw Failure(usage_error, "--k-min must be >= 2 and --k-max >= --k-min");
  psx::check_sigmoid_parameters(args.number("sigmoid-a"), args.number("sigmoid-b"));
}

Sizes_summary add_shape_aware_sizes(Point_set& points, const Arguments& args)
{
  const double a = args.number("sigmoid-a"), b = args.number("sigmoid-b");
  progress("choosing shape-aware neighborhood sizes (a = " + default_text(a) + ", b = " + default_text(b) + ")");
  Sizes_summary summary;
  summary.sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
    points, psx::parameters::normal_map(points.normal_map())
              .sigmoid_a(a)
              .sigmoid_b(b)
              .k_min(std::size_t(args.count("k-min")))
              .k_max(std::size_t(args.count("k-max")))
              .callback(progress_bar("sizes")));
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
  summary.json = psx_studies::Json_object()
                   .add("points", points.size())
                   .add("e_dim_avg", d.mean)
                   .add("e_lambda_avg", l.mean)
                   .add("e_dim_std", d.standard_deviation)
                   .add("e_lambda_std", l.standard_deviation)
                   .add("failed_points", s.failed_points.size())
                   .str();
  if(!s.failed_points.empty())
    std::cerr << "psx: " << s.failed_points.size()
              << " points have no non-degenerate neighborhood for any k (k_dim = 0, e_dim = nan)\n";
  return summary;
}

std::vector<Option> mls_options()
{
  return {{"radius", "R", "", "support radius r of θ (4.3), instead of the automatic one"},
          flag("auto", "the automatic radius of §7.3 (the default when --radius is not given)"),
          {"min-neighbors", "M", std::to_string(psx::defaults::mls_min_neighbors),
           "M of §7.3: neighbors of weight >= 0.1 within each point's radius r_i"},
          {"radius-quantile", "Q", default_text(psx::defaults::mls_radius_quantile),
           "the automatic radius is this quantile of the r_i (1: their maximum, §7.3); points above keep their own"},
          {"degree", "D", std::to_string(psx::defaults::mls_degree),
           "total degree of the local polynomial (4.4), 0 to " + std::to_string(psx::defaults::mls_max_degree)}};
}

Mls_choice mls_choice(const Arguments& args)
{
  Mls_choice choice;
  if(args.has("radius") && args.has("auto"))
    throw Failure(usage_error, "--radius and --auto exclude each other");
  if(args.has("radius")) {
    choice.automatic = false;
    choice.radius = args.number("radius");
    if(!(choice.radius > 0.) || !std::isfinite(choice.radius))
      throw Failure(usage_error, "--radius must be a positive number");
  }
  choice.min_neighbors = args.count("min-neighbors");
  if(choice.min_neighbors < 1)
    throw Failure(usage_error, "--min-neighbors must be >= 1");
  choice.radius_quantile = args.number("radius-quantile");
  if(!(choice.radius_quantile > 0. && choice.radius_quantile <= 1.))
    throw Failure(usage_error, "--radius-quantile must be in (0, 1]");
  if(args.has("radius") && args.has("radius-quantile"))
    throw Failure(usage_error, "--radius-quantile applies to the automatic radius only");
  const unsigned degree = args.count("degree");
  if(degree > psx::defaults::mls_max_degree)
    throw Failure(usage_error, "--degree must be in [0, " + std::to_string(psx::defaults::mls_max_degree) + "]");
  choice.degree = int(degree);
  return choice;
}

const std::map<std::string, psx::Density_weight>& density_weight_kinds()
{
  static const std::map<std::string, psx::Density_weight> kinds{{"uniform", psx::Density_weight::uniform},
                                                                {"tau", psx::Density_weight::uniform},
                                                                {"cov", psx::Density_weight::cov},
                                                                {"arc", psx::Density_weight::arc},
                                                                {"rbf", psx::Density_weight::rbf}};
  return kinds;
}

std::string density_weight_name(psx::Density_weight kind)
{
  for(const auto& [name, k] : density_weight_kinds())
    if(k == kind && name != "tau")
      return name;
  return "";
}

} // namespace psx_cli
