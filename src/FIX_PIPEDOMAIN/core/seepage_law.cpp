#include "seepage_law.h"

#include <algorithm>
#include <limits>

namespace pipedomain {

double stable_dt(double volume, double storage, double sum_conductance)
{
  if (sum_conductance <= 0.0) return std::numeric_limits<double>::infinity();
  return volume * storage / sum_conductance;
}

} // namespace pipedomain
