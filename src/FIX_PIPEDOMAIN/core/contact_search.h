/* FIX_PIPEDOMAIN core: pairs of disks within a radius-aware distance,
   |x_i - x_j| <= (r_i + r_j)(1 + tol), found with a uniform cell grid in O(n). */

#ifndef PIPEDOMAIN_CONTACT_SEARCH_H
#define PIPEDOMAIN_CONTACT_SEARCH_H

#include <utility>
#include <vector>

namespace pipedomain {

// Pairs (i, j), i < j, over n disks given as flat arrays; coordinates are 2D.
std::vector<std::pair<int, int>> find_close_pairs(int n, const double *x, const double *y,
                                                  const double *r, double tol);

} // namespace pipedomain

#endif
