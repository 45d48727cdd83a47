// The planarity test carried over between builds (planarity_cache.h): the clearance against a
// brute-force computation over all pairs of edges, no edge dropped while every vertex stays
// within the cache's reach of it (0.45 of it) nor up to just under half of it (the bound of
// the proof), the bound's tightness on two parallel edges, and the cache saying "holds" only
// where the full test keeps every edge (moved, reordered, thinned, grown graphs).
#include "contact_search.h"
#include "disk_packing.h"
#include "planarity_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace pipedomain;

namespace {

struct Graph {
  std::vector<std::int64_t> tag;
  std::vector<double> x, y;
  std::vector<GraphEdge> edges;
  std::vector<EdgeRank> rank;
  void add_edge(int u, int v)
  {
    edges.push_back({std::min(u, v), std::max(u, v)});
    rank.push_back({std::hypot(x[v] - x[u], y[v] - y[u]), edges.size()});
  }
};

// touching disks of a random packing, bonded: planar by construction
Graph packing_graph(int seed)
{
  PackingSpec s;
  s.xhi = 0.4;
  s.yhi = 0.4;
  s.seed = seed;
  const auto disks = pack_disks(s);
  std::vector<double> r;
  Graph g;
  for (const auto &d : disks) {
    g.tag.push_back(static_cast<std::int64_t>(g.x.size()) + 1);
    g.x.push_back(d.x);
    g.y.push_back(d.y);
    r.push_back(d.r);
  }
  for (auto p :
       find_close_pairs(static_cast<int>(g.x.size()), g.x.data(), g.y.data(), r.data(), 1e-6))
    g.add_edge(p.first, p.second);
  return g;
}

double point_segment(double px, double py, double ax, double ay, double bx, double by)
{
  const double ex = bx - ax, ey = by - ay;
  const double t = std::clamp(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  return std::hypot(px - ax - t * ex, py - ay - t * ey);
}

// the least of 2 h, every length, every distance between edges without a shared vertex and,
// at every shared vertex, the shorter length times the sine of half the angle (by atan2)
double brute_clearance(const Graph &g, double h)
{
  double c = 2.0 * h;
  const auto &x = g.x, &y = g.y;
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const GraphEdge e = g.edges[i];
    const double le = std::hypot(x[e.v] - x[e.u], y[e.v] - y[e.u]);
    c = std::min(c, le);
    for (std::size_t j = i + 1; j < g.edges.size(); ++j) {
      const GraphEdge f = g.edges[j];
      const int shared = e.u == f.u || e.u == f.v ? e.u : (e.v == f.u || e.v == f.v ? e.v : -1);
      if (shared < 0) {
        c = std::min({c, point_segment(x[e.u], y[e.u], x[f.u], y[f.u], x[f.v], y[f.v]),
                      point_segment(x[e.v], y[e.v], x[f.u], y[f.u], x[f.v], y[f.v]),
                      point_segment(x[f.u], y[f.u], x[e.u], y[e.u], x[e.v], y[e.v]),
                      point_segment(x[f.v], y[f.v], x[e.u], y[e.u], x[e.v], y[e.v])});
        continue;
      }
      const int a = e.u == shared ? e.v : e.u, b = f.u == shared ? f.v : f.u;
      const double ta = std::atan2(y[a] - y[shared], x[a] - x[shared]);
      const double tb = std::atan2(y[b] - y[shared], x[b] - x[shared]);
      double angle = std::fabs(ta - tb);
      angle = std::min(angle, 2.0 * M_PI - angle);
      const double lf = std::hypot(x[f.v] - x[f.u], y[f.v] - y[f.u]);
      c = std::min(c, std::min(le, lf) * std::sin(0.5 * angle));
    }
  }
  return c;
}

// every vertex moved by `by` in a random direction
Graph moved(const Graph &g, double by, std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> turn(0.0, 2.0 * M_PI);
  Graph m = g;
  for (std::size_t v = 0; v < g.x.size(); ++v) {
    const double a = turn(rng);
    m.x[v] += by * std::cos(a);
    m.y[v] += by * std::sin(a);
  }
  return m;
}

bool all_kept(const Graph &g)
{
  const auto rep = make_planar(g.x, g.y, g.edges, g.rank);
  return std::all_of(rep.kept.begin(), rep.kept.end(), [](char k) {
    return k != 0;
  });
}

} // namespace

