/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: base of the package's internal state fixes.

   A fixed number of doubles per atom that migrate with the atom (exchange), are sized with
   the atom arrays (ghosts included, so owners can forward them) and are written to restart
   files. A restart file made with another width is refused with a clear message.
------------------------------------------------------------------------- */

#ifndef LMP_PIPEDOMAIN_PERATOM_RECORD_FIX_H
#define LMP_PIPEDOMAIN_PERATOM_RECORD_FIX_H

#include "fix.h"

namespace LAMMPS_NS {

class PerAtomRecordFix : public Fix {
 public:
  // slots per atom of fields doubles each; what: the records' name in messages; slot_name:
  // what sets the number of slots (a restart file must have been written with the same)
  PerAtomRecordFix(class LAMMPS *, int, char **, int slots, int fields, const char *what,
                   const char *slot_name);
  ~PerAtomRecordFix() override;
  int setmask() override { return 0; }

  double *row(int i) { return data[i]; }
  // the slot count of an internal fix "ID group STYLE N", checked
  static int slots_argument(class LAMMPS *lmp, int narg, char **arg);
  int width() const { return nwidth; }

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return nwidth + 1; }
  int maxsize_restart() override { return nwidth + 1; }
  double memory_usage() override;

 protected:
  // Called before the records move (grow, copy, exchange) or are written to a restart file:
  // a subclass whose records have newer values held elsewhere has them written back here.
  virtual void sync_records() {}

  int nwidth, nfields;
  double **data; // [nmax][nwidth]
  const char *what, *slot_name;
};

} // namespace LAMMPS_NS

#endif
