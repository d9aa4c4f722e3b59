// psx features: the MLS feature measures (thesis ch. 7), normalized by (7.6), as PLY properties.
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>

#include <cmath>
#include <iostream>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

int run_features(const Arguments& args)
{
  const std::vector<std::string> names{"2rad", "double", "dist", "func"};
  const std::string measure = args.choice("measure", {"2rad", "double", "dist", "func", "all"});
  const Mls_choice mls = mls_choice(args);
  Point_set points = read_points(args.operand(0));
  progress("MLS feature measures, degree " + std::to_string(mls.degree));
  const auto np = psx::parameters::degree_fitting(mls.degree)
                    .mls_min_neighbors(std::size_t(mls.min_neighbors))
                    .mls_radius_quantile(mls.radius_quantile)
                    .neighbor_radius(mls.neighbor_radius())
                    .callback(progress_bar("features"));
  const psx::Mls_feature_measures measures = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(points, np);
  const std::vector<const std::vector<double>*> values{&measures.normalized.two_radii,
                                                       &measures.normalized.double_projection,
                                                       &measures.normalized.distance, &measures.normalized.functional};
  psx_studies::Json_object json;
  json.add("points", points.size())
    .add("radius", measures.radius)
    .add("second_radius", measures.second_radius)
    .add("not_projected", measures.not_projected)
    .add("fewer_than_min_neighbors", measures.fewer_than_min_neighbors.size());
  if(!measures.fewer_than_min_neighbors.empty())
    std::cerr << "psx: " << measures.fewer_than_min_neighbors.size() << " points have fewer than "
              << mls.min_neighbors << " neighbors of weight >= 0.1 within r (the sparsest, above the radius quantile)\n";
  std::string written = "properties";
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
    json.add("mu_" + names[m] + "_mean", finite ? sum / double(finite) : 0.);
    written += " mu_" + names[m];
  }
  write_points(args.operand(1), points);
  print_result(args, args.operand(1), written, json.str());
  return ok;
}

} // namespace

Command features_command()
{
  std::vector<Option> options{{"measure", "2rad|double|dist|func|all", "all", "which measures of ch. 7"}};
  for(const Option& o : mls_options())
    options.push_back(o);
  options.push_back(flag("json", "print the summary as JSON"));
  return {"features",
          "IN OUT",
          2,
          2,
          "The MLS feature measures mu_2rad (7.1), mu_double (7.2), mu_dist (7.4) and mu_func (7.5), "
          "normalized by (7.6): high values mark edges and corners.",
          options,
          run_features};
}

} // namespace psx_cli
