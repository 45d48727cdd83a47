// fix pipedomain: implicit (backward Euler) and steady fluid updates through a linear solver
// of the core (linear_solver.h). Each update assembles the system of this rank's free
// domains, exchanges one value per shared domain with the neighbouring ranks (the diagonal of
// a free domain or the pressure of a prescribed one) through the domain halo, solves, and
// exchanges the new pressures once: two halo exchanges per update, however stiff the
// network, instead of one per explicit sub-step. See doc/solvers.md.
#include "fix_pipedomain.h"

#include "fix_pipedomain_network.h"

#include "domain_anchoring.h"
#include "pressure_system.h"
#include "time_weights.h"

#include "comm.h"
#include "error.h"
#include "update.h"

#include <algorithm>

using namespace LAMMPS_NS;
using namespace pipedomain;

FixPipedomain::Solver FixPipedomain::choose_solver(int explicit_substeps) const
{
  if (solver != AUTO) return solver;
  // cost in units of one explicit sub-step (a pass over the sides and a halo exchange):
  // a rough model, a set-up of about 10 and about 3 per iteration, not a measurement (on the
  // column a whole implicit update measured ~50 sub-steps with Eigen, so auto switches
  // early); deterministic, so every rank and every rerun makes the same choice
  const int its = last_solve.iterations > 0 ? last_solve.iterations : 10;
  return explicit_substeps <= 10 + 3 * its ? EXPLICIT : IMPLICIT;
}

// side_value[k]: value[] of the domain across side k where that domain is on another rank
void FixPipedomain::exchange_shared(const std::vector<double> &value)
{
  halo.exchange(value.data(), halo_value.data());
  const int nside = net->num_sides();
  side_value.assign(nside, 0.0);
  for (int k = 0; k < nside; ++k)
    if (side_halo[k] >= 0) side_value[k] = halo_value[side_halo[k]];
}

// Free domains numbered contiguously per rank (rank order), by domain id within a rank so that
// the system does not depend on the order of atoms (a restart gives the same matrix), and the
// row across every side. The free split domains are rank 0's first rows, in their order: every
// rank numbers them alike.
void FixPipedomain::number_rows()
{
  const int nd = net->num_domains(), nr = num_rows();
  std::vector<std::pair<std::int64_t, int>> free_ids;
  for (int d = 0; d < nd; ++d)
    if (!fixed[d]) free_ids.push_back({net->dom_id[d], d});
  std::sort(free_ids.begin(), free_ids.end());
  dom_row.assign(nr, KNOWN_PRESSURE);
  std::int64_t split_rows = 0;
  for (int d = nd; d < nr; ++d)
    if (!fixed[d]) dom_row[d] = split_rows++;
  std::int64_t nfree = static_cast<std::int64_t>(free_ids.size()), offset = 0;
  if (comm->me == 0) nfree += split_rows;
  MPI_Exscan(&nfree, &offset, 1, MPI_INT64_T, MPI_SUM, world);
  if (comm->me == 0) offset = split_rows;
  dom_value.assign(nr, -1.0);
  for (const auto &f : free_ids)
    dom_value[f.second] = static_cast<double>(dom_row[f.second] = offset++);
  exchange_shared(dom_value);
  side_row.assign(net->num_sides(), KNOWN_PRESSURE);
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      if (net->side_void[k]) continue;
      const std::int64_t across = other_local[k] >= 0 ? dom_row[other_local[k]]
                                                      : static_cast<std::int64_t>(side_value[k]);
      side_row[k] = across >= 0 ? across : KNOWN_PRESSURE;
    }
}

