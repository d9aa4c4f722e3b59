// Studies of thesis ch. 6 with the package's directional density weights, each printed beside
// the thesis's numbers.
//
//   density_weight_studies [--runs N] [--seed S] [--data DIR] [--out DIR]
//                          [--study kgons|blue-noise|cylinder|laplacian|curvature|models|all]
//
// - Table 6.1: max |σ - 1| on regular k-gons, k = 3..20, exact and with angular/radial jitter.
// - Figure 6.6: |σ - 1| on Bridson blue-noise samples of a 500 x 500 square (radius 10, 30
//   tries), points in [100, 400]^2; N/5 samples (200 for N = 1,000, as the thesis).
// - Table 6.3: the thinned cylinder of §6.3.2, N experiments (default 1,000), each a fresh
//   probabilistic thinning of the 20 x 100 cylinder; normals by PCA weighted with each σ on the
//   relaxed 12 nearest neighborhoods (6.1), and CGAL's pca/jet estimators (plain 12 nearest);
//   angle errors to the exact normals in degrees, over all points ("including boundary") and
//   without the three lowest and highest circles. Both orientations of σ^RBF are run, which is
//   how the package's default orientation was chosen.
// - Table 6.4: the weighted graph Laplacian on the unit square (22 x 22 grid, 500 uniform,
//   500 Gaussian points), N experiments, points in [0.2, 0.8]^2, with σ_ij and with ω_ij of
//   (6.17)/(6.18) as printed.
// - Curvature accuracy (beyond the thesis): sphere, cylinder and torus with known principal
//   curvatures, uniform and thinned (density growing with x), exact and PCA normals; κ1 and κ2
//   from Taubin's shape operator with ω^Tau and ω^RBF, from the fit of the second fundamental
//   form (both fits) and from CGAL's Monge_via_jet_fitting (degree 2), all on the same relaxed
//   12 nearest neighborhoods.
// - Table 6.2 and Figures 6.7-6.9: range of the maximum principal curvature max{κ1, κ2} = κ1
//   with ω^Tau and ω^RBF on CGAL's fandisk (DIR/meshes/fandisk.off, with --data) and other CGAL
//   models, the cube with two sparse sides, the Gaussian bump and the noisy octahedron; with
//   --out, one "x y z k1_tau k1_rbf" file per model for scripts/plot_curvature_models.py.
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>

#include <CGAL/Point_set_processing_ext/mesh_vertex_normals.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace psx = CGAL::Point_set_processing_ext;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

struct Column
{
  std::string name;
  psx::Density_weight kind;
  psx::Rbf_orientation orientation;
  double thesis_average_including, thesis_average_excluding; // Table 6.3, NaN if absent
};

struct Statistics
{
  double sum = 0., sum_sq = 0., max = -1e300, min = 1e300;
  std::size_t count = 0;
  void add(double e)
  {
    sum += e;
    sum_sq += e * e;
    max = std::max(max, e);
    min = std::min(min, e);
    ++count;
  }
  double mean() const { return sum / double(count); }
  double standard_deviation() const { return std::sqrt(std::max(0., sum_sq / double(count) - mean() * mean())); }
};

const double pi = 3.14159265358979323846;
const std::vector<std::pair<std::string, psx::Density_weight>> sigma_kinds{
  {"Cov", psx::Density_weight::cov}, {"Arc", psx::Density_weight::arc}, {"RBF", psx::Density_weight::rbf}};