TEST(PlanarityClearance, BelowEveryPairsClearanceAndWithinSevenTenthsOfIt)
{
  for (int seed : {1, 2}) {
    const Graph g = packing_graph(seed);
    ASSERT_GT(g.edges.size(), 400u);
    for (double h : {1e-4, 1e-3, 1e-2}) {
      PlanarityBuffers buf;
      const auto rep = make_planar(g.x, g.y, g.edges, g.rank, buf, h);
      const double brute = brute_clearance(g, h);
      EXPECT_GT(rep.clearance, 0.0);
      EXPECT_LE(rep.clearance, brute * (1.0 + 1e-12)) << "seed " << seed << " h " << h;
      // the bound at a shared vertex is at least 1 / sqrt(2) of the sine of half the angle
      EXPECT_GE(rep.clearance, 0.7 * brute) << "seed " << seed << " h " << h;
      // the margin does not change which edges are kept
      EXPECT_EQ(rep.kept, make_planar(g.x, g.y, g.edges, g.rank).kept);
    }
  }
}

TEST(PlanarityClearance, NoEdgeDroppedWhileEveryVertexStaysWithinHalfOfIt)
{
  std::mt19937_64 rng(5);
  const Graph g = packing_graph(3);
  PlanarityBuffers buf;
  const double c = make_planar(g.x, g.y, g.edges, g.rank, buf, 0.02).clearance;
  ASSERT_GT(c, 0.0);
  for (int trial = 0; trial < 100; ++trial) {
    EXPECT_TRUE(all_kept(moved(g, PlanarityCache::REACH * c, rng))) << "trial " << trial;
    EXPECT_TRUE(all_kept(moved(g, 0.4999 * c, rng))) << "trial " << trial;
  }
  // a graph with a crossing has no clearance
  Graph crossing = g;
  crossing.add_edge(0, static_cast<int>(g.x.size()) - 1);
  EXPECT_EQ(make_planar(crossing.x, crossing.y, crossing.edges, crossing.rank, buf, 0.02).clearance,
            0.0);
}

// Two parallel unit edges d apart: the clearance is d, and each moving the cache's reach
// towards the other keeps both, while moving d / 2 each makes them meet: the full test drops
// one, and the cache does not claim the old answer.
TEST(PlanarityClearance, TwoParallelEdgesMeetJustPastHalfOfItEach)
{
  const double d = 0.1;
  Graph g;
  for (double px : {0.0, 1.0})
    for (double py : {0.0, d}) {
      g.tag.push_back(static_cast<std::int64_t>(g.x.size()) + 1);
      g.x.push_back(px);
      g.y.push_back(py);
    }
  g.add_edge(0, 2);
  g.add_edge(1, 3);
  PlanarityBuffers buf;
  const auto rep = make_planar(g.x, g.y, g.edges, g.rank, buf, 1.0);
  EXPECT_NEAR(rep.clearance, d, 1e-15);
  PlanarityCache cache;
  cache.remember(g.tag, g.x, g.y, g.edges, rep.clearance);
  Graph near = g, meet = g;
  const double reach = 0.9999 * PlanarityCache::REACH * d; // (not at it: round-off)
  for (int v : {0, 2}) near.y[v] += reach, meet.y[v] += 0.5 * d;
  for (int v : {1, 3}) near.y[v] -= reach, meet.y[v] -= 0.5 * d;
  EXPECT_TRUE(cache.holds_for(near.tag, near.x, near.y, near.edges));
  EXPECT_TRUE(all_kept(near));
  EXPECT_FALSE(all_kept(meet)); // they overlap: one goes
  EXPECT_FALSE(cache.holds_for(meet.tag, meet.x, meet.y, meet.edges));
}

