// One JSON object, written key by key in the order given: the machine-readable summaries of
// `psx --json` and of the studies.
//
//   Json_object json;
//   json.add("points", 6475).add("mean", 0.25).add("closed", true).add("stop", "converged");
//   std::cout << json.str();   // {"points": 6475, "mean": 0.25, "closed": true, "stop": "converged"}
//
// Numbers keep `digits` significant digits (6 unless said); a NaN or an infinity, which JSON
// cannot hold, is written as null. Keys are written as given (they are the program's own).
#ifndef PSX_STUDIES_JSON_WRITER_H
#define PSX_STUDIES_JSON_WRITER_H

#include <cmath>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace psx_studies {

class Json_object
{
public:
  explicit Json_object(int digits = 6) : m_digits(digits) {}

  /// Adds `"key": value`: a number, a bool, a string, another object, or a vector of them.
  template <typename T>
  Json_object& add(const std::string& key, const T& value)
  {
    m_members += (m_members.empty() ? "\"" : ", \"") + key + "\": " + value_text(value);
    return *this;
  }

  /// Adds `"key": [first ids]`, at most `most` of them, and `"key_count": size`: a list that can be
  /// as long as the input (dropped proxies, failed points) is summarized, never printed whole.
  template <typename T>
  Json_object& add_bounded_list(const std::string& key, const std::vector<T>& values, std::size_t most = 20)
  {
    add(key + "_count", values.size());
    const std::size_t shown = values.size() < most ? values.size() : most;
    return add(key, std::vector<T>(values.begin(), values.begin() + std::ptrdiff_t(shown)));
  }

  std::string str() const { return "{" + m_members + "}"; }

private:
  template <typename T>
  std::string value_text(const T& value) const
  {
    if constexpr(std::is_same_v<T, Json_object>)
      return value.str();
    else if constexpr(std::is_same_v<T, bool>)
      return value ? "true" : "false";
    else if constexpr(std::is_integral_v<T>)
      return std::to_string(value);
    else if constexpr(std::is_floating_point_v<T>) {
      if(!std::isfinite(value))
        return "null";
      std::ostringstream text;
      text << std::setprecision(m_digits) << value;
      return text.str();
    } else if constexpr(std::is_convertible_v<T, std::string>)
      return quoted(value);
    else { // a vector (or any range) of the above
      std::string list = "[";
      for(const auto& item : value)
        list += (list.size() > 1 ? ", " : "") + value_text(item);
      return list + "]";
    }
  }

  static std::string quoted(const std::string& text)
  {
    std::string out = "\"";
    for(char c : text) {
      if(c == '"' || c == '\\')
        out += '\\';
      if(static_cast<unsigned char>(c) < 0x20) {
        std::ostringstream escape;
        escape << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c);
        out += escape.str();
      } else
        out += c;
    }
    return out + "\"";
  }

  int m_digits;
  std::string m_members;
};

} // namespace psx_studies

#endif // PSX_STUDIES_JSON_WRITER_H
