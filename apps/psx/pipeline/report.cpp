#include "report.h"

#include "../cli.h"

#include <CGAL/Point_set_processing_ext/version.h>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace psx_cli {

double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string fixed(double value, int digits)
{
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

void Pipeline_report::announce(const std::string& text) const { progress(text); }

void Pipeline_report::skip(const std::string& stage, const std::string& why)
{
  announce("stage " + std::to_string(m_rows.size() + 1) + ": " + stage + " skipped (" + why + ")");
  m_rows.push_back(Row{stage, "skipped: " + why, 0., "", {}});
}

void Pipeline_report::figure(const std::filesystem::path& points, const std::string& property, const std::string& title)
{
  const bool plain = property == "-" || property == "mesh";
  const std::string png = points.stem().string() + (plain ? "" : "_" + property) + ".png";
  m_figure_jobs += points.string() + "\t" + (points.parent_path() / png).string() + "\t" + property + "\t" + title + "\n";
  m_rows.back().figures.push_back(png);
}

void Pipeline_report::write_markdown(const std::filesystem::path& path, const std::string& input_name,
                                     std::size_t nb_points, double seconds, const std::string& figures_status,
                                     bool rendered) const
{
  std::ofstream md(path);
  md << "# psx pipeline report\n\n"
     << "Point_set_processing_ext " << CGAL_POINT_SET_PROCESSING_EXT_VERSION_MAJOR << "."
     << CGAL_POINT_SET_PROCESSING_EXT_VERSION_MINOR << "." << CGAL_POINT_SET_PROCESSING_EXT_VERSION_PATCH
     << ". Input: " << input_name << ", " << nb_points << " points. Total " << fixed(seconds, 3) << " s.\n\n"
     << "| stage | what | seconds | metrics |\n|---|---|---|---|\n";
  for(const Row& row : m_rows)
    md << "| " << row.stage << " | " << row.what << " | " << (row.seconds > 0. ? fixed(row.seconds, 3) : "-") << " | "
       << (row.metrics.empty() ? "-" : row.metrics) << " |\n";
  md << "\n";
  for(const std::string& note : m_notes)
    md << note << "\n\n";
  md << "Figures " << figures_status << ".\n\n";
  if(rendered)
    for(const Row& row : m_rows)
      if(!row.figures.empty()) {
        md << "## " << row.stage << "\n\n";
        for(const std::string& png : row.figures)
          md << "![" << row.stage << "](" << png << ")\n";
        md << "\n";
      }
  md << "Files: pipeline.ply (every stage's properties on the final points), stageN_*.ply (each stage's output), "
        "stage6_reconstruction.off, summary.json.\n";
}

} // namespace psx_cli
