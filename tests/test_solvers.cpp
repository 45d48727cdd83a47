// Implicit and steady pressure solves (core, no LAMMPS): backward Euler against its exact
// solutions, the hexagonal column's exact steady flux, the radial (Thiem) steady state,
// conductance contrasts to 1e6 and steps to 1e6 times the explicit bound without leaving the
// boundary values' range or losing fluid, and hypre on all ranks of this run against the
// serial Eigen solve of the same network. Run under mpirun on 1, 2 and 4 ranks.
#include "domain_anchoring.h"
#include "linear_solver.h"
#include "pressure_system.h"
#include "sci_format.h"
#include "seepage_lattice.h"
#include "time_weights.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace pipedomain;
using namespace seepage_lattice;

namespace {

constexpr double R = 0.0125, A0 = 1e-5, MU = 1.0 / 1.2, S = 2.5667e-10, P0 = 1e6;

int rank_of(MPI_Comm c)
{
  int r;
  MPI_Comm_rank(c, &r);
  return r;
}

int size_of(MPI_Comm c)
{
  int s;
  MPI_Comm_size(c, &s);
  return s;
}

// A serial network with prescribed domains (fixed, at pfix) and optional sources.
struct Problem {
  Network net;
  std::vector<double> pfix, source;
  std::vector<char> steady; // per domain
  int size() const { return static_cast<int>(net.volume.size()); }
};

// The part of a problem that one of `nranks` ranks owns: contiguous blocks of domains, and
// the free domains numbered contiguously in domain order (so per rank too).
struct Owned {
  std::vector<int> first{0}, domain;
  std::vector<double> cond, known, volume, storage, source, p_old, side_diag;
  std::vector<std::int64_t> side_row, row;
  std::vector<char> steady;
  PressureSystemInput in;
};

std::vector<std::int64_t> global_rows(const Problem &pb)
{
  std::vector<std::int64_t> row(pb.size(), KNOWN_PRESSURE);
  std::int64_t next = 0;
  for (int d = 0; d < pb.size(); ++d)
    if (!pb.net.fixed[d]) row[d] = next++;
  return row;
}

Owned owned_part(const Problem &pb, const std::vector<double> &p, int me, int nranks, double dt)
{
  const auto row = global_rows(pb);
  const int nd = pb.size(), lo = nd * me / nranks, hi = nd * (me + 1) / nranks;
  // diagonals of every domain, as the fix gets those of other ranks' domains by exchange
  Owned all;
  std::vector<double> diag;
  all.in.n = nd;
  all.in.first = pb.net.first.data();
  all.in.cond = pb.net.cond.data();
  all.in.row = row.data();
  all.in.volume = pb.net.volume.data();
  all.in.storage = pb.net.storage.data();
  all.in.steady = pb.steady.data();
  system_diagonal(all.in, dt, diag);
  Owned o;
  for (int d = lo; d < hi; ++d) {
    o.domain.push_back(d);
    o.row.push_back(row[d]);
    o.volume.push_back(pb.net.volume[d]);
    o.storage.push_back(pb.net.storage[d]);
    o.source.push_back(pb.source.empty() ? 0.0 : pb.source[d]);
    o.p_old.push_back(p[d]);
    o.steady.push_back(pb.steady[d]);
    for (int k = pb.net.first[d]; k < pb.net.first[d + 1]; ++k) {
      const int across = pb.net.other[k];
      o.cond.push_back(pb.net.cond[k]);
      o.side_row.push_back(across >= 0 ? row[across] : KNOWN_PRESSURE);
      o.known.push_back(across >= 0 && pb.net.fixed[across] ? p[across] : 0.0);
      o.side_diag.push_back(across >= 0 ? diag[across] : 0.0);
    }
    o.first.push_back(static_cast<int>(o.cond.size()));
  }
  o.in.n = hi - lo;
  o.in.first = o.first.data();
  o.in.cond = o.cond.data();
  o.in.side_row = o.side_row.data();
  o.in.side_known = o.known.data();
  o.in.row = o.row.data();
  o.in.volume = o.volume.data();
  o.in.storage = o.storage.data();
  o.in.source = o.source.data();
  o.in.p_old = o.p_old.data();
  o.in.steady = o.steady.data();
  return o;
}

// One update of every domain by the named solver over comm; p: all pressures, in and out.
// balance_bound, if given: the most fluid volume the solve's residual can create or lose,
// dt sum_r |r_r| D_r^1/2 <= dt ||r|| ||D^1/2|| (Cauchy-Schwarz; r of the scaled system)
SolveReport advance(const Problem &pb, std::vector<double> &p, double dt, const std::string &solver,
                    MPI_Comm comm, SolveSettings settings = SolveSettings(),
                    double *balance_bound = nullptr)
{
  for (int d = 0; d < pb.size(); ++d)
    if (pb.net.fixed[d]) p[d] = pb.pfix[d];
  const Owned o = owned_part(pb, p, rank_of(comm), size_of(comm), dt);
  std::vector<double> diag;
  system_diagonal(o.in, dt, diag);
  const PressureSystem sys = assemble_pressure_system(o.in, dt, diag, o.side_diag.data());
  auto lin = find_linear_solver(solver)->create(comm, settings);
  std::vector<double> y = sys.guess;
  const SolveReport rep = lin->solve(sys, y);
  std::vector<double> mine(o.in.n), part(pb.size(), 0.0);
  for (int d = 0; d < o.in.n; ++d) mine[d] = o.p_old[d];
  unscale_solution(sys, y, mine.data());
  for (int d = 0; d < o.in.n; ++d)
    if (!pb.net.fixed[o.domain[d]]) part[o.domain[d]] = mine[d];
  MPI_Allreduce(part.data(), p.data(), pb.size(), MPI_DOUBLE, MPI_SUM, comm);
  if (balance_bound) {
    double sums[2] = {0.0, 0.0}, all[2];
    for (int r = 0; r < sys.n; ++r) {
      sums[0] += sys.rhs[r] * sys.rhs[r];
      sums[1] += 1.0 / (sys.scale[r] * sys.scale[r]);
    }
    MPI_Allreduce(sums, all, 2, MPI_DOUBLE, MPI_SUM, comm);
    *balance_bound = dt * rep.residual * std::sqrt(all[0]) * std::sqrt(all[1]);
  }
  for (int d = 0; d < pb.size(); ++d)
    if (pb.net.fixed[d]) p[d] = pb.pfix[d];
  return rep;
}

// The hexagonal column: top and bottom bands prescribed at P0 and 0, straight closed sides.
Problem hex_column(int ncol, int nrow, double storage, double &lo, double &hi)
{
  Problem pb;
  pb.net = pipes_of(hex_columns(ncol, nrow, R), A0, MU, R, storage);
  const int nd = pb.size();
  const double ytop = *std::max_element(pb.net.cy.begin(), pb.net.cy.end());
  const double ybot = *std::min_element(pb.net.cy.begin(), pb.net.cy.end());
  pb.pfix.assign(nd, 0.0);
  pb.steady.assign(nd, 0);
  lo = 1e300;
  hi = -1e300;
  for (int d = 0; d < nd; ++d) {
    if (pb.net.cy[d] > ytop - 2.5 * R)
      pb.net.fixed[d] = 1, pb.pfix[d] = P0, lo = std::min(lo, pb.net.cy[d]);
    if (pb.net.cy[d] < ybot + 2.5 * R) pb.net.fixed[d] = 1, hi = std::max(hi, pb.net.cy[d]);
  }
  return pb;
}

// Fluid into the free domains from known pressures over one update, at the new pressures.
double boundary_inflow(const Problem &pb, const std::vector<double> &p)
{
  double q = 0.0;
  for (int d = 0; d < pb.size(); ++d) {
    if (pb.net.fixed[d]) continue;
    for (int k = pb.net.first[d]; k < pb.net.first[d + 1]; ++k) {
      const int o = pb.net.other[k];
      if (o >= 0 && pb.net.fixed[o]) q += pb.net.cond[k] * (p[o] - p[d]);
    }
    if (!pb.source.empty()) q += pb.source[d];
  }
  return q;
}

double stored(const Problem &pb, const std::vector<double> &p)
{
  double v = 0.0;
  for (int d = 0; d < pb.size(); ++d)
    if (!pb.net.fixed[d]) v += pb.net.volume[d] * pb.net.storage[d] * p[d];
  return v;
}

// Two domains of area V joined by one pipe C, no known pressure anywhere
Problem two_closed_domains(double V, double C)
{
  Problem pb;
  pb.net.first = {0, 1, 2};
  pb.net.other = {1, 0};
  pb.net.cond = {C, C};
  pb.net.volume = {V, V};
  pb.net.storage = {S, S};
  pb.net.fixed = {0, 0};
  pb.steady = {0, 0};
  return pb;
}

// The exact-solution tests check the time discretisation, not the solver's tolerance
SolveSettings tight()
{
  SolveSettings s;
  s.tolerance = 1e-15;
  return s;
}

// One domain joined to a reservoir Pr by a total conductance C, in two pipes.
Problem reservoir(double V, double C)
{
  Problem pb;
  pb.net.first = {0, 2, 3};
  pb.net.other = {1, 1, 0};
  pb.net.cond = {C / 3, 2 * C / 3, C};
  pb.net.volume = {V, V};
  pb.net.storage = {S, S};
  pb.net.fixed = {0, 1};
  pb.pfix = {0.0, P0};
  pb.steady = {0, 0};
  return pb;
}

} // namespace