// Domains joined through pipes to a prescribed pressure (domain_anchoring.h): within each
// rank by a graph search, across ranks by exchanging the flag until no rank adds one. A split
// domain is anchored where any rank's sides anchor it.
void FixPipedomain::find_anchored()
{
  const int nr = num_rows();
  anchored.assign(nr, 0);
  for (int d = 0; d < nr; ++d) {
    anchored[d] = fixed[d];
    for (int k = row_first[d]; k < row_first[d + 1]; ++k)
      if (net->side_void[k] ? void_bc[k] >= 0 : side_row[k] == KNOWN_PRESSURE) anchored[d] = 1;
  }
  split_anchoring();
  for (int round = 0;; ++round) {
    spread_anchoring(nr, row_first.data(), other_local.data(), anchored);
    for (int d = 0; d < nr; ++d) dom_value[d] = anchored[d];
    exchange_shared(dom_value);
    int added = 0, added_all = 0;
    for (int d = 0; d < nr; ++d)
      for (int k = row_first[d]; k < row_first[d + 1] && !anchored[d]; ++k)
        if (!net->side_void[k] && other_local[k] < 0 && side_value[k] > 0.5)
          anchored[d] = 1, ++added;
    // a split row anchored by one rank's sides: the others spread from it in the next round
    added += split_anchoring();
    MPI_Allreduce(&added, &added_all, 1, MPI_INT, MPI_SUM, world);
    if (added_all == 0) break;
  }
}

void FixPipedomain::implicit_update(double dtf, bool steady)
{
  if (built_for.rows != net->topology_version()) {
    number_rows();
    find_anchored();
    built_for.rows = net->topology_version();
    // P^(n-1) holds for the network it was made on, or the one a restart file restored it on
    history_valid = history_valid && history_restored_for == net->topology_version();
  }
  SolveReport total;
  total.converged = true;
  if (step_error > 0.0 && !steady) {
    adaptive_bdf2(dtf, total);
  } else {
    for (const double dt : fixed_substeps(dtf, steady)) {
      implicit_solve(dt, dtf, steady);
      add_report(total, last_solve);
    }
  }
  last_solve = total;
  report_solve(dtf);
}

// BDF2 starts from backward Euler; a sudden change (a load applied at t = 0, a first
// update) costs BE's first-order error over that step, so the start is taken in steps of
// 1/8, 1/8, 1/4 and 1/2 of it (BE, then BDF2 at step ratios 1, 2, 2). A step more than
// 1 + sqrt(2) times the one before (BDF2's stability limit) is reached by doubling.
const std::vector<double> &FixPipedomain::fixed_substeps(double dtf, bool steady)
{
  std::vector<double> &parts = substep_lengths;
  parts.clear();
  const bool history = history_valid && static_cast<int>(p_history.size()) == num_rows();
  if (order != 2 || steady) {
    parts.push_back(dtf);
  } else if (!history) {
    for (double f : {0.125, 0.125, 0.25, 0.5}) parts.push_back(f * dtf);
  } else {
    double rest = dtf, last = dt_history;
    while (rest > 2.4 * last) {
      parts.push_back(2.0 * last);
      rest -= 2.0 * last;
      last *= 2.0;
    }
    parts.push_back(rest);
  }
  return parts;
}

void FixPipedomain::add_report(SolveReport &total, const SolveReport &one)
{
  total.iterations += one.iterations;
  total.residual = std::max(total.residual, one.residual);
  total.setup_s += one.setup_s;
  total.solve_s += one.solve_s;
  total.converged = total.converged && one.converged;
}

// BDF2 sub-steps as long as the estimated local error allows (keyword error): from rest
// (no history: a start, a rebuild, an explicit update) backward Euler at 1/256 of the update,
// then BDF2; each sub-step 0.2 to 2 times the one before (2 keeps BDF2 zero-stable), and a
// sub-step over the error is taken again, shorter. The next update starts where this one
// left off.
void FixPipedomain::adaptive_bdf2(double dtf, SolveReport &total)
{
  const bool history = history_valid && static_cast<int>(p_history.size()) == num_rows();
  double h = history && dt_next > 0.0 ? dt_next : dtf / 256.0;
  double rest = dtf;
  int accepted = 0;
  while (rest > 1e-12 * dtf) {
    if (history_valid) h = std::min(h, 2.0 * dt_history);
    if (h >= rest)
      h = rest;
    else if (h > 0.5 * rest)
      h = 0.5 * rest; // two even sub-steps rather than one and a sliver
    const bool ok = implicit_solve(h, dtf, false);
    add_report(total, last_solve);
    // the error of BDF2 grows as h^3
    const double f = last_estimate > 0.0
                         ? std::clamp(0.9 * std::cbrt(step_error / last_estimate), 0.2, 2.0)
                         : 2.0;
    if (!ok) {
      h *= std::min(f, 0.9);
      continue;
    }
    ++accepted;
    rest -= h;
    h *= f;
  }
  dt_next = h;
  substeps = accepted;
}

