// Studies of thesis ch. 6 with the package's directional density weights.
//
//   density_weight_studies [--runs N] [--seed S]
//
// The thinned cylinder of §6.3.2 (Table 6.3): N experiments (default 1,000), each a fresh
// probabilistic thinning of the 20 x 100 cylinder; normals by PCA weighted with each σ on the
// relaxed 12 nearest neighborhoods (6.1); angle errors to the exact normals in degrees, over
// all points ("including boundary") and without the three lowest and highest circles. Both
// orientations of σ^RBF are run, which is how the package's default orientation was chosen.
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

struct Column
{
  std::string name;
  psx::Density_weight kind;
  psx::Rbf_orientation orientation;
  double thesis_average_including, thesis_average_excluding; // Table 6.3, NaN if absent
};

struct Error_statistics
{
  double sum = 0., sum_sq = 0., max = 0.;
  std::size_t count = 0;
  void add(double e)
  {
    sum += e;
    sum_sq += e * e;
    max = std::max(max, e);
    ++count;
  }
  double mean() const { return sum / double(count); }
  double standard_deviation() const { return std::sqrt(std::max(0., sum_sq / double(count) - mean() * mean())); }
};

} // namespace

int main(int argc, char** argv)
{
  std::size_t runs = 1000;
  std::uint64_t seed = 1;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::stoul(argv[++i]);
    else if(!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = std::stoull(argv[++i]);
    else {
      std::cerr << "usage: density_weight_studies [--runs N] [--seed S]\n";
      return 2;
    }
  }
  const double nan = std::nan("");
  const std::vector<Column> columns{
    {"PCA (uniform)", psx::Density_weight::uniform, psx::Rbf_orientation::reciprocal, 1.225, 0.031},
    {"Cov", psx::Density_weight::cov, psx::Rbf_orientation::reciprocal, 1.455, 0.033},
    {"Arc", psx::Density_weight::arc, psx::Rbf_orientation::reciprocal, 4.125, 0.079},
    {"RBF as printed", psx::Density_weight::rbf, psx::Rbf_orientation::as_printed, 1.206, 0.031},
    {"RBF reciprocal (default)", psx::Density_weight::rbf, psx::Rbf_orientation::reciprocal, nan, nan}};
  std::vector<Error_statistics> including(columns.size()), excluding(columns.size());
  std::vector<std::size_t> beats_pca(columns.size(), 0);
  double points = 0.;
  const double spacing = 0.1, boundary_band = 2.5 * spacing; // circles 0, 1, 2 and 17, 18, 19

  for(std::size_t run = 0; run < runs; ++run) {
    const auto cylinder = psx::thin_along_x(psx::generate_cylinder(), seed + run);
    points += double(cylinder.size());
    const psx::Kd_tree_search<Kernel> search(cylinder.points);
    std::vector<double> run_mean(columns.size());
    for(std::size_t c = 0; c < columns.size(); ++c) {
      const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
        search, psx::parameters::density_weight(columns[c].kind).rbf_orientation(columns[c].orientation));
      const auto normals = psx::estimate_weighted_pca_normals<CGAL::Parallel_tag>(search, weights);
      double sum = 0.;
      for(std::size_t i = 0; i < normals.size(); ++i) {
        const auto& truth = cylinder.normals[i];
        const double cosine = std::abs(normals[i][0] * truth.x() + normals[i][1] * truth.y() + normals[i][2] * truth.z());
        const double error = std::acos(std::min(1., cosine)) * 180. / 3.14159265358979323846;
        including[c].add(error);
        const double z = cylinder.points[i].z();
        if(z > boundary_band && z < 1.9 - boundary_band)
          excluding[c].add(error);
        sum += error;
      }
      run_mean[c] = sum / double(normals.size());
    }
    for(std::size_t c = 1; c < columns.size(); ++c)
      beats_pca[c] += run_mean[c] < run_mean[0];
  }

  std::cout << "Thinned cylinder (Table 6.3): " << runs << " experiments, " << std::fixed << std::setprecision(1)
            << points / double(runs) << " points on average (thesis: 1,093); k = 12 relaxed; angle error in degrees\n\n"
            << "| weights | incl. avg | incl. max | incl. s.d. | excl. avg | excl. max | excl. s.d. | beats PCA | thesis incl. avg | thesis excl. avg |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n"
            << std::setprecision(3);
  for(std::size_t c = 0; c < columns.size(); ++c) {
    std::cout << "| " << columns[c].name << " | " << including[c].mean() << " | " << including[c].max << " | "
              << including[c].standard_deviation() << " | " << excluding[c].mean() << " | " << excluding[c].max << " | "
              << excluding[c].standard_deviation() << " | ";
    if(c == 0)
      std::cout << "- | ";
    else
      std::cout << std::setprecision(1) << 100. * double(beats_pca[c]) / double(runs) << " % | " << std::setprecision(3);
    auto thesis = [](double v) { return std::isnan(v) ? std::string("-") : std::to_string(v).substr(0, 5); };
    std::cout << thesis(columns[c].thesis_average_including) << " | " << thesis(columns[c].thesis_average_excluding)
              << " |\n";
  }
  std::cout << "\nThesis: RBF beats PCA in 85.5 % of the experiments.\n";
  return 0;
}
