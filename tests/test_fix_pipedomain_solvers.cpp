// fix pipedomain with implicit and steady solves (serial LAMMPS): the hexagonal column's exact
// steady flux, steady against a long explicit run, steps 1e3 and 1e6 times the explicit bound
// without leaving the boundary values' range or losing fluid, injection stored exactly, the
// classic law's undrained pressure, a crack that merges domains mid-run, Eigen against hypre,
// the auto choice, and a restart that continues the run.
#include "pipedomain_flow_scenes.h"

#include "update.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flow_scene;

namespace {

// outputs of fix pipedomain (1-based, as in the doc)
const std::string STORED = "f_flow[1]", INFLOW = "f_flow[3]", BALANCE = "f_flow[4]",
                  PMIN = "f_flow[5]", PMAX = "f_flow[6]", BOUND = "f_flow[8]", USED = "f_flow[12]",
                  ITERS = "f_flow[13]", RESID = "f_flow[14]", RATE1 = "f_flow[19]",
                  RATE2 = "f_flow[20]";

// what a LAMMPS log file holds ("" if it cannot be read)

std::vector<DomainPressure> pressures_of(LammpsSession &s)
{
  return all_pressures(s, MPI_COMM_WORLD);
}

double max_difference(const std::vector<DomainPressure> &a, const std::vector<DomainPressure> &b)
{
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    EXPECT_EQ(a[k].id, b[k].id);
    worst = std::max(worst, std::fabs(a[k].p - b[k].p));
  }
  return worst;
}

} // namespace

TEST(FixPipedomainSolvers, SteadyHexColumnFluxIsExact)
{
  const int ncol = 7, nrow = 40;
  const std::string data = tmp("hex_steady.data");
  write_hex_columns(data, ncol, nrow, R);
  const double ytop = 2 * R * (nrow - 1) - 2.5 * R, ybot = 2.5 * R;
  for (const std::string linear : {"eigen", "hypre"}) {
    LammpsSession s;
    s.cmds(flow_model(
        data, "pressure top 1e6 pressure bot 0 forces no solver steady linear " + linear,
        {"region top block INF INF " + std::to_string(ytop) + " INF INF INF units box",
         "region bot block INF INF INF " + std::to_string(ybot) + " INF INF units box"}));
    s.cmds({"timestep 1000", "run 1"}); // one steady solve
    double lo = 1e300, hi = -1e300;
    for (const auto &d : all_domains(network(s), MPI_COMM_WORLD)) {
      if (d.cy > ytop) lo = std::min(lo, d.cy);
      if (d.cy < ybot) hi = std::max(hi, d.cy);
    }
    const double sigma = A0 * A0 * A0 / (24.0 * std::sqrt(3.0) * MU * R);
    const double exact = sigma * P0 / (lo - hi) * std::sqrt(3.0) * R * (ncol - 1);
    EXPECT_EQ(s.eval(USED), 2) << linear;
    EXPECT_NEAR(s.eval(RATE1), exact, 1e-9 * exact) << linear;
    EXPECT_NEAR(s.eval(RATE2), -exact, 1e-9 * exact) << linear;
    // a steady field creates or loses no fluid: the balance error is the volume the
    // residual leaves over the one update of 1000 s, against 1e-9 of the volume through
    EXPECT_NEAR(s.eval(BALANCE), 0.0, 1e-9 * exact * 1000) << linear;
    EXPECT_LE(s.eval(RESID), 1e-10) << linear;
  }
}

