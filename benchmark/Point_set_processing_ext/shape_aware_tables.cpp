// Study: thesis Tables B.1-B.4 re-made. For each model and each sigmoid (a, b), the minimum,
// maximum, average (1.15)/(1.16) and standard deviation of min_k E_i^dim and min_k E_i^lambda,
// k in {6..20}, printed beside the thesis's Table B.2 for CGAL's fandisk (the thesis's model).
//
//   shape_aware_tables --data DIR [--models fandisk,kitten,bunny,octahedron] [--out DIR]
//
// Normals: for meshes, "mesh" = plain mean of the incident face normals (the thesis's choice)
// and "pca" = PCA (k = 16) + MST orientation through the package; for point files with normals,
// "input" and "pca". Writes shape_aware_tables.md and shape_aware_tables.csv to --out.
#include <CGAL/Point_set_processing_ext/estimate_pca_normals.h>
#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/shape_aware_neighborhoods.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mst_orient_normals.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
constexpr double inf = std::numeric_limits<double>::infinity();

namespace {

const double as[] = {0., 0.25, 0.5, 0.75, 0.9};
const double bs[] = {1., 2., 4., inf};

// Table B.2 (fandisk, 6,475 vertices): average and standard deviation per (a, b), E^dim then
// E^lambda, rows a = 0, 0.25, 0.5, 0.75, 0.9 and columns b = 1, 2, 4, inf.
const double thesis_b2_dim_avg[5][4] = {{0.3464, 0.3548, 0.3549, 0.3549}, {0.338, 0.3523, 0.3548, 0.3548},
                                        {0.3263, 0.3254, 0.3267, 0.3455}, {0.3113, 0.3284, 0.3266, 0.3248},
                                        {0.2776, 0.2787, 0.2827, 0.2869}};
const double thesis_b2_dim_sd[5][4] = {{0.2177, 0.2262, 0.2262, 0.2262}, {0.2135, 0.2237, 0.2262, 0.2262},
                                       {0.205, 0.2138, 0.2145, 0.222}, {0.1744, 0.2079, 0.2112, 0.2131},
                                       {0.138, 0.1392, 0.1451, 0.1509}};
const double thesis_b2_lambda_avg[5][4] = {{0.6503, 0.6527, 0.6527, 0.6527}, {0.648, 0.6518, 0.6527, 0.6527},
                                           {0.6436, 0.6448, 0.6451, 0.6498}, {0.6334, 0.6421, 0.6435, 0.6441},
                                           {0.5875, 0.5909, 0.5932, 0.5962}};
const double thesis_b2_lambda_sd[5][4] = {{0.0698, 0.0747, 0.0747, 0.0747}, {0.0659, 0.0729, 0.0747, 0.0747},
                                          {0.0604, 0.0631, 0.0634, 0.0705}, {0.0489, 0.0602, 0.0618, 0.0625},
                                          {0.1021, 0.0981, 0.0959, 0.0929}};

struct Model
{
  std::string name, file;
  std::vector<Point> points;
  std::map<std::string, std::vector<Vector>> normals; // by source
};

bool load(Model& model)
{
  std::vector<Point> points;
  CGAL::Surface_mesh<Point> mesh;
  if(CGAL::IO::read_polygon_mesh(model.file, mesh) && mesh.number_of_faces() > 0) {
    const std::vector<Vector> mean_normals = psx::compute_mean_face_normals_at_vertices(mesh);
    std::vector<Vector> normals;
    std::size_t i = 0;
    for(auto v : mesh.vertices()) {
      if(mean_normals[i] != CGAL::NULL_VECTOR) { // isolated vertices are not part of the surface
        points.push_back(mesh.point(v));
        normals.push_back(mean_normals[i]);
      }
      ++i;
    }
    model.normals["mesh"] = normals;
  } else {
    CGAL::Point_set_3<Point> set;
    if(!CGAL::IO::read_point_set(model.file, set) || set.empty())
      return false;
    std::vector<Vector> normals;
    for(auto it = set.begin(); it != set.end(); ++it) {
      points.push_back(set.point(*it));
      if(set.has_normal_map())
        normals.push_back(set.normal(*it));
    }
    if(!normals.empty())
      model.normals["input"] = normals;
  }
  model.points = points;
  // PCA + MST through the package, the pipeline's normals.
  CGAL::Point_set_3<Point> set;
  set.add_normal_map();
  for(const Point& p : points)
    set.insert(p);
  psx::estimate_pca_normals<CGAL::Parallel_tag>(set, 16, psx::parameters::normal_map(set.normal_map()));
  std::vector<std::size_t> order(set.size()); // mst_orient_normals reorders: keep indices
  auto index = set.add_property_map<std::size_t>("index", 0).first;
  std::size_t i = 0;
  for(auto it = set.begin(); it != set.end(); ++it)
    index[*it] = i++;
  CGAL::mst_orient_normals(set, 16, CGAL::parameters::point_map(set.point_map()).normal_map(set.normal_map()));
  std::vector<Vector> pca(points.size());
  for(auto it = set.begin(); it != set.end(); ++it)
    pca[index[*it]] = set.normal(*it);
  model.normals["pca"] = pca;
  return true;
}

std::string b_name(double b) { return std::isinf(b) ? "inf" : std::to_string(int(b)); }

} // namespace

