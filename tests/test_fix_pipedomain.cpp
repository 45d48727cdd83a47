// fix pipedomain in LAMMPS (serial): the exact steady flux of a hexagonal column, zero net
// fluid force under uniform pressure, stability by sub-cycling at 10x the bound, the mass
// balance, and a restart that continues the uninterrupted run.
#include "pipedomain_flow_scenes.h"

#include "library.h"
#include "modify.h"
#include "update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <unistd.h>

using namespace flow_scene;

TEST(FixPipedomain, HexColumnSteadyFluxIsExact)
{
  const int ncol = 7, nrow = 40;
  const std::string data = tmp("hex.data");
  write_hex_columns(data, ncol, nrow, R);
  const double ytop = 2 * R * (nrow - 1) - 2.5 * R, ybot = 2.5 * R;
  LammpsSession s;
  s.cmds(
      flow_model(data, "pressure top 1e6 pressure bot 0 forces no",
                 {"region top block INF INF " + std::to_string(ytop) + " INF INF INF units box",
                  "region bot block INF INF INF " + std::to_string(ybot) + " INF INF units box"}));
  s.cmd("timestep 1000");
  s.cmd("run 300");
  // the innermost fixed levels: the domain centroids nearest to the bands' edges
  double lo = 1e300, hi = -1e300;
  for (const auto &d : all_domains(network(s), MPI_COMM_WORLD)) {
    if (d.cy > ytop) lo = std::min(lo, d.cy);
    if (d.cy < ybot) hi = std::max(hi, d.cy);
  }
  const double sigma = A0 * A0 * A0 / (24.0 * std::sqrt(3.0) * MU * R);
  const double width = std::sqrt(3.0) * R * (ncol - 1);
  const double exact = sigma * P0 / (lo - hi) * width;
  EXPECT_NEAR(s.eval("f_flow[19]"), exact, 1e-9 * exact);  // in at the top
  EXPECT_NEAR(s.eval("f_flow[20]"), -exact, 1e-9 * exact); // out at the bottom
  EXPECT_NEAR(s.eval("f_flow[4]"), 0.0, 1e-12 * s.eval("f_flow[3]"));

  // a0 by bond type: twice the aperture, 8 times the flux (cubic law)
  LammpsSession t;
  t.cmds(
      flow_model(data, "pressure top 1e6 pressure bot 0 forces no aperture/type 1 2e-5",
                 {"region top block INF INF " + std::to_string(ytop) + " INF INF INF units box",
                  "region bot block INF INF INF " + std::to_string(ybot) + " INF INF units box"}));
  t.cmds({"timestep 1000", "run 300"});
  EXPECT_NEAR(t.eval("f_flow[19]"), 8 * exact, 1e-9 * 8 * exact);
}

