// Studies of the denoising chapter (thesis ch. 8), printed beside the thesis's numbers.
//
//   nvt_studies [--data DIR] [--out DIR] [--peers DIR] [--study table8.1|raw|convergence|sphere|all] [--model NAME]
//
// table8.1: Table 8.1 on the thesis's models, each a mesh whose vertices are the points:
//   - cube: the package's grid cube, 21 points per edge, two opposite sides coarser (1,842
//     vertices, the thesis's had 1,906); connectivity from the advancing front on the clean grid;
//   - fandisk: CGAL's fandisk split 1-to-4 once (25,894 vertices, exactly the thesis's count);
//   - octahedron: CGAL's octahedron split 1-to-4 six times (16,386 vertices; the thesis's had
//     40,242).
//   Noise: Gaussian along the clean vertex normals, σ = 0.3 ℓ_a (ℓ_a: mean distance to the 6
//   nearest neighbors), seeded. Every method gets the noisy points and the vertex normals of the
//   noisy mesh (mean face normals), the thesis's input. Methods: ours with the thesis's
//   (τ, ρ, I) for the model, ours with the automatic τ, with the automatic τ and ρ, ours with the
//   sigmoid votes of §1.5.1
//   (a = ρ, b = 1), CGAL's bilateral_smooth_point_set (k = 16, sharpness 25°, 3 passes),
//   jet_smooth_point_set (k = 24), WLOP (CGAL defaults, as many points as the input), our MLS
//   projection (automatic radius, degree 2) and, when `scripts/run_mls_peers OUT` has left
//   `<model>_rimls.ply` / `<model>_apss.ply` in --peers, MeshLab's RIMLS and APSS.
//   Columns:
//   - MAD (8.20) as the thesis computes it: the clean mesh's vertex normals against the denoised
//     model's, which are the mean face normals of the denoised positions on the input's
//     connectivity (the same for every method that keeps the points and their order);
//   - MAD of the method's own output normals (ours: the filtered normals) against the same
//     reference, and against the exact face normal (the reference face nearest to the clean
//     point; at edges and corners one of the incident faces, whichever the AABB tree finds);
//   - D_v (8.19) on the advancing-front reconstruction of the output, relative to the bounding
//     box diagonal, x 10^-3 as in the thesis's table;
//   - mean and RMS distance to the clean surface relative to the diagonal, and the run time.
// raw: the models of Table 8.1 with the same noisy points but without normals, as a scan comes.
//   Methods: the noisy points with PCA normals (k 16, MST-oriented: the start of every method
//   that needs normals) and with our robust normals; ours with the thesis's (τ, ρ, I) from the
//   PCA normals and its stage 2 (`Nvt_features::covariance`, `Nvt_initial_normals::pca`); ours
//   with the defaults (robust initial normals, tangent-plane features, τ 0.3, ρ 0.95, 20
//   iterations), and with the defaults but the thesis's I; CGAL's bilateral smoothing and jet smoothing as in Table 8.1, bilateral from
//   the PCA normals; MeshLab's RIMLS and APSS from the same PCA normals (Table 8.1's
//   parameters) when `scripts/run_mls_peers OUT table8_1` has run on `<model>_raw_input.ply`.
//   The reference's sharp edges are its edges of dihedral angle above 30 degrees, its corners
//   the vertices on three of them or more; "near" is a clean point within 2 ℓ_a of a sharp
//   edge. Columns: the share of near points whose output normal is within 10 degrees of the
//   normal of a reference face through the clean point (the nearer one where several are);
//   the mean distance to the clean surface of the near points and of all points, relative to
//   the noisy input's; the mean angle of the normals of the other points against their face
//   normals (also relative to the PCA normals'); the share of the reference's corners whose
//   nearest output point is within 0.75 ℓ_a; MAD (8.20) of the mesh vertex normals and D_v as
//   in Table 8.1. Methods without normals of their own (jet smoothing) are judged by the PCA
//   normals (k 16) of their output. Then the same methods on two scans with known planes (the
//   synthetic L-shaped building and CGAL's building.ply with its segment_index), judged
//   against the planes. `cube_raw_edges.csv` holds the cube's points with their
//   normals' error for the start, bilateral smoothing and ours, for scripts/plot_nvt_studies.py.
// convergence: Figure 8.9a, MAD over the iterations on the cube (σ = 0.13 ℓ_a), ours against
//   MeshLab's RIMLS applied as many times (scripts/run_rimls_passes).
// sphere: Figure 8.7 (E_v of the denoised unit sphere for four noise levels in random
//   directions), Figure 8.9b (E_v over the iterations) and Figure 8.6 (the effect of ν), as CSV
//   for scripts/plot_nvt_studies.py.
#include "benchmark_support.h"

#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/neighborhoods.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/estimate_robust_normals.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/synthetic_scans.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/linear_least_squares_fitting_3.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Point_set = CGAL::Point_set_3<Point>;
using Mesh = CGAL::Surface_mesh<Point>;
using Triangles = std::vector<std::vector<std::size_t>>;

namespace {

struct Thesis_parameters
{
  double tau, rho;
  long iterations;
};

struct Model
{
  std::string name;
  Mesh reference;                  // the clean surface
  std::vector<Point> clean;        // the clean vertices
  Triangles triangles;             // their connectivity
  std::vector<Point> noisy;        // the input
  std::vector<Vector> noisy_normals, clean_normals, face_normals;
  Thesis_parameters thesis;
  double spacing = 0.;             // ℓ_a
  double diagonal = 0.;            // of the reference's bounding box
};

// The mean face normals at the vertices of `points` with the connectivity `triangles`.
std::vector<Vector> vertex_normals(const std::vector<Point>& points, const Triangles& triangles)
{
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
  return psx::compute_mean_face_normals_at_vertices(mesh);
}

// Splits every triangle into four at its edge midpoints: the surface stays the same.
void split_one_to_four(std::vector<Point>& points, Triangles& triangles)
{
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint;
  const auto middle = [&](std::size_t a, std::size_t b) {
    const auto key = std::minmax(a, b);
    auto it = midpoint.find(key);
    if(it != midpoint.end())
      return it->second;
    points.push_back(CGAL::midpoint(points[a], points[b]));
    return midpoint[key] = points.size() - 1;
  };
  Triangles split;
  for(const auto& t : triangles) {
    const std::size_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
    split.push_back({t[0], ab, ca});
    split.push_back({ab, t[1], bc});
    split.push_back({ca, bc, t[2]});
    split.push_back({ab, bc, ca});
  }
  triangles.swap(split);
}

std::optional<Mesh> read_mesh(const std::string& path)
{
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(path, mesh))
    return std::nullopt;
  PMP::triangulate_faces(mesh);
  return mesh;
}

