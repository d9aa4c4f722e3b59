// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VECTOR3_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VECTOR3_H

#include <CGAL/Point_set_processing_ext/Invalid_input_data.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// The package's local-coordinate vector: offsets, normals and frames in double precision.
using Vec3 = std::array<double, 3>;

inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline double length3(const Vec3& a) { return std::sqrt(dot3(a, a)); }

inline Vec3 cross3(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// a / |a|, or the zero vector when |a| is zero or not finite.
inline Vec3 normalized3(const Vec3& a)
{
  const double length = std::sqrt(dot3(a, a));
  if(!(length > 0.) || !std::isfinite(length))
    return {0., 0., 0.};
  return {a[0] / length, a[1] / length, a[2] / length};
}

// Unit vector orthogonal to the unit vector n (the axis least aligned with n, crossed with it).
inline Vec3 any_orthogonal(const Vec3& n)
{
  const Vec3 axis = std::abs(n[0]) < 0.6 ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
  return normalized3(cross3(n, axis));
}

/// The coordinates of a CGAL point or vector as a `Vec3` of doubles.
template <typename Point_or_vector>
Vec3 to_vec3(const Point_or_vector& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

/// A normal of the input as a unit `Vec3`; `index` names it in the `Invalid_input_data` thrown
/// for a zero or non-finite one.
template <typename Vector_3>
std::array<double, 3> unit_normal(const Vector_3& v, std::size_t index)
{
  const double x = CGAL::to_double(v.x()), y = CGAL::to_double(v.y()), z = CGAL::to_double(v.z());
  const double length = std::sqrt(x * x + y * y + z * z);
  if(!(length > 0.) || !std::isfinite(length)) {
    std::ostringstream message;
    message << "`normal_map` must give non-zero finite normals, got (" << x << ", " << y << ", "
            << z << ") at index " << index;
    throw Invalid_input_data(message.str());
  }
  return {x / length, y / length, z / length};
}

/// The length of a bounding box's diagonal.
inline double bbox_diagonal(const Bbox_3& box)
{
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(), dz = box.zmax() - box.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_VECTOR3_H
