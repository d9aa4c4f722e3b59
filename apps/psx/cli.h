// The command-line machinery of psx: a command is a table of options and a function; the table
// drives both the parsing of argv and the usage text, so the two cannot disagree.
#ifndef PSX_CLI_H
#define PSX_CLI_H

#include "psx_input.h"

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace psx_cli {

/// One `--name VALUE` (or `--name`, a flag) of a command.
struct Option
{
  std::string name;     ///< without the leading "--"
  std::string value;    ///< the value's placeholder in the usage ("K", "pca|jet"); empty: a flag
  std::string fallback; ///< the default, as text; empty when the command decides (see `help`)
  std::string help;     ///< one line for `psx CMD --help`
};

/// A flag: an option without a value.
inline Option flag(const std::string& name, const std::string& help) { return {name, "", "", help}; }

class Arguments;

/// A command of psx: its name, operands, options and what runs it.
struct Command
{
  std::string name;
  std::string operands;       ///< as shown in the usage: "IN OUT", "[IN]", ""
  std::size_t min_operands = 0, max_operands = 0;
  std::string summary;        ///< one sentence for `psx CMD --help`
  std::vector<Option> options;
  std::function<int(const Arguments&)> run;

  /// "psx normals IN OUT [--method pca|jet] [--k 16] ...", wrapped at 100 columns.
  std::string usage_line() const;
  /// The usage line, the summary and one line per option with its default.
  std::string help_text() const;
  const Option* option(const std::string& name) const;
};

/// argv parsed against a command's table: unknown options and missing values are usage errors.
class Arguments
{
public:
  Arguments(const Command& command, const std::vector<std::string>& argv);

  const Command& command() const { return *m_command; }
  const std::vector<std::string>& operands() const { return m_operands; }
  const std::string& operand(std::size_t i) const { return m_operands.at(i); }
  /// Whether the user gave the option (defaults do not count).
  bool has(const std::string& name) const { return m_given.count(name) > 0; }
  /// The option's text: the given one, else the table's default.
  std::string text(const std::string& name) const;
  /// The option as a number ("inf" is infinity): the given one, else the table's default.
  double number(const std::string& name) const;
  /// The option as a non-negative integer.
  unsigned count(const std::string& name) const;
  /// The option as one of `choices`, else a usage error that lists them.
  std::string choice(const std::string& name, const std::vector<std::string>& choices) const;

private:
  const Option& declared(const std::string& name) const;

  const Command* m_command;
  std::vector<std::string> m_operands;
  std::map<std::string, std::string> m_given;
};

/// The text of a default value: 0.75, 16, 1e-10 (the fewest digits that read back the same).
std::string default_text(double value);

/// argv[0] of psx, as main() received it (the pipeline finds its figure renderer next to it).
std::string& program_path();

/// "psx: STAGE" on stderr.
void progress(const std::string& stage);
/// A callback for the package's `callback` parameter: a line on stderr every 10 %.
std::function<bool(double)> progress_bar(const std::string& stage);

/// Writes a point set by extension (PLY/OFF/XYZ, 17 digits), creating the folder.
void write_points(const std::string& path, Point_set& points);

/// Prints `json` (with `--json`) or "wrote OUT (what): json" on stdout.
void print_result(const Arguments& args, const std::string& written, const std::string& what,
                  const std::string& json);

} // namespace psx_cli

#endif // PSX_CLI_H