// Table 6.1. The thesis's numbers are missing from our copy; on exact k-gons all three weights
// are 1 analytically, so the exact rows show rounding only. Jitter: each vertex's angle moved
// uniformly by up to ±2 % of the spacing 2π/k and its radius by up to ±2 %, 1,000 draws per k.
// σ^Arc and σ^RBF see angles only; σ^RBF barely moves, because neighbors stay near the edge of
// each other's bump support 2π/k, where the bump is flat.
void kgon_study(std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  std::cout << "Table 6.1: max |sigma - 1| on regular k-gons (exact; jittered by 2 % in angle and radius, 1,000 draws)\n\n"
            << "| k | Cov exact | Arc exact | RBF exact | Cov jittered | Arc jittered | RBF jittered |\n"
            << "|---|---|---|---|---|---|---|\n";
  for(std::size_t k = 3; k <= 20; ++k) {
    std::vector<double> exact(3, 0.), jittered(3, 0.);
    for(int draw = 0; draw <= 1000; ++draw) {
      std::vector<std::array<double, 3>> offsets;
      for(std::size_t j = 0; j < k; ++j) {
        const double spacing = 2. * pi / double(k);
        const double angle = spacing * (double(j) + (draw == 0 ? 0. : jitter(rng)));
        const double radius = draw == 0 ? 1. : 1. + jitter(rng);
        offsets.push_back({radius * std::cos(angle), radius * std::sin(angle), 0.});
      }
      for(std::size_t c = 0; c < 3; ++c) {
        const auto sigma = psx::directional_density_weights(offsets, psx::parameters::density_weight(sigma_kinds[c].second));
        for(double w : sigma)
          (draw == 0 ? exact : jittered)[c] = std::max((draw == 0 ? exact : jittered)[c], std::abs(w - 1.));
      }
    }
    std::cout << "| " << k << std::scientific << std::setprecision(1);
    for(double d : exact)
      std::cout << " | " << d;
    for(double d : jittered)
      std::cout << " | " << d;
    std::cout << " |\n" << std::fixed;
  }
  std::cout << "\n";
}

// Figure 6.6.
void blue_noise_study(std::size_t nb_samples, std::uint64_t seed)
{
  std::vector<Statistics> deviation(3);
  double considered = 0.;
  for(std::size_t sample = 0; sample < nb_samples; ++sample) {
    const auto points = psx::poisson_disk_sample_rectangle<Kernel>(500., 500., 10., 30, seed + sample);
    const psx::Kd_tree_search<Kernel> search(points);
    std::vector<bool> inside(points.size());
    for(std::size_t i = 0; i < points.size(); ++i) {
      inside[i] = points[i].x() >= 100. && points[i].x() <= 400. && points[i].y() >= 100. && points[i].y() <= 400.;
      considered += inside[i];
    }
    for(std::size_t c = 0; c < 3; ++c) {
      const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
        search, psx::parameters::density_weight(sigma_kinds[c].second));
      for(std::size_t i = 0; i < points.size(); ++i)
        if(inside[i]) {
          const double* sigma = weights.weights_of(i);
          for(std::size_t j = 0; j < weights.neighborhoods.neighbors(i).size(); ++j)
            deviation[c].add(std::abs(sigma[j] - 1.));
        }
    }
  }
  const double thesis[4][3] = {{0.200, 0.239, 0.258}, {0., 0., 0.}, {1.000, 1.560, 1.026}, {0.092, 0.054, 0.042}};
  std::cout << "Figure 6.6: |sigma - 1| on " << nb_samples << " blue-noise samples (500 x 500, r = 10, 30 tries), "
            << std::fixed << std::setprecision(1) << considered / double(nb_samples)
            << " points in [100, 400]^2 on average (thesis: 567.2); relaxed 12 nearest\n\n"
            << "| | Cov | Arc | RBF | thesis Cov | thesis Arc | thesis RBF |\n|---|---|---|---|---|---|---|\n"
            << std::setprecision(3);
  const char* rows[4] = {"average", "minimum", "maximum", "s.d."};
  for(int r = 0; r < 4; ++r) {
    std::cout << "| " << rows[r];
    for(std::size_t c = 0; c < 3; ++c) {
      const Statistics& d = deviation[c];
      std::cout << " | " << (r == 0 ? d.mean() : r == 1 ? d.min : r == 2 ? d.max : d.standard_deviation());
    }
    for(std::size_t c = 0; c < 3; ++c)
      std::cout << " | " << thesis[r][c];
    std::cout << " |\n";
  }
  std::cout << "\n";
}

