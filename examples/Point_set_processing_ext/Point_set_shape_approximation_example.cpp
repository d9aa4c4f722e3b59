// Segments a sampled dodecahedron into flat proxies (thesis §5.2) with the free function and κ,
// rebuilds the polyhedron from them (§5.3), runs the segmentation step by step with the class,
// as for CGAL's mesh VSA, rebuilds a U prism, whose caps are not star-shaped, with both
// face orderings, and with PolyFit where the thesis's surface folds, and segments a synthetic
// scan of a building against its true planes.
#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_scans.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/vsa_estimate_parameters.h>
#include <CGAL/Point_set_processing_ext/vsa_segmentation_from_labels.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_3.h>

#include <iostream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3>;

int main()
{
  const auto solid = psx::generate_regular_polyhedron(psx::Regular_polyhedron::dodecahedron, 0.05, 1);
  Point_set points;
  points.add_normal_map();
  for(std::size_t i = 0; i < solid.size(); ++i)
    if(solid.labels[i] == psx::Feature_label::face)
      points.insert(solid.points[i], solid.normals[i]);
  //! [use]
  auto proxy = points.add_property_map<std::size_t>("proxy", 0).first;

  // One random seed; split and merge with the defaults (the plane metric, κ = 0.5) find the
  // faces. Points no proxy fits would get the proxy -1 (converted to the map's type).
  const psx::Vsa_segmentation result = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    points, psx::parameters::normal_map(points.normal_map()).random_seed(42).vsa_proxy_map(proxy));
  std::cout << result.proxies.size() << " proxies after " << result.floods << " floods ("
            << psx::to_string(result.stop) << "), energy "
            << result.energy << ", " << result.adjacency.size() << " neighboring pairs\n";

  // The polygonal surface from the proxies, with exact constructions (§5.3).
  const psx::Vsa_reconstruction mesh = psx::vsa_reconstruct_surface(points, result);
  //! [use]
  std::cout << "reconstruction: " << mesh.polygon_mesh.number_of_faces() << " faces, "
            << mesh.polygon_mesh.number_of_vertices() << " vertices, " << (mesh.closed ? "closed" : "open") << ", "
            << (mesh.self_intersecting ? "self-intersecting" : "no self-intersection") << "\n";

  // The same by steps: 12 seeds, no split or merge, a few rounds.
  std::vector<Kernel::Point_3> positions(points.points().begin(), points.points().end());
  std::vector<Kernel::Vector_3> normals(points.normals().begin(), points.normals().end());
  const psx::Kd_tree_search<Kernel> search(positions);
  // The class reads the lists' indices only: no need to keep their squared distances.
  const psx::Neighborhoods graph = psx::compute_neighborhoods<CGAL::Sequential_tag>(
    search, psx::Neighborhood::k_nearest(10), {}, psx::Neighbor_distances::dropped);
  psx::Point_set_shape_approximation vsa(positions, normals, graph);
  vsa.initialize_random_seeds(12, 7);
  for(int round = 0; round < 5; ++round) {
    vsa.flood();
    vsa.update_proxies();
    std::cout << "round " << round << ": energy " << vsa.energy() << "\n";
    vsa.reseed();
  }

  // A U prism: faces along the region boundary rebuild it; the thesis's angular order does not.
  const auto prism = psx::generate_prism({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, 1., 0.05);
  Point_set u;
  u.add_normal_map();
  for(std::size_t i = 0; i < prism.size(); ++i)
    if(prism.labels[i] == psx::Feature_label::face)
      u.insert(prism.points[i], prism.normals[i]);
  // The thesis's metric: one proxy per face. (The plane metric gives the two walls y = 3 on
  // either side of the notch one proxy, since they are one plane; Algorithm 4 wants a region
  // per face, and the automatic reconstruction would build PolyFit's model from that.)
  const psx::Vsa_segmentation u_segments = psx::vsa_segment_point_set<CGAL::Sequential_tag>(
    u, psx::parameters::normal_map(u.normal_map())
         .vsa_metric(psx::Vsa_metric::normal)
         .vsa_kappa_measure(psx::Vsa_kappa_measure::mean)
         .vsa_kappa(0.1));
  bool u_ok = true;
  for(const auto ordering : {psx::Vsa_face_ordering::boundary_chain, psx::Vsa_face_ordering::angle_around_center}) {
    const psx::Vsa_reconstruction r =
      psx::vsa_reconstruct_surface(u, u_segments, psx::parameters::vsa_face_ordering(ordering).vsa_reconstruction(
                                                     psx::Vsa_reconstruction_method::thesis));
    const bool good = r.closed && !r.self_intersecting;
    std::cout << "U prism, " << (ordering == psx::Vsa_face_ordering::boundary_chain ? "boundary chain" : "angle order")
              << ": " << r.polygon_mesh.number_of_faces() << " faces, " << (good ? "closed and simple" : "broken") << "\n";
    u_ok = u_ok && good == (ordering == psx::Vsa_face_ordering::boundary_chain);
  }
  // automatic (the default) keeps Algorithm 4's surface when it is closed, manifold and free of
  // self-intersections, else builds PolyFit's: with the angle order the U's folded caps make it
  // fall back to PolyFit, which needs a mixed-integer solver compiled in.
  const psx::Vsa_reconstruction fallback = psx::vsa_reconstruct_surface(
    u, u_segments, psx::parameters::vsa_face_ordering(psx::Vsa_face_ordering::angle_around_center));
  std::cout << "U prism, angle order, automatic: " << psx::to_string(fallback.method) << ", "
            << fallback.polygon_mesh.number_of_faces() << " faces, "
            << (fallback.usable() ? "closed and simple" : fallback.failure) << "\n";
  const bool has_solver = psx::is_available(psx::Mip_solver::cbc) || psx::is_available(psx::Mip_solver::glpk);
  const bool fallback_ok = !has_solver || (fallback.usable() && fallback.method == psx::Vsa_reconstruction_method::polyfit);

  // A scan-like input: an L-shaped building with noise, a 3:1 density, 3 % clutter and no
  // normals. PCA normals (of either sign), the defaults, and the segmentation against the
  // true planes by the adjusted Rand index; the clutter mostly stays unassigned.
  const auto scan = psx::generate_l_building_scan();
  Point_set building;
  building.add_normal_map();
  for(const auto& p : scan.points)
    building.insert(p);
  psx::estimate_pca_normals<CGAL::Sequential_tag>(building, 16, psx::parameters::normal_map(building.normal_map()));
  const psx::Vsa_segmentation planes =
    psx::vsa_segment_point_set<CGAL::Sequential_tag>(building, psx::parameters::normal_map(building.normal_map()));
  std::vector<long> found(planes.labels.begin(), planes.labels.end());
  for(long& label : found)
    if(label == long(psx::Vsa_segmentation::unassigned))
      label = -1;
  const double agreement = psx::adjusted_rand_index(found, scan.plane);
  std::cout << "L-shaped building scan: " << planes.proxies.size() << " proxies for its " << scan.planes.size()
            << " planes (" << psx::to_string(planes.stop) << "), " << planes.unassigned_points
            << " points unassigned, adjusted Rand index " << agreement << "\n";
  // The true planes as a segmentation of their own, for a model to compare ours with (the
  // adjusted Rand index compares partitions; PolyFit on these planes is the reference model).
  const psx::Vsa_segmentation truth = psx::vsa_segmentation_from_labels<CGAL::Sequential_tag>(
    building, scan.plane, psx::parameters::normal_map(building.normal_map()));
  std::cout << "  its true planes: " << truth.proxies.size() << " proxies, " << truth.adjacency.size()
            << " neighboring pairs, " << truth.unassigned_points << " clutter points\n";
  // κ and τ from the data (psx vsa --auto): 3 % clutter is too little to keep points unassigned.
  const psx::Vsa_parameter_estimate estimate =
    psx::estimate_vsa_parameters<CGAL::Sequential_tag>(building, psx::parameters::normal_map(building.normal_map()));
  std::cout << "  estimated: " << estimate.clutter_share * 100. << " % clutter-like points, kappa " << estimate.kappa
            << ", outlier threshold " << estimate.outlier_threshold << "\n";
  const bool scan_ok = estimate.kappa >= psx::defaults::vsa_kappa && planes.proxies.size() >= scan.planes.size() && planes.proxies.size() <= scan.planes.size() + 2 &&
                       agreement >= 0.9 && truth.proxies.size() == scan.planes.size() && truth.adjacency.size() == 18;
  return result.proxies.size() == 12 && mesh.closed && mesh.polygon_mesh.number_of_vertices() == 20 && u_ok &&
             fallback_ok && scan_ok
           ? 0
           : 1;
}
