#include "figures.h"

#include "../cli.h"

#include <cstdlib>
#include <fstream>
#include <vector>

namespace psx_cli {

namespace {

std::string find_figure_renderer()
{
  if(const char* given = std::getenv("PSX_FIGURES"))
    return given;
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::canonical(std::filesystem::path(program_path()), error);
  const std::vector<std::filesystem::path> candidates{
    error ? std::filesystem::path()
          : exe.parent_path().parent_path() / "share" / "Point_set_processing_ext" / "psx_figures.py",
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

} // namespace

Figures_outcome render_figures(const std::string& jobs, const std::filesystem::path& out_dir)
{
  Figures_outcome outcome;
  const std::string renderer = find_figure_renderer();
  if(renderer.empty()) {
    outcome.status = "not rendered: scripts/psx_figures.py not found (set PSX_FIGURES)";
    return outcome;
  }
  const std::filesystem::path jobs_path = out_dir / "figures.tsv", log = out_dir / "figures.log";
  std::ofstream(jobs_path) << jobs;
  const char* given_python = std::getenv("PSX_PYTHON");
  const std::string python =
    given_python ? given_python : std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = shell_quoted(python) + " " + shell_quoted(renderer) + " --jobs " +
                              shell_quoted(jobs_path.string()) + " > " + shell_quoted(log.string()) + " 2>&1";
  if(std::system(command.c_str()) != 0) {
    outcome.status = "not rendered: the renderer failed (python3 with matplotlib needed; see " + log.string() + ")";
    return outcome;
  }
  outcome.rendered = true;
  outcome.status = "rendered by " + renderer;
  return outcome;
}

} // namespace psx_cli
