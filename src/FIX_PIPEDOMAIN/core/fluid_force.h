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
// (they depend on the radii only, so a caller can keep them): the segment c_w -> c_v between
// u's two contact points on the domain. The domain lies to its left, the particle to its right.
inline Vec2 corner_segment_xy(Vec2 xw, Vec2 xu, Vec2 xv, double tw, double tv)
{
  const Vec2 cw = xu + tw * (xw - xu), cv = xu + tv * (xv - xu);
  return cv - cw;
}

// The force of pressure p on u: p times the segment's normal into the particle
inline Vec2 corner_force_xy(double p, Vec2 xw, Vec2 xu, Vec2 xv, double tw, double tv)
{
  const Vec2 d = corner_segment_xy(xw, xu, xv, tw, tv);
  const Vec2 normal = {d[1], -d[0]};
  return p * normal;
}

// The sum of several corners' forces from the sum s of their p * segment (each started from
// 0.0, in the same order): the normal is taken once. The same doubles as summing the forces:
// p (-d) is -(p d), a sum of negated terms is the negated sum (rounding to nearest is
// symmetric), and 0.0 - s gives +0.0 where s is +0.0, as the forces' sum from 0.0 does.
inline Vec2 force_of_segment_sum(Vec2 s)
{
  return Vec2{s[1], 0.0 - s[0]};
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
