// Seepage core: aperture law, the exact explicit solutions of doc/theory.md section 4, the
// stability bound, the fluid force of a uniform pressure, the exact steady flux through a
// hexagonal lattice, and conservation of fluid volume.
#include "contact_search.h"
#include "corners_by_atom.h"
#include "domain_network.h"
#include "face_identity.h"
#include "fluid_force.h"
#include "pipe_aperture.h"
#include "pressure_update.h"
#include "seepage_lattice.h"

#include <Eigen/Sparse>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

using namespace pipedomain;
using namespace seepage_lattice;

TEST(ApertureLaw, BranchesMeetAtTouchAndHalveAtF0)
{
  ApertureLaw law;
  law.a0 = 1e-5;
  law.f0 = 2e5;
  law.lambda = 0.1;
  EXPECT_DOUBLE_EQ(law.aperture(0.0, 0.0), 1e-5);
  EXPECT_DOUBLE_EQ(law.aperture(2e5, 0.0), 0.5e-5);
  EXPECT_DOUBLE_EQ(law.aperture(-1.0, 1e-4), 1e-5 + 1e-5);
  EXPECT_GT(law.aperture(1e-9, 0.0), law.aperture(1e9, 0.0));
  law.amax = 1.5e-5;
  EXPECT_DOUBLE_EQ(law.aperture(-1.0, 1e-3), 1.5e-5);
  EXPECT_NEAR(conductance(1e-5, 1.0 / 1.2, 0.025), 1e-15 / (12 / 1.2 * 0.025), 1e-30);
  Storage s;
  EXPECT_NEAR(s.coefficient(UpdateLaw::FLOW), 2.5667e-10, 1e-14); // doc/theory.md: 2.567e-10
}

// Two pipes' apertures at once give the doubles of one at a time, and those the doubles of
// the formula written out (Eqs. 3, 4 with the contact term): random pipes, open and
// compressed, with and without the contact term, capped ones, apertures clamped at 0, and the
// values where the minima and maxima decide by their operands' order (NaN ends, -0.0).
TEST(ApertureLaw, PipesInPairsGiveTheOnePipeDoubles)
{
  auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  auto written_out = [](const PipeLoad &p, double kn) {
    const double dist = std::sqrt(p.dx * p.dx + p.dy * p.dy);
    const double force = kn == 0.0 ? p.compression
                                   : p.compression + kn * std::max(0.0, p.length - dist);
    const double gap = dist - p.length;
    const double a = force > 0.0 ? p.law->a0 * p.law->f0 / (force + p.law->f0)
                                 : p.law->a0 + p.law->lambda * gap;
    return std::min(std::max(a, 0.0), p.law->amax);
  };
  ApertureLaw laws[3];
  laws[1].f0 = 3e5;
  laws[1].lambda = 2.0;  // a large negative gap clamps at 0
  laws[2].amax = 1.2e-5; // capped
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> end(-0.03, 0.03), len(0.02, 0.03), force(0.0, 2e6);
  std::uniform_int_distribution<int> pick(0, 9);
  const double nan = std::nan(""), special[] = {nan, -0.0, 0.0, INFINITY, -INFINITY};
  auto random_pipe = [&]() {
    PipeLoad p{end(rng), end(rng), len(rng), pick(rng) < 4 ? 0.0 : force(rng),
               &laws[pick(rng) % 3]};
    const int s = pick(rng);
    if (s == 0) p.dx = special[pick(rng) % 5];
    if (s == 1) p.compression = -0.0;
    if (s == 2) p.dx = p.dy = 0.0; // both ends at one point
    return p;
  };
  int compared = 0, clamped = 0, capped = 0, not_a_number = 0;
  for (int n = 0; n < 200000; ++n) {
    const PipeLoad p0 = random_pipe(), p1 = random_pipe();
    const double kn = n % 2 ? 0.0 : 4e9;
    double pair[2];
    pipe_aperture_pair(p0, p1, kn, pair);
    const PipeLoad *p[2] = {&p0, &p1};
    for (int i = 0; i < 2; ++i) {
      const double one = pipe_aperture(*p[i], kn);
      ASSERT_EQ(bits(pair[i]), bits(one)) << n << " lane " << i;
      ASSERT_EQ(bits(one), bits(written_out(*p[i], kn))) << n << " lane " << i;
      ++compared;
      clamped += one == 0.0;
      capped += one == p[i]->law->amax;
      not_a_number += std::isnan(one);
    }
  }
  // the cases the order of the operands decides were met
  EXPECT_GT(clamped, 1000);
  EXPECT_GT(capped, 1000);
  EXPECT_GT(not_a_number, 1000);
  EXPECT_EQ(compared, 400000);
}

