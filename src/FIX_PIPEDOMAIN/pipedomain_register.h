/* FIX_PIPEDOMAIN: registers the package's styles into a LAMMPS instance. Debian's LAMMPS
   has no PLUGIN package; inserting creators into the public style maps before the input is
   read works for every style kind used here. */

#ifndef PIPEDOMAIN_REGISTER_H
#define PIPEDOMAIN_REGISTER_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace pipedomain {

struct StyleInfo {
  const char *kind; // "bond", "compute", "fix", "command"
  const char *name;
  const char *summary;
};

// The styles this package adds, for -h and the docs.
const std::vector<StyleInfo> &package_styles();

void register_styles(LAMMPS_NS::LAMMPS *lmp);

} // namespace pipedomain

#endif
