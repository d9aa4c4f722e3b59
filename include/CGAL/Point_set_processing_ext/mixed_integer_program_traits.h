// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_MIXED_INTEGER_PROGRAM_TRAITS_H
#define CGAL_POINT_SET_PROCESSING_EXT_MIXED_INTEGER_PROGRAM_TRAITS_H

/// \file mixed_integer_program_traits.h
/// Solvers for CGAL's `Mixed_integer_program_traits` interface (the one PolyFit,
/// `CGAL::Polygonal_surface_reconstruction`, formulates its program on) that stop at a time
/// budget and report what they did: GLPK (`CGAL_USE_GLPK`) and COIN-OR CBC
/// (`CGAL_POINT_SET_PROCESSING_EXT_USE_CBC`). CGAL 5.5's own GLPK traits have no time limit, and
/// its other solver, SCIP, is not packaged by Debian.
///
/// PolyFit builds its solver itself, by default construction, inside `reconstruct()`; the budget
/// and the report therefore reach it through a `Mip_solve_scope` that lives on the calling thread
/// around that call.

#include <CGAL/Mixed_integer_program_traits.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(CGAL_USE_GLPK)
#include <glpk.h>
#endif
#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC)
#include <coin/Cbc_C_Interface.h>
#endif

namespace CGAL {
namespace Point_set_processing_ext {

/// \ingroup PkgPointSetProcessingExtVsa
/// The mixed-integer solvers of the package.
enum class Mip_solver {
  /// COIN-OR CBC (`CBC_traits`). The default: on PolyFit's program for the 19 planes of CGAL's
  /// scanned building, 0.25 s against GLPK's 21.5 s, to the same optimum (design_notes.md).
  cbc,
  glpk ///< GLPK (`GLPK_time_limited_traits`)
};

/// \ingroup PkgPointSetProcessingExtVsa
/// Whether `solver` is compiled in (`CGAL_POINT_SET_PROCESSING_EXT_USE_CBC`, `CGAL_USE_GLPK`).
constexpr bool is_available(Mip_solver solver)
{
#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC)
  if(solver == Mip_solver::cbc)
    return true;
#endif
#if defined(CGAL_USE_GLPK)
  if(solver == Mip_solver::glpk)
    return true;
#endif
  return (void)solver, false;
}

/// \ingroup PkgPointSetProcessingExtVsa
/// The name of a solver: "CBC" or "GLPK".
inline const char* to_string(Mip_solver solver) { return solver == Mip_solver::cbc ? "CBC" : "GLPK"; }

namespace defaults {
/// The solver of PolyFit's program when `vsa_mip_solver` is not given.
constexpr Mip_solver vsa_mip_solver = Mip_solver::cbc;
} // namespace defaults

/// \ingroup PkgPointSetProcessingExtVsa
/// How a solve ended.
enum class Mip_status {
  optimal,                ///< proven optimal
  feasible_at_time_limit, ///< the budget ran out; the best feasible solution found is returned
  no_solution_in_time,    ///< the budget ran out before a feasible solution was found
  infeasible,             ///< the program has no feasible solution
  failed                  ///< the solver failed (see `Mip_report::message`), or was never called
};

/// \ingroup PkgPointSetProcessingExtVsa
/// The name of a status, as `psx vsa --json` prints it: "optimal", "feasible at time limit",
/// "no solution in time", "infeasible" or "failed".
inline const char* to_string(Mip_status status)
{
  switch(status) {
  case Mip_status::optimal: return "optimal";
  case Mip_status::feasible_at_time_limit: return "feasible at time limit";
  case Mip_status::no_solution_in_time: return "no solution in time";
  case Mip_status::infeasible: return "infeasible";
  case Mip_status::failed: break;
  }
  return "failed";
}

/// \ingroup PkgPointSetProcessingExtVsa
/// What one solve did.
struct Mip_report
{
  Mip_status status = Mip_status::failed; ///< how it ended
  std::string solver;                     ///< "GLPK" or "CBC"
  double seconds = 0.;                    ///< wall-clock time of the solve, building the program included
  std::size_t variables = 0;              ///< columns of the program
  std::size_t integer_variables = 0;      ///< of which integer or binary
  std::size_t constraints = 0;            ///< rows of the program
  double objective = std::numeric_limits<double>::quiet_NaN(); ///< of the solution returned, offset included
  std::string message;                    ///< the solver's reason when `status` is `failed`
};

/// \ingroup PkgPointSetProcessingExtVsa
/// While an object of this class lives, the package's solvers constructed on the same thread
/// stop after `seconds` of search and write their `Mip_report` to `report` (if not null).
/// Scopes nest: the innermost one counts, and the outer one is restored when it ends.
/// Throws `std::invalid_argument` if `seconds` is not positive (infinity: no limit).
class Mip_solve_scope
{
public:
  /// \cond SKIP_IN_MANUAL
  struct Settings
  {
    double seconds = std::numeric_limits<double>::infinity();
    Mip_report* report = nullptr;
  };
  static Settings& current()
  {
    thread_local Settings settings;
    return settings;
  }
  /// \endcond