void mesh_to_soup(const Mesh& mesh, std::vector<Point>& points, Triangles& triangles)
{
  for(auto v : mesh.vertices())
    points.push_back(mesh.point(v));
  for(auto f : mesh.faces()) {
    std::vector<std::size_t> t;
    for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t.push_back(std::size_t(v.idx()));
    triangles.push_back(t);
  }
}

// Noise along the clean vertex normals, σ = sigma_in_spacing ℓ_a; the noisy mesh's normals.
void add_noise(Model& m, double sigma_in_spacing, unsigned seed)
{
  m.clean_normals = vertex_normals(m.clean, m.triangles);
  // The advancing front may orient the cube inward: outward normals point away from the centroid.
  Vector centroid(0., 0., 0.);
  for(const Point& p : m.clean)
    centroid = centroid + (p - CGAL::ORIGIN) / double(m.clean.size());
  double outward = 0.;
  for(std::size_t i = 0; i < m.clean.size(); ++i)
    outward += m.clean_normals[i] * (m.clean[i] - CGAL::ORIGIN - centroid);
  if(outward < 0.) {
    for(auto& t : m.triangles)
      std::swap(t[1], t[2]);
    m.clean_normals = vertex_normals(m.clean, m.triangles);
  }
  const psx::Kd_tree_search<Kernel> search(m.clean);
  m.spacing = psx::compute_mean_spacing<CGAL::Parallel_tag>(search, 6);
  m.diagonal = psx::distances_to_surface(m.clean, m.reference).reference_diagonal;
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss(0., sigma_in_spacing * m.spacing);
  m.noisy.clear();
  for(std::size_t i = 0; i < m.clean.size(); ++i)
    m.noisy.push_back(m.clean[i] + gauss(random) * m.clean_normals[i]);
  m.noisy_normals = vertex_normals(m.noisy, m.triangles);
  // The exact normal: of the reference face nearest to the clean point.
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces(m.reference).first, faces(m.reference).second,
                                                              m.reference);
  m.face_normals.clear();
  for(const Point& p : m.clean) {
    const auto nearest = tree.closest_point_and_primitive(p);
    m.face_normals.push_back(PMP::compute_face_normal(nearest.second, m.reference));
  }
}

Mesh cube_mesh()
{
  Mesh mesh;
  CGAL::make_hexahedron(Point(-0.5, -0.5, -0.5), Point(0.5, -0.5, -0.5), Point(0.5, 0.5, -0.5), Point(-0.5, 0.5, -0.5),
                        Point(-0.5, 0.5, 0.5), Point(-0.5, -0.5, 0.5), Point(0.5, -0.5, 0.5), Point(0.5, 0.5, 0.5), mesh);
  PMP::triangulate_faces(mesh);
  return mesh;
}

// The thesis's cube (Fig. 8.10): a grid, two opposite sides coarser, as a mesh.
Model cube_model(const std::string& name)
{
  Model cube;
  cube.name = name;
  cube.reference = cube_mesh();
  cube.clean = psx::generate_cube(21, 1., true).points;
  for(const auto& t : psx::advancing_front_triangles(cube.clean))
    cube.triangles.push_back({t[0], t[1], t[2]});
  cube.thesis = {0.3, 0.95, 150};
  return cube;
}

std::vector<Model> table_models(const std::string& data)
{
  std::vector<Model> models;
  models.push_back(cube_model("cube"));
  if(auto fandisk = read_mesh(data + "/meshes/fandisk.off")) {
    Model m;
    m.name = "fandisk";
    m.reference = *fandisk;
    mesh_to_soup(*fandisk, m.clean, m.triangles);
    split_one_to_four(m.clean, m.triangles);
    m.thesis = {0.3, 0.9, 150};
    models.push_back(std::move(m));
  } else
    std::cerr << "nvt_studies: no fandisk under " << data << "/meshes: skipped\n";
  if(auto octahedron = read_mesh(data + "/meshes/octahedron.off")) {
    Model m;
    m.name = "octahedron";
    m.reference = *octahedron;
    mesh_to_soup(*octahedron, m.clean, m.triangles);
    for(int round = 0; round < 6; ++round)
      split_one_to_four(m.clean, m.triangles);
    m.thesis = {0.25, 0.9, 80};
    models.push_back(std::move(m));
  } else
    std::cerr << "nvt_studies: no octahedron under " << data << "/meshes: skipped\n";
  unsigned seed = 81;
  for(Model& m : models)
    add_noise(m, 0.3, seed++);
  return models;
}

Point_set with_normals(const std::vector<Point>& points, const std::vector<Vector>& normals)
{
  Point_set set;
  set.add_normal_map();
  for(std::size_t i = 0; i < points.size(); ++i)
    set.insert(points[i], normals[i]);
  return set;
}

struct Result
{
  std::string method;
  std::vector<Point> points;
  std::vector<Vector> normals; // the method's own, empty if none
  double seconds = 0.;
  bool keeps_order = true;     // output point i is input point i moved (not so for WLOP)
};

template <typename Run>
Result timed(const std::string& method, Run run)
{
  const auto start = std::chrono::steady_clock::now();
  Result r = run();
  r.method = method;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// Ours with the model's I; τ given, or automatic when `tau` is empty; ρ the model's, or
// `rho`, or automatic with `automatic_rho`.
Result ours(const Model& m, std::optional<double> tau, bool sigmoid, double* chosen_tau = nullptr,
            std::optional<double> rho = std::nullopt, bool automatic_rho = false, double* chosen_rho = nullptr)
{
  Point_set set = with_normals(m.noisy, m.noisy_normals);
  // The thesis's stage 2 (8.8)-(8.10): these studies reproduce its tables and figures.
  const auto np = psx::parameters::normal_map(set.normal_map())
                    .number_of_iterations(m.thesis.iterations)
                    .shape_aware(sigmoid)
                    .nvt_features(psx::Nvt_features::covariance);
  const auto run = [&](auto with_rho) {
    return tau ? psx::nvt_denoise_point_set<CGAL::Parallel_tag>(set, with_rho.nvt_tau(*tau))
               : psx::nvt_denoise_point_set<CGAL::Parallel_tag>(set, with_rho.nvt_automatic_tau(true));
  };
  const psx::Nvt_denoising_summary summary =
    automatic_rho ? run(np.nvt_automatic_rho(true)) : run(np.nvt_rho(rho ? *rho : m.thesis.rho));
  if(chosen_tau)
    *chosen_tau = summary.tau;
  if(chosen_rho)
    *chosen_rho = summary.rho;
  Result r;
  r.points.assign(set.points().begin(), set.points().end());
  r.normals.assign(set.normals().begin(), set.normals().end());
  return r;
}

Result bilateral(const std::vector<Point>& input, const std::vector<Vector>& normals)
{
  std::vector<std::pair<Point, Vector>> points;
  for(std::size_t i = 0; i < input.size(); ++i)
    points.emplace_back(input[i], normals[i]);
  for(int pass = 0; pass < 3; ++pass)
    CGAL::bilateral_smooth_point_set<CGAL::Parallel_tag>(
      points, 16,
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point, Vector>>())
        .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point, Vector>>())
        .sharpness_angle(25.));
  Result r;
  for(const auto& [p, n] : points) {
    r.points.push_back(p);
    r.normals.push_back(n);
  }
  return r;
}