TEST(ImplicitSolve, SingleDomainAgainstReservoirIsExactBackwardEuler)
{
  // P_n = Pr (1 - (1 + dt/tau)^-n), tau = V S / C: monotone at any step
  const double V = 5e-4, C = 3e-15, tau = V * S / C;
  const Problem pb = reservoir(V, C);
  for (const auto &e : linear_solvers()) {
    if (!e.distributed && size_of(MPI_COMM_WORLD) > 1) continue;
    for (double frac : {0.3, 10.0, 1e4}) {
      std::vector<double> p = {0.0, P0};
      for (int n = 1; n <= 40; ++n) {
        const SolveReport rep = advance(pb, p, frac * tau, e.name, MPI_COMM_WORLD, tight());
        ASSERT_TRUE(rep.converged) << e.name;
        const double exact = P0 * (1.0 - std::pow(1.0 + frac, -n));
        ASSERT_NEAR(p[0], exact, 1e-12 * P0) << e.name << " dt/tau " << frac << " step " << n;
        ASSERT_LE(p[0], P0 * (1 + 1e-15));
      }
    }
  }
}

TEST(ImplicitSolve, TwoClosedDomainsConserveAndDecayExactly)
{
  const double V = 4e-4, C = 2e-15, dt = 50 * V * S / C;
  const Problem pb = two_closed_domains(V, C);
  for (const auto &e : linear_solvers()) {
    if (!e.distributed && size_of(MPI_COMM_WORLD) > 1) continue;
    std::vector<double> p = {3e6, -1e6};
    const double sum0 = p[0] + p[1], diff0 = p[0] - p[1];
    for (int n = 1; n <= 20; ++n) {
      advance(pb, p, dt, e.name, MPI_COMM_WORLD, tight());
      ASSERT_NEAR(p[0] + p[1], sum0, 1e-9 * std::fabs(diff0)) << e.name;
      ASSERT_NEAR(p[0] - p[1], diff0 * std::pow(1.0 + 2.0 * dt * C / (V * S), -n), 1e-12 * diff0)
          << e.name;
    }
  }
}