TEST(FixPipedomainSolvers, SteadyEqualsALongExplicitRunAndImplicitReachesIt)
{
  const std::string data = random_column();
  std::vector<DomainPressure> steady, implicit_big, explicit_long;
  {
    LammpsSession s;
    s.cmds(flow_model(data, "pressure top 1e6 pressure bot 0 forces no solver steady",
                      column_regions()));
    s.cmds({"timestep 1", "run 1"});
    steady = pressures_of(s);
  }
  {
    // explicit, sub-cycled: 2000 updates of 60 x the bound (~1.2e5 stable steps, about 9 times
    // the slowest mode's decay time of this 0.6 m column)
    LammpsSession s;
    s.cmds(flow_model(data, "pressure top 1e6 pressure bot 0 forces no", column_regions()));
    s.cmd("run 0");
    s.cmd("timestep " + std::to_string(60 * s.eval(BOUND)));
    s.cmd("run 2000");
    explicit_long = pressures_of(s);
  }
  {
    // backward Euler at 1e6 x the bound: three steps land on the steady state
    LammpsSession s;
    s.cmds(flow_model(data, "pressure top 1e6 pressure bot 0 forces no solver implicit",
                      column_regions()));
    s.cmd("run 0");
    s.cmd("timestep " + std::to_string(1e6 * s.eval(BOUND)));
    s.cmd("run 3");
    implicit_big = pressures_of(s);
    EXPECT_NEAR(s.eval(BALANCE), 0.0, 1e-9 * s.eval(STORED));
  }
  const double d_explicit = max_difference(steady, explicit_long);
  const double d_implicit = max_difference(steady, implicit_big);
  EXPECT_LT(d_explicit, 1e-6 * P0);
  EXPECT_LT(d_implicit, 1e-6 * P0);
  RecordProperty("steady_vs_explicit_over_P0", sci(d_explicit / P0));
  RecordProperty("steady_vs_implicit_1e6_over_P0", sci(d_implicit / P0));
}

TEST(FixPipedomainSolvers, HugeStepsStayInRangeAndConserve)
{
  const std::string data = random_column();
  for (double over : {1e3, 1e6}) {
    LammpsSession s;
    s.cmds(flow_model(data, "pressure top 1e6 pressure bot 0 forces no solver implicit",
                      column_regions()));
    s.cmd("run 0");
    s.cmd("timestep " + std::to_string(over * s.eval(BOUND)));
    for (int k = 0; k < 5; ++k) {
      s.cmd("run 2");
      ASSERT_TRUE(std::isfinite(s.eval(PMAX)));
      EXPECT_GE(s.eval(PMIN), -1e-9 * P0) << over;      // monotone: no undershoot
      EXPECT_LE(s.eval(PMAX), P0 * (1 + 1e-9)) << over; // nor overshoot
      EXPECT_EQ(s.eval("f_flow[9]"), 1);
    }
    EXPECT_GT(s.eval(STORED), 0.0);
    EXPECT_NEAR(s.eval(BALANCE), 0.0, 1e-9 * s.eval(STORED)) << over;
    RecordProperty("rel_balance_" + std::to_string(static_cast<int>(over)),
                   sci(std::fabs(s.eval(BALANCE) / s.eval(STORED))));
  }
}

TEST(FixPipedomainSolvers, InjectionIsStoredToTheSolverTolerance)
{
  // a closed column fed at a constant rate: no pressure is known anywhere, every row keeps
  // its storage term, and every injected m^2 is stored
  for (const std::string sol : {"implicit", "steady"}) {
    LammpsSession s;
    s.cmds(flow_model(random_column(), "inject mid 1e-9 forces no solver " + sol,
                      {"region mid block INF INF 0.25 0.35 INF INF units box"}));
    s.cmd("run 0");
    s.cmd("timestep " + std::to_string(1e4 * s.eval(BOUND)));
    s.cmd("run 20");
    const double dt = s.lmp->update->dt;
    EXPECT_NEAR(s.eval(INFLOW), 1e-9 * 20 * dt, 1e-12 * 1e-9 * 20 * dt) << sol;
    EXPECT_NEAR(s.eval(STORED), s.eval(INFLOW), 1e-9 * s.eval(INFLOW)) << sol;
    EXPECT_GE(s.eval(PMIN), 0.0) << sol;
  }
}

TEST(FixPipedomainSolvers, ClassicLawUndrainedSqueezeIsExactImplicitly)
{
  // closed sample squeezed affinely: dP = Kf (V/V' - 1) everywhere at once, as explicitly
  LammpsSession s;
  s.cmds(flow_model(random_column(), "law classic storage 6e9 0.18 2e9 forces no solver implicit",
                    {}));
  s.cmds({"timestep 1e-3", "run 1", "change_box all x scale 0.999 y scale 0.999 remap", "run 1"});
  const double expect = 2e9 * (1.0 / (0.999 * 0.999) - 1.0);
  // round-off of the remap as in the explicit test, plus the solver tolerance
  const double tol = 1e-10 * 2e9 * 2e-3 + 1e-8 * expect;
  EXPECT_NEAR(s.eval(PMIN), expect, tol);
  EXPECT_NEAR(s.eval(PMAX), expect, tol);
  EXPECT_NEAR(s.eval(BALANCE), 0.0, 1e-9 * std::fabs(s.eval(STORED)));
}

