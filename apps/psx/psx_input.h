// The input path of psx: reading a point set from a file (or from bytes, for the fuzzer in
// apps/psx/fuzz), refusing what is malformed with exit code 3 and a message that says why.
//
// Malformed means: no such file, a format CGAL's readers refuse, no points, a non-finite
// coordinate, or a PLY header that disagrees with the data after it (an element count larger
// than the bytes that follow could hold, or data left over after the announced elements).
#ifndef PSX_INPUT_H
#define PSX_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace psx_cli {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;

// The exit codes of DESIGN §6.
enum Exit_code { ok = 0, usage_error = 2, input_error = 3, computation_error = 4 };

struct Failure : std::runtime_error
{
  Exit_code code;
  Failure(Exit_code c, const std::string& message) : std::runtime_error(message), code(c) {}
};

enum class Format { ply, off, xyz };

// The format named by a path's extension (case-insensitive), as CGAL::IO::read_point_set reads it.
inline Format format_of(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if(extension == ".ply")
    return Format::ply;
  if(extension == ".off")
    return Format::off;
  if(extension == ".xyz" || extension == ".pwn")
    return Format::xyz;
  throw Failure(input_error, "psx: cannot read " + path + ": PLY, OFF or XYZ expected, by extension");
}

inline void require_valid_points(const Point_set& points, const std::string& name)
{
  if(points.empty())
    throw Failure(input_error, "psx: invalid input " + name + ": no points");
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i) {
    const Point& p = points.point(*it);
    if(!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())))
      throw Failure(input_error, "psx: invalid input " + name + ": non-finite coordinate at point " + std::to_string(i));
  }
}

// The size in bytes of a PLY scalar type, 0 for an unknown one.
inline std::size_t ply_type_size(const std::string& type)
{
  if(type == "char" || type == "int8" || type == "uchar" || type == "uint8")
    return 1;
  if(type == "short" || type == "int16" || type == "ushort" || type == "uint16")
    return 2;
  if(type == "int" || type == "int32" || type == "uint" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if(type == "double" || type == "float64")
    return 8;
  return 0;
}

struct Ply_property
{
  std::string name, type;       // type "list" for a list, then:
  std::string count_type, item_type;
};

struct Ply_element
{
  std::string name;
  double count;
  std::vector<Ply_property> properties;
};

// Walks a PLY body as its header describes it, before CGAL's reader does: that reader resizes a
// list to the count it reads, so a count of 2^31 in a face costs 8 GB before anything fails
// (found by the fuzzer). Every list count must fit in what is left of the file, and the items
// must not run past its end.
inline void check_ply_body(const std::string& bytes, std::size_t at, const std::vector<Ply_element>& elements,
                           bool ascii, bool big_endian, const std::function<void(const std::string&)>& refuse)
{
  const bool has_lists = std::any_of(elements.begin(), elements.end(), [](const Ply_element& e) {
    return std::any_of(e.properties.begin(), e.properties.end(), [](const Ply_property& p) { return p.type == "list"; });
  });
  if(!has_lists)
    return; // fixed-size items: the counts were checked against the size, the leftover is checked after reading
  const auto next_token = [&](std::string& token) {
    while(at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at])))
      ++at;
    const std::size_t begin = at;
    while(at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at])))
      ++at;
    token.assign(bytes, begin, at - begin);
    return !token.empty();
  };
  // A binary unsigned or signed integer of `size` bytes at `at`, as a double.
  const auto read_integer = [&](const std::string& type, std::size_t size) {
    std::uint64_t value = 0;
    for(std::size_t b = 0; b < size; ++b)
      value |= std::uint64_t(static_cast<unsigned char>(bytes[at + (big_endian ? size - 1 - b : b)])) << (8 * b);
    at += size;
    const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" || type == "int32";
    if(is_signed && size < 8 && (value >> (8 * size - 1)) != 0)
      return -1.;
    return double(value);
  };
  std::string token;
  for(const Ply_element& element : elements)
    for(double item = 0.; item < element.count; ++item)
      for(const Ply_property& property : element.properties) {
        const bool list = property.type == "list";
        const std::size_t size = ply_type_size(list ? property.count_type : property.type);
        if(!ascii && at + size > bytes.size())
          refuse("the PLY body ends inside element '" + element.name + "'");
        if(ascii && !next_token(token))
          refuse("the PLY body ends inside element '" + element.name + "'");
        if(!list) {
          if(!ascii)
            at += size;
          continue;
        }
        double count = -1.;
        if(ascii) {
          char* end = nullptr;
          count = std::strtod(token.c_str(), &end);
          if(end != token.c_str() + token.size())
            count = -1.;
        } else
          count = read_integer(property.count_type, size);
        const std::size_t item_size = ascii ? 1 : ply_type_size(property.item_type);
        if(!(count >= 0.) || count != std::floor(count) || count * double(item_size) > double(bytes.size() - at))
          refuse("PLY list '" + property.name + "' of element '" + element.name + "' announces " +
                 (count >= 0. ? std::to_string(std::size_t(std::min(count, 1e18))) : std::string("an invalid number of")) +
                 " items, more than the rest of the file holds");
        if(ascii)
          for(double k = 0.; k < count; ++k) {
            if(!next_token(token))
              refuse("the PLY body ends inside list '" + property.name + "'");
          }
        else
          at += std::size_t(count) * item_size;
      }
}

