#include "fix_bond_parallel_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"

#include <algorithm>
#include <cmath>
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
  return PRE_NEIGHBOR | MIN_PRE_NEIGHBOR | POST_RUN;
}

bool FixBondParallelState::detached(int i, int k) const
{
  return k >= atom->num_bond[i] && data[i][k * NFIELD + PARTNER] < 0.0;
}

// Before every neighbour-list build (ghosts in place): a broken bond whose atoms are farther
// apart than the ghost cutoff has no force and no pipe (pipes are much shorter than the
// cutoff), but LAMMPS's bond list of this version still looks its partner up and stops at
// "Bond atoms missing" once it is beyond the ghost shell. Such bonds leave the bond list. The
// rule reads the distance, not whether the partner is here, so it detaches the same bonds on
// any number of ranks (an atom not held here is farther than the cutoff).
void FixBondParallelState::detach_far_broken()
{
  sync_records(); // the slots move: the bond style's cached states go to the records first
  const double reach = std::min(comm->cutghost[0], comm->cutghost[1]);
  bigint here = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = atom->num_bond[i] - 1; m >= 0; m--)
      if (atom->bond_type[i][m] == 0 && detach_if_far(i, m, reach)) here++;
  MPI_Allreduce(&here, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->nbonds -= all; // newton_bond on (required by the bond style): each bond stored once
}

// Slot m of owned atom i leaves its bond list if its partner is beyond reach: the later
// slots move down one (bonds and records alike) and the record goes to the freed last slot,
// with its partner negated.
bool FixBondParallelState::detach_if_far(int i, int m, double reach)
{
  const int j = atom->map(atom->bond_atom[i][m]);
  if (j >= 0) {
    const int jj = domain->closest_image(i, j);
    const double dx = atom->x[jj][0] - atom->x[i][0], dy = atom->x[jj][1] - atom->x[i][1];
    if (dx * dx + dy * dy <= reach * reach) return false;
  }
  bool fresh = false;
  double moved[NFIELD];
  memcpy(moved, record(i, m, fresh), sizeof(moved));
  moved[PARTNER] = -static_cast<double>(atom->bond_atom[i][m]);
  const int last = atom->num_bond[i] - 1;
  for (int k = m; k < last; k++) {
    atom->bond_atom[i][k] = atom->bond_atom[i][k + 1];
    atom->bond_type[i][k] = atom->bond_type[i][k + 1];
    memcpy(data[i] + k * NFIELD, data[i] + (k + 1) * NFIELD, sizeof(moved));
  }
  memcpy(data[i] + last * NFIELD, moved, sizeof(moved));
  atom->num_bond[i] = last;
  return true;
}

// A new bond takes slot m, which holds a detached record: the record moves to a free slot past
// the bonds (one whose record is not detached), or is lost with a warning where none is left.
void FixBondParallelState::keep_detached(int i, int m)
{
  double *rec = data[i] + m * NFIELD;
  for (int k = atom->num_bond[i]; k < nslot; k++) {
    double *other = data[i] + k * NFIELD;
    if (k == m || other[PARTNER] < 0.0) continue;
    memcpy(other, rec, NFIELD * sizeof(double));
    return;
  }
  error->warning(FLERR,
                 "Bond parallel: the break record of bond {}-{} is dropped: atom {} has no free "
                 "bond slot for it (raise extra/bond/per/atom)",
                 atom->tag[i], static_cast<tagint>(-rec[PARTNER]), atom->tag[i]);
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
  if (rec[PARTNER] < 0.0) keep_detached(i, m);
  memset(rec, 0, NFIELD * sizeof(double));
  rec[PARTNER] = partner;
  rec[BOND_TYPE] = atom->bond_type[i][m];
  fresh = true;
  return rec;
}