TEST(SteadySolve, HexColumnFluxIsExactWithEverySolver)
{
  double lo, hi;
  Problem pb = hex_column(9, 40, S, lo, hi);
  std::fill(pb.steady.begin(), pb.steady.end(), 1);
  const double sigma = A0 * A0 * A0 / (24.0 * std::sqrt(3.0) * MU * R);
  const double exact = sigma * P0 / (lo - hi) * std::sqrt(3.0) * R * 8;
  for (const auto &e : linear_solvers()) {
    if (!e.distributed && size_of(MPI_COMM_WORLD) > 1) continue;
    std::vector<double> p(pb.size(), 0.0);
    const SolveReport rep = advance(pb, p, 1.0, e.name, MPI_COMM_WORLD); // default tolerance
    ASSERT_TRUE(rep.converged) << e.name;
    // inflow through the top band equals the lattice formula; linear in between
    double in = 0.0, worst = 0.0;
    for (int d = 0; d < pb.size(); ++d) {
      if (pb.net.fixed[d]) continue;
      for (int k = pb.net.first[d]; k < pb.net.first[d + 1]; ++k) {
        const int o = pb.net.other[k];
        if (o >= 0 && pb.net.fixed[o] && pb.pfix[o] == P0) in += pb.net.cond[k] * (P0 - p[d]);
      }
      worst = std::max(worst, std::fabs(p[d] - P0 * (pb.net.cy[d] - hi) / (lo - hi)));
    }
    EXPECT_NEAR(in, exact, 1e-9 * exact) << e.name;
    EXPECT_LT(worst, 1e-6 * P0) << e.name;
    if (rank_of(MPI_COMM_WORLD) == 0)
      RecordProperty(std::string("max_error_over_P0_") + e.name, sci(worst / P0));
  }
}

