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

PressureSystem assemble_pressure_system(const PressureSystemInput &in, double dt,
                                        const std::vector<double> &diag, const double *side_diag)
{
  PressureSystem sys;
  bool first_row = true;
  // rows in their global order, whatever the order of the domains here
  std::vector<std::pair<std::int64_t, int>> order;
  for (int d = 0; d < in.n; ++d)
    if (in.row[d] != KNOWN_PRESSURE) order.push_back({in.row[d], d});
  std::sort(order.begin(), order.end());
  struct Entry {
    std::int64_t col;
    double scaled, raw;
    bool operator<(const Entry &o) const
    {
      return col < o.col || (col == o.col && scaled < o.scaled);
    }
  };
  std::vector<Entry> entries;
  for (const auto &[r, d] : order) {
    if (first_row) sys.row0 = r;
    first_row = false;
    if (r != sys.row0 + sys.n) throw std::invalid_argument("pressure system: rows not contiguous");
    const bool usable = diag[d] > 0.0 && std::isfinite(diag[d]);
    const double s = usable ? 1.0 / std::sqrt(diag[d]) : 1.0;
    double b = 0.0;
    entries.assign(1, {r, 1.0, usable ? diag[d] : 1.0});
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
          entries.push_back({in.side_row[k], -c * s * sk, -c});
        }
      }
      b *= s;
    } else {
      b = in.p_old[d]; // an unusable row keeps its pressure: 1 * P = P_old
    }
    // columns in order, one entry per neighbour (two domains may share several pipes)
    std::sort(entries.begin(), entries.end());
    for (std::size_t e = 0; e < entries.size(); ++e) {
      if (e > 0 && entries[e].col == entries[e - 1].col) {
        sys.val.back() += entries[e].scaled;
        sys.raw.back() += entries[e].raw;
        continue;
      }
      sys.col.push_back(entries[e].col);
      sys.val.push_back(entries[e].scaled);
      sys.raw.push_back(entries[e].raw);
    }
    sys.ptr.push_back(static_cast<int>(sys.col.size()));
    sys.rhs.push_back(b);
    sys.scale.push_back(s);
    sys.guess.push_back(in.p_old[d] / s);
    sys.domain.push_back(d);
    ++sys.n;
  }
  return sys;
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
