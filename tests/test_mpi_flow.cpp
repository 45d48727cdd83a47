// fix pipedomain on all ranks of this run against one rank, coupled to the particles:
// the same pressures by domain id and the same trajectories, to round-off.
#include "disk_packing.h"
#include "mpi_workdir.h"
#include "pipedomain_flow_scenes.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace {

std::string packing()
{
  return shared_packing("flow.data", 0.5, 0.4, 12);
}

// A fast fluid (mu 1e-9 Pa s) so that pressures and their forces change within a short
// mechanical run: ~30 fluid sub-steps per step of 2e-7 s.
// compute_keywords: of compute pipedomain/polygon (the split-domain scene raises
// void/vertices); before_run: commands before the run (weaker bonds, re-neighbouring)
void build(LammpsSession &s, const std::string &data, const std::string &solver = "",
           const std::string &compute_keywords = "",
           const std::vector<std::string> &before_run = {})
{
  s.cmds(data_scene(data, "f f p", 0.15));
  s.cmds({"region top block INF INF 0.37 INF INF INF units box",
          "region bot block INF INF INF 0.03 INF INF units box"});
  s.cmds(bonded_model());
  s.cmds({"compute net all pipedomain/polygon" + compute_keywords,
          "fix flow all pipedomain net mu 1e-9 aperture 1e-5 1e5 0.1 pressure top 5e6 pressure bot "
          "0 boundary top 5e6 " +
              solver,
          "fix nve all nve/sphere disc", "fix plane all enforce2d", "timestep 2e-7",
          "thermo_style custom step f_flow[*]", "thermo 50"});
  s.cmds(before_run);
  s.cmd("run 200");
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
                          const std::string &solver, const std::string &compute_keywords = "")
{
  const std::string restart = mpi_workdir() + "/" + name;
  std::vector<DomainPressure> cont;
  {
    LammpsSession s;
    build(s, data, solver, compute_keywords);
    s.cmd("run 100");
    cont = all_pressures(s, MPI_COMM_WORLD);
  }
  {
    LammpsSession s;
    build(s, data, solver, compute_keywords);
    s.cmd("write_restart " + restart);
  }
  LammpsSession s;
  s.cmds({"comm_modify vel yes cutoff 0.15", "read_restart " + restart, "pair_style zero 0.03",
          "pair_coeff * *", "region top block INF INF 0.37 INF INF INF units box",
          "region bot block INF INF INF 0.03 INF INF units box",
          "compute net all pipedomain/polygon" + compute_keywords,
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

// The largest differences between a run on one rank (rank 0, MPI_COMM_SELF) and the same
// run on all ranks: pressures by domain id, positions by atom; and how far the fluid pushed
// the particles. on_all sees the all-ranks session at the end.
struct Agreement {
  double pmax = 0.0, dp = 0.0, moved = 0.0, dx = 0.0;
};
Agreement agreement_with_one_rank(const std::string &data, const std::string &solver_one,
                                  const std::string &solver_all, const std::string &keywords,
                                  const std::function<void(LammpsSession &)> &on_all,
                                  const std::vector<std::string> &before_run = {})
{
  std::vector<DomainPressure> ref;
  std::vector<double> xref;
  int n = 0, nx = 0;
  if (world_rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    build(one, data, solver_one, keywords, before_run);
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

  Agreement a;
  LammpsSession all;
  build(all, data, solver_all, keywords, before_run);
  const auto par = all_pressures(all, MPI_COMM_WORLD);
  const auto x = positions(all);
  EXPECT_EQ(par.size(), ref.size());
  for (std::size_t k = 0; k < par.size() && k < ref.size(); ++k) {
    EXPECT_EQ(par[k].id, ref[k].id);
    a.pmax = std::max(a.pmax, std::fabs(ref[k].p));
    a.dp = std::max(a.dp, std::fabs(par[k].p - ref[k].p));
  }
  std::vector<double> x0;
  {
    LammpsSession start(MPI_COMM_WORLD);
    start.cmds(data_scene(data, "f f p", 0.15));
    x0 = positions(start);
  }
  for (std::size_t k = 0; k < x.size(); ++k) {
    a.dx = std::max(a.dx, std::fabs(x[k] - xref[k]));
    a.moved = std::max(a.moved, std::fabs(xref[k] - x0[k]));
  }
  on_all(all);
  return a;
}

TEST(MpiFlow, SamePressuresAndTrajectoriesOnOneAndManyRanks)
{
  const Agreement a = agreement_with_one_rank(packing(), "", "", "", [](LammpsSession &) {
  });
  EXPECT_GT(a.pmax, 1e5);    // the fluid got in
  EXPECT_GT(a.moved, 1e-12); // and pushed the particles
  // only the order of sums can differ between decompositions (measured: 0)
  EXPECT_LT(a.dp, 1e-12 * a.pmax);
  EXPECT_LT(a.dx, 1e-12 * a.moved);
  RecordProperty("rel_diff_pressure", sci(a.dp / a.pmax));
  RecordProperty("rel_diff_positions", sci(a.moved > 0 ? a.dx / a.moved : 0.0));
}

bool one_rank()
{
  int np = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  return np == 1;
}

// Weak bonds break under the flow during the run, the broken bonds' disks part and their
// pipes end (maxlength 1.001): the network is rebuilt at re-neighbourings between fluid
// updates (every 3 steps) and at them, and every rebuild carries the pressures over by
// domain id through the tables on the vertices, wherever those are. All ranks against one:
// the same pressures and trajectories to round-off, as without rebuilds.
TEST(MpiFlow, RebuildsDuringTheRunGiveTheOneRankRun)
{
  if (one_rank()) GTEST_SKIP() << "one rank against itself: nothing to compare";
  double rebuilds = 0.0;
  const Agreement a = agreement_with_one_rank(
      packing(), "every 3", "every 3", " maxlength 1.001",
      [&](LammpsSession &all) {
        rebuilds = network(all)->global[LAMMPS_NS::FixPipedomainNetwork::REBUILDS];
      },
      {"bond_coeff 1 20e9 2.5 1 1 2e6 1e6 80", "neigh_modify every 1 delay 0 check no"});
  EXPECT_GE(rebuilds, 5.0); // the first build, then rebuilds during the run
  EXPECT_GT(a.moved, 1e-9);
  EXPECT_LT(a.dp, 1e-12 * a.pmax);
  EXPECT_LT(a.dx, 1e-12 * a.moved);
  RecordProperty("rebuilds", sci(rebuilds));
  RecordProperty("rel_diff_pressure", sci(a.dp / a.pmax));
  RecordProperty("rel_diff_positions", sci(a.dx / a.moved));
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

// A cavity of 0.2 m made a domain (void/vertices raised) in the flow path, in a 0.15 m ghost
// shell: on several ranks it is split over them. Coupled runs on all ranks against one rank
// (where it is an ordinary domain): the same pressures and trajectories, explicit to
// round-off, implicit to the solver's tolerance, and the fluid volume balanced.
std::string packing_with_hole()
{
  const std::string path = mpi_workdir() + "/split.data";
  if (world_rank() == 0) {
    pipedomain::PackingSpec s;
    s.xhi = 0.5;
    s.yhi = 0.4;
    s.seed = 5;
    s.holes.push_back({0.25, 0.2, 0.1});
    pipedomain::write_lammps_data(path, s, pipedomain::pack_disks(s), 2500.0, "split.data");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

void expect_split_flow_like_one_rank(const std::string &solver_one, const std::string &solver_all,
                                     double tol)
{
  double psplit = 0.0, balance = 0.0, stored = 0.0;
  const Agreement a = agreement_with_one_rank(
      packing_with_hole(), solver_one, solver_all, " void/vertices 1000", [&](LammpsSession &all) {
        ASSERT_EQ(network(all)->num_splits(), 1);
        psplit = flow_fix(all)->domain_pressures()[network(all)->num_domains()];
        balance = all.eval("f_flow[4]");
        stored = all.eval("f_flow[1]");
      });
  EXPECT_GT(a.moved, 1e-12); // the fluid pushed the particles
  EXPECT_GT(a.pmax, 1e5);
  EXPECT_GT(psplit, 1e3); // the fluid reached the split domain
  EXPECT_LT(a.dp, tol * a.pmax);
  EXPECT_LT(a.dx, tol * a.moved);
  EXPECT_NEAR(balance, 0.0, 1e-10 * stored);
  ::testing::Test::RecordProperty("rel_diff_pressure", sci(a.dp / a.pmax));
  ::testing::Test::RecordProperty("rel_diff_positions", sci(a.dx / a.moved));
}

TEST(MpiFlow, SplitDomainExplicitGivesTheOneRankRun)
{
  if (one_rank()) GTEST_SKIP() << "one rank holds every domain: nothing is split";
  expect_split_flow_like_one_rank("", "", 1e-12);
}

TEST(MpiFlow, SplitDomainImplicitGivesTheOneRankRunToTheTolerance)
{
  if (one_rank()) GTEST_SKIP() << "one rank holds every domain: nothing is split";
  expect_split_flow_like_one_rank("solver implicit linear eigen", "solver implicit tolerance 1e-13",
                                  1e-10);
}

// a run with a split domain restarted halfway continues the uninterrupted run: the split
// domain's pressure and BDF2 history come back by id from its vertices' tables
TEST(MpiFlow, SplitDomainRestartContinuesTheRun)
{
  if (one_rank()) GTEST_SKIP() << "one rank holds every domain: nothing is split";
  const double d =
      restart_difference(packing_with_hole(), "split.restart", "", " void/vertices 1000");
  EXPECT_LT(d, 1e-12);
  RecordProperty("rel_diff_pressure", sci(d));
  const double b = restart_difference(packing_with_hole(), "split_bdf2.restart",
                                      "solver implicit order 2", " void/vertices 1000");
  EXPECT_LT(b, 1e-8); // as the restarts without split domains: the solver's tolerance
  RecordProperty("rel_diff_pressure_bdf2", sci(b));
}
