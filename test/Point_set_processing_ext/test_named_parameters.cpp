// The package's named parameters chain with CGAL's in one list, in any order.
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>
#include <CGAL/Point_set_processing_ext/mls_projection.h>
#include <CGAL/Point_set_processing_ext/nvt_denoise_point_set.h>

#include <CGAL/Point_set_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <catch2/catch.hpp>

namespace psx = CGAL::Point_set_processing_ext;

TEST_CASE("package and CGAL parameters mix in one chain", "[named_parameters]")
{
  using CGAL::parameters::get_parameter;
  const auto np = psx::parameters::sigmoid_a(0.25).point_map(42).k_max(17u).geom_traits(3.5);
  REQUIRE(get_parameter(np, psx::internal_np::sigmoid_a) == 0.25);
  REQUIRE(get_parameter(np, CGAL::internal_np::point_map) == 42);
  REQUIRE(get_parameter(np, psx::internal_np::k_max) == 17u);
  REQUIRE(get_parameter(np, CGAL::internal_np::geom_traits) == 3.5);
  REQUIRE(psx::internal::has_parameter(np, psx::internal_np::sigmoid_a));
  REQUIRE_FALSE(psx::internal::has_parameter(np, psx::internal_np::sigmoid_b));
  REQUIRE(psx::internal::parameter_or(np, psx::internal_np::sigmoid_b, 2.0) == 2.0);
  REQUIRE(psx::internal::parameter_or(np, psx::internal_np::sigmoid_a, 2.0) == 0.25);
}

TEST_CASE("the mixed list is accepted by CGAL's own helpers", "[named_parameters]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_set = CGAL::Point_set_3<Kernel::Point_3>;
  Point_set points;
  points.add_normal_map();
  points.insert(Kernel::Point_3(1, 2, 3));
  const auto np = psx::parameters::sigmoid_b(4.).normal_map(points.normal_map());
  using NP_helper = CGAL::Point_set_processing_3_np_helper<Point_set, decltype(np)>;
  static_assert(NP_helper::has_normal_map(), "the normal map is visible to CGAL");
  REQUIRE(get(NP_helper::get_point_map(points, np), *points.begin()) == Kernel::Point_3(1, 2, 3));
}

TEST_CASE("an empty Optional_parameter is a left-out parameter, a full one the value", "[named_parameters]")
{
  const psx::Optional_parameter<double> empty{}, full{{0.25}};
  const auto with_empty = psx::parameters::sigmoid_a(empty);
  const auto with_full = psx::parameters::sigmoid_a(full);
  REQUIRE_FALSE(psx::internal::has_parameter(with_empty, psx::internal_np::sigmoid_a));
  REQUIRE(psx::internal::has_parameter(with_full, psx::internal_np::sigmoid_a));
  REQUIRE(psx::internal::parameter_or(with_empty, psx::internal_np::sigmoid_a, 2.0) == 2.0);
  REQUIRE(psx::internal::parameter_or(with_full, psx::internal_np::sigmoid_a, 2.0) == 0.25);

  // The package's checks see the same: a parameter that excludes another is only refused when
  // the other one is really there, and a resolved default is the one of the left-out parameter.
  const psx::Optional_parameter<double> no_tau{}, tau{{0.3}};
  REQUIRE_NOTHROW(psx::check_nvt_parameters(psx::parameters::nvt_automatic_tau(true).nvt_tau(no_tau)));
  REQUIRE_THROWS_WITH(psx::check_nvt_parameters(psx::parameters::nvt_automatic_tau(true).nvt_tau(tau)),
                      Catch::Contains("nvt_tau"));
  const auto automatic = psx::internal::mls_options(psx::parameters::neighbor_radius(empty));
  REQUIRE_FALSE(automatic.radius);
  REQUIRE(automatic.adaptive == psx::defaults::mls_adaptive_radius);
  const auto given = psx::internal::mls_options(psx::parameters::neighbor_radius(full));
  REQUIRE(given.radius == 0.25);
  REQUIRE_FALSE(given.adaptive); // a given radius is not adapted, as with neighbor_radius(0.25)
}
