#include "compute_bond_parallel.h"
#include "bond_parallel.h"
#include "fix_bond_parallel_state.h"

#include "atom.h"
#include "atom_vec.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using Rec = FixBondParallelState;

enum { ALL, INTACT, BROKEN };

ComputeBondParallel::ComputeBondParallel(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), which(ALL), bond(nullptr), alocal(nullptr), vlocal(nullptr), nmax(0)
{
  if (atom->avec->bonds_allow == 0)
    error->all(FLERR, "Compute bond/parallel requires an atom style with bonds");
  static const char *names[] = {"atom1",  "atom2",      "type",    "status", "fn",
                                "fs",     "moment",     "sigma",   "tau",    "ratio",
                                "length", "break_step", "break_x", "break_y"};
  for (int iarg = 3; iarg < narg; iarg++) {
    if (strcmp(arg[iarg], "bonds") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Compute bond/parallel: bonds needs all, intact or broken");
      const char *w = arg[++iarg];
      if (strcmp(w, "all") == 0)
        which = ALL;
      else if (strcmp(w, "intact") == 0)
        which = INTACT;
      else if (strcmp(w, "broken") == 0)
        which = BROKEN;
      else
        error->all(FLERR, "Compute bond/parallel: bonds must be all, intact or broken, not '{}'",
                   w);
      continue;
    }
    int k = 0;
    while (k <= BREAK_Y && strcmp(arg[iarg], names[k]) != 0) k++;
    if (k > BREAK_Y)
      error->all(FLERR, "Compute bond/parallel: unknown value or keyword '{}'", arg[iarg]);
    values.push_back(k);
  }

  vector_flag = 1;
  size_vector = 5;
  extvector = 1;
  vector = counts;
  if (!values.empty()) {
    local_flag = 1;
    size_local_cols = values.size() == 1 ? 0 : static_cast<int>(values.size());
  }
}

ComputeBondParallel::~ComputeBondParallel()
{
  memory->destroy(alocal);
  memory->destroy(vlocal);
}

void ComputeBondParallel::init()
{
  bond = dynamic_cast<BondParallel *>(force->bond);
  if (!bond) error->all(FLERR, "Compute bond/parallel requires bond_style parallel");
}

void ComputeBondParallel::compute_vector()
{
  invoked_vector = update->ntimestep;
  double local[5] = {0, 0, 0, 0, 0}; // intact, tensile, shear, broken otherwise, total
  // the state fix exists once the first run has initialised the bond style
  FixBondParallelState *st = bond->state_fix();
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      local[4] += 1;
      if (atom->bond_type[i][m] > 0) {
        local[0] += 1;
        continue;
      }
      const int status = st ? static_cast<int>(st->raw(i, m)[Rec::STATUS]) : 0;
      if (status == 1)
        local[1] += 1;
      else if (status == 2)
        local[2] += 1;
      else
        local[3] += 1;
    }
  }
  MPI_Allreduce(local, counts, 5, MPI_DOUBLE, MPI_SUM, world);
}

void ComputeBondParallel::compute_local()
{
  invoked_local = update->ntimestep;
  FixBondParallelState *st = bond->state_fix();
  const int *mask = atom->mask;
  const int ncol = static_cast<int>(values.size());

  int count = 0;
  for (int pass = 0; pass < 2; pass++) {
    count = 0;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      for (int m = 0; m < atom->num_bond[i]; m++) {
        const bool intact = atom->bond_type[i][m] > 0;
        if ((which == INTACT && !intact) || (which == BROKEN && intact)) continue;
        if (pass == 0) {
          count++;
          continue;
        }
        pipedomain::ParallelBondResult r;
        const bool have = intact && bond->evaluate_slot(i, m, r);
        const double *rec = st ? st->raw(i, m) : nullptr;
        const bool recorded =
            rec && rec[Rec::PARTNER] == static_cast<double>(atom->bond_atom[i][m]);
        double length = 0.0;
        const int j = atom->map(atom->bond_atom[i][m]);
        if (j >= 0) {
          const int jj = domain->closest_image(i, j);
          length = std::hypot(atom->x[jj][0] - atom->x[i][0], atom->x[jj][1] - atom->x[i][1]);
        }
        double *row = ncol > 1 ? alocal[count] : &vlocal[count];
        for (int c = 0; c < ncol; c++) {
          double v = 0.0;
          switch (values[c]) {
            case ATOM1:
              v = atom->tag[i];
              break;
            case ATOM2:
              v = atom->bond_atom[i][m];
              break;
            case TYPE:
              v = intact ? atom->bond_type[i][m] : (recorded ? rec[Rec::BOND_TYPE] : 0);
              break;
            case STATUS:
              v = intact ? 0 : (recorded ? rec[Rec::STATUS] : -1);
              break;
            case FN:
              v = have ? r.fn : 0;
              break;
            case FS:
              v = have ? r.fs : 0;
              break;
            case MOMENT:
              v = have ? r.moment : 0;
              break;
            case SIGMA:
              v = have ? r.sigma : 0;
              break;
            case TAU:
              v = have ? r.tau : 0;
              break;
            case RATIO:
              v = have ? r.strength_ratio : 0;
              break;
            case LENGTH:
              v = length;
              break;
            case BREAK_STEP:
              v = (!intact && recorded) ? rec[Rec::BREAK_STEP] : -1;
              break;
            case BREAK_X:
              v = (!intact && recorded) ? rec[Rec::BREAK_X] : 0;
              break;
            case BREAK_Y:
              v = (!intact && recorded) ? rec[Rec::BREAK_Y] : 0;
              break;
          }
          row[c] = v;
        }
        count++;
      }
    }
    if (pass == 0 && count > nmax) {
      nmax = count;
      if (ncol > 1) {
        memory->destroy(alocal);
        memory->create(alocal, nmax, ncol, "bond/parallel:alocal");
        array_local = alocal;
      } else {
        memory->destroy(vlocal);
        memory->create(vlocal, nmax, "bond/parallel:vlocal");
        vector_local = vlocal;
      }
    }
  }
  size_local_rows = count;
}

double ComputeBondParallel::memory_usage()
{
  return static_cast<double>(nmax) * values.size() * sizeof(double);
}
