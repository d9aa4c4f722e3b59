// PCA normals through the neighborhood layer with the reach of each, then CGAL's MST orientation.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/mst_orient_normals.h>

#include <algorithm>
#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main(int argc, char** argv)
{
  CGAL::Point_set_3<Kernel::Point_3> points;
  if(argc > 1) {
    if(!CGAL::IO::read_point_set(argv[1], points)) {
      std::cerr << "cannot read " << argv[1] << "\n";
      return 1;
    }
  } else {
    for(const auto& p : psx::generate_sphere(20000, 1., 5).points)
      points.insert(p);
  }
  points.add_normal_map();
  // k = 16 neighbors per covariance (plus the point itself, as in CGAL::pca_estimate_normals):
  // larger k smooths noise but rounds off sharp edges.
  // The reach of each normal (its 16th neighbor's distance) into a property of the set: how far
  // a tile's halo must extend for the normal to be the same in the tile (a tiled run checks it).
  auto reach = points.add_property_map<double>("reach", 0.).first;
  psx::estimate_pca_normals<CGAL::Parallel_tag>(
    points, 16, psx::parameters::normal_map(points.normal_map()).neighborhood_reach_map(reach));
  double farthest = 0.;
  for(auto item : points)
    farthest = (std::max)(farthest, reach[item]);
  std::cout << "the farthest 16th neighbor: " << farthest << "\n";
  const auto unoriented = CGAL::mst_orient_normals(points, 16, CGAL::parameters::point_map(points.point_map())
                                                                 .normal_map(points.normal_map()));
  std::cout << "oriented " << std::distance(points.begin(), unoriented) << " of " << points.size() << " normals\n";
  return 0;
}
