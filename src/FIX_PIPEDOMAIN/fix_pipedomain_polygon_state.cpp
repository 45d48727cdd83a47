#include "fix_pipedomain_polygon_state.h"

using namespace LAMMPS_NS;

FixPipedomainPolygonState::FixPipedomainPolygonState(LAMMPS *lmp, int narg, char **arg) :
    PerAtomRecordFix(lmp, narg, arg, slots_argument(lmp, narg, arg), NFIELD,
                     "Pipe-domain face records", "maxpipes of compute pipedomain/polygon"),
    nslot(width() / NFIELD)
{
}
