// Speed against error of the pressure solvers (a benchmark, not a test); tools/bench-solvers.sh
// runs every part and draws doc/img/solver_speed_error.png.
//
//   bench_solvers column  [out.tsv [only]]  the paper's seepage column (1 m x 2 m, radii 0.01-0.015
//   m,
//                                    mu 0.8333, 1 MPa on top, flow only): error at points A-G
//                                    and over the whole field against a converged reference,
//                                    against wall time and fluid steps, for every solver
//   bench_solvers network [w h]      a w x h bonded packing (default 8 x 8 m, ~1e5 disks):
//                                    one steady solve (what it adds to a bare `run 1`) in
//                                    mechanical steps of the same run, and the wall time of an
//                                    implicit flow run (run it under mpirun -np 1 and -np 2)
#include "fix_pipedomain.h"

#include "compute_pipedomain_polygon.h"
#include "disk_packing.h"
#include "pipedomain_register.h"

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "variable.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

int me = 0;

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string num(double v)
{
  char b[32];
  std::snprintf(b, sizeof(b), "%.10g", v);
  return b;
}

class Session {
 public:
  explicit Session(MPI_Comm comm = MPI_COMM_WORLD)
  {
    // BENCH_SCREEN=/dev/stderr shows LAMMPS's output
    const char *screen = std::getenv("BENCH_SCREEN") ? std::getenv("BENCH_SCREEN") : "none";
    const char *args[] = {"lmp", "-log", "none", "-screen", screen, "-nocite"};
    lmp = new LAMMPS(6, const_cast<char **>(args), comm);
    pipedomain::register_styles(lmp);
  }
  ~Session() { delete lmp; }
  void cmd(const std::string &c) { lmp->input->one(c); }
  double eval(const std::string &e)
  {
    cmd("variable b_tmp equal " + e);
    return lmp->input->variable->compute_equal("v_b_tmp");
  }
  double timed(const std::string &c)
  {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    cmd(c);
    MPI_Barrier(MPI_COMM_WORLD);
    return MPI_Wtime() - t0;
  }
  // pressure of every domain by id (this rank's domains; the benchmarks run the column serially)
  std::map<long long, double> pressures()
  {
    auto *m = lmp->modify;
    auto *net =
        dynamic_cast<ComputePipedomainPolygon *>(m->compute[m->find_compute("net")])->network();
    auto *fix = dynamic_cast<FixPipedomain *>(m->fix[m->find_fix("flow")]);
    std::map<long long, double> p;
    for (int d = 0; d < net->num_domains(); ++d) p[net->dom_id[d]] = fix->domain_pressures()[d];
    return p;
  }
  LAMMPS *lmp;
};

