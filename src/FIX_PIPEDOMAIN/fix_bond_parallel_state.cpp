#include "fix_bond_parallel_state.h"

#include "atom.h"
#include "error.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
int slots_or_fail(LAMMPS *lmp, int narg)
{
  if (narg != 3) lmp->error->all(FLERR, "Illegal fix BOND/PARALLEL/STATE command (internal fix)");
  if (lmp->atom->bond_per_atom <= 0)
    lmp->error->all(FLERR, "Fix BOND/PARALLEL/STATE requires bonds (atom style with bonds)");
  return lmp->atom->bond_per_atom;
}
} // namespace

FixBondParallelState::FixBondParallelState(LAMMPS *lmp, int narg, char **arg) :
    PerAtomRecordFix(lmp, narg, arg, slots_or_fail(lmp, narg), NFIELD, "Bond parallel states",
                     "the bonds per atom (extra/bond/per/atom of read_restart or read_data)"),
    nslot(atom->bond_per_atom)
{
}

int FixBondParallelState::setmask()
{
  return POST_RUN;
}

double *FixBondParallelState::record(int i, int m, bool &fresh)
{
  sync_records();
  const tagint partner = atom->bond_atom[i][m];
  double *rec = data[i] + m * NFIELD;
  fresh = false;
  if (rec[PARTNER] == partner) return rec;
  // Another command shifted the slots: the partner's record sits in a slot that no longer
  // holds a bond to that partner. Swap it into place.
  for (int k = 0; k < nslot; k++) {
    double *other = data[i] + k * NFIELD;
    if (k != m && other[PARTNER] == partner &&
        (k >= atom->num_bond[i] || atom->bond_atom[i][k] != partner)) {
      double tmp[NFIELD];
      memcpy(tmp, rec, sizeof(tmp));
      memcpy(rec, other, sizeof(tmp));
      memcpy(other, tmp, sizeof(tmp));
      return rec;
    }
  }
  memset(rec, 0, NFIELD * sizeof(double));
  rec[PARTNER] = partner;
  rec[BOND_TYPE] = atom->bond_type[i][m];
  fresh = true;
  return rec;
}