// CGAL's estimators on plain k nearest neighborhoods, as users call them.
template <typename Estimate>
std::vector<Kernel::Vector_3> cgal_normals(const std::vector<Kernel::Point_3>& points, Estimate estimate)
{
  std::vector<std::pair<Kernel::Point_3, Kernel::Vector_3>> with_normals;
  for(const auto& p : points)
    with_normals.emplace_back(p, CGAL::NULL_VECTOR);
  estimate(with_normals);
  std::vector<Kernel::Vector_3> normals;
  for(const auto& pn : with_normals)
    normals.push_back(pn.second);
  return normals;
}

// Table 6.3.
void cylinder_study(std::size_t runs, std::uint64_t seed)
{
  const double nan = std::nan("");
  const std::vector<Column> columns{
    {"PCA (uniform)", psx::Density_weight::uniform, psx::Rbf_orientation::reciprocal, 1.225, 0.031},
    {"Cov", psx::Density_weight::cov, psx::Rbf_orientation::reciprocal, 1.455, 0.033},
    {"Arc", psx::Density_weight::arc, psx::Rbf_orientation::reciprocal, 4.125, 0.079},
    {"RBF as printed", psx::Density_weight::rbf, psx::Rbf_orientation::as_printed, 1.206, 0.031},
    {"RBF reciprocal (default)", psx::Density_weight::rbf, psx::Rbf_orientation::reciprocal, nan, nan},
    {"CGAL pca_estimate_normals (12-NN)", psx::Density_weight::uniform, psx::Rbf_orientation::reciprocal, nan, nan},
    {"CGAL jet_estimate_normals (12-NN)", psx::Density_weight::uniform, psx::Rbf_orientation::reciprocal, nan, nan}};
  const std::size_t cgal_pca = 5, cgal_jet = 6;
  std::vector<Statistics> including(columns.size()), excluding(columns.size());
  std::vector<std::size_t> beats_pca(columns.size(), 0);
  double points = 0.;
  const double spacing = 0.1, boundary_band = 2.5 * spacing; // circles 0, 1, 2 and 17, 18, 19
  using Pair_point_map = CGAL::First_of_pair_property_map<std::pair<Kernel::Point_3, Kernel::Vector_3>>;
  using Pair_normal_map = CGAL::Second_of_pair_property_map<std::pair<Kernel::Point_3, Kernel::Vector_3>>;
  const auto pair_maps = CGAL::parameters::point_map(Pair_point_map()).normal_map(Pair_normal_map());

  for(std::size_t run = 0; run < runs; ++run) {
    const auto cylinder = psx::thin_along_x(psx::generate_cylinder(), seed + run);
    points += double(cylinder.size());
    const psx::Kd_tree_search<Kernel> search(cylinder.points);
    std::vector<double> run_mean(columns.size());
    for(std::size_t c = 0; c < columns.size(); ++c) {
      std::vector<std::array<double, 3>> normals;
      if(c == cgal_pca || c == cgal_jet) {
        for(const auto& n : cgal_normals(cylinder.points, [&](auto& range) {
              if(c == cgal_pca)
                CGAL::pca_estimate_normals<CGAL::Sequential_tag>(range, 12, pair_maps);
              else
                CGAL::jet_estimate_normals<CGAL::Sequential_tag>(range, 12, pair_maps);
            }))
          normals.push_back({n.x(), n.y(), n.z()});
      } else {
        const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
          search, psx::parameters::density_weight(columns[c].kind).density_rbf_orientation(columns[c].orientation));
        normals = psx::estimate_weighted_pca_normals<CGAL::Parallel_tag>(search, weights);
      }
      double sum = 0.;
      for(std::size_t i = 0; i < normals.size(); ++i) {
        const auto& truth = cylinder.normals[i];
        const double length = std::sqrt(normals[i][0] * normals[i][0] + normals[i][1] * normals[i][1] + normals[i][2] * normals[i][2]);
        const double cosine =
          std::abs(normals[i][0] * truth.x() + normals[i][1] * truth.y() + normals[i][2] * truth.z()) / length;
        const double error = std::acos(std::min(1., cosine)) * 180. / pi;
        including[c].add(error);
        const double z = cylinder.points[i].z();
        if(z > boundary_band && z < 1.9 - boundary_band)
          excluding[c].add(error);
        sum += error;
      }
      run_mean[c] = sum / double(normals.size());
    }
    for(std::size_t c = 1; c < columns.size(); ++c)
      beats_pca[c] += run_mean[c] < run_mean[0];
  }

  std::cout << "Thinned cylinder (Table 6.3): " << runs << " experiments, " << std::fixed << std::setprecision(1)
            << points / double(runs) << " points on average (thesis: 1,093); k = 12 relaxed; angle error in degrees\n\n"
            << "| weights | incl. avg | incl. max | incl. s.d. | excl. avg | excl. max | excl. s.d. | beats PCA | thesis incl. avg | thesis excl. avg |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n"
            << std::setprecision(3);
  for(std::size_t c = 0; c < columns.size(); ++c) {
    std::cout << "| " << columns[c].name << " | " << including[c].mean() << " | " << including[c].max << " | "
              << including[c].standard_deviation() << " | " << excluding[c].mean() << " | " << excluding[c].max << " | "
              << excluding[c].standard_deviation() << " | ";
    if(c == 0)
      std::cout << "- | ";
    else
      std::cout << std::setprecision(1) << 100. * double(beats_pca[c]) / double(runs) << " % | " << std::setprecision(3);
    auto thesis = [](double v) { return std::isnan(v) ? std::string("-") : std::to_string(v).substr(0, 5); };
    std::cout << thesis(columns[c].thesis_average_including) << " | " << thesis(columns[c].thesis_average_excluding)
              << " |\n";
  }
  std::cout << "\nThesis: RBF beats PCA in 85.5 % of the experiments.\n\n";
}

