// psx grid-study and psx grid-bench: the neighborhood grid's Figure 3.17 study (thesis ch. 3)
// and its speed against CGAL's Kd_tree, from the studies library.
#include "commands.h"

#include "grid_experiments.h"

#include <iostream>

namespace psx_cli {

namespace {

int run_grid_study(const Arguments& args)
{
  const unsigned sets = args.count("sets"), placements = args.count("placements");
  if(sets == 0 || placements == 0)
    throw Failure(usage_error, "--sets and --placements must be at least 1");
  progress("Figure 3.17: " + std::to_string(sets) + " sets x " + std::to_string(placements) + " placements");
  psx_studies::grid::print_figure_3_17(psx_studies::grid::figure_3_17(sets, placements), args.has("json"), std::cout);
  return ok;
}

int run_grid_bench(const Arguments& args)
{
  const unsigned points = args.count("points");
  if(points < 1000)
    throw Failure(usage_error, "--points must be at least 1000");
  progress("grid benchmark on " + std::to_string(points) + " points (uniform and torus)");
  // Fewer repeats on large inputs, where one run already takes seconds.
  psx_studies::grid::run_benchmark(points, args.has("json"), points >= 500000 ? 3 : 5, std::cout);
  return ok;
}

} // namespace

Command grid_study_command()
{
  return {"grid-study",
          "",
          0,
          0,
          "Figure 3.17 of the thesis: how often the one-ring of the neighborhood grid holds a point's m "
          "nearest neighbors, for the four building methods of ch. 3.",
          {{"sets", "N", std::to_string(psx_studies::grid::figure_3_17_sets), "random sets of 42 x 42 points"},
           {"placements", "P", std::to_string(psx_studies::grid::figure_3_17_placements),
            "random initial placements per set"},
           flag("json", "print the result as JSON")},
          run_grid_study};
}

Command grid_bench_command()
{
  return {"grid-bench",
          "",
          0,
          0,
          "The neighborhood grid against CGAL's Kd_tree on uniform and torus points: build, k-nearest "
          "queries with recall, and re-stabilization after a small motion against a rebuild.",
          {{"points", "N", "1000000", "points per input"}, flag("json", "print the result as JSON")},
          run_grid_bench};
}

} // namespace psx_cli
