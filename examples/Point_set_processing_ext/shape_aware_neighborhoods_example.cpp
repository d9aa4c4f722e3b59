// Per-point neighborhood sizes from shape-aware weights (thesis §1.3-1.4), stored as properties.
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3>;

int main(int argc, char** argv)
{
  Point_set points;
  if(argc > 1) { // a file with oriented normals (PLY/OFF/XYZ with normals)
    if(!CGAL::IO::read_point_set(argv[1], points) || !points.has_normal_map()) {
      std::cerr << "cannot read points with normals from " << argv[1] << "\n";
      return 1;
    }
  } else {
    auto cube = psx::generate_cube(20);
    psx::add_gaussian_noise(cube, 0.1);
    points.add_normal_map();
    for(std::size_t i = 0; i < cube.size(); ++i)
      points.insert(cube.points[i], cube.normals[i]);
  }
  // a: neighbors whose normals differ more than (2a - 1) in cosine get weight 0 (a = 0.75:
  // beyond 60 degrees); b: how softly the weight rises to 1 (b = 1 softest, infinity = a step).
  // The reach (the k_max-th neighbor's distance) goes to a property: how far each choice looks.
  auto reach = points.add_property_map<double>("reach", 0.).first;
  const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
    points,
    psx::parameters::normal_map(points.normal_map()).sigmoid_a(0.75).sigmoid_b(1.).neighborhood_reach_map(reach));
  double farthest = 0.;
  for(const auto item : points)
    farthest = std::max(farthest, reach[item]);

  auto k_dim = points.add_property_map<int>("k_dim", 0).first;
  std::size_t i = 0;
  for(auto it = points.begin(); it != points.end(); ++it, ++i)
    k_dim[*it] = int(sizes.k_dim[i]);
  const auto e = sizes.e_dim_statistics();
  std::cout << "E_dim min " << e.min << " max " << e.max << " avg (1.15) " << e.mean << " sd "
            << e.standard_deviation << "; " << sizes.failed_points.size() << " failed points; farthest reach "
            << farthest << "\n";
  return sizes.failed_points.empty() ? 0 : 1;
}
