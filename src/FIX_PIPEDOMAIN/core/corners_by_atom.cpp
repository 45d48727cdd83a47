#include "corners_by_atom.h"

#include "fluid_force.h"
#include "group_by_key.h"

namespace pipedomain {

namespace {
  struct Corner {
    int prev_x, next_x, domain;
    double frac_prev, frac_next;
  };
} // namespace

void CornersByAtom::build(int natoms, int ndomains, const int *dom_first, const int *side_atom,
                          const double *side_frac_prev, const double *side_frac_next)
{
  // the sides grouped by their particle, each group in side order (the grouping is stable)
  auto each_corner = [&](auto &&emit) {
    for (int d = 0; d < ndomains; ++d) {
      const int k0 = dom_first[d], k1 = dom_first[d + 1];
      for (int k = k0; k < k1; ++k) {
        const int w = side_atom[k == k0 ? k1 - 1 : k - 1], v = side_atom[k + 1 == k1 ? k0 : k + 1];
        emit(side_atom[k], Corner{3 * w, 3 * v, d, side_frac_prev[k], side_frac_next[k]});
      }
    }
  };
  count_groups(natoms, each_corner, first, fill);
  const int n = first[natoms];
  prev_x.resize(n);
  next_x.resize(n);
  domain.resize(n);
  frac_prev.resize(n);
  frac_next.resize(n);
  place_groups(each_corner, fill, [&](int c, const Corner &corner) {
    prev_x[c] = corner.prev_x;
    next_x[c] = corner.next_x;
    domain[c] = corner.domain;
    frac_prev[c] = corner.frac_prev;
    frac_next[c] = corner.frac_next;
  });
}

void corner_sums(const CornersByAtom &corners, int natoms, const double *x, const double *pressure,
                 double *out)
{
  const int *first = corners.first.data(), *pw = corners.prev_x.data(), *pv = corners.next_x.data(),
            *dom = corners.domain.data();
  const double *tw = corners.frac_prev.data(), *tv = corners.frac_next.data();
  for (int i = 0; i < natoms; ++i) {
    const Vec2 xu = load_xy(x + 3 * i);
    // the pressures and the pressure-weighted segments summed (force_of_segment_sum)
    double pressures = 0.0;
    Vec2 segments = {0.0, 0.0};
    for (int c = first[i]; c < first[i + 1]; ++c) {
      const double p = pressure[dom[c]];
      pressures += p;
      segments += p * corner_segment_xy(load_xy(x + pw[c]), xu, load_xy(x + pv[c]), tw[c], tv[c]);
    }
    store_xy(out + 4 * i, Vec2{pressures, static_cast<double>(first[i + 1] - first[i])});
    store_xy(out + 4 * i + 2, force_of_segment_sum(segments));
  }
}

} // namespace pipedomain
