// psx curvature: principal curvatures κ1 >= κ2 per point, from the least-squares fit of the
// second fundamental form (the default), Taubin's shape operator (thesis ch. 6) or CGAL's
// Monge jet fit, all on the same relaxed k-nearest neighborhoods.
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

const std::vector<std::string> methods{"fit", "taubin", "monge"};
const std::vector<std::string> fits{"noise-tolerant", "through-point"};

// The median of the finite values, NaN if there are none.
double finite_median(std::vector<double> values)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if(values.empty())
    return std::numeric_limits<double>::quiet_NaN();
  const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

int run_curvature(const Arguments& args)
{
  const std::string method = args.choice("method", methods);
  const std::string fit_name = args.choice("fit", fits);
  const std::string kind_name = args.choice("weights", {"uniform", "cov", "arc", "rbf"});
  const unsigned k = args.count("k");
  if(k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  if(args.has("fit") && method != "fit")
    throw Failure(usage_error, "--fit applies to --method fit only");
  Point_set points = read_points(args.operand(0));
  ensure_normals(points, "the curvature signs");

  progress("principal curvatures (" + method + ", " + kind_name + " weights, relaxed " + std::to_string(k) + " nearest)");
  const auto search = psx::make_kd_tree_search<CGAL::Parallel_tag>(points);
  const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
    search, psx::parameters::density_weight(density_weight_kinds().at(kind_name))
              .neighborhood(psx::Neighborhood::relaxed_k_nearest(k))
              .callback(progress_bar("weights")));
  std::vector<std::array<double, 3>> normals;
  for(auto it = points.begin(); it != points.end(); ++it) {
    const Vector& n = points.normal(*it);
    normals.push_back({n.x(), n.y(), n.z()});
  }
  const psx::Curvature_fit fit = fit_name == "through-point" ? psx::Curvature_fit::through_point : psx::Curvature_fit::noise_tolerant;
  const std::vector<psx::Principal_curvatures> curvatures =
    method == "fit"      ? psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals, fit)
    : method == "taubin" ? psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals)
                         : psx::estimate_monge_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals);

  auto max_curvature = points.add_property_map<double>("max_curvature", 0.).first;
  auto min_curvature = points.add_property_map<double>("min_curvature", 0.).first;
  std::vector<double> k1s, k2s;
  std::size_t i = 0, nb_without_curvature = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i) {
    max_curvature[*it] = curvatures[i].k1; // NaN where the neighborhood cannot give II
    min_curvature[*it] = curvatures[i].k2;
    k1s.push_back(curvatures[i].k1);
    k2s.push_back(curvatures[i].k2);
    if(std::isnan(curvatures[i].k1))
      ++nb_without_curvature;
  }
  if(nb_without_curvature > 0)
    std::cerr << "psx: " << nb_without_curvature
              << " points have no curvature (too few neighbors, or neighbors that leave it undetermined): nan\n";
  write_points(args.operand(1), points);
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for(const double k1 : k1s)
    if(std::isfinite(k1)) {
      lowest = std::min(lowest, k1);
      highest = std::max(highest, k1);
    }
  const std::string json = psx_studies::Json_object()
                             .add("points", points.size())
                             .add("method", method == "fit" ? method + " (" + fit_name + ")" : method)
                             .add("weights", kind_name)
                             .add("k", k)
                             .add("median_max_curvature", finite_median(k1s))
                             .add("median_min_curvature", finite_median(k2s))
                             .add("max_curvature_range", std::vector<double>{lowest, highest})
                             .add("without_curvature", nb_without_curvature)
                             .str();
  print_result(args, args.operand(1), "properties max_curvature min_curvature", json);
  return ok;
}

} // namespace

Command curvature_command()
{
  return {"curvature",
          "IN OUT",
          2,
          2,
          "Principal curvatures max_curvature >= min_curvature of every point, positive where the surface "
          "bends away from the normals (the input's, else estimated and oriented): a least-squares fit of "
          "the second fundamental form (fit), Taubin's shape operator of thesis ch. 6 (taubin) or CGAL's "
          "Monge jet fit (monge), on the same relaxed k-nearest neighborhoods.",
          {{"method", "fit|taubin|monge", "fit", "the estimator"},
           {"fit", "noise-tolerant|through-point", "noise-tolerant",
            "with --method fit: fit the point's offset from the surface (noisy input) or pass through it (clean input)"},
           {"weights", "uniform|cov|arc|rbf", density_weight_name(psx::defaults::curvature_weight),
            "the directional density weights σ of the neighbors"},
           {"k", "K", std::to_string(psx::defaults::density_k), "k of the relaxed neighborhoods (1.7)"},
           flag("json", "print the summary as JSON")},
          run_curvature};
}

} // namespace psx_cli
