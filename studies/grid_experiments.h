// The neighborhood grid's experiments (thesis ch. 3), shared by the benchmark programs and `psx`:
// - the speed benchmark against CGAL's Kd_tree (`grid_benchmark`, `psx grid-bench`);
// - the thesis's Figure 3.17 study (`grid_studies --study fig3.17`, `psx grid-study`);
// - the rounds of Conjecture 2 and the 3D neighborhood quality (`grid_studies`).
//
// The speed benchmark:
// Inputs: N points (default 10^6) in random order, uniform in the unit cube and uniform on a
// torus (R = 1, r = 0.4, a surface sample). Contenders, side by side in one process:
// - build: CGAL `Kd_tree` (construct + build(), Sequential_tag and Parallel_tag) against
//   `Neighborhood_grid<3>` (construct + build(direct));
// - all-points k nearest, k = 8 and 16: exact, CGAL `Orthogonal_k_neighbor_search` on the tree,
//   against the grid's one-ring and two-ring, with recall (the fraction of the exact k nearest
//   found); both query the points in the grid's cell order, which is the faster order for both;
// - after moving every point by a Gaussian of σ = 0.1 ℓ per coordinate (ℓ the mean distance
//   to the nearest neighbor): re-stabilizing the previous grid with (b) against a full
//   kd-tree rebuild (and, for reference, a direct grid rebuild). The grid keeps the work space
//   of its last build, as in a denoising loop.
// One thread is Sequential_tag; two threads is Parallel_tag with TBB's default arena (this
// machine has two cores). Times are the best of `repeats` runs, contenders taking turns.
#ifndef PSX_STUDIES_GRID_EXPERIMENTS_H
#define PSX_STUDIES_GRID_EXPERIMENTS_H

#include <CGAL/Point_set_processing_ext/Neighborhood_grid.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace psx_studies {
namespace grid {

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Grid_2D = psx::Neighborhood_grid<2>;

/// Runs both inputs of n points and prints the table (or JSON, with the floors' four figures
/// first); returns whether the floors are met.
bool run_benchmark(std::size_t n, bool json, int repeats, std::ostream& out);

// Figure 3.17: `sets` random sets of 42 x 42 = 1,764 points in [0,1]^2, `placements` random
// initial placements each, methods (a)-(d): the percentage of points whose 1st, 1st-2nd, ...,
// 1st-8th nearest neighbors all lie in their one-ring of 8 cells, and each method's mean time.
struct Figure_3_17
{
  static constexpr int methods = 4;
  std::array<std::array<double, 8>, methods> percent{}; // [method][m - 1]: 1st..m-th NN in the ring
  std::array<double, methods> seconds{};                // mean seconds per build
  std::array<double, methods> work{};                   // mean rounds / exchanges
  std::size_t sets = 0, placements = 0, points = 0;
};

/// The thesis's set-up of Figure 3.17: 70 sets of points, 30 placements of each.
constexpr std::size_t figure_3_17_sets = 70;
constexpr std::size_t figure_3_17_placements = 30;

/// "(a) direct, Theorem 3", ..., "(d) largest energy gain".
const char* method_name(int method);
/// n uniform random points of the unit square.
std::vector<Grid_2D::Point> random_square(std::size_t n, std::uint64_t seed);
Figure_3_17 figure_3_17(std::size_t sets, std::size_t placements, std::uint64_t seed = 1);
/// The table (markdown, next to the thesis's ordering) or one JSON object.
void print_figure_3_17(const Figure_3_17& f, bool json, std::ostream& out);

// Conjecture 2: rounds of the step-wise odd-even sort (c) until stable, for N = n^2 points in
// [0,1]^2: random points in random placements, and slow inputs: the placement that reverses
// both axes of a stable one (a stable grid rotated by 180 degrees, every line reversed), and
// for N <= 4096 the slowest placement a local search finds from it.
struct Rounds_row
{
  std::size_t side = 0, points = 0;
  double random_mean = 0., random_max = 0., reversed = 0., searched = 0.;
};

std::vector<Rounds_row> conjecture_2(const std::vector<std::size_t>& sides, std::size_t trials);
/// The least-squares slope of log(rounds) against log(N), over the rows that have the figure.
double fitted_exponent(const std::vector<Rounds_row>& rows, double Rounds_row::*rounds);

// Neighborhood quality in 3D on models' vertices: recall@k of the r-ring (r = 1, 2) against the
// exact k nearest neighbors (k = 8, 16), and the mean angle between PCA normals (k = 16) from
// grid neighborhoods and from exact ones.
struct Quality_row
{
  std::string model;
  std::size_t points = 0;
  double recall[2][2] = {};     // [k = 8, 16][ring 1, 2]
  double normal_angle[2] = {};  // [ring 1, 2], radians, unoriented
};

Quality_row quality_3d(const std::string& model, const std::vector<Point_3>& points);

} // namespace grid
} // namespace psx_studies

#endif // PSX_STUDIES_GRID_EXPERIMENTS_H
