// Principal curvatures of a point set three ways, on the same neighborhoods: the least-squares
// fit of the second fundamental form, Taubin's shape operator (thesis ch. 6) and CGAL's Monge
// jet fit. On a random sample of a torus, whose curvatures are known, with the error of each.
//
//   principal_curvatures_example [FILE]   FILE: points with oriented normals (PLY, XYZ, ...)
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

int main(int argc, char** argv)
{
  const double R = 1., r = 0.4; // the torus: tube center circle of radius R, tube of radius r
  std::vector<Point> points;
  std::vector<std::array<double, 3>> normals;
  if(argc > 1) {
    CGAL::Point_set_3<Point> file;
    if(!CGAL::IO::read_point_set(argv[1], file) || !file.has_normal_map()) {
      std::cerr << "cannot read points with normals from " << argv[1] << "\n";
      return 1;
    }
    for(auto it = file.begin(); it != file.end(); ++it) {
      points.push_back(file.point(*it));
      const auto& n = file.normal(*it);
      normals.push_back({n.x(), n.y(), n.z()});
    }
  } else {
    const auto torus = psx::generate_torus(20000, R, r, 1);
    points = torus.points;
    for(const auto& n : torus.normals)
      normals.push_back({n.x(), n.y(), n.z()});
  }

  //! [use]
  const psx::Kd_tree_search<Kernel> search(points);
  // The relaxed 12 nearest neighbors of every point (the default neighborhood), with uniform
  // weights: the fit does not need the density weights, Taubin's operator does (try rbf).
  const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
    search, psx::parameters::density_weight(psx::Density_weight::uniform));
  // κ1 >= κ2 per point, positive where the surface bends away from the normals. On clean
  // samples, Curvature_fit::through_point halves the fit's error; on noisy ones it multiplies it.
  const auto fitted = psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals);
  const auto taubin = psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals);
  const auto monge = psx::estimate_monge_principal_curvatures<CGAL::Parallel_tag>(search, weights, normals);
  //! [use]

  const char* names[3] = {"fit of II", "Taubin's shape operator", "CGAL Monge jet fit"};
  const std::vector<psx::Principal_curvatures>* estimates[3] = {&fitted, &taubin, &monge};
  double fit_error = 0., monge_error = 0.;
  for(int m = 0; m < 3; ++m) {
    const auto& curvatures = *estimates[m];
    if(argc > 1) { // no truth: the range of κ1
      double low = HUGE_VAL, high = -HUGE_VAL;
      for(const auto& c : curvatures)
        if(std::isfinite(c.k1)) {
          low = std::min(low, c.k1);
          high = std::max(high, c.k1);
        }
      std::cout << names[m] << ": max curvature in [" << low << ", " << high << "]\n";
      continue;
    }
    double error = 0.;
    for(std::size_t i = 0; i < points.size(); ++i) {
      // Across the tube 1/r; along it cos v / (R + r cos v), v the tube angle.
      const double cos_v = (std::hypot(points[i].x(), points[i].y()) - R) / r;
      const double across = 1. / r, along = cos_v / (R + r * cos_v);
      error += (std::abs(curvatures[i].k1 - std::max(across, along)) + std::abs(curvatures[i].k2 - std::min(across, along))) /
               (2. * across * double(points.size()));
    }
    std::cout << names[m] << ": mean error " << 100. * error << " % of 1/r\n";
    if(m == 0)
      fit_error = error;
    if(m == 2)
      monge_error = error;
  }
  return argc > 1 || fit_error < monge_error ? 0 : 1;
}
