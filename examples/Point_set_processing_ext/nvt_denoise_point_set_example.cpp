// Feature-preserving denoising (thesis ch. 8, Algorithm 5) of a noisy cube: normals filtered by
// the normal voting tensor, points classified, positions updated by restricted quadrics.
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

int main()
{
  auto cube = psx::generate_cube(30);
  psx::add_gaussian_noise(cube, 0.3, psx::Noise_direction::along_normal, 8); // 0.3 mean spacings
  CGAL::Point_set_3<Point> points;
  for(const Point& p : cube.points)
    points.insert(p); // no normals: PCA + MST normals are estimated
  //! [use]
  auto feature = points.add_property_map<int>("feature", 0).first;

  // The defaults of §8.3.1 (ε = 2 ℓ_a, ν = 2ε, α = 0.1, D = 3) with τ = 0.3, ρ = 0.95, 20 iterations.
  const psx::Nvt_denoising_summary summary = psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
    points, psx::parameters::nvt_feature_map(feature).callback([](double done) {
      std::cerr << "\r" << int(100. * done) << " %";
      return true;
    }));
  //! [use]
  std::cerr << "\n";
  std::cout << summary.iterations << " iterations, epsilon " << summary.epsilon << ", nu " << summary.nu
            << ", mean move " << summary.moved_mean << "; " << summary.corners << " corners, " << summary.edges
            << " edges, " << summary.flats << " flat points\n";
  return summary.completed ? 0 : 1;
}
