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

double rotation_angle(double sine, double cosine)
{
  // |x| <= 2^-10: the series' first omitted term, x^7 / 7, is below 2^-60 |x|
  if (cosine > 0.0 && std::fabs(sine) <= 0x1p-10 * cosine) {
    const double x = sine / cosine, x2 = x * x;
    return x - x * x2 * (1.0 / 3.0 - 0.2 * x2);
  }
  return std::atan2(sine, cosine);
}

double advance_state(ParallelBondState &s, double dx, double dy, double dtheta_i, double dtheta_j)
{
  const double d = std::sqrt(dx * dx + dy * dy);
  const double nx = dx / d, ny = dy / d;
  // signed rotation of the bond direction since the last evaluation
  const double dphi = rotation_angle(s.nx * ny - s.ny * nx, s.nx * nx + s.ny * ny);
  s.alpha_i += dtheta_i - dphi;
  s.alpha_j += dtheta_j - dphi;
  s.nx = nx;
  s.ny = ny;
  return d;
}

double shear_strength(const ParallelBondType &t, double sigma_n)
{
  return t.params.cohesion - sigma_n * t.tan_friction;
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

namespace {
  // the law along the unit direction (nx, ny) at length d
  ParallelBondResult evaluate_along(const ParallelBondType &t, const BondConstants &c,
                                    const ParallelBondState &s, double d, double nx, double ny,
                                    unsigned outputs)
  {
    const ParallelBondParams &p = t.params;
    const double tx = -ny, ty = nx;
    const double ds = -(c.li * s.alpha_i + c.lj * s.alpha_j);
    const double rot = s.alpha_j - s.alpha_i;

    ParallelBondResult r;
    r.fn = c.kn_a * (d - s.d0);
    r.fs = -c.ks_a * ds;
    r.moment = -c.kn_i * rot;

    // dU/dphi = ks A ds d0 and dphi/dx_j = t / d: the shear force on the centres carries d0/d
    const double ft = r.fs * s.d0 / d;
    r.fx = -r.fn * nx + ft * tx;
    r.fy = -r.fn * ny + ft * ty;
    r.torque_i = -r.fs * c.li - r.moment;
    r.torque_j = -r.fs * c.lj + r.moment;

    if (outputs & ENERGY)
      r.energy = 0.5 * (r.fn * r.fn / c.kn_a + r.fs * r.fs / c.ks_a + r.moment * r.moment / c.kn_i);

    const double sigma_n = r.fn * c.inv_area;
    r.sigma = sigma_n + p.moment_factor * std::fabs(r.moment) * c.bending;
    r.tau = std::fabs(r.fs) * c.inv_area;
    r.shear_strength = shear_strength(t, sigma_n);
    if (outputs & STRENGTH_RATIO) {
      // With a large friction angle tension can drive tau_c to zero or below (doc/theory.md
      // section 3.2); the ratio then stays finite, >= 1, and grows with the excess tension.
      const double shear_ratio = r.shear_strength > 0.0 ? r.tau / r.shear_strength
                                                        : 1.0 - r.shear_strength / p.cohesion;
      r.strength_ratio = std::max(r.sigma / p.tensile_strength, shear_ratio);
    }
    // PFC's order: tension first, then Mohr-Coulomb shear
    if (r.sigma >= p.tensile_strength)
      r.failure = BondFailure::tensile;
    else if (r.tau >= r.shear_strength)
      r.failure = BondFailure::shear;
    return r;
  }
} // namespace

ParallelBondResult evaluate_bond(const ParallelBondType &t, double r1, double r2,
                                 const ParallelBondState &s, double dx, double dy)
{
  const double d = std::sqrt(dx * dx + dy * dy);
  return evaluate_along(t, bond_constants(t.params, r1, r2, s.d0), s, d, dx / d, dy / d,
                        ALL_OUTPUTS);
}

ParallelBondResult evaluate_bond_at(const ParallelBondType &t, const BondConstants &c,
                                    const ParallelBondState &s, double d, unsigned outputs)
{
  return evaluate_along(t, c, s, d, s.nx, s.ny, outputs);
}

} // namespace pipedomain