TEST(FixPipedomainSolvers, CrackThatMergesDomainsMidRun)
{
  LammpsSession s;
  s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no solver implicit",
                    column_regions()));
  s.cmd("run 0");
  s.cmd("timestep " + std::to_string(1e3 * s.eval(BOUND)));
  s.cmd("run 5");
  const double n_before = s.eval("f_flow[11]");
  s.cmds(cut_bonds(0.05, 0.15, 0.25, 0.35)); // faces merge: a rebuild between runs
  s.cmd("run 5");
  EXPECT_LT(s.eval("f_flow[11]"), n_before);
  EXPECT_GE(s.eval(PMIN), -1e-9 * P0);
  EXPECT_LE(s.eval(PMAX), P0 * (1 + 1e-9));
  // a merged domain starts at the mean of its parts: that jump is no flow, so the balance
  // holds only up to it; the steps after it are conservative
  const double b0 = s.eval(BALANCE);
  s.cmd("run 5");
  EXPECT_NEAR(s.eval(BALANCE), b0, 1e-9 * s.eval(STORED));
}

TEST(FixPipedomainSolvers, EigenAndHypreAgreeOnOneRank)
{
  const std::string data = random_column();
  std::vector<std::vector<DomainPressure>> runs;
  for (const std::string linear : {"eigen", "eigen/cg", "hypre"}) {
    LammpsSession s;
    s.cmds(flow_model(data,
                      "pressure top 1e6 pressure bot 0 forces no solver implicit linear " + linear,
                      column_regions()));
    s.cmds({"timestep 1e5", "run 5"});
    runs.push_back(pressures_of(s));
  }
  // relative residual 1e-10 of the diagonally scaled system each update
  EXPECT_LT(max_difference(runs[0], runs[1]), 1e-8 * P0);
  EXPECT_LT(max_difference(runs[0], runs[2]), 1e-8 * P0);
  RecordProperty("eigen_vs_hypre_over_P0", sci(max_difference(runs[0], runs[2]) / P0));
}

TEST(FixPipedomainSolvers, AutoTakesExplicitWhenCheapAndImplicitWhenStiff)
{
  LammpsSession s;
  s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no solver auto",
                    column_regions()));
  s.cmd("run 0");
  const double bound = s.eval(BOUND);
  s.cmd("timestep " + std::to_string(3 * bound));
  s.cmd("run 2");
  EXPECT_EQ(s.eval(USED), 0); // 4 sub-steps: cheaper than a solve
  s.cmd("timestep " + std::to_string(1e4 * bound));
  s.cmd("run 2");
  EXPECT_EQ(s.eval(USED), 1);
  EXPECT_GT(s.eval(ITERS), 0);
}

namespace {
// 200 steps in one run, and 100 + 100 through a restart file: the same solves in the same
// order, so the pressures and the inflow agree to round-off
void expect_restart_continues(const std::string &solver, const std::string &dt,
                              const std::string &name)
{
  const std::string data = random_column(), restart = tmp(name);
  const std::string args = "pressure top 1e6 pressure bot 0 every 3 " + solver;
  std::vector<DomainPressure> cont;
  double inflow = 0.0;
  {
    LammpsSession s;
    s.cmds(flow_model(data, args, column_regions()));
    s.cmds({"timestep " + dt, "run 200"});
    cont = pressures_of(s);
    inflow = s.eval(INFLOW);
  }
  {
    LammpsSession s;
    s.cmds(flow_model(data, args, column_regions()));
    s.cmds({"timestep " + dt, "run 100", "write_restart " + restart});
  }
  LammpsSession s;
  s.cmds({"comm_modify vel yes cutoff 0.15", "read_restart " + restart, "pair_style zero 0.03",
          "pair_coeff * *"});
  s.cmds(column_regions());
  s.cmds({"compute net all pipedomain/polygon",
          "fix flow all pipedomain net mu " + std::to_string(MU) + " aperture 1e-5 1e6 0 " + args,
          "thermo_style custom step f_flow[*]", "run 100"});
  const auto after = pressures_of(s);
  EXPECT_LT(max_difference(after, cont), 1e-12 * P0);
  EXPECT_NEAR(s.eval(INFLOW), inflow, 1e-12 * inflow);
}
} // namespace