// Checks a PLY header before CGAL's reader sees it, for what that reader (CGAL 5.5) does not
// survive or trusts blindly; the fuzzer found each (apps/psx/fuzz/corpus/*.crash):
// - a `property` line before any `element` line (the reader takes the last of no elements);
// - a vertex coordinate or normal component (x y z nx ny nz) that is a list, not float or
//   double, of another type than the others, or declared twice: the reader reads all six with
//   the type of x and dereferences a null property otherwise;
// - an element count above the bytes after the header: every item takes at least one byte, and
//   the reader reserves memory for the count ("element vertex 10^12" over a few bytes);
// - a byte that is not printable ASCII in the header (a name with a NUL inside reaches the
//   reader's lookup by C string cut short, which then finds a property of another type);
// - two vertex elements ("vertex" and "vertices"): the reader fills the points from both, and
//   looks the first one's properties up in the second;
// - a property of a type the reader does not know, which it skips, reading the rest misaligned;
// - a list count beyond the end of the file (check_ply_body()).
// Returns whether the body is ASCII.
inline bool check_ply_header(const std::string& bytes, const std::string& name)
{
  const std::function<void(const std::string&)> refuse = [&name](const std::string& why) {
    throw Failure(input_error, "psx: invalid input " + name + ": " + why);
  };
  // The magic line exactly: CGAL's reader skips leading whitespace ("\vply" passes it), and a
  // header it accepts must pass the checks below.
  if(bytes.rfind("ply\n", 0) != 0 && bytes.rfind("ply\r\n", 0) != 0)
    refuse("not a PLY file (its first line must be 'ply')");
  std::vector<Ply_element> elements;
  const auto printable = [](unsigned char c) { return (c >= 0x20 && c < 0x7f) || c == '\r' || c == '\t'; };
  // Line by line as CGAL's reader reads it: the header ends at the first line whose first word
  // is end_header, and everything before is checked, whatever it holds.
  std::istringstream header(bytes);
  std::string line, format = "ascii";
  bool ended = false;
  while(!ended && std::getline(header, line)) {
    if(!std::all_of(line.begin(), line.end(), printable))
      refuse("the PLY header holds bytes that are not printable ASCII");
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(keyword == "format")
      words >> format;
    else if(keyword == "element") {
      Ply_element element{"", -1., {}};
      words >> element.name >> element.count;
      if(!words || !(element.count >= 0.) || element.count != std::floor(element.count))
        refuse("PLY element '" + element.name + "' has no valid count");
      const auto is_vertex = [](const std::string& n) { return n == "vertex" || n == "vertices"; };
      for(const Ply_element& e : elements)
        if(e.name == element.name || (is_vertex(e.name) && is_vertex(element.name)))
          refuse("PLY element '" + element.name + "' declared twice (the reader takes vertex and vertices as one)");
      elements.push_back(element);
    } else if(keyword == "property") {
      if(elements.empty())
        refuse("a PLY property before any element");
      Ply_property property;
      words >> property.type;
      if(property.type == "list")
        words >> property.count_type >> property.item_type;
      words >> property.name;
      const bool known = property.type == "list" ? ply_type_size(property.count_type) > 0 && ply_type_size(property.item_type) > 0
                                                 : ply_type_size(property.type) > 0;
      if(!words || !known)
        refuse("PLY property line '" + line + "' has no known type and name");
      for(const Ply_property& p : elements.back().properties)
        if(p.name == property.name)
          refuse("PLY property '" + property.name + "' declared twice in element '" + elements.back().name + "'");
      elements.back().properties.push_back(property);
    }
    ended = keyword == "end_header";
  }
  if(!ended)
    refuse("the PLY header has no end_header line");
  if(format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    refuse("unknown PLY format '" + format + "'");
  const std::streamoff body = header.tellg();
  const double body_bytes = body < 0 ? 0. : double(bytes.size()) - double(body);
  for(const Ply_element& element : elements) {
    if(element.count > body_bytes)
      refuse("the PLY header announces " + std::to_string(std::size_t(std::min(element.count, 1e18))) + " " +
             element.name + " items, but only " + std::to_string(std::size_t(body_bytes)) + " bytes follow it");
    if(element.name != "vertex" && element.name != "vertices")
      continue;
    std::string coordinate_type; // of x, as the reader reads x y z nx ny nz
    for(const char* component : {"x", "y", "z", "nx", "ny", "nz"}) {
      const auto p = std::find_if(element.properties.begin(), element.properties.end(),
                                  [component](const Ply_property& q) { return q.name == component; });
      if(p == element.properties.end())
        continue;
      const std::string type = p->type == "float32" ? "float" : p->type == "float64" ? "double" : p->type;
      if(type != "float" && type != "double")
        refuse(std::string("PLY vertex property '") + component + "' must be float or double, got " + p->type);
      if(coordinate_type.empty())
        coordinate_type = type;
      else if(type != coordinate_type)
        refuse(std::string("PLY vertex property '") + component + "' must have the type of x, " + coordinate_type);
    }
  }
  check_ply_body(bytes, body < 0 ? bytes.size() : std::size_t(body), elements, format == "ascii",
                 format == "binary_big_endian", refuse);
  return format == "ascii";
}

// The vertex count an OFF header announces ("[ST][C][N][4]OFF nv nf ne", comments skipped), or
// -1 if the bytes do not start with such a header (CGAL's reader then decides).
inline double off_vertex_count(const std::string& bytes)
{
  std::istringstream stream(bytes);
  std::string word;
  while(stream >> word && word[0] == '#')
    std::getline(stream, word);
  if(word.size() < 3 || word.compare(word.size() - 3, 3, "OFF") != 0 || word.find('n') != std::string::npos)
    return -1.;
  double count = -1.;
  while(stream >> word && word[0] == '#')
    std::getline(stream, word);
  std::istringstream number(word);
  number >> count;
  return number ? count : -1.;
}

// Reads a point set from the bytes of a file in `format`; `name` is for the messages.
inline Point_set read_points_from_bytes(const std::string& bytes, Format format, const std::string& name)
{
  Point_set points;
  bool read = false;
  bool ascii_ply = true;
  std::istringstream stream(bytes, std::ios::in | std::ios::binary);
  try {
    if(format == Format::ply) {
      ascii_ply = check_ply_header(bytes, name);
      read = CGAL::IO::read_PLY(stream, points);
    } else if(format == Format::off)
      read = CGAL::IO::read_OFF(stream, points);
    else
      read = CGAL::IO::read_XYZ(stream, points);
  } catch(const Failure&) {
    throw;
  } catch(const std::exception& e) {
    throw Failure(input_error, "psx: cannot read " + name + ": " + e.what());
  }
  if(!read)
    throw Failure(input_error, "psx: cannot read " + name + ": malformed or truncated " +
                                 (format == Format::ply ? "PLY" : format == Format::off ? "OFF" : "XYZ"));
  if(format == Format::ply) {
    // Data after the announced elements: the header's vertex count is smaller than the file's.
    stream.clear();
    const std::string rest((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    const bool left_over = ascii_ply ? std::any_of(rest.begin(), rest.end(), [](unsigned char c) { return !std::isspace(c); })
                                     : !rest.empty();
    if(left_over)
      throw Failure(input_error, "psx: invalid input " + name + ": " + std::to_string(rest.size()) +
                                   " bytes of data after the elements the PLY header announces (wrong vertex count?)");
  }
  if(format == Format::off) {
    const double announced = off_vertex_count(bytes);
    if(announced >= 0. && announced != double(points.size()))
      throw Failure(input_error, "psx: invalid input " + name + ": the OFF header announces " +
                                   std::to_string(std::size_t(std::min(announced, 1e18))) + " vertices, the file holds " +
                                   std::to_string(points.size()));
  }
  require_valid_points(points, name);
  return points;
}

inline Point_set read_points(const std::string& path)
{
  if(!std::filesystem::is_regular_file(path))
    throw Failure(input_error, "psx: cannot read " + path + ": no such file");
  const Format format = format_of(path);
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if(!file && !file.eof())
    throw Failure(input_error, "psx: cannot read " + path);
  return read_points_from_bytes(bytes, format, path);
}

} // namespace psx_cli

#endif // PSX_INPUT_H