// Table 6.4. Two readings of the thesis's "ω_ij^Cov, ω_ij^Arc, ω_ij^RBF" against the graph
// Laplacian with ω_ij = 1: the σ_ij themselves (mean one, so every column sums to |N_i| like
// the uniform one), and ω_ij of (6.18) literally, 2π σ_ij ‖e_ij‖ / Σ_l ‖e_il‖, which sums to
// about 2π instead of |N_i| ≈ 12 and so shrinks every length by its scale alone. The σ reading
// reproduces the thesis's Gaussian rows and the RBF entry of its uniform rows (1,000 runs:
// 0.161, 0.177, 0.120 against 0.161, 0.177, 0.125; 0.148 against 0.154); the uniform rows'
// graph-Laplacian and Cov entries (0.311, 0.343) follow from neither reading.
void laplacian_study(std::size_t runs, std::uint64_t seed)
{
  struct Row
  {
    std::string name;
    psx::Density_weight kind;
  };
  const std::vector<Row> weights_rows{{"uniform", psx::Density_weight::uniform},
                                      {"Cov", psx::Density_weight::cov},
                                      {"Arc", psx::Density_weight::arc},
                                      {"RBF", psx::Density_weight::rbf}};
  const double thesis_average[2][4] = {{0.311, 0.343, 1.5e12, 0.154}, {0.161, 0.177, std::nan(""), 0.125}};
  const double thesis_maximum[2][4] = {{0.845, 0.960, 2.0e16, 0.788}, {0.982, 1.061, 1.9e16, 0.932}};
  std::cout << "Laplacian on the unit square (Table 6.4): " << runs
            << " experiments per sampling, points in [0.2, 0.8]^2, relaxed 12 nearest; |Delta p_i|\n\n";
  for(const auto sampling : {psx::Square_sampling::grid, psx::Square_sampling::uniform, psx::Square_sampling::gaussian}) {
    const bool grid = sampling == psx::Square_sampling::grid;
    const std::size_t nb_runs = grid ? 1 : runs;
    std::vector<Statistics> with_sigma(4), with_omega(4);
    double considered = 0.;
    for(std::size_t run = 0; run < nb_runs; ++run) {
      const auto square = psx::generate_unit_square<Kernel>(sampling, grid ? 22 : 500, seed + run);
      const psx::Kd_tree_search<Kernel> search(square.points);
      std::vector<std::size_t> inside;
      for(std::size_t i = 0; i < square.size(); ++i) {
        const auto& p = square.points[i];
        if(p.x() >= 0.2 && p.x() <= 0.8 && p.y() >= 0.2 && p.y() <= 0.8)
          inside.push_back(i);
      }
      considered += double(inside.size());
      for(std::size_t w = 0; w < 4; ++w) {
        const auto weights = psx::compute_directional_density_weights<CGAL::Sequential_tag>(
          search, psx::parameters::density_weight(weights_rows[w].kind));
        const auto laplacian = psx::compute_weighted_laplacian<CGAL::Sequential_tag>(search, weights);
        for(std::size_t i : inside) {
          with_sigma[w].add(std::sqrt(laplacian[i][0] * laplacian[i][0] + laplacian[i][1] * laplacian[i][1] +
                                      laplacian[i][2] * laplacian[i][2]));
          // ω of (6.17)/(6.18) as printed.
          const auto neighbors = weights.neighborhoods.neighbors(i);
          const double* sigma = weights.weights_of(i);
          double total_length = 0.;
          for(std::size_t j = 0; j < neighbors.size(); ++j)
            total_length += std::sqrt(neighbors.squared_distance(j));
          std::array<double, 3> sum{};
          for(std::size_t j = 0; j < neighbors.size(); ++j) {
            const double omega = 2. * pi * sigma[j] * std::sqrt(neighbors.squared_distance(j)) / total_length;
            const auto& q = square.points[neighbors.index(j)];
            const auto& p = square.points[i];
            sum[0] += omega * (q.x() - p.x());
            sum[1] += omega * (q.y() - p.y());
          }
          with_omega[w].add(std::hypot(sum[0], sum[1]));
        }
      }
    }
    const char* name = grid ? "grid 22 x 22" : sampling == psx::Square_sampling::uniform ? "500 uniform" : "500 Gaussian";
    std::cout << name << ", " << std::fixed << std::setprecision(1) << considered / double(nb_runs)
              << " points considered on average (thesis: " << (grid ? "144" : sampling == psx::Square_sampling::uniform ? "179.9" : "296.6")
              << ")\n\n| weights | sigma avg | sigma max | sigma s.d. | omega (6.18) avg | omega max | omega s.d. | thesis avg | thesis max |\n"
              << "|---|---|---|---|---|---|---|---|---|\n";
    for(std::size_t w = 0; w < 4; ++w) {
      std::cout << "| " << weights_rows[w].name << std::setprecision(3);
      for(const Statistics& st : {with_sigma[w], with_omega[w]})
        std::cout << " | " << st.mean() << " | " << st.max << " | " << st.standard_deviation();
      if(grid)
        std::cout << " | ~0 | ~0 |\n";
      else {
        const int s = sampling == psx::Square_sampling::uniform ? 0 : 1;
        std::cout << std::defaultfloat << std::setprecision(3) << " | " << thesis_average[s][w] << " | "
                  << thesis_maximum[s][w] << " |\n" << std::fixed;
      }
    }
    std::cout << "\n";
  }
  std::cout << "Thesis: RBF about 4 % better than the graph Laplacian; Arc off the scale (ours: arcs of the ordered "
               "directions, which always sum to 2 pi, keep it finite).\n\n";
}