TEST(SteadySolve, RadialInflowMatchesThiem)
{
  // prescribed inside r_w (at Pw) and outside r_b (at Pb) about the lattice centre:
  // Q = 2 pi sigma (Pb - Pw) / ln(rb / rw), with the innermost prescribed centroids as radii.
  // The two rims are jagged by about R, so ln(rb/rw) is known to ~ (R/2)/rw / ln(rb/rw);
  // 1.5 % is that estimate at rw = 12 R, rb = 42 R; taking each rim's radius as the mean of
  // its prescribed domains next to free ones removes most of it (measured 0.54 %).
  Problem pb;
  const Lattice l = hex_columns(56, 50, R);
  pb.net = pipes_of(l, A0, MU, R, S);
  const double cx = 0.5 * (*std::max_element(l.x.begin(), l.x.end()));
  const double cy = 0.5 * (*std::max_element(l.y.begin(), l.y.end()));
  const int nd = pb.size();
  pb.pfix.assign(nd, 0.0);
  pb.steady.assign(nd, 1);
  std::vector<double> cxs(nd);
  const Network &n = pb.net;
  // domain centroids in x from their vertex rows: the lattice helper keeps y only, so rebuild x
  for (int f = 0, d = 0; f < l.net.faces.num_faces(); ++f)
    if (n.face_to_domain[f] >= 0) cxs[d++] = l.net.geometry[f].cx;
  const double r_in = 12 * R, r_out = 42 * R, Pw = 0.0, Pb = P0;
  std::vector<double> r(nd);
  for (int d = 0; d < nd; ++d) {
    r[d] = std::hypot(cxs[d] - cx, n.cy[d] - cy);
    if (r[d] < r_in) pb.net.fixed[d] = 1, pb.pfix[d] = Pw;
    if (r[d] > r_out) pb.net.fixed[d] = 1, pb.pfix[d] = Pb;
  }
  // each rim's radius: the mean over the prescribed domains that touch a free one
  double rim[2] = {0, 0}, count[2] = {0, 0};
  for (int d = 0; d < nd; ++d) {
    if (!pb.net.fixed[d]) continue;
    bool touches = false;
    for (int k = pb.net.first[d]; k < pb.net.first[d + 1]; ++k)
      touches |= pb.net.other[k] >= 0 && !pb.net.fixed[pb.net.other[k]];
    if (!touches) continue;
    const int side = r[d] > r_in;
    rim[side] += r[d];
    count[side] += 1;
  }
  const double rw = rim[0] / count[0], rb = rim[1] / count[1];
  std::vector<double> p(nd, 0.0);
  ASSERT_TRUE(advance(pb, p, 1.0, "hypre", MPI_COMM_WORLD).converged);
  double q = 0.0; // into the inner prescribed domains
  for (int d = 0; d < nd; ++d) {
    if (!pb.net.fixed[d] || pb.pfix[d] != Pw) continue;
    for (int k = pb.net.first[d]; k < pb.net.first[d + 1]; ++k) {
      const int o = pb.net.other[k];
      if (o >= 0 && !pb.net.fixed[o]) q += pb.net.cond[k] * (p[o] - Pw);
    }
  }
  const double sigma = A0 * A0 * A0 / (24.0 * std::sqrt(3.0) * MU * R);
  const double thiem = 2 * M_PI * sigma * (Pb - Pw) / std::log(rb / rw);
  EXPECT_NEAR(q, thiem, 0.015 * thiem);
  if (rank_of(MPI_COMM_WORLD) == 0) RecordProperty("rel_error_thiem", sci(q / thiem - 1));
}

