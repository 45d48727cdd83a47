/* FIX_PIPEDOMAIN core: the local laws of the pipe-domain seepage model (paper's Eqs. 2-4,
   8-10; doc/theory.md section 1-2). 2D, unit thickness: flows in m^2/s, domain "volumes"
   in m^2, forces in N per metre. */

#ifndef PIPEDOMAIN_SEEPAGE_LAW_H
#define PIPEDOMAIN_SEEPAGE_LAW_H

#include <algorithm>
#include <limits>

namespace pipedomain {

// Eq. 3 (compression F > 0): a = a0 F0 / (F + F0); Eq. 4 (F <= 0): a = a0 + lambda (d - R1 - R2).
// Both give a0 where the particles just touch. The result is clipped to [0, amax].
struct ApertureLaw {
  double a0 = 1e-5;    // residual aperture (m)
  double f0 = 1e6;     // force that halves the aperture (N per metre of thickness)
  double lambda = 0.1; // gap multiplier
  double amax = 1e300; // optional cap (m)
  // Both laws are evaluated and the one that applies is picked by index, not by a branch:
  // compressed and open pipes interleave at random along a network, and a mispredicted
  // branch costs more than the division (fix pipedomain passes force >= 0, and f0 > 0).
  double aperture(double force, double gap) const
  {
    const double by_law[2] = {a0 + lambda * gap, a0 * f0 / (force + f0)};
    const double a = by_law[force > 0.0];
    return std::min(std::max(a, 0.0), amax);
  }
};

// Eq. 2, cubic law: q = C dP with C = a^3 / (12 mu L), L = R1 + R2.
inline double conductance(double a, double mu, double length)
{
  return a * a * a / (12.0 * mu * length);
}

// How a domain's pressure answers its net inflow Q (m^2/s) over dt.
enum class UpdateLaw {
  FLOW,           // Eq. 8:  dP = Q dt / (V S),  S = 1/Ks + n/Kf
  INCOMPRESSIBLE, // Eq. 9:  dP = Ks Q dt / V   (S = 1/Ks)
  CLASSIC         // PFC:    dP = Kf / V (Q dt - dV), dV the mechanical change of V
};

struct Storage {
  double ks = 6e9, n = 0.18, kf = 2e9;
  // storage coefficient S (1/Pa) of the law: what multiplies V dP in the volume balance
  double coefficient(UpdateLaw law) const
  {
    switch (law) {
      case UpdateLaw::FLOW:
        return 1.0 / ks + n / kf;
      case UpdateLaw::INCOMPRESSIBLE:
        return 1.0 / ks;
      case UpdateLaw::CLASSIC:
        return 1.0 / kf;
    }
    return 0.0;
  }
};

// Explicit step of one domain: new pressure from the net inflow Q and, for the classic law,
// the mechanical change dV of the domain's area over the same dt.
inline double pressure_increment(UpdateLaw law, double storage, double volume, double inflow,
                                 double dt, double dvolume)
{
  const double net = inflow * dt - (law == UpdateLaw::CLASSIC ? dvolume : 0.0);
  return net / (volume * storage);
}

// Forward Euler is monotone for dt <= V S / sum C over all the domain's pipes (boundary
// pipes included); doc/theory.md section 2. Returns +inf for a domain without pipes.
// Inline: the fluid update evaluates it for every domain.
inline double stable_dt(double volume, double storage, double sum_conductance)
{
  if (sum_conductance <= 0.0) return std::numeric_limits<double>::infinity();
  return volume * storage / sum_conductance;
}

} // namespace pipedomain

#endif
