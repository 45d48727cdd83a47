/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: domain pressures on the atoms (internal fix of fix pipedomain).

   Style PIPEDOMAIN/PRESSURE. Each atom holds one (domain id + 1, pressure) pair for every
   domain it is a vertex of. fix pipedomain fills the tables every fluid step, through ghost
   communication, so that each rank can read the pressure across every pipe of its own
   domains. The tables migrate with the atoms and go to restart files, so pressures survive
   load balancing, rebuilds of the network and restarts, keyed by the domains' stable ids.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(PIPEDOMAIN/PRESSURE,FixPipedomainPressure);
// clang-format on
#else

#ifndef LMP_FIX_PIPEDOMAIN_PRESSURE_H
#define LMP_FIX_PIPEDOMAIN_PRESSURE_H

#include "peratom_record_fix.h"

#include <cstdint>

namespace LAMMPS_NS {

class FixPipedomainPressure : public PerAtomRecordFix {
 public:
  FixPipedomainPressure(class LAMMPS *, int, char **);
  int slots() const { return nslot; }
  void clear(int i);
  // set the pressure of domain id in atom i's table; false if the table is full. hint: the
  // slot it had last time (tables are filled in the same order every step), updated.
  bool put(int i, std::int64_t id, double p, int &hint);
  bool put(int i, std::int64_t id, double p)
  {
    int hint = 0;
    return put(i, id, p, hint);
  }
  // pressure of domain id in atom i's table; false if absent
  bool get(int i, std::int64_t id, double &p, int &hint) const;
  bool get(int i, std::int64_t id, double &p) const
  {
    int hint = 0;
    return get(i, id, p, hint);
  }

 private:
  int nslot;
};

} // namespace LAMMPS_NS

#endif
#endif
