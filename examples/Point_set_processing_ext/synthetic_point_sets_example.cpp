// The seeded generators with ground truth, and the noise model in units of the spacing.
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;

int main()
{
  auto cube = psx::generate_cube(20, 1., /*low_density_sides*/ false);
  std::size_t corners = 0, edges = 0;
  for(auto label : cube.labels) {
    corners += label == psx::Feature_label::corner;
    edges += label == psx::Feature_label::edge;
  }
  // sigma = 0.2 l_nn along the normals, as the thesis's noisy cube (§1.5.1).
  const double spacing = psx::add_gaussian_noise(cube, 0.2, psx::Noise_direction::along_normal, 7);
  std::cout << "cube: " << cube.size() << " points, " << corners << " corners, " << edges
            << " edge points, spacing " << spacing << "\n";

  const auto cylinder = psx::thin_along_x(psx::generate_cylinder(), 3); // §6.3.2
  const auto dodecahedron = psx::generate_regular_polyhedron(psx::Regular_polyhedron::dodecahedron, 0.05);
  const auto blue_noise = psx::poisson_disk_sample_rectangle(500., 500., 10.); // Fig. 6.6
  const auto torus = psx::generate_torus(5000, 1., 0.4); // known curvatures 1/r and cos v/(R + r cos v)
  // A scan's outliers: 1 % of the torus's count, uniform in its bounding box.
  const auto outliers = psx::uniform_outliers(torus.points, torus.size() / 100);
  std::cout << "thinned cylinder: " << cylinder.size() << " points; dodecahedron: " << dodecahedron.size()
            << "; Poisson disk: " << blue_noise.size() << "; torus: " << torus.size() << " and " << outliers.size()
            << " outliers\n";
  return corners == 8 && outliers.size() == 50 ? 0 : 1;
}
