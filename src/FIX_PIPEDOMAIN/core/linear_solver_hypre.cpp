// hypre's PCG preconditioned by one BoomerAMG V-cycle, through the IJ interface: the rows of
// each rank are its free domains, numbered contiguously across ranks.
//
// PCG runs on the scaled system B = S A S (S = D^-1/2), so that its criterion ||r|| / ||b||
// weighs every domain alike. The V-cycle is built on A itself, normalised by its largest
// entry, and applied as S^-1 AMG(A) S^-1, which is B^-1 where AMG(A) is A^-1. AMG built on B
// needs 60 iterations on a 1e5-domain packing where AMG on A needs 8: classical coarsening
// interpolates constants, A's smooth error, while B's smooth error is D^1/2 times that.
#include "linear_solver.h"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
// the local values of a ParVector (the preconditioner scales them pointwise)
#include <_hypre_parcsr_mv.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pipedomain {

namespace {

  using Clock = std::chrono::steady_clock;

  double seconds_since(Clock::time_point t0)
  {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  HYPRE_BigInt big(std::int64_t v)
  {
    if (v > std::numeric_limits<HYPRE_BigInt>::max())
      throw std::overflow_error("hypre: more domains than its index type holds");
    return static_cast<HYPRE_BigInt>(v);
  }

  HYPRE_IJVector make_vector(MPI_Comm comm, HYPRE_BigInt lo, HYPRE_BigInt hi,
                             const std::vector<HYPRE_BigInt> &rows, const std::vector<double> &v)
  {
    HYPRE_IJVector vec;
    HYPRE_IJVectorCreate(comm, lo, hi, &vec);
    HYPRE_IJVectorSetObjectType(vec, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(vec);
    if (!rows.empty())
      HYPRE_IJVectorSetValues(vec, static_cast<HYPRE_Int>(rows.size()), rows.data(), v.data());
    HYPRE_IJVectorAssemble(vec);
    return vec;
  }

  HYPRE_IJMatrix make_matrix(MPI_Comm comm, const PressureSystem &sys,
                             std::vector<HYPRE_BigInt> &rows, std::vector<HYPRE_BigInt> &cols,
                             const std::vector<double> &values)
  {
    const HYPRE_BigInt lo = big(sys.row0), hi = big(sys.row0 + sys.n - 1);
    HYPRE_IJMatrix m;
    HYPRE_IJMatrixCreate(comm, lo, hi, lo, hi, &m);
    HYPRE_IJMatrixSetObjectType(m, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(sys.n);
    for (int r = 0; r < sys.n; ++r) sizes[r] = sys.ptr[r + 1] - sys.ptr[r];
    HYPRE_IJMatrixSetRowSizes(m, sizes.data());
    HYPRE_IJMatrixInitialize(m);
    HYPRE_IJMatrixSetValues(m, sys.n, sizes.data(), rows.data(), cols.data(), values.data());
    HYPRE_IJMatrixAssemble(m);
    return m;
  }

  // The matrix and its preconditioner, kept while the system's matrix is unchanged (a
  // flow-only run, or a run whose apertures do not move): then a solve is iterations only.
  struct HypreSetup {
    MPI_Comm comm = MPI_COMM_NULL;                   // the ranks with rows
    HYPRE_IJMatrix a = nullptr;                      // B, for PCG
    HYPRE_IJMatrix a_amg = nullptr;                  // A / max |A|, for the V-cycle
    HYPRE_IJVector r_amg = nullptr, z_amg = nullptr; // the V-cycle's input and output
    HYPRE_ParCSRMatrix pa_amg = nullptr;
    HYPRE_ParVector pr_amg = nullptr, pz_amg = nullptr;
    std::vector<double> unscale; // per row: S^-1 of the normalised A
    HYPRE_Solver pcg = nullptr, amg = nullptr;
    std::int64_t row0 = 0;
    std::vector<int> ptr;
    std::vector<std::int64_t> col;
    std::vector<double> val, raw;
    ~HypreSetup()
    {
      if (amg) HYPRE_BoomerAMGDestroy(amg);
      if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
      if (z_amg) HYPRE_IJVectorDestroy(z_amg);
      if (r_amg) HYPRE_IJVectorDestroy(r_amg);
      if (a_amg) HYPRE_IJMatrixDestroy(a_amg);
      if (a) HYPRE_IJMatrixDestroy(a);
      if (comm != MPI_COMM_NULL) MPI_Comm_free(&comm);
    }
    bool holds(const PressureSystem &sys) const
    {
      return row0 == sys.row0 && ptr == sys.ptr && col == sys.col && val == sys.val &&
             raw == sys.raw;
    }
  };

  double *local_values(HYPRE_Vector v)
  {
    auto *pv = reinterpret_cast<hypre_ParVector *>(v);
    return hypre_VectorData(hypre_ParVectorLocalVector(pv));
  }

  // the preconditioner of B: x = S^-1 AMG(A)(S^-1 b); its set-up is done with the matrices
  HYPRE_Int scaled_amg_setup(HYPRE_Solver, HYPRE_Matrix, HYPRE_Vector, HYPRE_Vector)
  {
    return 0;
  }

  HYPRE_Int scaled_amg_solve(HYPRE_Solver solver, HYPRE_Matrix, HYPRE_Vector b, HYPRE_Vector x)
  {
    auto &h = *reinterpret_cast<HypreSetup *>(solver);
    const double *bv = local_values(b);
    double *r = local_values(reinterpret_cast<HYPRE_Vector>(h.pr_amg));
    const std::size_t n = h.unscale.size();
    for (std::size_t i = 0; i < n; ++i) r[i] = h.unscale[i] * bv[i];
    HYPRE_ParVectorSetConstantValues(h.pz_amg, 0.0);
    HYPRE_BoomerAMGSolve(h.amg, h.pa_amg, h.pr_amg, h.pz_amg);
    const double *z = local_values(reinterpret_cast<HYPRE_Vector>(h.pz_amg));
    double *xv = local_values(x);
    for (std::size_t i = 0; i < n; ++i) xv[i] = h.unscale[i] * z[i];
    return 0;
  }

  // The right-hand side and the solution of one solve, and the objects PCG takes
  struct Vectors {
    HYPRE_IJVector b, x;
    HYPRE_ParCSRMatrix pa;
    HYPRE_ParVector pb, px;
    Vectors(const HypreSetup &h, HYPRE_BigInt lo, HYPRE_BigInt hi,
            const std::vector<HYPRE_BigInt> &rows, const std::vector<double> &rhs,
            const std::vector<double> &guess) :
        b(make_vector(h.comm, lo, hi, rows, rhs)),
        x(make_vector(h.comm, lo, hi, rows, guess))
    {
      HYPRE_IJMatrixGetObject(h.a, reinterpret_cast<void **>(&pa));
      HYPRE_IJVectorGetObject(b, reinterpret_cast<void **>(&pb));
      HYPRE_IJVectorGetObject(x, reinterpret_cast<void **>(&px));
    }
    ~Vectors()
    {
      HYPRE_IJVectorDestroy(x);
      HYPRE_IJVectorDestroy(b);
    }
    Vectors(const Vectors &) = delete;
    Vectors &operator=(const Vectors &) = delete;
  };

  class HypreAmgPcg : public LinearSolver {
   public:
    HypreAmgPcg(MPI_Comm c, const SolveSettings &s) : comm(c), settings(s)
    {
      static bool initialised = false;
      if (!initialised) HYPRE_Init();
      initialised = true;
    }

    // hypre wants rows on every rank it runs on: ranks without free domains (a subdomain
    // inside a prescribed band, or empty) sit out, on a communicator of the others
    SolveReport solve(const PressureSystem &sys, std::vector<double> &y) override
    {
      const auto t0 = Clock::now();
      int same = setup && setup->holds(sys), all_same = 0;
      MPI_Allreduce(&same, &all_same, 1, MPI_INT, MPI_MIN, comm);
      if (!all_same) {
        setup.reset();
        setup = std::make_unique<HypreSetup>();
        MPI_Comm_split(comm, sys.n > 0 ? 0 : MPI_UNDEFINED, 0, &setup->comm);
        if (setup->comm != MPI_COMM_NULL) set_up(sys);
      }
      SolveReport rep;
      rep.converged = true; // a rank that sits out holds nothing unconverged
      if (setup->comm != MPI_COMM_NULL) rep = iterate(sys, y);
      rep.setup_s = seconds_since(t0) - rep.solve_s;
      // every rank reports the same numbers
      double r[3] = {rep.residual, static_cast<double>(rep.iterations), rep.converged ? 0.0 : 1.0};
      double all[3];
      MPI_Allreduce(r, all, 3, MPI_DOUBLE, MPI_MAX, comm);
      rep.residual = all[0];
      rep.iterations = static_cast<int>(all[1]);
      rep.converged = all[2] == 0.0;
      return rep;
    }

   private:
    MPI_Comm comm;
    SolveSettings settings;
    std::unique_ptr<HypreSetup> setup;

    void set_up(const PressureSystem &sys)
    {
      HypreSetup &h = *setup;
      h.row0 = sys.row0;
      h.ptr = sys.ptr;
      h.col = sys.col;
      h.val = sys.val;
      h.raw = sys.raw;
      const HYPRE_BigInt lo = big(sys.row0), hi = big(sys.row0 + sys.n - 1);
      std::vector<HYPRE_BigInt> rows(sys.n), cols(sys.col.size());
      for (int r = 0; r < sys.n; ++r) rows[r] = lo + r;
      for (std::size_t e = 0; e < cols.size(); ++e) cols[e] = big(sys.col[e]);
      h.a = make_matrix(h.comm, sys, rows, cols, sys.val);
      // A normalised by its largest entry (hypre's absolute thresholds then see O(1) values)
      double amax = 0.0;
      for (double v : sys.raw) amax = std::max(amax, std::fabs(v));
      MPI_Allreduce(MPI_IN_PLACE, &amax, 1, MPI_DOUBLE, MPI_MAX, h.comm);
      std::vector<double> normal(sys.raw.size());
      for (std::size_t e = 0; e < normal.size(); ++e) normal[e] = sys.raw[e] / amax;
      h.a_amg = make_matrix(h.comm, sys, rows, cols, normal);
      h.unscale.resize(sys.n);
      for (int r = 0; r < sys.n; ++r) h.unscale[r] = 1.0 / (sys.scale[r] * std::sqrt(amax));
      const std::vector<double> zero(sys.n, 0.0);
      h.r_amg = make_vector(h.comm, lo, hi, rows, zero);
      h.z_amg = make_vector(h.comm, lo, hi, rows, zero);
      HYPRE_IJMatrixGetObject(h.a_amg, reinterpret_cast<void **>(&h.pa_amg));
      HYPRE_IJVectorGetObject(h.r_amg, reinterpret_cast<void **>(&h.pr_amg));
      HYPRE_IJVectorGetObject(h.z_amg, reinterpret_cast<void **>(&h.pz_amg));

      HYPRE_ParCSRPCGCreate(h.comm, &h.pcg);
      HYPRE_PCGSetTol(h.pcg, settings.tolerance);
      HYPRE_PCGSetMaxIter(h.pcg, settings.max_iterations);
      HYPRE_PCGSetTwoNorm(h.pcg, 1); // the criterion is ||r|| / ||b|| in the 2-norm
      HYPRE_PCGSetLogging(h.pcg, 1);
      HYPRE_BoomerAMGCreate(&h.amg);
      HYPRE_BoomerAMGSetCoarsenType(h.amg, 10); // HMIS: parallel, low complexity
      HYPRE_BoomerAMGSetInterpType(h.amg, 6);   // extended+i, the partner of HMIS
      HYPRE_BoomerAMGSetPMaxElmts(h.amg, 4);
      HYPRE_BoomerAMGSetStrongThreshold(h.amg, 0.25); // 2D diffusion
      // l1 Gauss-Seidel (hybrid across ranks), forward on the way down and backward on the
      // way up: the V-cycle stays symmetric, as PCG needs, with half the sweeps of the
      // symmetric smoother on every level (one or two iterations more, ~10 % less time per
      // solve, doc/solvers.md); the symmetric one on the coarsest level
      HYPRE_BoomerAMGSetRelaxType(h.amg, 8);
      HYPRE_BoomerAMGSetCycleRelaxType(h.amg, 13, 1);
      HYPRE_BoomerAMGSetCycleRelaxType(h.amg, 14, 2);
      HYPRE_BoomerAMGSetNumSweeps(h.amg, 1);
      HYPRE_BoomerAMGSetMaxIter(h.amg, 1);
      HYPRE_BoomerAMGSetTol(h.amg, 0.0);
      HYPRE_BoomerAMGSetPrintLevel(h.amg, 0);
      // the V-cycle is built here, once for this matrix
      HYPRE_BoomerAMGSetup(h.amg, h.pa_amg, h.pr_amg, h.pz_amg);
      HYPRE_PCGSetPrecond(h.pcg, scaled_amg_solve, scaled_amg_setup,
                          reinterpret_cast<HYPRE_Solver>(&h));
      Vectors v(h, lo, hi, rows, sys.rhs, sys.guess); // (vectors only give the layout)
      HYPRE_ParCSRPCGSetup(h.pcg, v.pa, v.pb, v.px);
    }

    SolveReport iterate(const PressureSystem &sys, std::vector<double> &y)
    {
      SolveReport rep;
      const auto t1 = Clock::now();
      HypreSetup &h = *setup;
      const HYPRE_BigInt lo = big(sys.row0), hi = big(sys.row0 + sys.n - 1);
      std::vector<HYPRE_BigInt> rows(sys.n);
      for (int r = 0; r < sys.n; ++r) rows[r] = lo + r;
      Vectors v(h, lo, hi, rows, sys.rhs, y);
      HYPRE_ParCSRPCGSolve(h.pcg, v.pa, v.pb, v.px);
      HYPRE_Int its = 0, converged = 0;
      HYPRE_PCGGetNumIterations(h.pcg, &its);
      HYPRE_PCGGetFinalRelativeResidualNorm(h.pcg, &rep.residual);
      HYPRE_PCGGetConverged(h.pcg, &converged);
      HYPRE_IJVectorGetValues(v.x, sys.n, rows.data(), y.data());
      HYPRE_ClearAllErrors();
      rep.iterations = its;
      rep.converged = converged != 0 || rep.residual <= settings.tolerance;
      rep.solve_s = seconds_since(t1);
      return rep;
    }
  };

} // namespace

std::unique_ptr<LinearSolver> make_hypre_amg_pcg(MPI_Comm comm, const SolveSettings &s)
{
  return std::make_unique<HypreAmgPcg>(comm, s);
}

} // namespace pipedomain