  explicit Mip_solve_scope(double seconds, Mip_report* report = nullptr) : m_outer(current())
  {
    if(!(seconds > 0.))
      throw std::invalid_argument("Mip_solve_scope: `seconds` must be > 0 (infinity: no limit)");
    current() = Settings{seconds, report};
  }
  ~Mip_solve_scope() { current() = m_outer; }
  Mip_solve_scope(const Mip_solve_scope&) = delete;
  Mip_solve_scope& operator=(const Mip_solve_scope&) = delete;

private:
  Settings m_outer;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// The program in the arrays both solvers read: the columns' bounds, integrality and objective,
// the rows' bounds and coefficients (compressed by row). Bounds at or beyond CGAL's infinity
// (1e20) become +-infinity of double.
struct Mip_arrays
{
  std::vector<double> column_lower, column_upper, cost;
  std::vector<char> is_integer;
  std::vector<double> row_lower, row_upper;
  std::vector<std::size_t> row_start; // rows + 1 entries
  std::vector<int> row_column;
  std::vector<double> row_value;
  bool minimize = true;
  double offset = 0.;
  std::size_t integer_count = 0;
};

template <typename FT>
Mip_arrays mip_arrays(const CGAL::Mixed_integer_program_traits<FT>& program)
{
  using Base = CGAL::Mixed_integer_program_traits<FT>;
  using Variable = typename Base::Variable;
  using Objective = typename Base::Linear_objective;
  const double infinity = std::numeric_limits<double>::infinity();
  const auto bound = [&](FT value) {
    return value <= -Variable::infinity() ? -infinity : value >= Variable::infinity() ? infinity : double(value);
  };
  Mip_arrays a;
  const auto& variables = const_cast<Base&>(program).variables();
  for(const Variable* v : variables) {
    FT lower, upper;
    v->get_bounds(lower, upper);
    a.column_lower.push_back(bound(lower));
    a.column_upper.push_back(bound(upper));
    const bool integer = v->variable_type() != Variable::CONTINUOUS;
    a.is_integer.push_back(char(integer));
    a.integer_count += std::size_t(integer);
  }
  a.cost.assign(variables.size(), 0.);
  if(const Objective* objective = program.objective()) {
    for(const auto& [variable, coefficient] : objective->coefficients())
      a.cost[std::size_t(variable->index())] = double(coefficient);
    a.minimize = objective->sense() == Objective::MINIMIZE;
    a.offset = double(objective->offset());
  }
  a.row_start.push_back(0);
  for(const auto* c : const_cast<Base&>(program).constraints()) {
    FT lower, upper;
    c->get_bounds(lower, upper);
    // A constraint's own offset moves its bounds: lower <= a.x + offset <= upper.
    a.row_lower.push_back(bound(lower) - double(c->offset()));
    a.row_upper.push_back(bound(upper) - double(c->offset()));
    for(const auto& [variable, coefficient] : c->coefficients()) {
      a.row_column.push_back(variable->index());
      a.row_value.push_back(double(coefficient));
    }
    a.row_start.push_back(a.row_column.size());
  }
  return a;
}

// The traits' shared part: the settings taken at construction, and solve(), which turns the
// program into `Mip_arrays`, has the solver's run() solve them, stores the solution and writes
// the report once.
template <typename FT>
class Reporting_mip_traits : public CGAL::Mixed_integer_program_traits<FT>
{
public:
  bool solve() final
  {
    const auto start = std::chrono::steady_clock::now();
    Base::error_message_.clear();
    Mip_report report;
    report.solver = solver_name();
    const Mip_arrays a = mip_arrays<FT>(*this);
    report.variables = a.cost.size();
    report.integer_variables = a.integer_count;
    report.constraints = a.row_lower.size();
    const std::vector<double> solution = run(a, report);
    const bool solved = !solution.empty();
    if(solved) {
      Base::result_.assign(a.cost.size(), FT(0));
      double objective = a.offset;
      for(std::size_t i = 0; i < a.cost.size(); ++i) {
        const double x = a.is_integer[i] ? std::round(solution[i]) : solution[i];
        Base::result_[i] = FT(x);
        Base::variables_[i]->set_solution_value(FT(x));
        objective += a.cost[i] * x;
      }
      report.objective = objective;
    }
    else if(Base::error_message_.empty())
      Base::error_message_ = std::string(report.solver) + ": " + to_string(report.status);
    report.message = Base::error_message_;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(m_settings.report)
      *m_settings.report = report;
    return solved;
  }

protected:
  using Base = CGAL::Mixed_integer_program_traits<FT>;

