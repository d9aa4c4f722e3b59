// psx normals: PCA or robust normals through the package's neighborhood layer (on the exact k-d
// tree or the neighborhood grid of ch. 3) or CGAL's jet normals, then oriented on every component
// (orient_normals), with CGAL's MST, or not at all.
#include "commands.h"

#include "../shared_steps.h"

#include <CGAL/Point_set_processing_ext/defaults.h>

#include <iostream>

namespace psx_cli {

namespace {

int run_normals(const Arguments& args)
{
  Normal_estimation how;
  how.method = args.choice("method", {"pca", "robust", "jet"});
  how.k = args.count("k");
  if(how.k < 2)
    throw Failure(usage_error, "--k must be >= 2");
  how.orientation = args.choice("orient", {"components", "mst", "none"});
  how.backend = args.choice("backend", {"kd", "grid"});
  if(how.backend == "grid" && how.method == "jet")
    throw Failure(usage_error, "--backend grid works with --method pca or robust only");
  Point_set points = read_points(args.operand(0));
  progress("estimating normals (" + how.method + ", k = " + std::to_string(how.k) + ")");
  const Orientation_summary summary = estimate_normals(points, how);
  progress("orientation: " + summary.text);
  if(summary.unoriented > 0)
    std::cerr << "psx: warning: " << summary.unoriented << " normals could not be oriented\n";
  write_points(args.operand(1), points);
  std::cout << "wrote " << args.operand(1) << " (" << points.size() << " points with normals)\n";
  return ok;
}

} // namespace

Command normals_command()
{
  namespace defaults = CGAL::Point_set_processing_ext::defaults;
  return {"normals",
          "IN OUT",
          2,
          2,
          "Estimates a normal per point: PCA or the robust estimator (a shifted neighborhood's plane, "
          "refitted: it stays on one face at sharp edges) through the package's neighborhood layer, "
          "or CGAL's jet fit; then consistent signs on every connected component of the k-NN graph, each "
          "turned outward (orient_normals), or CGAL's MST, which orients the component of the highest point only.",
          {{"method", "pca|robust|jet", "pca", "normal estimator"},
           {"k", "K", std::to_string(defaults::pca_k), "neighbors of the fit and of the orientation"},
           {"orient", "components|mst|none", "components", "orientation"},
           {"backend", "kd|grid", "kd", "neighbors from the exact k-d tree or the neighborhood grid (not jet)"}},
          run_normals};
}

} // namespace psx_cli
