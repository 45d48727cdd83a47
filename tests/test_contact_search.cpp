// Cell-grid pair search against brute force on random disks.
#include "contact_search.h"

#include <gtest/gtest.h>

#include <random>

TEST(ContactSearch, MatchesBruteForce)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1), ur(0.01, 0.03);
  const int n = 800;
  std::vector<double> x(n), y(n), r(n);
  for (int i = 0; i < n; ++i) {
    x[i] = u(rng);
    y[i] = u(rng) * 0.5 - 3.0; // negative coordinates too
    r[i] = ur(rng);
  }
  const double tol = 0.05;
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dx = x[j] - x[i], dy = y[j] - y[i], reach = (r[i] + r[j]) * (1 + tol);
      if (dx * dx + dy * dy <= reach * reach) brute.emplace_back(i, j);
    }
  EXPECT_GT(brute.size(), 100u);
  EXPECT_EQ(pipedomain::find_close_pairs(n, x.data(), y.data(), r.data(), tol), brute);
}
