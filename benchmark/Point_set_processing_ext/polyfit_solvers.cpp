// The mixed-integer solvers of the PolyFit reconstruction side by side, on one program:
// CGAL's Polygonal_surface_reconstruction over the labelled planes of CGAL's scanned building
// (data/points_3/building.ply, 100,000 points, its `segment_index` property: 19 planes, -1
// for points on none). The candidate faces are built once; each solver then solves the same
// program, CBC first.
//
//   polyfit_solvers [--data DIR] [--budget SECONDS] [--json]
//
// --budget is each solve's time limit (default: none). A solver that runs out of it reports
// what it had then: the best feasible solution ("feasible at time limit") or none.
#include <CGAL/Point_set_processing_ext/mixed_integer_program_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygonal_surface_reconstruction.h>
#include <CGAL/Surface_mesh.h>

#include "json_writer.h"

#include <chrono>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <utility>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

// One solve of the program: its summary, and its seconds.
template <typename Traits>
std::pair<psx_studies::Json_object, double> solve(const CGAL::Polygonal_surface_reconstruction<Kernel>& polyfit, double budget)
{
  psx::Mip_report report;
  Mesh model;
  bool built;
  {
    const psx::Mip_solve_scope scope(budget, &report);
    // reconstruct() is not const, but leaves the candidate faces as they are.
    built = const_cast<CGAL::Polygonal_surface_reconstruction<Kernel>&>(polyfit).template reconstruct<Traits>(model);
  }
  std::cout << report.solver << ": " << psx::to_string(report.status) << " in " << report.seconds
            << " s, objective " << report.objective << ", " << model.number_of_faces() << " faces\n";
  return {psx_studies::Json_object()
            .add("solver", report.solver)
            .add("status", psx::to_string(report.status))
            .add("built", built)
            .add("seconds", report.seconds)
            .add("objective", report.objective)
            .add("faces", model.number_of_faces()),
          report.seconds};
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "data";
  double budget = std::numeric_limits<double>::infinity();
  bool json = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if(a == "--budget" && i + 1 < argc)
      budget = std::stod(argv[++i]);
    else if(a == "--json")
      json = true;
    else {
      std::cerr << "usage: polyfit_solvers [--data DIR] [--budget SECONDS] [--json]\n";
      return 2;
    }
  }
  Point_set points;
  std::ifstream in(data + "/points_3/building.ply", std::ios::binary);
  if(!in || !CGAL::IO::read_PLY(in, points) || !points.has_normal_map()) {
    std::cerr << "polyfit_solvers: cannot read " << data << "/points_3/building.ply with normals\n";
    return 1;
  }
  const auto plane = points.property_map<int>("segment_index");
  if(!plane.second) {
    std::cerr << "polyfit_solvers: building.ply has no segment_index\n";
    return 1;
  }
  const auto start = std::chrono::steady_clock::now();
  const CGAL::Polygonal_surface_reconstruction<Kernel> polyfit(points, points.point_map(), points.normal_map(),
                                                               plane.first);
  const double candidates_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Mesh candidates;
  polyfit.output_candidate_faces(candidates);
  std::cout << points.size() << " points, " << candidates.number_of_faces() << " candidate faces in "
            << candidates_seconds << " s\n";
  psx_studies::Json_object summary;
  summary.add("points", points.size()).add("candidate_faces", candidates.number_of_faces())
    .add("candidates_seconds", candidates_seconds);
#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC) && defined(CGAL_USE_GLPK)
  const auto cbc = solve<psx::CBC_traits<double>>(polyfit, budget);
  const auto glpk = solve<psx::GLPK_time_limited_traits<double>>(polyfit, budget);
  std::cout << "GLPK / CBC time: " << glpk.second / cbc.second << "\n";
  summary.add("cbc", cbc.first).add("glpk", glpk.first).add("glpk_over_cbc_seconds", glpk.second / cbc.second);
#else
  std::cerr << "polyfit_solvers: needs both CBC and GLPK (link CGAL::Point_set_processing_ext_MIP)\n";
  return 1;
#endif
  if(json)
    std::cout << summary.str() << "\n";
  return 0;
}