// Curvature accuracy against the analytic principal curvatures.
struct Shape_with_curvatures
{
  std::string name;
  psx::Synthetic_point_set<Kernel> points;
  std::vector<std::array<double, 2>> curvatures; // κ1 >= κ2, Taubin's sign (outward normals)
  std::vector<bool> measured;                    // away from boundaries
};

std::vector<Shape_with_curvatures> curvature_shapes(std::uint64_t seed)
{
  std::vector<Shape_with_curvatures> shapes;
  auto add = [&](const std::string& name, const psx::Synthetic_point_set<Kernel>& set, auto truth, auto inside) {
    for(const bool thinned : {false, true}) {
      Shape_with_curvatures shape{name + (thinned ? ", thinned" : ", uniform"), thinned ? psx::thin_along_x(set, seed) : set, {}, {}};
      for(const auto& p : shape.points.points) {
        shape.curvatures.push_back(truth(p));
        shape.measured.push_back(inside(p));
      }
      shapes.push_back(std::move(shape));
    }
  };
  add("sphere R = 1", psx::generate_sphere<Kernel>(6000, 1., seed), [](const Kernel::Point_3&) { return std::array<double, 2>{1., 1.}; },
      [](const Kernel::Point_3&) { return true; });
  // 60 circles of 100 points 0.0628 apart (square cells), radius 1; the 3 circles at each end
  // are not measured.
  add("cylinder r = 1", psx::generate_cylinder<Kernel>(60, 100, 2. * pi / 100., 1.),
      [](const Kernel::Point_3&) { return std::array<double, 2>{1., 0.}; },
      [](const Kernel::Point_3& p) { return p.z() > 0.2 && p.z() < 59. * 2. * pi / 100. - 0.2; });
  const double R = 1., r = 0.4;
  add("torus R = 1, r = 0.4", psx::generate_torus<Kernel>(12000, R, r, seed),
      [=](const Kernel::Point_3& p) {
        const double ring = std::hypot(p.x(), p.y()), cos_v = (ring - R) / r;
        const double across = 1. / r, along = cos_v / (R + r * cos_v);
        return std::array<double, 2>{std::max(across, along), std::min(across, along)};
      },
      [](const Kernel::Point_3&) { return true; });
  return shapes;
}

