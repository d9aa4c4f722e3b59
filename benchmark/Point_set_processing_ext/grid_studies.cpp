// The neighborhood grid's thesis studies; see grid_experiments.h.
//
//   grid_studies [--study fig3.17|conjecture2|quality3d|all] [--sets 70] [--placements 30]
//                [--data DIR] [--out DIR]
//
// fig3.17 prints the table of Figure 3.17 and, with --out, writes DIR/fig3_17.json for
// scripts/plot_grid.py. conjecture2 prints the rounds of the odd-even steps (c) against N with
// the fitted exponents. quality3d reads the vertices of DIR/meshes/{fandisk,bunny00,elephant}.off
// (CGAL's data) and prints recall@k of the one- and two-ring and the PCA normals' deviation.
#include "grid_experiments.h"

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstring>
#include <fstream>

using namespace psx_studies::grid;

int main(int argc, char** argv)
{
  std::string study = "all", out, data = "data";
  std::size_t sets = figure_3_17_sets, placements = figure_3_17_placements;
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
    else if(a == "--data" && i + 1 < argc)
      data = argv[++i];
    else {
      std::cerr << "usage: grid_studies [--study fig3.17|conjecture2|quality3d|all] [--sets " << figure_3_17_sets
                << "] [--placements " << figure_3_17_placements << "] [--data DIR] [--out DIR]\n";
      return 2;
    }
  }
  if(study != "all" && study != "fig3.17" && study != "conjecture2" && study != "quality3d") {
    std::cerr << "grid_studies: unknown study " << study << "\n";
    return 2;
  }
  if(study == "all" || study == "fig3.17") {
    const Figure_3_17 figure = figure_3_17(sets, placements);
    print_figure_3_17(figure, false, std::cout);
    if(!out.empty()) {
      std::ofstream json(out + "/fig3_17.json");
      print_figure_3_17(figure, true, json);
      // The manual's picture: 400 random points of the unit square in a stable 20 x 20 grid, by
      // (a) and by (d) from one random placement; "method x y c0 c1" per point.
      std::ofstream grids(out + "/stable_grids.txt");
      const std::vector<Grid_2D::Point> points = random_square(400, 21);
      for(const psx::Grid_build method : {psx::Grid_build::direct, psx::Grid_build::largest_gain_exchange}) {
        Grid_2D grid(points);
        grid.place_randomly(22);
        grid.build(method);
        for(std::size_t i = 0; i < grid.size(); ++i) {
          const auto cell = grid.cell_coordinates(grid.cell_of(i));
          grids << "abcd"[int(method)] << " " << points[i][0] << " " << points[i][1] << " " << cell[0] << " "
                << cell[1] << "\n";
        }
      }
      if(!json || !grids) {
        std::cerr << "grid_studies: cannot write to " << out << "\n";
        return 3;
      }
    }
  }
  if(study == "all" || study == "conjecture2") {
    const std::vector<Rounds_row> rows = conjecture_2({8, 16, 32, 64, 128, 256}, 10);
    std::cout << "\nConjecture 2: rounds of the odd-even steps (c) until stable, N = n^2 points in [0,1]^2\n\n"
              << "| n | N | random: mean rounds (10 sets) | random: max | reversed stable placement |"
                 " local search (2,000 exchanges) |\n|---|---|---|---|---|---|\n";
    for(const Rounds_row& r : rows) {
      std::cout << "| " << r.side << " | " << r.points << " | " << r.random_mean << " | " << r.random_max << " | "
                << r.reversed << " | ";
      if(r.searched > 0.)
        std::cout << r.searched << " |\n";
      else
        std::cout << "- |\n";
    }
    std::cout << "\nfitted exponent of rounds ~ N^e: random e = " << fitted_exponent(rows, &Rounds_row::random_mean)
              << ", reversed e = " << fitted_exponent(rows, &Rounds_row::reversed)
              << ", local search e = " << fitted_exponent(rows, &Rounds_row::searched)
              << " (Conjecture 2's parallel bound O(N) is e = 1)\n";
  }
  if(study == "all" || study == "quality3d") {
    std::cout << "\nNeighborhood quality in 3D: recall@k of the grid's rings against the exact k nearest, and the mean"
                 " angle of PCA normals (k = 16) from grid neighbors to those from exact neighbors\n\n"
              << "| model | points | recall@8 ring 1 | recall@8 ring 2 | recall@16 ring 1 | recall@16 ring 2 |"
                 " normal angle ring 1 (rad) | normal angle ring 2 (rad) |\n|---|---|---|---|---|---|---|---|\n";
    for(const char* model : {"fandisk", "bunny00", "elephant"}) {
      CGAL::Surface_mesh<Point_3> mesh;
      const std::string path = data + "/meshes/" + model + ".off";
      if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(path, mesh) || mesh.number_of_vertices() < 20) {
        std::cerr << "grid_studies: " << path << " not readable, skipped\n";
        continue;
      }
      std::vector<Point_3> points(mesh.points().begin(), mesh.points().end());
      const Quality_row r = quality_3d(model, points);
      std::cout << std::setprecision(3) << "| " << r.model << " | " << r.points << " | " << r.recall[0][0] << " | "
                << r.recall[0][1] << " | " << r.recall[1][0] << " | " << r.recall[1][1] << " | " << r.normal_angle[0]
                << " | " << r.normal_angle[1] << " |\n";
    }
  }
  return 0;
}
