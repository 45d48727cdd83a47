#include "pipedomain_register.h"

#include "bond_parallel.h"
#include "compute_bond_parallel.h"
#include "compute_pipedomain_polygon.h"
#include "create_bonds_contact.h"
#include "fix_bond_parallel_state.h"
#include "fix_damping_local.h"
#include "fix_pipedomain.h"
#include "fix_pipedomain_network.h"
#include "fix_pipedomain_polygon_state.h"
#include "fix_pipedomain_pressure.h"
#include "write_pipedomain.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

using namespace LAMMPS_NS;

namespace {
template <class T> Bond *make_bond(LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> Fix *make_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Compute *make_compute(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T> Command *make_command(LAMMPS *lmp)
{
  return new T(lmp);
}
} // namespace

namespace pipedomain {

const std::vector<StyleInfo> &package_styles()
{
  static const std::vector<StyleInfo> styles = {
      {"bond", "parallel", "2D linear parallel bond (Potyondy & Cundall) with breakage"},
      {"compute", "bond/parallel", "intact/broken counts and per-bond values of parallel bonds"},
      {"compute", "pipedomain/polygon", "pipe-domain network: domains, voids and pipes from bonds"},
      {"fix", "pipedomain", "seepage through the pipe network, coupled to the particles"},
      {"fix", "damping/local", "PFC local damping of forces and moments"},
      {"command", "write_pipedomain", "write the domain network as legacy VTK"},
      {"command", "create_bonds/contact", "bond touching disks, types by atom type or region"},
  };
  return styles;
}

void register_styles(LAMMPS *lmp)
{
  (*lmp->force->bond_map)["parallel"] = &make_bond<BondParallel>;
  (*lmp->modify->compute_map)["bond/parallel"] = &make_compute<ComputeBondParallel>;
  (*lmp->modify->compute_map)["pipedomain/polygon"] = &make_compute<ComputePipedomainPolygon>;
  (*lmp->modify->fix_map)["PIPEDOMAIN/NETWORK"] = &make_fix<FixPipedomainNetwork>;
  (*lmp->modify->fix_map)["PIPEDOMAIN/POLYGON/STATE"] = &make_fix<FixPipedomainPolygonState>;
  (*lmp->modify->fix_map)["pipedomain"] = &make_fix<FixPipedomain>;
  (*lmp->modify->fix_map)["PIPEDOMAIN/PRESSURE"] = &make_fix<FixPipedomainPressure>;
  (*lmp->modify->fix_map)["damping/local"] = &make_fix<FixDampingLocal>;
  (*lmp->modify->fix_map)["BOND/PARALLEL/STATE"] = &make_fix<FixBondParallelState>;
  (*lmp->input->command_map)["write_pipedomain"] = &make_command<WritePipedomain>;
  (*lmp->input->command_map)["create_bonds/contact"] = &make_command<CreateBondsContact>;
}

} // namespace pipedomain