TEST(FixPipedomainSolvers, RestartContinuesAnImplicitRun)
{
  expect_restart_continues("solver implicit", "2000", "implicit.restart");
}

// BDF2 needs the pressures of the update before: the restart file carries them (a restart
// that restarted BDF2 from backward Euler steps differed by 2.7e-6 P0 here)
TEST(FixPipedomainSolvers, RestartContinuesABdf2Run)
{
  expect_restart_continues("solver implicit order 2", "20", "bdf2.restart");
}

namespace {
// a solve that cannot meet its tolerance in one iteration
void run_unconverged(const std::string &policy, const std::string &log)
{
  LammpsSession s(MPI_COMM_WORLD, policy == "error" ? "/dev/stderr" : "none");
  if (!log.empty()) s.cmd("log " + log);
  s.cmds(
      flow_model(random_column(),
                 "pressure top 1e6 pressure bot 0 forces no solver implicit linear hypre maxiter 1 "
                 "tolerance 1e-14 nonconverged " +
                     policy,
                 column_regions()));
  s.cmds({"timestep 1e5", "run 3"});
}
} // namespace

TEST(FixPipedomainSolvers, UnconvergedSolveWarnsWithTheNumbersOrEnds)
{
  const std::string log = tmp("unconverged.log");
  run_unconverged("warn", log);
  const std::string text = file_text(log);
  ASSERT_FALSE(text.empty());
  EXPECT_NE(text.find("stopped after 1 iterations"), std::string::npos);
  EXPECT_NE(text.find("> tolerance 1e-14; raise maxiter"), std::string::npos);
  EXPECT_DEATH(run_unconverged("error", ""),
               "pressure solve of step 1 .* stopped after 1 iterations");
}

TEST(FixPipedomainSolvers, Bdf2IsMoreAccurateThanBackwardEulerAndBalances)
{
  // 30 steps of 100 x the explicit bound after 1 MPa is applied, against an explicit run at
  // a tenth of the bound (its own error is ~1e-5 P0, far below either scheme's)
  const std::string data = random_column();
  auto run = [&](const std::string &args, double over, int steps, double *balance) {
    LammpsSession s;
    s.cmds(flow_model(data, "pressure top 1e6 pressure bot 0 forces no " + args, column_regions()));
    s.cmd("run 0");
    const double bound = s.eval(BOUND);
    s.cmd("timestep " + std::to_string(over * bound));
    s.cmd("run " + std::to_string(steps));
    if (balance) *balance = s.eval(BALANCE) / s.eval(INFLOW);
    return pressures_of(s);
  };
  double b1 = 0.0, b2 = 0.0;
  const auto ref = run("safety 0.1", 3000, 1, nullptr);
  const auto be = run("solver implicit", 100, 30, &b1);
  const auto bdf = run("solver implicit order 2", 100, 30, &b2);
  const double e1 = max_difference(be, ref), e2 = max_difference(bdf, ref);
  EXPECT_LT(e2, 0.25 * e1);
  EXPECT_NEAR(b1, 0.0, 1e-9);
  EXPECT_NEAR(b2, 0.0, 1e-9); // with the scheme's own storage measure
  RecordProperty("err_be_over_P0", sci(e1 / P0));
  RecordProperty("err_bdf2_over_P0", sci(e2 / P0));
}

