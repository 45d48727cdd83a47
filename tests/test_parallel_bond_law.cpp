// Parallel bond law against closed-form values: failure thresholds, rigid motion,
// forces as the exact gradient of the stored energy.
#include "parallel_bond_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pipedomain;

namespace {
ParallelBondParams rock(double phi = 80.0)
{
  ParallelBondParams p;
  p.modulus = 20e9;
  p.stiffness_ratio = 2.5;
  p.radius_factor = 1.0;
  p.moment_factor = 1.0;
  p.tensile_strength = 0.2e9;
  p.cohesion = 0.1e9;
  p.friction_angle = phi;
  return p;
}
constexpr double R1 = 0.0125, R2 = 0.01;
} // namespace

TEST(ParallelBondLaw, SectionFromRadii)
{
  const BondSection b = bond_section(rock(), R1, R2);
  EXPECT_DOUBLE_EQ(b.radius, R2);
  EXPECT_DOUBLE_EQ(b.area, 2 * R2);
  EXPECT_DOUBLE_EQ(b.inertia, 2.0 / 3.0 * R2 * R2 * R2);
  EXPECT_DOUBLE_EQ(b.kn, 20e9 / (R1 + R2));
  EXPECT_DOUBLE_EQ(b.ks, b.kn / 2.5);
}

TEST(ParallelBondLaw, TensileFailureAtStrengthTimesArea)
{
  const ParallelBondParams p = rock(0.0); // phi = 0 keeps Mohr-Coulomb out of the way
  const BondSection b = bond_section(p, R1, R2);
  const double d0 = R1 + R2, dc = p.tensile_strength / b.kn;
  for (double f : {1.0 - 1e-6, 1.0 + 1e-6}) {
    ParallelBondState s = initial_state(d0, 0.0);
    advance_state(s, d0 + f * dc, 0.0, 0.0, 0.0);
    const ParallelBondResult r = evaluate_bond(p, R1, R2, s, d0 + f * dc, 0.0);
    EXPECT_NEAR(r.fn / (p.tensile_strength * b.area), f, 1e-9);
    EXPECT_EQ(r.failure, f < 1 ? BondFailure::none : BondFailure::tensile);
  }
}

TEST(ParallelBondLaw, PaperParametersFailInShearUnderTension)
{
  // doc/theory.md 3.2: c = 0.1 GPa, phi = 80 deg -> tau_c = 0 at 17.6 MPa of tension
  const ParallelBondParams p = rock(80.0);
  const BondSection b = bond_section(p, R1, R2);
  const double sigma0 = p.cohesion / std::tan(80.0 * M_PI / 180.0);
  EXPECT_NEAR(sigma0, 17.63e6, 0.01e6);
  const double d0 = R1 + R2;
  for (double f : {0.999, 1.001}) {
    const double d = d0 + f * sigma0 / b.kn;
    ParallelBondState s = initial_state(d0, 0.0);
    advance_state(s, d, 0.0, 0.0, 0.0);
    EXPECT_EQ(evaluate_bond(p, R1, R2, s, d, 0.0).failure,
              f < 1 ? BondFailure::none : BondFailure::shear);
  }
}

TEST(ParallelBondLaw, ShearFailureFollowsMohrCoulomb)
{
  const ParallelBondParams p = rock(30.0);
  const BondSection b = bond_section(p, R1, R2);
  const double d0 = R1 + R2;
  for (double sigma_n : {0.0, -20e6, -80e6, 5e6}) { // tension positive
    const double tau_c = p.cohesion - sigma_n * std::tan(30.0 * M_PI / 180.0);
    const double d = d0 + sigma_n / b.kn;
    for (double f : {1.0 - 1e-6, 1.0 + 1e-6}) {
      // equal end rotations relative to the bond: pure shear, no moment
      ParallelBondState s = initial_state(d0, 0.0);
      advance_state(s, d, 0.0, 0.0, 0.0);
      const double a = -f * tau_c / (b.ks * d0);
      s.alpha_i = s.alpha_j = a;
      const ParallelBondResult r = evaluate_bond(p, R1, R2, s, d, 0.0);
      EXPECT_NEAR(r.moment, 0.0, 1e-9 * std::fabs(r.fs) * d0);
      EXPECT_NEAR(r.tau / tau_c, f, 1e-9);
      EXPECT_NEAR(r.fn / b.area, sigma_n, 1e-6 * p.cohesion);
      EXPECT_EQ(r.failure, f < 1 ? BondFailure::none : BondFailure::shear) << sigma_n;
    }
  }
}

