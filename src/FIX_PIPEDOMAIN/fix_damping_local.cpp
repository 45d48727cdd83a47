#include "fix_damping_local.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// f - alpha |f| sign(v), sign(0) = 0. Without a branch: the signs of the velocities are
// random, and a mispredicted branch per component cost more than the arithmetic. The same
// value to the bit as the branches (x - (-y) is x + y, x - 0 is x) for finite forces.
static double damp(double force, double velocity, double alpha)
{
  const double sign = static_cast<double>((velocity > 0.0) - (velocity < 0.0));
  return force - sign * alpha * std::fabs(force);
}

FixDampingLocal::FixDampingLocal(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), alpha_force(0.7), alpha_moment(0.7), dissipated(0.0)
{
  int iarg = 3;
  if (iarg < narg && strcmp(arg[iarg], "moment") != 0) {
    alpha_force = alpha_moment = utils::numeric(FLERR, arg[iarg], false, lmp);
    iarg++;
  }
  while (iarg < narg) {
    if (strcmp(arg[iarg], "moment") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Fix damping/local: keyword moment needs a value");
      alpha_moment = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix damping/local: unknown keyword '{}' (expected: moment)", arg[iarg]);
    }
  }
  if (alpha_force < 0.0 || alpha_force >= 1.0 || alpha_moment < 0.0 || alpha_moment >= 1.0)
    error->all(FLERR, "Fix damping/local: coefficients must be in [0, 1), got {} and {}",
               alpha_force, alpha_moment);
  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
}

int FixDampingLocal::setmask()
{
  return POST_FORCE;
}

void FixDampingLocal::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix damping/local does not support run_style respa");
}

void FixDampingLocal::setup(int vflag)
{
  post_force(vflag);
}

void FixDampingLocal::post_force(int /*vflag*/)
{
  double **f = atom->f, **v = atom->v;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  double power = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < dim; k++) {
      const double fd = damp(f[i][k], v[i][k], alpha_force);
      power += (fd - f[i][k]) * v[i][k];
      f[i][k] = fd;
    }
  }
  if (atom->torque_flag && atom->omega_flag) {
    double **t = atom->torque, **w = atom->omega;
    // 2D disks turn about z only; in 3D all three components are damped
    const int k0 = dim == 2 ? 2 : 0;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      for (int k = k0; k < 3; k++) {
        const double td = damp(t[i][k], w[i][k], alpha_moment);
        power += (td - t[i][k]) * w[i][k];
        t[i][k] = td;
      }
    }
  }
  dissipated = power;
}

double FixDampingLocal::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&dissipated, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return -all;
}
