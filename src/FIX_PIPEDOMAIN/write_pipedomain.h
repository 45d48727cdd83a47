/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: write_pipedomain command

   write_pipedomain compute-ID file.vtk

   Writes the pipe-domain network of a compute pipedomain/polygon as legacy-VTK polydata
   (domains as polygons, voids as closed lines, fields id, class, area, vertices). Rank 0
   gathers and writes; this is output, not part of the per-step path.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(write_pipedomain,WritePipedomain);
// clang-format on
#else

#ifndef LMP_WRITE_PIPEDOMAIN_H
#define LMP_WRITE_PIPEDOMAIN_H

#include "command.h"

namespace LAMMPS_NS {

class WritePipedomain : public Command {
 public:
  WritePipedomain(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

} // namespace LAMMPS_NS

#endif
#endif
