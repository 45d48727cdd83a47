// Cost of the pipe-domain network against the mechanical step on one large bonded packing:
//   bench_polygon [width height] [--rebuilds N] (m; default 8 x 8: ~104,000 disks of radius
//   0.01-0.015 m)
// Prints the time of one mechanical step (bonds, contacts, integration, damping), of a
// network rebuild, of the per-step geometry update, and of a run that updates the network
// every step, each as a ratio to the mechanical step. tools/bench-polygon.sh runs it. With
// --rebuilds N only the mean of N rebuilds in a row, after one timed mechanical run: the
// rebuild's own cost, to compare two builds of it (with the planarity test carried over from
// the build before, then tested in full every time).
#include "compute_pipedomain_polygon.h"
#include "disk_packing.h"
#include "pipedomain_register.h"

#include "atom.h"
#include "bond.h"
#include "fix.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
} // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  int rebuilds_only = 0;
  std::vector<std::string> size;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--rebuilds" && i + 1 < argc)
      rebuilds_only = std::atoi(argv[++i]);
    else
      size.emplace_back(argv[i]);
  }
  const double w = size.size() >= 2 ? std::atof(size[0].c_str()) : 8.0,
               h = size.size() >= 2 ? std::atof(size[1].c_str()) : 8.0;
  const std::string data = "/tmp/bench_polygon.data";
  if (me == 0) {
    pipedomain::PackingSpec s;
    s.xhi = w;
    s.yhi = h;
    s.seed = 1;
    pipedomain::write_lammps_data(data, s, pipedomain::pack_disks(s), 2500.0, "bench");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const char *args[] = {"lmp", "-log", "none", "-screen", "none", "-nocite"};
  auto *lmp = new LAMMPS(6, const_cast<char **>(args), MPI_COMM_WORLD);
  pipedomain::register_styles(lmp);
  auto cmd = [&](const std::string &c) {
    lmp->input->one(c);
  };
  for (const char *c :
       {"units si", "dimension 2", "boundary f f p", "atom_style hybrid sphere bond", "newton on",
        "comm_modify vel yes cutoff 0.15"})
    cmd(c);
  cmd("read_data " + data + " extra/bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 40");
  for (const char *c :
       {"mass * 1.0", "set type * density/disc 2500", "pair_style granular",
        "pair_coeff * * hooke 2.0e10 0.0 tangential linear_history 8.0e9 0.0 0.5",
        "bond_style parallel", "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80",
        "create_bonds/contact all btype 1 tol 1e-6", "special_bonds lj/coul 1 1 1", "timestep 2e-7",
        "fix integrate all nve/sphere disc", "fix damp all damping/local 0.7",
        "fix plane all enforce2d", "velocity all set 0.0 -1e-3 0.0", "thermo 0",
        "compute net all pipedomain/polygon", "run 0"})
    cmd(c);

  const int nsteps = 100;
  auto timed_run = [&](const std::string &extra) {
    if (!extra.empty()) cmd(extra);
    cmd("run 20"); // warm-up
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    cmd("run " + std::to_string(nsteps));
    return (MPI_Wtime() - t0) / nsteps;
  };
  auto *net = dynamic_cast<ComputePipedomainPolygon *>(
                  lmp->modify->compute[lmp->modify->find_compute("net")])
                  ->network();
  // rounds of (mechanical steps, rebuild, geometry updates): the machine's speed drifts, so
  // each ratio is taken within a round and the median over rounds is reported
  if (rebuilds_only > 0) {
    const double step = timed_run("");
    MPI_Barrier(MPI_COMM_WORLD);
    // each kind of rebuild in a row: the planarity test carried over (as in a run whose
    // particles moved little since the last rebuild), then in full
    for (const bool in_full : {false, true}) {
      MPI_Barrier(MPI_COMM_WORLD);
      const double t0 = MPI_Wtime();
      for (int r = 0; r < rebuilds_only; ++r) net->rebuild_now(in_full);
      const double each = (MPI_Wtime() - t0) / rebuilds_only;
      if (me == 0)
        std::printf("network rebuild, planarity %s, mean of %d in a row: %.4e s = %.3f mechanical "
                    "steps of %.4e s\n",
                    in_full ? "in full" : "carried over", rebuilds_only, each, each / step, step);
    }
    delete lmp;
    MPI_Finalize();
    return 0;
  }
  std::vector<double> steps, rebuild, rebuild_full, geometry;
  for (int round = 0; round < 5; ++round) {
    steps.push_back(timed_run(""));
    MPI_Barrier(MPI_COMM_WORLD);
    double t0 = MPI_Wtime();
    net->rebuild_now(); // the planarity test carried over: the particles moved ~1e-8 m
    rebuild.push_back((MPI_Wtime() - t0) / steps.back());
    MPI_Barrier(MPI_COMM_WORLD);
    t0 = MPI_Wtime();
    net->rebuild_now(true);
    rebuild_full.push_back((MPI_Wtime() - t0) / steps.back());
    std::vector<double> g;
    for (int k = 0; k < 20; ++k) {
      t0 = MPI_Wtime();
      net->geometry(false);
      g.push_back(MPI_Wtime() - t0);
    }
    geometry.push_back(median(g) / steps.back());
  }
  const double step = median(steps);
  // the network followed every step, as the flow fix will (re-map on re-neighbouring steps)
  const double step_with = timed_run("fix follow all ave/time 1 1 1 c_net[6]");
  // the same run with the network off again: what the machine's drift alone makes of it
  const double step_again = timed_run("unfix follow");

  // seepage coupled to every step: water (mu 1e-3 Pa s), a0 1e-5 m, 1 MPa at the top; the
  // stable fluid step (~4e-3 s) is far above dt, so one fluid step per mechanical step.
  // Rounds again alternate runs with and without the fix.
  cmd("region top block INF INF " + std::to_string(h - 0.03) + " INF INF INF units box");
  cmd("region bot block INF INF INF 0.03 INF INF units box");
  std::vector<double> flow_ratio, flow10_ratio;
  double nsub = 0.0;
  const std::string flow =
      "fix flow all pipedomain net mu 1e-3 aperture 1e-5 1e6 0.1 pressure top 1e6 pressure bot 0";
  for (int round = 0; round < 3; ++round) {
    const double off = timed_run("");
    const double on = timed_run(flow);
    nsub = lmp->modify->fix[lmp->modify->find_fix("flow")]->compute_vector(8);
    cmd("unfix flow");
    const double on10 = timed_run(flow + " every 10");
    cmd("unfix flow");
    flow_ratio.push_back(on / off);
    flow10_ratio.push_back(on10 / off);
  }

  if (me == 0) {
    int np;
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    std::printf("disks %lld  bonds %lld  ranks %d  domains %.0f  voids %.0f  pipes %.0f\n",
                static_cast<long long>(lmp->atom->natoms),
                static_cast<long long>(lmp->atom->nbonds), np,
                net->global[FixPipedomainNetwork::DOMAINS],
                net->global[FixPipedomainNetwork::VOIDS], net->global[FixPipedomainNetwork::PIPES]);
    std::printf("%-44s %12s %10s\n", "what", "seconds", "x step");
    std::printf("%-44s %12.4e %10.3f\n", "mechanical step (median of 5 runs of 100)", step, 1.0);
    std::printf("%-44s %12.4e %10.3f\n", "network rebuild (median ratio of 5)",
                median(rebuild) * step, median(rebuild));
    std::printf("%-44s %12.4e %10.3f\n", "network rebuild, planarity in full (of 5)",
                median(rebuild_full) * step, median(rebuild_full));
    std::printf("%-44s %12.4e %10.4f\n", "area update (median ratio of 5 x 20)",
                median(geometry) * step, median(geometry));
    std::printf("%-44s %12.4e %10.4f\n", "step with the network followed every step", step_with,
                step_with / step);
    std::printf("%-44s %12.4e %10.4f\n", "mechanical step again, network off", step_again,
                step_again / step);
    std::printf("%-44s %12.4e %10.4f  (median of 3 on/off pairs; %.0f fluid sub-step per step)\n",
                "step with fix pipedomain, forces on", median(flow_ratio) * step,
                median(flow_ratio), nsub);
    std::printf("%-44s %12.4e %10.4f  (fluid updated every 10 steps, forces every step)\n",
                "step with fix pipedomain every 10", median(flow10_ratio) * step,
                median(flow10_ratio));
  }
  if (me == 0) std::printf("rebuilds in all: %.0f\n", net->global[FixPipedomainNetwork::REBUILDS]);

  // memory per disk, summed over the ranks: the network (its fix, the face records), the
  // fluid (fix pipedomain, its pressure tables), the bond states and the bond style's caches;
  // after one step, so that what the first fluid update makes (the domain halo) is there
  cmd(flow);
  cmd("run 1");
  double mem[3] = {0.0, 0.0, 0.0}, all[3];
  for (int i = 0; i < lmp->modify->nfix; ++i) {
    Fix *f = lmp->modify->fix[i];
    const std::string style = f->style;
    const int part = style == "PIPEDOMAIN/NETWORK" || style == "PIPEDOMAIN/POLYGON/STATE" ? 0
                     : style == "pipedomain" || style == "PIPEDOMAIN/PRESSURE"            ? 1
                     : style == "BOND/PARALLEL/STATE"                                     ? 2
                                                                                          : -1;
    if (part >= 0) mem[part] += f->memory_usage();
  }
  mem[2] += lmp->force->bond->memory_usage(); // its per-entry caches
  MPI_Allreduce(mem, all, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  const double n = static_cast<double>(lmp->atom->natoms);
  if (me == 0)
    std::printf("memory per disk (bytes): network %.0f  fluid %.0f  bond states %.0f\n", all[0] / n,
                all[1] / n, all[2] / n);
  delete lmp;
  MPI_Finalize();
  return 0;
}