// One row per shape and normals: mean errors of κ1 and κ2 of each estimator, on the relaxed k
// nearest neighborhoods.
void curvature_rows(const std::vector<Shape_with_curvatures>& shapes, std::size_t k, const std::string& label)
{
  for(const Shape_with_curvatures& shape : shapes) {
    const auto& set = shape.points;
    const psx::Kd_tree_search<Kernel> search(set.points);
    auto weights_of = [&](psx::Density_weight kind) {
      return psx::compute_directional_density_weights<CGAL::Parallel_tag>(
        search, psx::parameters::density_weight(kind).neighborhood(psx::Neighborhood::relaxed_k_nearest(k)));
    };
    const auto uniform = weights_of(psx::Density_weight::uniform), rbf = weights_of(psx::Density_weight::rbf);
    std::vector<std::array<double, 3>> exact, pca;
    for(std::size_t i = 0; i < set.size(); ++i) {
      const auto& n = set.normals[i];
      exact.push_back({n.x(), n.y(), n.z()});
      const auto& f = uniform.frames[i].normal;
      const double side = f[0] * n.x() + f[1] * n.y() + f[2] * n.z() < 0. ? -1. : 1.;
      pca.push_back({side * f[0], side * f[1], side * f[2]});
    }
    for(const bool with_exact : {true, false}) {
      const auto& normals = with_exact ? exact : pca;
      const std::vector<std::vector<psx::Principal_curvatures>> estimates{
        psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, uniform, normals),
        psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, rbf, normals),
        psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, uniform, normals, psx::Curvature_fit::noise_tolerant),
        psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, rbf, normals, psx::Curvature_fit::noise_tolerant),
        psx::fit_principal_curvatures<CGAL::Parallel_tag>(search, uniform, normals, psx::Curvature_fit::through_point),
        psx::estimate_monge_principal_curvatures<CGAL::Parallel_tag>(search, uniform, normals)};
      std::cout << "| " << shape.name << label << " | " << k << " | " << (with_exact ? "exact" : "PCA") << std::fixed
                << std::setprecision(3);
      for(const auto& estimate : estimates) {
        Statistics error[2];
        for(std::size_t i = 0; i < set.size(); ++i) {
          if(!shape.measured[i])
            continue;
          const auto& truth = shape.curvatures[i];
          const double scale = std::max(std::abs(truth[0]), std::abs(truth[1]));
          error[0].add(100. * std::abs(estimate[i].k1 - truth[0]) / scale);
          error[1].add(100. * std::abs(estimate[i].k2 - truth[1]) / scale);
        }
        std::cout << " | " << error[0].mean() << " / " << error[1].mean();
      }
      std::cout << " |\n";
    }
  }
}

