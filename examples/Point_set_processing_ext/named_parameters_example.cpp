// CGAL's named parameters and the package's own in one chain, and an option given at run time.
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <iostream>
#include <optional>
#include <string>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main(int argc, char** argv)
{
  const auto cube = psx::generate_cube(15);
  CGAL::Point_set_3<Kernel::Point_3> points;
  points.add_normal_map();
  for(std::size_t i = 0; i < cube.size(); ++i)
    points.insert(cube.points[i], cube.normals[i]);

  // Start the chain in psx::parameters: its members accept CGAL's parameters (point_map,
  // normal_map, callback, ...) and the package's (sigmoid_a, k_max, ...) in any order.
  const auto np = psx::parameters::point_map(points.point_map())
                    .sigmoid_a(0.5)
                    .normal_map(points.normal_map())
                    .sigmoid_b(2.)
                    .k_max(16u)
                    .callback(std::function<bool(double)>([](double) { return true; }));
  const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(points, np);
  std::cout << "average E_dim " << sizes.e_dim_statistics().mean << " over " << points.size() << " points\n";

  // An option that arrives at run time (here the first argument, else the default k_max): an
  // Optional_parameter left empty is as if the parameter were not in the list, so one call
  // serves both cases.
  std::optional<std::size_t> k_max;
  if(argc > 1)
    k_max = std::size_t(std::stoul(argv[1]));
  const auto chosen = psx::select_shape_aware_neighborhood_sizes<CGAL::Sequential_tag>(
    points, psx::parameters::normal_map(points.normal_map()).k_max(psx::Optional_parameter<std::size_t>{k_max}));
  std::cout << "k_max " << (k_max ? std::to_string(*k_max) : std::string("left out (the default)"))
            << ": average E_dim " << chosen.e_dim_statistics().mean << "\n";
  return sizes.failed_points.empty() && chosen.failed_points.empty() ? 0 : 1;
}