TEST(PressureUpdate, SingleDomainAgainstReservoirIsExact)
{
  // one domain, total conductance C to a reservoir at Pr: P_n = Pr (1 - (1 - dt/tau)^n)
  const double V = 5e-4, S = 2.5667e-10, C = 3e-15, Pr = 1e6, tau = V * S / C;
  const std::vector<int> first = {0, 2};
  const std::vector<double> cond = {C / 3, 2 * C / 3}, po = {Pr, Pr};
  const std::vector<double> vol = {V}, sto = {S};
  DomainSet s;
  s.n = 1;
  s.first = first.data();
  s.cond = cond.data();
  s.volume = vol.data();
  s.storage = sto.data();
  EXPECT_NEAR(stable_dt(s), tau, 1e-12 * tau);
  for (double frac : {0.3, 0.98, 1.5}) {
    const double dt = frac * tau;
    double p = 0.0, q;
    for (int n = 1; n <= 200; ++n) {
      net_inflow(s, po.data(), &p, &q);
      explicit_update(s, UpdateLaw::FLOW, dt, &q, nullptr, &p);
      const double exact = Pr * (1.0 - std::pow(1.0 - frac, n));
      ASSERT_NEAR(p, exact, 1e-12 * Pr) << "dt/tau " << frac << " step " << n;
    }
  }
}

TEST(PressureUpdate, TwoClosedDomainsConserveAndDecayExactly)
{
  const double V = 4e-4, S = 2.5667e-10, C = 2e-15, dt = 0.2 * V * S / C;
  const std::vector<int> first = {0, 1, 2};
  const std::vector<double> cond = {C, C}, vol = {V, V}, sto = {S, S};
  DomainSet s;
  s.n = 2;
  s.first = first.data();
  s.cond = cond.data();
  s.volume = vol.data();
  s.storage = sto.data();
  double p[2] = {3e6, -1e6}, q[2];
  const double sum0 = p[0] + p[1], diff0 = p[0] - p[1];
  for (int n = 1; n <= 500; ++n) {
    const double po[2] = {p[1], p[0]};
    net_inflow(s, po, p, q);
    explicit_update(s, UpdateLaw::FLOW, dt, q, nullptr, p);
    ASSERT_NEAR(p[0] + p[1], sum0, 1e-15 * std::fabs(diff0) * n);
    ASSERT_NEAR(p[0] - p[1], diff0 * std::pow(1.0 - 2.0 * dt * C / (V * S), n), 1e-12 * diff0);
  }
}

TEST(PressureUpdate, ClassicLawRespondsToVolumeChange)
{
  // an undrained domain squeezed by dV: dP = -Kf dV / V (the term Eq. 8 does not have)
  const double V = 1e-3, kf = 2e9;
  const std::vector<int> first = {0, 0};
  const std::vector<double> vol = {V},
                            sto = {Storage{6e9, 0.18, kf}.coefficient(UpdateLaw::CLASSIC)};
  DomainSet s;
  s.n = 1;
  s.first = first.data();
  s.volume = vol.data();
  s.storage = sto.data();
  double p = 0.0;
  const double q = 0.0, dv = -1e-9;
  explicit_update(s, UpdateLaw::CLASSIC, 1.0, &q, &dv, &p);
  EXPECT_NEAR(p, -kf * dv / V, 1e-9);
  double p8 = 0.0;
  explicit_update(s, UpdateLaw::FLOW, 1.0, &q, &dv, &p8);
  EXPECT_EQ(p8, 0.0);
}

