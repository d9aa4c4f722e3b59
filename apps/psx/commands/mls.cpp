// psx mls: the MLS projection of every point (thesis §4.4.1; shape-aware §1.5.2 with
// --sigmoid-a/-b), with the normals of the local polynomials.
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/mls_projection.h>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

int run_mls(const Arguments& args)
{
  const Mls_choice mls = mls_choice(args);
  const bool shape_aware = args.has("sigmoid-a") || args.has("sigmoid-b");
  const bool adaptive = args.choice("adaptive", {"on", "off"}) == "on";
  if(!mls.automatic && args.has("adaptive") && adaptive)
    throw Failure(usage_error, "--adaptive on applies to the automatic radius only");
  const double a = args.number("sigmoid-a"), b = args.number("sigmoid-b");
  psx::check_sigmoid_parameters(a, b);
  Point_set points = read_points(args.operand(0));
  if(shape_aware)
    ensure_normals(points, "the shape-aware weights");
  auto mls_normals = points.add_property_map<Vector>("psx_mls_normal", Vector(0., 0., 0.)).first;
  const auto np = psx::parameters::degree_fitting(mls.degree)
                    .mls_min_neighbors(std::size_t(mls.min_neighbors))
                    .mls_radius_quantile(mls.radius_quantile)
                    .mls_adaptive_radius(adaptive && mls.automatic)
                    .shape_aware(shape_aware)
                    .sigmoid_a(a)
                    .sigmoid_b(b)
                    .mls_projected_normal_map(mls_normals)
                    .callback(progress_bar("MLS projection"));
  progress(std::string(shape_aware ? "shape-aware " : "") + "MLS projection, degree " + std::to_string(mls.degree) + ", " +
           (mls.automatic ? "automatic radius (M = " + std::to_string(mls.min_neighbors) + (adaptive ? ", adapted" : "") + ")"
                          : "radius " + default_text(mls.radius)));
  // The input normals (if any) orient the output ones and feed the shape-aware weights; a new
  // normal map (zero: orientation arbitrary) receives the output otherwise.
  if(!points.has_normal_map())
    points.add_normal_map();
  const psx::Mls_summary summary = psx::mls_project_point_set<CGAL::Parallel_tag>(
    points, np.normal_map(points.normal_map()).neighbor_radius(mls.neighbor_radius()));
  for(auto it = points.begin(); it != points.end(); ++it)
    points.normal(*it) = mls_normals[*it];
  points.remove_property_map(mls_normals);
  write_points(args.operand(1), points);
  const std::string json = psx_studies::Json_object()
                             .add("points", points.size())
                             .add("radius", summary.radius)
                             .add("not_converged", summary.not_converged)
                             .add("too_few_neighbors", summary.too_few_neighbors)
                             .add("own_radius", summary.own_radius)
                             .add("noise_level", summary.noise_level)
                             .add("radius_factor_counts", std::vector<std::size_t>(summary.radius_factor_counts.begin(),
                                                                                   summary.radius_factor_counts.end()))
                             .add("mean_displacement", summary.mean_displacement)
                             .str();
  print_result(args, args.operand(1), "projected points, nx ny nz of the local polynomials", json);
  return ok;
}

} // namespace

Command mls_command()
{
  std::vector<Option> options = mls_options();
  options.push_back({"adaptive", "on|off", psx::defaults::mls_adaptive_radius ? "on" : "off",
                     "per point, the radius among 1/sqrt(2) to 2 times the automatic one whose projection agrees "
                     "with the smaller radii' within the noise (off: the automatic radius, as the thesis)"});
  options.push_back({"sigmoid-a", "A", default_text(psx::defaults::sigmoid_a),
                     "shape-aware weights (§1.5.2) with this sigmoid shift a (off unless -a or -b is given)"});
  options.push_back({"sigmoid-b", "B", default_text(psx::defaults::sigmoid_b), "their sigmoid steepness b"});
  options.push_back(flag("json", "print the summary as JSON"));
  return {"mls",
          "IN OUT",
          2,
          2,
          "Projects every point onto the MLS surface of Sober and Levin (thesis §4.4.1): a local plane, "
          "then a polynomial of the given degree over it.",
          options,
          run_mls};
}

} // namespace psx_cli
