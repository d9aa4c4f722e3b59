// psx density: directional density weights (thesis ch. 6) and what they correct: principal
// curvatures from Taubin's shape operator and weighted PCA normals.
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>

#include <cmath>
#include <iostream>
#include <limits>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

int run_density(const Arguments& args)
{
  const std::string kind_name = args.choice("weights", {"uniform", "tau", "cov", "arc", "rbf"});
  const unsigned k = args.count("k");
  if(k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  Point_set points = read_points(args.operand(0));
  ensure_normals(points, "the curvature signs");

  progress("density weights (" + kind_name + ", relaxed " + std::to_string(k) + " nearest)");
  const auto search = psx::make_kd_tree_search<CGAL::Parallel_tag>(points);
  const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
    search, psx::parameters::density_weight(density_weight_kinds().at(kind_name))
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
  write_points(args.operand(1), points);
  const std::string json = psx_studies::Json_object()
                             .add("points", points.size())
                             .add("max_curvature_range", std::vector<double>{lowest, highest})
                             .add("mean_abs_weight_deviation", deviation_sum / double(points.size()))
                             .add("without_curvature", nb_without_curvature)
                             .str();
  print_result(args, args.operand(1), "properties k1 k2 max_curvature mean_weight_deviation nx ny nz", json);
  return ok;
}

} // namespace

Command density_command()
{
  return {"density",
          "IN OUT",
          2,
          2,
          "Directional density weights (thesis ch. 6) on relaxed k-nearest neighborhoods, the principal "
          "curvatures of Taubin's shape operator they weight, and weighted PCA normals.",
          {{"weights", "uniform|tau|cov|arc|rbf", density_weight_name(psx::defaults::density_weight), "the weights σ (tau: Taubin's, the same as uniform)"},
           {"k", "K", std::to_string(psx::defaults::density_k),
            "k of the relaxed neighborhoods (1.7)"},
           flag("json", "print the summary as JSON")},
          run_density};
}

} // namespace psx_cli
