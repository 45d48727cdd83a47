/* FIX_PIPEDOMAIN core: solvers of the scaled pressure system (pressure_system.h).

   One interface and one table: adding a solver is one class and one row in
   linear_solver.cpp. A solver is made for a communicator; the Eigen solvers need all rows on
   one rank, hypre's PCG + BoomerAMG takes rows spread over any number of ranks. */

#ifndef PIPEDOMAIN_LINEAR_SOLVER_H
#define PIPEDOMAIN_LINEAR_SOLVER_H

#include "pressure_system.h"

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace pipedomain {

struct SolveSettings {
  double tolerance = 1e-10; // on ||rhs - B y|| / ||rhs|| of the scaled system
  int max_iterations = 1000;
};

struct SolveReport {
  int iterations = 0;    // 1 for a direct solve
  double residual = 0.0; // final relative residual of the scaled system
  double setup_s = 0.0;  // factorisation or preconditioner set-up (s)
  double solve_s = 0.0;  // iterations or back-substitution (s)
  bool converged = false;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  // y: the first guess on entry (sys.guess is a good one), the solution on return
  virtual SolveReport solve(const PressureSystem &sys, std::vector<double> &y) = 0;
};

struct SolverEntry {
  const char *name;
  const char *summary;
  bool distributed; // takes rows on several ranks
  std::unique_ptr<LinearSolver> (*create)(MPI_Comm, const SolveSettings &);
};

const std::vector<SolverEntry> &linear_solvers();
// the entry of that name, or null
const SolverEntry *find_linear_solver(const std::string &name);

std::unique_ptr<LinearSolver> make_eigen_ldlt(MPI_Comm, const SolveSettings &);
std::unique_ptr<LinearSolver> make_eigen_cg(MPI_Comm, const SolveSettings &);
std::unique_ptr<LinearSolver> make_hypre_amg_pcg(MPI_Comm, const SolveSettings &);

} // namespace pipedomain

#endif
