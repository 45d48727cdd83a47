// compute pipedomain/polygon on all ranks of this run against one rank: the same domains
// with the same ids and areas, also after every particle has drifted across every
// subdomain (periodic box), after a restart written and read on these ranks, and with a
// domain larger than the ghost shell (split over the ranks).
#include "domain_scenes.h"

#include "disk_packing.h"
#include "mpi_workdir.h"

#include "atom.h"
#include "force.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

constexpr double W = 0.5, H = 0.4;

std::string packing()
{
  return shared_packing("pack.data", W, H, 11);
}

// The sample sits in a box periodic in x (its sides are not bonded across): drifting it
// by a box length in x takes every particle through every subdomain and back to the start.
void build(LammpsSession &s, const std::string &data)
{
  s.cmds(data_scene(data, "p f p", 0.15));
  s.cmds(bonded_model());
  s.cmds({"compute net all pipedomain/polygon", "thermo_style custom step c_net[*]", "thermo 50",
          "neigh_modify every 1 delay 0 check yes", "timestep 1e-3"});
  s.cmd("run 0");
}

void drift(LammpsSession &s)
{
  // W / (1 m/s * 1e-3 s) steps: exactly one box length
  s.cmds({"fix drift all move linear 1.0 0.0 0.0",
          "run " + std::to_string(static_cast<int>(W / 1e-3)), "unfix drift"});
}

std::vector<DomainRow> share(std::vector<DomainRow> rows)
{
  int n = static_cast<int>(rows.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  rows.resize(n);
  MPI_Bcast(rows.data(), n * static_cast<int>(sizeof(DomainRow)), MPI_BYTE, 0, MPI_COMM_WORLD);
  return rows;
}

void expect_same(const std::vector<DomainRow> &a, const std::vector<DomainRow> &b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].id, b[k].id) << "row " << k;
    EXPECT_NEAR(a[k].area, b[k].area, 1e-12 * b[k].area);
    EXPECT_EQ(a[k].n, b[k].n);
    // centroids agree up to a periodic image in x
    const double dx = a[k].cx - b[k].cx;
    EXPECT_NEAR(dx - W * std::round(dx / W), 0.0, 1e-12);
    EXPECT_NEAR(a[k].cy, b[k].cy, 1e-12);
  }
}
} // namespace

TEST(MpiPolygon, SameNetworkOnOneAndManyRanksBeforeAndAfterDrift)
{
  const std::string data = packing();
  std::vector<DomainRow> ref0, ref1;
  double counts[4] = {0, 0, 0, 0};
  if (rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    build(one, data);
    ref0 = all_domains(network(one), MPI_COMM_SELF);
    counts[0] = one.eval("c_net[2]");
    counts[1] = one.eval("c_net[3]");
    counts[2] = one.eval("c_net[4]");
    counts[3] = one.eval("c_net[6]");
    drift(one);
    ref1 = all_domains(network(one), MPI_COMM_SELF);
  }
  ref0 = share(ref0);
  ref1 = share(ref1);
  MPI_Bcast(counts, 4, MPI_DOUBLE, 0, MPI_COMM_WORLD);

  LammpsSession all;
  build(all, data);
  expect_same(all_domains(network(all), MPI_COMM_WORLD), ref0);
  EXPECT_EQ(all.eval("c_net[2]"), counts[0]);
  EXPECT_EQ(all.eval("c_net[3]"), counts[1]);
  EXPECT_EQ(all.eval("c_net[4]"), counts[2]);
  EXPECT_NEAR(all.eval("c_net[6]"), counts[3], 1e-12 * counts[3]);
  EXPECT_GT(ref0.size(), 200u);

  drift(all);
  const auto moved = all_domains(network(all), MPI_COMM_WORLD);
  expect_same(moved, ref1);
  // a rigid drift changes nothing but the positions: same ids, same areas as at the start
  expect_same(moved, ref0);
  RecordProperty("rebuilds_during_drift", std::to_string(all.eval("c_net[9]")));
}

TEST(MpiPolygon, RestartKeepsIdsOnManyRanks)
{
  const std::string data = packing();
  const std::string restart = workdir() + "/poly.restart";
  std::vector<DomainRow> before;
  {
    LammpsSession s;
    build(s, data);
    s.cmds(cut_bonds(0.2, 0.24, 0.15, 0.19));
    drift(s);
    before = all_domains(network(s), MPI_COMM_WORLD);
    s.cmd("write_restart " + restart);
  }
  LammpsSession s;
  s.cmds(restarted_scene(restart));
  expect_same(all_domains(network(s), MPI_COMM_WORLD), before);
}

