/* FIX_PIPEDOMAIN core: asking the memory for data a loop will need a few iterations later.

   The bond loop walks LAMMPS's bond list and reads each bond's state record at scattered
   addresses (per-atom rows sized for every slot); a prefetch lets that cache miss overlap
   the work of the iterations in between. It changes no value. (Tried on the fluid's passes
   over the domain sides, whose positions mostly stay in cache: no measurable gain.) */

#ifndef PIPEDOMAIN_PREFETCH_H
#define PIPEDOMAIN_PREFETCH_H

namespace pipedomain {

// how many iterations ahead to prefetch (16 measured better than 8: doc/speed.md)
constexpr int PREFETCH_AHEAD = 16;

inline void prefetch_write(const void *p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p, 1);
#else
  (void)p;
#endif
}

} // namespace pipedomain

#endif
