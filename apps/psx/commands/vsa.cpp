// psx vsa: segmentation into flat proxies (thesis §5.2) and the polygonal reconstruction (§5.3).
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/quality_metrics.h>
#include <CGAL/Point_set_processing_ext/vsa_estimate_parameters.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/vsa_segmentation_from_labels.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <vector>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

// The int property `name` of the input `path` (its planes, -1 for none).
Point_set::Property_map<int> int_property(const Point_set& points, const std::string& name, const std::string& path)
{
  const auto found = points.property_map<int>(name);
  if(!found.second)
    throw Failure(input_error, "psx: " + path + " has no int property `" + name + "`");
  return found.first;
}

// The values of an int property, in the points' order.
std::vector<int> labels_of(const Point_set& points, const Point_set::Property_map<int>& property)
{
  std::vector<int> labels;
  for(const auto item : points)
    labels.push_back(property[item]);
  return labels;
}

int run_vsa(const Arguments& args)
{
  const bool automatic = args.has("auto");
  for(const char* excluded : {"kappa", "metric", "kappa-measure", "given-planes"})
    if(automatic && args.has(excluded))
      throw Failure(usage_error, std::string("--auto and --") + excluded + " exclude each other");
  double kappa = args.number("kappa");
  if(!(kappa >= 0.))
    throw Failure(usage_error, "--kappa must be >= 0 (inf: no split or merge)");
  const unsigned m = args.count("initial-proxies");
  const unsigned seed = args.count("seed");
  const unsigned iterations = args.count("max-iterations");
  if(m == 0 || iterations == 0)
    throw Failure(usage_error, "--initial-proxies and --max-iterations must be >= 1");
  const std::string method_name = args.choice("reconstruction", {"automatic", "thesis", "polyfit"});
  const psx::Vsa_reconstruction_method method = method_name == "thesis"    ? psx::Vsa_reconstruction_method::thesis
                                                : method_name == "polyfit" ? psx::Vsa_reconstruction_method::polyfit
                                                                           : psx::Vsa_reconstruction_method::automatic;
  const std::string metric_name = args.choice("metric", {"plane", "normal"});
  const psx::Vsa_metric metric = metric_name == "normal" ? psx::Vsa_metric::normal : psx::Vsa_metric::plane;
  const std::string measure_name = args.choice("kappa-measure", {"saving", "mean", "sum"});
  const psx::Vsa_kappa_measure measure = measure_name == "mean" ? psx::Vsa_kappa_measure::mean
                                         : measure_name == "sum" ? psx::Vsa_kappa_measure::sum
                                                                 : psx::Vsa_kappa_measure::saving_per_point;
  Point_set points = read_points(args.operand(0));
  // The true planes, if the input has them: an integer property, -1 for no plane.
  std::optional<Point_set::Property_map<int>> truth, given;
  if(args.has("truth"))
    truth = int_property(points, args.text("truth"), args.operand(0));
  if(args.has("given-planes"))
    given = int_property(points, args.text("given-planes"), args.operand(0));
  ensure_normals(points, "the proxies");
  std::optional<psx::Vsa_parameter_estimate> estimate;
  double outlier_threshold = psx::defaults::vsa_outlier_threshold;
  if(automatic) {
    estimate = psx::estimate_vsa_parameters<CGAL::Parallel_tag>(points, psx::parameters::normal_map(points.normal_map()));
    kappa = estimate->kappa;
    outlier_threshold = estimate->outlier_threshold;
    progress("--auto: " + std::to_string(estimate->clutter_share * 100.) + " % of the points look like clutter, " +
             "median deviation from the neighborhoods' planes " + std::to_string(estimate->plane_deviation) +
             ": kappa " + default_text(kappa) + ", outlier threshold " + default_text(outlier_threshold));
  }
  auto proxy = points.add_property_map<int>("proxy", 0).first;
  if(given)
    progress("the segmentation of the property `" + args.text("given-planes") + "`");
  else
    progress("VSA segmentation, " + metric_name + " metric, kappa " + default_text(kappa) + " on the " + measure_name +
             " measure");
  const psx::Vsa_segmentation segmentation =
    given ? psx::vsa_segmentation_from_labels<CGAL::Parallel_tag>(points, labels_of(points, *given),
                                                                   psx::parameters::normal_map(points.normal_map()))
          : psx::vsa_segment_point_set<CGAL::Parallel_tag>(points, psx::parameters::normal_map(points.normal_map())
                                                                     .vsa_kappa(kappa)
                                                                     .vsa_outlier_threshold(outlier_threshold)
                                                                     .vsa_metric(metric)
                                                                     .vsa_kappa_measure(measure)
                                                                     .vsa_initial_proxies(m)
                                                                     .random_seed(seed)
                                                                     .number_of_iterations(iterations)
                                                                     .vsa_proxy_map(proxy)
                                                                     .callback(progress_bar("flooding")));
  if(given) { // the proxy map the segmentation would have written
    std::size_t i = 0;
    for(const auto item : points) {
      const std::uint32_t label = segmentation.labels[i++];
      proxy[item] = label == psx::Vsa_segmentation::unassigned ? -1 : int(label);
    }
  }
  progress("reconstruction from " + std::to_string(segmentation.proxies.size()) + " proxies");
  const psx::Vsa_reconstruction reconstruction = psx::vsa_reconstruct_surface(
    points, segmentation, psx::parameters::normal_map(points.normal_map()).vsa_reconstruction(method));
  if(args.has("labels"))
    write_points(args.text("labels"), points);
  // The adjusted Rand index on the points of a true plane; an unassigned point (-1) is one
  // more cluster.
  double agreement = std::numeric_limits<double>::quiet_NaN();
  if(truth) {
    std::vector<int> ours, reference;
    for(const auto item : points)
      if((*truth)[item] >= 0) {
        ours.push_back(proxy[item]);
        reference.push_back((*truth)[item]);
      }
    agreement = psx::adjusted_rand_index(ours, reference);
  }
  if(!reconstruction.polygon_mesh.is_empty() &&
     !CGAL::IO::write_polygon_mesh(args.operand(1), reconstruction.polygon_mesh, CGAL::parameters::stream_precision(17)))
    throw Failure(computation_error, "psx: cannot write " + args.operand(1));
  const std::string json = psx_studies::Json_object()
                             .add("points", points.size())
                             .add("proxies", segmentation.proxies.size())
                             .add("unassigned", segmentation.unassigned_points)
                             .add("kappa", kappa)
                             .add("outlier_threshold", outlier_threshold)
                             .add("clutter_share", estimate ? estimate->clutter_share : std::numeric_limits<double>::quiet_NaN())
                             .add("ari", agreement)
                             .add("energy", segmentation.energy)
                             .add("iterations", segmentation.floods)
                             .add("converged", segmentation.stop == psx::Vsa_stop::converged)
                             .add("stop", psx::to_string(segmentation.stop))
                             .add("reconstruction", psx::to_string(reconstruction.method))
                             .add("faces", reconstruction.polygon_mesh.number_of_faces())
                             .add("closed", reconstruction.closed)
                             .add("manifold", reconstruction.is_polygon_mesh)
                             .add("self_intersecting", reconstruction.self_intersecting)
                             .add("failure", reconstruction.failure)
                             .add("mip_status", psx::to_string(reconstruction.mip.status))
                             .add("mip_seconds", reconstruction.mip.seconds)
                             .add_bounded_list("dropped_proxies", reconstruction.dropped_proxies)
                             .str();
  if(args.has("json"))
    std::cout << json << "\n";
  else
    std::cout << (reconstruction.polygon_mesh.is_empty() ? std::string("no surface, nothing written: ")
                                                         : "wrote " + args.operand(1) + ": ")
              << json << "\n";
  return reconstruction.usable() ? ok : computation_error;
}

} // namespace

