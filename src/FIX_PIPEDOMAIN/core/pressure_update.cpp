#include "pressure_update.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pipedomain {

void net_inflow(const DomainSet &s, const double *p_other, const double *p, double *inflow)
{
  for (int d = 0; d < s.n; ++d) {
    double q = 0.0;
    for (int k = s.first[d]; k < s.first[d + 1]; ++k) q += s.cond[k] * (p_other[k] - p[d]);
    inflow[d] = q;
  }
}

double explicit_update(const DomainSet &s, UpdateLaw law, double dt, const double *inflow,
                       const double *dvolume, double *p, int *not_finite)
{
  double stored = 0.0;
  int bad = 0;
  for (int d = 0; d < s.n; ++d) {
    if (!s.fixed || !s.fixed[d]) {
      const double dp = pressure_increment(law, s.storage[d], s.volume[d], inflow[d], dt,
                                           dvolume ? dvolume[d] : 0.0);
      p[d] += dp;
      stored += s.volume[d] * s.storage[d] * dp;
    }
    bad += !std::isfinite(p[d]) || !std::isfinite(s.volume[d]);
  }
  if (not_finite) *not_finite = bad;
  return stored;
}

double stable_dt(const DomainSet &s)
{
  double dt = std::numeric_limits<double>::infinity();
  for (int d = 0; d < s.n; ++d) {
    if (s.fixed && s.fixed[d]) continue;
    double c = 0.0;
    for (int k = s.first[d]; k < s.first[d + 1]; ++k) c += s.cond[k];
    dt = std::min(dt, stable_dt(s.volume[d], s.storage[d], c));
  }
  return dt;
}

} // namespace pipedomain
