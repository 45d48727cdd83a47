/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: bond_style parallel, the 2D linear parallel bond of Potyondy & Cundall.
   The force law lives in core/parallel_bond_law.*; this style moves data, keeps per-bond
   state in fix BOND/PARALLEL/STATE and breaks bonds by setting their type to 0.
   Doc: doc/bond_parallel.rst
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(parallel,BondParallel);
// clang-format on
#else

#ifndef LMP_BOND_PARALLEL_H
#define LMP_BOND_PARALLEL_H

#include "bond.h"
#include "bond_load_source.h"
#include "fix_bond_parallel_state.h"
#include "parallel_bond_law.h"

#include <cstdio>
#include <vector>

namespace LAMMPS_NS {

class BondParallel : public Bond, public BondLoadSource, public FixBondParallelState::Cache {
 public:
  BondParallel(class LAMMPS *);
  ~BondParallel() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  double memory_usage() override;

  // For computes and later styles: forces and stresses of intact slot m of owned atom i,
  // evaluated from the stored state at the current positions. False if the partner is not
  // present on this rank or the slot holds no state yet.
  bool evaluate_slot(int i, int m, pipedomain::ParallelBondResult &result);
  class FixBondParallelState *state_fix() const { return fix_state; }
  // the parameters of a bond type as bond_coeff set them
  const pipedomain::ParallelBondParams &params(int type) const { return coeffs[type]; }
  // BondLoadSource: the normal force from the compact per-entry array while the slot is in
  // the bond list of this rank's last build, else from the slot's state record
  const double *normal_force(int i, int m) const override;
  int original_type(int i, int m) const override;
  // Cache: the states evolved since the last write-back go to their records
  void write_back() override;

 protected:
  std::vector<pipedomain::ParallelBondParams> coeffs;
  std::vector<pipedomain::ParallelBondType> types; // coeffs prepared, rebuilt by init_style
  int breakflag;
  double max_radius;
  class FixBondParallelState *fix_state;
  // per bond-list entry: its slot on the storing atom and its state record, found once per
  // neighbour-list build or set-up (the bond list and the atoms' order and storage change
  // only then)
  struct BondEntry {
    int slot;
    double *rec;
  };
  std::vector<BondEntry> entries;
  // per entry, between builds: the bond's evolving state and its constants (section, lever
  // arms). The state records are spread over per-atom rows sized for every slot (~1 kB per
  // disk), so reading and writing them every step was a cache miss per bond; in bond-list
  // order they stream. The records get the states back through write_back (the state fix
  // asks before they are read, move or are written to a restart file).
  std::vector<pipedomain::ParallelBondState> entry_state;
  std::vector<pipedomain::BondConstants> entry_const;
  bool states_ahead = false; // entry_state is newer than the records
  // the normal force of every bond-list entry, written at each evaluation, and the entry of
  // each owned atom's slot (nlocal x slot_stride, -1: none). The fluid reads one force per
  // pipe per update; read from the ~100-byte state records they were a cache miss each
  // (the records of 1e5 disks are ~100 MB), from this array they stay in cache.
  std::vector<double> entry_fn;
  std::vector<int> slot_entry;
  int slot_stride = 0;

  void allocate();
  void refresh_entries(int nbondlist);
  double start_entry(int n, int i, int j, int type, double dx, double dy, double dtheta_i,
                     double dtheta_j);
  void break_entry(int n, pipedomain::BondFailure mode, double d, double dx, double dy);
  int find_slot(int i, tagint partner, int type) const;
  FILE *open_material_file(const char *file);
  void check_bond_reach();
  pipedomain::ParallelBondParams read_material(const char *file, const char *name);
  void tally(int i, int j, int nlocal, double energy, double dx, double dy, double fx, double fy);
};

} // namespace LAMMPS_NS

#endif
#endif
