// Scoring a smoothing against ground truth with the measures of thesis §8.4: a noisy cube is
// denoised, then compared with the clean cube by MAD (8.20), D_v (8.19) on an advancing-front
// reconstruction, and plain distances to the cube's surface.
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

int main()
{
  Mesh cube; // the reference surface: [-1/2, 1/2]^3 in triangles
  CGAL::make_hexahedron(Point(-0.5, -0.5, -0.5), Point(0.5, -0.5, -0.5), Point(0.5, 0.5, -0.5), Point(-0.5, 0.5, -0.5),
                        Point(-0.5, 0.5, 0.5), Point(-0.5, -0.5, 0.5), Point(0.5, -0.5, 0.5), Point(0.5, 0.5, 0.5), cube);
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);

  auto samples = psx::generate_cube(21);
  const std::vector<Kernel::Vector_3> exact_normals = samples.normals; // of the face sampled on
  psx::add_gaussian_noise(samples, 0.3, psx::Noise_direction::along_normal, 5);
  CGAL::Point_set_3<Point> points;
  for(const Point& p : samples.points)
    points.insert(p);
  // The initial normals Algorithm 5 starts from: PCA (k = 16), oriented by a minimum spanning tree.
  points.add_normal_map();
  CGAL::pca_estimate_normals<CGAL::Parallel_tag>(points, 16, points.parameters());
  CGAL::mst_orient_normals(points, 16, points.parameters());
  const auto noisy = psx::distances_to_surface(points, cube);
  const double noisy_mad = psx::mean_angular_deviation(points.normals(), exact_normals);

  psx::nvt_denoise_point_set<CGAL::Parallel_tag>(points, psx::parameters::normal_map(points.normal_map()));
  const auto denoised = psx::distances_to_surface(points, cube);
  const double denoised_mad = psx::mean_angular_deviation(points.normals(), exact_normals);
  const auto triangles = psx::advancing_front_triangles(points);
  const double d_v = psx::vertex_distance_error(points.points(), triangles, cube);
  std::cout << "mean distance / diagonal: noisy " << noisy.relative_mean() << ", denoised "
            << denoised.relative_mean() << "\n"
            << "MAD against the exact face normals: noisy " << noisy_mad << ", denoised " << denoised_mad
            << " degrees\n"
            << "D_v on " << triangles.size() << " reconstructed triangles: " << d_v << "\n";
  // The denoising must bring the points nearer the cube (to a third here) and the normals nearer
  // the faces' than PCA's; D_v is a mean distance, finite and positive on a noisy sample.
  if(!(denoised.relative_mean() < 0.5 * noisy.relative_mean()) || !(denoised_mad < noisy_mad) || !(d_v > 0.) ||
     !std::isfinite(d_v)) {
    std::cerr << "the denoised cube is not nearer the true one\n";
    return 1;
  }
  return 0;
}