Result jet(const std::vector<Point>& input)
{
  Result r;
  r.points = input;
  CGAL::jet_smooth_point_set<CGAL::Parallel_tag>(r.points, 24);
  return r;
}

Result wlop(const Model& m)
{
  Result r;
  std::vector<Point> input = m.noisy;
  CGAL::wlop_simplify_and_regularize_point_set<CGAL::Parallel_tag>(input, std::back_inserter(r.points),
                                                                   CGAL::parameters::select_percentage(100.));
  r.keeps_order = false; // a new sample: no vertex to compare normals with
  return r;
}

Result mls(const Model& m)
{
  Point_set set = with_normals(m.noisy, m.noisy_normals);
  auto projected = set.add_property_map<Vector>("projected", Vector(0., 0., 0.)).first;
  psx::mls_project_point_set<CGAL::Parallel_tag>(
    set, psx::parameters::normal_map(set.normal_map()).mls_projected_normal_map(projected).degree_fitting(2));
  Result r;
  r.points.assign(set.points().begin(), set.points().end());
  for(auto it = set.begin(); it != set.end(); ++it)
    r.normals.push_back(projected[*it]);
  return r;
}

// MeshLab's ASCII PLY of points and normals, read line by line: a point its projection failed on
// is written as "nan", which CGAL's reader refuses (APSS does so on a clutter point of the
// synthetic scan).
std::optional<Result> peer_with_nans(const std::filesystem::path& path)
{
  std::ifstream in(path);
  std::string line;
  std::size_t count = 0;
  bool ascii = false;
  while(std::getline(in, line) && line != "end_header") {
    ascii = ascii || line.rfind("format ascii", 0) == 0;
    if(line.rfind("element vertex ", 0) == 0)
      count = std::stoul(line.substr(15));
  }
  if(!ascii)
    return std::nullopt;
  Result r;
  for(std::size_t i = 0; i < count && std::getline(in, line); ++i) {
    const char* c = line.c_str();
    char* end = nullptr;
    double v[6];
    for(double& x : v) {
      x = std::strtod(c, &end);
      c = end;
    }
    r.points.emplace_back(v[0], v[1], v[2]);
    r.normals.emplace_back(v[3], v[4], v[5]);
  }
  if(r.points.size() != count)
    return std::nullopt;
  return r;
}

std::optional<Result> peer(const std::filesystem::path& path)
{
  Point_set set;
  if(!std::filesystem::exists(path))
    return std::nullopt;
  if(!CGAL::IO::read_point_set(path.string(), set))
    return peer_with_nans(path);
  Result r;
  r.points.assign(set.points().begin(), set.points().end());
  if(set.has_normal_map())
    r.normals.assign(set.normals().begin(), set.normals().end());
  return r;
}

// Table 8.1 of the thesis: MAD (degrees) and D_v x 10^-3, by model and method.
struct Thesis_row
{
  const char* model;
  const char* method;
  double mad, d_v;
};
const Thesis_row thesis_table_8_1[] = {
  {"cube", "APSS [GG07]", 5.56, 3.24},        {"cube", "RIMLS [OGG09]", 4.62, 5.41},
  {"cube", "ours (0.3, 0.95, 150)", 2.85, 1.65}, {"fandisk", "APSS [GG07]", 3.72, 1.7},
  {"fandisk", "RIMLS [OGG09]", 6.6, 1.81},    {"fandisk", "ours (0.3, 0.9, 150)", 4.4, 1.39},
  {"octahedron", "APSS [GG07]", 3.35, 0.27},  {"octahedron", "RIMLS [OGG09]", 4.31, 0.39},
  {"octahedron", "ours (0.25, 0.9, 80)", 1.11, 0.19}};

std::string format(double value, int precision = 3)
{
  std::ostringstream s;
  s << std::setprecision(precision) << value;
  return s.str();
}

