// The planarity test's pair filter four pairs at a time (cell_pairs.h): the same candidates,
// in the same order, as the one-pair filter, on random cells with shared vertices, touching
// and nested boxes, signed zeros and NaN boxes.
#include "cell_pairs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

using namespace pipedomain;

namespace {

// a cell (cx, cy) of n entries: boxes on a coarse lattice of coordinates (so that edges
// touch, nest and coincide), vertices from a few (so that pairs share them), lower-left
// cells at or below and left of the cell, as every entry of a cell's list has
std::vector<CellEntry> random_cell(std::mt19937_64 &rng, int n, std::uint32_t cx, std::uint32_t cy)
{
  std::uniform_int_distribution<int> coord(-4, 4), vertex(0, 9), coin(0, 19);
  const float special[] = {NAN, 0.0f, -0.0f, INFINITY, -INFINITY};
  std::vector<CellEntry> cell(n);
  for (int k = 0; k < n; ++k) {
    CellEntry &e = cell[k];
    for (int side = 0; side < 2; ++side) {
      float a = 0.25f * coord(rng), b = 0.25f * coord(rng);
      if (a > b) std::swap(a, b);
      e.box[2 * side] = a;
      e.box[2 * side + 1] = b;
    }
    if (coin(rng) == 0) e.box[coin(rng) % 4] = special[coin(rng) % 5];
    e.cx = cx - static_cast<std::uint32_t>(coin(rng) % 2);
    e.cy = cy - static_cast<std::uint32_t>(coin(rng) % 2);
    e.edge = k;
    e.u = vertex(rng);
    e.v = vertex(rng);
  }
  return cell;
}

} // namespace

TEST(CellPairs, LanesGiveTheOnePairFiltersCandidatesInOrder)
{
  std::mt19937_64 rng(20261225);
  std::uniform_int_distribution<int> size(0, 37);
  CellLanes lanes;
  long candidates = 0, pairs = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::uint32_t cx = 5 + trial % 3, cy = 7 + trial % 2;
    const std::vector<CellEntry> cell = random_cell(rng, size(rng), cx, cy);
    const CellEntry *g0 = cell.data(), *g1 = cell.data() + cell.size();
    std::vector<std::pair<int, int>> expected, got;
    for (int i = 0; i < static_cast<int>(cell.size()); ++i)
      for (int j = i + 1; j < static_cast<int>(cell.size()); ++j) {
        ++pairs;
        if (candidate_pair(cell[i], cell[j], cx, cy)) expected.push_back({i, j});
      }
    for_candidate_pairs(g0, g1, cx, cy, lanes, [&](int i, int j) {
      got.push_back({i, j});
    });
    ASSERT_EQ(got, expected) << "trial " << trial << ", " << cell.size() << " entries";
    candidates += static_cast<long>(expected.size());
  }
  // the cells must exercise both answers often
  EXPECT_GT(candidates, pairs / 20);
  EXPECT_LT(candidates, pairs / 2);
}

TEST(CellPairs, NaNAndSignedZeroBoxesDecideAsStdMinAndMax)
{
  // std::max(a, b) keeps a where b is NaN and std::min(a, b) likewise: a box whose upper x is
  // NaN meets one that covers its lower x when it is the second of the pair, and not when it
  // is the first. The lanes must take the operands in that order.
  CellEntry p{{0.0f, NAN, 0.0f, 1.0f}, 0, 0, 0, 0, 1};
  CellEntry q{{-1.0f, 2.0f, 0.0f, 1.0f}, 0, 0, 1, 2, 3};
  const CellEntry r{{-0.0f, 0.0f, -0.0f, 0.0f}, 0, 0, 2, 4, 5}; // a point at -0 meets +0
  const std::vector<CellEntry> orders[] = {{p, q, r, q, p}, {q, p, r, p, q}, {r, p, q, r, p}};
  CellLanes lanes;
  for (const auto &cell : orders) {
    std::vector<std::pair<int, int>> expected, got;
    for (int i = 0; i < 5; ++i)
      for (int j = i + 1; j < 5; ++j)
        if (candidate_pair(cell[i], cell[j], 0, 0)) expected.push_back({i, j});
    for_candidate_pairs(cell.data(), cell.data() + 5, 0, 0, lanes, [&](int i, int j) {
      got.push_back({i, j});
    });
    EXPECT_EQ(got, expected);
  }
  EXPECT_TRUE(candidate_pair(p, q, 0, 0) != candidate_pair(q, p, 0, 0));
}
