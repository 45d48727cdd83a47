#include "fix_bond_parallel_state.h"

#include "atom.h"
#include "error.h"
#include "memory.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixBondParallelState::FixBondParallelState(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nslot(0), state(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal fix BOND/PARALLEL/STATE command (internal fix)");
  if (atom->bond_per_atom <= 0)
    error->all(FLERR, "Fix BOND/PARALLEL/STATE requires bonds (atom style with bonds)");
  nslot = atom->bond_per_atom;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = nslot * NFIELD;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixBondParallelState::~FixBondParallelState()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
}

int FixBondParallelState::setmask()
{
  return 0;
}

double *FixBondParallelState::record(int i, int m, bool &fresh)
{
  const tagint partner = atom->bond_atom[i][m];
  double *rec = state[i] + m * NFIELD;
  fresh = false;
  if (rec[PARTNER] == partner) return rec;
  // Another command shifted the slots: the partner's record sits in a slot that no longer
  // holds a bond to that partner. Swap it into place.
  for (int k = 0; k < nslot; k++) {
    double *other = state[i] + k * NFIELD;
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

void FixBondParallelState::grow_arrays(int nmax)
{
  memory->grow(state, nmax, nslot * NFIELD, "bond/parallel/state:state");
}

void FixBondParallelState::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(state[j], state[i], sizeof(double) * nslot * NFIELD);
}

void FixBondParallelState::set_arrays(int i)
{
  memset(state[i], 0, sizeof(double) * nslot * NFIELD);
}

int FixBondParallelState::pack_exchange(int i, double *buf)
{
  memcpy(buf, state[i], sizeof(double) * nslot * NFIELD);
  return nslot * NFIELD;
}

int FixBondParallelState::unpack_exchange(int nlocal, double *buf)
{
  memcpy(state[nlocal], buf, sizeof(double) * nslot * NFIELD);
  return nslot * NFIELD;
}

int FixBondParallelState::pack_restart(int i, double *buf)
{
  buf[0] = nslot * NFIELD + 1;
  memcpy(buf + 1, state[i], sizeof(double) * nslot * NFIELD);
  return nslot * NFIELD + 1;
}

void FixBondParallelState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int n = static_cast<int>(extra[nlocal][m]) - 1;
  if (n != nslot * NFIELD)
    error->one(FLERR, "Bond parallel state in restart file has {} values per atom, expected {}"
               " (bond slots per atom changed?)", n, nslot * NFIELD);
  memcpy(state[nlocal], &extra[nlocal][m + 1], sizeof(double) * n);
}

int FixBondParallelState::size_restart(int /*i*/)
{
  return nslot * NFIELD + 1;
}

int FixBondParallelState::maxsize_restart()
{
  return nslot * NFIELD + 1;
}

double FixBondParallelState::memory_usage()
{
  return static_cast<double>(atom->nmax) * nslot * NFIELD * sizeof(double);
}
