// Unoriented PCA normals of a point set with several pieces, then consistent signs on every
// piece, each turned outward.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/orient_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vector = Kernel::Vector_3;

int main(int argc, char** argv)
{
  CGAL::Point_set_3<Kernel::Point_3> points;
  if(argc > 1) {
    if(!CGAL::IO::read_point_set(argv[1], points)) {
      std::cerr << "cannot read " << argv[1] << "\n";
      return 1;
    }
  } else { // two spheres and a torus, apart: three components
    for(const auto& p : psx::generate_sphere(5000, 1., 5).points)
      points.insert(p);
    for(const auto& p : psx::generate_sphere(2000, 0.5, 6).points)
      points.insert(p + Vector(3, 0, 0));
    for(const auto& p : psx::generate_torus(6000, 1., 0.3, 7).points)
      points.insert(p + Vector(0, 3, 0));
  }
  if(!points.has_normal_map())
    points.add_normal_map();
  //! [use]
  psx::estimate_pca_normals<CGAL::Parallel_tag>(points, 16, psx::parameters::normal_map(points.normal_map()));
  // k = 16: the graph joins each point to its 16 nearest. Smaller k splits sparse parts into more
  // components (each still oriented); larger k bridges folds and thin parts more often.
  const auto report = psx::orient_normals<CGAL::Parallel_tag>(points, 16, psx::parameters::normal_map(points.normal_map()));
  std::cout << report.number_of_components << " components, " << report.unoriented_points.size()
            << " normals left unoriented\n";
  //! [use]
  if(argc == 1) { // the generated shapes: count the normals pointing outward
    std::size_t outward = 0;
    const Vector centers[3] = {Vector(0, 0, 0), Vector(3, 0, 0), Vector(0, 3, 0)};
    std::size_t i = 0;
    for(auto it = points.begin(); it != points.end(); ++it, ++i) {
      const Vector from_center = points.point(*it) - CGAL::ORIGIN - centers[i < 5000 ? 0 : i < 7000 ? 1 : 2];
      // On the torus the outward normal points away from the tube's center circle.
      const Vector radial = i < 7000 ? from_center
                                     : from_center - Vector(from_center.x(), from_center.y(), 0) /
                                                       std::sqrt(from_center.x() * from_center.x() + from_center.y() * from_center.y());
      outward += points.normal(*it) * radial > 0.;
    }
    std::cout << outward << " of " << points.size() << " normals point outward\n";
    if(report.number_of_components != 3 || outward != points.size())
      return 1;
  }
  return 0;
}
