// fix pipedomain: split domains, the domains no rank holds whole (fix_pipedomain.h). Each is
// a row of every per-domain array with the same value on every rank; what a domain sums over
// its sides, a split one sums over each rank's sides and then over the ranks.
#include "fix_pipedomain.h"
#include "fix_pipedomain_network.h"
#include "fix_pipedomain_pressure.h"

#include "fluid_force.h"
#include "rank_exchange_mpi.h"

#include "atom.h"
#include "comm.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace pipedomain;

int FixPipedomain::end_of_side(int row, int k) const
{
  if (row >= net->num_domains()) return net->side_atom[net->split_end(k)];
  return net->side_atom[k + 1 < row_first[row + 1] ? k + 1 : row_first[row]];
}

void FixPipedomain::sum_over_ranks(std::vector<double> &v)
{
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, world);
}

// a split row's value where some rank found it (the others hold -inf): the same everywhere
void FixPipedomain::max_over_ranks(std::vector<double> &v)
{
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, world);
}

template <class Add> void FixPipedomain::sum_over_split_sides(int width, Add add)
{
  const int nd = net->num_domains(), ns = net->num_splits();
  split_part.assign(static_cast<std::size_t>(width) * ns, 0.0);
  for (int s = 0; s < ns; ++s)
    for (int k = row_first[nd + s]; k < row_first[nd + s + 1]; ++k)
      add(k, split_part.data() + static_cast<std::size_t>(width) * s);
  sum_over_ranks(split_part);
}

// After a rebuild: a split domain's pressure by id from the tables of its vertices here, the
// same on every rank that finds it; a new one starts at the mean of what all its vertices
// knew, as a new domain does.
void FixPipedomain::split_pressures_from_tables()
{
  const int nd = net->num_domains(), ns = net->num_splits();
  std::vector<double> found(ns, -INFINITY);
  split_part.assign(2 * ns, 0.0); // sum and count of what the vertices knew
  for (int s = 0; s < ns; ++s) {
    const int d = nd + s;
    double p;
    for (int k = row_first[d]; k < row_first[d + 1]; ++k) {
      if (table->get(net->side_atom[k], id_of_row(d), p)) found[s] = std::max(found[s], p);
      const double *row = table->row(net->side_atom[k]);
      for (int q = 0; q < table->slots() && row[2 * q] != 0.0; ++q) {
        split_part[2 * s] += row[2 * q + 1];
        split_part[2 * s + 1] += 1.0;
      }
    }
  }
  max_over_ranks(found);
  sum_over_ranks(split_part);
  for (int s = 0; s < ns; ++s) {
    if (std::isfinite(found[s]))
      pressure[nd + s] = found[s];
    else if (split_part[2 * s + 1] > 0.0)
      pressure[nd + s] = split_part[2 * s] / split_part[2 * s + 1];
  }
}

// the mean storage over all the sides of each split domain
void FixPipedomain::split_storage()
{
  const int nd = net->num_domains(), ns = net->num_splits();
  sum_over_split_sides(2, [&](int k, double *part) { // the storage summed, and the sides
    part[0] += side_storage(k);
    part[1] += 1.0;
  });
  for (int s = 0; s < ns; ++s)
    storage[nd + s] = split_part[2 * s] / std::max(split_part[2 * s + 1], 1.0);
}

// the split domains' stable explicit step before the first update (infinite without them)
double FixPipedomain::split_setup_bound()
{
  const int nd = net->num_domains(), ns = net->num_splits();
  double dt = INFINITY;
  if (ns == 0) return dt;
  sum_over_split_sides(1, [&](int k, double *part) {
    part[0] += cond[k];
  });
  for (int s = 0; s < ns; ++s)
    if (!fixed[nd + s])
      dt = std::min(dt, pipedomain::stable_dt(area_of(nd + s), storage[nd + s], split_part[s]));
  return dt;
}

// the explicit step of the split rows (their inflow is whole: measure_flows); every rank
// advances them alike, rank 0 counts their stored volume and returns how many are not finite
int FixPipedomain::split_explicit_update(double dt, std::vector<double> &sums)
{
  const int nd = net->num_domains(), nb = static_cast<int>(conditions.size());
  DomainSet s;
  s.n = net->num_splits();
  s.first = row_first.data() + nd;
  s.cond = cond.data();
  s.volume = net->split_area.data();
  s.storage = storage.data() + nd;
  s.fixed = fixed.data() + nd;
  int not_finite = 0;
  const double stored = explicit_update(s, law, dt, inflow.data() + nd, dvolume.data() + nd,
                                        pressure.data() + nd, &not_finite);
  if (comm->me != 0) return 0;
  sums[nb] += stored;
  if (law == UpdateLaw::CLASSIC)
    for (int d = nd; d < num_rows(); ++d)
      if (!fixed[d]) sums[nb + 1] += dvolume[d];
  return not_finite;
}

