#include "parallel_bond_law.h"

#include <algorithm>
#include <cmath>

namespace pipedomain {

std::string ParallelBondParams::validate() const
{
  // 1e400 reads as infinity: a finite value first, then its range
  const double all[7] = {modulus,          stiffness_ratio, radius_factor, moment_factor,
                         tensile_strength, cohesion,        friction_angle};
  const char *names[7] = {
      "bond modulus",     "stiffness ratio", "radius multiplier", "moment contribution factor",
      "tensile strength", "cohesion",        "friction angle"};
  for (int k = 0; k < 7; ++k)
    if (!std::isfinite(all[k])) return std::string(names[k]) + " must be a finite number";
  if (!(modulus > 0.0)) return "bond modulus must be > 0";
  if (!(stiffness_ratio > 0.0)) return "normal-to-shear stiffness ratio must be > 0";
  if (!(radius_factor > 0.0)) return "radius multiplier must be > 0";
  if (!(moment_factor >= 0.0 && moment_factor <= 1.0))
    return "moment contribution factor must be in [0, 1]";
  if (!(tensile_strength > 0.0)) return "tensile strength must be > 0";
  if (!(cohesion > 0.0)) return "cohesion must be > 0";
  if (!(friction_angle >= 0.0 && friction_angle < 90.0))
    return "friction angle must be in [0, 90) degrees";
  return {};
}

ParallelBondType::ParallelBondType(const ParallelBondParams &p) :
    params(p), tan_friction(std::tan(p.friction_angle * M_PI / 180.0))
{
}

BondSection bond_section(const ParallelBondParams &p, double r1, double r2)
{
  BondSection b;
  b.radius = p.radius_factor * std::min(r1, r2);
  b.area = 2.0 * b.radius;
  b.inertia = 2.0 / 3.0 * b.radius * b.radius * b.radius;
  b.kn = p.modulus / (r1 + r2);
  b.ks = b.kn / p.stiffness_ratio;
  return b;
}

ParallelBondState initial_state(double dx, double dy)
{
  ParallelBondState s;
  s.d0 = std::sqrt(dx * dx + dy * dy);
  s.nx = dx / s.d0;
  s.ny = dy / s.d0;
  return s;
}

BondConstants bond_constants(const ParallelBondParams &p, double r1, double r2, double d0)
{
  const BondSection b = bond_section(p, r1, r2);
  BondConstants c;
  const double gap0 = d0 - r1 - r2;
  c.li = r1 + 0.5 * gap0;
  c.lj = r2 + 0.5 * gap0;
  c.kn_a = b.kn * b.area;
  c.ks_a = b.ks * b.area;
  c.kn_i = b.kn * b.inertia;
  c.inv_area = 1.0 / b.area;
  c.bending = b.radius / b.inertia;
  return c;
}

ParallelBondResult evaluate_bond(const ParallelBondType &t, double r1, double r2,
                                 const ParallelBondState &s, double dx, double dy)
{
  const double d = std::sqrt(dx * dx + dy * dy);
  return detail::evaluate_along(t, bond_constants(t.params, r1, r2, s.d0), s, d, dx / d, dy / d,
                                ALL_OUTPUTS);
}

} // namespace pipedomain
