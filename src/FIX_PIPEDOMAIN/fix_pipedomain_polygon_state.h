/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: identities of the faces of compute pipedomain/polygon.

   Internal fix (style PIPEDOMAIN/POLYGON/STATE, created by the compute). A face is stored
   on its anchor atom, the smallest tag of its vertex cycle, as one record per face: its id,
   the tag of the vertex after the anchor, the hash of the cycle and its class. Records
   migrate with the atom and go to restart files, so a face keeps its id through
   re-neighbouring, load balancing and restarts for as long as its cycle is unchanged, and
   per-domain state (pressure) can later be stored beside it.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(PIPEDOMAIN/POLYGON/STATE,FixPipedomainPolygonState);
// clang-format on
#else

#ifndef LMP_FIX_PIPEDOMAIN_POLYGON_STATE_H
#define LMP_FIX_PIPEDOMAIN_POLYGON_STATE_H

#include "peratom_record_fix.h"

namespace LAMMPS_NS {

class FixPipedomainPolygonState : public PerAtomRecordFix {
 public:
  // ID: face id + 1 (0 marks an empty record); HASH holds the 64 hash bits
  enum Field { ID, TARGET, HASH, CLASS, NFIELD };

  FixPipedomainPolygonState(class LAMMPS *, int, char **);
  int slots() const { return nslot; }
  // records fill an atom's first slots; the first empty one ends them
  int used_slots(int i) const
  {
    int k = 0;
    while (k < nslot && data[i][k * NFIELD + ID] > 0.0) ++k;
    return k;
  }
  double *record(int i, int k) { return data[i] + k * NFIELD; }

 private:
  int nslot; // faces an atom can anchor: at most its number of pipes
};

} // namespace LAMMPS_NS

#endif
#endif