// The local error of the BDF2 sub-step just taken, relative to the largest pressure: the
// difference between it and the quadratic extrapolation of P^n, P^(n-1), P^(n-2), times
// h / (h + a (h + h1 + h2)), the share of BDF2's own error in that difference (both are
// y''' times a known factor of the steps; for equal steps 2/11). Free domains only.
double FixPipedomain::bdf2_error_estimate(double dt)
{
  const double h = dt, h1 = dt_history, h2 = dt_history2;
  const double l0 = (h + h1) * (h + h1 + h2) / (h1 * (h1 + h2));
  const double l1 = -h * (h + h1 + h2) / (h1 * h2);
  const double l2 = h * (h + h1) / ((h1 + h2) * h2);
  const double share = h / (h + bdf2(h / h1).a * (h + h1 + h2));
  double m[2] = {0.0, 0.0}; // the estimate, the largest pressure
  const int nr = num_rows();
  for (int d = 0; d < nr; ++d) {
    m[1] = std::max(m[1], std::fabs(pressure[d]));
    if (fixed[d]) continue;
    const double pred = l0 * p_before[d] + l1 * p_history[d] + l2 * p_history2[d];
    m[0] = std::max(m[0], std::fabs(pressure[d] - pred) * share);
  }
  MPI_Allreduce(MPI_IN_PLACE, m, 2, MPI_DOUBLE, MPI_MAX, world);
  return m[1] > 0.0 ? m[0] / m[1] : 0.0;
}

