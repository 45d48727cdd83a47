/* FIX_PIPEDOMAIN: the LAMMPS calls whose names differ between the library of Debian 12
   (20220106) and LAMMPS 2025, chosen at configure time (CMake defines
   PIPEDOMAIN_LAMMPS_2025 when it builds the plugin against a newer LAMMPS). Every other call
   of the package is the same in both. */

#ifndef LMP_PIPEDOMAIN_LAMMPS_COMPAT_H
#define LMP_PIPEDOMAIN_LAMMPS_COMPAT_H

#include "comm.h"
#include "domain.h"
#include "region.h"
#include "utils.h"
#ifdef PIPEDOMAIN_LAMMPS_2025
#include "platform.h"
#endif

#include <string>

namespace LAMMPS_NS {
namespace compat {

  // forward communication of a fix's per-atom data (owners -> ghosts)
  inline void forward_comm(Comm *comm, Fix *fix)
  {
#ifdef PIPEDOMAIN_LAMMPS_2025
    comm->forward_comm(fix);
#else
    comm->forward_comm_fix(fix);
#endif
  }

  // reverse communication (ghosts -> owners)
  inline void reverse_comm(Comm *comm, Fix *fix)
  {
#ifdef PIPEDOMAIN_LAMMPS_2025
    comm->reverse_comm(fix);
#else
    comm->reverse_comm_fix(fix);
#endif
  }

  // file name helpers (moved from utils to platform)
  inline std::string path_basename(const std::string &path)
  {
#ifdef PIPEDOMAIN_LAMMPS_2025
    return platform::path_basename(path);
#else
    return utils::path_basename(path);
#endif
  }

  inline std::string path_join(const std::string &a, const std::string &b)
  {
#ifdef PIPEDOMAIN_LAMMPS_2025
    return platform::path_join(a, b);
#else
    return utils::path_join(a, b);
#endif
  }

  // the region of that ID, or null
  inline Region *find_region(Domain *domain, const std::string &id)
  {
#ifdef PIPEDOMAIN_LAMMPS_2025
    return domain->get_region_by_id(id);
#else
    const int i = domain->find_region(id);
    return i < 0 ? nullptr : domain->regions[i];
#endif
  }

} // namespace compat
} // namespace LAMMPS_NS

#endif
