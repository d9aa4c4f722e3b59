// The five neighborhood definitions of thesis §1.1 on one point, and all neighborhoods at once.
#include <CGAL/Point_set_processing_ext/Kd_tree_search.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  // A regular grid: the k nearest cut rings of equidistant points; relaxation keeps them whole.
  const auto square = psx::generate_unit_square(psx::Square_sampling::grid, 21);
  //! [use]
  // Build the exact back end once (CGAL's Kd_tree over the points in Morton order) ...
  const psx::Kd_tree_search<Kernel> search(square.points);
  // ... and query it: here the relaxed 6 nearest neighbors (1.7) of every point, on both cores,
  // as flat lists sorted by distance (the query point is never its own neighbor).
  const psx::Neighborhoods all =
    psx::compute_neighborhoods<CGAL::Parallel_tag>(search, psx::Neighborhood::relaxed_k_nearest(6, 1e-9));
  //! [use]
  const double spacing = psx::compute_mean_spacing<CGAL::Sequential_tag>(search);
  const std::size_t center = 10 * 21 + 10;

  const std::pair<const char*, psx::Neighborhood> definitions[] = {
    {"k nearest, k = 6       (1.1)", psx::Neighborhood::k_nearest(6)},
    {"radius 1.5 spacings    (1.4)", psx::Neighborhood::radius(1.5 * spacing)},
    {"k = 12 within 1.5      (1.6)", psx::Neighborhood::k_nearest_in_radius(12, 1.5 * spacing)},
    {"relaxed k = 6          (1.7)", psx::Neighborhood::relaxed_k_nearest(6, 1e-9)},
    {"relaxed radius 1.5     (1.8)", psx::Neighborhood::relaxed_radius(1.5 * spacing, 1e-9)}};
  std::vector<psx::Neighbor> neighbors;
  for(const auto& [name, definition] : definitions) {
    psx::find_neighbors(search, center, definition, neighbors);
    std::cout << name << ": " << neighbors.size() << " neighbors\n";
  }

  // The lists computed at the start, materialized once and reused by algorithms that iterate.
  std::cout << "relaxed 6-neighborhoods of all " << all.size() << " points: " << all.total_size()
            << " entries, mean spacing " << spacing << "\n";
  return all.neighbors(center).size() == 8 ? 0 : 1; // the ring of 4 + the 4 diagonals
}
