#include "cli.h"

#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace psx_cli {

namespace {

bool is_number(const std::string& text)
{
  try {
    std::size_t used = 0;
    std::stod(text, &used);
    return used == text.size();
  } catch(const std::exception&) {
    return false;
  }
}

// "[--k 16]" (a numeric default), "[--method pca|jet]", "[--out DIR]", "[--json]".
std::string usage_item(const Option& o)
{
  if(o.value.empty())
    return "[--" + o.name + "]";
  const bool is_choice = o.value.find('|') != std::string::npos;
  return "[--" + o.name + " " + (!is_choice && is_number(o.fallback) ? o.fallback : o.value) + "]";
}

// `text` broken into lines of at most `width` columns at spaces.
std::string wrapped(const std::string& text, std::size_t width)
{
  std::string out, line;
  std::istringstream words(text);
  for(std::string word; words >> word;) {
    if(!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

} // namespace

const Option* Command::option(const std::string& option_name) const
{
  for(const Option& o : options)
    if(o.name == option_name)
      return &o;
  return nullptr;
}

std::string Command::usage_line() const
{
  constexpr std::size_t width = 100;
  std::string text = "psx " + name + (operands.empty() ? "" : " " + operands);
  const std::size_t indent = 4 + name.size() + 1;
  std::size_t line_start = 0;
  for(const Option& o : options) {
    const std::string item = usage_item(o);
    if(text.size() - line_start + 1 + item.size() > width) {
      text += "\n" + std::string(indent, ' ');
      line_start = text.size() - indent;
    } else
      text += " ";
    text += item;
  }
  return text;
}

std::string Command::help_text() const
{
  std::ostringstream text;
  // The continuation lines of the usage move right by the width of "usage: ".
  std::string usage = usage_line();
  for(std::size_t at = usage.find('\n'); at != std::string::npos; at = usage.find('\n', at + 1))
    usage.insert(at + 1, "       ");
  text << "usage: " << usage << "\n\n" << wrapped(summary, 100) << "\n\n";
  std::size_t column = 0;
  for(const Option& o : options)
    column = std::max(column, o.name.size() + (o.value.empty() ? 0 : o.value.size() + 1));
  for(const Option& o : options) {
    const std::string left = o.name + (o.value.empty() ? "" : " " + o.value);
    text << "  --" << left << std::string(column - left.size() + 2, ' ') << o.help;
    if(!o.fallback.empty())
      text << " (default " << o.fallback << ")";
    text << "\n";
  }
  text << "  --help" << std::string(column > 4 ? column - 4 + 2 : 2, ' ') << "this text\n";
  return text.str();
}

Arguments::Arguments(const Command& command, const std::vector<std::string>& argv) : m_command(&command)
{
  for(std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if(a.rfind("--", 0) != 0) {
      m_operands.push_back(a);
      continue;
    }
    const std::string option_name = a.substr(2);
    const Option* o = command.option(option_name);
    if(o == nullptr)
      throw Failure(usage_error, "psx " + command.name + ": unknown option " + a + " (psx " + command.name +
                                   " --help lists them)");
    if(o->value.empty())
      m_given[option_name] = "1";
    else if(i + 1 < argv.size())
      m_given[option_name] = argv[++i];
    else
      throw Failure(usage_error, "psx " + command.name + ": option " + a + " needs a value (" + o->value + ")");
  }
  if(m_operands.size() < command.min_operands || m_operands.size() > command.max_operands)
    throw Failure(usage_error, "usage: " + command.usage_line());
}

const Option& Arguments::declared(const std::string& option_name) const
{
  const Option* o = m_command->option(option_name);
  if(o == nullptr) // a programming error of psx itself, not of the user
    throw std::logic_error("psx " + m_command->name + " reads an undeclared option --" + option_name);
  return *o;
}

std::string Arguments::text(const std::string& option_name) const
{
  const Option& o = declared(option_name);
  const auto it = m_given.find(option_name);
  return it == m_given.end() ? o.fallback : it->second;
}

double Arguments::number(const std::string& option_name) const
{
  const std::string v = text(option_name);
  if(v == "inf" || v == "infinity")
    return std::numeric_limits<double>::infinity();
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if(used == v.size())
      return d;
  } catch(const std::exception&) {
  }
  throw Failure(usage_error, "--" + option_name + " expects a number, got '" + v + "'");
}

unsigned Arguments::count(const std::string& option_name) const
{
  const double d = number(option_name);
  if(!(d >= 0. && d == std::floor(d) && d < 1e9))
    throw Failure(usage_error, "--" + option_name + " expects a non-negative integer, got '" + text(option_name) + "'");
  return unsigned(d);
}

std::string Arguments::choice(const std::string& option_name, const std::vector<std::string>& choices) const
{
  const std::string v = text(option_name);
  if(std::find(choices.begin(), choices.end(), v) != choices.end())
    return v;
  std::string list;
  for(const std::string& c : choices)
    list += (list.empty() ? "" : ", ") + c;
  throw Failure(usage_error, "--" + option_name + " must be one of " + list + ", got '" + v + "'");
}

std::string default_text(double value)
{
  for(int digits = 1; digits <= 17; ++digits) {
    std::ostringstream text;
    text << std::setprecision(digits) << value;
    if(std::stod(text.str()) == value)
      return text.str();
  }
  return std::to_string(value);
}

std::string& program_path()
{
  static std::string path;
  return path;
}

void progress(const std::string& stage) { std::cerr << "psx: " << stage << "\n"; }

std::function<bool(double)> progress_bar(const std::string& stage)
{
  return [stage, last = -1](double fraction) mutable {
    const int percent = int(fraction * 100.);
    if(percent / 10 != last / 10) {
      std::cerr << "psx:   " << stage << " " << percent << "%\n";
      last = percent;
    }
    return true;
  };
}

void write_points(const std::string& path, Point_set& points)
{
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if(!parent.empty())
    std::filesystem::create_directories(parent);
  if(!CGAL::IO::write_point_set(path, points, CGAL::parameters::stream_precision(17)))
    throw Failure(computation_error, "psx: cannot write " + path + " (PLY, OFF or XYZ, by extension)");
}

void print_result(const Arguments& args, const std::string& written, const std::string& what, const std::string& json)
{
  if(args.has("json"))
    std::cout << json << "\n";
  else
    std::cout << "wrote " << written << " (" << what << "): " << json << "\n";
}

} // namespace psx_cli
