// The steps that several psx commands share: normals (estimated, or where the input has none),
// the shape-aware sizes as properties, the MLS radius options. Each is written once here.
#ifndef PSX_SHARED_STEPS_H
#define PSX_SHARED_STEPS_H

#include "cli.h"

#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace psx_cli {

/// How `estimate_normals` works: PCA or the robust estimator through the package's layer (on the
/// exact k-d tree or the neighborhood grid of ch. 3) or CGAL's jet fit; then `orient_normals()`
/// on every component, CGAL's MST, or no orientation.
struct Normal_estimation
{
  std::string method = "pca";          ///< pca, robust or jet
  unsigned k;                          ///< neighbors of the fit and of the orientation
  std::string orientation = "components"; ///< components, mst (CGAL's mst_orient_normals) or none
  std::string backend = "kd";          ///< kd or grid (not jet)
};

/// The default estimation: PCA with k = defaults::pca_k, every component oriented, on the k-d tree.
Normal_estimation default_normal_estimation();

/// What the orientation did, in a sentence for stderr and the pipeline's report ("4 components,
/// all oriented"), and the number of normals left unoriented.
struct Orientation_summary
{
  std::string text;
  std::size_t unoriented = 0;
};

/// Estimates the normals into the point set's normal map (added if absent), keeping the points'
/// order, and orients them as `how` says. `psx normals`, the one command that lets the user
/// choose, refuses the grid with jet before reading its input.
Orientation_summary estimate_normals(Point_set& points, const Normal_estimation& how);

/// How `how` orients, in words ("every component oriented", "CGAL's MST orientation", ...).
std::string orientation_name(const Normal_estimation& how);

/// Makes sure the points have normals: the input's if it has them, else the estimation `how`
/// (by default the default estimation), said on stderr with what they are `for_what` ("the
/// curvature signs", ...).
void ensure_normals(Point_set& points, const std::string& for_what,
                    const Normal_estimation& how = default_normal_estimation());

/// Vertex normals of the mesh in `path` as the plain mean of the incident face normals (the
/// thesis's choice for Tables B.1-B.4), in vertex order; input errors if there is no such mesh.
std::vector<Vector> mesh_vertex_normals(const std::string& path, std::size_t expected);

/// The options of the shape-aware size selection (§1.5), shared by `neighborhoods` and `pipeline`.
std::vector<Option> shape_aware_size_options();

/// Runs the size selection with the options of `shape_aware_size_options()`, checked by the
/// caller with `check_shape_aware_size_options()` before it read the input, and stores k_dim,
/// k_lambda, e_dim, e_lambda as properties; returns the sizes and a JSON summary.
struct Sizes_summary
{
  CGAL::Point_set_processing_ext::Shape_aware_neighborhood_sizes sizes;
  std::string json;
};
Sizes_summary add_shape_aware_sizes(Point_set& points, const Arguments& args);
/// Checks the options of `shape_aware_size_options()` (a usage error), before the input is read.
void check_shape_aware_size_options(const Arguments& args);

/// The MLS radius options shared by `mls` and `features`: --radius R, or --auto (the default,
/// the rule of §7.3 with --min-neighbors M and --radius-quantile), and --degree.
std::vector<Option> mls_options();
struct Mls_choice
{
  bool automatic = true;
  double radius = 0.;
  unsigned min_neighbors = 0;
  double radius_quantile = 0.;
  int degree = 0;
  /// `neighbor_radius` as the package takes it: left out for the automatic radius.
  CGAL::Point_set_processing_ext::Optional_parameter<double> neighbor_radius() const
  {
    return {automatic ? std::nullopt : std::optional<double>(radius)};
  }
};
Mls_choice mls_choice(const Arguments& args);

/// The directional density weights by their names on the command line (`density`,
/// `curvature`). "tau" is the thesis's name for σ ≡ 1, which turns (6.18) into Taubin's ω^Tau
/// (6.17): the same weights as "uniform".
const std::map<std::string, CGAL::Point_set_processing_ext::Density_weight>& density_weight_kinds();
/// The name of `kind` on the command line (not "tau").
std::string density_weight_name(CGAL::Point_set_processing_ext::Density_weight kind);

} // namespace psx_cli

#endif // PSX_SHARED_STEPS_H
