#include "planners/milp/cbc_solve.hpp"

#include <CbcModel.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <cmath>

namespace uavca {

// Under valgrind (-DUAVCA_MEMCHECK=ON) everything runs some tens of times slower, and the
// wall-clock safety net stretches 60-fold with it, as the tests' time limits do: so it stays
// far behind the node budget there too, and never decides a plan.
#ifdef UAVCA_WALL_CLOCK_STRETCH
constexpr double kWallClockStretch = UAVCA_WALL_CLOCK_STRETCH;
#else
constexpr double kWallClockStretch = 1.0;
#endif

namespace {

// CLP's infinity is a large finite number; ours is the IEEE one.
double to_coin(double bound, double infinity) { return std::clamp(bound, -infinity, infinity); }

}  // namespace

MipSolution solve_with_cbc(const MixedIntegerProgram& program, const MipLimits& limits,
                           std::span<const double> start) {
  const int columns = program.columns();
  const int rows = program.rows();

  OsiClpSolverInterface lp;
  lp.messageHandler()->setLogLevel(0);
  const double inf = lp.getInfinity();

  std::vector<int> lengths(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    lengths[std::size_t(r)] =
        program.row_starts()[std::size_t(r) + 1] - program.row_starts()[std::size_t(r)];
  }
  // Row-ordered: the major dimension is the rows, the minor the columns.
  const CoinPackedMatrix matrix(false, columns, rows, CoinBigIndex(program.row_columns().size()),
                                program.row_coefficients().data(), program.row_columns().data(),
                                program.row_starts().data(), lengths.data());
  std::vector<double> col_lo(program.column_lower()), col_hi(program.column_upper());
  std::vector<double> row_lo(program.row_lower()), row_hi(program.row_upper());
  for (auto* bounds : {&col_lo, &col_hi, &row_lo, &row_hi}) {
    for (double& b : *bounds) b = to_coin(b, inf);
  }
  lp.loadProblem(matrix, col_lo.data(), col_hi.data(), program.cost().data(), row_lo.data(),
                 row_hi.data());
  for (int c = 0; c < columns; ++c) {
    if (program.is_integer(c)) lp.setInteger(c);
  }

  CbcModel model(lp);  // works on its own copy of the LP
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setMaximumNodes(limits.node_limit);
  // No strong branching: each of its trial solves costs as much as a node, and the budget is
  // a few dozen nodes; pseudo-costs learnt on the way branch about as well here.
  model.setNumberStrong(0);
  model.setNumberBeforeTrust(0);
  // Wall-clock time: CBC's default, process CPU time, counts every thread of a parallel study.
  model.setUseElapsedTime(true);
  model.setMaximumSeconds(limits.time_limit_ms / 1000.0 * kWallClockStretch);
  if (!start.empty() && int(start.size()) == columns) {
    // The caller checked it (CBC's own check would solve one more LP); CBC's objective has no
    // constant.
    model.setBestSolution(start.data(), columns,
                          program.objective(start) - program.objective_constant(), false);
  }
  model.branchAndBound();

  MipSolution out;
  out.nodes = std::size_t(std::max(0, model.getNodeCount()));
  const double* best = model.bestSolution();
  if (best != nullptr) {
    out.values.assign(best, best + columns);
    out.objective = program.objective(out.values);
    out.outcome = model.isProvenOptimal() ? MipOutcome::kOptimal : MipOutcome::kStoppedWithSolution;
  } else {
    out.outcome =
        model.isProvenInfeasible() ? MipOutcome::kInfeasible : MipOutcome::kStoppedWithoutSolution;
  }
  return out;
}

}  // namespace uavca
