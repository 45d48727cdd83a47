#include "seepage_law.h"

#include <algorithm>
#include <limits>

namespace pipedomain {

double ApertureLaw::aperture(double force, double gap) const
{
  const double a = force > 0.0 ? a0 * f0 / (force + f0) : a0 + lambda * gap;
  return std::min(std::max(a, 0.0), amax);
}

double stable_dt(double volume, double storage, double sum_conductance)
{
  if (sum_conductance <= 0.0) return std::numeric_limits<double>::infinity();
  return volume * storage / sum_conductance;
}

}    // namespace pipedomain
