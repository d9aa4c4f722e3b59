// psx vsa: segmentation into flat proxies (thesis §5.2) and the polygonal reconstruction (§5.3).
#include "commands.h"

#include "../shared_steps.h"
#include "json_writer.h"

#include <CGAL/Point_set_processing_ext/Point_set_shape_approximation.h>
#include <CGAL/Point_set_processing_ext/vsa_segment_point_set.h>
#include <CGAL/Point_set_processing_ext/vsa_reconstruct_surface.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <iostream>

namespace psx_cli {

namespace {

namespace psx = CGAL::Point_set_processing_ext;

int run_vsa(const Arguments& args)
{
  const double kappa = args.number("kappa");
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
  Point_set points = read_points(args.operand(0));
  ensure_normals(points, "the proxies");
  progress("VSA segmentation, kappa " + default_text(kappa) + " (mean squared normal deviation)");
  auto proxy = points.add_property_map<int>("proxy", 0).first;
  const psx::Vsa_segmentation segmentation = psx::vsa_segment_point_set<CGAL::Parallel_tag>(
    points, psx::parameters::normal_map(points.normal_map())
              .vsa_kappa(kappa)
              .vsa_initial_proxies(m)
              .random_seed(seed)
              .number_of_iterations(iterations)
              .vsa_proxy_map(proxy)
              .callback(progress_bar("flooding")));
  progress("reconstruction from " + std::to_string(segmentation.proxies.size()) + " proxies");
  const psx::Vsa_reconstruction reconstruction = psx::vsa_reconstruct_surface(
    points, segmentation, psx::parameters::normal_map(points.normal_map()).vsa_reconstruction(method));
  if(args.has("labels"))
    write_points(args.text("labels"), points);
  if(!reconstruction.polygon_mesh.is_empty() &&
     !CGAL::IO::write_polygon_mesh(args.operand(1), reconstruction.polygon_mesh, CGAL::parameters::stream_precision(17)))
    throw Failure(computation_error, "psx: cannot write " + args.operand(1));
  const std::string json = psx_studies::Json_object()
                             .add("points", points.size())
                             .add("proxies", segmentation.proxies.size())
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
          {{"kappa", "K", default_text(defaults::vsa_kappa), "split/merge threshold on the mean measure; inf: none"},
           {"initial-proxies", "M", std::to_string(defaults::vsa_initial_proxies), "proxies seeded first"},
           {"seed", "S", "0", "seed of the random seeding"},
           {"max-iterations", "N", std::to_string(defaults::vsa_max_floods), "most floods"},
           {"reconstruction", "automatic|thesis|polyfit", "automatic",
            "automatic: Algorithm 4 if closed, manifold and intersection-free, else PolyFit"},
           {"labels", "LABELS.ply", "", "also write the points with their `proxy` property"},
           flag("json", "print the summary as JSON")},
          run_vsa};
}

} // namespace psx_cli