void curvature_study(std::uint64_t seed)
{
  std::cout << "Curvature accuracy: mean |kappa - true| / max(|kappa1|, |kappa2|) of the true curvatures, in %, "
               "kappa1 / kappa2; relaxed k nearest (+ the point for Monge); normals exact, or the PCA normal of the "
               "same neighborhood turned outward. Noisy: Gaussian noise of 0.1 mean spacings along the normal, the "
               "truth of the clean point\n\n"
            << "| shape | k | normals | Tau | RBF | fit | fit, RBF weights | fit through point | CGAL Monge |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<Shape_with_curvatures> shapes = curvature_shapes(seed);
  curvature_rows(shapes, 12, "");
  std::vector<Shape_with_curvatures> noisy;
  for(const Shape_with_curvatures& shape : shapes)
    if(shape.name.find("thinned") == std::string::npos) {
      noisy.push_back(shape);
      psx::add_gaussian_noise(noisy.back().points, 0.1, psx::Noise_direction::along_normal, seed);
    }
  for(const std::size_t k : {12, 30})
    curvature_rows(noisy, k, ", noisy");
  std::cout << "\n";
}

// Table 6.2 and Figures 6.7-6.9.
struct Curvature_model
{
  std::string file, name; // file: the stem of the output file
  std::vector<Kernel::Point_3> points;
  std::vector<std::array<double, 3>> normals; // oriented, for the curvature signs
  double thesis_tau = std::nan(""), thesis_rbf = std::nan("");
};

std::vector<Curvature_model> curvature_models(const std::string& data)
{
  std::vector<Curvature_model> models;
  auto from_set = [](const std::string& file, const std::string& name, const psx::Synthetic_point_set<Kernel>& set) {
    Curvature_model model{file, name, set.points, {}};
    for(const auto& n : set.normals)
      model.normals.push_back({n.x(), n.y(), n.z()});
    return model;
  };
  struct Mesh_model
  {
    std::string stem, name, file;
    double thesis_tau, thesis_rbf;
  };
  if(!data.empty())
    for(const Mesh_model& m : {Mesh_model{"fandisk", "fandisk", "meshes/fandisk.off", 14.142, 15.014},
                               Mesh_model{"dragon", "Chinese dragon (10k)", "meshes/ChineseDragon-10kv.off", std::nan(""), std::nan("")},
                               Mesh_model{"elephant", "elephant", "meshes/elephant.off", std::nan(""), std::nan("")}}) {
      CGAL::Surface_mesh<Kernel::Point_3> mesh;
      if(!CGAL::IO::read_polygon_mesh(data + "/" + m.file, mesh) || mesh.number_of_faces() == 0) {
        std::cerr << "density_weight_studies: skipping " << m.file << " (not readable)\n";
        continue;
      }
      Curvature_model model{m.stem, m.name, {}, {}, m.thesis_tau, m.thesis_rbf};
      const auto normals = psx::compute_mean_face_normals_at_vertices(mesh);
      std::size_t i = 0;
      for(auto v : mesh.vertices()) {
        model.points.push_back(mesh.point(v));
        model.normals.push_back({normals[i].x(), normals[i].y(), normals[i].z()});
        ++i;
      }
      models.push_back(std::move(model));
    }
  models.push_back(from_set("cube_sparse_sides", "cube, two sparse sides (Fig. 6.7)", psx::generate_cube<Kernel>(41, 1., true)));
  models.push_back(from_set("gaussian_bump", "Gaussian bump (Fig. 6.8)", psx::generate_gaussian_bump<Kernel>(40)));
  auto octahedron = psx::generate_regular_polyhedron<Kernel>(psx::Regular_polyhedron::octahedron, 0.03, 7);
  psx::add_gaussian_noise(octahedron, 0.2, psx::Noise_direction::along_normal, 7);
  models.push_back(from_set("noisy_octahedron", "noisy octahedron (Fig. 6.9, noise 0.2 l_nn)", octahedron));
  return models;
}