TEST(FluidForce, UniformPressureGivesNoNetForceOnEnclosedParticles)
{
  const double R = 0.0125, P = 1e6;
  const Lattice l = hex_columns(12, 12, R);
  const HalfEdgeGraph g(l.x, l.y, l.net.edges);
  std::vector<double> fx(l.x.size(), 0.0), fy(l.x.size(), 0.0);
  std::vector<int> in_domains(l.x.size(), 0);
  double gross = 0.0;
  for (int f = 0; f < l.net.faces.num_faces(); ++f) {
    if (l.net.face_class[f] != DOMAIN) continue;
    const int n = l.net.faces.size(f);
    for (int k = 0; k < n; ++k) {
      const int w = g.origin(l.net.faces.cycle(f)[(k + n - 1) % n]);
      const int u = g.origin(l.net.faces.cycle(f)[k]), v = g.target(l.net.faces.cycle(f)[k]);
      const double xw[2] = {l.x[w], l.y[w]}, xu[2] = {l.x[u], l.y[u]}, xv[2] = {l.x[v], l.y[v]};
      double ff[2] = {0, 0};
      corner_force(P, xw, R, xu, R, xv, R, ff);
      fx[u] += ff[0];
      fy[u] += ff[1];
      gross = std::max(gross, std::hypot(ff[0], ff[1]));
      ++in_domains[u];
    }
  }
  // a corner of a triangle of touching disks: segment R long, force P R pointing into u
  EXPECT_NEAR(gross, P * R, 1e-9 * P * R);
  int interior = 0;
  for (std::size_t i = 0; i < l.x.size(); ++i)
    if (in_domains[i] == 6) {
      ++interior;
      EXPECT_NEAR(fx[i], 0.0, 1e-12 * P * R);
      EXPECT_NEAR(fy[i], 0.0, 1e-12 * P * R);
    }
  EXPECT_GT(interior, 50);
}

// The corner force computed on (x, y) pairs gives the doubles of the scalar formula
// (c_w = x_u + t_w (x_w - x_u), likewise c_v; F = p (dy, -dx) of c_v - c_w), random corners.
TEST(FluidForce, PairedComponentsGiveTheScalarFormulasDoubles)
{
  auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-10.0, 10.0), frac(0.3, 0.7), pres(-1e7, 1e7);
  for (int n = 0; n < 100000; ++n) {
    const double xw[2] = {pos(rng), pos(rng)}, xu[2] = {pos(rng), pos(rng)},
                 xv[2] = {pos(rng), pos(rng)};
    const double tw = frac(rng), tv = frac(rng), p = pres(rng);
    const double cwx = xu[0] + tw * (xw[0] - xu[0]), cwy = xu[1] + tw * (xw[1] - xu[1]);
    const double cvx = xu[0] + tv * (xv[0] - xu[0]), cvy = xu[1] + tv * (xv[1] - xu[1]);
    const double fx = 0.0 + p * (cvy - cwy), fy = 0.0 - p * (cvx - cwx);
    const Vec2 f = corner_force_xy(p, load_xy(xw), load_xy(xu), load_xy(xv), tw, tv);
    double sum[2] = {0.0, 0.0};
    add_xy(sum, f);
    ASSERT_EQ(bits(sum[0]), bits(fx)) << n;
    ASSERT_EQ(bits(sum[1]), bits(fy)) << n;
  }
}

