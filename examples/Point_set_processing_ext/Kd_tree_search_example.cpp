// Builds the exact neighbor search once and queries it: k nearest, radius, arbitrary points.
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/IO/read_points.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main(int argc, char** argv)
{
  std::vector<Kernel::Point_3> points;
  if(argc > 1) {
    if(!CGAL::IO::read_points(argv[1], std::back_inserter(points)) || points.empty()) {
      std::cerr << "cannot read " << argv[1] << "\n";
      return 1;
    }
  } else {
    points = psx::generate_sphere(10000, 1., 42).points;
  }
  // Built in parallel: Morton sort + CGAL Kd_tree. Leaves of 10 points (the default) are a
  // good compromise; smaller leaves examine fewer points but walk a deeper tree.
  const psx::Kd_tree_search<Kernel> search(points, 10, psx::Point_layout::spatial_order, CGAL::Parallel_tag());

  std::vector<psx::Neighbor> neighbors;
  search.k_nearest(0, 8, neighbors); // the query point itself is not among its neighbors
  std::cout << "8 nearest of point 0:";
  for(const auto& n : neighbors)
    std::cout << " " << n.index << " (d=" << std::sqrt(n.squared_distance) << ")";
  std::cout << "\n";

  // Batch loops visit points in the search's spatial order and query by position there; each
  // neighbor says where it is stored, so per-point data laid out in that order is read nearby.
  const std::size_t s = 0; // the first point in spatial order
  search.k_nearest_in_spatial_order(s, 8, neighbors);
  std::cout << "point " << search.spatial_order()[s] << " (first in spatial order): nearest neighbor "
            << neighbors.front().index << " stored at position " << neighbors.front().position << "\n";

  // Points already numbered along a spatial order (here: the first search's) keep their numbering
  // with Point_layout::as_given: the search skips its sort, and its spatial order is the identity.
  std::vector<Kernel::Point_3> sorted;
  for(std::uint32_t i : search.spatial_order())
    sorted.push_back(search.point(i));
  const psx::Kd_tree_search<Kernel> kept(sorted, 10, psx::Point_layout::as_given, CGAL::Sequential_tag());
  kept.k_nearest(0, 1, neighbors);
  std::cout << "kept layout: point 0 is point " << search.spatial_order()[0] << " above; its nearest neighbor is "
            << "point " << search.spatial_order()[neighbors.front().index] << "\n";

  search.within_radius(Kernel::Point_3(0, 0, 1), 0.05, neighbors); // any query point
  std::cout << neighbors.size() << " points within 0.05 of the north pole\n";
  return neighbors.empty() && argc == 1 ? 1 : 0;
}
