// The neighborhood grid's thesis studies; see grid_experiments.h.
//
//   grid_studies [--study fig3.17|conjecture2|all] [--sets 70] [--placements 30] [--out DIR]
//
// fig3.17 prints the table of Figure 3.17 and, with --out, writes DIR/fig3_17.json for
// scripts/plot_grid.py. conjecture2 prints the rounds of the odd-even steps (c) against N with
// the fitted exponents.
#include "grid_experiments.h"

#include <cstring>
#include <fstream>

using namespace psx_benchmark::grid;

int main(int argc, char** argv)
{
  std::string study = "all", out;
  std::size_t sets = 70, placements = 30;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--study" && i + 1 < argc)
      study = argv[++i];
    else if(a == "--sets" && i + 1 < argc)
      sets = std::stoul(argv[++i]);
    else if(a == "--placements" && i + 1 < argc)
      placements = std::stoul(argv[++i]);
    else if(a == "--out" && i + 1 < argc)
      out = argv[++i];
    else {
      std::cerr << "usage: grid_studies [--study fig3.17|conjecture2|all] [--sets 70] [--placements 30] [--out DIR]\n";
      return 2;
    }
  }
  if(study != "all" && study != "fig3.17" && study != "conjecture2") {
    std::cerr << "grid_studies: unknown study " << study << "\n";
    return 2;
  }
  if(study == "all" || study == "fig3.17") {
    const Figure_3_17 figure = figure_3_17(sets, placements);
    print_figure_3_17(figure, false, std::cout);
    if(!out.empty()) {
      std::ofstream json(out + "/fig3_17.json");
      print_figure_3_17(figure, true, json);
      if(!json) {
        std::cerr << "grid_studies: cannot write " << out << "/fig3_17.json\n";
        return 3;
      }
    }
  }
  if(study == "all" || study == "conjecture2") {
    const std::vector<Rounds_row> rows = conjecture_2({8, 16, 32, 64, 128, 256}, 10);
    std::cout << "\nConjecture 2: rounds of the odd-even steps (c) until stable, N = n^2 points in [0,1]^2\n\n"
              << "| n | N | random: mean rounds (10 sets) | random: max | reversed stable placement |\n"
              << "|---|---|---|---|---|\n";
    for(const Rounds_row& r : rows)
      std::cout << "| " << r.side << " | " << r.points << " | " << r.random_mean << " | " << r.random_max << " | "
                << r.reversed << " |\n";
    std::cout << "\nfitted exponent of rounds ~ N^e: random e = " << fitted_exponent(rows, &Rounds_row::random_mean)
              << ", reversed e = " << fitted_exponent(rows, &Rounds_row::reversed)
              << " (Conjecture 2's parallel bound O(N) is e = 1)\n";
  }
  return 0;
}
