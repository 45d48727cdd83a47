#include "pressure_system.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pipedomain {

namespace {
  bool is_steady(const PressureSystemInput &in, int d)
  {
    return in.steady && in.steady[d];
  }
} // namespace

void system_diagonal(const PressureSystemInput &in, double dt, std::vector<double> &diag)
{
  diag.assign(in.n, 0.0);
  for (int d = 0; d < in.n; ++d) {
    if (in.row[d] == KNOWN_PRESSURE) continue;
    double a = is_steady(in, d) ? 0.0 : in.volume[d] * in.storage[d] / dt;
    for (int k = in.first[d]; k < in.first[d + 1]; ++k) a += in.cond[k];
    diag[d] = a;
  }
}

// Rows in their global order, whatever the order of the domains here; in each row the
// diagonal and one entry per neighbouring row (two domains may share several pipes).
void PressureAssembler::make_pattern(const PressureSystemInput &in)
{
  const int nside = in.first[in.n];
  pattern_row.assign(in.row, in.row + in.n);
  pattern_side_row.assign(in.side_row, in.side_row + nside);
  std::vector<std::pair<std::int64_t, int>> order;
  for (int d = 0; d < in.n; ++d)
    if (in.row[d] != KNOWN_PRESSURE) order.push_back({in.row[d], d});
  std::sort(order.begin(), order.end());
  sys = PressureSystem();
  side_entry.assign(nside, -1);
  diag_entry.clear();
  std::vector<std::int64_t> cols;
  for (const auto &[r, d] : order) {
    if (sys.n == 0) sys.row0 = r;
    if (r != sys.row0 + sys.n) throw std::invalid_argument("pressure system: rows not contiguous");
    cols.assign(1, r);
    for (int k = in.first[d]; k < in.first[d + 1]; ++k)
      if (in.side_row[k] != KNOWN_PRESSURE) cols.push_back(in.side_row[k]);
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    const int base = static_cast<int>(sys.col.size());
    sys.col.insert(sys.col.end(), cols.begin(), cols.end());
    diag_entry.push_back(
        base + static_cast<int>(std::lower_bound(cols.begin(), cols.end(), r) - cols.begin()));
    for (int k = in.first[d]; k < in.first[d + 1]; ++k)
      if (in.side_row[k] != KNOWN_PRESSURE)
        side_entry[k] =
            base + static_cast<int>(std::lower_bound(cols.begin(), cols.end(), in.side_row[k]) -
                                    cols.begin());
    sys.ptr.push_back(static_cast<int>(sys.col.size()));
    sys.domain.push_back(d);
    ++sys.n;
  }
  sys.val.resize(sys.col.size());
  sys.raw.resize(sys.col.size());
  sys.rhs.resize(sys.n);
  sys.scale.resize(sys.n);
  sys.guess.resize(sys.n);
}

const PressureSystem &PressureAssembler::assemble(const PressureSystemInput &in, double dt,
                                                  const std::vector<double> &diag,
                                                  const double *side_diag)
{
  const int nside = in.first[in.n];
  if (static_cast<int>(pattern_row.size()) != in.n ||
      static_cast<int>(pattern_side_row.size()) != nside ||
      !std::equal(pattern_row.begin(), pattern_row.end(), in.row) ||
      !std::equal(pattern_side_row.begin(), pattern_side_row.end(), in.side_row))
    make_pattern(in);
  std::fill(sys.val.begin(), sys.val.end(), 0.0);
  std::fill(sys.raw.begin(), sys.raw.end(), 0.0);
  for (int r = 0; r < sys.n; ++r) {
    const int d = sys.domain[r];
    const bool usable = diag[d] > 0.0 && std::isfinite(diag[d]);
    const double s = usable ? 1.0 / std::sqrt(diag[d]) : 1.0;
    sys.val[diag_entry[r]] = 1.0;
    sys.raw[diag_entry[r]] = usable ? diag[d] : 1.0;
    double b = 0.0;
    if (usable) {
      b = is_steady(in, d) ? 0.0 : in.volume[d] * in.storage[d] / dt * in.p_old[d];
      if (in.source) b += in.source[d];
      for (int k = in.first[d]; k < in.first[d + 1]; ++k) {
        const double c = in.cond[k];
        if (c == 0.0) continue;
        if (in.side_row[k] == KNOWN_PRESSURE) {
          b += c * in.side_known[k];
        } else {
          // (the row across is the identity, scale 1, if its diagonal is unusable)
          const double sk = side_diag[k] > 0.0 ? 1.0 / std::sqrt(side_diag[k]) : 1.0;
          sys.val[side_entry[k]] -= c * s * sk;
          sys.raw[side_entry[k]] -= c;
        }
      }
      b *= s;
    } else {
      b = in.p_old[d]; // an unusable row keeps its pressure: 1 * P = P_old
    }
    sys.rhs[r] = b;
    sys.scale[r] = s;
    sys.guess[r] = in.p_old[d] / s;
  }
  return sys;
}

PressureSystem assemble_pressure_system(const PressureSystemInput &in, double dt,
                                        const std::vector<double> &diag, const double *side_diag)
{
  PressureAssembler a;
  return a.assemble(in, dt, diag, side_diag);
}

void unscale_solution(const PressureSystem &sys, const std::vector<double> &y, double *p)
{
  for (int r = 0; r < sys.n; ++r) p[sys.domain[r]] = sys.scale[r] * y[r];
}

double relative_residual(const PressureSystem &sys, const std::vector<double> &y)
{
  double rr = 0.0, bb = 0.0;
  for (int r = 0; r < sys.n; ++r) {
    double ax = 0.0;
    for (int e = sys.ptr[r]; e < sys.ptr[r + 1]; ++e) ax += sys.val[e] * y[sys.col[e] - sys.row0];
    rr += (sys.rhs[r] - ax) * (sys.rhs[r] - ax);
    bb += sys.rhs[r] * sys.rhs[r];
  }
  return bb > 0.0 ? std::sqrt(rr / bb) : std::sqrt(rr);
}

} // namespace pipedomain
