// Builds neighborhood grids (thesis ch. 3) of random points in the unit square with the four
// algorithms, checks they are stable, and counts how many points find their nearest neighbor
// in their one-ring; then moves the points a little and re-stabilizes from the old placement.
// Last, the grid as a back end of the neighborhood layer: PCA normals of a sphere from grid
// neighborhoods (Grid_search) against the exact k-d tree.
#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>
#include <CGAL/Point_set_processing_ext/Grid_search.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;

int main()
{
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> unit(0., 1.);
  std::vector<std::array<double, 2>> points(1764); // the set-up of Fig. 3.17: a 42 x 42 grid
  for(auto& p : points)
    p = {unit(random), unit(random)};

  bool all_stable = true;
  const char* names[] = {"(a) direct", "(b) iterative sort", "(c) odd-even steps", "(d) largest gain"};
  for(int method = 0; method < 4; ++method) {
    psx::Neighborhood_grid<2> grid(points);
    grid.place_randomly(7);
    const std::size_t work = grid.build(psx::Grid_build(method));
    std::size_t found = 0;
    for(std::size_t i = 0; i < grid.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for(std::size_t j = 0; j < grid.size(); ++j)
        if(j != i)
          nearest = std::min(nearest, grid.squared_distance(i, j));
      const auto estimate = grid.approximate_k_nearest(i, 1); // from the one-ring
      found += !estimate.empty() && estimate[0].second == nearest;
    }
    all_stable = all_stable && grid.is_stable();
    std::cout << names[method] << ": " << (grid.is_stable() ? "stable" : "NOT stable") << " after " << work
              << (method == 3 ? " exchanges" : " rounds") << ", energy " << grid.energy() << ", "
              << 100. * double(found) / double(grid.size()) << " % find their nearest neighbor\n";
  }

  // Small motion, then re-stabilization from the previous placement.
  psx::Neighborhood_grid<2> grid(points);
  grid.build(psx::Grid_build::direct);
  std::normal_distribution<double> jitter(0., 0.1 / 42.);
  for(auto& p : points)
    for(double& x : p)
      x += jitter(random);
  grid.update_points(points);
  std::cout << "after a small motion: stable again after " << grid.build(psx::Grid_build::odd_even_steps)
            << " odd-even rounds\n";

  // Normals of 8,000 points on the unit sphere from the grid's 10 nearest of the one-ring.
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto sphere = psx::generate_sphere(8000, 1., 3);
  CGAL::Point_set_3<Kernel::Point_3> cloud;
  cloud.add_normal_map();
  for(const auto& p : sphere.points)
    cloud.insert(p);
  //! [use]
  // A stable grid of the points, queried as a back end of the neighborhood layer: any algorithm
  // that takes a search runs on its approximate neighborhoods (here the 10 nearest of the one-ring).
  const psx::Grid_search<Kernel> grid_search(sphere.points);
  psx::estimate_pca_normals<CGAL::Sequential_tag>(cloud, grid_search, 10, psx::parameters::normal_map(cloud.normal_map()));
  //! [use]
  double mean_angle = 0.;
  for(std::size_t i = 0; i < cloud.size(); ++i) {
    const double c = std::abs(cloud.normal(i) * sphere.normals[i]) / std::sqrt(cloud.normal(i).squared_length());
    mean_angle += std::acos(std::min(1., c)) / double(cloud.size());
  }
  std::cout << "PCA normals from grid neighborhoods: " << mean_angle << " rad from the exact ones on average\n";
  return all_stable && grid.is_stable() && mean_angle < 0.1 ? 0 : 1;
}