  virtual const char* solver_name() const = 0;
  // Solves `a`: sets `report.status` (and `error_message_` when it is `failed`) and returns one
  // value per column, or nothing when there is no solution to use.
  virtual std::vector<double> run(const Mip_arrays& a, Mip_report& report) = 0;

  // The time budget of the scope the traits were constructed in, in seconds (infinity: none).
  double budget() const { return m_settings.seconds; }

private:
  Mip_solve_scope::Settings m_settings = Mip_solve_scope::current();
};

} // namespace internal
/// \endcond

#if defined(CGAL_USE_GLPK) || defined(DOXYGEN_RUNNING)
/// \ingroup PkgPointSetProcessingExtVsa
/// A model of CGAL's `MixedIntegerProgramTraits` on GLPK's branch and cut (`glp_intopt`, with its
/// presolver), like CGAL's `GLPK_mixed_integer_program_traits` but with the time budget of the
/// enclosing `Mip_solve_scope` (GLPK's `tm_lim`). When the budget runs out with a feasible
/// solution, `solve()` returns true with that solution. Needs `CGAL_USE_GLPK` (CMake: the
/// target `CGAL::GLPK_support`).
template <typename FT = double>
class GLPK_time_limited_traits : public internal::Reporting_mip_traits<FT>
{
  using Base = internal::Reporting_mip_traits<FT>;

protected:
  const char* solver_name() const override { return "GLPK"; }

