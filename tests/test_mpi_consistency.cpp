// The same bonded specimen under compression on 1 rank and on all ranks of this run, and a
// run restarted halfway against the continuous one: per-atom results agree to round-off.
#include "disk_packing.h"
#include "lammps_session.h"
#include "mpi_workdir.h"
#include "thrown_disk_scene.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace {
int rank()
{
  return world_rank();
}
std::string workdir()
{
  return mpi_workdir();
}

std::string specimen()
{
  return shared_packing("specimen.data", 0.25, 0.5, 5);
}

// Model definition shared by the fresh and the restarted run (pair style after read_restart).
// contacts: granular contact in parallel with the bonds, or bonds alone.
std::vector<std::string> model(bool contacts)
{
  std::vector<std::string> pair = {"pair_style zero 0.04", "pair_coeff * *"};
  if (contacts)
    pair = {"pair_style granular",
            "pair_coeff * * hooke 2.0e10 0.0 tangential linear_history 8.0e9 0.0 0.5"};
  std::vector<std::string> rest = {
      // undamped: a velocity-dependent force sees v(n) in LAMMPS's setup but v(n-1/2) in
      // the step, so any damping fix makes a restarted run differ at O(dt); local damping
      // also switches with sign(v), turning round-off into O(alpha F) jumps
      "timestep 2e-7",
      "fix integrate rock nve/sphere disc",
      "fix mtop top move linear 0 -0.2 0",
      "fix mbot bot move linear 0 0.2 0",
      "fix plane all enforce2d",
      "compute bp all bond/parallel",
      "thermo_style custom step ebond c_bp[1] c_bp[2] c_bp[3]",
      "thermo 100"};
  pair.insert(pair.end(), rest.begin(), rest.end());
  return pair;
}

void build(LammpsSession &s, const std::string &data, bool contacts)
{
  s.cmds(
      {"units si", "dimension 2", "boundary f f p", "atom_style hybrid sphere bond", "newton on",
       "comm_modify vel yes",
       "read_data " + data + " extra/bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 40",
       "mass * 1.0", "set type * density/disc 2500", "bond_style parallel",
       "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80"});
  s.cmds({"pair_style granular",
          "pair_coeff * * hooke 2.0e10 0.0 tangential linear_history 8.0e9 0.0 0.5",
          "create_bonds/contact all btype 1 tol 1e-6", "special_bonds lj/coul 1 1 1",
          "region rtop block INF INF 0.47 INF INF INF",
          "region rbot block INF INF INF 0.03 INF INF", "group top region rtop",
          "group bot region rbot", "group platens union top bot",
          "group rock subtract all platens"});
  s.cmds(model(contacts));
}

struct Snapshot {
  std::vector<double> x, v, omega;
  double bonds_intact = 0, broken = 0;
};

Snapshot snapshot(LammpsSession &s)
{
  Snapshot out;
  const int n = static_cast<int>(s.lmp->atom->natoms);
  out.x.resize(3 * n);
  out.v.resize(3 * n);
  out.omega.resize(3 * n);
  lammps_gather_atoms(s.lmp, (char *)"x", 1, 3, out.x.data());
  lammps_gather_atoms(s.lmp, (char *)"v", 1, 3, out.v.data());
  lammps_gather_atoms(s.lmp, (char *)"omega", 1, 3, out.omega.data());
  out.bonds_intact = s.eval("c_bp[1]");
  out.broken = s.eval("c_bp[2]+c_bp[3]");
  return out;
}

double max_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  double d = 0;
  for (size_t i = 0; i < a.size(); i++) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

double max_abs(const std::vector<double> &a)
{
  double d = 0;
  for (double v : a) d = std::max(d, std::fabs(v));
  return d;
}

