#include "bond_parallel.h"
#include "fix_bond_parallel_state.h"
#include "input_reader.h"
#include "lammps_compat.h"
#include "pipedomain_citation.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "tokenizer.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using pipedomain::BondFailure;
using pipedomain::ParallelBondParams;
using pipedomain::ParallelBondResult;
using pipedomain::ParallelBondState;
using Rec = FixBondParallelState;

static const char *const STATE_FIX_ID = "BOND_PARALLEL_STATE";

BondParallel::BondParallel(LAMMPS *lmp) :
    Bond(lmp), breakflag(1), max_radius(0.0), fix_state(nullptr)
{
  cite_pipedomain_paper(lmp);
  writedata = 1;
}

BondParallel::~BondParallel()
{
  if (allocated) memory->destroy(setflag);
  if (fix_state && modify->find_fix(STATE_FIX_ID) >= 0) {
    fix_state->set_cache(nullptr);
    modify->delete_fix(STATE_FIX_ID);
  }
}

void BondParallel::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes;
  coeffs.assign(n + 1, ParallelBondParams());
  memory->create(setflag, n + 1, "bond:setflag");
  for (int i = 1; i <= n; i++) setflag[i] = 0;
}

void BondParallel::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "break") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Bond style parallel: keyword break needs yes or no");
      if (strcmp(arg[iarg + 1], "yes") == 0)
        breakflag = 1;
      else if (strcmp(arg[iarg + 1], "no") == 0)
        breakflag = 0;
      else
        error->all(FLERR, "Bond style parallel: break must be yes or no, not '{}'", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Bond style parallel: unknown keyword '{}' (expected: break)", arg[iarg]);
    }
  }
}

// The file as given (a path, or where LAMMPS looks for potential files), then in
// $LAMMPS_POTENTIALS, which Debian's LAMMPS library does not read itself, then in the
// package's own potentials folder.
FILE *BondParallel::open_material_file(const char *file)
{
  if (FILE *fp = utils::open_potential(file, lmp, nullptr)) return fp;
  std::string tried = file;
  const std::string base = compat::path_basename(file);
  const char *dirs[] = {std::getenv("LAMMPS_POTENTIALS"), PIPEDOMAIN_POTENTIALS};
  for (const char *dir : dirs) {
    if (!dir || !*dir) continue;
    const std::string path = compat::path_join(dir, base);
    if (FILE *fp = std::fopen(path.c_str(), "r")) return fp;
    tried += ", " + path;
  }
  error->one(FLERR, "Bond style parallel: cannot open material file {} (tried {})", file, tried);
  return nullptr;
}

ParallelBondParams BondParallel::read_material(const char *file, const char *name)
{
  // Format (potentials/*.parallel): '#' comments; one material per line:
  // name modulus kappa radius_factor moment_factor tensile_strength cohesion friction_angle
  double v[7] = {0};
  int found = 0;
  if (comm->me == 0) {
    FILE *fp = open_material_file(file);
    char line[1024];
    while (!found && fgets(line, sizeof(line), fp)) {
      char *hash = strchr(line, '#');
      if (hash) *hash = '\0';
      auto words = utils::split_words(line);
      if (words.empty() || words[0] != name) continue;
      if (words.size() != 8)
        error->one(FLERR, "Bond style parallel: material '{}' in {} has {} values, expected 7",
                   name, file, words.size() - 1);
      for (int k = 0; k < 7; k++)
        v[k] = InputReader::finite(lmp, "Bond style parallel material file", "value",
                                   words[k + 1].c_str());
      found = 1;
    }
    fclose(fp);
  }
  MPI_Bcast(&found, 1, MPI_INT, 0, world);
  if (!found) error->all(FLERR, "Bond style parallel: material '{}' not found in {}", name, file);
  MPI_Bcast(v, 7, MPI_DOUBLE, 0, world);
  ParallelBondParams p;
  p.modulus = v[0];
  p.stiffness_ratio = v[1];
  p.radius_factor = v[2];
  p.moment_factor = v[3];
  p.tensile_strength = v[4];
  p.cohesion = v[5];
  p.friction_angle = v[6];
  return p;
}