  std::vector<double> run(const internal::Mip_arrays& a, Mip_report& report) override
  {
    glp_prob* lp = glp_create_prob();
    const int columns = int(a.cost.size()), rows = int(a.row_lower.size());
    glp_add_cols(lp, columns);
    for(int i = 0; i < columns; ++i) {
      glp_set_col_kind(lp, i + 1, a.is_integer[i] ? GLP_IV : GLP_CV);
      glp_set_col_bnds(lp, i + 1, bound_type(a.column_lower[i], a.column_upper[i]), finite(a.column_lower[i]),
                       finite(a.column_upper[i]));
      glp_set_obj_coef(lp, i + 1, a.cost[i]);
    }
    glp_add_rows(lp, rows);
    std::vector<int> index(1);
    std::vector<double> value(1);
    for(int r = 0; r < rows; ++r) {
      index.resize(1);
      value.resize(1); // GLPK's arrays start at 1
      for(std::size_t k = a.row_start[r]; k < a.row_start[r + 1]; ++k) {
        index.push_back(a.row_column[k] + 1);
        value.push_back(a.row_value[k]);
      }
      glp_set_mat_row(lp, r + 1, int(index.size()) - 1, index.data(), value.data());
      glp_set_row_bnds(lp, r + 1, bound_type(a.row_lower[r], a.row_upper[r]), finite(a.row_lower[r]),
                       finite(a.row_upper[r]));
    }
    glp_set_obj_dir(lp, a.minimize ? GLP_MIN : GLP_MAX);

    std::vector<double> solution;
    int status;
    if(a.integer_count == 0) {
      glp_smcp parm;
      glp_init_smcp(&parm);
      parm.msg_lev = GLP_MSG_OFF;
      parm.tm_lim = time_limit_ms();
      status = glp_simplex(lp, &parm);
      const bool solved = status == 0 && glp_get_status(lp) == GLP_OPT;
      report.status = solved ? Mip_status::optimal : glp_get_status(lp) == GLP_NOFEAS ? Mip_status::infeasible
                                                   : status == GLP_ETMLIM ? Mip_status::no_solution_in_time
                                                                          : Mip_status::failed;
      if(solved)
        for(int i = 0; i < columns; ++i)
          solution.push_back(glp_get_col_prim(lp, i + 1));
    }
    else {
      glp_iocp parm;
      glp_init_iocp(&parm);
      parm.msg_lev = GLP_MSG_OFF;
      parm.presolve = GLP_ON;
      parm.tm_lim = time_limit_ms();
      status = glp_intopt(lp, &parm);
      const int found = glp_mip_status(lp);
      if(found == GLP_OPT || found == GLP_FEAS) {
        report.status = status == GLP_ETMLIM || found == GLP_FEAS ? Mip_status::feasible_at_time_limit
                                                                  : Mip_status::optimal;
        for(int i = 0; i < columns; ++i)
          solution.push_back(glp_mip_col_val(lp, i + 1));
      }
      else
        report.status = found == GLP_NOFEAS || status == GLP_ENOPFS ? Mip_status::infeasible
                        : status == GLP_ETMLIM                      ? Mip_status::no_solution_in_time
                                                                    : Mip_status::failed;
    }
    if(report.status == Mip_status::failed)
      Base::error_message_ = "GLPK: " + std::string(status == 0 ? "no optimal solution" : "error code ") +
                             (status == 0 ? "" : std::to_string(status));
    glp_delete_prob(lp);
    return solution;
  }

private:
  static int bound_type(double lower, double upper)
  {
    const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
    if(has_lower && has_upper)
      return lower == upper ? GLP_FX : GLP_DB;
    return has_lower ? GLP_LO : has_upper ? GLP_UP : GLP_FR;
  }
  static double finite(double bound) { return std::isfinite(bound) ? bound : 0.; }
  // GLPK's limit is an int of milliseconds; INT_MAX (24 days) stands for none.
  int time_limit_ms() const
  {
    const double ms = Base::budget() * 1000.;
    return ms < double(std::numeric_limits<int>::max()) ? (std::max)(1, int(ms)) : std::numeric_limits<int>::max();
  }
};
#endif

#if defined(CGAL_POINT_SET_PROCESSING_EXT_USE_CBC) || defined(DOXYGEN_RUNNING)
/// \ingroup PkgPointSetProcessingExtVsa
/// A model of CGAL's `MixedIntegerProgramTraits` on COIN-OR CBC (its C interface, one thread),
/// with the time budget of the enclosing `Mip_solve_scope`. When the budget runs out with a
/// feasible solution, `solve()` returns true with that solution. Needs
/// `CGAL_POINT_SET_PROCESSING_EXT_USE_CBC` and CBC (Debian's `coinor-libcbc-dev`; CMake: the
/// package's target `CGAL::Point_set_processing_ext_MIP` sets both up).
template <typename FT = double>
class CBC_traits : public internal::Reporting_mip_traits<FT>
{
  using Base = internal::Reporting_mip_traits<FT>;

protected:
  const char* solver_name() const override { return "CBC"; }

