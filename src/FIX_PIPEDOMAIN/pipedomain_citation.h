/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: the citation reminder of the package's styles (LAMMPS's citeme), for the
   paper whose model they implement. Each style that implements part of it registers it in
   its constructor; LAMMPS prints it once per run, however many styles register it.
------------------------------------------------------------------------- */

#ifndef LMP_PIPEDOMAIN_CITATION_H
#define LMP_PIPEDOMAIN_CITATION_H

#include "citeme.h"
#include "lammps.h"

namespace LAMMPS_NS {

inline void cite_pipedomain_paper(LAMMPS *lmp)
{
  static const char text[] =
      "Shi, Zhang, Chen, Wang, Frontiers in Physics (2022): the pipe-domain seepage model of the "
      "FIX_PIPEDOMAIN package\n\n"
      "@Article{Shi2022,\n"
      " author = {Chong Shi and Wenhao Zhang and Xiao Chen and Lerong Wang},\n"
      " title = {Seepage Deformation and Failure of Rock Mass Under High Water Pressure With "
      "a Discrete Element Method},\n"
      " journal = {Frontiers in Physics},\n"
      " year = 2022\n"
      "}\n\n";
  if (lmp->citeme) lmp->citeme->add(text);
}

} // namespace LAMMPS_NS

#endif
