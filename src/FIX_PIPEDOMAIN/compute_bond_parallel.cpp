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
  size_vector = 6;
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

// Every bond of owned atom i: the slots of its bond list, then the break records detached
// from it (broken bonds whose atoms drifted apart, doc/compute_bond_parallel.rst). rec is the
// slot's own record, or null where it has none.
template <typename Visit> void ComputeBondParallel::each_bond(int i, Visit &&visit)
{
  FixBondParallelState *st = bond->state_fix(); // exists once a run initialised the style
  for (int m = 0; m < atom->num_bond[i]; m++) {
    const double *rec = st ? st->raw(i, m) : nullptr;
    const tagint partner = atom->bond_atom[i][m];
    if (rec && rec[Rec::PARTNER] != static_cast<double>(partner)) rec = nullptr;
    visit(BondView{m, partner, atom->bond_type[i][m], rec});
  }
  if (!st) return;
  for (int k = atom->num_bond[i]; k < st->slots(); k++)
    if (st->detached(i, k)) {
      const double *rec = st->raw(i, k);
      visit(BondView{-1, static_cast<tagint>(-rec[Rec::PARTNER]), 0, rec});
    }
}

void ComputeBondParallel::compute_vector()
{
  invoked_vector = update->ntimestep;
  // intact, tensile, shear, broken otherwise, total, of them detached from the bond list
  double local[6] = {0, 0, 0, 0, 0, 0};
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    each_bond(i, [&](const BondView &b) {
      local[4] += 1;
      const int status = b.rec ? static_cast<int>(b.rec[Rec::STATUS]) : 0;
      if (b.type > 0)
        local[0] += 1;
      else if (status == 1 || status == 2) // the mode of the break
        local[status] += 1;
      else
        local[3] += 1;
      if (b.slot < 0) local[5] += 1;
    });
  }
  MPI_Allreduce(local, counts, 6, MPI_DOUBLE, MPI_SUM, world);
}

void ComputeBondParallel::compute_local()
{
  invoked_local = update->ntimestep;
  const int *mask = atom->mask;
  const int ncol = static_cast<int>(values.size());

  int count = 0;
  for (int pass = 0; pass < 2; pass++) {
    count = 0;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      each_bond(i, [&](const BondView &b) {
        const bool intact = b.type > 0;
        if ((which == INTACT && !intact) || (which == BROKEN && intact)) return;
        if (pass == 1) fill_row(i, b, ncol > 1 ? alocal[count] : &vlocal[count]);
        count++;
      });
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

// The values of one bond of owned atom i. A bond's length needs its partner here (0 if not).
void ComputeBondParallel::fill_row(int i, const BondView &b, double *row)
{
  const bool intact = b.type > 0;
  pipedomain::ParallelBondResult r;
  const bool have = intact && bond->evaluate_slot(i, b.slot, r);
  const double *rec = b.rec;
  double length = 0.0;
  const int j = atom->map(b.partner);
  if (j >= 0) {
    const int jj = domain->closest_image(i, j);
    length = std::hypot(atom->x[jj][0] - atom->x[i][0], atom->x[jj][1] - atom->x[i][1]);
  }
  // the loads and stresses of the last evaluation, in the order FN .. RATIO of the values
  const double loads[] = {r.fn, r.fs, r.moment, r.sigma, r.tau, r.strength_ratio};
  for (std::size_t c = 0; c < values.size(); c++) {
    double v = 0.0;
    switch (values[c]) {
      case ATOM1:
        v = atom->tag[i];
        break;
      case ATOM2:
        v = b.partner;
        break;
      case TYPE:
        v = intact ? b.type : (rec ? rec[Rec::BOND_TYPE] : 0);
        break;
      case STATUS:
        v = intact ? 0 : (rec ? rec[Rec::STATUS] : -1);
        break;
      case LENGTH:
        v = length;
        break;
      case BREAK_STEP:
        v = (!intact && rec) ? rec[Rec::BREAK_STEP] : -1;
        break;
      case BREAK_X:
        v = (!intact && rec) ? rec[Rec::BREAK_X] : 0;
        break;
      case BREAK_Y:
        v = (!intact && rec) ? rec[Rec::BREAK_Y] : 0;
        break;
      default: // FN .. RATIO
        v = have ? loads[values[c] - FN] : 0;
    }
    row[c] = v;
  }
}

double ComputeBondParallel::memory_usage()
{
  return static_cast<double>(nmax) * values.size() * sizeof(double);
}
