/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: fix damping/local -- PFC's local (non-viscous) damping. Each component
   of the unbalanced force and moment is reduced by alpha times its magnitude, against the
   sign of the matching velocity. Doc: doc/fix_damping_local.rst
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(damping/local,FixDampingLocal);
// clang-format on
#else

#ifndef LMP_FIX_DAMPING_LOCAL_H
#define LMP_FIX_DAMPING_LOCAL_H

#include "fix.h"

namespace LAMMPS_NS {

class FixDampingLocal : public Fix {
 public:
  FixDampingLocal(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;

 private:
  double alpha_force, alpha_moment;
  double dissipated; // power removed by the damping in the last step, all ranks
};

} // namespace LAMMPS_NS

#endif
#endif