// The per-particle sums over the corners grouped by particle (the force pass of fix
// pipedomain) give the doubles that adding the corners into the particles' rows in domain
// order gives: a hex lattice with its positions jittered, random radii and pressures (some
// domains dry), one domain that visits a particle twice (a dangling vertex), and particles
// without corners.
TEST(FluidForce, CornerSumsPerParticleGiveTheDomainOrderSumsDoubles)
{
  const double R = 0.0125;
  const Lattice l = hex_columns(10, 10, R);
  const HalfEdgeGraph g(l.x, l.y, l.net.edges);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1 * R, 0.1 * R), rad(0.8 * R, 1.2 * R),
      pres(-1e6, 1e7);
  const int na = static_cast<int>(l.x.size()) + 3; // the last three have no corners
  std::vector<double> x(3 * na, 0.0), radius(na, R);
  for (int i = 0; i < na; ++i) {
    x[3 * i] = (i < na - 3 ? l.x[i] : 0.0) + jitter(rng);
    x[3 * i + 1] = (i < na - 3 ? l.y[i] : 0.0) + jitter(rng);
    radius[i] = rad(rng);
  }
  std::vector<int> first{0}, vertex;
  for (int f = 0; f < l.net.faces.num_faces(); ++f) {
    if (l.net.face_class[f] != DOMAIN) continue;
    for (int k = 0; k < l.net.faces.size(f); ++k)
      vertex.push_back(g.origin(l.net.faces.cycle(f)[k]));
    first.push_back(static_cast<int>(vertex.size()));
  }
  // a domain u, a, u, b: u is visited twice
  const int u = vertex[0], a = vertex[1], b = vertex[2];
  for (int v : {u, a, u, b}) vertex.push_back(v);
  first.push_back(static_cast<int>(vertex.size()));
  const int nd = static_cast<int>(first.size()) - 1;
  std::vector<double> p(nd), tw(vertex.size()), tv(vertex.size());
  for (double &v : p) v = pres(rng);
  // dry domains: every third, and all around the first vertex (its force sums zeros, where
  // the sign of a zero sum is what force_of_segment_sum must get right)
  for (int d = 0; d < nd; d += 3) p[d] = 0.0;
  for (int d = 0; d < nd; ++d)
    for (int k = first[d]; k < first[d + 1]; ++k)
      if (vertex[k] == vertex[0]) p[d] = 0.0;
  for (int d = 0; d < nd; ++d)
    for (int k = first[d]; k < first[d + 1]; ++k) {
      const int w = vertex[k == first[d] ? first[d + 1] - 1 : k - 1];
      const int v = vertex[k + 1 == first[d + 1] ? first[d] : k + 1];
      tw[k] = radius[vertex[k]] / (radius[vertex[k]] + radius[w]);
      tv[k] = radius[vertex[k]] / (radius[vertex[k]] + radius[v]);
    }
  // the reference: every corner added into its particle's row, domain by domain
  std::vector<double> want(4 * na, 0.0);
  for (int d = 0; d < nd; ++d)
    for (int k = first[d]; k < first[d + 1]; ++k) {
      const int w = vertex[k == first[d] ? first[d + 1] - 1 : k - 1], c = vertex[k];
      const int v = vertex[k + 1 == first[d + 1] ? first[d] : k + 1];
      want[4 * c] += p[d];
      want[4 * c + 1] += 1.0;
      add_xy(want.data() + 4 * c + 2, corner_force_xy(p[d], load_xy(&x[3 * w]), load_xy(&x[3 * c]),
                                                      load_xy(&x[3 * v]), tw[k], tv[k]));
    }
  CornersByAtom corners;
  corners.build(na, nd, first.data(), vertex.data(), tw.data(), tv.data());
  ASSERT_TRUE(corners.built_for(na));
  for (int i = 0; i < na; ++i) EXPECT_EQ(corners.first[i + 1] - corners.first[i], want[4 * i + 1]);
  EXPECT_GE(want[4 * u + 1], 3.0);       // its lattice corners and the two of the last domain
  std::vector<double> got(4 * na, -1.0); // every row must be written
  corner_sums(corners, na, x.data(), p.data(), got.data());
  EXPECT_EQ(0, std::memcmp(got.data(), want.data(), sizeof(double) * got.size()));
  for (int i = na - 3; i < na; ++i) EXPECT_EQ(got[4 * i + 1], 0.0);
}

