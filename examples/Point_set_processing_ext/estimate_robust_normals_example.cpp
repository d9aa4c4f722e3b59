// Robust normals of a noisy cube: PCA blends the two faces at every edge, the robust estimator
// keeps each point on its face. Prints how many points near an edge each gets within 10 degrees.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <cmath>
#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vector = Kernel::Vector_3;

int main()
{
  const auto clean = psx::generate_cube(31);
  auto noisy = clean;
  const double spacing = psx::add_gaussian_noise(noisy, 0.3, psx::Noise_direction::along_normal, 1);
  CGAL::Point_set_3<Kernel::Point_3> points;
  points.add_normal_map();
  for(const auto& p : noisy.points)
    points.insert(p);

  // A face normal within 10 degrees, for the points within two spacings of an edge.
  const auto near_edge_share = [&] {
    std::size_t near = 0, good = 0;
    for(std::size_t i = 0; i < clean.size(); ++i) {
      const auto& p = clean.points[i];
      const double a[3] = {std::abs(p.x()), std::abs(p.y()), std::abs(p.z())};
      const double second_largest = (std::max)((std::min)(a[0], a[1]), (std::min)((std::max)(a[0], a[1]), a[2]));
      if(0.5 - second_largest > 2. * spacing)
        continue;
      ++near;
      const Vector n = points.normal(*(points.begin() + std::ptrdiff_t(i)));
      for(int axis = 0; axis < 3; ++axis)
        if(std::abs(a[axis] - 0.5) < 1e-9 && std::abs(n[axis]) >= std::cos(10. * 3.14159265358979 / 180.)) {
          ++good;
          break;
        }
    }
    return double(good) / double(near);
  };

  psx::estimate_pca_normals<CGAL::Parallel_tag>(points, 16, psx::parameters::normal_map(points.normal_map()));
  std::cout << "PCA:    " << near_edge_share() << " of the points near an edge within 10 degrees\n";
  // The same k: each point's plane from 16 neighbors, the candidates and the refit from 32.
  psx::estimate_robust_normals<CGAL::Parallel_tag>(points, 16, psx::parameters::normal_map(points.normal_map()));
  std::cout << "robust: " << near_edge_share() << " of the points near an edge within 10 degrees\n";
  return 0;
}
