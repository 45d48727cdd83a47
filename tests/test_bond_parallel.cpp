// bond_style parallel inside LAMMPS: single-bond failure, rigid motion, conservation,
// elastic constants of the bonded hexagonal lattice.
#include "lammps_session.h"
#include "pipedomain_flow_scenes.h" // tmp()
#include "thrown_disk_scene.h"

#include "atom.h"
#include "bond.h"
#include "bond_parallel.h"
#include "fix_bond_parallel_state.h"
#include "force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace {
constexpr double R = 0.0125; // both disks
constexpr double EB = 20e9, KAPPA = 2.5, SIGC = 0.2e9, COH = 0.1e9;

// Two touching disks of radius R along x, bonded, no integrator (positions are set by hand).
void two_disks(LammpsSession &s, double phi)
{
  s.cmds({"units si", "dimension 2", "boundary f f p", "atom_style hybrid sphere bond", "newton on",
          "comm_modify vel yes", "region box block -1 1 -1 1 -0.5 0.5",
          "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8",
          "create_atoms 1 single 0 0 0", "create_atoms 1 single 0.025 0 0",
          "set atom * diameter 0.025", "set atom * density/disc 2500", "mass * 1.0"});
  s.cmds({"pair_style zero 0.1", "pair_coeff * *"});
  s.cmds({"bond_style parallel",
          "bond_coeff 1 " + std::to_string(EB) + " 2.5 1 1 " + std::to_string(SIGC) + " " +
              std::to_string(COH) + " " + std::to_string(phi),
          "create_bonds/contact all btype 1 tol 1e-6", "compute bp all bond/parallel",
          "thermo_style custom step ebond c_bp[1] c_bp[2] c_bp[3]", "timestep 1e-7", "run 0"});
}

double kn()
{
  return EB / (2 * R);
}

// A bonded hexagonal lattice of 0.025 m disks moving at random (temperature, seed), sorted
// every `sort` steps and re-neighboured often: the bond style's per-entry caches meet every
// kind of refresh. bond_coeff's strengths (tensile, cohesion) set how many bonds break.
void moving_lattice(LammpsSession &s, const std::string &size, int sort,
                    const std::string &strengths, const std::string &temperature,
                    const std::string &seed)
{
  s.cmds({"units si",
          "dimension 2",
          "boundary s s p",
          "atom_style hybrid sphere bond",
          "newton on",
          "comm_modify vel yes",
          "atom_modify sort " + std::to_string(sort) + " 0.01",
          "region box block 0 " + size + " 0 " + size + " -0.01 0.01",
          "create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 20",
          "lattice hex 0.025",
          "create_atoms 1 region box",
          "set atom * diameter 0.025",
          "set atom * density/disc 2500",
          "mass * 1.0",
          "pair_style zero 0.03",
          "pair_coeff * *",
          "bond_style parallel",
          "bond_coeff 1 20e9 2.5 1 1 " + strengths + " 30",
          "create_bonds/contact all btype 1 tol 1e-6",
          "special_bonds lj/coul 1 1 1",
          "velocity all create " + temperature + " " + seed + " dist gaussian",
          "fix integrate all nve/sphere disc",
          "fix plane all enforce2d",
          "timestep 1e-6",
          "neighbor 0.0005 bin",
          "neigh_modify every 1 delay 0 check yes"});
}
} // namespace

TEST(BondParallel, BondsTouchingPairOnce)
{
  LammpsSession s;
  two_disks(s, 0.0);
  EXPECT_EQ(s.lmp->atom->nbonds, 1);
  EXPECT_EQ(s.eval("c_bp[1]"), 1.0);
}

TEST(BondParallel, TensileBreakAtStrengthTimesArea)
{
  for (double f : {1.0 - 1e-6, 1.0 + 1e-6}) {
    LammpsSession s;
    two_disks(s, 0.0);
    const double delta = f * SIGC / kn(); // Fn = kn A delta = f sigma_c A
    char buf[64];
    snprintf(buf, sizeof(buf), "set atom 2 x %.17g", 0.025 + delta);
    s.cmd(buf);
    s.cmd("run 1");
    EXPECT_EQ(s.eval("c_bp[2]"), f < 1 ? 0.0 : 1.0) << "f = " << f;
    EXPECT_EQ(s.eval("c_bp[1]"), f < 1 ? 1.0 : 0.0);
  }
}