TEST(FixPipedomain, UniformPressureGivesNoNetForceInside)
{
  const int ncol = 9, nrow = 12;
  const std::string data = tmp("hexu.data");
  write_hex_columns(data, ncol, nrow, R);
  LammpsSession s;
  s.cmds(flow_model(data, "pressure everywhere 1e6",
                    {"region everywhere block INF INF INF INF INF INF"}));
  s.cmd("run 0");
  auto *fix = flow_fix(s);
  double **x = s.lmp->atom->x;
  const double w = std::sqrt(3.0) * R * (ncol - 1), h = 2 * R * (nrow - 1);
  int inside = 0, rim = 0;
  for (int i = 0; i < s.lmp->atom->nlocal; ++i) {
    const double *f = fix->array_atom[i];
    EXPECT_NEAR(f[0], P0, 1e-9 * P0); // pore pressure: the mean of its domains
    if (x[i][0] > 0.5 * R && x[i][0] < w - 0.5 * R && x[i][1] > 1.5 * R && x[i][1] < h - 1.5 * R) {
      ++inside;
      EXPECT_NEAR(f[1], 0.0, 1e-12 * P0 * R);
      EXPECT_NEAR(f[2], 0.0, 1e-12 * P0 * R);
    } else if (std::hypot(f[1], f[2]) > 0.1 * P0 * R) {
      ++rim; // pushed outwards: nothing balances the pore pressure there
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(rim, 20);
}

TEST(FixPipedomain, SubcyclesTenTimesOverTheBoundAndBalancesMass)
{
  LammpsSession s;
  s.cmds(
      flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no", column_regions()));
  s.cmd("run 0");
  const double bound = s.eval("f_flow[8]");
  ASSERT_GT(bound, 0.0);
  s.cmd("timestep " + std::to_string(10 * bound));
  for (int k = 0; k < 10; ++k) {
    s.cmd("run 50");
    EXPECT_GE(s.eval("f_flow[9]"), 10);
    EXPECT_GE(s.eval("f_flow[5]"), -1e-9 * P0);
    EXPECT_LE(s.eval("f_flow[6]"), P0 * (1 + 1e-12));
  }
  // the fluid that came in is stored: round-off only
  EXPECT_GT(s.eval("f_flow[3]"), 0.0);
  EXPECT_NEAR(s.eval("f_flow[4]"), 0.0, 1e-12 * s.eval("f_flow[3]"));
  // static geometry: stored and inflow are the same sums in another order (measured 0);
  // 1e-12 allows the round-off of ~6000 sub-steps
  EXPECT_NEAR(s.eval("f_flow[1]"), s.eval("f_flow[3]"), 1e-12 * s.eval("f_flow[3]"));
  RecordProperty("rel_stored_vs_inflow",
                 sci(std::fabs(s.eval("f_flow[1]") / s.eval("f_flow[3]") - 1)));
}

// The pipes' local output: the flow into each domain through each pipe, from the pressures
// the last (sub-)step measured, so that what a pipe takes from one domain the domain across
// gets (antisymmetric), and what leaves the fixed domains at the top is the top's rate.
TEST(FixPipedomain, PipeFlowsAreAntisymmetricAndSumToTheConditionsRate)
{
  LammpsSession s;
  s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no local pipes 1",
                    column_regions()));
  s.cmd("run 0");
  const double bound = s.eval("f_flow[8]");
  auto *fix = flow_fix(s);
  auto *net = network(s);
  auto top_outflow = [&]() {
    net->geometry(true);
    double out = 0.0;
    for (int d = 0; d < net->num_domains(); ++d)
      if (net->dom_cy[d] > 0.57)
        for (int k = net->dom_first[d]; k < net->dom_first[d + 1]; ++k)
          out -= fix->array_local[k][5];
    return out;
  };
  // one sub-step per update: the top's mean rate is the last sub-step's
  s.cmds({"timestep " + std::to_string(0.5 * bound), "run 20"});
  ASSERT_EQ(s.eval("f_flow[9]"), 1);
  const double rate = s.eval("f_flow[19]");
  ASSERT_GT(rate, 0.0);
  EXPECT_NEAR(top_outflow(), rate, 1e-12 * rate);
  // ten sub-steps per update: each pair of sides of one pipe carries opposite flows
  s.cmds({"timestep " + std::to_string(10 * bound), "run 20"});
  ASSERT_GE(s.eval("f_flow[9]"), 10);
  ASSERT_EQ(fix->size_local_rows, net->dom_first[net->num_domains()]);
  // the two sides of a pipe have the same conductance (one is copied from the other) and
  // opposite pressure differences: their flows are opposite to the bit
  std::map<std::pair<double, double>, double> flow; // (domain, across) -> flow into domain
  int nonzero = 0;
  for (int d = 0; d < net->num_domains(); ++d)
    for (int k = net->dom_first[d]; k < net->dom_first[d + 1]; ++k) {
      const double *r = fix->array_local[k];
      if (r[2] != 0.0) continue; // a void across
      flow[{r[0], r[1]}] += r[5];
      nonzero += r[5] != 0.0;
    }
  EXPECT_GT(nonzero, 100);
  int pairs = 0;
  for (const auto &[key, q] : flow) {
    const auto twin = flow.find({key.second, key.first});
    ASSERT_NE(twin, flow.end());
    EXPECT_EQ(q, -twin->second);
    ++pairs;
  }
  EXPECT_GT(pairs, 100);
}

TEST(FixPipedomain, JustBelowTheBoundIsStableWithoutSubcycling)
{
  LammpsSession s;
  s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no safety 1",
                    column_regions()));
  s.cmd("run 0");
  s.cmd("timestep " + std::to_string(0.98 * s.eval("f_flow[8]")));
  s.cmd("run 2000");
  EXPECT_EQ(s.eval("f_flow[9]"), 1);
  EXPECT_GE(s.eval("f_flow[5]"), -1e-9 * P0); // monotone: no under- or overshoot
  EXPECT_LE(s.eval("f_flow[6]"), P0 * (1 + 1e-12));
  EXPECT_GT(s.eval("f_flow[7]"), 0.1 * P0);
}

