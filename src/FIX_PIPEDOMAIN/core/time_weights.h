/* FIX_PIPEDOMAIN core: the time discretisation of an implicit update.

   Every implicit scheme here solves, per free domain,

     V S (a P^{n+1} - b P^n + c P^{n-1}) / dt = sum_k C_k (P_k^{n+1} - P^{n+1}) + Q

   which is the backward-Euler system of pressure_system.h with the step dt / a and the
   "old" pressure (b P^n - c P^{n-1}) / a. a - b + c = 0, so a uniform pressure stays put.
     backward Euler: a = b = 1, c = 0. First order, L-stable and monotone (an M-matrix):
                     no pressure leaves the range of the boundary values, at any step.
     BDF2 with the step ratio w = dt_n / dt_{n-1}: a = (1 + 2w)/(1 + w), b = 1 + w,
                     c = w^2/(1 + w). Second order and A-stable, zero-stable for
                     w < 1 + sqrt(2); not monotone (a step far above the explicit bound may
                     overshoot a boundary value slightly after a sudden change). */

#ifndef PIPEDOMAIN_TIME_WEIGHTS_H
#define PIPEDOMAIN_TIME_WEIGHTS_H

#include <cmath>

namespace pipedomain {

struct TimeWeights {
  double a = 1.0, b = 1.0, c = 0.0;
};

inline TimeWeights backward_euler()
{
  return TimeWeights();
}

// BDF2 for a step dt_n after a step dt_{n-1}, w = dt_n / dt_{n-1}
inline TimeWeights bdf2(double w)
{
  return {(1.0 + 2.0 * w) / (1.0 + w), 1.0 + w, w * w / (1.0 + w)};
}

// the variable-step BDF2 is zero-stable below this step ratio
inline bool bdf2_ratio_ok(double w)
{
  return w > 0.0 && w < 1.0 + std::sqrt(2.0);
}

} // namespace pipedomain

#endif