// Bonds stored on both atoms (newton_bond off) on all ranks give the network of bonds stored
// once on one rank: the same domains with the same ids.
TEST(MpiPolygon, BondsStoredTwiceOnManyRanksGiveTheSameNetwork)
{
  const std::string data = packing();
  auto build_with = [&](LammpsSession &s, const std::string &newton) {
    s.cmds(with_newton(data_scene(data, "p f p", 0.15), newton));
    s.cmds(harmonic_bonded_model());
    s.cmds({"compute net all pipedomain/polygon", "thermo_style custom step c_net[*]", "run 0"});
  };
  std::vector<DomainRow> ref;
  if (rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    build_with(one, "on");
    ref = all_domains(network(one), MPI_COMM_SELF);
  }
  ref = share(ref);
  LammpsSession all;
  build_with(all, "on off");
  ASSERT_EQ(all.lmp->force->newton_bond, 0);
  long long mine = 0, stored = 0;
  for (int i = 0; i < all.lmp->atom->nlocal; ++i) mine += all.lmp->atom->num_bond[i];
  MPI_Allreduce(&mine, &stored, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(stored, 2 * static_cast<long long>(all.lmp->atom->nbonds));
  EXPECT_GT(ref.size(), 200u);
  expect_same(all_domains(network(all), MPI_COMM_WORLD), ref);
}

// A cavity of 0.2 m made a domain (void/vertices raised) in a 0.15 m ghost shell: on several
// ranks no rank holds it whole, and it is split over them. The network is the one rank's:
// the same domains, ids, areas, centroids and counts, also after a drift that re-maps the
// atoms without a rebuild.
TEST(MpiPolygon, DomainLargerThanTheShellIsSplitOverRanks)
{
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks == 1) GTEST_SKIP() << "one rank holds every domain: nothing is split";
  const std::string data = shared_packing("hole.data", 0.5, 0.4, 5);
  auto scene = [&](LammpsSession &s) {
    s.cmds(data_scene(data, "s s p", 0.15)); // shrink-wrapped: the drift stays in the box
    s.cmds({"region hole cylinder z 0.25 0.2 0.1 INF INF units box", "delete_atoms region hole"});
    s.cmds(bonded_model());
    s.cmds({"compute net all pipedomain/polygon void/vertices 1000",
            "thermo_style custom step c_net[*]", "neigh_modify every 1 delay 0 check yes",
            "timestep 1e-3", "run 0"});
  };
  auto move = [](LammpsSession &s) {
    s.cmds({"fix drift all move linear 0.3 0.1 0.0", "run 40", "unfix drift"});
  };
  std::vector<DomainRow> ref0, ref1;
  double counts[4] = {0, 0, 0, 0};
  if (rank() == 0) {
    LammpsSession one(MPI_COMM_SELF);
    scene(one);
    EXPECT_EQ(network(one)->num_splits(), 0);
    ref0 = all_domains(network(one), MPI_COMM_SELF);
    for (int c = 0; c < 4; ++c) counts[c] = one.eval("c_net[" + std::to_string(c + 1) + "]");
    move(one);
    ref1 = all_domains(network(one), MPI_COMM_SELF);
  }
  ref0 = share(ref0);
  ref1 = share(ref1);
  MPI_Bcast(counts, 4, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  double largest = 0.0;
  for (const DomainRow &r : ref0) largest = std::max(largest, r.n);
  ASSERT_GT(largest, 20.0); // the cavity, a domain on one rank

  LammpsSession all;
  scene(all);
  EXPECT_EQ(network(all)->num_splits(), 1);
  EXPECT_EQ(all.eval("c_net[13]"), 1.0); // output 13: the split domains
  expect_same(all_domains(network(all), MPI_COMM_WORLD), ref0);
  for (int c = 0; c < 4; ++c)
    EXPECT_EQ(all.eval("c_net[" + std::to_string(c + 1) + "]"), counts[c])
        << "c_net[" << c + 1 << "]";
  const double rebuilds = all.eval("c_net[9]");
  move(all);
  EXPECT_EQ(all.eval("c_net[9]"), rebuilds) << "the drift re-maps, it does not rebuild";
  expect_same(all_domains(network(all), MPI_COMM_WORLD), ref1);
}
