/* FIX_PIPEDOMAIN core: one explicit pressure step of a set of domains held as flat arrays
   (CSR: the sides of domain d are first[d] .. first[d+1]-1).

   Each side is a pipe of conductance cond[k] to a face at pressure p_other[k] (another
   domain, or a void at its boundary pressure); an impermeable side has cond 0. A serial
   network gives net_inflow the pressures across from its own array; fix pipedomain measures
   its flows in one pass of its own (the pressures across from its domains, its domain halo
   and the boundary values) and shares explicit_update and stable_dt. Flows are antisymmetric
   pipe by pipe, so the update conserves fluid volume to round-off. */

#ifndef PIPEDOMAIN_PRESSURE_UPDATE_H
#define PIPEDOMAIN_PRESSURE_UPDATE_H

#include "seepage_law.h"

#include <vector>

namespace pipedomain {

struct DomainSet {
  int n = 0;
  const int *first = nullptr;
  const double *cond = nullptr;    // per side
  const double *volume = nullptr;  // per domain (m^2)
  const double *storage = nullptr; // per domain S (1/Pa)
  const char *fixed = nullptr;     // per domain: pressure prescribed, not updated
};

// Net inflow of every domain, sum_k cond_k (p_other_k - p_d).
void net_inflow(const DomainSet &s, const double *p_other, const double *p, double *inflow);

// p += increment for every domain that is not fixed; dvolume per domain (classic law only,
// may be null otherwise). Returns the fluid volume added to the domains' storage,
// sum V S dP, for the mass balance. With not_finite: sets it to the count of domains, fixed
// ones too, whose pressure afterwards or volume is not finite (a check the caller would
// otherwise make in a pass of its own).
double explicit_update(const DomainSet &s, UpdateLaw law, double dt, const double *inflow,
                       const double *dvolume, double *p, int *not_finite = nullptr);

// min over free domains of V S / sum cond (doc/theory.md section 2)
double stable_dt(const DomainSet &s);

} // namespace pipedomain

#endif