TEST(ParallelBondLaw, BendingFailureWhenMomentStressReachesStrength)
{
  const ParallelBondParams p = rock(0.0);
  const BondSection b = bond_section(p, R1, R2);
  const double d0 = R1 + R2;
  const double m_c = p.tensile_strength * b.inertia / (p.moment_factor * b.radius);
  for (double f : {1.0 - 1e-6, 1.0 + 1e-6}) {
    ParallelBondState s = initial_state(d0, 0.0);
    // opposite rotations with l_i alpha_i + l_j alpha_j = 0: pure bending, no shear
    const double li = R1, lj = R2, rot = f * m_c / (b.kn * b.inertia);
    s.alpha_j = rot * li / (li + lj);
    s.alpha_i = -rot * lj / (li + lj);
    const ParallelBondResult r = evaluate_bond(p, R1, R2, s, d0, 0.0);
    EXPECT_NEAR(r.fs, 0.0, 1e-9 * std::fabs(r.moment) / d0);
    EXPECT_NEAR(std::fabs(r.moment) / m_c, f, 1e-9);
    EXPECT_EQ(r.failure, f < 1 ? BondFailure::none : BondFailure::tensile);
  }
}

TEST(ParallelBondLaw, RigidMotionProducesNoForce)
{
  const ParallelBondParams p = rock();
  const double d0 = R1 + R2 + 1e-4; // a gap: lever arms must still cancel exactly
  ParallelBondState s = initial_state(d0, 0.0);
  const double step = 0.01; // rad per step, 400 steps > a half turn
  for (int k = 1; k <= 400; ++k) {
    const double th = k * step;
    advance_state(s, d0 * std::cos(th), d0 * std::sin(th), step, step);
    const ParallelBondResult r = evaluate_bond(p, R1, R2, s, d0 * std::cos(th), d0 * std::sin(th));
    const double scale = bond_section(p, R1, R2).kn * 2 * R2 * 1e-12 * d0; // 1e-12 strain
    ASSERT_LT(std::hypot(r.fx, r.fy), scale) << k;
    ASSERT_LT(std::fabs(r.torque_i) + std::fabs(r.torque_j), scale * d0) << k;
  }
}

TEST(ParallelBondLaw, ForcesAreTheGradientOfTheEnergy)
{
  const ParallelBondParams p = rock();
  const double d0 = R1 + R2;
  ParallelBondState base = initial_state(d0, 0.0);
  // a generic deformed state: stretched, turned and with rotated ends
  const double x = d0 * (1 + 2e-4), y = 3e-5;
  advance_state(base, x, y, 4e-4, -1e-4);
  const ParallelBondResult r = evaluate_bond(p, R1, R2, base, x, y);
  auto energy = [&](double xx, double yy, double dti, double dtj) {
    ParallelBondState s = base;
    advance_state(s, xx, yy, dti, dtj);
    return evaluate_bond(p, R1, R2, s, xx, yy).energy;
  };
  const double h = 1e-9, ha = 1e-9;
  const double fx = -(energy(x + h, y, 0, 0) - energy(x - h, y, 0, 0)) / (2 * h);
  const double fy = -(energy(x, y + h, 0, 0) - energy(x, y - h, 0, 0)) / (2 * h);
  const double ti = -(energy(x, y, ha, 0) - energy(x, y, -ha, 0)) / (2 * ha);
  const double tj = -(energy(x, y, 0, ha) - energy(x, y, 0, -ha)) / (2 * ha);
  const double fscale = std::hypot(r.fx, r.fy);
  EXPECT_NEAR(r.fx, fx, 1e-5 * fscale);
  EXPECT_NEAR(r.fy, fy, 1e-5 * fscale);
  EXPECT_NEAR(r.torque_i, ti, 1e-5 * fscale * d0);
  EXPECT_NEAR(r.torque_j, tj, 1e-5 * fscale * d0);
  // torques and forces balance: no net angular momentum is produced
  EXPECT_NEAR(x * r.fy - y * r.fx + r.torque_i + r.torque_j, 0.0, 1e-9 * fscale * d0);
}