void table_8_1(const std::vector<Model>& models, const std::filesystem::path& out,
               const std::optional<std::string>& peers, std::ostream& md)
{
  md << "## Table 8.1: quantitative comparison\n\n"
     << "σ = 0.3 ℓ_a along the normals; every method gets the noisy mesh's vertex normals. MAD: "
        "degrees against the clean mesh's vertex normals, of the denoised model's mesh vertex normals (input "
        "connectivity) and of the method's own normals; MAD face: own normals against the exact face normals. "
        "D_v, mean and RMS relative to the bounding-box diagonal. See the head of nvt_studies.cpp for every "
        "setting.\n\n"
     << "| model | method | MAD | MAD own | MAD face | D_v x 1e-3 | mean x 1e-3 | RMS x 1e-3 | seconds |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for(const Model& m : models) {
    Point_set input = with_normals(m.noisy, m.noisy_normals);
    CGAL::IO::write_point_set((out / (m.name + "_input.ply")).string(), input, CGAL::parameters::stream_precision(17));
    std::cerr << "nvt_studies: " << m.name << ", " << m.noisy.size() << " points, l_a = " << m.spacing << "\n";
    std::vector<Result> results;
    results.push_back({"noisy input", m.noisy, m.noisy_normals, 0.});
    const std::string params =
      "(" + format(m.thesis.tau) + ", " + format(m.thesis.rho) + ", " + std::to_string(m.thesis.iterations) + ")";
    results.push_back(timed("ours " + params, [&] { return ours(m, m.thesis.tau, false); }));
    double automatic_tau = 0.;
    results.push_back(timed("ours, automatic tau", [&] { return ours(m, std::nullopt, false, &automatic_tau); }));
    results.back().method += " (" + format(automatic_tau) + ")";
    double automatic_rho = 0.;
    results.push_back(timed("ours, automatic tau and rho",
                            [&] { return ours(m, std::nullopt, false, &automatic_tau, std::nullopt, true, &automatic_rho); }));
    results.back().method += " (" + format(automatic_tau) + ", " + format(automatic_rho) + ")";
    results.push_back(timed("ours, sigmoid a = rho, b = 1", [&] { return ours(m, m.thesis.tau, true); }));
    results.push_back(timed("CGAL bilateral (k 16, 3 passes)", [&] { return bilateral(m.noisy, m.noisy_normals); }));
    results.push_back(timed("CGAL jet smoothing (k 24)", [&] { return jet(m.noisy); }));
    results.push_back(timed("CGAL WLOP", [&] { return wlop(m); }));
    results.push_back(timed("our MLS (automatic r)", [&] { return mls(m); }));
    if(peers)
      for(const std::string name : {"apss", "rimls"})
        if(auto r = peer(std::filesystem::path(*peers) / (m.name + "_" + name + ".ply"))) {
          r->method = name == "apss" ? "APSS (MeshLab)" : "RIMLS (MeshLab)";
          results.push_back(std::move(*r));
        }
    const double diagonal = m.diagonal;
    // Before/after renderings: the noisy input and our result, colored by the distance to the
    // clean surface (relative to the diagonal), for scripts/plot_point_values.py.
    const psx::internal::Face_tree<Mesh> surface(m.reference);
    for(std::size_t k : {std::size_t(0), std::size_t(1)}) {
      std::ofstream xyz(out / (m.name + (k == 0 ? "_noisy" : "_denoised") + ".xyz"));
      xyz << "# x y z distance_to_surface\n" << std::setprecision(9);
      for(const Point& p : results[k].points)
        xyz << p.x() << " " << p.y() << " " << p.z() << " " << surface.distance(p) / diagonal << "\n";
    }
    for(const Result& r : results) {
      const bool same_points = r.keeps_order && r.points.size() == m.clean.size();
      const std::string mad =
        same_points ? format(psx::mean_angular_deviation(vertex_normals(r.points, m.triangles), m.clean_normals)) : "-";
      const bool own = same_points && r.normals.size() == m.clean.size();
      const std::string mad_own = own ? format(psx::mean_angular_deviation(r.normals, m.clean_normals)) : "-";
      const std::string mad_face = own ? format(psx::mean_angular_deviation(r.normals, m.face_normals)) : "-";
      const auto triangles = psx::advancing_front_triangles(r.points);
      const double d_v = psx::vertex_distance_error(r.points, triangles, m.reference) / diagonal;
      const psx::Distance_statistics d = psx::distances_to_surface(r.points, m.reference);
      md << "| " << m.name << " | " << r.method << " | " << mad << " | " << mad_own << " | " << mad_face << " | "
         << format(1e3 * d_v) << " | " << format(1e3 * d.relative_mean()) << " | " << format(1e3 * d.relative_rms())
         << " | " << (r.seconds > 0. ? format(r.seconds, 2) : "-") << " |\n";
    }
    for(const Thesis_row& row : thesis_table_8_1)
      if(m.name == row.model)
        md << "| " << m.name << " | thesis: " << row.method << " | " << row.mad << " | | | " << row.d_v << " | | | |\n";
  }
  md << "\n";
}

// Where the reference is sharp: its edges of dihedral angle above 30 degrees, and its corners.
struct Sharp_features
{
  std::vector<Kernel::Segment_3> edges;
  std::vector<Point> corners; // vertices on three sharp edges or more
};

Sharp_features sharp_features(const Mesh& reference)
{
  Mesh mesh = reference;
  auto is_sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(mesh, 30., is_sharp);
  Sharp_features f;
  std::vector<int> degree(mesh.number_of_vertices(), 0);
  for(auto e : mesh.edges())
    if(is_sharp[e]) {
      const auto a = mesh.vertex(e, 0), b = mesh.vertex(e, 1);
      f.edges.emplace_back(mesh.point(a), mesh.point(b));
      ++degree[a.idx()];
      ++degree[b.idx()];
    }
  for(auto v : mesh.vertices())
    if(degree[v.idx()] >= 3)
      f.corners.push_back(mesh.point(v));
  return f;
}

// The unoriented angle, in degrees, between two vectors (180 for a zero one).
double unoriented_angle(const Vector& a, const Vector& b)
{
  const double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
  if(!(la > 0.) || !(lb > 0.))
    return 180.;
  return std::acos(std::min(1., std::abs(a * b) / (la * lb))) * 180. / M_PI;
}

// What the raw-points study measures a result against.
struct Raw_truth
{
  std::vector<std::vector<Vector>> normals_through; // of the true faces through each clean point; none: not judged
  std::vector<char> near;                           // within 2 ℓ_a of a sharp edge
  std::vector<Point> corners;
  std::function<double(std::size_t, const Point&)> distance; // of point i's output to the true surface
  double near_noise = 0., all_noise = 0.;           // the noisy input's summed distances (judged points)
};

// Sums the noisy input's distances, once `distance`, `near` and `normals_through` are set.
void add_noise_distances(Raw_truth& t, const std::vector<Point>& noisy)
{
  for(std::size_t i = 0; i < noisy.size(); ++i)
    if(!t.normals_through[i].empty()) {
      const double d = t.distance(i, noisy[i]);
      t.all_noise += d;
      if(t.near[i])
        t.near_noise += d;
    }
}

// The truth of a model of Table 8.1: its reference mesh.
Raw_truth raw_truth(const Model& m)
{
  Raw_truth t;
  const Sharp_features sharp = sharp_features(m.reference);
  t.corners = sharp.corners;
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> tree(faces(m.reference).first, faces(m.reference).second,
                                                              m.reference);
  const double on = 1e-7 * m.diagonal; // the clean points are the reference's vertices or on its faces
  for(std::size_t i = 0; i < m.clean.size(); ++i) {
    const Point& p = m.clean[i];
    const Kernel::Iso_cuboid_3 box(p.x() - on, p.y() - on, p.z() - on, p.x() + on, p.y() + on, p.z() + on);
    std::vector<Mesh::Face_index> through;
    tree.all_intersected_primitives(box, std::back_inserter(through));
    std::vector<Vector> normals;
    for(auto f : through)
      normals.push_back(PMP::compute_face_normal(f, m.reference));
    t.normals_through.push_back(normals);
    bool near = false;
    for(const auto& e : sharp.edges)
      near = near || CGAL::squared_distance(p, e) <= 4. * m.spacing * m.spacing;
    t.near.push_back(near);
  }
  const auto surface = std::make_shared<psx::internal::Face_tree<Mesh>>(m.reference);
  t.distance = [surface](std::size_t, const Point& p) { return surface->distance(p); };
  add_noise_distances(t, m.noisy);
  return t;
}

