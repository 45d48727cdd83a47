/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: per-bond state of bond_style parallel.

   Internal fix (style BOND/PARALLEL/STATE, created by the bond style). Each owned atom
   holds one record per bond slot, aligned with atom->bond_atom, so the state migrates with
   the atom that stores the bond (newton_bond on) and is written to restart files.
   A record names its partner; a slot whose record names another atom (a new bond, or slots
   shifted by another command) is re-matched by partner or started fresh.
   Between neighbour-list builds the bond style keeps the evolving state of the bonds in its
   list in bond-list order (a Cache) and writes it back before the records are read, move
   with their atoms, are written to a restart file, or the run ends.
   A broken bond whose atoms have drifted farther apart than the ghost cutoff leaves the
   atom's bond list before each neighbour-list build (LAMMPS would not find the partner:
   "Bond atoms missing"); its record stays, detached, in a slot past the atom's bonds, so the
   break is still counted and output. Detached records name their partner negated.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(BOND/PARALLEL/STATE,FixBondParallelState);
// clang-format on
#else

#ifndef LMP_FIX_BOND_PARALLEL_STATE_H
#define LMP_FIX_BOND_PARALLEL_STATE_H

#include "peratom_record_fix.h"

namespace LAMMPS_NS {

class FixBondParallelState : public PerAtomRecordFix {
 public:
  // Fields of one record. STATUS: 0 intact, 1 broken in tension, 2 broken in shear.
  // FN: normal force of the last evaluation (tension positive, 0 once broken), which the
  // seepage fix reads for the aperture of the pipe.
  enum Field {
    PARTNER,
    D0,
    NX,
    NY,
    ALPHA_I,
    ALPHA_J,
    STATUS,
    BREAK_STEP,
    BREAK_X,
    BREAK_Y,
    BOND_TYPE,
    FN,
    NFIELD
  };

  // Newer values of some records, held elsewhere, written back on request.
  class Cache {
   public:
    virtual void write_back() = 0;

   protected:
    // never deleted through this interface: the holder is a LAMMPS style (whose destructors
    // may throw in LAMMPS 2025, which a virtual one here would forbid)
    ~Cache() = default;
  };

  FixBondParallelState(class LAMMPS *, int, char **);
  int setmask() override;
  void setup_pre_neighbor() override { detach_far_broken(); }
  void pre_neighbor() override { detach_far_broken(); }
  void min_pre_neighbor() override { detach_far_broken(); }
  void post_run() override { sync_records(); }
  void set_cache(Cache *c) { cache = c; }

  // Record of slot m of owned atom i, matched to its partner. fresh is set when the record
  // had to be started (the caller initialises the geometry).
  double *record(int i, int m, bool &fresh);
  // Record of slot m without matching (for reading broken bonds), up to date.
  double *raw(int i, int m)
  {
    sync_records();
    return data[i] + m * NFIELD;
  }
  // The same as stored, without a write-back: for the fields that only a bond's creation and
  // breakage write (PARTNER, STATUS, BREAK_*, BOND_TYPE), and for slots that are not in the
  // bond list (never cached).
  const double *peek(int i, int m) const { return data[i] + m * NFIELD; }
  // Slot k of owned atom i holds a detached break record (k at or past its bonds).
  bool detached(int i, int k) const;
  int slots() const { return nslot; }

 protected:
  void sync_records() override
  {
    if (cache) cache->write_back();
  }

 private:
  int nslot; // bond slots per atom (atom->bond_per_atom)
  Cache *cache = nullptr;

  void detach_far_broken();
  bool detach_if_far(int i, int m, double reach);
  void keep_detached(int i, int m);
};

} // namespace LAMMPS_NS

#endif
#endif