// The explicit bound has two computations: the set-up's (pipedomain::stable_dt, for output
// before the first update) and each update's, summed in the pass that measures the flows.
// With the particles held they must agree to the bit, or a run at the set-up's bound could
// sub-cycle.
TEST(FixPipedomain, UpdateBoundIsTheSetupBoundToTheBit)
{
  LammpsSession s;
  s.cmds(
      flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no", column_regions()));
  s.cmds({"velocity all set 0.0 0.0 0.0", "fix hold all setforce 0.0 0.0 0.0", "run 0"});
  const double setup = s.eval("f_flow[8]");
  ASSERT_GT(setup, 0.0);
  s.cmd("run 5");
  EXPECT_EQ(s.eval("f_flow[8]"), setup);
}

class FixPipedomainRestart : public ::testing::TestWithParam<std::tuple<int, bool>> {};

// every 1, and every 3 with runs that end between two fluid updates (step 100 and 200); with
// and without re-neighbouring every 7 steps (the tables written by tag there must not be what
// the restart file keeps: it needs the pressures of the last update)
TEST_P(FixPipedomainRestart, ContinuesTheRun)
{
  const int every = std::get<0>(GetParam());
  const std::vector<std::string> neigh = {
      std::get<1>(GetParam()) ? "neigh_modify every 7 delay 0 check no" : "neigh_modify every 1"};
  const std::string data = random_column(), restart = tmp("flow.restart");
  const std::vector<std::string> regions = column_regions();
  const std::string args = "pressure top 1e6 pressure bot 0 every " + std::to_string(every);
  std::vector<DomainPressure> cont;
  double balance = 0.0;
  {
    LammpsSession s;
    s.cmds(flow_model(data, args, regions));
    s.cmds(neigh);
    s.cmds({"timestep 20", "run 200"});
    cont = all_pressures(s, MPI_COMM_WORLD);
    balance = s.eval("f_flow[3]");
  }
  {
    LammpsSession s;
    s.cmds(flow_model(data, args, regions));
    s.cmds(neigh);
    s.cmds({"timestep 20", "run 100", "write_restart " + restart});
  }
  LammpsSession s;
  s.cmds({"comm_modify vel yes cutoff 0.15", "read_restart " + restart, "pair_style zero 0.03",
          "pair_coeff * *"});
  s.cmds(regions);
  s.cmds(neigh);
  s.cmds({"compute net all pipedomain/polygon",
          "fix flow all pipedomain net mu " + std::to_string(MU) + " aperture 1e-5 1e6 0 " + args,
          "thermo_style custom step f_flow[*]", "run 100"});
  const auto after = all_pressures(s, MPI_COMM_WORLD);
  ASSERT_EQ(after.size(), cont.size());
  double pmax = 0.0;
  for (const auto &c : cont) pmax = std::max(pmax, c.p);
  for (std::size_t k = 0; k < after.size(); ++k) {
    ASSERT_EQ(after[k].id, cont[k].id);
    EXPECT_NEAR(after[k].p, cont[k].p, 1e-12 * pmax);
  }
  EXPECT_NEAR(s.eval("f_flow[3]"), balance, 1e-12 * balance);
}

INSTANTIATE_TEST_SUITE_P(FluidEvery, FixPipedomainRestart,
                         ::testing::Combine(::testing::Values(1, 3), ::testing::Bool()));

namespace {
void restart_with_maxpipes(const std::string &restart, int maxpipes)
{
  LammpsSession s(MPI_COMM_WORLD, "/dev/stderr");
  s.cmds({"comm_modify vel yes cutoff 0.15", "read_restart " + restart, "pair_style zero 0.03",
          "pair_coeff * *",
          "compute net all pipedomain/polygon maxpipes " + std::to_string(maxpipes), "run 0"});
}
} // namespace

TEST(FixPipedomainRestartDeath, OtherMaxpipesNamesTheKeywordAndTheValueToUse)
{
  const std::string restart = tmp("maxpipes.restart");
  {
    LammpsSession s;
    s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0", column_regions()));
    s.cmds({"timestep 20", "run 2", "write_restart " + restart});
  }
  EXPECT_DEATH(
      restart_with_maxpipes(restart, 16),
      "face records in the restart file have 12 slots per atom, this run 16: set maxpipes of "
      "compute pipedomain/polygon to 12");
}

TEST(FixPipedomain, InjectionIsStoredExactlyAndVariablesRamp)
{
  // a closed column (no pressure conditions) fed at a constant rate: every injected m^2 is
  // stored; the rate is an equal-style variable switched on at step 10
  LammpsSession s;
  s.cmds(flow_model(random_column(), "inject mid v_q forces no",
                    {"region mid block INF INF 0.25 0.35 INF INF units box",
                     "variable q equal (step>=10)*1e-9"}));
  s.cmd("run 0");
  s.cmd("timestep " + std::to_string(0.5 * s.eval("f_flow[8]")));
  s.cmd("run 9");
  EXPECT_EQ(s.eval("f_flow[3]"), 0.0);
  s.cmd("run 400");
  const double dt = s.lmp->update->dt;
  EXPECT_NEAR(s.eval("f_flow[19]"), 1e-9, 1e-21); // the condition's rate
  EXPECT_NEAR(s.eval("f_flow[3]"), 1e-9 * 400 * dt, 1e-12 * 1e-9 * 400 * dt);
  EXPECT_NEAR(s.eval("f_flow[1]"), s.eval("f_flow[3]"),
              1e-12 * s.eval("f_flow[3]")); // measured 5.6e-15
  RecordProperty("rel_stored_vs_injected",
                 sci(std::fabs(s.eval("f_flow[1]") / s.eval("f_flow[3]") - 1)));
  EXPECT_GT(s.eval("f_flow[6]"), 0.0);
  EXPECT_GE(s.eval("f_flow[5]"), 0.0);
}

TEST(FixPipedomain, BoundaryPipesCarryTheReservoirPressure)
{
  // the reservoir behind the top face and the drain below the bottom reach the sample
  // through the boundary pipes of the outer void only
  LammpsSession s;
  s.cmds(
      flow_model(random_column(), "boundary top 1e6 boundary bot 0 forces no", column_regions()));
  s.cmd("run 0");
  s.cmd("timestep " + std::to_string(20 * s.eval("f_flow[8]")));
  s.cmd("run 3000");
  const double in = s.eval("f_flow[19]"), out = s.eval("f_flow[20]");
  EXPECT_GT(in, 0.0);
  EXPECT_NEAR(in, -out, 1e-6 * in); // steady: what enters at the top leaves at the bottom
  EXPECT_GT(s.eval("f_flow[5]"), 0.0);
  EXPECT_LT(s.eval("f_flow[6]"), P0);
  EXPECT_NEAR(s.eval("f_flow[7]"), 0.5 * P0, 0.1 * P0);
  EXPECT_NEAR(s.eval("f_flow[4]"), 0.0, 1e-12 * s.eval("f_flow[3]"));
}

// A rebuild reads the pressures back by domain id from the per-atom tables: those of every
// domain it keeps come back to the bit. neigh: commands before the run (re-neighbouring in it).
static void expect_pressures_survive_a_rebuild(const std::vector<std::string> &neigh)
{
  LammpsSession s;
  s.cmds(
      flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no", column_regions()));
  s.cmds(neigh);
  s.cmds({"timestep 50", "run 300"});
  const auto before = all_pressures(s, MPI_COMM_WORLD);
  s.cmds(cut_bonds(0.08, 0.12, 0.28, 0.32)); // the faces there merge: a rebuild
  EXPECT_EQ(network(s)->global[LAMMPS_NS::FixPipedomainNetwork::REBUILDS], 2);
  const auto after = all_pressures(s, MPI_COMM_WORLD);
  int kept = 0;
  for (const auto &a : after) {
    auto it = std::lower_bound(before.begin(), before.end(), a);
    if (it == before.end() || it->id != a.id) continue;
    ++kept;
    EXPECT_EQ(a.p, it->p);
  }
  EXPECT_GT(kept, static_cast<int>(after.size()) * 9 / 10);
  EXPECT_LT(after.size(), before.size());
}

TEST(FixPipedomain, PressuresSurviveARebuildByDomainId)
{
  expect_pressures_survive_a_rebuild({});
}

// The same with re-neighbouring every 7 steps of the run (each a re-map: the tables are
// written by tag there) and fluid updates after the last one: the tables must hold the
// pressures of the last update, not of the last re-neighbouring (they did, before the fix,
// and a rebuild then set the domains back by up to 7 updates).
TEST(FixPipedomain, PressuresSurviveARebuildAfterReNeighbouring)
{
  expect_pressures_survive_a_rebuild({"neigh_modify every 7 delay 0 check no"});
}

// Test helper: at the end of every step of a run, the network's rebuild count and every
// domain's pressure by id (what the fix holds between its steps).
class FixRecordPressures : public LAMMPS_NS::Fix {
 public:
  struct Step {
    LAMMPS_NS::bigint step;
    double rebuilds;
    std::vector<DomainPressure> p;
  };
  static LammpsSession *session;
  static std::vector<Step> steps;
  FixRecordPressures(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {}
  int setmask() override { return LAMMPS_NS::FixConst::END_OF_STEP; }
  void end_of_step() override
  {
    steps.push_back({update->ntimestep,
                     network(*session)->global[LAMMPS_NS::FixPipedomainNetwork::REBUILDS],
                     all_pressures(*session, world)});
  }
};
LammpsSession *FixRecordPressures::session = nullptr;
std::vector<FixRecordPressures::Step> FixRecordPressures::steps;

// Bonds that break during a run rebuild the network at the next re-neighbouring, between two
// fluid updates (every 3 steps): every domain the rebuild keeps has, at the end of that step,
// the pressure it had at the end of the step before, to the bit. The tables that carry them
// are filled only where the network is rebuilt (it tells the fix), not at every
// re-neighbouring; before the pressure-table fix, the tables of an earlier re-neighbouring
// were read here.
TEST(FixPipedomain, PressuresSurviveRebuildsDuringARun)
{
  LammpsSession s;
  (*s.lmp->modify->fix_map)["test/record"] = [](LAMMPS_NS::LAMMPS *lmp, int narg,
                                                char **arg) -> LAMMPS_NS::Fix * {
    return new FixRecordPressures(lmp, narg, arg);
  };
  FixRecordPressures::session = &s;
  FixRecordPressures::steps.clear();
  // weak bonds, and pipes that end where a broken bond's disks part by 0.1 % of R1 + R2
  auto scene =
      flow_model(random_column(), "pressure top 1e6 pressure bot 0 every 3", column_regions());
  for (auto &c : scene)
    if (c.rfind("compute net ", 0) == 0) c += " maxlength 1.001";
  s.cmds(scene);
  s.cmds({"bond_coeff 1 20e9 2.5 1 1 1e7 5e6 80", "neigh_modify every 1 delay 0 check no",
          "fix nve all nve/sphere disc", "fix plane all enforce2d", "timestep 1e-6",
          "fix record all test/record", "run 300"});
  const auto &steps = FixRecordPressures::steps;
  int checked = 0, kept = 0;
  for (std::size_t n = 1; n < steps.size(); ++n) {
    // a rebuild at this step, and no fluid update (every 3 steps)
    if (steps[n].rebuilds == steps[n - 1].rebuilds || steps[n].step % 3 == 0) continue;
    ++checked;
    const auto &before = steps[n - 1].p;
    for (const auto &a : steps[n].p) {
      auto it = std::lower_bound(before.begin(), before.end(), a);
      if (it == before.end() || it->id != a.id) continue;
      ++kept;
      EXPECT_EQ(a.p, it->p) << "domain " << a.id << " at step " << steps[n].step;
    }
  }
  EXPECT_GE(checked, 2); // bonds broke during the run: rebuilds between updates
  EXPECT_GT(kept, 0);
  RecordProperty("rebuilds_between_updates", checked);
  FixRecordPressures::session = nullptr;
}

// LAMMPS sorting the atoms moves the domains' vertices to new local indices: the fluid forces
// (summed per atom over its corners) must follow them. The same run in three parts, the atoms
// sorted into other bins before each, and without sorting: the same trajectories to round-off
// (the bond forces may be summed in another order; measured: 0), and the sorted run did see
// its vertices move.
TEST(FixPipedomain, FluidForcesFollowTheAtomsThatLammpsSorts)
{
  using LAMMPS_NS::bigint;
  auto run = [](const std::vector<std::string> &bins, bigint &moves) {
    LammpsSession s;
    s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0", column_regions()));
    s.cmds({"neigh_modify every 1 delay 0 check no", "fix nve all nve/sphere disc",
            "fix plane all enforce2d", "timestep 1e-7"});
    for (const std::string &bin : bins)
      s.cmds({bin.empty() ? "atom_modify sort 0 0.0" : "atom_modify sort 1 " + bin, "run 20"});
    moves = network(s)->vertex_version() - network(s)->topology_version();
    std::vector<double> x(3 * s.lmp->atom->natoms);
    lammps_gather_atoms(s.lmp, (char *)"x", 1, 3, x.data());
    return x;
  };
  bigint moves_unsorted = 0, moves_sorted = 0;
  const std::vector<double> ref = run({"", "", ""}, moves_unsorted);
  const std::vector<double> x = run({"0.05", "0.031", "0.07"}, moves_sorted);
  EXPECT_EQ(moves_unsorted, 0);
  EXPECT_GE(moves_sorted, 2);
  std::vector<double> x0;
  {
    LammpsSession start;
    start.cmds(data_scene(random_column(), "f f p", 0.15));
    x0.resize(3 * start.lmp->atom->natoms);
    lammps_gather_atoms(start.lmp, (char *)"x", 1, 3, x0.data());
  }
  double moved = 0.0, dx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    moved = std::max(moved, std::fabs(ref[k] - x0[k]));
    dx = std::max(dx, std::fabs(x[k] - ref[k]));
  }
  EXPECT_GT(moved, 1e-9);       // the fluid pushed the particles
  EXPECT_LT(dx, 1e-12 * moved); // only the order of sums may differ (as between rank counts)
  RecordProperty("rel_diff_positions", sci(dx / moved));
}

TEST(FixPipedomain, ClassicLawBuildsUndrainedPressureEqEightDoesNot)
{
  // a closed sample squeezed affinely by 0.1 % in x and y: the classic update gives every
  // domain dP = Kf (V/V' - 1) at once; Eq. 8 has no mechanical volume term
  for (const std::string law : {"classic", "flow"}) {
    LammpsSession s;
    s.cmds(flow_model(random_column(), "law " + law + " storage 6e9 0.18 2e9 forces no", {}));
    s.cmds({"timestep 1e-3", "run 1", "change_box all x scale 0.999 y scale 0.999 remap", "run 1"});
    const double expect = law == "classic" ? 2e9 * (1.0 / (0.999 * 0.999) - 1.0) : 0.0;
    // the remapped positions carry round-off eps x (box / domain size) ~ 1e-14 in V/V',
    // i.e. ~5e-12 of the 2e-3 volume change (measured 2.8e-12); 1e-10 of the pressure
    const double tol = 1e-10 * 2e9 * 2e-3;
    EXPECT_NEAR(s.eval("f_flow[5]"), expect, tol) << law;
    EXPECT_NEAR(s.eval("f_flow[6]"), expect, tol) << law;
    if (expect > 0) RecordProperty("rel_classic", sci(std::fabs(s.eval("f_flow[6]") / expect - 1)));
    EXPECT_NEAR(s.eval("f_flow[4]"), 0.0, 1e-12) << law;
  }
}

TEST(FixPipedomain, CavityPressurePushesItsRimOutwards)
{
  // a pressurised hole in a hexagonal block, domains still at 0: only the rim is pushed,
  // away from the hole, and the pushes of a closed cavity add up to zero
  const std::string data = tmp("hexhole.data");
  write_hex_columns(data, 30, 30, R);
  const double xc = std::sqrt(3.0) * R * 14.5, yc = 2 * R * 15;
  const std::string c = std::to_string(xc) + " " + std::to_string(yc);
  LammpsSession s;
  auto scene = data_scene(data, "f f p", 0.15);
  scene.insert(scene.end(), {"region hole cylinder z " + c + " 0.12 INF INF units box",
                             "delete_atoms region hole",
                             "region rim cylinder z " + c + " 0.16 INF INF units box"});
  auto m = bonded_model();
  scene.insert(scene.end(), m.begin(), m.end());
  // the hole has ~30 vertices: below the default void/vertices, so say it is a cavity
  scene.insert(scene.end(), {"compute net all pipedomain/polygon void/vertices 20",
                             "fix flow all pipedomain net mu 0.8 boundary rim 1e6",
                             "thermo_style custom step f_flow[*] c_net[2] c_net[11]", "run 0"});
  s.cmds(scene);
  ASSERT_EQ(s.eval("c_net[2]"), 2); // the outer boundary and the cavity
  auto *fix = flow_fix(s);
  double **x = s.lmp->atom->x;
  double fx = 0.0, fy = 0.0, gross = 0.0;
  int pushed = 0;
  for (int i = 0; i < s.lmp->atom->nlocal; ++i) {
    const double *f = fix->array_atom[i];
    fx += f[1];
    fy += f[2];
    const double mag = std::hypot(f[1], f[2]);
    gross += mag;
    if (mag > 1e-9 * P0 * R) {
      ++pushed;
      const double rx = x[i][0] - xc, ry = x[i][1] - yc;
      // outwards: normal to the local rim segment, which on a hexagonal lattice leans at
      // most 60 deg from the radius (cos > 0.5); 0.45 leaves room for the lattice's jags
      EXPECT_GT(f[1] * rx + f[2] * ry, 0.45 * mag * std::hypot(rx, ry));
      EXPECT_LT(std::hypot(rx, ry), 0.16); // on the rim
    }
  }
  EXPECT_GT(pushed, 20);
  EXPECT_NEAR(fx, 0.0, 1e-12 * gross);
  EXPECT_NEAR(fy, 0.0, 1e-12 * gross);
}

// The set-up report counts what each condition holds: the domains whose centroid lies in its
// region, counted here from the network's own centroids, and every void side impermeable.
TEST(FixPipedomain, SetupReportCountsTheDomainsOfEachCondition)
{
  const std::string log = tmp("report.log");
  int top = 0, bottom = 0, domains = 0;
  {
    LammpsSession s;
    s.cmd("log " + log);
    s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0", column_regions()));
    s.cmd("run 0");
    for (const auto &d : all_domains(network(s), MPI_COMM_WORLD)) {
      top += d.cy >= 0.57;
      bottom += d.cy <= 0.03;
      ++domains;
    }
  }
  const std::string text = file_text(log);
  EXPECT_NE(text.find("Fix pipedomain flow: " + std::to_string(domains) + " domains"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("pressure top 1e6: " + std::to_string(top) + " domains"), std::string::npos);
  EXPECT_NE(text.find("pressure bot 0: " + std::to_string(bottom) + " domains"), std::string::npos);
  EXPECT_NE(text.find("where regions overlap the first listed wins"), std::string::npos);
  EXPECT_GT(top, 0);
  EXPECT_GT(bottom, 0);
}
