// psx: the command-line front end of Point_set_processing_ext, a thin layer over the headers.
// `psx --help` lists the commands, `psx CMD --help` one command's options and defaults; both
// come from the commands' tables (commands/, pipeline/).
//
// Formats by extension (PLY/OFF/XYZ); per-point results as named PLY properties; progress on
// stderr; exit codes: 0 ok, 2 usage error, 3 unreadable or invalid input, 4 computation failed.
#include "commands/commands.h"

#include <CGAL/Point_set_processing_ext/Invalid_input_data.h>

#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace psx_cli;

std::string usage(const std::vector<Command>& commands)
{
  std::string text = "usage: psx <command> [options]   (psx <command> --help: its options and defaults)\n";
  for(const Command& c : commands) {
    // Without "psx ", and so 4 columns less indent on the continuation lines, 2 more for the list.
    const std::string line = c.usage_line();
    std::string indented = "  ";
    for(std::size_t i = 4; i < line.size(); ++i)
      if(line[i] == '\n') {
        indented += "\n  ";
        i += 4;
      } else
        indented += line[i];
    text += indented + "\n";
  }
  return text;
}

} // namespace

int main(int argc, char** argv)
{
  program_path() = argv[0];
  const std::vector<Command> commands = all_commands();
  if(argc < 2) {
    std::cerr << usage(commands);
    return usage_error;
  }
  const std::string name = argv[1];
  if(name == "--help" || name == "help") {
    std::cout << usage(commands);
    return ok;
  }
  const std::vector<std::string> rest(argv + 2, argv + argc);
  for(const Command& command : commands) {
    if(command.name != name)
      continue;
    try {
      for(const std::string& a : rest)
        if(a == "--help") {
          std::cout << command.help_text();
          return ok;
        }
      return command.run(Arguments(command, rest));
    } catch(const Failure& f) {
      std::cerr << f.what() << "\n";
      return f.code;
    } catch(const CGAL::Point_set_processing_ext::Invalid_input_data& e) {
      std::cerr << "psx: invalid input: " << e.what() << "\n";
      return input_error;
    } catch(const std::invalid_argument& e) {
      // The package's own word for a bad parameter: the options psx passed it.
      std::cerr << "psx " << name << ": " << e.what() << "\n";
      return usage_error;
    } catch(const std::exception& e) {
      std::cerr << "psx: computation failed: " << e.what() << "\n";
      return computation_error;
    }
  }
  std::cerr << "psx: unknown command '" << name << "'\n" << usage(commands);
  return usage_error;
}
