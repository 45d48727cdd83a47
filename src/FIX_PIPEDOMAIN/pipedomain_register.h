/* FIX_PIPEDOMAIN: the table of the package's styles and their registration into a LAMMPS
   instance. */

#ifndef PIPEDOMAIN_REGISTER_H
#define PIPEDOMAIN_REGISTER_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class Bond;
class Fix;
class Compute;
class Command;
} // namespace LAMMPS_NS

namespace pipedomain {

// One row per style: what register_styles inserts, what the launcher's -h lists and what
// the LAMMPS 2025 plugin registers (pipedomain_plugin.cpp). Adding a style is one row.
struct StyleInfo {
  enum Kind { BOND, FIX, COMPUTE, COMMAND } kind;
  const char *name;
  const char *summary; // null: internal (made by another style, not listed)
  union {
    LAMMPS_NS::Bond *(*bond)(LAMMPS_NS::LAMMPS *);
    LAMMPS_NS::Fix *(*fix)(LAMMPS_NS::LAMMPS *, int, char **);
    LAMMPS_NS::Compute *(*compute)(LAMMPS_NS::LAMMPS *, int, char **);
    LAMMPS_NS::Command *(*command)(LAMMPS_NS::LAMMPS *);
  } create;
  const char *kind_name() const;
};

// The styles of the package, public and internal.
const std::vector<StyleInfo> &package_styles();

// Inserts every style into the style maps of a LAMMPS instance (Debian's LAMMPS has no
// PLUGIN package; creators put into the public maps before the input is read work for every
// style kind used here).
void register_styles(LAMMPS_NS::LAMMPS *lmp);

} // namespace pipedomain

#endif
