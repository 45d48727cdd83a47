/* FIX_PIPEDOMAIN core: the linear parallel bond of Potyondy & Cundall (2004) in 2D.
   Plain C++, no LAMMPS: bond_style parallel moves data in and out of these functions.

   Kinematics. The state of a bond is its reference length d0, the bond direction at the
   last evaluation, and for each end k the accumulated angle alpha_k = integral(omega_k dt)
   minus the rotation of the bond direction. Bond-direction changes are measured from
   positions, disk rotations from omega*dt, so the state is exact under rigid motion and
   under remaps that move atoms without velocity (change_box, fix deform).

   Forces are the exact gradient of
     U = kn A (d - d0)^2 / 2 + ks A ds^2 / 2 + kn I (alpha_j - alpha_i)^2 / 2,
     ds = -(l_i alpha_i + l_j alpha_j),  l_k = R_k + (d0 - R_i - R_j) / 2,
   so an undamped bonded pair conserves energy (to the integrator's order) and angular
   momentum exactly. Tension is positive. */

#ifndef PIPEDOMAIN_PARALLEL_BOND_LAW_H
#define PIPEDOMAIN_PARALLEL_BOND_LAW_H

#include <algorithm>
#include <cmath>
#include <string>

namespace pipedomain {

// Strength and stiffness of one bond type (paper: rock, fault, liner).
struct ParallelBondParams {
  double modulus = 0.0;          // bond Young's modulus E_b (Pa)
  double stiffness_ratio = 0.0;  // kappa = kn / ks
  double radius_factor = 1.0;    // lambda_b: Rb = lambda_b min(R1, R2)
  double moment_factor = 1.0;    // beta, share of the moment in the tensile stress
  double tensile_strength = 0.0; // sigma_c (Pa)
  double cohesion = 0.0;         // c (Pa)
  double friction_angle = 0.0;   // phi (degrees)