// The truth of a scan whose points carry the index of their plane (-1: clutter, not judged):
// near is a labelled point within 2 ℓ_a of a point of another plane.
Raw_truth plane_truth(const std::vector<Point>& noisy, const std::vector<int>& plane,
                      const std::vector<std::pair<Vector, double>>& planes, const std::vector<Point>& corners,
                      double spacing)
{
  Raw_truth t;
  t.corners = corners;
  const psx::Kd_tree_search<Kernel> search(noisy);
  const psx::Neighborhoods neighborhoods =
    psx::compute_neighborhoods<CGAL::Parallel_tag>(search, psx::Neighborhood::radius(2. * spacing));
  for(std::size_t i = 0; i < noisy.size(); ++i) {
    bool near = false;
    if(plane[i] >= 0) {
      t.normals_through.push_back({planes[std::size_t(plane[i])].first});
      for(std::uint32_t j : neighborhoods.neighbors(i))
        near = near || (plane[j] >= 0 && plane[j] != plane[i]);
    } else
      t.normals_through.emplace_back();
    t.near.push_back(near);
  }
  t.distance = [plane, planes](std::size_t i, const Point& p) {
    const auto& [n, d] = planes[std::size_t(plane[i])];
    return std::abs(n * (p - CGAL::ORIGIN) - d);
  };
  add_noise_distances(t, noisy);
  return t;
}

// The angle of a normal to the nearest normal of the true faces through clean point i.
double angle_to_faces(const Raw_truth& t, std::size_t i, const Vector& normal)
{
  double best = 180.;
  for(const Vector& n : t.normals_through[i])
    best = std::min(best, unoriented_angle(normal, n));
  return best;
}

struct Raw_figures
{
  double near_within_10 = 0., near_distance = 0., all_distance = 0., far_angle = 0., corners_within = 0.;
};

Raw_figures raw_figures(const Raw_truth& t, double spacing, const std::vector<Point>& points,
                        const std::vector<Vector>& normals)
{
  Raw_figures f;
  std::size_t nb_near = 0, nb_far = 0;
  double near_distance = 0., all_distance = 0.;
  for(std::size_t i = 0; i < points.size(); ++i) {
    if(t.normals_through[i].empty())
      continue;
    const double d = t.distance(i, points[i]);
    all_distance += d;
    if(t.near[i]) {
      ++nb_near;
      near_distance += d;
      f.near_within_10 += angle_to_faces(t, i, normals[i]) <= 10.;
    } else {
      ++nb_far;
      f.far_angle += angle_to_faces(t, i, normals[i]);
    }
  }
  f.near_within_10 /= double(std::max<std::size_t>(nb_near, 1));
  f.near_distance = near_distance / t.near_noise;
  f.all_distance = all_distance / t.all_noise;
  f.far_angle /= double(std::max<std::size_t>(nb_far, 1));
  for(const Point& c : t.corners) {
    double nearest = HUGE_VAL;
    for(const Point& p : points)
      nearest = std::min(nearest, CGAL::squared_distance(c, p));
    f.corners_within += std::sqrt(nearest) <= 0.75 * spacing;
  }
  f.corners_within /= double(std::max<std::size_t>(t.corners.size(), 1));
  return f;
}

// Ours from the raw points: `start` as the initial normals (what the function estimates itself
// without a normal map, given here to read the filtered normals back).
template <typename NamedParameters>
Result ours_from(const std::vector<Point>& noisy, const std::vector<Vector>& start, const NamedParameters& np)
{
  Point_set set = with_normals(noisy, start);
  psx::nvt_denoise_point_set<CGAL::Parallel_tag>(set, np.normal_map(set.normal_map()));
  Result r;
  r.points.assign(set.points().begin(), set.points().end());
  r.normals.assign(set.normals().begin(), set.normals().end());
  return r;
}

// Every method of the raw-points study on `noisy`, each with normals (jet smoothing: PCA normals
// of its output). Writes `<name>_raw_input.ply` (the points with their PCA normals) for MeshLab,
// whose results are read from `<name>_raw_<peer>.ply` in `peers`.
std::vector<Result> raw_results(const std::string& name, const std::vector<Point>& noisy, const Thesis_parameters& thesis,
                                const std::filesystem::path& out, const std::optional<std::string>& peers)
{
  const auto start_from = [&](auto estimate) {
    Result r;
    r.points = noisy;
    r.normals = estimate(noisy, psx::defaults::pca_k);
    return r;
  };
  std::vector<Result> results;
  results.push_back(timed("noisy input, PCA normals (k 16)", [&] {
    return start_from([](const auto& points, unsigned int k) { return psx::internal::oriented_pca_normals(points, k); });
  }));
  results.push_back(timed("noisy input, robust normals (k 16)", [&] {
    return start_from([](const auto& points, unsigned int k) { return psx::internal::oriented_robust_normals(points, k); });
  }));
  // Copies: `results` grows below.
  const std::vector<Vector> pca = results[0].normals, robust = results[1].normals;
  const double pca_seconds = results[0].seconds, robust_seconds = results[1].seconds;
  Point_set raw_input = with_normals(noisy, pca);
  CGAL::IO::write_point_set((out / (name + "_raw_input.ply")).string(), raw_input, CGAL::parameters::stream_precision(17));

  const std::string params =
    "(" + format(thesis.tau) + ", " + format(thesis.rho) + ", " + std::to_string(thesis.iterations) + ")";
  results.push_back(timed("ours " + params + ", PCA start, stage 2 (8.8)", [&] {
    return ours_from(noisy, pca,
                     psx::parameters::number_of_iterations(thesis.iterations)
                       .nvt_tau(thesis.tau)
                       .nvt_rho(thesis.rho)
                       .nvt_features(psx::Nvt_features::covariance));
  }));
  results.back().seconds += pca_seconds;
  results.push_back(timed("ours, defaults (robust start, tangent planes)",
                          [&] { return ours_from(noisy, robust, psx::parameters::default_values()); }));
  results.back().seconds += robust_seconds;
  if(thesis.iterations != long(psx::defaults::nvt_iterations)) {
    results.push_back(timed("ours, defaults with I = " + std::to_string(thesis.iterations), [&] {
      return ours_from(noisy, robust, psx::parameters::number_of_iterations(thesis.iterations));
    }));
    results.back().seconds += robust_seconds;
  }
  results.push_back(timed("CGAL bilateral (PCA start, k 16, 3 passes)", [&] { return bilateral(noisy, pca); }));
  results.back().seconds += pca_seconds;
  results.push_back(timed("CGAL jet smoothing (k 24)", [&] { return jet(noisy); }));
  if(peers)
    for(const std::string peer_name : {"apss", "rimls"})
      if(auto r = peer(std::filesystem::path(*peers) / (name + "_raw_" + peer_name + ".ply"))) {
        r->method = (peer_name == "apss" ? "APSS" : "RIMLS") + std::string(" (MeshLab, PCA start)");
        results.push_back(std::move(*r));
      }
  for(Result& r : results)
    if(r.keeps_order && r.points.size() == noisy.size() && r.normals.size() != r.points.size()) {
      r.normals = psx::internal::oriented_pca_normals(r.points, psx::defaults::pca_k);
      r.method += " [PCA normals of the output]";
    }
  return results;
}