// Adaptive BDF2 (keyword error): one update of 3000 x the explicit bound right after 1 MPa is
// applied, its sub-steps chosen from the estimated local error. The error against the
// reference follows the tolerance, a tighter one takes more sub-steps, and the fluid balances.
TEST(FixPipedomainSolvers, AdaptiveBdf2ErrorFollowsItsTolerance)
{
  const std::string data = random_column();
  struct Result {
    std::vector<DomainPressure> p;
    double balance = 0.0, substeps = 0.0;
  };
  auto run = [&](const std::string &args) {
    LammpsSession s;
    s.cmds(flow_model(data, "pressure top 1e6 pressure bot 0 forces no " + args, column_regions()));
    s.cmd("run 0");
    const double bound = s.eval(BOUND);
    const bool reference = args.find("safety") != std::string::npos;
    s.cmd("timestep " + std::to_string(reference ? 3000 * bound : 1500 * bound));
    s.cmd(reference ? "run 1" : "run 2");
    Result r;
    r.balance = s.eval(BALANCE) / s.eval(INFLOW);
    r.substeps = s.eval("f_flow[9]");
    r.p = pressures_of(s);
    return r;
  };
  const Result ref = run("safety 0.1");
  const Result loose = run("solver implicit order 2 error 1e-3");
  const Result tight = run("solver implicit order 2 error 1e-5");
  const double e3 = max_difference(loose.p, ref.p) / P0, e5 = max_difference(tight.p, ref.p) / P0;
  EXPECT_LT(e3, 3e-3);
  EXPECT_LT(e5, 0.2 * e3);
  EXPECT_GT(tight.substeps, loose.substeps); // of the last update
  EXPECT_NEAR(loose.balance, 0.0, 1e-9);
  EXPECT_NEAR(tight.balance, 0.0, 1e-9);
  RecordProperty("err_1e-3_over_P0", sci(e3));
  RecordProperty("err_1e-5_over_P0", sci(e5));
  RecordProperty("substeps_last_update", sci(loose.substeps) + " " + sci(tight.substeps));
}

TEST(FixPipedomainSolvers, StagingAdvancesPhysicalFluidTimeOnceSettled)
{
  // mechanical steps of 1e-6 s; each fluid update advances 500 s of fluid time, at the step
  // after the stage variable was found nonzero (checked at the end of every step)
  const std::string args =
      "pressure top 1e6 pressure bot 0 forces no solver implicit fluid/dt 500 ";
  {
    LammpsSession s;
    s.cmd("variable settled equal (step%10)==3");
    s.cmds(flow_model(random_column(), args + "stage v_settled", column_regions()));
    s.cmds({"timestep 1e-6", "run 30"});
    EXPECT_EQ(s.eval("f_flow[10]"), 3 * 500.0); // updates at steps 4, 14 and 24
    EXPECT_EQ(s.eval("f_flow[17]"), 10);        // mechanical steps of the last stage
    EXPECT_EQ(s.eval("f_flow[18]"), 0);         // none forced
    EXPECT_GT(s.eval(STORED), 0.0);
  }
  {
    // never settled: stage/max forces an update every 8 steps, and counts it
    LammpsSession s;
    s.cmd("variable settled equal 0");
    s.cmds(flow_model(random_column(), args + "stage v_settled stage/max 8", column_regions()));
    s.cmds({"timestep 1e-6", "run 30"});
    EXPECT_EQ(s.eval("f_flow[10]"), 3 * 500.0);
    EXPECT_EQ(s.eval("f_flow[18]"), 3);
  }
  {
    // without staging, fluid/dt with every 5: one update of 500 s per 5 steps
    LammpsSession s;
    s.cmds(flow_model(random_column(), args + "every 5", column_regions()));
    s.cmds({"timestep 1e-6", "run 30"});
    EXPECT_EQ(s.eval("f_flow[10]"), 6 * 500.0);
  }
}

// fluid/dt v_name: the variable is evaluated at each fluid update (here it grows with the
// step), and a value that is not a positive finite number ends the run naming it
TEST(FixPipedomainSolvers, FluidStepFromAVariableIsEvaluatedAtEachUpdate)
{
  LammpsSession s;
  s.cmd("variable dtf equal 100*step");
  s.cmds(
      flow_model(random_column(),
                 "pressure top 1e6 pressure bot 0 forces no solver implicit fluid/dt v_dtf every 2",
                 column_regions()));
  s.cmds({"timestep 1e-6", "run 10"});
  // updates at steps 2, 4, ..., 10: 100 x (2 + 4 + 6 + 8 + 10) s
  EXPECT_EQ(s.eval("f_flow[10]"), 100.0 * 30);
}

