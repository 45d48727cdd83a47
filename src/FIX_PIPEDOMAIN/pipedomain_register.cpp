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

namespace {
  using Create = decltype(StyleInfo::create);
  template <class T> StyleInfo bond(const char *name, const char *summary)
  {
    Create c;
    c.bond = &make_bond<T>;
    return {StyleInfo::BOND, name, summary, c};
  }
  template <class T> StyleInfo fix(const char *name, const char *summary)
  {
    Create c;
    c.fix = &make_fix<T>;
    return {StyleInfo::FIX, name, summary, c};
  }
  template <class T> StyleInfo compute(const char *name, const char *summary)
  {
    Create c;
    c.compute = &make_compute<T>;
    return {StyleInfo::COMPUTE, name, summary, c};
  }
  template <class T> StyleInfo command(const char *name, const char *summary)
  {
    Create c;
    c.command = &make_command<T>;
    return {StyleInfo::COMMAND, name, summary, c};
  }
} // namespace

const std::vector<StyleInfo> &package_styles()
{
  static const std::vector<StyleInfo> styles = {
      bond<BondParallel>("parallel", "2D linear parallel bond (Potyondy & Cundall) with breakage"),
      compute<ComputeBondParallel>("bond/parallel",
                                   "intact/broken counts and per-bond values of parallel bonds"),
      compute<ComputePipedomainPolygon>("pipedomain/polygon",
                                        "pipe-domain network: domains, voids and pipes from bonds"),
      fix<FixPipedomain>("pipedomain",
                         "seepage through the pipe network, coupled to the particles"),
      fix<FixDampingLocal>("damping/local", "PFC local damping of forces and moments"),
      command<WritePipedomain>("write_pipedomain", "write the domain network as legacy VTK"),
      command<CreateBondsContact>("create_bonds/contact",
                                  "bond touching disks, types by atom type or region"),
      // internal fixes: the network, the per-atom records, the pressure tables
      fix<FixPipedomainNetwork>("PIPEDOMAIN/NETWORK", nullptr),
      fix<FixPipedomainPolygonState>("PIPEDOMAIN/POLYGON/STATE", nullptr),
      fix<FixPipedomainPressure>("PIPEDOMAIN/PRESSURE", nullptr),
      fix<FixBondParallelState>("BOND/PARALLEL/STATE", nullptr),
  };
  return styles;
}

const char *StyleInfo::kind_name() const
{
  switch (kind) {
    case BOND:
      return "bond";
    case FIX:
      return "fix";
    case COMPUTE:
      return "compute";
    case COMMAND:
      return "command";
  }
  return "";
}

void register_styles(LAMMPS *lmp)
{
  for (const StyleInfo &s : package_styles()) {
    switch (s.kind) {
      case StyleInfo::BOND:
        (*lmp->force->bond_map)[s.name] = s.create.bond;
        break;
      case StyleInfo::FIX:
        (*lmp->modify->fix_map)[s.name] = s.create.fix;
        break;
      case StyleInfo::COMPUTE:
        (*lmp->modify->compute_map)[s.name] = s.create.compute;
        break;
      case StyleInfo::COMMAND:
        (*lmp->input->command_map)[s.name] = s.create.command;
        break;
    }
  }
}

} // namespace pipedomain