Command vsa_command()
{
  namespace defaults = psx::defaults;
  return {"vsa",
          "IN OUT.off",
          2,
          2,
          "Variational shape approximation on the points (thesis §5.2), with split and merge driven by "
          "kappa, and the polygonal surface from its proxies: Algorithm 4 with exact constructions (§5.3) or "
          "CGAL's PolyFit on the proxies' planes.",
          {{"kappa", "K", default_text(defaults::vsa_kappa), "split/merge threshold; inf: none"},
           flag("auto", "kappa and the outlier threshold from the data (estimate_vsa_parameters): clutter "
                        "unassigned only where the normals show clutter"),
           {"metric", "plane|normal", "plane",
            "plane: unoriented normals and distance, clutter unassigned; normal: the thesis's L21"},
           {"kappa-measure", "saving|mean|sum", "saving",
            "what kappa bounds: the saving per point of a cut, or a region's mean or sum (thesis)"},
           {"initial-proxies", "M", std::to_string(defaults::vsa_initial_proxies), "proxies seeded first"},
           {"seed", "S", "0", "seed of the random seeding"},
           {"max-iterations", "N", std::to_string(defaults::vsa_max_floods), "most floods"},
           {"reconstruction", "automatic|thesis|polyfit", "automatic",
            "automatic: Algorithm 4 if closed, manifold and intersection-free, else PolyFit"},
           {"labels", "LABELS.ply", "", "also write the points with their `proxy` property (-1: unassigned)"},
           {"truth", "PROPERTY", "", "int property of IN with the true planes (-1: none): prints the ARI"},
           {"given-planes", "PROPERTY", "", "no VSA: reconstruct the planes of this int property of IN"},
           flag("json", "print the summary as JSON")},
          run_vsa};
}

} // namespace psx_cli
