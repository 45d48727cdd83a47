/* FIX_PIPEDOMAIN core: the fluid force of a domain on one of its particles (Eq. 1).

   F = P s n: s is the segment between the particle's two contact points on the domain,
   n its normal pointing from the domain into the particle. Contact points sit on the
   centre lines at R_i / (R_i + R_j) of the way, i.e. at the contact for touching disks.
   Around a particle enclosed by domains at one pressure the segments close a polygon, so
   the net force is zero to round-off. */

#ifndef PIPEDOMAIN_FLUID_FORCE_H
#define PIPEDOMAIN_FLUID_FORCE_H

namespace pipedomain {

// Particle u (position xu, radius ru) between w (previous vertex of the counter-clockwise
// domain cycle) and v (next vertex). Adds the force of pressure p to f[0], f[1].
// The same with the contact-point fractions tw = ru/(ru + rw), tv = ru/(ru + rv) given
// (they depend on the radii only, so a caller can keep them).
inline void corner_force_at(double p, const double *xw, const double *xu, const double *xv,
                            double tw, double tv, double *f)
{
  const double cwx = xu[0] + tw * (xw[0] - xu[0]), cwy = xu[1] + tw * (xw[1] - xu[1]);
  const double cvx = xu[0] + tv * (xv[0] - xu[0]), cvy = xu[1] + tv * (xv[1] - xu[1]);
  // the domain lies to the left of the segment c_w -> c_v, the particle to its right
  const double dx = cvx - cwx, dy = cvy - cwy;
  f[0] += p * dy;
  f[1] -= p * dx;
}

inline void corner_force(double p, const double *xw, double rw, const double *xu, double ru,
                         const double *xv, double rv, double *f)
{
  corner_force_at(p, xw, xu, xv, ru / (ru + rw), ru / (ru + rv), f);
}

} // namespace pipedomain

#endif
