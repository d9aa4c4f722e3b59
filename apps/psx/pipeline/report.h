// The report of `psx pipeline`: one row per stage (what ran, its time, its metrics), the figures
// to render, and the notes; written as report.md.
#ifndef PSX_PIPELINE_REPORT_H
#define PSX_PIPELINE_REPORT_H

#include <filesystem>
#include <string>
#include <vector>

namespace psx_cli {

class Pipeline_report
{
public:
  struct Row
  {
    std::string stage, what;
    double seconds = 0.;
    std::string metrics;
    std::vector<std::string> figures; // PNG file names, in out_dir
  };

  /// Times `body`, which returns the metrics text, as stage `stage`.
  template <typename Body>
  void run(const std::string& stage, const std::string& what, Body&& body);
  /// A row for a stage that did not run, and why.
  void skip(const std::string& stage, const std::string& why);
  /// A figure of the last stage: `points` colored by `property` ("-": none; "mesh" for an OFF).
  void figure(const std::filesystem::path& points, const std::string& property, const std::string& title);
  void note(const std::string& text) { m_notes.push_back(text); }

  const std::vector<Row>& rows() const { return m_rows; }
  /// The renderer's job list: points, png, property, title; one line per figure.
  const std::string& figure_jobs() const { return m_figure_jobs; }

  /// report.md: the table, the notes, the figures (if `rendered`), the files.
  void write_markdown(const std::filesystem::path& path, const std::string& input_name, std::size_t nb_points,
                      double seconds, const std::string& figures_status, bool rendered) const;

private:
  void announce(const std::string& text) const;

  std::vector<Row> m_rows;
  std::vector<std::string> m_notes;
  std::string m_figure_jobs;
};

/// Seconds on a steady clock, for the report's times.
double now_seconds();

template <typename Body>
void Pipeline_report::run(const std::string& stage, const std::string& what, Body&& body)
{
  announce("stage " + std::to_string(m_rows.size() + 1) + ": " + stage + " (" + what + ")");
  const double start = now_seconds();
  Row row{stage, what, 0., body(), {}};
  row.seconds = now_seconds() - start;
  m_rows.push_back(row);
}

/// `value` with `digits` significant digits, for the report's text.
std::string fixed(double value, int digits = 3);

} // namespace psx_cli

#endif // PSX_PIPELINE_REPORT_H
