// The Python module point_set_processing_ext._core: the package's functions on numpy arrays.
// Points come in as (n, 3) float64 arrays, read in place through property maps where the C++
// function takes a range, copied where it keeps its own (a search, an MLS surface); the work runs
// without the GIL. One file per family binds its functions (see bindings.h).
#include "bindings.h"

#include <CGAL/Point_set_processing_ext/defaults.h>
#include <CGAL/Point_set_processing_ext/density_weighted_operators.h>
#include <CGAL/Point_set_processing_ext/directional_density_weights.h>
#include <CGAL/Point_set_processing_ext/version.h>

PYBIND11_MODULE(_core, m)
{
  m.doc() = "Point_set_processing_ext: point-set-surface processing on numpy arrays.";
  m.attr("__version__") = PSX_VERSION_STRING;
  psx_python::bind_neighborhoods(m);
  psx_python::bind_normals(m);
  psx_python::bind_estimation(m);
  psx_python::bind_mls(m);
  psx_python::bind_denoising(m);
  psx_python::bind_vsa(m);
  psx_python::bind_metrics(m);
  psx_python::bind_reference_timing(m);
  // The defaults the Python side needs as values (a tiled run's halo and its command's options),
  // read from defaults.h rather than written a second time.
  namespace defaults = CGAL::Point_set_processing_ext::defaults;
  pybind11::dict values;
  values["pca_k"] = defaults::pca_k;
  values["k_min"] = defaults::k_min;
  values["k_max"] = defaults::k_max;
  values["sigmoid_a"] = defaults::sigmoid_a;
  values["sigmoid_b"] = defaults::sigmoid_b;
  values["density_k"] = defaults::density_k;
  values["density_weight"] = defaults::density_weight; // the enums, bound by bind_estimation()
  values["curvature_weight"] = defaults::curvature_weight;
  values["curvature_fit"] = defaults::curvature_fit;
  m.attr("_defaults") = values;
}
