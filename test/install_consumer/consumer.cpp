// Uses the installed package the way an outside project would.
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/version.h>

#include <iostream>

int main()
{
  namespace psx = CGAL::Point_set_processing_ext;
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  const psx::Kd_tree_search<> search(std::vector<Point>{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}});
  std::vector<psx::Neighbor> neighbors;
  search.k_nearest(0, 1, neighbors);
  std::cout << "Point_set_processing_ext " << CGAL_POINT_SET_PROCESSING_EXT_VERSION_MAJOR << "."
            << CGAL_POINT_SET_PROCESSING_EXT_VERSION_MINOR << ": nearest of 0 is "
            << neighbors.at(0).index << "\n";
  return neighbors.at(0).index == 1 ? 0 : 1;
}
