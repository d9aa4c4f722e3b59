// The stages of `psx pipeline`, in order: input (or the embedded noisy cube), normals, sizes,
// denoise, features, vsa, reconstruction. Each writes its output and a row of the report.
#ifndef PSX_PIPELINE_STAGES_H
#define PSX_PIPELINE_STAGES_H

#include "../cli.h"

#include <filesystem>
#include <string>
#include <vector>

namespace psx_cli {

/// The stages that --skip can switch off, in the order they run.
const std::vector<std::string>& pipeline_stages();

/// The pipeline's parameters, checked (usage errors) before any input is read.
struct Pipeline_settings
{
  std::filesystem::path out_dir;
  std::vector<std::string> skipped;
  double noise = 0.;      ///< σ of the embedded model's noise, in sample spacings
  unsigned k = 0;         ///< k of the PCA normals
  unsigned iterations = 0;
  bool automatic_tau = true;
  double tau = 0.;        ///< when not automatic
  double kappa = 0.;
  bool figures = true;

  bool is_on(const std::string& stage) const;
};

/// Runs the stages on args' operand (or the embedded cube), writes report.md and the files.
int run_pipeline_stages(const Arguments& args, const Pipeline_settings& settings);

} // namespace psx_cli

#endif // PSX_PIPELINE_STAGES_H
