// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INVALID_INPUT_DATA_H
#define CGAL_POINT_SET_PROCESSING_EXT_INVALID_INPUT_DATA_H

/// \file Invalid_input_data.h
/// The exception the package throws when the data it is given cannot be processed.

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtRef
/// Thrown, before anything is modified, when the input data cannot be processed: too few points,
/// a non-finite coordinate, all points at one place, a zero or non-finite normal, a required
/// normal map that is absent, an empty reference. Its message names the data (`points`,
/// `normals`, `normal_map`, ...) as `std::invalid_argument` messages name a parameter.
///
/// Bad parameters (k = 0, a radius <= 0, a sigmoid outside its range, arrays of mismatched
/// sizes) throw a plain `std::invalid_argument`. A front end that reads data from a file can so
/// tell a user's wrong option from a wrong file by the exception's type alone. The class derives
/// from `std::invalid_argument`, so one handler of that type catches both.
class Invalid_input_data : public std::invalid_argument
{
public:
  explicit Invalid_input_data(const std::string& message) : std::invalid_argument(message) {}
};

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INVALID_INPUT_DATA_H