TEST(BondParallel, ShearBreakAtMohrCoulombLimit)
{
  const double phi = 30.0, ks = kn() / KAPPA, d0 = 2 * R, dt = 1e-7;
  for (double sigma_n : {0.0, -20e6, -60e6}) {
    const double tau_c = COH - sigma_n * std::tan(phi * M_PI / 180.0);
    // equal spin of both disks is pure shear: tau = ks d0 omega dt per step; aim the
    // failure half-way through step 200
    const double omega = tau_c / (ks * d0 * dt * 199.5);
    LammpsSession s;
    two_disks(s, phi);
    char buf[128];
    snprintf(buf, sizeof(buf), "set atom 2 x %.17g", 0.025 + sigma_n / kn());
    s.cmd(buf);
    s.cmd("run 0"); // compressed, not yet sheared
    snprintf(buf, sizeof(buf), "set atom * omega 0 0 %.17g", -omega);
    s.cmd(buf);
    s.cmd("run 199");
    EXPECT_EQ(s.eval("c_bp[1]"), 1.0) << sigma_n;
    s.cmd("run 1");
    EXPECT_EQ(s.eval("c_bp[3]"), 1.0) << sigma_n;
  }
}

TEST(BondParallel, BendingBreakWhenMomentStressReachesStrength)
{
  const double dt = 1e-7, rb = R;
  // opposite spins: relative rotation 2 omega dt per step; sigma = |M| Rb / I = kn Rb theta
  const double theta_c = SIGC / (rb * kn());
  const double omega = theta_c / (2 * dt * 149.5);
  LammpsSession s;
  two_disks(s, 0.0);
  char buf[128];
  snprintf(buf, sizeof(buf), "set atom 1 omega 0 0 %.17g", -omega);
  s.cmd(buf);
  snprintf(buf, sizeof(buf), "set atom 2 omega 0 0 %.17g", omega);
  s.cmd(buf);
  s.cmd("run 149");
  EXPECT_EQ(s.eval("c_bp[1]"), 1.0);
  s.cmd("run 1");
  EXPECT_EQ(s.eval("c_bp[2]"), 1.0);
}

TEST(BondParallel, RigidRotationAndTranslationGiveNoForce)
{
  LammpsSession s;
  two_disks(s, 80.0);
  // a quarter turn about (0.1, 0.05) in 2000 steps (the last value of move rotate is its
  // period), then a translation with the spins stopped (move linear leaves omega alone)
  s.cmds({"fix spin all move rotate 0.1 0.05 0 0 0 1 8e-4",
          "thermo_style custom step ebond c_bp[1]", "run 2000", "unfix spin",
          "set atom * omega 0 0 0", "fix slide all move linear 3 -2 0", "run 500"});
  auto *a = s.lmp->atom;
  const double fscale = kn() * 2 * R * 1e-9 * 2 * R; // force of a 1e-9 strain
  for (int i = 0; i < a->nlocal; i++) {
    EXPECT_LT(std::hypot(a->f[i][0], a->f[i][1]), fscale);
    EXPECT_LT(std::fabs(a->torque[i][2]), fscale * R);
  }
  EXPECT_LT(s.eval("ebond"), 0.5 * fscale * 1e-9 * 2 * R);
  EXPECT_EQ(s.eval("c_bp[1]"), 1.0);
}

TEST(BondParallel, UndampedPairConservesEnergyAndAngularMomentum)
{
  LammpsSession s;
  two_disks(s, 0.0);
  s.cmds({"set atom 1 vx 0.2", "set atom 1 vy -0.3", "set atom 2 vy 0.5", "set atom 1 omega 0 0 40",
          "set atom 2 omega 0 0 -25", "fix nve all nve/sphere disc", "fix 2d all enforce2d",
          "run 0"});
  auto *atom = s.lmp->atom;
  auto totals = [&](double &energy, double &lz) {
    energy = s.eval("ebond");
    lz = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
      const double m = atom->rmass[i], r = atom->radius[i];
      const double *v = atom->v[i], *x = atom->x[i];
      energy += 0.5 * m * (v[0] * v[0] + v[1] * v[1]) +
                0.25 * m * r * r * atom->omega[i][2] * atom->omega[i][2];
      lz += m * (x[0] * v[1] - x[1] * v[0]) + 0.5 * m * r * r * atom->omega[i][2];
    }
  };
  double e0, l0;
  totals(e0, l0);
  double emax_err = 0, lmax_err = 0, ebond_max = 0;
  for (int k = 0; k < 40; k++) {
    s.cmd("run 500");
    double e, l;
    totals(e, l);
    emax_err = std::max(emax_err, std::fabs(e - e0));
    lmax_err = std::max(lmax_err, std::fabs(l - l0));
    ebond_max = std::max(ebond_max, s.eval("ebond"));
  }
  // the bond must really have been loaded, or the test proves nothing
  EXPECT_GT(ebond_max, 0.1 * e0);
  // velocity Verlet: energy error O((omega dt)^2) with omega dt ~ 0.03 here
  EXPECT_LT(emax_err / e0, 1e-3);
  EXPECT_LT(lmax_err, 1e-10 * std::fabs(l0) + 1e-14);
  EXPECT_EQ(s.eval("c_bp[1]"), 1.0);
}

