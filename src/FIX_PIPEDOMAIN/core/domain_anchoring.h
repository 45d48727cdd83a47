/* FIX_PIPEDOMAIN core: which domains are connected, through pipes, to a known pressure.

   A steady solve has a unique answer only on domains that reach a prescribed pressure (a
   boundary void or a fixed domain) through the network: a cluster cut off from every
   boundary (an island of particles, a pore ring sealed by impermeable voids) has no steady
   state of its own, and its rows would make the steady matrix singular. Such clusters take
   a backward-Euler step instead. Connectivity is topological (every pipe between domains
   conducts), so it changes only when the network is rebuilt. */

#ifndef PIPEDOMAIN_DOMAIN_ANCHORING_H
#define PIPEDOMAIN_DOMAIN_ANCHORING_H

#include <vector>

namespace pipedomain {

// Spread "anchored" from every anchored domain to the domains of this rank it reaches
// through sides whose other_local (the local domain across, -1 if none here) is set.
// Returns how many domains became anchored.
int spread_anchoring(int n, const int *first, const int *other_local, std::vector<char> &anchored);

} // namespace pipedomain

#endif
