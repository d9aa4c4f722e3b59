// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VALIDATION_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VALIDATION_H

#include <CGAL/Point_set_processing_ext/Invalid_input_data.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// "`name` must be requirement, got value": the one shape of every error message.
template <typename T>
std::string requirement_message(const char* name, const char* requirement, const T& value)
{
  std::ostringstream message;
  message.precision(17);
  message << "`" << name << "` must be " << requirement << ", got " << value;
  return message.str();
}

/// Throws `std::invalid_argument` for a bad parameter.
template <typename T>
[[noreturn]] void throw_invalid_parameter(const char* name, const char* requirement, const T& value)
{
  throw std::invalid_argument(requirement_message(name, requirement, value));
}

/// Throws `Invalid_input_data` for data that cannot be processed (see that class).
template <typename T>
[[noreturn]] void throw_invalid_data(const char* name, const char* requirement, const T& value)
{
  throw Invalid_input_data(requirement_message(name, requirement, value));
}

/// Checks a parameter: `condition`, else throws naming it, the requirement and the value.
template <typename T>
void require(bool condition, const char* name, const char* requirement, const T& value)
{
  if(!condition)
    throw_invalid_parameter(name, requirement, value);
}

/// Checks the input data as `require` checks a parameter, throwing `Invalid_input_data`.
template <typename T>
void require_data(bool condition, const char* name, const char* requirement, const T& value)
{
  if(!condition)
    throw_invalid_data(name, requirement, value);
}

/// Checks that a point's three coordinates are finite; `index` names the offending point.
template <typename Point_3>
void require_finite_point(const Point_3& p, std::size_t index)
{
  const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
  if(!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) {
    std::ostringstream message;
    message << "`points` must have finite coordinates, got (" << x << ", " << y << ", " << z
            << ") at index " << index;
    throw Invalid_input_data(message.str());
  }
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VALIDATION_H
