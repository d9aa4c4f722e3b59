// The package's named parameters chain with CGAL's in one list, in any order.
#include <CGAL/Point_set_processing_ext/internal/named_parameters.h>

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
