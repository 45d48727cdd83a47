// The Eigen solvers of the pressure system: all rows on one rank.
#include "linear_solver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace pipedomain {

namespace {

  using Matrix = Eigen::SparseMatrix<double>;
  using Clock = std::chrono::steady_clock;

  double seconds_since(Clock::time_point t0)
  {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  // The system as an Eigen matrix, filled straight from its compressed rows: the matrix is
  // symmetric, so row r of the system (columns sorted) is column r of the compressed-column
  // Eigen matrix, entry for entry.
  Matrix to_eigen(const PressureSystem &sys)
  {
    const int nnz = sys.ptr[sys.n];
    Matrix m(sys.n, sys.n);
    m.resizeNonZeros(nnz);
    std::copy(sys.ptr.begin(), sys.ptr.begin() + sys.n + 1, m.outerIndexPtr());
    for (int e = 0; e < nnz; ++e) {
      const std::int64_t c = sys.col[e] - sys.row0;
      if (c < 0 || c >= sys.n)
        throw std::invalid_argument("eigen solver: a column on another rank");
      m.innerIndexPtr()[e] = static_cast<int>(c);
    }
    std::copy(sys.val.begin(), sys.val.begin() + nnz, m.valuePtr());
    return m;
  }

  SolveReport empty_system()
  {
    SolveReport rep;
    rep.converged = true;
    return rep;
  }

  void need_one_rank(MPI_Comm comm)
  {
    int size = 1;
    MPI_Comm_size(comm, &size);
    if (size != 1) throw std::invalid_argument("the Eigen solvers run on one rank; use hypre");
  }

  // Sparse Cholesky: the symbolic analysis is kept while the sparsity pattern is unchanged
  // (between rebuilds of the network), only the numeric factorisation is redone.
  class EigenLdlt : public LinearSolver {
   public:
    SolveReport solve(const PressureSystem &sys, std::vector<double> &y) override
    {
      SolveReport rep;
      if (sys.n == 0) return empty_system();
      const auto t0 = Clock::now();
      // symbolic analysis while the pattern holds; the numeric factorisation while the
      // values hold too (a flow-only run: every update is a back-substitution)
      if (sys.ptr != ptr || sys.col != col) {
        a = to_eigen(sys);
        ldlt.analyzePattern(a);
        ptr = sys.ptr;
        col = sys.col;
        val.clear();
      }
      if (sys.val != val) {
        // column r of the matrix is row r of the system, in the same (sorted) order
        std::copy(sys.val.begin(), sys.val.end(), a.valuePtr());
        ldlt.factorize(a);
        val = sys.val;
      }
      rep.setup_s = seconds_since(t0);
      const auto t1 = Clock::now();
      if (ldlt.info() == Eigen::Success) {
        const Eigen::Map<const Eigen::VectorXd> b(sys.rhs.data(), sys.n);
        Eigen::VectorXd x = ldlt.solve(b);
        y.assign(x.data(), x.data() + sys.n);
        rep.residual = relative_residual(sys, y);
        rep.converged = std::isfinite(rep.residual);
      }
      rep.iterations = 1;
      rep.solve_s = seconds_since(t1);
      return rep;
    }

   private:
    Eigen::SimplicialLDLT<Matrix> ldlt;
    Matrix a; // the system's matrix, compressed: its values are the system's entries
    std::vector<int> ptr;
    std::vector<std::int64_t> col;
    std::vector<double> val;
  };

  class EigenCg : public LinearSolver {
   public:
    explicit EigenCg(const SolveSettings &s) : settings(s) {}
    SolveReport solve(const PressureSystem &sys, std::vector<double> &y) override
    {
      SolveReport rep;
      if (sys.n == 0) return empty_system();
      const auto t0 = Clock::now();
      const Matrix a = to_eigen(sys);
      Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper,
                               Eigen::IncompleteCholesky<double>>
          cg;
      cg.setTolerance(settings.tolerance);
      cg.setMaxIterations(settings.max_iterations);
      cg.compute(a);
      rep.setup_s = seconds_since(t0);
      const auto t1 = Clock::now();
      if (cg.info() == Eigen::Success) {
        const Eigen::Map<const Eigen::VectorXd> b(sys.rhs.data(), sys.n);
        const Eigen::Map<const Eigen::VectorXd> g(y.data(), sys.n);
        Eigen::VectorXd x = cg.solveWithGuess(b, g);
        y.assign(x.data(), x.data() + sys.n);
        rep.iterations = static_cast<int>(cg.iterations());
        rep.residual = relative_residual(sys, y);
        rep.converged = cg.info() == Eigen::Success;
      }
      rep.solve_s = seconds_since(t1);
      return rep;
    }

   private:
    SolveSettings settings;
  };

} // namespace

std::unique_ptr<LinearSolver> make_eigen_ldlt(MPI_Comm comm, const SolveSettings &)
{
  need_one_rank(comm);
  return std::make_unique<EigenLdlt>();
}

std::unique_ptr<LinearSolver> make_eigen_cg(MPI_Comm comm, const SolveSettings &s)
{
  need_one_rank(comm);
  return std::make_unique<EigenCg>(s);
}

} // namespace pipedomain