// One row per result; MAD (8.20) and D_v where there is a reference mesh.
void raw_rows(const std::string& name, const std::vector<Result>& results, const Raw_truth& truth, double spacing,
              const Model* model, std::ostream& md)
{
  double pca_far_angle = 0.;
  for(const Result& r : results) {
    if(!r.keeps_order || r.points.size() != truth.near.size())
      continue;
    const Raw_figures f = raw_figures(truth, spacing, r.points, r.normals);
    if(&r == &results.front())
      pca_far_angle = f.far_angle;
    std::string mad = "-", d_v = "-";
    if(model) {
      mad = format(psx::mean_angular_deviation(vertex_normals(r.points, model->triangles), model->clean_normals));
      d_v = format(1e3 * psx::vertex_distance_error(r.points, psx::advancing_front_triangles(r.points), model->reference) /
                   model->diagonal);
    }
    md << "| " << name << " | " << r.method << " | " << format(f.near_within_10, 2) << " | " << format(f.near_distance, 2)
       << "x | " << format(f.all_distance, 2) << "x | " << format(f.far_angle) << " / "
       << format(f.far_angle / pca_far_angle, 2) << "x | " << (truth.corners.empty() ? "-" : format(f.corners_within, 2))
       << " | " << mad << " | " << d_v << " | " << (r.seconds > 0. ? format(r.seconds, 2) : "-") << " |\n";
  }
}

const char* const raw_table_head =
  "| model | method | near: within 10° | near distance | all distance | far angle (° / x PCA) | corners | MAD | "
  "D_v x 1e-3 | seconds |\n|---|---|---|---|---|---|---|---|---|---|\n";

void raw_points_table(const std::vector<Model>& models, const std::filesystem::path& out,
                      const std::optional<std::string>& peers, std::ostream& md)
{
  md << "## Raw points: no input normals\n\n"
     << "The noisy points of Table 8.1 without their mesh normals. Near: within 2 ℓ_a of a sharp edge of the "
        "reference (dihedral angle above 30°). Within 10°: near points whose normal is within 10° of a face through "
        "the clean point. Distances: mean distance to the clean surface relative to the noisy input's. Far angle: "
        "mean angle of the other points' normals to their face (° and relative to PCA's). Corners: share within "
        "0.75 ℓ_a of an output point. The issue's floors for the default: within 10° >= 0.75, near <= 0.6x, all "
        "<= 0.5x, far angle <= 0.7x PCA's, corners >= 0.9, each better than CGAL bilateral. See the head of "
        "nvt_studies.cpp for every setting.\n\n"
     << raw_table_head;
  std::ofstream edges(out / "cube_raw_edges.csv");
  edges << "method,x,y,z,normal_error\n" << std::setprecision(7);
  for(const Model& m : models) {
    const Raw_truth truth = raw_truth(m);
    std::cerr << "nvt_studies: raw " << m.name << ", " << std::count(truth.near.begin(), truth.near.end(), 1)
              << " points near a sharp edge, " << truth.corners.size() << " corners\n";
    const std::vector<Result> results = raw_results(m.name, m.noisy, m.thesis, out, peers);
    raw_rows(m.name, results, truth, m.spacing, &m, md);
    if(m.name == "cube")
      for(const Result& r : results) {
        const std::string tag = &r == &results[0]                       ? "start"
                                : r.method.rfind("ours, defaults (", 0) == 0 ? "ours"
                                : r.method.rfind("CGAL bilateral", 0) == 0   ? "bilateral"
                                                                             : "";
        if(!tag.empty())
          for(std::size_t i = 0; i < r.points.size(); ++i)
            edges << tag << "," << r.points[i].x() << "," << r.points[i].y() << "," << r.points[i].z() << ","
                  << angle_to_faces(truth, i, r.normals[i]) << "\n";
      }
  }
  md << "\n";
}

// The same methods on two scans with known planes: the package's synthetic L-shaped building and
// CGAL's scanned building (its `segment_index`, planes fitted to their points).
void raw_scans_table(const std::string& data, const std::string& only, const std::filesystem::path& out,
                     const std::optional<std::string>& peers, std::ostream& md)
{
  const bool with_l_building = only.empty() || only == "l_building", with_building = only.empty() || only == "building";
  if(!with_l_building && !with_building)
    return;
  md << "## Raw scans with known planes\n\n"
     << "l_building: `generate_l_building_scan(0.1, 0.3, 3, 0.03, 5)` (8 planes, 12 corners, density 3:1, noise 0.3 "
        "spacings, 3 % clutter); building: CGAL's data/points_3/building.ply, its `segment_index` planes fitted by "
        "least squares to their points (no corners given). Points of no plane are not judged. Near: a labelled "
        "point within 2 ℓ_a of a point of another plane. Distances: to the point's plane. Columns as above; ours "
        "(τ, ρ, I) is the thesis's stage 2 from PCA normals with the defaults' parameters.\n\n"
     << raw_table_head;
  const Thesis_parameters parameters{psx::defaults::nvt_tau, psx::defaults::nvt_rho, long(psx::defaults::nvt_iterations)};
  if(with_l_building) {
    const auto scan = psx::generate_l_building_scan(0.1, 0.3, 3., 0.03, 5);
    const double spacing = psx::compute_mean_spacing<CGAL::Parallel_tag>(psx::Kd_tree_search<Kernel>(scan.points), 6);
    const Raw_truth truth = plane_truth(scan.points, scan.plane, scan.planes, scan.corners, spacing);
    raw_rows("l_building", raw_results("l_building", scan.points, parameters, out, peers), truth, spacing, nullptr, md);
  }
  if(with_building) {
    Point_set building;
    if(CGAL::IO::read_point_set(data + "/points_3/building.ply", building) &&
       building.property_map<int>("segment_index").second) {
      const auto index = building.property_map<int>("segment_index").first;
      std::vector<Point> points(building.points().begin(), building.points().end());
      std::vector<int> plane;
      int nb_planes = 0;
      for(auto it = building.begin(); it != building.end(); ++it) {
        plane.push_back(index[*it]);
        nb_planes = std::max(nb_planes, index[*it] + 1);
      }
      std::vector<std::pair<Vector, double>> planes;
      for(int k = 0; k < nb_planes; ++k) {
        std::vector<Point> members;
        for(std::size_t i = 0; i < points.size(); ++i)
          if(plane[i] == k)
            members.push_back(points[i]);
        if(members.size() < 3) { // no plane to judge against: its points are not judged
          std::replace(plane.begin(), plane.end(), k, -1);
          planes.emplace_back(Vector(0., 0., 1.), 0.);
          continue;
        }
        Kernel::Plane_3 fit;
        CGAL::linear_least_squares_fitting_3(members.begin(), members.end(), fit, CGAL::Dimension_tag<0>());
        Vector n = fit.orthogonal_vector();
        n = n / std::sqrt(n.squared_length());
        planes.emplace_back(n, n * (fit.point() - CGAL::ORIGIN));
      }
      const double spacing = psx::compute_mean_spacing<CGAL::Parallel_tag>(psx::Kd_tree_search<Kernel>(points), 6);
      const Raw_truth truth = plane_truth(points, plane, planes, {}, spacing);
      raw_rows("building", raw_results("building", points, parameters, out, peers), truth, spacing, nullptr, md);
    } else
      std::cerr << "nvt_studies: no building.ply with segment_index under " << data << "/points_3: skipped\n";
  }
  md << "\n";
}