void BondParallel::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  ParallelBondParams p;
  if (narg == 4 && strcmp(arg[1], "file") == 0) {
    p = read_material(arg[2], arg[3]);
  } else if (narg == 8) {
    p.modulus = InputReader::finite(lmp, "Bond_coeff", "bond modulus", arg[1]);
    p.stiffness_ratio = InputReader::finite(lmp, "Bond_coeff", "stiffness ratio", arg[2]);
    p.radius_factor = InputReader::finite(lmp, "Bond_coeff", "radius factor", arg[3]);
    p.moment_factor = InputReader::finite(lmp, "Bond_coeff", "moment factor", arg[4]);
    p.tensile_strength = InputReader::finite(lmp, "Bond_coeff", "tensile strength", arg[5]);
    p.cohesion = InputReader::finite(lmp, "Bond_coeff", "cohesion", arg[6]);
    p.friction_angle = InputReader::finite(lmp, "Bond_coeff", "friction angle", arg[7]);
  } else {
    error->all(FLERR,
               "Bond_coeff for bond style parallel takes 'N Eb kappa lambda beta sigma_c c phi' "
               "or 'N file FILE MATERIAL' ({} arguments given)",
               narg);
  }
  const std::string bad = p.validate();
  if (!bad.empty()) error->all(FLERR, "Bond_coeff for bond style parallel: {}", bad);

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  for (int i = ilo; i <= ihi; i++) {
    coeffs[i] = p;
    setflag[i] = 1;
  }
}

void BondParallel::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Bond style parallel is 2D only (dimension 2 required)");
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Bond style parallel requires atom attributes radius, omega and torque "
                      "(e.g. atom_style hybrid sphere bond)");
  if (!force->newton_bond)
    error->all(FLERR, "Bond style parallel requires newton_bond on (newton on)");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Bond style parallel requires ghost velocities (comm_modify vel yes)");
  // its bond records are found by slot on each atom and the seepage styles read its forces
  // through force->bond: as a sub-style of hybrid neither holds
  if (force->bond != this)
    error->all(FLERR,
               "Bond style parallel cannot be a sub-style of bond_style hybrid; use it alone "
               "(bond types of other materials take their own bond_coeff)");
  // it breaks its own bonds (keyword break); fix bond/break would delete them behind its records
  for (int k = 0; k < modify->nfix; ++k)
    if (utils::strmatch(modify->fix[k]->style, "^bond/break"))
      error->all(FLERR,
                 "Bond style parallel breaks its own bonds (bond_style parallel break yes); "
                 "fix {} (bond/break) cannot be used with it",
                 modify->fix[k]->id);

  int ifix = modify->find_fix(STATE_FIX_ID);
  if (ifix < 0) {
    modify->add_fix(fmt::format("{} all BOND/PARALLEL/STATE", STATE_FIX_ID));
    ifix = modify->find_fix(STATE_FIX_ID);
  }
  fix_state = dynamic_cast<FixBondParallelState *>(modify->fix[ifix]);
  if (!fix_state)
    error->all(FLERR, "Bond style parallel: fix {} has the wrong style", STATE_FIX_ID);
  fix_state->set_cache(this);
  // each bond's section is taken from the radii when the bond list is built
  for (int k = 0; k < modify->nfix; ++k)
    if (utils::strmatch(modify->fix[k]->style, "^adapt") && comm->me == 0)
      error->warning(FLERR,
                     "Bond style parallel takes each bond's section from the radii at the "
                     "neighbour-list builds: radii that fix {} changes reach the bonds at the "
                     "next build",
                     modify->fix[k]->id);

  types.assign(coeffs.begin(), coeffs.end());
  check_bond_reach();

  double rmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) rmax = std::max(rmax, atom->radius[i]);
  MPI_Allreduce(&rmax, &max_radius, 1, MPI_DOUBLE, MPI_MAX, world);
}

// A bond longer than the ghost cutoff ends in LAMMPS's "Bond atoms missing" at the first
// re-neighbouring. Most often the data file is at fault (atoms far from their partners,
// image flags lost): say which bond and how long, where both atoms are on one rank.
void BondParallel::check_bond_reach()
{
  double longest = 0.0;
  tagint a = 0, b = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    for (int m = 0; m < atom->num_bond[i]; ++m) {
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0 || j >= atom->nlocal || atom->bond_type[i][m] <= 0) continue;
      double d[3] = {atom->x[j][0] - atom->x[i][0], atom->x[j][1] - atom->x[i][1], 0.0};
      domain->minimum_image(d);
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1]);
      if (r > longest) longest = r, a = atom->tag[i], b = atom->bond_atom[i][m];
    }
  struct {
    double r;
    int rank;
  } here{longest, comm->me}, all{0.0, 0};
  MPI_Allreduce(&here, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  // the ghost cutoff this run will have: the neighbour lists are set up after the bond
  // style, so Comm cannot tell yet; the pair style's cutoff is known (Force::init order)
  const double cut =
      std::max(comm->cutghostuser, (force->pair ? force->pair->cutforce : 0.0) + neighbor->skin);
  if (all.r > cut && comm->me == all.rank)
    error->one(
        FLERR,
        "Bond style parallel: bond {}-{} is {:.6g} long, more than the ghost cutoff {:.6g}: "
        "its atoms will not find each other (Bond atoms missing). Check the data file (atoms far "
        "from their partners, lost image flags) or raise comm_modify cutoff",
        a, b, all.r, cut);
}

