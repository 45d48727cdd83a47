/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: what the seepage styles read from a bond style.
   compute pipedomain/polygon needs a pipe's material (a broken bond keeps its original
   type) and fix pipedomain the compressive force a bond carries (Eq. 3). A bond style that
   offers them derives from this interface; the seepage styles ask for it with one
   dynamic_cast and know nothing else of the style (bond_style parallel is one).
------------------------------------------------------------------------- */

#ifndef LMP_PIPEDOMAIN_BOND_LOAD_SOURCE_H
#define LMP_PIPEDOMAIN_BOND_LOAD_SOURCE_H

namespace LAMMPS_NS {

class BondLoadSource {
 public:
  // where the style keeps the normal force of bond slot m of owned atom i (tension positive,
  // N per metre; 0 once broken), updated at every evaluation: valid until the atoms are
  // exchanged or sorted (re-neighbouring) or the run ends; null for a slot without state or
  // a bond turned off
  virtual const double *normal_force(int i, int m) const = 0;
  // the material type of bond slot m of atom i: the original type of a broken bond, 0 if
  // unknown
  virtual int original_type(int i, int m) const = 0;

 protected:
  // never deleted through this interface: the bond style is LAMMPS's (whose destructors may
  // throw in LAMMPS 2025, which a virtual one here would forbid)
  ~BondLoadSource() = default;
};

} // namespace LAMMPS_NS

#endif
