// MLS feature measures (thesis ch. 7) on a noisy cube, scored against its true edges and corners,
// then the top 10 % of mu^Func labeled as features.
#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <algorithm>
#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  auto cube = psx::generate_cube(30);
  psx::add_gaussian_noise(cube, 0.1, psx::Noise_direction::random, 1); // 0.1 mean spacings
  std::vector<bool> is_feature;
  for(const psx::Feature_label label : cube.labels)
    is_feature.push_back(label != psx::Feature_label::face);

  // Automatic radius r (the 0.9 quantile of the points' radii of §7.3; mls_radius_quantile(1)
  // gives the thesis's maximum, which one outlier can blow up), r2 = r/3, degree 2; both cores.
  const psx::Mls_feature_measures measures = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(cube.points);
  std::cout << "r = " << measures.radius << ", r2 = " << measures.second_radius << "\n";
  const double auc[4] = {psx::roc_auc(measures.normalized.two_radii, is_feature),
                          psx::roc_auc(measures.normalized.double_projection, is_feature),
                          psx::roc_auc(measures.normalized.distance, is_feature),
                          psx::roc_auc(measures.normalized.functional, is_feature)};
  std::cout << "ROC AUC: 2rad " << auc[0] << ", double " << auc[1] << ", dist " << auc[2] << ", func " << auc[3]
            << "\n";

  const std::vector<bool> labeled = psx::label_top_fraction(measures.normalized.functional, 0.1);
  const auto nb_labeled = std::count(labeled.begin(), labeled.end(), true);
  std::size_t nb_true = 0;
  for(std::size_t i = 0; i < labeled.size(); ++i)
    nb_true += labeled[i] && is_feature[i];
  std::cout << "top 10 % of mu_func: " << nb_labeled << " points, " << nb_true << " on true features\n";
  // Every measure must rank the edges above the faces far better than chance (0.5): mu_double,
  // the weakest here, scores 0.73. And most of the top 10 % of mu_func must lie on the true
  // edges and corners (two thirds do).
  const bool ranked = std::all_of(auc, auc + 4, [](double a) { return a > 0.7; });
  const bool labeled_well = 2 * nb_true > std::size_t(nb_labeled);
  if(!ranked || !labeled_well) {
    std::cerr << "the feature measures do not find the cube's edges\n";
    return 1;
  }
  return 0;
}