// Eq. 1 at the corners of the split domains this rank holds, as pre_reverse_forces does for
// the domains' vertices (the corner atom may be a ghost: the reverse communication that
// follows takes it to its owner)
void FixPipedomain::split_corner_forces()
{
  double **x = atom->x;
  double *radius = atom->radius;
  const int nd = net->num_domains();
  for (int c = 0; c < net->num_split_corners(); ++c) {
    const int w = net->split_corner_atom[3 * c], u = net->split_corner_atom[3 * c + 1],
              v = net->split_corner_atom[3 * c + 2];
    const double p = pressure[nd + net->split_corner_split[c]];
    double fu[2] = {0.0, 0.0};
    corner_force(p, x[w], radius[w], x[u], radius[u], x[v], radius[v], fu);
    double *o = out[u];
    o[0] += p;
    o[1] += 1.0;
    o[2] += fu[0];
    o[3] += fu[1];
  }
}

// ---- implicit and steady solves (fix_pipedomain_implicit.cpp) ----

// A split row is anchored where any rank's sides anchor it; returns how many this rank learned
int FixPipedomain::split_anchoring()
{
  const int nd = net->num_domains(), ns = net->num_splits();
  if (ns == 0) return 0;
  std::vector<int> flag(anchored.begin() + nd, anchored.end());
  MPI_Allreduce(MPI_IN_PLACE, flag.data(), ns, MPI_INT, MPI_MAX, world);
  int learned = 0;
  for (int s = 0; s < ns; ++s) {
    learned += flag[s] && !anchored[nd + s];
    anchored[nd + s] = static_cast<char>(flag[s]);
  }
  return learned;
}

// The split rows' diagonals (system_diagonal's, from every rank's sides), on every rank
void FixPipedomain::split_diagonals(double dt_eff)
{
  const int nd = net->num_domains(), ns = net->num_splits();
  diag.resize(nd + ns);
  sum_over_split_sides(1, [&](int k, double *part) {
    part[0] += cond[k];
  });
  for (int s = 0; s < ns; ++s) {
    const int d = nd + s;
    diag[d] = fixed[d] ? 0.0
                       : (steady_row[d] ? 0.0 : area_of(d) * storage[d] / dt_eff) + split_part[s];
  }
}

// Rank 0 assembles the split rows whole: every rank's sides of them (conductance, row and
// known pressure across, diagonal across) go to rank 0, which appends the rows to its own.
// Returns the side diagonals the assembly reads on this rank.
const double *FixPipedomain::assemble_with_split_rows(PressureSystemInput &in)
{
  const int nd = net->num_domains(), ns = net->num_splits(), nr = nd + ns;
  std::vector<double> mine;
  for (int s = 0; s < ns; ++s)
    for (int k = row_first[nd + s]; k < row_first[nd + s + 1]; ++k)
      mine.insert(mine.end(), {static_cast<double>(s), cond[k], static_cast<double>(side_row[k]),
                               side_known[k], side_diag[k]});
  const std::vector<double> all = gather_on_root(world, mine);
  if (comm->me != 0) return side_diag.data();
  SplitRowsInput &c = split_input;
  const int nside = net->dom_first[nd];
  c.first.assign(net->dom_first.begin(), net->dom_first.end());
  c.cond.assign(cond.begin(), cond.begin() + nside);
  c.side_row.assign(side_row.begin(), side_row.begin() + nside);
  c.side_known.assign(side_known.begin(), side_known.begin() + nside);
  c.side_diag.assign(side_diag.begin(), side_diag.begin() + nside);
  // each split's sides in rank order, each rank's in its order: the records grouped by split
  std::vector<std::vector<std::size_t>> of_split(ns);
  for (std::size_t m = 0; m < all.size(); m += 5) of_split[static_cast<int>(all[m])].push_back(m);
  for (int s = 0; s < ns; ++s) {
    for (const std::size_t m : of_split[s]) {
      c.cond.push_back(all[m + 1]);
      c.side_row.push_back(static_cast<std::int64_t>(all[m + 2]));
      c.side_known.push_back(all[m + 3]);
      c.side_diag.push_back(all[m + 4]);
    }
    c.first.push_back(static_cast<int>(c.cond.size()));
  }
  c.volume.resize(nr);
  for (int d = 0; d < nr; ++d) c.volume[d] = area_of(d);
  in.n = nr;
  in.first = c.first.data();
  in.cond = c.cond.data();
  in.side_row = c.side_row.data();
  in.side_known = c.side_known.data();
  in.volume = c.volume.data();
  return c.side_diag.data();
}

// the split rows of v as rank 0 has them (it solved them), on every rank
void FixPipedomain::broadcast_split_rows(std::vector<double> &v)
{
  const int nd = net->num_domains();
  MPI_Bcast(v.data() + nd, net->num_splits(), MPI_DOUBLE, 0, world);
}