// Graphs derived from the remembered one at random: moved by up to 0.6 C, some edges removed,
// the vertices or the edges reordered, an edge added or doubled. Wherever the cache says it holds,
// the full test keeps every edge; and it does say so for the thinned, reordered graphs within
// its reach.
TEST(PlanarityCache, HoldsOnlyWhereTheFullTestKeepsEveryEdge)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Graph g = packing_graph(4);
  PlanarityBuffers buf;
  const double c = make_planar(g.x, g.y, g.edges, g.rank, buf, 0.02).clearance;
  ASSERT_GT(c, 0.0);
  PlanarityCache cache;
  cache.remember(g.tag, g.x, g.y, g.edges, c);
  const int nv = static_cast<int>(g.x.size());
  int held = 0, refused = 0;
  for (int trial = 0; trial < 360; ++trial) {
    // 0 moved, 1 thinned, 2 reordered, 3 edge added, 4 doubled, 5 thinned and the edges in
    // another order (LAMMPS fills a deleted bond's slot with the list's last one)
    const int kind = trial % 6;
    const double reach = PlanarityCache::REACH * c;
    const double by = (trial % 3 == 0 ? 0.6 * c : reach) * uniform(rng);
    Graph m = moved(g, by, rng);
    if (kind >= 1) { // every tenth edge gone (a bond broke)
      Graph t = m;
      t.edges.clear();
      t.rank.clear();
      for (std::size_t e = 0; e < m.edges.size(); ++e)
        if (uniform(rng) > 0.1) t.add_edge(m.edges[e].u, m.edges[e].v);
      m = t;
    }
    if (kind == 2) { // LAMMPS sorted its atoms: the same graph in another vertex order
      std::vector<int> perm(nv), where(nv);
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), rng);
      Graph r;
      for (int n = 0; n < nv; ++n) {
        where[perm[n]] = n;
        r.tag.push_back(m.tag[perm[n]]);
        r.x.push_back(m.x[perm[n]]);
        r.y.push_back(m.y[perm[n]]);
      }
      for (const auto &e : m.edges) r.add_edge(where[e.u], where[e.v]);
      m = r;
    }
    if (kind == 3) { // a pipe that was not there: it may cross others
      int u = 0, v = 0;
      auto absent = [&](int a, int b) {
        return a != b && std::none_of(g.edges.begin(), g.edges.end(), [&](const GraphEdge &e) {
                 return e.u == std::min(a, b) && e.v == std::max(a, b);
               });
      };
      do {
        u = static_cast<int>(uniform(rng) * nv);
        v = static_cast<int>(uniform(rng) * nv);
      } while (!absent(u, v));
      m.add_edge(u, v);
    }
    if (kind == 4) m.add_edge(m.edges[7].u, m.edges[7].v); // the same pair twice
    if (kind == 5) std::shuffle(m.edges.begin(), m.edges.end(), rng);
    const bool holds = cache.holds_for(m.tag, m.x, m.y, m.edges);
    if (holds) { EXPECT_TRUE(all_kept(m)) << "trial " << trial; }
    if (kind == 3 || kind == 4) { EXPECT_FALSE(holds) << "trial " << trial; }
    if ((kind <= 2 || kind == 5) && by < reach) { EXPECT_TRUE(holds) << "trial " << trial; }
    if (by > reach) { // every vertex moved by `by`
      EXPECT_FALSE(holds) << "trial " << trial;
    }
    (holds ? held : refused) += 1;
  }
  EXPECT_GT(held, 50);
  EXPECT_GT(refused, 50);
  // nothing is carried over from a test that measured no clearance
  cache.remember(g.tag, g.x, g.y, g.edges, 0.0);
  EXPECT_FALSE(cache.holds_for(g.tag, g.x, g.y, g.edges));
}