void write_packing(const std::string &path, double w, double h)
{
  if (me == 0) {
    pipedomain::PackingSpec s;
    s.xhi = w;
    s.yhi = h;
    s.seed = 1;
    pipedomain::write_lammps_data(path, s, pipedomain::pack_disks(s), 2500.0, "bench");
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

void bonded_scene(Session &s, const std::string &data)
{
  for (const char *c :
       {"units si", "dimension 2", "boundary f f p", "atom_style hybrid sphere bond", "newton on",
        "comm_modify vel yes cutoff 0.15"})
    s.cmd(c);
  s.cmd("read_data " + data +
        " extra/bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 40");
  for (const char *c : {"mass * 1.0", "set type * density/disc 2500", "pair_style granular",
                        "pair_coeff * * hooke 2.0e10 0.0 tangential linear_history 8.0e9 0.0 0.5",
                        "bond_style parallel", "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80",
                        "create_bonds/contact all btype 1 tol 1e-6", "special_bonds lj/coul 1 1 1",
                        "compute net all pipedomain/polygon"})
    s.cmd(c);
}

// ---- the column ----

const double P0 = 1e6;
const std::vector<double> point_y = {1.9, 1.6, 1.3, 1.0, 0.7, 0.4, 0.1}; // A-G at x = 0.5 m
const std::vector<double> checkpoints = {1e4, 3e4, 6e4, 1.2e5};          // fluid time (s)

void column_flow(Session &s, const std::string &data, const std::string &extra)
{
  bonded_scene(s, data);
  s.cmd("region top block INF INF 1.97 INF INF INF units box");
  s.cmd("region bot block INF INF INF 0.03 INF INF units box");
  std::string mon;
  for (double y : point_y) mon += " monitor 0.5 " + num(y);
  s.cmd("fix flow all pipedomain net mu 0.8333 aperture 1e-5 1e6 0.1 storage 6e9 0.18 2e9 "
        "pressure top 1e6 pressure bot 0 forces no" +
        mon + " " + extra);
  s.cmd("thermo_style custom step f_flow[10]");
  s.cmd("run 0");
}

struct Snapshot {
  std::vector<double> points;
  std::map<long long, double> field;
};

Snapshot snapshot(Session &s)
{
  Snapshot sn;
  for (int k = 0; k < 7; ++k) sn.points.push_back(s.eval("f_flow[" + std::to_string(21 + k) + "]"));
  sn.field = s.pressures();
  return sn;
}

// max |a - b| / P0 at the points and over the field
std::pair<double, double> error_of(const Snapshot &a, const Snapshot &b)
{
  double ep = 0.0, ef = 0.0;
  for (int k = 0; k < 7; ++k) ep = std::max(ep, std::fabs(a.points[k] - b.points[k]) / P0);
  for (const auto &[id, p] : a.field) ef = std::max(ef, std::fabs(p - b.field.at(id)) / P0);
  return {ep, ef};
}

struct Trajectory {
  std::string method;
  double dt = 0.0;
  std::vector<Snapshot> at;
  std::vector<double> wall, fluid_steps;
};

// run a method through the checkpoints; dt is the LAMMPS (= fluid) step. Adaptive BDF2
// takes a number of sub-steps per update of its own: it runs one step at a time and counts.
Trajectory transient(const std::string &data, const std::string &method, const std::string &extra,
                     double dt_over_bound, double dt_fixed, bool adaptive = false)
{
  Session s;
  column_flow(s, data, extra);
  const double bound = s.eval("f_flow[8]");
  Trajectory t;
  t.method = method;
  t.dt = dt_fixed > 0 ? dt_fixed : dt_over_bound * bound;
  s.cmd("timestep " + num(t.dt));
  double now = 0.0, wall = 0.0, sub = 0.0;
  for (double c : checkpoints) {
    // steps to land on the checkpoint: the last one shortened
    while (now < c * (1 - 1e-12)) {
      const double step = std::min(t.dt, c - now);
      const long long n = static_cast<long long>(std::floor((c - now) / t.dt * (1 + 1e-12)));
      if (adaptive && n >= 1 && step == t.dt) {
        s.cmd("timestep " + num(t.dt));
        for (long long k = 0; k < n; ++k) {
          wall += s.timed(k == 0 ? "run 1" : "run 1 pre no post no");
          sub += s.eval("f_flow[9]");
        }
        now += n * t.dt;
      } else if (n >= 1 && step == t.dt) {
        s.cmd("timestep " + num(t.dt));
        wall += s.timed("run " + std::to_string(n));
        sub += n * s.eval("f_flow[9]");
        now += n * t.dt;
      } else {
        s.cmd("timestep " + num(c - now));
        wall += s.timed("run 1");
        sub += s.eval("f_flow[9]");
        now = c;
      }
    }
    t.at.push_back(snapshot(s));
    t.wall.push_back(wall);
    t.fluid_steps.push_back(sub);
  }
  return t;
}

void bench_column(const std::string &out, const std::string &only)
{
  const std::string data = "/tmp/bench_solvers_column.data";
  write_packing(data, 1.0, 2.0);
  if (me == 0) std::printf("column: reference runs...\n");
  // converged references: explicit at a tenth of the stable step (transient), and a steady
  // solve by sparse Cholesky (steady state)
  const Trajectory ref = transient(data, "reference", "safety 0.09", 0, 2000);
  Snapshot steady_ref;
  double steady_wall = 0.0, steady_solve = 0.0;
  {
    Session s;
    column_flow(s, data, "solver steady linear eigen tolerance 1e-14");
    s.cmd("timestep 1");
    steady_wall = s.timed("run 1");
    steady_solve = s.eval("f_flow[15]+f_flow[16]");
    steady_ref = snapshot(s);
  }
  std::FILE *f = me == 0 ? std::fopen(out.c_str(), "w") : nullptr;
  if (f)
    std::fprintf(f, "method\tdt_s\tfluid_time_s\tfluid_steps\twall_s\terr_points\terr_field\n");
  // only: run just the methods whose name contains it (the references always run)
  auto wanted = [&](const std::string &m) {
    return only.empty() || m.find(only) != std::string::npos;
  };
  auto row = [&](const Trajectory &t) {
    for (std::size_t c = 0; c < checkpoints.size(); ++c) {
      const auto e = error_of(t.at[c], ref.at[c]);
      if (f)
        std::fprintf(f, "%s\t%.6g\t%.6g\t%.0f\t%.6g\t%.3e\t%.3e\n", t.method.c_str(), t.dt,
                     checkpoints[c], t.fluid_steps[c], t.wall[c], e.first, e.second);
      if (me == 0)
        std::printf(
            "%-22s dt %9.4g  t %8.3g s  steps %9.0f  wall %8.4f s  err A-G %.2e  field %.2e\n",
            t.method.c_str(), t.dt, checkpoints[c], t.fluid_steps[c], t.wall[c], e.first, e.second);
    }
  };
  row(ref);
  if (wanted("explicit at the bound"))
    row(transient(data, "explicit at the bound", "safety 1", 0.9, 0));
  if (wanted("explicit sub-cycled")) row(transient(data, "explicit sub-cycled", "", 0, 2000));
  for (double k : {10.0, 100.0, 1000.0, 1e4})
    if (wanted("implicit " + num(k) + "x"))
      row(transient(data, "implicit " + num(k) + "x", "solver implicit", k, 0));
  for (double k : {10.0, 100.0, 300.0, 1000.0, 1e4})
    if (wanted("BDF2 " + num(k) + "x"))
      row(transient(data, "BDF2 " + num(k) + "x", "solver implicit order 2", k, 0));
  // adaptive BDF2: updates of 1e3 and 1e4 times the bound, sub-steps as the error allows
  for (double e : {3e-3, 1e-3, 1e-4})
    for (double k : {1000.0, 1e4}) {
      const std::string m = "BDF2 error " + num(e) + " " + num(k) + "x";
      if (wanted(m)) row(transient(data, m, "solver implicit order 2 error " + num(e), k, 0, true));
    }

  // the steady state: the explicit path (sub-cycled, 2000 s steps) until it is within
  // 1e-6 P0 of the steady solve everywhere, against one steady solve
  double explicit_wall = 0.0, fluid = 0.0, err = 1.0;
  if (wanted("steady")) {
    Session s;
    column_flow(s, data, "");
    s.cmd("timestep 2000");
    while (err > 1e-6 && fluid < 2e6) {
      explicit_wall += s.timed("run 10");
      fluid += 2e4;
      err = error_of(snapshot(s), steady_ref).second;
    }
  }
  if (me == 0) {
    std::printf(
        "steady: explicit sub-cycled reaches 1e-6 P0 after %.3g s fluid time, %.3f s wall\n", fluid,
        explicit_wall);
    std::printf("steady: one steady solve %.4f s wall (run 1), %.4f s in the solver: %.0fx less "
                "wall time\n",
                steady_wall, steady_solve, explicit_wall / steady_wall);
  }
  if (f) {
    std::fprintf(
        f,
        "# "
        "steady\texplicit_wall_s\t%.6g\tfluid_time_s\t%.6g\tsteady_wall_s\t%.6g\tsolver_s\t%.6g\n",
        explicit_wall, fluid, steady_wall, steady_solve);
    std::fclose(f);
  }
}

// ---- the large network ----

void bench_network(double w, double h)
{
  const std::string data = "/tmp/bench_solvers_network.data";
  write_packing(data, w, h);
  Session s;
  bonded_scene(s, data);
  for (const char *c :
       {"timestep 2e-7", "fix integrate all nve/sphere disc", "fix damp all damping/local 0.7",
        "fix plane all enforce2d", "velocity all set 0.0 -1e-3 0.0", "thermo 0"})
    s.cmd(c);
  s.cmd("region top block INF INF " + num(h - 0.03) + " INF INF INF units box");
  s.cmd("region bot block INF INF INF 0.03 INF INF units box");
  s.cmd("run 20");
  int np;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  // rounds: mechanical steps, a bare `run 1`, then a `run 1` with one steady solve, as ratios
  // within the round. The solve's cost is what the fix adds to the bare `run 1` (its set-up
  // on the built network and the solve); `run 1` itself also pays LAMMPS's set-up of a run (a
  // neighbour build and a force evaluation, ~4 steps), which is printed beside it.
  std::vector<double> step, solve_ratio, solve_ratio_step, solver_ratio;
  double its = 0.0;
  // BENCH_STEADY="linear hypre ..." tries other solver settings
  const char *extra = std::getenv("BENCH_STEADY");
  const std::string flow =
      std::string("fix flow all pipedomain net mu 1e-3 aperture 1e-5 1e6 0.1 pressure top 1e6 "
                  "pressure bot 0 solver steady ") +
      (extra ? extra : "");
  for (int round = 0; round < 3; ++round) {
    const double mech = s.timed("run 50") / 50;
    const double bare = s.timed("run 1"); // LAMMPS's set-up of a run and one step
    s.cmd(flow);
    s.cmd("run 0");                       // the network and the fix set up
    const double with = s.timed("run 1"); // the same with one steady solve
    its = s.eval("f_flow[13]");
    const double in_solver = s.eval("f_flow[15]+f_flow[16]");
    s.cmd("unfix flow");
    step.push_back(mech);
    solve_ratio.push_back((with - bare) / mech);
    solve_ratio_step.push_back((with - mech) / mech);
    solver_ratio.push_back(in_solver / mech);
  }
  // an implicit flow-only run: 20 updates at 1e3 x the explicit bound (hypre on any ranks)
  Session f;
  bonded_scene(f, data);
  f.cmd("region top block INF INF " + num(h - 0.03) + " INF INF INF units box");
  f.cmd("region bot block INF INF INF 0.03 INF INF units box");
  f.cmd("fix flow all pipedomain net mu 1e-3 aperture 1e-5 1e6 0.1 pressure top 1e6 pressure bot 0 "
        "forces no solver implicit linear hypre");
  f.cmd("thermo 0");
  f.cmd("run 0");
  f.cmd("timestep " + num(1e3 * f.eval("f_flow[8]")));
  // per update: the difference of a 40-update and a 20-update run, so that each run's own
  // set-up (a neighbour build, the network's re-mapping, two force evaluations) cancels;
  // the older measure, a 20-update run's wall time over 20, beside it
  std::vector<double> runs, runs_with_setup;
  for (int r = 0; r < 3; ++r) {
    const double t20 = f.timed("run 20"), t40 = f.timed("run 40");
    runs.push_back((t40 - t20) / 20);
    runs_with_setup.push_back(t20 / 20);
  }
  const double ndomains = f.eval("f_flow[11]"), iterations = f.eval("f_flow[13]"); // on all ranks
  if (me == 0) {
    std::printf("network: disks %lld ranks %d domains %.0f\n",
                static_cast<long long>(s.lmp->atom->natoms), np, ndomains);
    std::printf("mechanical step (median of 3 runs of 50)          %10.4e s\n", median(step));
    std::printf("one steady solve, added to a bare run 1 (median of 3) %8.2f mechanical steps (%g "
                "PCG iterations)\n",
                median(solve_ratio), its);
    std::printf("  of which in the linear solver                     %10.2f mechanical steps\n",
                median(solver_ratio));
    std::printf("  (counted against one step, not a bare run 1:      %10.2f mechanical steps)\n",
                median(solve_ratio_step));
    std::printf("implicit flow update at 1e3 x bound (median of 3 x 20, hypre, %g PCG iterations) "
                "%10.4e s\n",
                iterations, median(runs));
    std::printf("  (a 20-update run's wall time over 20, its set-up included: %10.4e s)\n",
                median(runs_with_setup));
  }
}

} // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // progress lines as they come
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "column") {
    bench_column(argc > 2 ? argv[2] : "solver_bench_column.tsv", argc > 3 ? argv[3] : "");
  } else if (mode == "network") {
    bench_network(argc > 3 ? std::atof(argv[2]) : 8.0, argc > 3 ? std::atof(argv[3]) : 8.0);
  } else if (me == 0) {
    std::fprintf(stderr, "usage: bench_solvers column [out.tsv] | network [width height]\n");
  }
  MPI_Finalize();
  return mode == "column" || mode == "network" ? 0 : 1;
}
