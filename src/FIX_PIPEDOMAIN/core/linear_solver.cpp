#include "linear_solver.h"

namespace pipedomain {

const std::vector<SolverEntry> &linear_solvers()
{
  static const std::vector<SolverEntry> table = {
      {"eigen", "sparse Cholesky (Eigen SimplicialLDLT), symbolic factorisation reused", false,
       make_eigen_ldlt},
      {"eigen/cg", "conjugate gradients with incomplete Cholesky (Eigen)", false, make_eigen_cg},
      {"hypre", "PCG with a BoomerAMG V-cycle (hypre IJ interface), any number of ranks", true,
       make_hypre_amg_pcg},
  };
  return table;
}

const SolverEntry *find_linear_solver(const std::string &name)
{
  for (const auto &e : linear_solvers())
    if (name == e.name) return &e;
  return nullptr;
}

} // namespace pipedomain