TEST(BondParallel, HexagonalLatticeElasticConstants)
{
  // bond-only perfect lattice, periodic; affine strain exx = 1e-6, stresses from the virial
  LammpsSession s;
  s.cmds({"units si",
          "dimension 2",
          "boundary p p p",
          "atom_style hybrid sphere bond",
          "newton on",
          "comm_modify vel yes",
          "lattice hex 0.025",
          "region box block 0 12 0 7 -0.5 0.5",
          "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 20",
          "create_atoms 1 box",
          "set atom * diameter 0.025",
          "set atom * density/disc 2500",
          "mass * 1.0",
          "pair_style zero 0.04",
          "pair_coeff * *",
          "bond_style parallel",
          "bond_coeff 1 20e9 2.5 1 1 1e12 1e12 0",
          "create_bonds/contact all btype 1 tol 1e-6",
          "compute bp all bond/parallel",
          "thermo_style custom step pxx pyy c_bp[1]",
          "run 0"});
  const double natoms = static_cast<double>(s.lmp->atom->natoms);
  EXPECT_EQ(s.eval("c_bp[1]"), 3.0 * natoms); // six neighbours each, all bonded
  const double eps = 1e-6;
  s.cmds({"change_box all x scale 1.000001 remap", "run 0"});
  const double c11 = -s.eval("pxx") / eps, c12 = -s.eval("pyy") / eps;
  const double kn = 20e9, ks = kn / 2.5; // per-contact stiffness, N/m at unit thickness
  const double e_exact = 2 * std::sqrt(3.0) * kn * (kn + ks) / (3 * kn + ks);
  const double nu_exact = (kn - ks) / (3 * kn + ks);
  EXPECT_NEAR(e_exact, 28.53e9, 0.01e9);
  const double e = c11 - c12 * c12 / c11, nu = c12 / c11;
  EXPECT_NEAR(e / e_exact, 1.0, 0.01);
  EXPECT_NEAR(nu / nu_exact, 1.0, 0.01);
  RecordProperty("E_GPa", std::to_string(e / 1e9));
  RecordProperty("nu", std::to_string(nu));
}

// A material file by name: from $LAMMPS_POTENTIALS (Debian's library does not read it), and
// otherwise from the package's own potentials folder. The rock's modulus comes back.
TEST(BondParallel, MaterialFilesAreFoundInLammpsPotentialsAndInThePackage)
{
  const std::string dir = ::testing::TempDir() + "pipedomain_potentials";
  const std::string copy = dir + "/copied.parallel";
  ASSERT_EQ(std::system(("mkdir -p " + dir +
                         " && cp " PIPEDOMAIN_POTENTIALS_DIR "/sun2022.parallel " + copy)
                            .c_str()),
            0);
  auto modulus_of = [](const std::string &file) {
    LammpsSession s;
    s.cmds({"units si", "dimension 2", "atom_style hybrid sphere bond",
            "region box block 0 1 0 1 -0.5 0.5",
            "create_box 1 box bond/types 1 extra/bond/per/atom 4", "bond_style parallel",
            "bond_coeff 1 file " + file + " rock"});
    return dynamic_cast<LAMMPS_NS::BondParallel *>(s.lmp->force->bond)->params(1).modulus;
  };
  setenv("LAMMPS_POTENTIALS", dir.c_str(), 1);
  EXPECT_EQ(modulus_of("copied.parallel"), 20e9);
  unsetenv("LAMMPS_POTENTIALS");
  EXPECT_EQ(modulus_of("sun2022.parallel"), 20e9);
}