  std::vector<double> run(const internal::Mip_arrays& a, Mip_report& report) override
  {
    const std::size_t columns = a.cost.size(), rows = a.row_lower.size();
    // CBC loads the matrix by column: transpose the rows.
    std::vector<CoinBigIndex> column_start(columns + 1, 0);
    for(int c : a.row_column)
      ++column_start[std::size_t(c) + 1];
    for(std::size_t c = 0; c < columns; ++c)
      column_start[c + 1] += column_start[c];
    std::vector<int> row_of(a.row_column.size());
    std::vector<double> value_of(a.row_column.size());
    std::vector<CoinBigIndex> next(column_start.begin(), column_start.end() - 1);
    for(std::size_t r = 0; r < rows; ++r)
      for(std::size_t k = a.row_start[r]; k < a.row_start[r + 1]; ++k) {
        const CoinBigIndex at = next[std::size_t(a.row_column[k])]++;
        row_of[std::size_t(at)] = int(r);
        value_of[std::size_t(at)] = a.row_value[k];
      }
    const auto cbc_bounds = [](std::vector<double> b) {
      for(double& x : b)
        if(!std::isfinite(x))
          x = x > 0 ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::max();
      return b;
    };
    const std::vector<double> column_lower = cbc_bounds(a.column_lower), column_upper = cbc_bounds(a.column_upper);
    const std::vector<double> row_lower = cbc_bounds(a.row_lower), row_upper = cbc_bounds(a.row_upper);

    Cbc_Model* model = Cbc_newModel();
    Cbc_loadProblem(model, int(columns), int(rows), column_start.data(), row_of.data(), value_of.data(),
                    column_lower.data(), column_upper.data(), a.cost.data(), row_lower.data(), row_upper.data());
    for(std::size_t c = 0; c < columns; ++c)
      if(a.is_integer[c])
        Cbc_setInteger(model, int(c));
    Cbc_setObjSense(model, a.minimize ? 1. : -1.);
    Cbc_setLogLevel(model, 0);
    Cbc_setParameter(model, "threads", "1");
    if(std::isfinite(Base::budget())) {
      // CBC counts CPU seconds unless told otherwise, and on a loaded machine the search then
      // ran past the budget: PolyFit on a VSA of the kitten with a 10 s budget, with a build on
      // both cores, stopped after 18.5 s; with elapsed time, after 9.8 s.
      Cbc_setParameter(model, "timeMode", "elapsed");
      Cbc_setMaximumSeconds(model, Base::budget());
    }
    const int code = Cbc_solve(model);
    const double* best = Cbc_getColSolution(model);
    const bool optimal = Cbc_isProvenOptimal(model) != 0;
    const bool out_of_time = Cbc_isSecondsLimitReached(model) != 0;
    const bool has_solution = optimal || (out_of_time && Cbc_numberSavedSolutions(model) > 0);
    report.status = optimal                     ? Mip_status::optimal
                    : Cbc_isProvenInfeasible(model) ? Mip_status::infeasible
                    : out_of_time               ? (has_solution ? Mip_status::feasible_at_time_limit
                                                                : Mip_status::no_solution_in_time)
                                                : Mip_status::failed;
    if(report.status == Mip_status::failed)
      Base::error_message_ = "CBC: stopped with status " + std::to_string(Cbc_status(model)) + "/" +
                             std::to_string(Cbc_secondaryStatus(model)) + " (solve returned " + std::to_string(code) + ")";
    std::vector<double> solution;
    if(has_solution && best)
      solution.assign(best, best + columns);
    Cbc_deleteModel(model);
    return solution;
  }
};
#endif

} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_MIXED_INTEGER_PROGRAM_TRAITS_H
