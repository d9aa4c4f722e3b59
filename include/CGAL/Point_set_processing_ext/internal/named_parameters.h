// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <optional>
#include <type_traits>

namespace CGAL {
template <typename Point, typename Vector>
class Point_set_3;
}

namespace CGAL {
namespace Point_set_processing_ext {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
// One tag type per parameter of the package, next to CGAL's own in CGAL::internal_np.
#define PSX_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Point_set_processing_ext/internal/parameters_interface.h>
#undef PSX_add_named_parameter
} // namespace internal_np
/// \endcond

/// \ingroup PkgPointSetProcessingExtRef
/// A list of named parameters that accepts both CGAL's parameters and the package's own.
///
/// CGAL's list of named parameters is closed: `CGAL::Named_function_parameters` only has member
/// functions for the tags CGAL declares. This class derives from it (so every CGAL function and
/// `CGAL::parameters::get_parameter()` accept it unchanged) and regenerates all chaining member
/// functions, CGAL's and the package's, so that they return this class again. A chain that starts
/// in `CGAL::Point_set_processing_ext::parameters` can therefore mix both kinds in any order:
/// \code
/// namespace psx = CGAL::Point_set_processing_ext;
/// auto np = psx::parameters::point_map(pm).sigmoid_a(0.75).normal_map(nm).k_max(20);
/// \endcode
/// A chain started in `CGAL::parameters` holds CGAL's parameters only.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  using Cgal_list = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_parameters<T, Tag, Base>;

  Named_parameters() = default;
  explicit Named_parameters(const T& v) : Cgal_list(v) {}
  Named_parameters(const T& v, const Base& b) : Cgal_list(v, b) {}

#define CGAL_add_named_parameter(X, Y, Z)                                                          \
  template <typename K>                                                                            \
  Named_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const                              \
  {                                                                                                \
    return Named_parameters<K, CGAL::internal_np::X, self>(k, *this);                              \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define PSX_add_named_parameter(X, Y, Z)                                                           \
  template <typename K>                                                                            \
  Named_parameters<K, internal_np::X, self> Z(const K& k) const                                    \
  {                                                                                                \
    return Named_parameters<K, internal_np::X, self>(k, *this);                                    \
  }
#include <CGAL/Point_set_processing_ext/internal/parameters_interface.h>
#undef PSX_add_named_parameter
  /// \endcond
};

/// \ingroup PkgPointSetProcessingExtRef
/// The value of a named parameter that a front end may leave out at run time: an empty one
/// behaves exactly as if the parameter were not in the list (its default applies, and a
/// parameter that excludes another does not), a full one as the value itself.
///
/// CGAL decides at compile time whether a list holds a parameter, so a caller whose options
/// arrive at run time (a command line, a Python call) would otherwise write one call per
/// combination of given and left-out parameters. It serves the package's own scalar parameters
/// and `neighbor_radius`, `number_of_iterations`, `degree_fitting` and `random_seed` as the
/// package's functions read them; CGAL's own functions do not understand it.
/// \code
/// std::optional<double> radius = ...; // empty: the automatic radius
/// psx::mls_project_point_set<CGAL::Parallel_tag>(points,
///   psx::parameters::neighbor_radius(psx::Optional_parameter<double>{radius}));
/// \endcode
template <typename T>
struct Optional_parameter
{
  using value_type = T;   ///< the type of the value
  std::optional<T> value; ///< empty: as if the parameter were left out
};

/// Free functions that start a parameter list; see `Named_parameters`.
namespace parameters {

/// The empty parameter list, the default of every function of the package.
using Default_named_parameters = CGAL::parameters::Default_named_parameters;

/// Returns the empty parameter list.
inline Default_named_parameters default_values() { return Default_named_parameters(); }

/// \cond SKIP_IN_MANUAL
#define CGAL_add_named_parameter(X, Y, Z)                                                          \
  template <typename K>                                                                            \
  Named_parameters<K, CGAL::internal_np::X> Z(const K& k)                                          \
  {                                                                                                \
    return Named_parameters<K, CGAL::internal_np::X>(k);                                           \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define PSX_add_named_parameter(X, Y, Z)                                                           \
  template <typename K>                                                                            \
  Named_parameters<K, internal_np::X> Z(const K& k)                                                \
  {                                                                                                \
    return Named_parameters<K, internal_np::X>(k);                                                 \
  }
#include <CGAL/Point_set_processing_ext/internal/parameters_interface.h>
#undef PSX_add_named_parameter
/// \endcond

} // namespace parameters

/// \cond SKIP_IN_MANUAL
namespace internal {

template <typename T>
struct is_optional_parameter : std::false_type
{};
template <typename T>
struct is_optional_parameter<Optional_parameter<T>> : std::true_type
{};

/// The value of a named parameter, or `fallback` when the list does not hold it (or holds an
/// empty `Optional_parameter`).
template <typename NamedParameters, typename Tag, typename Default>
auto parameter_or(const NamedParameters& np, Tag tag, const Default& fallback)
{
  const auto& value = CGAL::parameters::get_parameter(np, tag);
  using Value = std::decay_t<decltype(value)>;
  if constexpr(is_optional_parameter<Value>::value) {
    using T = typename Value::value_type;
    return value.value ? *value.value : T(fallback);
  } else
    return CGAL::parameters::choose_parameter(value, fallback);
}

/// Whether the list holds a parameter of this tag (an empty `Optional_parameter` is no parameter).
template <typename NamedParameters, typename Tag>
bool has_parameter(const NamedParameters& np, Tag tag)
{
  if constexpr(CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value)
    return false;
  else {
    const auto& value = CGAL::parameters::get_parameter(np, tag);
    if constexpr(is_optional_parameter<std::decay_t<decltype(value)>>::value)
      return value.value.has_value();
    else
      return true;
  }
}

template <typename T>
struct is_point_set_3 : std::false_type
{};
template <typename Point, typename Vector>
struct is_point_set_3<CGAL::Point_set_3<Point, Vector>> : std::true_type
{};

/// Whether `points` has normals to read or write: a `normal_map` was passed, or `points` is a
/// `CGAL::Point_set_3` with its normal property (CGAL's helper assumes it is there: writing to
/// a point set without it would fail an assertion or crash).
template <typename PointRange, typename NamedParameters>
bool has_normals(const PointRange& points, const NamedParameters&)
{
  using NP_helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  if constexpr(!NP_helper::has_normal_map())
    return false;
  else if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::normal_t>::value)
    return true;
  else if constexpr(is_point_set_3<PointRange>::value)
    return points.has_normal_map();
  else
    return true;
}

} // namespace internal
/// \endcond

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_NAMED_PARAMETERS_H