int main(int argc, char** argv)
{
  std::string data, out = ".", models_arg = "fandisk,kitten,bunny,octahedron";
  for(int i = 1; i + 1 < argc; i += 2) {
    if(!std::strcmp(argv[i], "--data"))
      data = argv[i + 1];
    else if(!std::strcmp(argv[i], "--out"))
      out = argv[i + 1];
    else if(!std::strcmp(argv[i], "--models"))
      models_arg = argv[i + 1];
  }
  if(data.empty()) {
    std::cerr << "usage: shape_aware_tables --data DIR [--models a,b] [--out DIR]\n";
    return 2;
  }
  const std::map<std::string, std::string> files{{"fandisk", "meshes/fandisk.off"},
                                                 {"kitten", "points_3/kitten.off"},
                                                 {"bunny", "meshes/bunny00.off"},
                                                 {"octahedron", "meshes/octahedron.off"}};
  std::filesystem::create_directories(out);
  std::ofstream csv(std::filesystem::path(out) / "shape_aware_tables.csv");
  csv << "model,normals,a,b,failed,e_dim_min,e_dim_max,e_dim_avg,e_dim_sd,e_lambda_min,e_lambda_max,e_lambda_avg,e_lambda_sd\n";
  std::ostringstream md;
  md << std::fixed << std::setprecision(4);

  std::stringstream list(models_arg);
  std::string name;
  while(std::getline(list, name, ',')) {
    if(!files.count(name)) {
      std::cerr << "unknown model " << name << "\n";
      return 2;
    }
    Model model{name, data + "/" + files.at(name), {}, {}};
    if(!load(model)) {
      std::cerr << "cannot read " << model.file << "\n";
      return 1;
    }
    const psx::Kd_tree_search<Kernel> search(model.points, 10, psx::Point_layout::spatial_order, CGAL::Parallel_tag());
    for(const auto& [source, normals] : model.normals) {
      md << "\n### " << name << " (" << model.points.size() << " points), normals: " << source << "\n\n";
      const bool compare = name == "fandisk" && source == "mesh";
      if(compare)
        md << "Thesis Table B.2 in brackets. Each cell: min / max / **average** / s.d.\n\n";
      md << "| measure | a \\ b | 1 | 2 | 4 | inf |\n|---|---|---|---|---|---|\n";
      std::ostringstream dim_rows, lambda_rows;
      dim_rows << std::fixed << std::setprecision(4);
      lambda_rows << std::fixed << std::setprecision(4);
      for(int ai = 0; ai < 5; ++ai) {
        dim_rows << "| E_dim | " << as[ai];
        lambda_rows << "| E_lambda | " << as[ai];
        for(int bi = 0; bi < 4; ++bi) {
          const auto sizes = psx::select_shape_aware_neighborhood_sizes<CGAL::Parallel_tag>(
            search, normals, psx::parameters::sigmoid_a(as[ai]).sigmoid_b(bs[bi]));
          const auto d = sizes.e_dim_statistics(), l = sizes.e_lambda_statistics();
          csv << name << "," << source << "," << as[ai] << "," << b_name(bs[bi]) << "," << sizes.failed_points.size()
              << "," << d.min << "," << d.max << "," << d.mean << "," << d.standard_deviation << "," << l.min << ","
              << l.max << "," << l.mean << "," << l.standard_deviation << "\n";
          if(!sizes.failed_points.empty()) { // the thesis's "n.a.": some point failed for every k
            dim_rows << " | n.a. (" << sizes.failed_points.size() << " failed)";
            lambda_rows << " | n.a. (" << sizes.failed_points.size() << " failed)";
            continue;
          }
          dim_rows << " | " << d.min << " / " << d.max << " / **" << d.mean << "** / " << d.standard_deviation;
          lambda_rows << " | " << l.min << " / " << l.max << " / **" << l.mean << "** / " << l.standard_deviation;
          if(compare) {
            dim_rows << " [" << thesis_b2_dim_avg[ai][bi] << ", " << thesis_b2_dim_sd[ai][bi] << "]";
            lambda_rows << " [" << thesis_b2_lambda_avg[ai][bi] << ", " << thesis_b2_lambda_sd[ai][bi] << "]";
          }
        }
        dim_rows << " |\n";
        lambda_rows << " |\n";
      }
      md << dim_rows.str() << lambda_rows.str();
      if(compare)
        md << "\n(Table B.2 of the thesis.)\n";
    }
  }
  std::ofstream(std::filesystem::path(out) / "shape_aware_tables.md") << md.str();
  std::cout << md.str();
  return 0;
}
