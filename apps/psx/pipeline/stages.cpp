#include "stages.h"

#include "../shared_steps.h"
#include "figures.h"
#include "report.h"

#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/feature_labeling.h>
#include <CGAL/Point_set_processing_ext/mls_feature_measures.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/synthetic_point_sets.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <optional>

namespace psx_cli {

namespace psx = CGAL::Point_set_processing_ext;
using Mesh = CGAL::Surface_mesh<Point>;

const std::vector<std::string>& pipeline_stages()
{
  static const std::vector<std::string> stages{"normals", "sizes", "denoise", "features", "vsa", "reconstruction"};
  return stages;
}

bool Pipeline_settings::is_on(const std::string& stage) const
{
  return std::find(skipped.begin(), skipped.end(), stage) == skipped.end();
}

namespace {

// What the stages share: the points as they go, the ground truth of the embedded model, the report.
struct Pipeline_run
{
  const Arguments& args;
  const Pipeline_settings& settings;
  Point_set points;
  std::string input_name;
  bool has_truth = false;
  std::vector<Vector> true_normals;
  std::vector<Point> clean_points;
  Mesh cube;
  double noisy_distance = 0.; // the input's mean distance to the true surface, over the diagonal
  Pipeline_report report;
  std::optional<psx::Vsa_segmentation> segmentation;