// The time-stepping path keeps each bond's constants and asks only for the outputs it needs:
// what it gets must be evaluate_bond's numbers to the bit, over stretched, compressed, turned
// and bent bonds of mixed radii, intact and failing.
TEST(ParallelBondLaw, KeptConstantsGiveTheFullEvaluationsNumbers)
{
  const ParallelBondType t(rock(30.0));
  unsigned seed = 12345;
  auto uniform = [&seed](double lo, double hi) {
    seed = seed * 1103515245u + 12345u;
    return lo + (hi - lo) * ((seed >> 8) & 0xffffff) / double(0x1000000);
  };
  int failing = 0;
  for (int k = 0; k < 2000; ++k) {
    const double r1 = uniform(0.008, 0.016), r2 = uniform(0.008, 0.016);
    const double th0 = uniform(-3.1, 3.1), d0 = (r1 + r2) * uniform(0.98, 1.02);
    ParallelBondState s = initial_state(d0 * std::cos(th0), d0 * std::sin(th0));
    const double strain = uniform(-0.01, 0.01), th = th0 + uniform(-1e-3, 1e-3);
    const double dx = d0 * (1 + strain) * std::cos(th), dy = d0 * (1 + strain) * std::sin(th);
    const double d = advance_state(s, dx, dy, uniform(-1e-3, 1e-3), uniform(-1e-3, 1e-3));
    const ParallelBondResult full = evaluate_bond(t, r1, r2, s, dx, dy);
    const BondConstants c = bond_constants(t.params, r1, r2, s.d0);
    for (unsigned outputs : {unsigned(FORCES), unsigned(ENERGY), unsigned(ALL_OUTPUTS)}) {
      const ParallelBondResult kept = evaluate_bond_at(t, c, s, d, outputs);
      ASSERT_EQ(kept.fn, full.fn) << k;
      ASSERT_EQ(kept.fs, full.fs) << k;
      ASSERT_EQ(kept.moment, full.moment) << k;
      ASSERT_EQ(kept.fx, full.fx) << k;
      ASSERT_EQ(kept.fy, full.fy) << k;
      ASSERT_EQ(kept.torque_i, full.torque_i) << k;
      ASSERT_EQ(kept.torque_j, full.torque_j) << k;
      ASSERT_EQ(kept.sigma, full.sigma) << k;
      ASSERT_EQ(kept.tau, full.tau) << k;
      ASSERT_EQ(kept.failure, full.failure) << k;
      ASSERT_EQ(kept.energy, (outputs & ENERGY) ? full.energy : 0.0) << k;
      ASSERT_EQ(kept.strength_ratio, (outputs & STRENGTH_RATIO) ? full.strength_ratio : 0.0) << k;
    }
    failing += full.failure != BondFailure::none;
  }
  EXPECT_GT(failing, 100); // both branches met
  EXPECT_LT(failing, 1900);
}

TEST(ParallelBondLaw, ValidateNamesTheProblem)
{
  ParallelBondParams p = rock();
  EXPECT_TRUE(p.validate().empty());
  p.modulus = -1;
  EXPECT_NE(p.validate().find("modulus"), std::string::npos);
  p = rock();
  p.tensile_strength = 0;
  EXPECT_NE(p.validate().find("tensile"), std::string::npos);
  p = rock();
  p.friction_angle = 95;
  EXPECT_NE(p.validate().find("friction"), std::string::npos);
}

// The bond's rotation per step by atan's series (rotation_angle) against atan2 of the same
// sine and cosine: rotations from 1e-14 to 1e-3 rad about random directions, both signs,
// within one unit in the last place; atan2 itself beyond the series' range; odd; zero at
// zero (a bond re-evaluated where it is stays where it is).
TEST(ParallelBondLaw, RotationAngleIsAtan2WithinOneUlp)
{
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), decade(-14.0, -3.0);
  int differ = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double angle = std::copysign(std::pow(10.0, decade(gen)), unit(gen));
    const double theta = M_PI * unit(gen);
    const double ax = std::cos(theta), ay = std::sin(theta);
    const double bx = std::cos(theta + angle), by = std::sin(theta + angle);
    const double sine = ax * by - ay * bx, cosine = ax * bx + ay * by;
    const double fast = rotation_angle(sine, cosine), ref = std::atan2(sine, cosine);
    const double ulp = std::nextafter(std::fabs(ref), INFINITY) - std::fabs(ref);
    ASSERT_LE(std::fabs(fast - ref), ulp) << "sine " << sine << " cosine " << cosine;
    EXPECT_EQ(rotation_angle(-sine, cosine), -fast);
    differ += fast != ref;
  }
  RecordProperty("differ_by_one_ulp", differ);
  for (double a : {2e-3, 0.1, 1.0, 3.0, -2.5})
    EXPECT_EQ(rotation_angle(std::sin(a), std::cos(a)), std::atan2(std::sin(a), std::cos(a)));
  EXPECT_EQ(rotation_angle(0.0, 1.0), 0.0);
  EXPECT_EQ(rotation_angle(1e-5, -1.0), std::atan2(1e-5, -1.0)); // turned back: atan2
}
