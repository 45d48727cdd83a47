/* FIX_PIPEDOMAIN core: the fluid force of a domain on one of its particles (Eq. 1).

   F = P s n: s is the segment between the particle's two contact points on the domain,
   n its normal pointing from the domain into the particle. Contact points sit on the
   centre lines at R_i / (R_i + R_j) of the way, i.e. at the contact for touching disks.
   Around a particle enclosed by domains at one pressure the segments close a polygon, so
   the net force is zero to round-off. */

#ifndef PIPEDOMAIN_FLUID_FORCE_H
#define PIPEDOMAIN_FLUID_FORCE_H

#include <cstring>

namespace pipedomain {

// A position or force (x, y) in one register (the vector extension of GCC and Clang). Each
// operation acts on both components as the scalar one does, so the results are the same
// doubles in half the instructions (the force pass runs this once per domain corner).
typedef double Vec2 __attribute__((vector_size(2 * sizeof(double))));

inline Vec2 load_xy(const double *p)
{
  Vec2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store_xy(double *p, Vec2 v)
{
  std::memcpy(p, &v, sizeof v);
}

inline void add_xy(double *p, Vec2 v)
{
  store_xy(p, load_xy(p) + v);
}

// Particle u (position xu) between w (previous vertex of the counter-clockwise domain cycle)
// and v (next vertex), with the contact-point fractions tw = ru/(ru + rw), tv = ru/(ru + rv)
// (they depend on the radii only, so a caller can keep them): the force of pressure p.
inline Vec2 corner_force_xy(double p, Vec2 xw, Vec2 xu, Vec2 xv, double tw, double tv)
{
  const Vec2 cw = xu + tw * (xw - xu), cv = xu + tv * (xv - xu);
  // the domain lies to the left of the segment c_w -> c_v, the particle to its right
  const Vec2 d = cv - cw;
  const Vec2 normal = {d[1], -d[0]};
  return p * normal;
}

// The same added to f[0], f[1], from the positions and radii of the three particles.
inline void corner_force(double p, const double *xw, double rw, const double *xu, double ru,
                         const double *xv, double rv, double *f)
{
  add_xy(f,
         corner_force_xy(p, load_xy(xw), load_xy(xu), load_xy(xv), ru / (ru + rw), ru / (ru + rv)));
}

} // namespace pipedomain

#endif