  std::filesystem::path write_stage(const std::string& name)
  {
    const std::filesystem::path path = settings.out_dir / (name + ".ply");
    write_points(path.string(), points);
    return path;
  }
  double distance_to_truth() const { return psx::distances_to_surface(points, cube).relative_mean(); }
};

// Stage 0: the input. The embedded model is a cube sampled on a 40 x 40 grid per face (the noisy
// cube of thesis §1.5.1), whose surface, normals and feature labels are the ground truth.
void input_stage(Pipeline_run& run)
{
  run.has_truth = run.args.operands().empty();
  if(run.has_truth) {
    auto model = psx::generate_cube(40, 1.);
    run.clean_points = model.points;
    run.input_name = "the embedded cube (40 x 40 samples per face, side 1)";
    run.report.run("noise", "Gaussian, along the normals", [&] {
      if(run.settings.noise > 0.)
        psx::add_gaussian_noise(model, run.settings.noise, psx::Noise_direction::along_normal, 2019);
      auto label = run.points.add_property_map<int>("true_label", 0).first;
      for(std::size_t i = 0; i < model.size(); ++i)
        label[*run.points.insert(model.points[i])] = int(model.labels[i]);
      return "sigma " + fixed(run.settings.noise) + " l_nn, " + std::to_string(run.points.size()) + " points";
    });
    run.true_normals = model.normals;
    CGAL::make_hexahedron(Point(-0.5, -0.5, -0.5), Point(0.5, -0.5, -0.5), Point(0.5, 0.5, -0.5), Point(-0.5, 0.5, -0.5),
                          Point(-0.5, 0.5, 0.5), Point(-0.5, -0.5, 0.5), Point(0.5, -0.5, 0.5), Point(0.5, 0.5, 0.5),
                          run.cube);
    CGAL::Polygon_mesh_processing::triangulate_faces(run.cube);
  } else {
    run.input_name = run.args.operand(0);
    run.report.run("input", "read " + run.input_name, [&] {
      run.points = read_points(run.input_name);
      return std::to_string(run.points.size()) + " points" + (run.points.has_normal_map() ? " with normals" : "");
    });
    run.report.note("No ground truth for a user's file: the normal errors, distances to the true surface, "
                    "MAD and ROC AUC are skipped.");
  }
  run.report.figure(run.write_stage("stage0_input"), run.has_truth ? "true_label" : "-", "input");
  if(run.has_truth)
    run.noisy_distance = run.distance_to_truth();
}

void normals_stage(Pipeline_run& run)
{
  Normal_estimation how = default_normal_estimation();
  how.k = run.settings.k;
  run.report.run("normals", "PCA, k = " + std::to_string(how.k) + ", " + orientation_name(how), [&] {
    if(run.points.has_normal_map())
      run.points.remove_normal_map();
    std::string metrics = estimate_normals(run.points, how).text;
    if(run.has_truth) {
      // The error up to orientation, and the normals turned inward counted apart.
      const std::vector<double> degrees = psx::angular_deviations(run.points.normals(), run.true_normals);
      auto error = run.points.add_property_map<double>("normal_error", 0.).first;
      double sum = 0., worst = 0.;
      std::size_t inward = 0, i = 0;
      for(auto it = run.points.begin(); it != run.points.end(); ++it, ++i) {
        inward += degrees[i] > 90.;
        error[*it] = std::min(degrees[i], 180. - degrees[i]);
        sum += error[*it];
        worst = std::max(worst, error[*it]);
      }
      metrics += "; error against the true normals: mean " + fixed(sum / double(run.points.size())) + " deg, max " +
                 fixed(worst) + " deg, " + std::to_string(inward) + " inward";
    }
    return metrics;
  });
  run.report.figure(run.write_stage("stage1_normals"), run.has_truth ? "normal_error" : "-",
                    "normals (error in degrees)");
}

void sizes_stage(Pipeline_run& run)
{
  Sizes_summary summary;
  run.report.run("sizes", "shape-aware neighborhood sizes (§1.5)", [&] {
    summary = add_shape_aware_sizes(run.points, run.args);
    const auto d = summary.sizes.e_dim_statistics(), l = summary.sizes.e_lambda_statistics();
    return "mean E^dim " + fixed(d.mean) + ", mean E^lambda " + fixed(l.mean) + ", " +
           std::to_string(summary.sizes.failed_points.size()) + " points without a size";
  });
  std::ofstream(run.settings.out_dir / "summary.json") << summary.json << "\n";
  run.report.figure(run.write_stage("stage2_sizes"), "e_dim", "eigen-entropy E^dim at the chosen size");
}

void denoise_stage(Pipeline_run& run)
{
  const Pipeline_settings& s = run.settings;
  run.report.run("denoise", "NVT, Algorithm 5, " + (s.automatic_tau ? std::string("automatic tau") : "tau " + fixed(s.tau)),
                 [&] {
                   auto feature = run.points.add_property_map<int>("feature", 0).first;
                   // The thesis's stage 2 (8.8)-(8.10) for now: the pipeline starts from PCA normals,
                   // and with the tangent planes its VSA stage finds 7 proxies on the cube (6 faces);
                   // the move to the raw-scan defaults comes with that stage's re-measurement.
                   const auto np = psx::parameters::normal_map(run.points.normal_map())
                                     .nvt_features(psx::Nvt_features::covariance)
                                     .nvt_feature_map(feature)
                                     .number_of_iterations(s.iterations)
                                     .callback(progress_bar("denoising"));
                   const psx::Nvt_denoising_summary d =
                     s.automatic_tau ? psx::nvt_denoise_point_set<CGAL::Parallel_tag>(run.points, np.nvt_automatic_tau(true))
                                     : psx::nvt_denoise_point_set<CGAL::Parallel_tag>(run.points, np.nvt_tau(s.tau));
                   std::string metrics = std::to_string(d.iterations) + " iterations, tau " + fixed(d.tau) + ", rho " +
                                         fixed(d.rho) + ", " + std::to_string(d.edges) + " edge and " +
                                         std::to_string(d.corners) + " corner points";
                   if(run.has_truth)
                     metrics += "; mean distance to the true cube / diagonal " + fixed(run.noisy_distance) + " -> " +
                                fixed(run.distance_to_truth()) + ", MAD against the true normals " +
                                fixed(psx::mean_angular_deviation(run.points.normals(), run.true_normals)) + " deg";
                   return metrics;
                 });
  run.report.figure(run.write_stage("stage3_denoised"), "feature", "denoised: 0 flat, 1 edge, 2 corner");
}

void features_stage(Pipeline_run& run)
{
  run.report.run("features", "MLS feature measures (ch. 7), automatic radius (the 0.9 quantile of §7.3's), degree 2", [&] {
    const psx::Mls_feature_measures features = psx::compute_mls_feature_measures<CGAL::Parallel_tag>(
      run.points, psx::parameters::callback(progress_bar("features")));
    const std::vector<std::pair<std::string, const std::vector<double>*>> measures{
      {"mu_2rad", &features.normalized.two_radii},
      {"mu_double", &features.normalized.double_projection},
      {"mu_dist", &features.normalized.distance},
      {"mu_func", &features.normalized.functional}};
    std::vector<bool> is_feature;
    if(run.has_truth) {
      auto label = run.points.property_map<int>("true_label").first;
      for(auto it = run.points.begin(); it != run.points.end(); ++it)
        is_feature.push_back(label[*it] != int(psx::Feature_label::face));
    }
    std::string metrics = "r " + fixed(features.radius, 4) + ", r2 " + fixed(features.second_radius, 4) + ", " +
                          std::to_string(features.not_projected) + " not projected, " +
                          std::to_string(features.fewer_than_min_neighbors.size()) + " with fewer than " +
                          std::to_string(psx::defaults::mls_min_neighbors) + " neighbors within r" +
                          (run.has_truth ? "; ROC AUC against the true edges and corners:" : "");
    for(const auto& [name, values] : measures) {
      auto property = run.points.add_property_map<double>(name, 0.).first;
      std::size_t i = 0;
      for(auto it = run.points.begin(); it != run.points.end(); ++it, ++i)
        property[*it] = (*values)[i];
      if(run.has_truth)
        metrics += " " + name + " " + fixed(psx::roc_auc(*values, is_feature));
    }
    return metrics;
  });
  const auto path = run.write_stage("stage4_features");
  run.report.figure(path, "mu_dist", "MLS feature measure mu_dist (7.4)");
  run.report.figure(path, "mu_2rad", "MLS feature measure mu_2rad (7.1)");
}

void vsa_stage(Pipeline_run& run)
{
  run.report.run("vsa", "variational shape approximation (§5.2), kappa " + fixed(run.settings.kappa), [&] {
    auto proxy = run.points.add_property_map<int>("proxy", 0).first;
    run.segmentation = psx::vsa_segment_point_set<CGAL::Parallel_tag>(
      run.points, psx::parameters::normal_map(run.points.normal_map())
                    .vsa_proxy_map(proxy)
                    .vsa_kappa(run.settings.kappa)
                    .callback(progress_bar("flooding")));
    const psx::Vsa_segmentation& s = *run.segmentation;
    return std::to_string(s.proxies.size()) + " proxies after " + std::to_string(s.floods) + " floods (" +
           psx::to_string(s.stop) + "), energy " + fixed(s.energy) + (run.has_truth ? " (the cube has 6 faces)" : "");
  });
  run.report.figure(run.write_stage("stage5_vsa"), "proxy", "VSA segmentation: one color per proxy");
}

void reconstruction_stage(Pipeline_run& run)
{
  const std::filesystem::path off = run.settings.out_dir / "stage6_reconstruction.off";
  bool written = false;
  run.report.run("reconstruction", "polygonal surface from the proxies (§5.3, else PolyFit)", [&] {
    const psx::Vsa_reconstruction r = psx::vsa_reconstruct_surface(run.points, *run.segmentation);
    written = r.is_polygon_mesh &&
              CGAL::IO::write_polygon_mesh(off.string(), r.polygon_mesh, CGAL::parameters::stream_precision(17));
    std::string metrics = std::string(psx::to_string(r.method)) + ", " + std::to_string(r.polygon_mesh.number_of_faces()) + " faces, " +
                          (r.closed ? "closed" : "not closed") + ", " +
                          (r.self_intersecting ? "self-intersecting" : "no self-intersection") + ", " +
                          std::to_string(r.dropped_proxies.size()) + " proxies dropped";
    if(run.has_truth && r.is_polygon_mesh && !CGAL::is_empty(r.triangle_mesh)) {
      const psx::Distance_statistics d = psx::distances_to_surface(run.clean_points, r.triangle_mesh);
      metrics += "; clean model to the reconstruction / diagonal: mean " + fixed(d.relative_mean()) + ", max " +
                 fixed(d.relative_max());
    }
    return metrics;
  });
  if(written)
    run.report.figure(off, "mesh", "reconstruction: one polygon per proxy");
}

} // namespace

int run_pipeline_stages(const Arguments& args, const Pipeline_settings& settings)
{
  std::filesystem::create_directories(settings.out_dir);
  const double start = now_seconds();
  Pipeline_run run{args, settings, {}, {}, false, {}, {}, {}, 0., {}, {}};
  input_stage(run);

  if(settings.is_on("normals"))
    normals_stage(run);
  else if(!run.points.has_normal_map())
    throw Failure(usage_error, "--skip normals needs an input with normals");
  else
    run.report.skip("normals", "--skip normals: the input's normals are kept");

  const std::vector<std::pair<std::string, void (*)(Pipeline_run&)>> later_stages{
    {"sizes", sizes_stage}, {"denoise", denoise_stage}, {"features", features_stage}, {"vsa", vsa_stage}};
  for(const auto& [name, stage] : later_stages)
    if(settings.is_on(name))
      stage(run);
    else
      run.report.skip(name, "--skip " + name);

  if(settings.is_on("reconstruction") && run.segmentation)
    reconstruction_stage(run);
  else
    run.report.skip("reconstruction", run.segmentation ? "--skip reconstruction" : "needs the vsa stage");

  progress("writing results and figures");
  const std::string ply = (settings.out_dir / "pipeline.ply").string();
  write_points(ply, run.points);
  Figures_outcome figures{false, "not rendered (--no-figures)"};
  if(settings.figures) {
    figures = render_figures(run.report.figure_jobs(), settings.out_dir);
    if(!figures.rendered)
      std::cerr << "psx: warning: figures " << figures.status << "\n";
  }
  const double seconds = now_seconds() - start;
  run.report.write_markdown(settings.out_dir / "report.md", run.input_name, run.points.size(), seconds, figures.status,
                            figures.rendered);

  std::cout << "psx pipeline: " << run.input_name << ", " << run.points.size() << " points\n";
  for(const auto& row : run.report.rows())
    std::cout << "  " << row.stage << ": " << (row.metrics.empty() ? row.what : row.metrics) << "\n";
  std::cout << "wrote " << (settings.out_dir / "report.md").string() << " and " << ply << " in " << fixed(seconds, 2)
            << " s\n";
  return ok;
}

} // namespace psx_cli
