/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: compute bond/parallel -- counts of intact and broken parallel bonds
   (global vector, for thermo) and per-bond values (local array, for dump local),
   including where, when and how each broken bond failed. Doc: doc/compute_bond_parallel.rst
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(bond/parallel,ComputeBondParallel);
// clang-format on
#else

#ifndef LMP_COMPUTE_BOND_PARALLEL_H
#define LMP_COMPUTE_BOND_PARALLEL_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeBondParallel : public Compute {
 public:
  ComputeBondParallel(class LAMMPS *, int, char **);
  ~ComputeBondParallel() override;
  void init() override;
  void compute_vector() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  enum Value {
    ATOM1,
    ATOM2,
    TYPE,
    STATUS,
    FN,
    FS,
    MOMENT,
    SIGMA,
    TAU,
    RATIO,
    LENGTH,
    BREAK_STEP,
    BREAK_X,
    BREAK_Y
  };
  // one bond of an atom: its slot in the bond list (-1 for a detached break record), partner,
  // current type (0 once broken) and state record (null where the slot has none of its own)
  struct BondView {
    int slot;
    tagint partner;
    int type;
    const double *rec;
  };
  template <typename Visit> void each_bond(int i, Visit &&visit);
  void fill_row(int i, const BondView &b, double *row);

  std::vector<int> values;
  int which; // ALL, INTACT or BROKEN bonds in the local array
  class BondParallel *bond;
  double **alocal;
  double *vlocal;
  int nmax;
  double counts[6];
};

} // namespace LAMMPS_NS

#endif
#endif
