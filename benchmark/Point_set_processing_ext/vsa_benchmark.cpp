// Speed of point-set VSA (thesis §5.2) against CGAL's mesh VSA (Surface_mesh_approximation),
// side by side in one process, on the same surface with the same number of proxies and floods.
//
//   vsa_benchmark [--data DIR] [--subdivisions S] [--proxies M] [--iterations I] [--json]
//
// Input: CGAL's bunny00 from DIR/meshes, refined by S steps of sqrt(3) subdivision (default 3:
// 1.02M vertices, 2.04M faces). CGAL's mesh VSA runs on the faces (random seeding of M proxies,
// default 200, then I iterations, default 30, of flood and fit, L21 metric); ours runs on the
// vertices with the mean face normals at them (k = 10 nearest neighbors, M random seeds, κ
// infinite so that the count stays M, exactly I floods). Ours is timed from the points: the
// k-d tree, the neighbor queries and the graph are inside the timing; CGAL's from the mesh (its
// face normals and areas are inside). Ours runs on 1 and 2 threads (TBB: the neighborhoods and
// the graph are parallel, the flood is sequential); CGAL's mesh VSA has no parallel path, so
// both ratios are against its one-thread time. Best of 2, the contenders taking turns.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_shape_approximation.h>

#include <tbb/global_control.h>

#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Point_set = CGAL::Point_set_3<Point>;

namespace {

struct Run
{
  std::size_t proxies = 0, floods = 0;
  double energy = 0.;
};

template <typename ConcurrencyTag>
Run ours(const Point_set& points, std::size_t proxies, std::size_t iterations)
{
  // Exactly `iterations` floods, as CGAL's run(iterations) does, whether or not the partition
  // settles earlier: the stopping rule of vsa_segment_point_set() would make the counts differ.
  const std::vector<Point> positions(points.points().begin(), points.points().end());
  const std::vector<Vector> normals(points.normals().begin(), points.normals().end());
  const psx::Kd_tree_search<Kernel> search(positions, psx::defaults::bucket_size, psx::Point_layout::spatial_order, ConcurrencyTag());
  const psx::Neighborhoods neighborhoods =
    psx::compute_neighborhoods<ConcurrencyTag>(search, psx::Neighborhood::k_nearest(psx::defaults::vsa_k));
  // The thesis's L^{2,1} metric, the one CGAL's mesh VSA below uses.
  psx::Point_set_shape_approximation::Options options;
  options.metric = psx::Vsa_metric::normal;
  psx::Point_set_shape_approximation approximation(positions, normals, neighborhoods, {}, options);
  approximation.initialize_random_seeds(proxies, 2026);
  for(std::size_t i = 0; i < iterations; ++i) {
    if(i > 0)
      approximation.reseed();
    approximation.flood();
    approximation.update_proxies();
  }
  return {approximation.proxies().size(), iterations, approximation.energy()};
}

Run cgal_mesh_vsa(const Mesh& mesh, std::size_t proxies, std::size_t iterations)
{
  using Metric = CGAL::Surface_mesh_approximation::L21_metric_plane_proxy<Mesh>;
  using Approximation = CGAL::Variational_shape_approximation<Mesh, Mesh::Property_map<Mesh::Vertex_index, Point>, Metric>;
  const Metric metric(mesh, get(CGAL::vertex_point, mesh));
  Approximation approximation(mesh, get(CGAL::vertex_point, mesh), metric);
  approximation.initialize_seeds(CGAL::parameters::seeding_method(CGAL::Surface_mesh_approximation::RANDOM)
                                   .max_number_of_proxies(proxies));
  approximation.run(iterations);
  return {approximation.number_of_proxies(), iterations, double(approximation.compute_total_error())};
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "data";
  std::size_t subdivisions = 3, proxies = 200, iterations = 30;
  bool json = false;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--json")
      json = true;
    else if(a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if(a == "--subdivisions" && i + 1 < argc)
      subdivisions = std::stoul(argv[++i]);
    else if(a == "--proxies" && i + 1 < argc)
      proxies = std::stoul(argv[++i]);
    else if(a == "--iterations" && i + 1 < argc)
      iterations = std::stoul(argv[++i]);
    else {
      std::cerr << "usage: vsa_benchmark [--data DIR] [--subdivisions S] [--proxies M] [--iterations I] [--json]\n";
      return 2;
    }
  }
  Mesh mesh;
  const std::string path = data + "/meshes/bunny00.off";
  if(!PMP::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "vsa_benchmark: cannot read " << path << "\n";
    return 3;
  }
  PMP::triangulate_faces(mesh);
  CGAL::Subdivision_method_3::Sqrt3_subdivision(mesh, CGAL::parameters::number_of_iterations(int(subdivisions)));
  const auto vertex_normals = psx::compute_mean_face_normals_at_vertices(mesh);
  Point_set points(true);
  std::size_t v = 0;
  for(auto vertex : mesh.vertices())
    points.insert(mesh.point(vertex), vertex_normals[v++]);

  const int repeats = 2;
  std::map<std::string, double> t;
  std::map<std::string, Run> runs;
  const std::vector<std::function<void()>> contenders{
    [&] { runs["cgal"] = cgal_mesh_vsa(mesh, proxies, iterations); },
    [&] {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      runs["ours1"] = ours<CGAL::Sequential_tag>(points, proxies, iterations);
    },
    [&] {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      runs["ours2"] = ours<CGAL::Parallel_tag>(points, proxies, iterations);
    }};
  const std::vector<double> best = psx_benchmark::best_seconds_taking_turns(contenders, repeats);
  t["cgal"] = best[0];
  t["ours1"] = best[1];
  t["ours2"] = best[2];

  if(json) {
    std::cout << std::setprecision(4) << "{\"vertices\": " << mesh.number_of_vertices() << ", \"faces\": "
              << mesh.number_of_faces() << ", \"proxies\": " << proxies << ", \"iterations\": " << iterations
              << ", \"vs_cgal_mesh_vsa_1_thread\": " << t["ours1"] / t["cgal"]
              << ", \"vs_cgal_mesh_vsa_2_threads\": " << t["ours2"] / t["cgal"]
              << ", \"two_thread_speedup\": " << t["ours1"] / t["ours2"] << "}\n";
    return 0;
  }
  std::cout << "vsa_benchmark: bunny00 after " << subdivisions << " sqrt(3) subdivisions, " << mesh.number_of_vertices()
            << " vertices, " << mesh.number_of_faces() << " faces; " << proxies << " proxies, " << iterations
            << " floods; best of " << repeats << "; CGAL " << CGAL_VERSION_STR << "\n\n"
            << "| contender | threads | seconds | per flood | ours / CGAL | proxies | energy |\n"
            << "|---|---|---|---|---|---|---|\n";
  const std::vector<std::pair<std::string, std::string>> rows{
    {"cgal", "CGAL mesh VSA on the faces (L21)"}, {"ours1", "ours on the vertices (k = 10)"}, {"ours2", "ours on the vertices (k = 10)"}};
  for(const auto& [key, title] : rows)
    std::cout << "| " << title << " | " << (key == "ours2" ? 2 : 1) << " | " << std::setprecision(4) << t[key] << " | "
              << t[key] / double(iterations) << " | " << t[key] / t["cgal"] << " | " << runs[key].proxies << " | "
              << runs[key].energy << " |\n";
  std::cout << "\nThe energies are not comparable: CGAL's is area-weighted over faces, ours a sum over vertices. "
               "Floor: ours within 2x of CGAL's mesh VSA. Two-thread speed-up "
            << std::setprecision(3) << t["ours1"] / t["ours2"] << "\n";
  return 0;
}