  // Empty when the set is usable, else what is wrong with it.
  std::string validate() const;
};

// A parameter set with what every evaluation derives from it computed once (the tangent of
// the friction angle is a per-bond-per-step cost otherwise). Implicit from the parameters.
struct ParallelBondType {
  ParallelBondType(const ParallelBondParams &p);
  ParallelBondParams params;
  double tan_friction;
};

// Cross-section of a bond between disks of radii r1, r2 (unit thickness).
struct BondSection {
  double radius = 0.0;  // Rb
  double area = 0.0;    // A = 2 Rb
  double inertia = 0.0; // I = 2/3 Rb^3
  double kn = 0.0;      // normal stiffness per area, E_b / (R1 + R2)
  double ks = 0.0;      // shear stiffness per area, kn / kappa
};
BondSection bond_section(const ParallelBondParams &p, double r1, double r2);

// Evolving state of one bond; all zero means "not yet initialised".
struct ParallelBondState {
  double d0 = 0.0; // reference length (distance of centres when bonded)
  double nx = 0.0; // unit bond direction (i -> j) at the last evaluation
  double ny = 0.0;
  double alpha_i = 0.0; // accumulated rotation of end i relative to the bond
  double alpha_j = 0.0;
};

// Start a bond stress-free in the current geometry; dx, dy = x_j - x_i.
ParallelBondState initial_state(double dx, double dy);

// The angle atan2(sine, cosine) of a rotation given by its sine and cosine (any common
// scale). A bond turns by far less than 1e-3 rad per step: there it is atan's series to x^5,
// x = sine / cosine, within one unit in the last place of atan2 and about ten times cheaper;
// atan2 itself beyond.
inline double rotation_angle(double sine, double cosine);

// Bring the state to the current geometry. dtheta_k = omega_k dt of this step (zero when
// re-evaluating without motion, e.g. in LAMMPS's setup). Idempotent in positions. Returns
// the bond's length; the state then holds its direction.
inline double advance_state(ParallelBondState &s, double dx, double dy, double dtheta_i,
                            double dtheta_j);

// What the law takes from a bond's radii and reference length: fixed while the bond lives,
// so a caller that evaluates the bond every step can keep it (bond_style parallel does, per
// bond-list entry) instead of deriving it, with four divisions, on every call. The same
// expressions as evaluate_bond's: results are equal to the bit.
struct BondConstants {
  double li = 0.0, lj = 0.0;                 // lever arms l_i, l_j
  double kn_a = 0.0, ks_a = 0.0, kn_i = 0.0; // kn A, ks A, kn I
  // the section's 1 / A and R / I: stresses by products, no division per bond and step
  double inv_area = 0.0, bending = 0.0;
};
BondConstants bond_constants(const ParallelBondParams &p, double r1, double r2, double d0);

enum class BondFailure { none = 0, tensile = 1, shear = 2 };

// The outputs beyond forces and failure, each a few divisions per bond: the time-stepping
// loop asks for the energy only when LAMMPS tallies it, and never for the strength ratio.
enum BondOutputs : unsigned { FORCES = 0, ENERGY = 1, STRENGTH_RATIO = 2, ALL_OUTPUTS = 3 };

struct ParallelBondResult {
  double fn = 0.0;     // normal force, tension positive (N per unit thickness)
  double fs = 0.0;     // shear force on end j along t = z x n
  double moment = 0.0; // bending moment on end j
  double fx = 0.0;     // force on end j (end i gets the opposite)
  double fy = 0.0;
  double torque_i = 0.0; // z torques on the two ends
  double torque_j = 0.0;
  double energy = 0.0;         // stored elastic energy (if asked for: BondOutputs)
  double sigma = 0.0;          // max tensile stress Fn/A + beta |M| Rb / I
  double tau = 0.0;            // shear stress |Fs| / A
  double shear_strength = 0.0; // Mohr-Coulomb c - (Fn/A) tan(phi), may be <= 0
  double strength_ratio = 0.0; // max(sigma/sigma_c, tau/tau_c), >= 1 at failure (if asked)
  BondFailure failure = BondFailure::none;
};

// Forces, failure state and every output for a state already advanced to the geometry
// dx, dy.
ParallelBondResult evaluate_bond(const ParallelBondType &t, double r1, double r2,
                                 const ParallelBondState &s, double dx, double dy);

// The same for a state that holds the current direction (after initial_state or
// advance_state), at the length d they give (s.d0 of a fresh state): no second square root;
// the bond's constants given (bond_constants of its radii and s.d0), and only the outputs
// asked for. What it computes is equal to evaluate_bond's to the bit.
inline ParallelBondResult evaluate_bond_at(const ParallelBondType &t, const BondConstants &c,
                                           const ParallelBondState &s, double d, unsigned outputs);

// Mohr-Coulomb shear strength c - sigma_n tan(phi), sigma_n = Fn / A (tension positive).
// evaluate_bond applies PFC's rule: tensile failure if sigma >= sigma_c, otherwise shear
// failure if tau >= this strength.
inline double shear_strength(const ParallelBondType &t, double sigma_n);

// ---- definitions of the functions bond_style parallel calls for every bond and step: inline,
// since that loop is in another translation unit (as calls they cost a sixth of the bond
// style's time, doc/speed.md); the expressions are the same either way ----

inline double rotation_angle(double sine, double cosine)
{
  // |x| <= 2^-10: the series' first omitted term, x^7 / 7, is below 2^-60 |x|
  if (cosine > 0.0 && std::fabs(sine) <= 0x1p-10 * cosine) {
    const double x = sine / cosine, x2 = x * x;
    return x - x * x2 * (1.0 / 3.0 - 0.2 * x2);
  }
  return std::atan2(sine, cosine);
}

inline double advance_state(ParallelBondState &s, double dx, double dy, double dtheta_i,
                            double dtheta_j)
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

inline double shear_strength(const ParallelBondType &t, double sigma_n)
{
  return t.params.cohesion - sigma_n * t.tan_friction;
}

namespace detail {
  // the law along the unit direction (nx, ny) at length d
  inline ParallelBondResult evaluate_along(const ParallelBondType &t, const BondConstants &c,
                                           const ParallelBondState &s, double d, double nx,
                                           double ny, unsigned outputs)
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
} // namespace detail

inline ParallelBondResult evaluate_bond_at(const ParallelBondType &t, const BondConstants &c,
                                           const ParallelBondState &s, double d, unsigned outputs)
{
  return detail::evaluate_along(t, c, s, d, s.nx, s.ny, outputs);
}

} // namespace pipedomain

#endif
