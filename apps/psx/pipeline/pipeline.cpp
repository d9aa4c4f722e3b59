// psx pipeline: the package's systems chained in the order a user meets them, with a report of
// each stage's time and metrics (against the ground truth of the embedded cube) and figures.
#include "../commands/commands.h"
#include "../shared_steps.h"
#include "stages.h"

#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>

#include <algorithm>
#include <sstream>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

std::string stage_list()
{
  std::string list;
  for(const std::string& stage : pipeline_stages())
    list += (list.empty() ? "" : ",") + stage;
  return list;
}

// Options first (exit code 2), then the input (3).
Pipeline_settings settings_of(const Arguments& args)
{
  Pipeline_settings settings;
  std::stringstream list(args.text("skip"));
  for(std::string stage; std::getline(list, stage, ',');) {
    const auto& stages = pipeline_stages();
    if(std::find(stages.begin(), stages.end(), stage) == stages.end())
      throw Failure(usage_error, "--skip takes stages among " + stage_list() + "; got '" + stage + "'");
    settings.skipped.push_back(stage);
  }
  if(!args.operands().empty() && args.has("noise"))
    throw Failure(usage_error, "--noise applies to the embedded model only (no IN)");
  settings.noise = args.number("noise");
  if(!(settings.noise >= 0. && settings.noise <= 10.))
    throw Failure(usage_error, "--noise must be in [0, 10] (in units of the sample spacing)");
  settings.k = args.count("k");
  if(settings.k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  settings.iterations = args.count("iterations");
  settings.kappa = args.number("kappa");
  if(!(settings.kappa >= 0.))
    throw Failure(usage_error, "--kappa must be >= 0 (inf: no split or merge)");
  settings.automatic_tau = !args.has("tau");
  settings.tau = settings.automatic_tau ? psx::defaults::nvt_tau : args.number("tau");
  psx::check_nvt_parameters(psx::parameters::number_of_iterations(settings.iterations).nvt_tau(settings.tau));
  check_shape_aware_size_options(args);
  settings.out_dir = args.text("out");
  settings.figures = !args.has("no-figures");
  return settings;
}

int run_pipeline(const Arguments& args) { return run_pipeline_stages(args, settings_of(args)); }

} // namespace

Command pipeline_command()
{
  namespace defaults = psx::defaults;
  std::vector<Option> options{
    {"out", "DIR", "out", "folder of the report, the stages' files and the figures"},
    {"skip", "STAGE,...", "", "stages to switch off, among " + stage_list()},
    {"noise", "S", "0.2", "σ of the embedded cube's Gaussian noise along the normals, in sample spacings"},
    {"k", "K", std::to_string(defaults::pca_k), "k of the PCA normals"}};
  for(const Option& o : shape_aware_size_options())
    options.push_back(o);
  options.push_back({"iterations", "I", std::to_string(defaults::nvt_iterations), "iterations of the denoising"});
  options.push_back({"tau", "T", "", "τ of the denoising (default: chosen from the data)"});
  options.push_back({"kappa", "K", default_text(defaults::vsa_kappa), "κ of the segmentation"});
  options.push_back(flag("no-figures", "do not render the figures"));
  return {"pipeline",
          "[IN]",
          0,
          1,
          "Runs normals, shape-aware sizes, denoising, MLS feature measures, VSA and the reconstruction on "
          "IN, or on an embedded noisy cube whose ground truth the report measures against; writes "
          "DIR/report.md, each stage's points and a figure per stage.",
          options,
          run_pipeline};
}

} // namespace psx_cli