namespace {
// the hex column with a vertical fault band whose pipes conduct `contrast` times more, and
// one domain shrunk to 1e-6 of its area
Problem faulted_column(double contrast)
{
  double lo, hi;
  Problem pb = hex_column(30, 30, S, lo, hi);
  const double xmid = std::sqrt(3.0) * R * 15;
  const Lattice l = hex_columns(30, 30, R);
  std::vector<double> cxs;
  for (int f = 0; f < l.net.faces.num_faces(); ++f)
    if (pb.net.face_to_domain[f] >= 0) cxs.push_back(l.net.geometry[f].cx);
  for (int d = 0; d < pb.size(); ++d)
    if (std::fabs(cxs[d] - xmid) < 2 * R)
      for (int k = pb.net.first[d]; k < pb.net.first[d + 1]; ++k) {
        const int o = pb.net.other[k];
        if (o >= 0 && std::fabs(cxs[o] - xmid) < 2 * R) pb.net.cond[k] *= contrast;
      }
  for (int d = 0; d < pb.size(); ++d)
    if (!pb.net.fixed[d]) {
      pb.net.volume[d] *= 1e-6;
      break;
    }
  return pb;
}
} // namespace

TEST(ImplicitSolve, ContrastsToOneMillionStayInRangeAndConserve)
{
  std::vector<int> iterations;
  double worst_balance = 0.0;
  for (double contrast : {1.0, 1e3, 1e6}) {
    Problem pb = faulted_column(contrast);
    DomainSet ds = pb.net.set();
    const double bound = stable_dt(ds);
    for (double over : {1e3, 1e6}) {
      std::vector<double> p(pb.size(), 0.0);
      double in = 0.0, v0 = stored(pb, p), allowed = 0.0;
      for (int n = 0; n < 5; ++n) {
        double most = 0.0;
        const SolveReport rep =
            advance(pb, p, over * bound, "hypre", MPI_COMM_WORLD, SolveSettings(), &most);
        ASSERT_TRUE(rep.converged) << contrast << " " << over;
        allowed += most;
        in += over * bound * boundary_inflow(pb, p);
        for (double v : p) {
          ASSERT_TRUE(std::isfinite(v));
          ASSERT_GE(v, -1e-9 * P0) << "contrast " << contrast;
          ASSERT_LE(v, P0 * (1 + 1e-9)) << "contrast " << contrast;
        }
      }
      // backward Euler is conservative: stored = inflow at the new pressures, up to what the
      // solver's residual allows (plus round-off)
      const double added = stored(pb, p) - v0;
      EXPECT_NEAR(added, in, allowed + 1e-12 * std::fabs(added)) << contrast << " " << over;
      worst_balance = std::max(worst_balance, std::fabs(added - in) / std::fabs(added));
    }
    // the steady solve, the hardest system (no storage term): its iterations
    std::fill(pb.steady.begin(), pb.steady.end(), 1);
    std::vector<double> p(pb.size(), 0.0);
    iterations.push_back(advance(pb, p, 1.0, "hypre", MPI_COMM_WORLD).iterations);
  }
  // AMG on the diagonally scaled system: iterations nearly independent of the contrast
  EXPECT_LE(iterations[2], 2 * iterations[0]);
  EXPECT_LE(iterations[1], 2 * iterations[0]);
  if (rank_of(MPI_COMM_WORLD) == 0) RecordProperty("worst_rel_balance_error", sci(worst_balance));
  if (rank_of(MPI_COMM_WORLD) == 0)
    RecordProperty("iterations_contrast_1_1e3_1e6", std::to_string(iterations[0]) + " " +
                                                        std::to_string(iterations[1]) + " " +
                                                        std::to_string(iterations[2]));
}

