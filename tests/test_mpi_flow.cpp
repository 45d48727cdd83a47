// fix pipedomain on all ranks of this run against one rank, coupled to the particles:
// the same pressures by domain id and the same trajectories, to round-off.
#include "mpi_workdir.h"
#include "pipedomain_flow_scenes.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

std::string packing()
{
  return shared_packing("flow.data", 0.5, 0.4, 12);
}

// A fast fluid (mu 1e-9 Pa s) so that pressures and their forces change within a short
// mechanical run: ~30 fluid sub-steps per step of 2e-7 s.
void build(LammpsSession &s, const std::string &data, const std::string &solver = "")
{
  s.cmds(data_scene(data, "f f p", 0.15));
  s.cmds({"region top block INF INF 0.37 INF INF INF units box",
          "region bot block INF INF INF 0.03 INF INF units box"});
  s.cmds(bonded_model());
  s.cmds({"compute net all pipedomain/polygon",
          "fix flow all pipedomain net mu 1e-9 aperture 1e-5 1e5 0.1 pressure top 5e6 pressure bot "
          "0 boundary top 5e6 " +
              solver,
          "fix nve all nve/sphere disc", "fix plane all enforce2d", "timestep 2e-7",
          "thermo_style custom step f_flow[*]", "thermo 50", "run 200"});
}

std::vector<double> positions(LammpsSession &s)
{
  std::vector<double> x(3 * s.lmp->atom->natoms);
  lammps_gather_atoms(s.lmp, (char *)"x", 1, 3, x.data());
  return x;
}

// The largest pressure difference, relative to the largest pressure, between a run of 200
// steps and the same run restarted from a file written at step 100, on all ranks.
double restart_difference(const std::string &data, const std::string &name,
                          const std::string &solver)
{
  const std::string restart = mpi_workdir() + "/" + name;
  std::vector<DomainPressure> cont;
  {
    LammpsSession s;
    build(s, data, solver);
    s.cmd("run 100");
    cont = all_pressures(s, MPI_COMM_WORLD);
  }
  {
    LammpsSession s;
    build(s, data, solver);
    s.cmd("write_restart " + restart);
  }
  LammpsSession s;
  s.cmds({"comm_modify vel yes cutoff 0.15", "read_restart " + restart, "pair_style zero 0.03",
          "pair_coeff * *", "region top block INF INF 0.37 INF INF INF units box",
          "region bot block INF INF INF 0.03 INF INF units box",
          "compute net all pipedomain/polygon",
          "fix flow all pipedomain net mu 1e-9 aperture 1e-5 1e5 0.1 pressure top 5e6 pressure bot "
          "0 boundary top 5e6 " +
              solver,
          "fix nve all nve/sphere disc", "fix plane all enforce2d",
          "thermo_style custom step f_flow[*]", "run 100"});
  const auto after = all_pressures(s, MPI_COMM_WORLD);
  EXPECT_EQ(after.size(), cont.size());
  double pmax = 0.0, dp = 0.0;
  for (std::size_t k = 0; k < after.size() && k < cont.size(); ++k) {
    EXPECT_EQ(after[k].id, cont[k].id);
    pmax = std::max(pmax, std::fabs(cont[k].p));
    dp = std::max(dp, std::fabs(after[k].p - cont[k].p));
  }
  return dp / pmax;
}
} // namespace

TEST(MpiFlow, SamePressuresAndTrajectoriesOnOneAndManyRanks)
{
  const std::string data = packing();
  std::vector<DomainPressure> ref;
  std::vector<double> xref;
  int n = 0, nx = 0;
  if (world_rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    build(one, data);
    ref = all_pressures(one, MPI_COMM_SELF);
    xref = positions(one);
    n = static_cast<int>(ref.size());
    nx = static_cast<int>(xref.size());
  }
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Bcast(&nx, 1, MPI_INT, 0, MPI_COMM_WORLD);
  ref.resize(n);
  xref.resize(nx);
  MPI_Bcast(ref.data(), n * static_cast<int>(sizeof(DomainPressure)), MPI_BYTE, 0, MPI_COMM_WORLD);
  MPI_Bcast(xref.data(), nx, MPI_DOUBLE, 0, MPI_COMM_WORLD);

  LammpsSession all;
  build(all, data);
  const auto par = all_pressures(all, MPI_COMM_WORLD);
  const auto x = positions(all);
  ASSERT_EQ(par.size(), ref.size());
  double pmax = 0.0, dp = 0.0, dx = 0.0, moved = 0.0;
  for (std::size_t k = 0; k < par.size(); ++k) {
    ASSERT_EQ(par[k].id, ref[k].id);
    pmax = std::max(pmax, std::fabs(ref[k].p));
    dp = std::max(dp, std::fabs(par[k].p - ref[k].p));
  }
  std::vector<double> x0;
  {
    LammpsSession start(MPI_COMM_WORLD);
    start.cmds(data_scene(data, "f f p", 0.15));
    x0 = positions(start);
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    dx = std::max(dx, std::fabs(x[k] - xref[k]));
    moved = std::max(moved, std::fabs(xref[k] - x0[k]));
  }
  EXPECT_GT(pmax, 1e5);    // the fluid got in
  EXPECT_GT(moved, 1e-12); // and pushed the particles
  // only the order of sums can differ between decompositions (measured: 0)
  EXPECT_LT(dp, 1e-12 * pmax);
  EXPECT_LT(dx, 1e-12 * moved);
  RecordProperty("rel_diff_pressure", sci(dp / pmax));
  RecordProperty("rel_diff_positions", sci(moved > 0 ? dx / moved : 0.0));
}