// One implicit solve over dt (a part of the update's dtf) from the current pressures.
bool FixPipedomain::implicit_solve(double dt, double dtf, bool steady)
{
  const int nd = net->num_domains(), nr = num_rows(), nside = net->num_sides();
  const int nb = static_cast<int>(conditions.size());
  // a steady row drops the storage term; a cluster cut off from every prescribed pressure
  // has no steady state and takes a backward-Euler step instead
  steady_row.assign(nr, 0);
  source.assign(nr, 0.0);
  for (int d = 0; d < nr; ++d) {
    steady_row[d] = steady && anchored[d];
    if (inject_by[d] >= 0) source[d] = conditions[inject_by[d]].current * inject_share[d];
    if (law == UpdateLaw::CLASSIC && !steady_row[d]) source[d] -= dvolume[d] / dtf;
  }
  PressureSystemInput in;
  in.n = nd;
  in.first = net->dom_first.data();
  in.cond = cond.data();
  in.side_row = side_row.data();
  in.row = dom_row.data();
  in.volume = net->dom_area.data();
  in.storage = storage.data();
  in.source = source.data();
  // BDF2 needs the pressures of the update before, from a transient step on this network
  TimeWeights w = backward_euler();
  if (order == 2 && !steady && history_valid && static_cast<int>(p_history.size()) == nr &&
      bdf2_ratio_ok(dt / dt_history))
    w = bdf2(dt / dt_history);
  const double dt_eff = dt / w.a;
  p_before = pressure;
  p_start.resize(nr);
  for (int d = 0; d < nr; ++d)
    p_start[d] = w.c == 0.0 ? pressure[d] : (w.b * pressure[d] - w.c * p_history[d]) / w.a;
  in.p_old = p_start.data();
  in.steady = steady_row.data();
  system_diagonal(in, dt_eff, diag);
  if (nr > nd) split_diagonals(dt_eff);
  // across every side: the diagonal of a free domain, or the pressure of a known face
  dom_value.resize(nr);
  for (int d = 0; d < nr; ++d) dom_value[d] = fixed[d] ? pressure[d] : diag[d];
  exchange_shared(dom_value);
  side_known.assign(nside, 0.0);
  side_diag.assign(nside, 0.0);
  for (int d = 0; d < nr; ++d)
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      const int o = other_local[k];
      if (net->side_void[k])
        side_known[k] = void_bc[k] >= 0 ? conditions[void_bc[k]].current : 0.0;
      else if (o >= 0)
        (fixed[o] ? side_known[k] : side_diag[k]) = fixed[o] ? pressure[o] : diag[o];
      else
        (side_row[k] == KNOWN_PRESSURE ? side_known[k] : side_diag[k]) = side_value[k];
    }
  in.side_known = side_known.data();
  const double *sdiag = nr > nd ? assemble_with_split_rows(in) : side_diag.data();
  const PressureSystem &sys = assembler.assemble(in, dt_eff, diag, sdiag);
  std::vector<double> y = sys.guess;
  last_solve = linear->solve(sys, y);
  unscale_solution(sys, y, pressure.data());
  if (nr > nd) broadcast_split_rows(pressure);
  exchange_pressures();
  // adaptive BDF2: a sub-step over the error is undone (nothing was counted yet)
  last_estimate = -1.0;
  if (step_error > 0.0 && w.c != 0.0 && history2_valid &&
      static_cast<int>(p_history2.size()) == nr) {
    last_estimate = bdf2_error_estimate(dt);
    if (last_estimate > step_error && dt > 1e-6 * dtf) {
      pressure = p_before;
      exchange_pressures();
      return false;
    }
  }
  // the flows at the new pressures: backward Euler stores exactly what they bring in
  std::vector<double> &sums = step_sums;
  sums.assign(nb + 2, 0.0);
  measure_flows(sums, false);
  for (int b = 0; b < nb; ++b) update_sums[b] += sums[b] * dt;
  // stored volume: what the scheme balances against the flows (for BDF2 that is
  // V S (a P^(n+1) - b P^n + c P^(n-1)), which telescopes to the stored volume plus half the
  // last change; doc/solvers.md), and for a steady row the jump to its steady state; split
  // rows on rank 0
  for (int d = 0; d < counted_rows(); ++d) {
    if (fixed[d]) continue;
    const double vs = area_of(d) * storage[d];
    if (steady_row[d]) {
      const double jump = vs * (pressure[d] - p_before[d]);
      update_sums[nb] += jump;
      update_sums[nb + 2] += jump;
      continue;
    }
    update_sums[nb] += vs * w.a * (pressure[d] - p_start[d]);
    if (law == UpdateLaw::CLASSIC) update_sums[nb + 1] += dvolume[d] * dt / dtf;
  }
  // P^n and P^(n-1) for the next BDF2 step and its error estimate
  history2_valid = history_valid && static_cast<int>(p_history.size()) == nr;
  p_history2.swap(p_history);
  p_history.swap(p_before);
  dt_history2 = dt_history;
  dt_history = dt;
  history_valid = !steady;
  return true;
}

// Times of the slowest rank; a solve that missed its tolerance warns (the first 10 times) or
// ends the run, as the nonconverged keyword says.
void FixPipedomain::report_solve(double dtf)
{
  double t[2] = {last_solve.setup_s, last_solve.solve_s}, tmax[2];
  MPI_Allreduce(t, tmax, 2, MPI_DOUBLE, MPI_MAX, world);
  last_solve.setup_s = tmax[0];
  last_solve.solve_s = tmax[1];
  if (last_solve.converged) return;
  const std::string msg = fmt::format(
      "Fix pipedomain: the pressure solve of step {} (fluid step {:.6g}) stopped after {} "
      "iterations "
      "at relative residual {:.3g} > tolerance {:.3g}; raise maxiter, reduce every or the timestep",
      update->ntimestep, dtf, last_solve.iterations, last_solve.residual, solve_settings.tolerance);
  if (nonconverged_error) error->all(FLERR, msg);
  if (comm->me == 0 && ++nonconverged_count <= 10)
    error->warning(FLERR,
                   msg + (nonconverged_count == 10 ? " (further such warnings suppressed)" : ""));
}
