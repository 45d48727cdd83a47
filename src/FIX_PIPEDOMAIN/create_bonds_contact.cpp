#include "create_bonds_contact.h"
#include "contact_search.h"
#include "lammps_compat.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "region.h"
#include "special.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace {
struct Rule {
  bool by_region;
  int ilo, ihi, jlo, jhi; // atom-type ranges (by_region false)
  Region *region;         // (by_region true)
  int btype;
};
} // namespace

bool CreateBondsContact::bonded_to(int i, tagint partner) const
{
  bool bonded = false;
  for (int k = 0; k < atom->nspecial[i][0]; k++) bonded |= atom->special[i][k] == partner;
  for (int m = 0; m < atom->num_bond[i]; m++) bonded |= atom->bond_atom[i][m] == partner;
  return bonded;
}

void CreateBondsContact::add_bond(int i, tagint partner, int type)
{
  if (atom->num_bond[i] == atom->bond_per_atom)
    error->one(FLERR,
               "Create_bonds/contact: atom {} already has {} bonds; reserve more slots "
               "with extra/bond/per/atom",
               atom->tag[i], atom->bond_per_atom);
  const int m = atom->num_bond[i]++;
  atom->bond_type[i][m] = type;
  atom->bond_atom[i][m] = partner;
}

void CreateBondsContact::command(int narg, char **arg)
{
  const char *usage =
      "create_bonds/contact group-ID btype N [tol T] [types I J N]... [region ID N]...";
  if (narg < 3) error->all(FLERR, "Illegal create_bonds/contact command: {}", usage);
  if (domain->box_exist == 0)
    error->all(FLERR, "Create_bonds/contact command before simulation box is defined");
  if (domain->dimension != 2)
    error->all(FLERR, "Create_bonds/contact is 2D only (dimension 2 required)");
  if (atom->avec->bonds_allow == 0 || atom->molecular != Atom::MOLECULAR)
    error->all(FLERR,
               "Create_bonds/contact requires an atom style with bonds (e.g. hybrid sphere bond)");
  if (!atom->radius_flag) error->all(FLERR, "Create_bonds/contact requires per-atom radius");

  const int igroup = group->find(arg[0]);
  if (igroup < 0) error->all(FLERR, "Create_bonds/contact: group {} does not exist", arg[0]);
  const int groupbit = group->bitmask[igroup];
  if (strcmp(arg[1], "btype") != 0)
    error->all(FLERR, "Illegal create_bonds/contact command: {}", usage);
  const int nbt = atom->nbondtypes;
  auto bond_type = [&](const char *s) {
    const int t = utils::inumeric(FLERR, s, false, lmp);
    if (t < 1 || t > nbt)
      error->all(FLERR, "Create_bonds/contact: bond type {} is not in 1-{}", t, nbt);
    return t;
  };
  const int default_type = bond_type(arg[2]);
  double tol = 1e-6;
  std::vector<Rule> rules;
  for (int iarg = 3; iarg < narg;) {
    if (strcmp(arg[iarg], "tol") == 0 && iarg + 2 <= narg) {
      tol = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tol < 0.0 || tol > 0.5)
        error->all(FLERR, "Create_bonds/contact: tol must be in [0, 0.5], got {}", tol);
      iarg += 2;
    } else if (strcmp(arg[iarg], "types") == 0 && iarg + 4 <= narg) {
      Rule r{false, 0, 0, 0, 0, nullptr, 0};
      utils::bounds(FLERR, arg[iarg + 1], 1, atom->ntypes, r.ilo, r.ihi, error);
      utils::bounds(FLERR, arg[iarg + 2], 1, atom->ntypes, r.jlo, r.jhi, error);
      r.btype = bond_type(arg[iarg + 3]);
      rules.push_back(r);
      iarg += 4;
    } else if (strcmp(arg[iarg], "region") == 0 && iarg + 3 <= narg) {
      Region *region = compat::find_region(domain, arg[iarg + 1]);
      if (!region)
        error->all(FLERR, "Create_bonds/contact: region {} does not exist", arg[iarg + 1]);
      rules.push_back({true, 0, 0, 0, 0, region, bond_type(arg[iarg + 2])});
      iarg += 3;
    } else {
      error->all(FLERR, "Create_bonds/contact: unknown or incomplete keyword '{}': {}", arg[iarg],
                 usage);
    }
  }

  // Ghost atoms are needed to find contacts across subdomains: same set-up as create_bonds.
  lmp->init();
  domain->pbc();
  domain->reset_box();
  comm->setup();
  comm->exchange();
  comm->borders();

  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double rmax_local = 0.0, rmax = 0.0;
  for (int i = 0; i < nlocal; i++) rmax_local = std::max(rmax_local, atom->radius[i]);
  MPI_Allreduce(&rmax_local, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  const double reach = 2.0 * rmax * (1.0 + tol);
  if (comm->nprocs > 1 || domain->xperiodic || domain->yperiodic) {
    const double cut = comm->get_comm_cutoff();
    if (cut < reach)
      error->all(FLERR,
                 "Create_bonds/contact: ghost cutoff {:.6g} is below the contact reach "
                 "{:.6g}; use comm_modify cutoff {:.6g} or a pair style with that cutoff",
                 cut, reach, reach * 1.01);
  }

  std::vector<double> xs(nall), ys(nall), rs(nall);
  for (int i = 0; i < nall; i++) {
    xs[i] = atom->x[i][0];
    ys[i] = atom->x[i][1];
    rs[i] = atom->radius[i];
  }
  const auto pairs = pipedomain::find_close_pairs(nall, xs.data(), ys.data(), rs.data(), tol);

  for (const Rule &r : rules)
    if (r.by_region) r.region->prematch();
  tagint *tag = atom->tag;
  int *type = atom->type, *mask = atom->mask;
  bigint added = 0;
  for (auto [a, b] : pairs) {
    // a bond is stored on the end with the smaller tag (newton_bond off, as LAMMPS expects: on
    // both ends), by the rank owning that end; counted once, by the owner of the smaller tag
    int i = a, j = b;
    if (tag[j] < tag[i]) std::swap(i, j);
    const bool store_i = i < nlocal, store_j = !force->newton_bond && j < nlocal;
    if ((!store_i && !store_j) || tag[i] == tag[j]) continue;
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) continue;
    // an owned end's special and bond lists say whether the pair is bonded already (also by an
    // earlier image of the pair); a ghost's are not kept
    if (store_i ? bonded_to(i, tag[j]) : bonded_to(j, tag[i])) continue;

    int bt = default_type;
    const double d = std::hypot(xs[j] - xs[i], ys[j] - ys[i]);
    if (d <= 1e-9 * (rs[i] + rs[j]))
      error->one(FLERR,
                 "Create_bonds/contact: atoms {} and {} coincide (distance {:.3g}); a bond "
                 "between them has no direction (duplicate atoms in the data file?)",
                 tag[i], tag[j], d);
    const double li = rs[i] + 0.5 * (d - rs[i] - rs[j]);
    const double cx = xs[i] + li * (xs[j] - xs[i]) / d, cy = ys[i] + li * (ys[j] - ys[i]) / d;
    for (const Rule &r : rules) {
      if (r.by_region) {
        if (r.region->match(cx, cy, 0.0)) bt = r.btype;
      } else {
        const int ti = type[i], tj = type[j];
        if ((ti >= r.ilo && ti <= r.ihi && tj >= r.jlo && tj <= r.jhi) ||
            (tj >= r.ilo && tj <= r.ihi && ti >= r.jlo && ti <= r.jhi))
          bt = r.btype;
      }
    }
    if (store_i) {
      add_bond(i, tag[j], bt);
      added++;
    }
    if (store_j) add_bond(j, tag[i], bt);
  }

  bigint total = 0;
  MPI_Allreduce(&added, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->nbonds += total;
  Special special(lmp);
  special.build();
  if (comm->me == 0)
    utils::logmesg(lmp, "Create_bonds/contact: added {} bonds (tol {}), new total = {}\n", total,
                   tol, atom->nbonds);
}