// The bond style keeps each bond-list entry's slot and state from one neighbour-list build or
// set-up to the next. A run split into several, with run 0 between (the coupled column's
// stages) and the atoms re-sorted at every set-up and every 10 steps in the run, must give
// the one-run trajectory to the bit. The atoms' order is the order in which their bond forces
// are summed, so both runs must sort at the same steps: LAMMPS sorts at every set-up, and in a
// run at the first neighbour-list build due after a multiple of 10 steps. With a build every
// step (check no) that is the multiple itself, where the split runs end: with builds only
// when atoms moved far enough the one run sorts a few steps later, and its sums differ from
// the split run's in the last bit.
TEST(BondParallel, SplitRunsEqualOneRunBitwise)
{
  auto positions = [](const std::vector<std::string> &runs) {
    LammpsSession s;
    moving_lattice(s, "0.6", 10, "2e8 1e8", "1e26", "87287");
    s.cmd("neigh_modify every 1 delay 0 check no");
    s.cmds(runs);
    std::vector<double> out(3 * s.lmp->atom->natoms, 0.0);
    for (int i = 0; i < s.lmp->atom->nlocal; ++i)
      for (int d = 0; d < 3; ++d)
        out[3 * (s.lmp->atom->tag[i] - 1) + d] = d < 2 ? s.lmp->atom->x[i][d]
                                                       : s.lmp->atom->omega[i][2];
    return out;
  };
  const auto one = positions({"run 300"});
  const auto split = positions({"run 120", "run 0 post no", "run 80", "run 0", "run 100"});
  ASSERT_EQ(one.size(), split.size());
  int differ = 0;
  for (std::size_t k = 0; k < one.size(); ++k) differ += one[k] != split[k];
  EXPECT_EQ(differ, 0);
}

// What the seepage styles read (BondLoadSource::normal_force) is the force of that very
// bond: the compact per-entry copy must match the slot's own state record for every bond,
// through atom sorts, re-neighbouring, set-ups and breaks.
TEST(BondParallel, NormalForceReadsTheSlotsOwnBond)
{
  LammpsSession s;
  moving_lattice(s, "0.5", 7, "2e6 1e6", "1.5e21", "4928");
  s.cmds({"compute bp all bond/parallel", "thermo_style custom step c_bp[1] c_bp[2]"});
  auto *bond = dynamic_cast<LAMMPS_NS::BondParallel *>(s.lmp->force->bond);
  auto *state = bond->state_fix();
  for (const char *run : {"run 0", "run 40", "run 0 post no", "run 60"}) {
    s.cmd(run);
    int checked = 0, wrong = 0, nonzero = 0;
    LAMMPS_NS::Atom *atom = s.lmp->atom;
    for (int i = 0; i < atom->nlocal; ++i)
      for (int m = 0; m < atom->num_bond[i]; ++m) {
        const double *f = bond->normal_force(i, m);
        ASSERT_NE(f, nullptr);
        const double *rec = state->raw(i, m);
        if (rec[LAMMPS_NS::FixBondParallelState::PARTNER] !=
            static_cast<double>(atom->bond_atom[i][m]))
          continue;
        ++checked;
        wrong += *f != rec[LAMMPS_NS::FixBondParallelState::FN];
        nonzero += *f != 0.0;
      }
    EXPECT_GT(checked, 500) << run;
    if (std::string(run) != "run 0") { // at rest every force is 0
      EXPECT_GT(nonzero, checked / 2) << run;
    }
    EXPECT_EQ(wrong, 0) << run;
  }
  EXPECT_GT(s.eval("c_bp[2]"), 0.0); // some bonds broke on the way
}

// Between neighbour-list builds the evolving bond states live in bond-list order; whatever
// reads the state records then (here BondParallel::single, as compute bond/local calls it)
// must see this step's states: the records' energies sum to the step's own ebond. Stale
// records (the states of the last build, 37 steps back) would miss the rotations since.
TEST(BondParallel, RecordsReadBetweenNeighbourBuildsAreCurrent)
{
  LammpsSession s;
  moving_lattice(s, "0.5", 0, "2e12 1e12", "1e26", "5117");
  s.cmds({"neigh_modify every 1000 delay 0 check no", "neighbor 0.01 bin",
          "thermo_style custom step ebond", "thermo 37", "run 37"});
  const double ebond = s.eval("ebond");
  LAMMPS_NS::Atom *atom = s.lmp->atom;
  auto *bond = s.lmp->force->bond;
  double from_records = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int m = 0; m < atom->num_bond[i]; ++m) {
      const int j = atom->map(atom->bond_atom[i][m]);
      ASSERT_GE(j, 0);
      const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
      double fforce = 0.0;
      from_records += bond->single(atom->bond_type[i][m], dx * dx + dy * dy, i, j, fforce);
    }
  EXPECT_GT(ebond, 0.0);
  EXPECT_NEAR(from_records, ebond, 1e-12 * ebond);
}

