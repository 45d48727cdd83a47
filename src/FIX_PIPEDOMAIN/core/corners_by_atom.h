/* FIX_PIPEDOMAIN core: the domains' corners grouped by the particle at the corner, so that
   Eq. 1 can be summed per particle (a gather) instead of added corner by corner into the
   particles' rows (a scatter).

   A scatter loads, adds and stores a particle's row once per corner, in whatever order the
   domains visit it, and needs the rows cleared first; the gather keeps the sums in registers
   and writes each row once, every row. A particle's corners are kept in the order of their
   sides (the order in which a scatter over the domains adds them), so both give the same
   doubles. */

#ifndef PIPEDOMAIN_CORNERS_BY_ATOM_H
#define PIPEDOMAIN_CORNERS_BY_ATOM_H

#include <vector>

namespace pipedomain {

// Particle i's corners are c = first[i] .. first[i + 1] - 1; corner c: where the particles
// before and after i on the cycle of domain[c] are in the positions' array (3 doubles per
// particle: the index times 3, which saves the sum an address computation per load), and where
// i's contact points sit on the segments to them (R_i / (R_i + R_prev), R_i / (R_i + R_next):
// corner_segment_xy's fractions).
struct CornersByAtom {
  std::vector<int> first;
  std::vector<int> prev_x, next_x, domain; // prev_x = 3 * the particle's index
  std::vector<double> frac_prev, frac_next;
  std::vector<int> fill; // scratch of the grouping

  // From the domain cycles (domain d's sides dom_first[d] .. dom_first[d + 1] - 1, side k at
  // particle side_atom[k] < natoms) and each side's fractions at its particle; a particle
  // without corners gets an empty group. The grouping follows the local indices: a caller
  // redoes it where they moved (two passes over the sides, without arithmetic).
  void build(int natoms, int ndomains, const int *dom_first, const int *side_atom,
             const double *side_frac_prev, const double *side_frac_next);
  bool built_for(int natoms) const { return first.size() == static_cast<std::size_t>(natoms) + 1; }
};

// Row i of out (4 doubles: the sum of the pressures at its corners, their count, the force
// (x, y)) for every particle i < natoms, from the positions x (3 doubles per particle) and the
// domains' pressures. Every row is written.
void corner_sums(const CornersByAtom &corners, int natoms, const double *x, const double *pressure,
                 double *out);

} // namespace pipedomain

#endif
