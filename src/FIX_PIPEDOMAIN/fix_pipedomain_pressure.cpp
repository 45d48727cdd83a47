#include "fix_pipedomain_pressure.h"

#include <cstring>

using namespace LAMMPS_NS;

FixPipedomainPressure::FixPipedomainPressure(LAMMPS *lmp, int narg, char **arg) :
    PerAtomRecordFix(lmp, narg, arg, slots_argument(lmp, narg, arg), 2, "Pipe-domain pressures",
                     "maxpipes of compute pipedomain/polygon"),
    nslot(width() / 2)
{
}

void FixPipedomainPressure::clear(int i)
{
  std::memset(data[i], 0, sizeof(double) * nwidth);
}

bool FixPipedomainPressure::put(int i, std::int64_t id, double p, int &hint)
{
  double *row = data[i];
  const double key = static_cast<double>(id + 1);
  if (hint >= 0 && hint < nslot && row[2 * hint] == key) {
    row[2 * hint + 1] = p;
    return true;
  }
  for (int k = 0; k < nslot; ++k) {
    if (row[2 * k] == key || row[2 * k] == 0.0) {
      row[2 * k] = key;
      row[2 * k + 1] = p;
      hint = k;
      return true;
    }
  }
  return false;
}

bool FixPipedomainPressure::get(int i, std::int64_t id, double &p, int &hint) const
{
  const double *row = data[i];
  const double key = static_cast<double>(id + 1);
  if (hint >= 0 && hint < nslot && row[2 * hint] == key) {
    p = row[2 * hint + 1];
    return true;
  }
  for (int k = 0; k < nslot && row[2 * k] != 0.0; ++k)
    if (row[2 * k] == key) {
      p = row[2 * k + 1];
      hint = k;
      return true;
    }
  return false;
}
