// MLS: smooth a noisy torus onto its MLS surface, project an arbitrary point, use a chart.
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

int main()
{
  auto torus = psx::generate_torus(20000, 1., 0.4, 3);
  psx::add_gaussian_noise(torus, 0.2, psx::Noise_direction::along_normal, 3); // 0.2 mean spacings
  CGAL::Point_set_3<Point> points;
  for(const Point& p : torus.points)
    points.insert(p);

  //! [use]
  // The whole set onto its MLS surface: the automatic radius (the 0.9 quantile of §7.3's), adapted
  // per point to the noise it estimates, degree 2, both cores. The points move; the summary says
  // the radius, the noise level, how many points took each radius factor, what did not converge.
  const psx::Mls_summary summary = psx::mls_project_point_set<CGAL::Parallel_tag>(points);
  //! [use]
  std::cout << "r = " << summary.radius << ", noise level " << summary.noise_level << ", mean displacement "
            << summary.mean_displacement << ", not converged " << summary.not_converged << "\npoints per radius factor:";
  for(std::size_t f = 0; f < summary.radius_factor_counts.size(); ++f)
    std::cout << " " << psx::defaults::mls_adaptive_radius_factors[f] << "r: " << summary.radius_factor_counts[f];
  std::cout << "\n";
  // The thesis's projection: the largest radius of §7.3, the same for every point.
  CGAL::Point_set_3<Point> thesis_points;
  for(const Point& p : torus.points)
    thesis_points.insert(p);
  const psx::Mls_summary thesis = psx::mls_project_point_set<CGAL::Parallel_tag>(
    thesis_points, psx::parameters::mls_radius_quantile(1.).mls_adaptive_radius(false));
  std::cout << "thesis's radius r = " << thesis.radius << "\n";

  // A surface kept for queries: project any point, and keep the chart built on the way.
  const psx::Mls_surface<Kernel> surface(torus.points, psx::parameters::degree_fitting(3));
  const psx::Mls_projection<Kernel> projection = surface.project(Point(1.45, 0., 0.05));
  std::cout << "projection of (1.45, 0, 0.05): " << projection.point << " after " << projection.iterations
            << " iterations, normal " << projection.normal << "\n";
  const psx::Mls_chart<Kernel> chart = projection.chart;
  const Kernel::Point_2 uv(0.02, -0.01);
  std::cout << "chart point at (0.02, -0.01): " << chart.point(uv) << ", height " << chart.height(uv) << "\n";
  return projection.status == psx::Mls_status::converged ? 0 : 1;
}
