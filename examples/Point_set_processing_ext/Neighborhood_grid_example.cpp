// Builds neighborhood grids (thesis ch. 3) of random points in the unit square with the four
// algorithms, checks they are stable, and counts how many points find their nearest neighbor
// in their one-ring; then moves the points a little and re-stabilizes from the old placement.
#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>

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
  return all_stable && grid.is_stable() ? 0 : 1;
}
