// A bonded disk thrown away from its partners (test scene, serial and MPI tests): the break
// of its bond and what becomes of the broken bond once the disks are far apart.
#ifndef PIPEDOMAIN_TEST_THROWN_DISK_SCENE_H
#define PIPEDOMAIN_TEST_THROWN_DISK_SCENE_H

#include "lammps_session.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace thrown_disk {
// every value broken_counts reads, current at the end of each run
inline std::string broken_thermo()
{
  return "thermo_style custom step bonds c_bp[1] c_bp[2] c_bp[5] c_bp[6] "
         "c_brk[1] c_brk[2] c_brk[3] c_nbrk";
}

// compute reduce over a local array: LAMMPS 2025 asks for "inputs local", 2021 finds out
inline std::string local_inputs()
{
#ifdef PIPEDOMAIN_LAMMPS_2025
  return " inputs local";
#else
  return "";
#endif
}

// the computes broken_counts reads (cr lists the broken bonds: partner, status, break step)
// and a thermo line that keeps them current; also after a read_restart, which keeps none
inline std::vector<std::string> counting_computes()
{
  return {"compute bp all bond/parallel",
          "compute cr all bond/parallel bonds broken atom2 status break_step",
          "compute brk all reduce max c_cr[1] c_cr[2] c_cr[3]" + local_inputs(),
          "compute nbrk all reduce sum c_cr[2]" + local_inputs(), broken_thermo()};
}

// Three touching disks of radius 0.0125 m at x = -0.3, -0.275, -0.25 (y = 0), bonded 1-2 and 2-3
// with a weak tensile strength; disk 3 is thrown along +x at 100 m/s (0.2 mm per step) and
// breaks its bond in the first step. Ghost cutoff 0.11 m (pair zero 0.1 + skin 0.01),
// re-neighbouring as needed. No run yet.
inline void build(LammpsSession &s)
{
  s.cmds({"units si",
          "dimension 2",
          "boundary f f p",
          "atom_style hybrid sphere bond",
          "newton on",
          "comm_modify vel yes",
          "region box block -1 1 -0.5 0.5 -0.5 0.5",
          "create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8",
          "create_atoms 1 single -0.3 0 0",
          "create_atoms 1 single -0.275 0 0",
          "create_atoms 1 single -0.25 0 0",
          "set atom * diameter 0.025",
          "set atom * density/disc 2500",
          "pair_style zero 0.1",
          "pair_coeff * *",
          "bond_style parallel",
          "bond_coeff 1 20e9 2.5 1 1 2e6 1e6 30",
          "create_bonds/contact all btype 1 tol 1e-6",
          "special_bonds lj/coul 1 1 1",
          "fix integrate all nve/sphere disc",
          "fix plane all enforce2d",
          "neighbor 0.01 bin",
          "neigh_modify every 1 delay 0 check yes",
          "velocity all set 0 0 0",
          "group thrown id 3",
          "velocity thrown set 100 0 0",
          "timestep 2e-6"});
  s.cmds(counting_computes());
}

struct BrokenCounts {
  double bonds, intact, tensile, all_slots, detached, partner, status, step, listed;
};

inline BrokenCounts broken_counts(LammpsSession &s)
{
  return {static_cast<double>(s.lmp->atom->nbonds),
          s.eval("c_bp[1]"),
          s.eval("c_bp[2]"),
          s.eval("c_bp[5]"),
          s.eval("c_bp[6]"),
          s.eval("c_brk[1]"),
          s.eval("c_brk[2]"),
          s.eval("c_brk[3]"),
          s.eval("c_nbrk")};
}

// Disk 3 far from disk 2: bond 1-2 intact, bond 2-3 broken in tension at break_step and
// detached, out of LAMMPS's bond count but counted and listed once with its partner.
inline void expect_detached_break(const BrokenCounts &c, double break_step)
{
  EXPECT_EQ(c.bonds, 1.0);
  EXPECT_EQ(c.intact, 1.0);
  EXPECT_EQ(c.tensile, 1.0);
  EXPECT_EQ(c.all_slots, 2.0);
  EXPECT_EQ(c.detached, 1.0);
  EXPECT_EQ(c.listed, 1.0);
  EXPECT_EQ(c.partner, 3.0);
  EXPECT_EQ(c.status, 1.0);
  EXPECT_EQ(c.step, break_step);
}
} // namespace thrown_disk

#endif
