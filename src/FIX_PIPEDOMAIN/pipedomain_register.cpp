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

#include <type_traits>

using namespace LAMMPS_NS;

namespace pipedomain {

namespace {
  // a row of the table: the creator and the kind follow from the style's LAMMPS base class
  template <class T> StyleInfo style(const char *name, const char *summary)
  {
    decltype(StyleInfo::create) c;
    if constexpr (std::is_base_of_v<Bond, T>) {
      c.bond = [](LAMMPS *lmp) -> Bond * {
        return new T(lmp);
      };
      return {StyleInfo::BOND, name, summary, c};
    } else if constexpr (std::is_base_of_v<Fix, T>) {
      c.fix = [](LAMMPS *lmp, int narg, char **arg) -> Fix * {
        return new T(lmp, narg, arg);
      };
      return {StyleInfo::FIX, name, summary, c};
    } else if constexpr (std::is_base_of_v<Compute, T>) {
      c.compute = [](LAMMPS *lmp, int narg, char **arg) -> Compute * {
        return new T(lmp, narg, arg);
      };
      return {StyleInfo::COMPUTE, name, summary, c};
    } else {
      static_assert(std::is_base_of_v<Command, T>, "a bond, fix, compute or command style");
      c.command = [](LAMMPS *lmp) -> Command * {
        return new T(lmp);
      };
      return {StyleInfo::COMMAND, name, summary, c};
    }
  }
} // namespace

const std::vector<StyleInfo> &package_styles()
{
  static const std::vector<StyleInfo> styles = {
      style<BondParallel>("parallel", "2D linear parallel bond (Potyondy & Cundall) with breakage"),
      style<ComputeBondParallel>("bond/parallel",
                                 "intact/broken counts and per-bond values of parallel bonds"),
      style<ComputePipedomainPolygon>("pipedomain/polygon",
                                      "pipe-domain network: domains, voids and pipes from bonds"),
      style<FixPipedomain>("pipedomain",
                           "seepage through the pipe network, coupled to the particles"),
      style<FixDampingLocal>("damping/local", "PFC local damping of forces and moments"),
      style<WritePipedomain>("write_pipedomain", "write the domain network as legacy VTK"),
      style<CreateBondsContact>("create_bonds/contact",
                                "bond touching disks, types by atom type or region"),
      // internal fixes: the network, the per-atom records, the pressure tables
      style<FixPipedomainNetwork>("PIPEDOMAIN/NETWORK", nullptr),
      style<FixPipedomainPolygonState>("PIPEDOMAIN/POLYGON/STATE", nullptr),
      style<FixPipedomainPressure>("PIPEDOMAIN/PRESSURE", nullptr),
      style<FixBondParallelState>("BOND/PARALLEL/STATE", nullptr),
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