double BondParallel::equilibrium_distance(int /*type*/)
{
  // an upper bound on the length of a bond between touching disks (comm cutoff heuristic)
  return 2.0 * max_radius;
}

int BondParallel::find_slot(int i, tagint partner, int type) const
{
  for (int m = 0; m < atom->num_bond[i]; m++)
    if (atom->bond_atom[i][m] == partner && atom->bond_type[i][m] == type) return m;
  return -1;
}

void BondParallel::tally(int i, int j, int nlocal, double e, double dx, double dy, double fx,
                         double fy)
{
  // (dx, dy) = x_j - x_i and (fx, fy) the force on j: del (x) f_i of LAMMPS's convention
  const double v[6] = {dx * fx, dy * fy, 0.0, dx * fy, 0.0, 0.0};
  if (eflag_global) energy += e;
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += v[k];
  if (eflag_atom) {
    if (i < nlocal) eatom[i] += 0.5 * e;
    if (j < nlocal) eatom[j] += 0.5 * e;
  }
  if (vflag_atom)
    for (int k = 0; k < 6; k++) {
      if (i < nlocal) vatom[i][k] += 0.5 * v[k];
      if (j < nlocal) vatom[j][k] += 0.5 * v[k];
    }
}

static ParallelBondState load(const double *rec)
{
  ParallelBondState s;
  s.d0 = rec[Rec::D0];
  s.nx = rec[Rec::NX];
  s.ny = rec[Rec::NY];
  s.alpha_i = rec[Rec::ALPHA_I];
  s.alpha_j = rec[Rec::ALPHA_J];
  return s;
}

static void store(const ParallelBondState &s, double *rec)
{
  rec[Rec::D0] = s.d0;
  rec[Rec::NX] = s.nx;
  rec[Rec::NY] = s.ny;
  rec[Rec::ALPHA_I] = s.alpha_i;
  rec[Rec::ALPHA_J] = s.alpha_j;
}

void BondParallel::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist, nlocal = atom->nlocal;
  // LAMMPS's setup re-evaluates forces without motion: no rotation increment, no breakage,
  // so that splitting a run into several run commands changes nothing
  const bool moving = !update->setupflag;
  const double dt = update->dt;
  const unsigned outputs = (eflag_global || eflag_atom) ? pipedomain::ENERGY : pipedomain::FORCES;

  // the bond list is built with the neighbour lists (this step, if ago is 0) and at every
  // set-up; between builds it and the atoms' storage stay as they are
  const bool first = update->setupflag || neighbor->ago == 0 ||
                     static_cast<int>(entries.size()) != nbondlist;
  if (first) {
    write_back();
    refresh_entries(nbondlist);
  }

  // LAMMPS's per-atom arrays are blocks of 3 doubles per atom (memory->create): indexed as
  // blocks, a partner's values cost no load of a row pointer, at random, per array
  auto block = [&](double **a) {
    return nbondlist > 0 ? a[0] : nullptr;
  };
  const double *x = block(atom->x), *omega = block(atom->omega);
  double *f = block(atom->f), *torque = block(atom->torque);
  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    const int i = bondlist[n][0], j = bondlist[n][1];
    const std::size_t i3 = 3 * static_cast<std::size_t>(i), j3 = 3 * static_cast<std::size_t>(j);

    const double dx = x[j3] - x[i3], dy = x[j3 + 1] - x[i3 + 1];
    if (dx == 0.0 && dy == 0.0)
      error->one(FLERR,
                 "Bond style parallel: bond {}-{} has zero length (the two atoms coincide: "
                 "duplicate atoms in the data file?)",
                 tag[i], tag[j]);
    ParallelBondState &s = entry_state[n];
    const double dtheta_i = moving ? omega[i3 + 2] * dt : 0.0;
    const double dtheta_j = moving ? omega[j3 + 2] * dt : 0.0;
    const double d = first ? start_entry(n, i, j, type, dx, dy, dtheta_i, dtheta_j)
                           : pipedomain::advance_state(s, dx, dy, dtheta_i, dtheta_j);

    const ParallelBondResult r =
        pipedomain::evaluate_bond_at(types[type], entry_const[n], s, d, outputs);

    if (breakflag && moving && r.failure != BondFailure::none) {
      break_entry(n, r.failure, d, dx, dy);
      continue;
    }

    entry_fn[n] = r.fn;
    f[i3] -= r.fx;
    f[i3 + 1] -= r.fy;
    f[j3] += r.fx;
    f[j3 + 1] += r.fy;
    torque[i3 + 2] += r.torque_i;
    torque[j3 + 2] += r.torque_j;
    if (evflag) tally(i, j, nlocal, r.energy, dx, dy, r.fx, r.fy);
  }
  states_ahead = true;
}

