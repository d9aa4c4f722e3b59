// The time-limited GLPK and the CBC traits against programs solved by hand, and the report.
#include <CGAL/Point_set_processing_ext/mixed_integer_program_traits.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace psx = CGAL::Point_set_processing_ext;

namespace {

// Maximize 5a + 4b + 3c subject to 2a + 3b + c <= 4, 4a + b + 2c <= 11, 3a + 4b + 2c <= 8,
// a, b, c binary. By enumeration of the 8 choices: a = 1, b = 0, c = 1 (objective 8); the greedy
// a = b = 1 (9) breaks the first row. Offset 1 on the objective: 9.
template <typename Traits>
void knapsack(Traits& solver)
{
  using Variable = typename Traits::Variable;
  using Objective = typename Traits::Linear_objective;
  const auto x = solver.create_variables(3);
  for(Variable* v : x)
    v->set_variable_type(Variable::BINARY);
  const double rows[3][4] = {{2, 3, 1, 4}, {4, 1, 2, 11}, {3, 4, 2, 8}};
  for(const auto& row : rows) {
    auto* c = solver.create_constraint(-Variable::infinity(), row[3]);
    for(int i = 0; i < 3; ++i)
      c->add_coefficient(x[std::size_t(i)], row[i]);
  }
  Objective* objective = solver.create_objective(Objective::MAXIMIZE);
  objective->add_coefficient(x[0], 5.);
  objective->add_coefficient(x[1], 4.);
  objective->add_coefficient(x[2], 3.);
  objective->set_offset(1.);
}

// Minimize x + y with x + y >= 1.5, x - y == 0.5, x, y >= 0 continuous: x = 1, y = 0.5.
template <typename Traits>
void linear_program(Traits& solver)
{
  using Variable = typename Traits::Variable;
  using Objective = typename Traits::Linear_objective;
  auto* x = solver.create_variable(Variable::CONTINUOUS, 0.);
  auto* y = solver.create_variable(Variable::CONTINUOUS, 0.);
  auto* at_least = solver.create_constraint(1.5);
  at_least->add_coefficient(x, 1.);
  at_least->add_coefficient(y, 1.);
  auto* difference = solver.create_constraint(0.5, 0.5);
  difference->add_coefficient(x, 1.);
  difference->add_coefficient(y, -1.);
  Objective* objective = solver.create_objective(Objective::MINIMIZE);
  objective->add_coefficient(x, 1.);
  objective->add_coefficient(y, 1.);
}

// x integer in [0, 10] with 2x == 3: no integer solution.
template <typename Traits>
void infeasible(Traits& solver)
{
  using Variable = typename Traits::Variable;
  using Objective = typename Traits::Linear_objective;
  auto* x = solver.create_variable(Variable::INTEGER, 0., 10.);
  solver.create_constraint(3., 3.)->add_coefficient(x, 2.);
  solver.create_objective(Objective::MINIMIZE)->add_coefficient(x, 1.);
}

template <typename Traits>
void check_solver(const char* name)
{
  SECTION("a binary program: the optimum, its objective and the program's size")
  {
    psx::Mip_report report;
    const psx::Mip_solve_scope scope(60., &report);
    Traits solver;
    knapsack(solver);
    REQUIRE(solver.solve());
    CHECK(solver.solution() == std::vector<double>{1., 0., 1.});
    CHECK(report.status == psx::Mip_status::optimal);
    CHECK(report.solver == name);
    CHECK(report.objective == Approx(9.));
    CHECK(report.variables == 3);
    CHECK(report.integer_variables == 3);
    CHECK(report.constraints == 3);
    CHECK(report.seconds >= 0.);
    CHECK(report.seconds < 60.);
  }
  SECTION("a continuous program, with an equality row")
  {
    psx::Mip_report report;
    const psx::Mip_solve_scope scope(std::numeric_limits<double>::infinity(), &report);
    Traits solver;
    linear_program(solver);
    REQUIRE(solver.solve());
    CHECK(solver.solution()[0] == Approx(1.));
    CHECK(solver.solution()[1] == Approx(0.5));
    CHECK(report.status == psx::Mip_status::optimal);
    CHECK(report.objective == Approx(1.5));
  }
  SECTION("an infeasible program: false, status and message")
  {
    psx::Mip_report report;
    const psx::Mip_solve_scope scope(60., &report);
    Traits solver;
    infeasible(solver);
    CHECK_FALSE(solver.solve());
    CHECK(report.status == psx::Mip_status::infeasible);
    CHECK_FALSE(solver.error_message().empty());
    CHECK(report.message == solver.error_message());
    CHECK(std::isnan(report.objective));
  }
  SECTION("without a scope: no limit, no report, the same optimum")
  {
    Traits solver;
    knapsack(solver);
    REQUIRE(solver.solve());
    CHECK(solver.solution() == std::vector<double>{1., 0., 1.});
  }
}

} // namespace

TEST_CASE("Mip_solve_scope nests and refuses a budget that is not positive", "[mip]")
{
  psx::Mip_report outer_report, inner_report;
  {
    const psx::Mip_solve_scope outer(5., &outer_report);
    {
      const psx::Mip_solve_scope inner(2., &inner_report);
      CHECK(psx::Mip_solve_scope::current().seconds == 2.);
      CHECK(psx::Mip_solve_scope::current().report == &inner_report);
    }
    CHECK(psx::Mip_solve_scope::current().seconds == 5.);
    CHECK(psx::Mip_solve_scope::current().report == &outer_report);
  }
  CHECK(std::isinf(psx::Mip_solve_scope::current().seconds));
  CHECK(psx::Mip_solve_scope::current().report == nullptr);
  CHECK_THROWS_AS(psx::Mip_solve_scope(0.), std::invalid_argument);
  CHECK_THROWS_AS(psx::Mip_solve_scope(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  CHECK(std::string(psx::to_string(psx::Mip_status::feasible_at_time_limit)) == "feasible at time limit");
}

#if defined(CGAL_USE_GLPK)
TEST_CASE("GLPK_time_limited_traits solves programs solved by hand", "[mip]")
{
  check_solver<psx::GLPK_time_limited_traits<double>>("GLPK");
}
#endif

#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC)
TEST_CASE("CBC_traits solves programs solved by hand", "[mip]")
{
  check_solver<psx::CBC_traits<double>>("CBC");
}
#endif