TEST(MpiFlow, RestartOnManyRanksContinuesTheRun)
{
  const double d = restart_difference(packing(), "flow.restart", "");
  // velocity-dependent forces are absent (no damping): only the order of sums can differ
  EXPECT_LT(d, 1e-12);
  RecordProperty("rel_diff_pressure", sci(d));
}

// The implicit solve on all ranks (hypre) against one rank (Eigen's direct solve): the same
// pressures and trajectories to the solver's tolerance, and a restart that continues the run.
TEST(MpiFlow, ImplicitSolveAgreesWithOneRankToTheTolerance)
{
  const std::string data = packing();
  std::vector<DomainPressure> ref;
  int n = 0;
  if (world_rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    build(one, data, "solver implicit linear eigen");
    ref = all_pressures(one, MPI_COMM_SELF);
    n = static_cast<int>(ref.size());
  }
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  ref.resize(n);
  MPI_Bcast(ref.data(), n * static_cast<int>(sizeof(DomainPressure)), MPI_BYTE, 0, MPI_COMM_WORLD);
  LammpsSession all;
  build(all, data, "solver implicit tolerance 1e-13");
  EXPECT_EQ(all.eval("f_flow[12]"), 1);
  const auto par = all_pressures(all, MPI_COMM_WORLD);
  ASSERT_EQ(par.size(), ref.size());
  double pmax = 0.0, dp = 0.0;
  for (std::size_t k = 0; k < par.size(); ++k) {
    ASSERT_EQ(par[k].id, ref[k].id);
    pmax = std::max(pmax, std::fabs(ref[k].p));
    dp = std::max(dp, std::fabs(par[k].p - ref[k].p));
  }
  EXPECT_GT(pmax, 1e5);
  // each update solves to a relative residual of 1e-13 of the diagonally scaled system, the
  // reference exactly (direct); 200 coupled steps
  EXPECT_LT(dp, 1e-10 * pmax);
  // the volume the residual may create: of the order of the tolerance times the stored volume
  EXPECT_NEAR(all.eval("f_flow[4]"), 0.0, 1e-10 * all.eval("f_flow[1]"));
  RecordProperty("rel_balance_implicit",
                 sci(std::fabs(all.eval("f_flow[4]") / all.eval("f_flow[1]"))));
  RecordProperty("rel_diff_pressure_implicit", sci(dp / pmax));
}

TEST(MpiFlow, ImplicitRestartOnManyRanksContinuesTheRun)
{
  const double d = restart_difference(packing(), "implicit.restart", "solver implicit");
  // After the restart the network is rebuilt and its domains are spread over the ranks by
  // the atoms' owners now, not at step 0 as in the continued run: hypre's iterates differ by
  // the partition, so the runs agree to the solver's tolerance (1e-10), not to round-off
  EXPECT_LT(d, 1e-8);
  RecordProperty("rel_diff_pressure", sci(d));
}

// BDF2's previous pressures travel through the restart file too (by domain id, like the
// pressures), on any number of ranks
TEST(MpiFlow, Bdf2RestartOnManyRanksContinuesTheRun)
{
  const double d = restart_difference(packing(), "bdf2.restart", "solver implicit order 2");
  EXPECT_LT(d, 1e-8);
  RecordProperty("rel_diff_pressure", sci(d));
}

// The count of pipes at amax (the fix's last output) is the same on one rank and on all:
// each pipe is counted once, also where its two domains are on different ranks.
TEST(MpiFlow, CappedPipesAreCountedOnceOnAnyRanks)
{
  const std::string data = packing();
  auto capped = [&](MPI_Comm comm) {
    LammpsSession s(comm);
    build(s, data, "amax 9e-6"); // below a0: every pipe that carries flow is capped
    auto *fix = flow_fix(s);
    return fix->compute_vector(fix->size_vector - 1);
  };
  double one = 0.0;
  if (world_rank() == 0) one = capped(MPI_COMM_SELF);
  MPI_Bcast(&one, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  const double all = capped(MPI_COMM_WORLD);
  EXPECT_EQ(all, one);
  EXPECT_GT(one, 0.0);
}