// The first evaluation of entry n after a build: its state from the record (a bond without
// one, new, starts stress-free here), brought to this step, and its constants. Returns the
// bond's length.
double BondParallel::start_entry(int n, int i, int j, int type, double dx, double dy,
                                 double dtheta_i, double dtheta_j)
{
  ParallelBondState &s = entry_state[n];
  bool fresh = false;
  const double *rec = entries[n].rec = fix_state->record(i, entries[n].slot, fresh);
  double d;
  if (fresh) {
    s = pipedomain::initial_state(dx, dy);
    d = s.d0;
  } else {
    s = load(rec);
    d = pipedomain::advance_state(s, dx, dy, dtheta_i, dtheta_j);
  }
  entry_const[n] =
      pipedomain::bond_constants(types[type].params, atom->radius[i], atom->radius[j], s.d0);
  return d;
}

// Entry n fails at this step: its record gets the break (mode, step, place; its state and
// normal force, 0 from now on, follow with the write-back), and the bond turns into type 0
// (broken) in the atom's slot and in the bond list.
void BondParallel::break_entry(int n, BondFailure mode, double d, double dx, double dy)
{
  int **bondlist = neighbor->bondlist;
  const int i = bondlist[n][0], j = bondlist[n][1], type = bondlist[n][2];
  const double *radius = atom->radius;
  double *rec = entries[n].rec;
  const double li = radius[i] + 0.5 * (d - radius[i] - radius[j]);
  rec[Rec::STATUS] = static_cast<double>(mode);
  rec[Rec::BREAK_STEP] = static_cast<double>(update->ntimestep);
  rec[Rec::BREAK_X] = atom->x[i][0] + li * dx / d;
  rec[Rec::BREAK_Y] = atom->x[i][1] + li * dy / d;
  rec[Rec::BOND_TYPE] = type;
  entry_fn[n] = 0.0;
  atom->bond_type[i][entries[n].slot] = 0;
  bondlist[n][2] = 0;
}

// The states and normal forces of the entries go to their records. The entries' record
// pointers hold: every path that moves records (grow, copy, exchange) asks for this first,
// and the entries are refreshed after each neighbour-list build.
void BondParallel::write_back()
{
  if (!states_ahead) return;
  states_ahead = false;
  for (std::size_t n = 0; n < entries.size(); ++n) {
    double *rec = entries[n].rec;
    if (!rec) continue;
    store(entry_state[n], rec);
    rec[Rec::FN] = entry_fn[n];
  }
}

// LAMMPS's per-atom energy and virial, and the per-entry caches (the states are counted by
// fix BOND/PARALLEL/STATE)
double BondParallel::memory_usage()
{
  return Bond::memory_usage() + sizeof(BondEntry) * entries.capacity() +
         sizeof(ParallelBondState) * entry_state.capacity() +
         sizeof(pipedomain::BondConstants) * entry_const.capacity() +
         sizeof(double) * entry_fn.capacity() + sizeof(int) * slot_entry.capacity();
}

// The slot of every bond-list entry on its storing atom; the records follow on the first
// evaluation (which creates those of new bonds).
void BondParallel::refresh_entries(int nbondlist)
{
  int **bondlist = neighbor->bondlist;
  tagint *tag = atom->tag;
  entries.assign(nbondlist, {-1, nullptr});
  entry_state.assign(nbondlist, ParallelBondState());
  entry_const.assign(nbondlist, pipedomain::BondConstants());
  entry_fn.assign(nbondlist, 0.0);
  slot_stride = atom->bond_per_atom;
  slot_entry.assign(static_cast<std::size_t>(atom->nlocal) * slot_stride, -1);
  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    const int i = bondlist[n][0], j = bondlist[n][1];
    entries[n].slot = find_slot(i, tag[j], type);
    if (entries[n].slot < 0)
      error->one(FLERR, "Bond style parallel: bond {}-{} not stored on atom {}", tag[i], tag[j],
                 tag[i]);
    slot_entry[static_cast<std::size_t>(i) * slot_stride + entries[n].slot] = n;
  }
}

