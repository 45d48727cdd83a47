// fix damping/local and create_bonds/contact against hand-computed outcomes.
#include "lammps_session.h"

#include "atom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {
void box(LammpsSession &s, int ntypes, int nbondtypes)
{
  s.cmds({"units si", "dimension 2", "boundary f f p", "atom_style hybrid sphere bond", "newton on",
          "comm_modify vel yes", "region box block -1 1 -1 1 -0.5 0.5",
          "create_box " + std::to_string(ntypes) + " box bond/types " + std::to_string(nbondtypes) +
              " extra/bond/per/atom 4 extra/special/per/atom 8"});
}
} // namespace

TEST(DampingLocal, ConstantForceAcceleratesAtOneMinusAlpha)
{
  LammpsSession s;
  box(s, 1, 1);
  const double alpha = 0.7, force = 3.0, dt = 1e-3;
  s.cmds({"create_atoms 1 single 0 0 0", "set atom * diameter 0.02", "set atom * density/disc 2500",
          "mass * 1.0", "pair_style zero 0.1", "pair_coeff * *", "fix nve all nve/sphere disc",
          "fix push all addforce 3.0 0 0", "fix damp all damping/local 0.7",
          "thermo_style custom step f_damp", "timestep 1e-3", "run 100"});
  const double m = s.lmp->atom->rmass[0];
  // setup sees v = 0 (no damping) and feeds the first half kick; every later force is damped
  const double v_exact = dt * force / m * (0.5 + 99.5 * (1 - alpha));
  EXPECT_NEAR(s.lmp->atom->v[0][0], v_exact, 1e-12 * v_exact);
  // reported dissipation: alpha |F| v in the last step
  EXPECT_NEAR(s.eval("f_damp"),
              alpha * force * (s.lmp->atom->v[0][0] - 0.5 * dt * force * (1 - alpha) / m), 1e-9);
}

TEST(CreateBondsContact, RadiusAwareWithTypeAndRegionRules)
{
  LammpsSession s;
  box(s, 2, 3);
  // radii 0.01, 0.02, 0.01 touching in a row; a fourth disk 1e-4 m away from the third
  s.cmds({"create_atoms 1 single 0 0 0", "create_atoms 2 single 0.03 0 0",
          "create_atoms 1 single 0.06 0 0", "create_atoms 1 single 0.0801 0 0",
          "set atom 1 diameter 0.02", "set atom 2 diameter 0.04", "set atom 3 diameter 0.02",
          "set atom 4 diameter 0.02", "set atom * density/disc 2500", "mass * 1.0",
          "pair_style zero 0.1", "pair_coeff * *", "region right block 0.04 INF INF INF INF INF",
          "create_bonds/contact all btype 1 tol 1e-6 types 1 2 2 region right 3"});
  std::map<std::pair<int, int>, int> bonds;
  auto *a = s.lmp->atom;
  for (int i = 0; i < a->nlocal; i++)
    for (int m = 0; m < a->num_bond[i]; m++)
      bonds[{std::min<int>(a->tag[i], a->bond_atom[i][m]),
             std::max<int>(a->tag[i], a->bond_atom[i][m])}] = a->bond_type[i][m];
  // 1-2 by atom types, 2-3 contact point at x = 0.05 lies in region right (later rule wins)
  ASSERT_EQ(bonds.size(), 2u);
  EXPECT_EQ(bonds[std::make_pair(1, 2)], 2);
  EXPECT_EQ(bonds[std::make_pair(2, 3)], 3);
  // a larger tolerance reaches the 1e-4 gap (relative 5e-3); running twice adds nothing twice
  s.cmd("create_bonds/contact all btype 1 tol 6e-3");
  s.cmd("create_bonds/contact all btype 1 tol 6e-3");
  EXPECT_EQ(a->nbonds, 3);
}