// A crack opening in one step: the fault band's apertures jump 100x (conductances 1e6x)
// between two implicit steps of 1e3 x the bound. Backward Euler stays in the range of the
// boundary values (its matrix is an M-matrix: no new extrema), finite, and conservative.
TEST(ImplicitSolve, ApertureJumpOfOneHundredInOneStepStaysInRangeAndConserves)
{
  Problem pb = faulted_column(1.0);
  const double dt = 1e3 * stable_dt(pb.net.set());
  std::vector<double> p(pb.size(), 0.0);
  for (int n = 0; n < 3; ++n) ASSERT_TRUE(advance(pb, p, dt, "hypre", MPI_COMM_WORLD).converged);
  Problem opened = faulted_column(1e6); // the same network, the band 1e6 times more conductive
  double in = 0.0, v0 = stored(opened, p), allowed = 0.0;
  for (int n = 0; n < 3; ++n) {
    double most = 0.0;
    ASSERT_TRUE(advance(opened, p, dt, "hypre", MPI_COMM_WORLD, SolveSettings(), &most).converged);
    allowed += most;
    in += dt * boundary_inflow(opened, p);
    for (double v : p) {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, -1e-9 * P0);
      ASSERT_LE(v, P0 * (1 + 1e-9));
    }
  }
  const double added = stored(opened, p) - v0;
  EXPECT_NEAR(added, in, allowed + 1e-12 * std::fabs(added));
}

TEST(ImplicitSolve, HypreOnAllRanksAgreesWithSerialEigen)
{
  for (double contrast : {1.0, 1e6}) {
    const Problem pb = faulted_column(contrast);
    const double dt = 1e4 * stable_dt(pb.net.set());
    std::vector<double> p(pb.size(), 0.0), ref(pb.size(), 0.0);
    for (int n = 0; n < 3; ++n) {
      advance(pb, p, dt, "hypre", MPI_COMM_WORLD);
      advance(pb, ref, dt, "eigen", MPI_COMM_SELF);
    }
    double worst = 0.0;
    for (int d = 0; d < pb.size(); ++d) worst = std::max(worst, std::fabs(p[d] - ref[d]));
    // relative residual 1e-10 of the scaled system; measured ~1e-11 P0
    EXPECT_LT(worst, 1e-8 * P0) << "contrast " << contrast;
    if (rank_of(MPI_COMM_WORLD) == 0)
      RecordProperty("max_diff_over_P0_contrast_" + std::to_string(static_cast<int>(contrast)),
                     sci(worst / P0));
  }
}