bool BondParallel::evaluate_slot(int i, int m, ParallelBondResult &result)
{
  const int type = atom->bond_type[i][m];
  if (type <= 0 || !fix_state) return false;
  const double *rec = fix_state->raw(i, m);
  if (rec[Rec::PARTNER] != static_cast<double>(atom->bond_atom[i][m]) || rec[Rec::D0] <= 0.0)
    return false;
  int j = atom->map(atom->bond_atom[i][m]);
  if (j < 0) return false;
  j = domain->closest_image(i, j);
  const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
  result =
      pipedomain::evaluate_bond(types[type], atom->radius[i], atom->radius[j], load(rec), dx, dy);
  return true;
}

double BondParallel::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  int owner = i, m = find_slot(i, atom->tag[j], type);
  if (m < 0) {
    owner = j;
    m = find_slot(j, atom->tag[i], type);
  }
  if (m < 0 || owner >= atom->nlocal) return 0.0;
  ParallelBondResult r;
  if (!evaluate_slot(owner, m, r)) return 0.0;
  const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
  // LAMMPS: fforce * (x_i - x_j) is the central force on i; tension pulls i towards j
  fforce = -r.fn / std::sqrt(dx * dx + dy * dy);
  return r.energy;
}

void BondParallel::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int t = 1; t <= atom->nbondtypes; t++) {
    const ParallelBondParams &p = coeffs[t];
    const double v[7] = {p.modulus,          p.stiffness_ratio, p.radius_factor, p.moment_factor,
                         p.tensile_strength, p.cohesion,        p.friction_angle};
    fwrite(v, sizeof(double), 7, fp);
  }
}

void BondParallel::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  std::vector<double> v(7 * (atom->nbondtypes + 1), 0.0);
  if (comm->me == 0)
    utils::sfread(FLERR, &v[7], sizeof(double), 7 * atom->nbondtypes, fp, nullptr, error);
  MPI_Bcast(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, 0, world);
  for (int t = 1; t <= atom->nbondtypes; t++) {
    ParallelBondParams &p = coeffs[t];
    const double *w = &v[7 * t];
    p.modulus = w[0];
    p.stiffness_ratio = w[1];
    p.radius_factor = w[2];
    p.moment_factor = w[3];
    p.tensile_strength = w[4];
    p.cohesion = w[5];
    p.friction_angle = w[6];
    setflag[t] = 1;
  }
}

void BondParallel::write_restart_settings(FILE *fp)
{
  fwrite(&breakflag, sizeof(int), 1, fp);
}

void BondParallel::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &breakflag, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&breakflag, 1, MPI_INT, 0, world);
}

void BondParallel::write_data(FILE *fp)
{
  for (int t = 1; t <= atom->nbondtypes; t++) {
    const ParallelBondParams &p = coeffs[t];
    fprintf(fp, "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", t, p.modulus, p.stiffness_ratio,
            p.radius_factor, p.moment_factor, p.tensile_strength, p.cohesion, p.friction_angle);
  }
}

/* ---------------------------------------------------------------------- */

// The state record of slot (i, m) if it belongs to the bond now in that slot, else null
// (slots are re-used after a bond is removed).
static const double *record_of(FixBondParallelState *st, const Atom *atom, int i, int m)
{
  if (!st) return nullptr;
  const double *rec = st->peek(i, m);
  return static_cast<tagint>(rec[FixBondParallelState::PARTNER]) == atom->bond_atom[i][m] ? rec
                                                                                          : nullptr;
}

const double *BondParallel::normal_force(int i, int m) const
{
  if (atom->bond_type[i][m] < 0) return nullptr; // turned off: not evaluated
  const std::size_t at = static_cast<std::size_t>(i) * slot_stride + m;
  if (m < slot_stride && at < slot_entry.size() && slot_entry[at] >= 0)
    return &entry_fn[slot_entry[at]];
  const double *rec = record_of(fix_state, atom, i, m);
  return rec ? rec + FixBondParallelState::FN : nullptr;
}

int BondParallel::original_type(int i, int m) const
{
  const double *rec = record_of(fix_state, atom, i, m);
  return rec ? static_cast<int>(rec[FixBondParallelState::BOND_TYPE]) : 0;
}