// A restart file written during a run, 37 steps after the last neighbour-list build, holds
// the states of its own step: the run continued from it follows the uninterrupted run to the
// bit (one rank: the file keeps the atoms' order, so every sum runs in the same order).
TEST(BondParallel, RestartWrittenBetweenNeighbourBuildsContinuesTheRun)
{
  const std::string file = flow_scene::tmp("bonds.restart.*");
  auto state = [](LammpsSession &s) {
    std::vector<double> out(2 * s.lmp->atom->natoms, 0.0);
    for (int i = 0; i < s.lmp->atom->nlocal; ++i)
      for (int d = 0; d < 2; ++d) out[2 * (s.lmp->atom->tag[i] - 1) + d] = s.lmp->atom->x[i][d];
    return out;
  };
  std::vector<double> at37, at80, restarted;
  {
    LammpsSession s;
    moving_lattice(s, "0.5", 0, "2e12 1e12", "1e26", "5117");
    s.cmds({"neigh_modify every 1000 delay 0 check no", "neighbor 0.01 bin", "run 37 post no"});
    at37 = state(s);
  }
  {
    LammpsSession s;
    moving_lattice(s, "0.5", 0, "2e12 1e12", "1e26", "5117");
    s.cmds({"neigh_modify every 1000 delay 0 check no", "neighbor 0.01 bin", "restart 37 " + file,
            "run 80 post no"});
    at80 = state(s);
  }
  {
    LammpsSession s;
    s.cmds({"comm_modify vel yes", "read_restart " + flow_scene::tmp("bonds.restart.37"),
            "pair_style zero 0.03", "pair_coeff * *", "special_bonds lj/coul 1 1 1",
            "fix integrate all nve/sphere disc", "fix plane all enforce2d", "timestep 1e-6",
            "neighbor 0.01 bin", "neigh_modify every 1000 delay 0 check no", "run 43 post no"});
    restarted = state(s);
  }
  ASSERT_EQ(at80.size(), restarted.size());
  double moved = 0.0, worst = 0.0; // positions
  for (std::size_t k = 0; k < at80.size(); ++k) {
    moved = std::max(moved, std::fabs(at80[k] - at37[k]));
    worst = std::max(worst, std::fabs(restarted[k] - at80[k]));
  }
  EXPECT_GT(moved, 0.0);
  EXPECT_EQ(worst, 0.0) << "moved " << moved;
}

// A broken bond whose disks drift apart farther than the ghost cutoff leaves LAMMPS's bond
// list (else LAMMPS stops at "Bond atoms missing" on several ranks), and its break is still
// counted and listed, after a restart too; a new bond between the same disks starts intact
// while the old break stays on record.
TEST(BondParallel, BrokenBondBeyondTheCutoffLeavesTheListAndKeepsItsRecord)
{
  const std::string file = flow_scene::tmp("thrown.restart");
  LammpsSession s;
  thrown_disk::build(s);
  s.cmd("run 10");
  const thrown_disk::BrokenCounts before = thrown_disk::broken_counts(s);
  EXPECT_EQ(before.bonds, 2.0); // broken, still listed: the disks are 2 mm apart
  EXPECT_EQ(before.tensile, 1.0);
  EXPECT_EQ(before.detached, 0.0);
  EXPECT_GT(before.step, 0.0);
  s.cmd("run 5000"); // 1 m from disk 2
  EXPECT_GT(s.eval("x[3]-x[2]"), 0.9);
  thrown_disk::expect_detached_break(thrown_disk::broken_counts(s), before.step);
  s.cmd("write_restart " + file);

  LammpsSession r;
  r.cmds({"comm_modify vel yes", "read_restart " + file, "pair_style zero 0.1", "pair_coeff * *"});
  r.cmds(thrown_disk::counting_computes());
  r.cmd("run 0");
  thrown_disk::expect_detached_break(thrown_disk::broken_counts(r), before.step);

  // disk 3 back in contact with disk 2 and bonded anew
  r.cmds({"set atom 3 x -0.25 y 0", "create_bonds/contact all btype 1 tol 1e-6", "run 0"});
  const thrown_disk::BrokenCounts rebonded = thrown_disk::broken_counts(r);
  EXPECT_EQ(rebonded.bonds, 2.0);
  EXPECT_EQ(rebonded.intact, 2.0);
  EXPECT_EQ(rebonded.tensile, 1.0);
  EXPECT_EQ(rebonded.detached, 1.0);
  EXPECT_EQ(rebonded.listed, 1.0);
  EXPECT_EQ(rebonded.step, before.step);
}
