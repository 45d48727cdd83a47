#include "peratom_record_fix.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

PerAtomRecordFix::PerAtomRecordFix(LAMMPS *lmp, int narg, char **arg, int slots, int fields,
                                   const char *name, const char *slots_by) :
    Fix(lmp, narg, arg),
    nwidth(slots * fields), nfields(fields), data(nullptr), what(name), slot_name(slots_by)
{
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = nwidth;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

PerAtomRecordFix::~PerAtomRecordFix()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(data);
}

int PerAtomRecordFix::slots_argument(LAMMPS *lmp, int narg, char **arg)
{
  if (narg != 4)
    lmp->error->all(FLERR, "Illegal fix {} command (internal fix)", narg > 2 ? arg[2] : "");
  const int n = utils::inumeric(FLERR, arg[3], false, lmp);
  if (n < 1) lmp->error->all(FLERR, "Fix {} needs at least one slot", arg[2]);
  return n;
}

void PerAtomRecordFix::grow_arrays(int nmax)
{
  sync_records();
  memory->grow(data, nmax, nwidth, "pipedomain:records");
}

void PerAtomRecordFix::copy_arrays(int i, int j, int /*delflag*/)
{
  sync_records();
  memcpy(data[j], data[i], sizeof(double) * nwidth);
}

void PerAtomRecordFix::set_arrays(int i)
{
  memset(data[i], 0, sizeof(double) * nwidth);
}

int PerAtomRecordFix::pack_exchange(int i, double *buf)
{
  sync_records();
  memcpy(buf, data[i], sizeof(double) * nwidth);
  return nwidth;
}

int PerAtomRecordFix::unpack_exchange(int nlocal, double *buf)
{
  memcpy(data[nlocal], buf, sizeof(double) * nwidth);
  return nwidth;
}

int PerAtomRecordFix::pack_restart(int i, double *buf)
{
  sync_records();
  buf[0] = nwidth + 1;
  memcpy(buf + 1, data[i], sizeof(double) * nwidth);
  return nwidth + 1;
}

void PerAtomRecordFix::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  const int n = static_cast<int>(extra[nlocal][m]) - 1;
  if (n != nwidth)
    error->one(
        FLERR,
        "{} in the restart file have {} slots per atom, this run {}: set {} to {}, as in the "
        "run that wrote it",
        what, n / nfields, nwidth / nfields, slot_name, n / nfields);
  memcpy(data[nlocal], &extra[nlocal][m + 1], sizeof(double) * n);
}

double PerAtomRecordFix::memory_usage()
{
  return static_cast<double>(atom->nmax) * nwidth * sizeof(double);
}
