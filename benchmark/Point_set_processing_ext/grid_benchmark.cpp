// Speed of the neighborhood grid against CGAL's Kd_tree ; see studies/grid_experiments.h.
//
//   grid_benchmark [--points N] [--json]
//
// Prints whether the floors (build >= 3x, one-ring 8-NN >= 5x, re-stabilization >= 5x faster,
// uniform input, one thread) are met; exits 0 either way (the figures are the result).
#include "benchmark_support.h"
#include "grid_experiments.h"

int main(int argc, char** argv)
{
  const psx_benchmark::Options options = psx_benchmark::parse_options(argc, argv, "grid_benchmark");
  if(!options.valid)
    return 2;
  const int repeats = options.points >= 500000 ? 3 : 5;
  psx_studies::grid::run_benchmark(options.points, options.json, repeats, std::cout);
  return 0;
}
