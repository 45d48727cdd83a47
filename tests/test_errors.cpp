// Bad input ends in a LAMMPS error naming the command and the problem (death tests, serial).
#include "lammps_session.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {
bool parallel_run() { return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr && std::atoi(std::getenv("OMPI_COMM_WORLD_SIZE")) > 1; }

const std::vector<std::string> scene = {
    "units si", "dimension 2", "boundary f f p", "atom_style hybrid sphere bond", "newton on",
    "comm_modify vel yes", "region box block -1 1 -1 1 -0.5 0.5",
    "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8",
    "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.02 0 0", "set atom * diameter 0.02",
    "set atom * density/disc 2500", "mass * 1.0", "pair_style zero 0.1", "pair_coeff * *"};

void fails(const std::vector<std::string> &setup, const std::string &bad)
{
  LammpsSession s(MPI_COMM_WORLD, "/dev/stderr");
  s.cmds(setup);
  s.cmd(bad);
}
}    // namespace

#define EXPECT_LAMMPS_ERROR(setup, bad, pattern)                              \
  do {                                                                        \
    if (parallel_run()) GTEST_SKIP() << "death tests run serially";           \
    EXPECT_DEATH(fails(setup, bad), pattern);                                 \
  } while (0)

static std::vector<std::string> with(std::vector<std::string> v, const std::vector<std::string> &more)
{
  v.insert(v.end(), more.begin(), more.end());
  return v;
}

TEST(Errors, BondCoeffArgumentCount)
{
  EXPECT_LAMMPS_ERROR(with(scene, {"bond_style parallel"}), "bond_coeff 1 20e9 2.5 1",
                      "Bond_coeff for bond style parallel takes");
}
TEST(Errors, BondCoeffNonPositiveModulus)
{
  EXPECT_LAMMPS_ERROR(with(scene, {"bond_style parallel"}), "bond_coeff 1 -20e9 2.5 1 1 2e8 1e8 80",
                      "bond style parallel: bond modulus must be > 0");
}
TEST(Errors, BondCoeffZeroStrength)
{
  EXPECT_LAMMPS_ERROR(with(scene, {"bond_style parallel"}), "bond_coeff 1 20e9 2.5 1 1 0 1e8 80",
                      "tensile strength must be > 0");
}
TEST(Errors, BondCoeffMissingMaterial)
{
  EXPECT_LAMMPS_ERROR(with(scene, {"bond_style parallel"}), std::string("bond_coeff 1 file ") + PIPEDOMAIN_POTENTIALS_DIR + "/sun2022.parallel granite",
                      "material 'granite' not found");
}
TEST(Errors, BondStyleUnknownKeyword)
{
  EXPECT_LAMMPS_ERROR(scene, "bond_style parallel smooth yes", "Bond style parallel: unknown keyword 'smooth'");
}
TEST(Errors, BondStyleNeedsRadius)
{
  EXPECT_LAMMPS_ERROR(
      (std::vector<std::string>{"units si", "dimension 2", "boundary f f p", "atom_style bond",
                                "region box block -1 1 -1 1 -0.5 0.5", "create_box 1 box bond/types 1 extra/bond/per/atom 2",
                                "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.02 0 0", "mass * 1",
                                "pair_style zero 0.1", "pair_coeff * *", "bond_style parallel",
                                "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80", "create_bonds single/bond 1 1 2"}),
      "run 0", "Bond style parallel requires atom attributes radius, omega and torque");
}
TEST(Errors, BondStyleIs2DOnly)
{
  EXPECT_LAMMPS_ERROR(
      (std::vector<std::string>{"units si", "atom_style hybrid sphere bond", "newton on", "comm_modify vel yes",
                                "region box block -1 1 -1 1 -1 1", "create_box 1 box bond/types 1 extra/bond/per/atom 2",
                                "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.02 0 0",
                                "set atom * diameter 0.02", "mass * 1", "pair_style zero 0.1", "pair_coeff * *",
                                "bond_style parallel", "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80",
                                "create_bonds single/bond 1 1 2"}),
      "run 0", "Bond style parallel is 2D only");
}
TEST(Errors, BondStyleNeedsGhostVelocities)
{
  std::vector<std::string> s = scene;
  s[5] = "comm_modify vel no";
  EXPECT_LAMMPS_ERROR(with(s, {"bond_style parallel", "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80",
                               "create_bonds/contact all btype 1"}),
                      "run 0", "comm_modify vel yes");
}
TEST(Errors, DampingCoefficientOutOfRange)
{
  EXPECT_LAMMPS_ERROR(scene, "fix d all damping/local 1.2", "Fix damping/local: coefficients must be in");
}
TEST(Errors, DampingUnknownKeyword)
{
  EXPECT_LAMMPS_ERROR(scene, "fix d all damping/local 0.7 torque 0.5", "Fix damping/local: unknown keyword 'torque'");
}
TEST(Errors, ComputeUnknownValue)
{
  EXPECT_LAMMPS_ERROR(with(scene, {"bond_style parallel", "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80"}),
                      "compute c all bond/parallel strain", "Compute bond/parallel: unknown value or keyword 'strain'");
}
TEST(Errors, CreateBondsBadTolerance)
{
  EXPECT_LAMMPS_ERROR(scene, "create_bonds/contact all btype 1 tol -1", "Create_bonds/contact: tol must be in");
}
TEST(Errors, CreateBondsBadBondType)
{
  EXPECT_LAMMPS_ERROR(scene, "create_bonds/contact all btype 4", "Create_bonds/contact: bond type 4 is not in 1-1");
}
TEST(Errors, CreateBondsUnknownGroup)
{
  EXPECT_LAMMPS_ERROR(scene, "create_bonds/contact rock btype 1", "Create_bonds/contact: group rock does not exist");
}