// How close the automatic τ comes to the best τ of a sweep (the thesis's hand tuning), by MAD.
void tau_sweep(const std::vector<Model>& models, std::ostream& md)
{
  md << "## The automatic τ against a sweep (MAD of the mesh vertex normals, degrees; ρ and I as in Table 8.1)\n\n"
     << "| model | τ = 0.02 | 0.05 | 0.1 | 0.2 | 0.3 | 0.4 | automatic τ | its MAD | best of the sweep |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Model& m : models) {
    md << "| " << m.name;
    double best = HUGE_VAL;
    for(double tau : {0.02, 0.05, 0.1, 0.2, 0.3, 0.4}) {
      const double mad =
        psx::mean_angular_deviation(vertex_normals(ours(m, tau, false).points, m.triangles), m.clean_normals);
      best = std::min(best, mad);
      md << " | " << format(mad);
    }
    double chosen = 0.;
    const double mad =
      psx::mean_angular_deviation(vertex_normals(ours(m, std::nullopt, false, &chosen).points, m.triangles), m.clean_normals);
    md << " | " << format(chosen) << " | " << format(mad) << " | " << format(best) << " |\n";
  }
  md << "\n## ρ against MAD (mesh vertex normals, degrees; automatic τ, I as in Table 8.1)\n\n"
     << "| model | median angle of neighbor normals (°) | ρ = 0.8 | 0.85 | 0.9 | 0.95 | 0.975 | 0.99 | the thesis's ρ "
        "| automatic ρ | its MAD |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Model& m : models) {
    // The input normals' spread within ε = 2 ℓ_a, the statistic an automatic ρ would start from.
    const psx::Kd_tree_search<Kernel> search(m.noisy);
    const psx::Neighborhoods neighborhoods =
      psx::compute_neighborhoods<CGAL::Parallel_tag>(search, psx::Neighborhood::radius(2. * m.spacing));
    std::vector<double> angles;
    for(std::size_t i = 0; i < m.noisy.size(); ++i)
      for(std::uint32_t j : neighborhoods.neighbors(i))
        angles.push_back(psx::angular_deviations(std::vector<Vector>{m.noisy_normals[i]},
                                                 std::vector<Vector>{m.noisy_normals[j]})[0]);
    std::nth_element(angles.begin(), angles.begin() + std::ptrdiff_t(angles.size() / 2), angles.end());
    md << "| " << m.name << " | " << format(angles[angles.size() / 2]);
    for(double rho : {0.8, 0.85, 0.9, 0.95, 0.975, 0.99})
      md << " | "
         << format(psx::mean_angular_deviation(vertex_normals(ours(m, std::nullopt, false, nullptr, rho).points, m.triangles),
                                               m.clean_normals));
    double chosen = 0.;
    const double mad = psx::mean_angular_deviation(
      vertex_normals(ours(m, std::nullopt, false, nullptr, std::nullopt, true, &chosen).points, m.triangles), m.clean_normals);
    md << " | " << m.thesis.rho << " | " << format(chosen) << " | " << format(mad) << " |\n";
  }
  md << "\n";
}

// Figure 8.9a: MAD over the iterations on the cube (σ = 0.13 ℓ_a), ours against RIMLS passes.
void convergence_figure(const std::filesystem::path& out, const std::optional<std::string>& peers, std::ostream& md)
{
  Model m = cube_model("cube_convergence");
  add_noise(m, 0.13, 913);
  Point_set input = with_normals(m.noisy, m.noisy_normals);
  CGAL::IO::write_point_set((out / (m.name + "_input.ply")).string(), input, CGAL::parameters::stream_precision(17));
  md << "## Figure 8.9a: MAD over the iterations (cube, σ = 0.13 ℓ_a)\n\n"
     << "Ours: (0.3, 0.95, I). RIMLS: MeshLab's filter with Table 8.1's parameters applied I times in a row "
        "(scripts/run_rimls_passes). MAD of the mesh vertex normals, degrees; noisy input "
     << format(psx::mean_angular_deviation(m.noisy_normals, m.clean_normals)) << ".\n\n"
     << "| iterations | ours | RIMLS |\n|---|---|---|\n";
  std::ofstream csv(out / "figure_8_9a.csv");
  csv << "iterations,ours,rimls\n";
  for(long iterations : {1L, 2L, 5L, 10L, 20L, 50L, 100L, 150L}) {
    m.thesis.iterations = iterations;
    const double ours_mad =
      psx::mean_angular_deviation(vertex_normals(ours(m, 0.3, false).points, m.triangles), m.clean_normals);
    std::string rimls = "", rimls_md = "-";
    if(peers)
      if(auto r = peer(std::filesystem::path(*peers) / (m.name + "_rimls_passes_" + std::to_string(iterations) + ".ply")))
        if(r->points.size() == m.clean.size()) {
          rimls = format(psx::mean_angular_deviation(vertex_normals(r->points, m.triangles), m.clean_normals));
          rimls_md = rimls;
        }
    md << "| " << iterations << " | " << format(ours_mad) << " | " << rimls_md << " |\n";
    csv << iterations << "," << ours_mad << "," << rimls << "\n";
  }
  md << "\n";
}

