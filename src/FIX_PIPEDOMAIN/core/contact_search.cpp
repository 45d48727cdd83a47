#include "contact_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace pipedomain {

std::vector<std::pair<int, int>> find_close_pairs(int n, const double *x, const double *y,
                                                  const double *r, double tol)
{
  std::vector<std::pair<int, int>> pairs;
  if (n < 2) return pairs;
  double rmax = 0.0, xmin = x[0], ymin = y[0];
  for (int i = 0; i < n; ++i) {
    rmax = std::max(rmax, r[i]);
    xmin = std::min(xmin, x[i]);
    ymin = std::min(ymin, y[i]);
  }
  const double cell = std::max(2.0 * rmax * (1.0 + tol), 1e-300);
  auto key = [](std::int64_t cx, std::int64_t cy) {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^
                                     static_cast<std::uint32_t>(cy));
  };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  grid.reserve(n);
  std::vector<std::int64_t> cx(n), cy(n);
  for (int i = 0; i < n; ++i) {
    cx[i] = static_cast<std::int64_t>(std::floor((x[i] - xmin) / cell));
    cy[i] = static_cast<std::int64_t>(std::floor((y[i] - ymin) / cell));
    grid[key(cx[i], cy[i])].push_back(i);
  }
  for (int i = 0; i < n; ++i) {
    for (std::int64_t ox = -1; ox <= 1; ++ox)
      for (std::int64_t oy = -1; oy <= 1; ++oy) {
        auto it = grid.find(key(cx[i] + ox, cy[i] + oy));
        if (it == grid.end()) continue;
        for (int j : it->second) {
          if (j <= i) continue;
          const double dx = x[j] - x[i], dy = y[j] - y[i], reach = (r[i] + r[j]) * (1.0 + tol);
          if (dx * dx + dy * dy <= reach * reach) pairs.emplace_back(i, j);
        }
      }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

} // namespace pipedomain
