// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_SYMMETRIC_EIGENVALUES_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_SYMMETRIC_EIGENVALUES_H

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

/// A symmetric 3x3 matrix by its upper triangle: xx, xy, xz, yy, yz, zz.
struct Symmetric_3x3
{
  double xx = 0., xy = 0., xz = 0., yy = 0., yz = 0., zz = 0.;
};

/// Eigenvalues of a symmetric 3x3 matrix in closed form (trigonometric solution of the
/// characteristic cubic), sorted decreasingly: λ1 >= λ2 >= λ3.
///
/// Why closed form: the shape-aware size selection needs only eigenvalues, 15 times per point;
/// this costs a few dozen flops, an acos and a cos where an iterative decomposition costs hundreds. Absolute error
/// is about machine epsilon times the largest |eigenvalue|, enough for the ratios of (1.10)-(1.12).
inline std::array<double, 3> symmetric_eigenvalues(const Symmetric_3x3& m)
{
  const double p1 = m.xy * m.xy + m.xz * m.xz + m.yz * m.yz;
  const double trace = m.xx + m.yy + m.zz;
  if(p1 <= 1e-300 * (trace * trace + 1e-300)) {
    // Diagonal (to working precision).
    const double largest = (std::max)({m.xx, m.yy, m.zz}), smallest = (std::min)({m.xx, m.yy, m.zz});
    return {largest, trace - largest - smallest, smallest};
  }
  const double q = trace * (1. / 3.);
  const double a = m.xx - q, b = m.yy - q, c = m.zz - q;
  const double p2 = a * a + b * b + c * c + 2. * p1;
  const double p = std::sqrt(p2 * (1. / 6.));
  // B = (A - qI) / p; r = det(B) / 2, clamped to [-1, 1] against rounding.
  const double det = a * (b * c - m.yz * m.yz) - m.xy * (m.xy * c - m.yz * m.xz) +
                     m.xz * (m.xy * m.yz - b * m.xz);
  const double r = std::clamp(det / (2. * p * p * p), -1., 1.);
  const double phi = std::acos(r) * (1. / 3.);
  // The roots are q + 2p cos(φ + 2πj/3), j = 0, 2, 1 in decreasing order for φ ∈ [0, π/3].
  // cos(φ + 2π/3) = -cos φ / 2 - (√3/2) sin φ with sin φ >= 0: one cosine per solve.
  const double cos_phi = std::cos(phi);
  const double sin_phi = std::sqrt((std::max)(0., 1. - cos_phi * cos_phi));
  constexpr double sqrt3 = 1.73205080756887729353;
  const double l1 = q + 2. * p * cos_phi;
  const double l3 = q - p * (cos_phi + sqrt3 * sin_phi);
  // The trace is the sum of the eigenvalues; the clamp keeps the order against rounding, so
  // callers need no sort (the size selection does 15 solves per point).
  const double l2 = std::clamp(3. * q - l1 - l3, l3, l1);
  return {l1, l2, l3};
}

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_SYMMETRIC_EIGENVALUES_H
