#include "fix_pipedomain_polygon_state.h"

#include "error.h"
#include "utils.h"

using namespace LAMMPS_NS;

namespace {
int slots_or_fail(LAMMPS *lmp, int narg, char **arg)
{
  if (narg != 4) lmp->error->all(FLERR, "Illegal fix PIPEDOMAIN/POLYGON/STATE command (internal fix)");
  const int n = utils::inumeric(FLERR, arg[3], false, lmp);
  if (n < 1) lmp->error->all(FLERR, "Fix PIPEDOMAIN/POLYGON/STATE needs at least one slot");
  return n;
}
}    // namespace

FixPipedomainPolygonState::FixPipedomainPolygonState(LAMMPS *lmp, int narg, char **arg) :
    PerAtomRecordFix(lmp, narg, arg, slots_or_fail(lmp, narg, arg) * NFIELD, "Pipe-domain face records"),
    nslot(width() / NFIELD)
{
}
