// Directional density weights on a cube whose two opposite sides are sampled at a quarter of the
// density (thesis Fig. 6.7), and the maximal principal curvature with and without them.
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  const auto cube = psx::generate_cube(21, 1., /* low_density_sides */ true);
  const psx::Kd_tree_search<Kernel> search(cube.points);
  std::vector<std::array<double, 3>> normals;
  for(const auto& n : cube.normals)
    normals.push_back({n.x(), n.y(), n.z()});

  for(psx::Density_weight kind : {psx::Density_weight::uniform, psx::Density_weight::rbf}) {
    //! [use]
    // The weights σ_ij on the relaxed 12 nearest neighborhoods (6.1), the default, then the
    // principal curvatures of Taubin's shape operator (6.16) they weight, per point.
    const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
      search, psx::parameters::density_weight(kind));
    const auto curvatures = psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals);
    //! [use]
    double largest = 0., deviation = 0.;
    for(const auto& c : curvatures)
      largest = std::max(largest, c.k1);
    for(double w : weights.weights)
      deviation += std::abs(w - 1.) / double(weights.weights.size());
    std::cout << (kind == psx::Density_weight::uniform ? "uniform (Taubin)" : "RBF") << ": "
              << cube.size() << " points, largest kappa1 " << largest << ", mean |sigma - 1| " << deviation << "\n";
    // The same weights serve the other two operators.
    const auto pca_normals = psx::estimate_weighted_pca_normals<CGAL::Parallel_tag>(search, weights);
    const auto laplacian = psx::compute_weighted_laplacian<CGAL::Parallel_tag>(search, weights);
    double worst_normal = 0., mean_laplacian = 0.;
    for(std::size_t i = 0; i < cube.size(); ++i) {
      const double d = std::abs(pca_normals[i][0] * normals[i][0] + pca_normals[i][1] * normals[i][1] +
                                pca_normals[i][2] * normals[i][2]);
      if(cube.labels[i] == psx::Feature_label::face)
        worst_normal = std::max(worst_normal, std::acos(std::min(1., d)));
      mean_laplacian += std::sqrt(laplacian[i][0] * laplacian[i][0] + laplacian[i][1] * laplacian[i][1] +
                                  laplacian[i][2] * laplacian[i][2]) / double(cube.size());
    }
    std::cout << "  worst PCA normal error on face points " << worst_normal << " rad, mean |Laplacian| "
              << mean_laplacian << "\n";
    if(!(largest > 0.))
      return 1;
  }
  return 0;
}
