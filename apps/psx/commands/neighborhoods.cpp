// psx neighborhoods: the shape-aware choice of each point's neighborhood size (thesis §1.5) with
// its eigen-entropies, as PLY properties.
#include "commands.h"

#include "../shared_steps.h"

#include <iostream>

namespace psx_cli {

namespace {

int run_neighborhoods(const Arguments& args)
{
  const std::string source = args.choice("normals", {"mesh", "pca", "input"});
  check_shape_aware_size_options(args);
  Point_set points = read_points(args.operand(0));
  if(source == "mesh") {
    const auto normals = mesh_vertex_normals(args.operand(0), points.size());
    points.add_normal_map();
    std::size_t i = 0;
    for(auto it = points.begin(); it != points.end(); ++it)
      points.normal(*it) = normals[i++];
  } else if(source == "pca")
    estimate_normals(points, default_normal_estimation());
  else
    ensure_normals(points, "the sigmoid weights");
  const Sizes_summary summary = add_shape_aware_sizes(points, args);
  write_points(args.operand(1), points);
  print_result(args, args.operand(1), "properties k_dim k_lambda e_dim e_lambda", summary.json);
  return ok;
}

} // namespace

Command neighborhoods_command()
{
  std::vector<Option> options = shape_aware_size_options();
  options.push_back({"normals", "mesh|pca|input", "input",
                     "normals of the weights: the mesh's vertex normals, PCA, or the input's (PCA if none)"});
  options.push_back(flag("json", "print the summary as JSON"));
  return {"neighborhoods",
          "IN OUT",
          2,
          2,
          "Chooses each point's neighborhood size by the eigen-entropies E_dim and E_lambda of its "
          "shape-aware covariance (thesis §1.5).",
          options,
          run_neighborhoods};
}

} // namespace psx_cli