TEST(PressureUpdate, HexLatticeSteadyFluxIsExact)
{
  // fixed pressure in the domains of the top and bottom bands, impermeable straight sides:
  // the steady field is linear and the flux per unit width is a^3 / (24 sqrt(3) mu R) dP/dz
  const double R = 0.0125, a = 1e-5, mu = 1.0 / 1.2, P0 = 1e6;
  const Lattice l = hex_columns(9, 30, R);
  Network n = pipes_of(l, a, mu, R, 1.0);
  const double ytop = *std::max_element(n.cy.begin(), n.cy.end());
  const double ybot = *std::min_element(n.cy.begin(), n.cy.end());
  const int nd = static_cast<int>(n.volume.size());
  std::vector<double> pfix(nd, 0.0);
  double hi = -1e300, lo = 1e300;
  for (int d = 0; d < nd; ++d) {
    if (n.cy[d] > ytop - 2.5 * R) n.fixed[d] = 1, pfix[d] = P0;
    if (n.cy[d] < ybot + 2.5 * R) n.fixed[d] = 1, pfix[d] = 0.0;
  }
  for (int d = 0; d < nd; ++d) {
    if (n.fixed[d] && pfix[d] == P0) lo = std::min(lo, n.cy[d]);
    if (n.fixed[d] && pfix[d] == 0.0) hi = std::max(hi, n.cy[d]);
  }
  // steady state by a direct sparse solve (Eigen), independent of the explicit update
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nd);
  for (int d = 0; d < nd; ++d) {
    if (n.fixed[d]) {
      t.emplace_back(d, d, 1.0);
      b[d] = pfix[d];
      continue;
    }
    for (int k = n.first[d]; k < n.first[d + 1]; ++k) {
      if (n.other[k] < 0) continue;
      t.emplace_back(d, d, n.cond[k]);
      t.emplace_back(d, n.other[k], -n.cond[k]);
    }
  }
  Eigen::SparseMatrix<double> A(nd, nd);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  const Eigen::VectorXd p = lu.solve(b);
  // flux through the mid-height: pipes from domains above to domains below
  const double ymid = 0.5 * (lo + hi);
  double flux = 0.0;
  for (int d = 0; d < nd; ++d)
    for (int k = n.first[d]; k < n.first[d + 1]; ++k) {
      const int o = n.other[k];
      if (o >= 0 && n.cy[d] > ymid && n.cy[o] < ymid) flux += n.cond[k] * (p[d] - p[o]);
    }
  const double width = std::sqrt(3.0) * R * 8; // between the straight side columns
  const double sigma = a * a * a / (24.0 * std::sqrt(3.0) * mu * R);
  EXPECT_NEAR(flux, sigma * P0 / (lo - hi) * width, 1e-9 * flux);
  // and the field is linear in between
  for (int d = 0; d < nd; ++d)
    if (!n.fixed[d]) { EXPECT_NEAR(p[d], P0 * (n.cy[d] - hi) / (lo - hi), 1e-6 * P0); }
}

TEST(PressureUpdate, BoundIsSharpOnTheHexLattice)
{
  const double R = 0.0125, a = 1e-5, mu = 1.0 / 1.2, S = 2.5667e-10;
  const Lattice l = hex_columns(16, 16, R);
  const Network n = pipes_of(l, a, mu, R, S);
  const DomainSet s = n.set();
  // the interior bound, V S / (3 C), is the global one (rim domains have fewer pipes)
  const double dtc = stable_dt(s);
  EXPECT_NEAR(dtc, std::sqrt(3.0) * R * R * S / (3 * conductance(a, mu, 2 * R)), 1e-12 * dtc);
  auto growth = [&](double frac) {
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> p(s.n), po, q(s.n);
    for (auto &v : p) v = u(gen);
    for (int step = 0; step < 3000; ++step) {
      n.fill_other(p, po);
      net_inflow(s, po.data(), p.data(), q.data());
      explicit_update(s, UpdateLaw::FLOW, frac * dtc, q.data(), nullptr, p.data());
    }
    double mean = 0.0, dev = 0.0;
    for (double v : p) mean += v / s.n;
    for (double v : p) dev = std::max(dev, std::fabs(v - mean));
    return dev;
  };
  EXPECT_LT(growth(0.98), 1.0);
  EXPECT_GT(growth(1.02), 1e6);
}

TEST(PressureUpdate, ClosedNetworkConservesFluidVolume)
{
  const double R = 0.0125, S = 2.5667e-10;
  const Lattice l = hex_columns(10, 14, R);
  const Network n = pipes_of(l, 1e-5, 0.8333, R, S);
  const DomainSet s = n.set();
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1e6);
  std::vector<double> p(s.n), po, q(s.n);
  for (auto &v : p) v = u(gen);
  auto volume = [&] {
    double v = 0.0;
    for (int d = 0; d < s.n; ++d) v += n.volume[d] * n.storage[d] * p[d];
    return v;
  };
  const double v0 = volume();
  double added = 0.0;
  for (int step = 0; step < 20000; ++step) {
    n.fill_other(p, po);
    net_inflow(s, po.data(), p.data(), q.data());
    added += explicit_update(s, UpdateLaw::FLOW, 0.9 * stable_dt(s), q.data(), nullptr, p.data());
  }
  EXPECT_NEAR(volume(), v0, 1e-12 * v0);
  EXPECT_NEAR(added, 0.0, 1e-12 * v0);
}
