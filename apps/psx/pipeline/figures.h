// The figures of `psx pipeline`, rendered by scripts/psx_figures.py (matplotlib) from a job list.
#ifndef PSX_PIPELINE_FIGURES_H
#define PSX_PIPELINE_FIGURES_H

#include <filesystem>
#include <string>

namespace psx_cli {

struct Figures_outcome
{
  bool rendered = false;
  std::string status; ///< "rendered by ...", "not rendered: why"
};

/// Writes `jobs` to out_dir/figures.tsv and runs the renderer on it (log in out_dir/figures.log).
/// The renderer is $PSX_FIGURES, else installed next to psx (../share/Point_set_processing_ext),
/// else the source tree's; the interpreter $PSX_PYTHON, else Debian's /usr/bin/python3, which has
/// python3-matplotlib, before another python3 on the PATH.
Figures_outcome render_figures(const std::string& jobs, const std::filesystem::path& out_dir);

} // namespace psx_cli

#endif // PSX_PIPELINE_FIGURES_H