// Figures 8.6, 8.7 and 8.9b on a unit sphere with noise in random directions.
void sphere_figures(const std::filesystem::path& out, std::ostream& md)
{
  const auto sphere = psx::generate_sphere(10000, 1., 5);
  const psx::Kd_tree_search<Kernel> search(sphere.points);
  const double spacing = psx::compute_mean_spacing<CGAL::Parallel_tag>(search, 6);
  const auto noisy_sphere = [&](double sigma, unsigned seed) {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> gauss(0., sigma * spacing);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    std::vector<Point> points;
    for(const Point& p : sphere.points) {
      Vector d;
      do
        d = Vector(uniform(random), uniform(random), uniform(random));
      while(d.squared_length() > 1. || d.squared_length() < 1e-6);
      points.push_back(p + gauss(random) * d / std::sqrt(d.squared_length()));
    }
    return points;
  };
  const auto denoise = [&](const std::vector<Point>& points, auto np) {
    Point_set set;
    for(const Point& p : points)
      set.insert(p);
    // The thesis's set-up (PCA initial normals, stage 2 of (8.8)-(8.10)), as in Figs. 8.6-8.9.
    psx::nvt_denoise_point_set<CGAL::Parallel_tag>(
      set, np.nvt_features(psx::Nvt_features::covariance).nvt_initial_normals(psx::Nvt_initial_normals::pca));
    return std::vector<Point>(set.points().begin(), set.points().end());
  };
  const Point center(0., 0., 0.);
  md << "## Figure 8.7: shrinkage E_v (8.18) of the unit sphere (10,000 points, noise in random directions)\n\n"
     << "Defaults (τ 0.3, ρ 0.95, 20 iterations, ν = 2ε). The thesis: 0.984, 0.983, 0.982, 0.9811.\n\n"
     << "| σ / ℓ_a | E_v noisy | E_v denoised | RMS to the sphere noisy | denoised |\n|---|---|---|---|---|\n";
  std::ofstream fig87(out / "figure_8_7.csv");
  fig87 << "sigma,e_v_noisy,e_v_denoised\n";
  for(double sigma : {0.13, 0.25, 0.35, 0.5}) {
    const auto noisy = noisy_sphere(sigma, 7);
    const auto result = denoise(noisy, psx::parameters::number_of_iterations(psx::defaults::nvt_iterations));
    const double before = psx::sphere_shrinkage_measure(noisy, center), after = psx::sphere_shrinkage_measure(result, center);
    md << "| " << sigma << " | " << format(before, 5) << " | " << format(after, 5) << " | " << format(psx_benchmark::rms_to_unit_sphere(noisy))
       << " | " << format(psx_benchmark::rms_to_unit_sphere(result)) << " |\n";
    fig87 << sigma << "," << before << "," << after << "\n";
  }
  md << "\n## Figure 8.9b: E_v over the iterations (σ = 0.25 ℓ_a)\n\n| iterations | E_v |\n|---|---|\n";
  std::ofstream fig89(out / "figure_8_9b.csv");
  fig89 << "iterations,e_v\n";
  const auto noisy = noisy_sphere(0.25, 11);
  for(long iterations : {1L, 5L, 10L, 20L, 50L, 100L, 200L, 400L}) {
    const double e_v = psx::sphere_shrinkage_measure(
      denoise(noisy, psx::parameters::number_of_iterations(iterations)), center);
    md << "| " << iterations << " | " << format(e_v, 5) << " |\n";
    fig89 << iterations << "," << e_v << "\n";
  }
  md << "\n## Figure 8.6: the effect of ν (σ = 0.25 ℓ_a, 100 iterations)\n\n"
     << "The thesis: E_v 0.984 at ν = 2 ℓ_a, 0.981 at ν = ℓ_a (which leaves noise).\n\n"
     << "| ν / ℓ_a | E_v | RMS to the sphere |\n|---|---|---|\n";
  std::ofstream fig86(out / "figure_8_6.csv");
  fig86 << "nu,e_v,rms\n";
  for(double nu : {0.25, 0.5, 1., 2., 4., 8.}) {
    const auto result = denoise(noisy, psx::parameters::number_of_iterations(100).nvt_nu(nu * spacing));
    const double e_v = psx::sphere_shrinkage_measure(result, center), rms = psx_benchmark::rms_to_unit_sphere(result);
    md << "| " << nu << " | " << format(e_v, 5) << " | " << format(rms) << " |\n";
    fig86 << nu << "," << e_v << "," << rms << "\n";
  }
  md << "\nnoisy input: RMS " << format(psx_benchmark::rms_to_unit_sphere(noisy)) << ", E_v " << format(psx::sphere_shrinkage_measure(noisy, center), 5)
     << "\n\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = "build/data", out = "out/studies/nvt", study = "all", only;
  std::optional<std::string> peers;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if(a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if(a == "--peers" && i + 1 < argc)
      peers = argv[++i];
    else if(a == "--study" && i + 1 < argc)
      study = argv[++i];
    else if(a == "--model" && i + 1 < argc)
      only = argv[++i];
    else {
      std::cerr << "usage: nvt_studies [--data DIR] [--out DIR] [--peers DIR] [--study table8.1|raw|convergence|sphere|all] "
                   "[--model cube|fandisk|octahedron|l_building|building]\n";
      return 2;
    }
  }
  std::filesystem::create_directories(out);
  std::ostringstream md;
  md << "# Denoising studies (thesis ch. 8)\n\n";
  if(study == "table8.1" || study == "raw" || study == "all") {
    std::vector<Model> models = table_models(data);
    if(!only.empty())
      models.erase(std::remove_if(models.begin(), models.end(), [&](const Model& m) { return m.name != only; }),
                   models.end());
    if(study != "raw") {
      table_8_1(models, out, peers, md);
      tau_sweep(models, md);
    }
    if(study != "table8.1") {
      raw_points_table(models, out, peers, md);
      raw_scans_table(data, only, out, peers, md);
    }
  }
  if(study == "convergence" || study == "all")
    convergence_figure(out, peers, md);
  if(study == "sphere" || study == "all")
    sphere_figures(out, md);
  std::cout << md.str();
  std::ofstream(std::filesystem::path(out) / "nvt_studies.md") << md.str();
  return 0;
}
