// psx denoise: feature-preserving denoising (thesis ch. 8, Algorithm 5; sigmoid votes of §1.5.1).
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>

#include <optional>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

int run_denoise(const Arguments& args)
{
  if(args.has("auto") && args.has("tau"))
    throw Failure(usage_error, "--tau and --auto exclude each other (--auto chooses tau)");
  const unsigned iterations = args.count("iterations");
  const double tau = args.number("tau"), rho = args.number("rho");
  const bool shape_aware = args.has("sigmoid-a") || args.has("sigmoid-b");
  // The sigmoid's a follows ρ unless given (nvt_denoise_point_set's own default).
  const double a = args.has("sigmoid-a") ? args.number("sigmoid-a") : rho;
  const double b = args.number("sigmoid-b");
  if(shape_aware)
    psx::check_sigmoid_parameters(a, b);
  psx::check_nvt_parameters(psx::parameters::number_of_iterations(iterations).nvt_tau(tau).nvt_rho(rho));
  const auto initial = args.choice("initial-normals", {"robust", "pca"}) == "robust" ? psx::Nvt_initial_normals::robust
                                                                                      : psx::Nvt_initial_normals::pca;
  const auto features = args.choice("features", {"tangent-planes", "covariance"}) == "tangent-planes"
                          ? psx::Nvt_features::tangent_planes
                          : psx::Nvt_features::covariance;
  Point_set points = read_points(args.operand(0));
  // The normals nvt_denoise_point_set() would estimate, here so that the filtered ones are written.
  Normal_estimation how = default_normal_estimation();
  how.method = initial == psx::Nvt_initial_normals::robust ? "robust" : "pca";
  ensure_normals(points, "the votes", how);
  // The output's `feature` property: an input one of that name (as from an earlier run) is
  // overwritten.
  auto feature = points.add_property_map<int>("feature", 0).first;
  // --auto chooses τ, and ρ unless --rho gives it; the sigmoid's a follows ρ unless given.
  const bool automatic_rho = args.has("auto") && !args.has("rho");
  const auto maybe = [](bool given, double value) {
    return psx::Optional_parameter<double>{given ? std::optional<double>(value) : std::nullopt};
  };
  const auto np = psx::parameters::normal_map(points.normal_map())
                    .nvt_feature_map(feature)
                    .nvt_features(features)
                    .number_of_iterations(iterations)
                    .shape_aware(shape_aware)
                    .sigmoid_a(maybe(args.has("sigmoid-a"), a))
                    .sigmoid_b(b)
                    .nvt_automatic_tau(args.has("auto"))
                    .nvt_tau(maybe(!args.has("auto"), tau))
                    .nvt_automatic_rho(automatic_rho)
                    .nvt_rho(maybe(!automatic_rho, rho))
                    .callback(progress_bar("denoising"));
  progress(std::string(shape_aware ? "shape-aware " : "") + "NVT denoising, " + std::to_string(iterations) +
           " iterations");
  const psx::Nvt_denoising_summary summary = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points, np);
  write_points(args.operand(1), points);
  const std::string json = psx_studies::Json_object()
                             .add("points", points.size())
                             .add("iterations", summary.iterations)
                             .add("tau", summary.tau)
                             .add("rho", summary.rho)
                             .add("epsilon", summary.epsilon)
                             .add("moved_mean", summary.moved_mean)
                             .add("corners", summary.corners)
                             .add("edges", summary.edges)
                             .add("flats", summary.flats)
                             .add("features", features == psx::Nvt_features::tangent_planes ? "tangent-planes" : "covariance")
                             .add("noise", summary.noise)
                             .str();
  print_result(args, args.operand(1), "denoised points, filtered normals, feature 0 flat 1 edge 2 corner", json);
  return ok;
}

} // namespace

Command denoise_command()
{
  namespace defaults = psx::defaults;
  return {"denoise",
          "IN OUT",
          2,
          2,
          "Denoises the points and their normals by the normal voting tensor and restricted quadric error "
          "metrics (thesis ch. 8, Algorithm 5).",
          {{"iterations", "I", std::to_string(defaults::nvt_iterations), "iterations of Algorithm 5"},
           {"tau", "T", default_text(defaults::nvt_tau), "τ of the binary eigenvalue optimization"},
           flag("auto", "choose τ (and ρ unless --rho is given) from the data"),
           {"rho", "R", default_text(defaults::nvt_rho), "ρ, the cosine of the voters' cone (8.1)"},
           {"sigmoid-a", "A", "", "shape-aware votes (§1.5.1) with this sigmoid shift a (default ρ)"},
           {"sigmoid-b", "B", default_text(defaults::sigmoid_b), "shape-aware votes with this steepness b"},
           {"initial-normals", "robust|pca", "robust", "normals estimated where the input has none"},
           {"features", "tangent-planes|covariance", "tangent-planes",
            "corners and edges from the tangent planes through a point, or the thesis's covariance (8.8)"},
           flag("json", "print the summary as JSON")},
          run_denoise};
}

} // namespace psx_cli