// Broadcast rank 0's reference so every rank can compare (the reference ran on rank 0 only).
void share(Snapshot &s, int n)
{
  s.x.resize(3 * n);
  s.v.resize(3 * n);
  s.omega.resize(3 * n);
  MPI_Bcast(s.x.data(), 3 * n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(s.v.data(), 3 * n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(s.omega.data(), 3 * n, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(&s.bonds_intact, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(&s.broken, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

constexpr int kSteps = 1000; // strain 1.6e-4: elastic, far from the first bond failure
} // namespace

// Decomposition and restart change only the order of sums. Over this elastic, undamped run
// the measured relative differences in v and omega are <= 2e-14 (bitwise 0 for a restart of
// bonds alone); 1e-12 leaves room for round-off growth, not for a physics difference.
constexpr double kRelTol = 1e-12;

class MpiConsistency : public ::testing::TestWithParam<bool> {};

TEST_P(MpiConsistency, SameTrajectoryOnOneAndManyRanks)
{
  const bool contacts = GetParam();
  const std::string data = specimen();
  Snapshot ref;
  int natoms = 0;
  if (rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    build(one, data, contacts);
    one.cmd("run " + std::to_string(kSteps));
    ref = snapshot(one);
    natoms = static_cast<int>(one.lmp->atom->natoms);
  }
  MPI_Bcast(&natoms, 1, MPI_INT, 0, MPI_COMM_WORLD);
  share(ref, natoms);

  LammpsSession all;
  build(all, data, contacts);
  all.cmd("run " + std::to_string(kSteps));
  const Snapshot par = snapshot(all);

  ASSERT_EQ(static_cast<int>(all.lmp->atom->natoms), natoms);
  EXPECT_EQ(par.bonds_intact, ref.bonds_intact);
  EXPECT_EQ(par.broken, ref.broken);
  EXPECT_GT(max_abs(ref.omega), 0.0);
  // displacements are ~1e-4 m
  EXPECT_LT(max_diff(par.x, ref.x), 1e-13);
  EXPECT_LT(max_diff(par.v, ref.v), kRelTol * max_abs(ref.v));
  EXPECT_LT(max_diff(par.omega, ref.omega), kRelTol * max_abs(ref.omega));
  RecordProperty("rel_diff_v", sci(max_diff(par.v, ref.v) / max_abs(ref.v)));
  RecordProperty("rel_diff_omega", sci(max_diff(par.omega, ref.omega) / max_abs(ref.omega)));
}

TEST_P(MpiConsistency, RestartContinuesTheUninterruptedRun)
{
  const bool contacts = GetParam();
  const std::string data = specimen();
  const std::string restart = workdir() + "/half.restart";
  LammpsSession cont;
  build(cont, data, contacts);
  cont.cmd("run " + std::to_string(kSteps));
  const Snapshot a = snapshot(cont);

  {
    LammpsSession first;
    build(first, data, contacts);
    first.cmd("run " + std::to_string(kSteps / 2));
    first.cmd("write_restart " + restart);
  }
  LammpsSession second;
  second.cmds({"comm_modify vel yes", "read_restart " + restart});
  second.cmds(model(contacts));
  second.cmd("run " + std::to_string(kSteps / 2));
  const Snapshot b = snapshot(second);

  EXPECT_EQ(a.bonds_intact, b.bonds_intact);
  EXPECT_GT(a.bonds_intact, 0.0);
  EXPECT_LT(max_diff(a.x, b.x), 1e-13);
  EXPECT_LT(max_diff(a.v, b.v), kRelTol * max_abs(a.v));
  EXPECT_LT(max_diff(a.omega, b.omega), kRelTol * max_abs(a.omega));
  RecordProperty("rel_diff_v", sci(max_diff(a.v, b.v) / max_abs(a.v)));
  RecordProperty("rel_diff_omega", sci(max_diff(a.omega, b.omega) / max_abs(a.omega)));
}

INSTANTIATE_TEST_SUITE_P(BondsOnlyAndWithContacts, MpiConsistency, ::testing::Values(false, true));

// The thrown disk of the serial test crosses from rank 0 into rank 1 (and on 4 ranks the
// ranks above them) while its broken bond's partner stays behind: beyond the ghost cutoff
// LAMMPS would stop with "Bond atoms missing" unless the broken bond has left the bond list.
// The run goes on, and the counts are those of one rank: one bond intact, one broken in
// tension, listed once with its partner and the step it broke.
TEST(MpiBrokenBonds, BrokenBondBeyondTheGhostCutoffEndsNoRun)
{
  LammpsSession s;
  thrown_disk::build(s);
  s.cmd("run 5010"); // one run: LAMMPS 2021 re-checks for broken bonds only when a run starts
  EXPECT_GT(s.eval("x[3]"), 0.5); // on another rank than its partner, 1 m away
  // broken in the first step: 0.2 mm against 2.5 um to break
  thrown_disk::expect_detached_break(thrown_disk::broken_counts(s), 1.0);
}