TEST(Anchoring, ReachesEveryDomainConnectedToASeedAndNoOther)
{
  // 0 - 1 - 2   3 - 4 : seeds {0}; 3 and 4 form a cluster of their own
  const std::vector<int> first = {0, 1, 3, 4, 5, 6};
  const std::vector<int> other = {1, 0, 2, 1, 4, 3};
  std::vector<char> anchored = {1, 0, 0, 0, 0};
  EXPECT_EQ(spread_anchoring(5, first.data(), other.data(), anchored), 2);
  EXPECT_EQ(anchored, (std::vector<char>{1, 1, 1, 0, 0}));
}

TEST(SteadySolve, FloatingClusterTakesATransientStepAndKeepsItsFluid)
{
  // two domains without a known pressure anywhere: as steady rows the matrix is singular;
  // as transient rows (what an unanchored cluster gets) the mean is kept exactly
  const double V = 4e-4, C = 2e-15;
  const Problem pb = two_closed_domains(V, C);
  std::vector<double> p = {2e6, 0.0};
  advance(pb, p, 1e6 * V * S / C, "hypre", MPI_COMM_WORLD);
  EXPECT_NEAR(p[0] + p[1], 2e6, 1e-9 * 2e6);
  EXPECT_NEAR(p[0], p[1], 1e-5 * 2e6);
}

namespace {
// One domain against a reservoir by the scheme (a, b, c) through the pressure system: the
// fix's way, the step dt / a and the "old" pressure (b P^n - c P^(n-1)) / a
double reservoir_at(double t_end, int nsteps, int order)
{
  const double V = 5e-4, C = 3e-15;
  const Problem pb = reservoir(V, C);
  const double dt = t_end / nsteps;
  std::vector<double> p = {0.0, P0};
  double prev = 0.0;
  for (int n = 0; n < nsteps; ++n) {
    const TimeWeights w = order == 2 && n > 0 ? bdf2(1.0) : backward_euler();
    std::vector<double> start = {(w.b * p[0] - w.c * prev) / w.a, P0};
    prev = p[0];
    advance(pb, start, dt / w.a, "eigen", MPI_COMM_SELF, tight());
    p[0] = start[0];
  }
  return p[0];
}
} // namespace

TEST(TimeWeights, Bdf2IsSecondOrderAndBackwardEulerFirst)
{
  const double tau = 5e-4 * S / 3e-15, t = 2 * tau, exact = P0 * (1 - std::exp(-t / tau));
  for (int order : {1, 2}) {
    const double e1 = std::fabs(reservoir_at(t, 40, order) - exact);
    const double e2 = std::fabs(reservoir_at(t, 80, order) - exact);
    const double e3 = std::fabs(reservoir_at(t, 160, order) - exact);
    // halving the step divides the error by 2^order (the BE start of BDF2 is O(dt^2) too)
    EXPECT_NEAR(std::log2(e1 / e2), order, 0.1) << order;
    EXPECT_NEAR(std::log2(e2 / e3), order, 0.05) << order;
  }
  // variable steps: the weights keep a uniform pressure and integrate a linear ramp exactly
  for (double w : {0.3, 1.0, 2.0}) {
    const TimeWeights tw = bdf2(w);
    EXPECT_NEAR(tw.a - tw.b + tw.c, 0.0, 1e-15);
    // p(t) = t at t_{n-1} = -1/w, t_n = 0, t_{n+1} = 1 (dt_n = 1): a - c (-1/w) ... = dt p'
    EXPECT_NEAR(tw.a * 1.0 - tw.b * 0.0 + tw.c * (-1.0 / w), 1.0, 1e-15);
    // and a parabola too (second order): p = t^2, p'(t_{n+1}) = 2
    EXPECT_NEAR(tw.a * 1.0 - tw.b * 0.0 + tw.c * (1.0 / (w * w)), 2.0, 1e-14);
  }
  EXPECT_TRUE(bdf2_ratio_ok(2.4));
  EXPECT_FALSE(bdf2_ratio_ok(2.5));
}