void models_study(const std::string& data, const std::string& out)
{
  std::cout << "Maximum principal curvature max{k1, k2} (Table 6.2): range [min, max] with omega^Tau and omega^RBF, "
               "omega normalized to sum 2 pi (default) and as printed; relaxed 12 nearest, input normals for the sign\n\n"
            << "| model | points | Tau | RBF | Tau as printed | RBF as printed | Tau max x l_nn | RBF max x l_nn | thesis Tau | thesis RBF |\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
  if(!out.empty())
    std::filesystem::create_directories(out);
  for(const Curvature_model& model : curvature_models(data)) {
    const psx::Kd_tree_search<Kernel> search(model.points);
    // The maxima in units of the mean spacing l_nn as well: curvature scales with 1/size, the
    // product does not, so it compares models of different sizes (and the thesis's scaling).
    const double spacing = psx::compute_mean_spacing<CGAL::Parallel_tag>(search);
    std::vector<double> maxima;
    std::vector<std::vector<double>> k1(2);
    std::cout << "| " << model.name << " | " << model.points.size() << std::fixed << std::setprecision(3);
    for(const auto normalization : {psx::Omega_normalization::sum_two_pi, psx::Omega_normalization::as_printed})
      for(std::size_t w = 0; w < 2; ++w) {
        const auto weights = psx::compute_directional_density_weights<CGAL::Parallel_tag>(
          search, psx::parameters::density_weight(w == 0 ? psx::Density_weight::uniform : psx::Density_weight::rbf));
        const auto curvatures = psx::estimate_principal_curvatures<CGAL::Parallel_tag>(search, weights, model.normals, normalization);
        double lowest = 1e300, highest = -1e300;
        std::vector<double> values;
        for(const auto& c : curvatures) {
          values.push_back(c.k1);
          if(!std::isnan(c.k1)) {
            lowest = std::min(lowest, c.k1);
            highest = std::max(highest, c.k1);
          }
        }
        std::cout << " | [" << lowest << ", " << highest << "]";
        if(normalization == psx::Omega_normalization::sum_two_pi) {
          k1[w] = values;
          maxima.push_back(highest);
        }
      }
    for(double m : maxima)
      std::cout << " | " << m * spacing;
    auto thesis = [](double v) { return std::isnan(v) ? std::string("-") : std::to_string(v).substr(0, 6); };
    std::cout << " | " << thesis(model.thesis_tau) << " | " << thesis(model.thesis_rbf) << " |\n";
    if(!out.empty()) {
      std::ofstream stream(std::filesystem::path(out) / (model.file + "_mpc.xyz"));
      stream << std::setprecision(9);
      for(std::size_t i = 0; i < model.points.size(); ++i)
        stream << model.points[i] << " " << k1[0][i] << " " << k1[1][i] << "\n";
    }
  }
  std::cout << "\nThe thesis reports the maximum only (its models all contain MPC = 0).\n\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t runs = 1000;
  std::uint64_t seed = 1;
  std::string study = "all", data, out;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::stoul(argv[++i]);
    else if(!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = std::stoull(argv[++i]);
    else if(!std::strcmp(argv[i], "--study") && i + 1 < argc)
      study = argv[++i];
    else if(!std::strcmp(argv[i], "--data") && i + 1 < argc)
      data = argv[++i];
    else if(!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out = argv[++i];
    else {
      std::cerr << "usage: density_weight_studies [--runs N] [--seed S] [--data DIR] [--out DIR] [--study kgons|blue-noise|cylinder|laplacian|curvature|models|all]\n";
      return 2;
    }
  }
  const bool all = study == "all";
  if(!all && study != "kgons" && study != "blue-noise" && study != "cylinder" && study != "laplacian" &&
     study != "curvature" && study != "models") {
    std::cerr << "density_weight_studies: unknown study '" << study << "'\n";
    return 2;
  }
  if(all || study == "kgons")
    kgon_study(seed);
  if(all || study == "blue-noise")
    blue_noise_study(std::max<std::size_t>(1, runs / 5), seed);
  if(all || study == "cylinder")
    cylinder_study(runs, seed);
  if(all || study == "laplacian")
    laplacian_study(runs, seed);
  if(all || study == "curvature")
    curvature_study(seed);
  if(all || study == "models")
    models_study(data, out);
  return 0;
}