// The last output counts the pipes whose aperture is at amax, each once over all ranks: with
// amax below a0 every pipe that carries flow is capped, i.e. all pipes but the impermeable
// boundary ones (these columns have no boundary condition on a void)
TEST(FixPipedomainSolvers, CappedPipesAreCountedOnce)
{
  // the count after two implicit updates, and the pipes that carry flow (all but the
  // impermeable boundary ones), with the given cap
  auto run_with_cap = [](const std::string &amax) {
    LammpsSession s;
    s.cmds(flow_model(random_column(),
                      "pressure top 1e6 pressure bot 0 forces no solver implicit amax " + amax,
                      column_regions()));
    s.cmds({"timestep 20", "run 2"});
    auto *fix = flow_fix(s);
    const auto *net = network(s);
    return std::make_pair(fix->compute_vector(fix->size_vector - 1),
                          net->global[LAMMPS_NS::FixPipedomainNetwork::PIPES] -
                              net->global[LAMMPS_NS::FixPipedomainNetwork::BOUNDARY_PIPES]);
  };
  const auto below_a0 = run_with_cap("5e-6");
  EXPECT_EQ(below_a0.first, below_a0.second);
  EXPECT_GT(below_a0.first, 0.0);
  EXPECT_EQ(run_with_cap("1").first, 0.0);
}

namespace {
void run_with_a_fluid_step_of_zero()
{
  LammpsSession s(MPI_COMM_WORLD, "/dev/stderr");
  s.cmd("variable dtf equal 0*step");
  s.cmds(flow_model(random_column(),
                    "pressure top 1e6 pressure bot 0 forces no solver implicit fluid/dt v_dtf",
                    column_regions()));
  s.cmds({"timestep 1e-6", "run 2"});
}
} // namespace

TEST(FixPipedomainSolvers, FluidStepVariableOfZeroIsAnError)
{
  EXPECT_DEATH(run_with_a_fluid_step_of_zero(),
               "fluid/dt variable dtf is 0 at step 1; it must be a finite number > 0");
}

namespace {
std::string run_far_above_the_bound(const std::string &extra, const std::string &log)
{
  LammpsSession s(MPI_COMM_WORLD, extra.empty() ? "none" : "/dev/stderr");
  if (!log.empty()) s.cmd("log " + log);
  s.cmds(flow_model(random_column(), "pressure top 1e6 pressure bot 0 forces no " + extra,
                    column_regions()));
  s.cmd("run 0");
  s.cmd("timestep " + std::to_string(3000 * s.eval(BOUND)));
  s.cmd("run 3");
  return log;
}
} // namespace

TEST(FixPipedomainSolvers, RunawaySubstepsWarnOnceOrEndTheRun)
{
  const std::string log = run_far_above_the_bound("", tmp("substeps.log"));
  const std::string text = file_text(log);
  ASSERT_FALSE(text.empty());
  const auto first = text.find("explicit sub-steps in the fluid update");
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(text.find("explicit sub-steps in the fluid update", first + 1),
            std::string::npos); // once
  EXPECT_NE(text.find("use solver implicit or auto"), std::string::npos);
  EXPECT_DEATH(run_far_above_the_bound("substeps/max 100", ""),
               "explicit sub-steps .* \\(substeps/max 100\\)");
}

namespace {
// a boundary pressure no bond can hold, with the fluid forces on: the particles fly apart
void run_with_a_pressure_no_rock_holds(const std::string &solver)
{
  LammpsSession s(MPI_COMM_WORLD, "/dev/stderr");
  s.cmds(flow_model(random_column(), "pressure top 1e30 pressure bot 0 forces yes solver " + solver,
                    column_regions()));
  s.cmds(
      {"fix integrate all nve/sphere disc", "fix plane all enforce2d", "timestep 1e-5", "run 200"});
}
} // namespace

TEST(FixPipedomainSolvers, PressuresOrAreasThatAreNotFiniteEndTheRunWithTheCause)
{
#ifdef PIPEDOMAIN_LAMMPS_2025
  GTEST_SKIP() << "LAMMPS 2025 stops this run itself when the flying atoms leave the box";
#endif
  // the implicit update counts them in a pass of its own, the explicit one as it goes
  for (const std::string solver : {"implicit", "explicit"})
    EXPECT_DEATH(run_with_a_pressure_no_rock_holds(solver),
                 "domain pressures or areas are not finite after the fluid update of step .* "
                 "boundary values up to 1e\\+30 Pa")
        << solver;
}
