// Faces of the bond graph: exact areas and counts on lattices, Euler's relation and area
// closure on a random packing, the planarity rule, degenerate graphs, cycle identity and
// the stitching of faces that span MPI ranks.
#include "contact_search.h"
#include "disk_packing.h"
#include "domain_network.h"
#include "face_identity.h"
#include "face_stitching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

using namespace pipedomain;

namespace {

struct Graph {
  std::vector<double> x, y, r;
  std::vector<GraphEdge> edges;
  std::vector<EdgeRank> rank;
  void add_vertex(double px, double py, double pr = 1.0)
  {
    x.push_back(px);
    y.push_back(py);
    r.push_back(pr);
  }
  void add_edge(int u, int v)
  {
    const double d = std::hypot(x[v] - x[u], y[v] - y[u]);
    edges.push_back({u, v});
    rank.push_back({d / (r[u] + r[v]), static_cast<std::uint64_t>(edges.size())});
  }
  void bond_touching(double tol)
  {
    for (auto p : find_close_pairs(static_cast<int>(x.size()), x.data(), y.data(), r.data(), tol))
      add_edge(p.first, p.second);
  }
  DomainNetwork network(const VoidRule &rule = {}) const
  {
    return build_domain_network(x, y, edges, rank, rule);
  }
};

// Rows along x, every other row shifted by R: equal disks, each touching six.
Graph hex_lattice(int nx, int ny, double R, double x0 = 0.0, double y0 = 0.0)
{
  Graph g;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      g.add_vertex(x0 + 2 * R * i + (j % 2) * R, y0 + std::sqrt(3.0) * R * j, R);
  g.bond_touching(1e-9);
  return g;
}

double sum_area(const DomainNetwork &n, FaceClass c)
{
  double a = 0.0;
  for (int f = 0; f < n.faces.num_faces(); ++f)
    if (n.face_class[f] == c) a += n.geometry[f].area;
  return a;
}

// Euler for a plane graph with C components: V - E + F = 1 + C, F counting one unbounded
// face; every component with an edge contributes one outer cycle.
void expect_euler(const Graph &g, const DomainNetwork &n)
{
  const int V = static_cast<int>(g.x.size()), E = static_cast<int>(n.edges.size());
  const int bounded = n.domains + n.cavities;
  EXPECT_EQ(V - E + (bounded + 1), 1 + n.components);
}

} // namespace

TEST(PolygonGeometry, SquareFarFromOriginKeepsDigits)
{
  const double x[] = {1e3, 1e3 + 1e-2, 1e3 + 1e-2, 1e3},
               y[] = {-5e2, -5e2, -5e2 + 1e-2, -5e2 + 1e-2};
  const auto g = polygon_geometry(4, x, y);
  // exact area of the rectangle the rounded inputs describe (differences of nearby doubles
  // are exact); a shoelace sum about the origin would be off by ~1e3 * 5e2 * eps = 1e-10
  const double exact = (x[1] - x[0]) * (y[2] - y[1]);
  EXPECT_NEAR(g.area, exact, 1e-20);
  EXPECT_NEAR(g.cx, 1e3 + 5e-3, 1e-12);
  EXPECT_NEAR(g.cy, -5e2 + 5e-3, 1e-12);
  EXPECT_NEAR(g.perimeter, 2 * (x[1] - x[0]) + 2 * (y[2] - y[1]), 1e-17);
  const double xr[] = {x[3], x[2], x[1], x[0]}, yr[] = {y[3], y[2], y[1], y[0]};
  EXPECT_NEAR(polygon_geometry(4, xr, yr).area, -exact, 1e-20);
}

// What the parallel build classifies faces by (classify_polygon: the area and a perimeter
// bound, the perimeter only for nearly flat faces) against classify_face of the full geometry:
// random star polygons, the same flattened towards zero area (down to 1e-18 of the
// perimeter squared, either side of the 1e-12 threshold), trees walked both ways (area 0), and
// each in both orientations. The classes must agree, and the areas to the bit.
TEST(PolygonGeometry, ClassFromAreaAndPerimeterBoundIsTheFullGeometrysClass)
{
  std::srand(5);
  auto uniform = [] {
    return std::rand() / (RAND_MAX + 1.0);
  };
  VoidRule rule;
  rule.max_vertices = 8;
  rule.max_area = 0.5;
  int flat = 0, checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = 3 + trial % 10;
    const double squash = trial % 4 == 0 ? std::pow(10.0, -18.0 * uniform()) : 1.0;
    std::vector<double> x(n), y(n);
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * (k + 0.8 * uniform()) / n, r = 0.2 + uniform();
      x[k] = 1e3 + r * std::cos(a);
      y[k] = -5e2 + squash * r * std::sin(a);
    }
    if (trial % 7 == 0) // a path walked out and back: the outside of a tree
      for (int k = 0; k < n / 2; ++k) {
        x[n - 1 - k] = x[k + 1];
        y[n - 1 - k] = y[k + 1];
      }
    for (int dir = 0; dir < 2; ++dir) {
      if (dir) {
        std::reverse(x.begin(), x.end());
        std::reverse(y.begin(), y.end());
      }
      const PolygonGeometry g = polygon_geometry(n, x.data(), y.data());
      ASSERT_EQ(polygon_area(n, x.data(), y.data()).area, g.area);
      EXPECT_EQ(classify_polygon(n, x.data(), y.data(), rule),
                classify_face(n, g.area, g.perimeter, rule))
          << "trial " << trial << " area " << g.area << " perimeter " << g.perimeter;
      flat += g.area <= 1e-12 * g.perimeter * g.perimeter;
      ++checked;
    }
  }
  EXPECT_GT(flat, 500); // the threshold is exercised
  EXPECT_GT(checked - flat, 3000);
}

TEST(DomainNetwork, HexLatticeTrianglesExact)
{
  const int nx = 20, ny = 15;
  const double R = 0.0125;
  const Graph g = hex_lattice(nx, ny, R);
  const auto n = g.network();
  // between two rows of nx disks: nx - 1 triangles pointing up and nx - 1 pointing down
  EXPECT_EQ(n.domains, (ny - 1) * 2 * (nx - 1));
  EXPECT_EQ(n.cavities, 0);
  EXPECT_EQ(n.outer, 1);
  for (int f = 0; f < n.faces.num_faces(); ++f)
    if (n.face_class[f] == DOMAIN) {
      EXPECT_EQ(n.faces.size(f), 3);
      EXPECT_NEAR(n.geometry[f].area, std::sqrt(3.0) * R * R, 1e-12 * R * R);
    }
  expect_euler(g, n);
  EXPECT_NEAR(sum_area(n, DOMAIN), -sum_area(n, OUTER), 1e-12 * sum_area(n, DOMAIN));
  // every edge separates two faces; the outer rim edges are boundary pipes
  EXPECT_EQ(n.pipes, static_cast<int>(n.edges.size()));
  EXPECT_EQ(n.boundary_pipes, 2 * (nx - 1) + 2 * (ny - 1));
}

TEST(DomainNetwork, SquareLatticeSquaresExact)
{
  const int nx = 12, ny = 9;
  const double R = 0.01;
  Graph g;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) g.add_vertex(2 * R * i, 2 * R * j, R);
  g.bond_touching(1e-9);
  const auto n = g.network();
  EXPECT_EQ(n.domains, (nx - 1) * (ny - 1));
  for (int f = 0; f < n.faces.num_faces(); ++f)
    if (n.face_class[f] == DOMAIN) {
      EXPECT_EQ(n.faces.size(f), 4);
      EXPECT_NEAR(n.geometry[f].area, 4 * R * R, 1e-12 * R * R);
    }
  expect_euler(g, n);
}

TEST(DomainNetwork, LatticeWithHoleHasOneCavity)
{
  const int nx = 80, ny = 90;
  const double R = 1.0, xc = 80.0, yc = 78.0, rh = 25.0;
  Graph full = hex_lattice(nx, ny, R), g;
  for (std::size_t k = 0; k < full.x.size(); ++k)
    if (std::hypot(full.x[k] - xc, full.y[k] - yc) > rh) g.add_vertex(full.x[k], full.y[k], R);
  g.bond_touching(1e-9);
  const auto n = g.network();
  ASSERT_EQ(n.cavities, 1);
  int cavity = -1;
  for (int f = 0; f < n.faces.num_faces(); ++f) {
    if (n.face_class[f] == DOMAIN) { EXPECT_NEAR(n.geometry[f].area, std::sqrt(3.0), 1e-12); }
    if (n.face_class[f] == CAVITY) cavity = f;
  }
  // the hole is a polygon through the rim centres: between the circle of the removed
  // centres and that circle grown by one spacing
  const double a = n.geometry[cavity].area;
  EXPECT_GT(a, M_PI * rh * rh);
  EXPECT_LT(a, M_PI * (rh + 2 * R) * (rh + 2 * R));
  EXPECT_GT(n.faces.size(cavity), 60);
  expect_euler(g, n);
  EXPECT_NEAR(sum_area(n, DOMAIN) + sum_area(n, CAVITY), -sum_area(n, OUTER),
              1e-12 * sum_area(n, DOMAIN));
  // the cavity's rim: each of its edges is a boundary pipe, like the outer rim
  int rim = 0;
  for (std::size_t k = 0; k < n.edges.size(); ++k)
    rim += (n.left[k] == cavity) + (n.right[k] == cavity);
  EXPECT_EQ(rim, n.faces.size(cavity));
  EXPECT_EQ(n.boundary_pipes, rim + 2 * (nx - 1) + 2 * (ny - 1));
}

TEST(DomainNetwork, RandomPackingEulerAndAreaClosure)
{
  for (int seed : {1, 2, 3}) {
    PackingSpec s;
    s.xhi = 0.5;
    s.yhi = 0.5;
    s.seed = seed;
    Graph g;
    for (const auto &d : pack_disks(s)) g.add_vertex(d.x, d.y, d.r);
    g.bond_touching(1e-6);
    const auto n = g.network();
    expect_euler(g, n);
    const double ad = sum_area(n, DOMAIN), ac = sum_area(n, CAVITY), ao = sum_area(n, OUTER);
    EXPECT_NEAR(ad + ac, -ao, 1e-12 * ad) << "seed " << seed;
    // packings of touching disks are planar by construction: nothing to drop
    EXPECT_EQ(n.planarity.conflicts, 0);
    int largest = 0;
    for (int f = 0; f < n.faces.num_faces(); ++f)
      if (n.face_class[f] == DOMAIN) {
        EXPECT_GT(n.geometry[f].area, 0.0);
        largest = std::max(largest, n.faces.size(f));
      }
    EXPECT_LE(largest, VoidRule().max_vertices);
    EXPECT_GT(n.domains, 300);
  }
}

TEST(DomainNetwork, DegenerateGraphs)
{
  Graph g;
  // unit square 0-3 with a dangling particle 4 inside, attached to 0
  g.add_vertex(0, 0);
  g.add_vertex(1, 0);
  g.add_vertex(1, 1);
  g.add_vertex(0, 1);
  g.add_vertex(0.3, 0.3);
  g.add_edge(0, 1);
  g.add_edge(1, 2);
  g.add_edge(2, 3);
  g.add_edge(3, 0);
  g.add_edge(0, 4);
  // a triangle 5-6-7 joined by the bridge 1-5, three collinear vertices 7-8-9 closing
  // back on 5 (a degenerate-looking but valid quadrilateral), an isolated vertex 10
  g.add_vertex(3, 0);
  g.add_vertex(4, 0);
  g.add_vertex(3.5, 1);
  g.add_vertex(3.5, 2);
  g.add_vertex(3.5, 3);
  g.add_vertex(10, 10);
  g.add_edge(5, 6);
  g.add_edge(6, 7);
  g.add_edge(7, 5);
  g.add_edge(1, 5);
  g.add_edge(7, 8);
  g.add_edge(8, 9);
  g.add_edge(9, 5);
  // duplicate of 0-1 and a loop
  g.add_edge(1, 0);
  g.add_edge(2, 2);
  const auto n = g.network();
  EXPECT_EQ(n.planarity.duplicates, 1);
  EXPECT_EQ(n.planarity.degenerate, 1);
  EXPECT_EQ(n.planarity.conflicts, 0);
  EXPECT_EQ(n.domains, 3); // square (with the dangling edge inside), triangle, 5-7-8-9
  EXPECT_EQ(n.components, 2);
  expect_euler(g, n);
  // the dangling edge lies inside the square's domain; the bridge lies in the outer face
  EXPECT_EQ(n.inner_edges, 1);
  for (int f = 0; f < n.faces.num_faces(); ++f)
    if (n.face_class[f] == DOMAIN && n.faces.size(f) == 6) {
      EXPECT_NEAR(n.geometry[f].area, 1.0, 1e-15);
    }
  // square 1, triangle 5-6-7 0.5, quadrilateral 5-7-8-9 (collinear 7-8-9) 0.5 * 0.5 * 2
  EXPECT_NEAR(sum_area(n, DOMAIN), 1.0 + 0.5 + 0.5, 1e-14);
  EXPECT_NEAR(sum_area(n, DOMAIN), -sum_area(n, OUTER), 1e-14);
}

TEST(DomainNetwork, CrossingEdgesDropTheWorseRanked)
{
  // square with both diagonals: they cross, the one of worse rank goes
  Graph g;
  g.add_vertex(0, 0);
  g.add_vertex(1, 0);
  g.add_vertex(1, 1);
  g.add_vertex(0, 1);
  for (int k = 0; k < 4; ++k) g.add_edge(k, (k + 1) % 4);
  g.add_edge(0, 2);
  g.add_edge(1, 3);
  g.rank[5].priority = g.rank[4].priority - 1e-3; // 1-3 is the closer contact
  const auto n = g.network();
  EXPECT_EQ(n.planarity.conflicts, 1);
  EXPECT_FALSE(n.planarity.kept[4]);
  EXPECT_TRUE(n.planarity.kept[5]);
  EXPECT_EQ(n.domains, 2);
  expect_euler(g, n);
  // a vertex touching an edge (T) and two edges overlapping from a shared end also conflict
  Graph t;
  t.add_vertex(0, 0);
  t.add_vertex(2, 0);
  t.add_vertex(1, 0);
  t.add_vertex(1, 1);
  t.add_edge(0, 1);
  t.add_edge(2, 3); // touches 0-1 at its midpoint
  t.add_edge(0, 2); // overlaps 0-1 from vertex 0
  t.rank[0].priority = 2.0;
  const auto m = t.network();
  EXPECT_EQ(m.planarity.conflicts, 1);
  EXPECT_FALSE(m.planarity.kept[0]);
}

// The planarity rule against all pairs: random segments (with repeated vertex pairs) in one
// cluster, in two clusters 1e4 apart (a grid far larger than the edges: the sorted cell list
// instead of the dense one), and in one cluster again, all with the same reused buffers. An
// independent crossing test suffices: with random coordinates no three points are collinear.
TEST(DomainNetwork, PlanarityRuleMatchesAllPairs)
{
  auto crosses = [](const Graph &g, const GraphEdge &e, const GraphEdge &f) {
    if (e.u == f.u || e.u == f.v || e.v == f.u || e.v == f.v) return false;
    auto side = [&](int a, int b, int c) {
      return (g.x[b] - g.x[a]) * (g.y[c] - g.y[a]) - (g.y[b] - g.y[a]) * (g.x[c] - g.x[a]) > 0;
    };
    return side(e.u, e.v, f.u) != side(e.u, e.v, f.v) && side(f.u, f.v, e.u) != side(f.u, f.v, e.v);
  };
  // one set of buffers through all rounds, as the network fix keeps it between rebuilds:
  // whatever an earlier graph left in it must not change the answer
  PlanarityBuffers reused;
  for (int round = 0; round < 3; ++round) {
    const double gap = round == 1 ? 1e4 : 0.0; // far apart: the sparse grid's sort
    std::srand(7 + 2 * round);
    auto uniform = [] {
      return std::rand() / (RAND_MAX + 1.0);
    };
    Graph g;
    const int nv = 120;
    for (int v = 0; v < nv; ++v) g.add_vertex(uniform() + (v % 2 ? gap : 0.0), uniform());
    for (int k = 0; k < 400; ++k) {
      const int u = static_cast<int>(uniform() * nv);
      int v = u;
      // short edges within one cluster (same parity), some vertex pairs twice
      while (v == u || (v - u) % 2 != 0 || std::hypot(g.x[v] - g.x[u], g.y[v] - g.y[u]) > 0.3)
        v = static_cast<int>(uniform() * nv);
      g.add_edge(u, v);
      g.rank.back().priority = uniform();
      if (k % 10 == 0) {
        g.add_edge(v, u);
        g.rank.back().priority = uniform();
      }
    }
    const auto rep = make_planar(g.x, g.y, g.edges, g.rank, reused);
    EXPECT_EQ(rep.kept, make_planar(g.x, g.y, g.edges, g.rank).kept);
    const int ne = static_cast<int>(g.edges.size());
    // duplicates: the best-ranked edge of each vertex pair survives
    std::vector<char> live(ne, 1);
    for (int e = 0; e < ne; ++e)
      for (int f = 0; f < ne; ++f)
        if (e != f &&
            std::minmax(g.edges[e].u, g.edges[e].v) == std::minmax(g.edges[f].u, g.edges[f].v) &&
            (g.rank[f] < g.rank[e] || (!(g.rank[e] < g.rank[f]) && f < e)))
          live[e] = 0;
    int expected_conflicts = 0;
    for (int e = 0; e < ne; ++e) {
      bool loses = false;
      for (int f = 0; f < ne && live[e] && !loses; ++f)
        loses = live[f] && g.rank[f] < g.rank[e] && crosses(g, g.edges[e], g.edges[f]);
      const bool kept = live[e] && !loses;
      expected_conflicts += loses;
      EXPECT_EQ(static_cast<bool>(rep.kept[e]), kept) << "edge " << e << " gap " << gap;
    }
    EXPECT_EQ(rep.conflicts, expected_conflicts);
    EXPECT_GT(rep.conflicts, 10); // the test has crossings to decide
    EXPECT_GT(rep.duplicates, 10);
  }
}

// The same rule on a small integer lattice, where the degenerate cases are common: edges from
// one vertex in the same direction (overlapping from a shared end, tested at that vertex),
// a vertex on another edge, collinear edges that overlap. Integer coordinates make every
// orientation exact, so the reference is exact too: an edge loses where it shares more than
// an end with a better-ranked live edge.
TEST(DomainNetwork, PlanarityRuleMatchesAllPairsOnALattice)
{
  struct P {
    long x, y;
  };
  auto cross = [](P o, P a, P b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  auto on = [](P a, P b, P c) { // c on the closed segment a-b, given collinear
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  };
  PlanarityBuffers reused;
  for (int round = 0; round < 4; ++round) {
    std::srand(31 + round);
    Graph g;
    std::vector<P> pt;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) {
        pt.push_back({i, j});
        g.add_vertex(i + 0.5 * round, j); // off the origin: the grid's corner moves
      }
    const int nv = static_cast<int>(pt.size());
    for (int k = 0; k < 160; ++k) {
      const int u = std::rand() % nv;
      int v = u;
      while (v == u || std::abs(pt[v].x - pt[u].x) > 2 || std::abs(pt[v].y - pt[u].y) > 2)
        v = std::rand() % nv;
      g.add_edge(u, v);
      g.rank.back().priority = std::rand() / (RAND_MAX + 1.0);
    }
    auto conflict = [&](const GraphEdge &e, const GraphEdge &f) {
      int a = e.u, b = e.v, c = f.u, d = f.v;
      if ((a == c && b == d) || (a == d && b == c)) return true;
      if (b == c || b == d) std::swap(a, b);
      if (d == a) std::swap(c, d);
      if (a == c) // one shared end: they overlap where they leave it in one direction
        return cross(pt[a], pt[b], pt[d]) == 0 &&
               (pt[b].x - pt[a].x) * (pt[d].x - pt[a].x) +
                       (pt[b].y - pt[a].y) * (pt[d].y - pt[a].y) >
                   0;
      const long o1 = cross(pt[a], pt[b], pt[c]), o2 = cross(pt[a], pt[b], pt[d]);
      const long o3 = cross(pt[c], pt[d], pt[a]), o4 = cross(pt[c], pt[d], pt[b]);
      if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;
      return (o1 == 0 && on(pt[a], pt[b], pt[c])) || (o2 == 0 && on(pt[a], pt[b], pt[d])) ||
             (o3 == 0 && on(pt[c], pt[d], pt[a])) || (o4 == 0 && on(pt[c], pt[d], pt[b]));
    };
    const auto rep = make_planar(g.x, g.y, g.edges, g.rank, reused);
    EXPECT_EQ(rep.kept, make_planar(g.x, g.y, g.edges, g.rank).kept);
    const int ne = static_cast<int>(g.edges.size());
    std::vector<char> live(ne, 1); // duplicates: the best-ranked of each vertex pair survives
    for (int e = 0; e < ne; ++e)
      for (int f = 0; f < ne; ++f)
        if (e != f &&
            std::minmax(g.edges[e].u, g.edges[e].v) == std::minmax(g.edges[f].u, g.edges[f].v) &&
            g.rank[f] < g.rank[e])
          live[e] = 0;
    int shared_end_pairs = 0; // live pairs overlapping from a shared end
    for (int e = 0; e < ne; ++e) {
      bool loses = false;
      for (int f = 0; f < ne; ++f) {
        if (f == e || !live[e] || !live[f] || !conflict(g.edges[e], g.edges[f])) continue;
        loses = loses || g.rank[f] < g.rank[e];
        const GraphEdge &p = g.edges[e], &q = g.edges[f];
        shared_end_pairs += f > e && (p.u == q.u || p.u == q.v || p.v == q.u || p.v == q.v);
      }
      EXPECT_EQ(static_cast<bool>(rep.kept[e]), live[e] && !loses) << "edge " << e;
    }
    EXPECT_GT(shared_end_pairs, 10); // the test has overlaps from a shared end to decide
    EXPECT_GT(rep.conflicts, 10);
  }
}

// The rotation system orders each vertex's half-edges by angle as atan2 does, on (-pi, pi]:
// a star of 24 directions at every 15 degrees around vertex 0 (both ends of the x axis and
// of the y axis among them, integer coordinates so that they are exact), plus random stars;
// the order is computed independently here by sorting atan2's values.
TEST(PlanarGraph, RotationOrderIsAtan2Order)
{
  auto check_star = [](const std::vector<double> &px, const std::vector<double> &py) {
    std::vector<double> x{0.0}, y{0.0};
    std::vector<GraphEdge> edges;
    for (std::size_t k = 0; k < px.size(); ++k) {
      x.push_back(px[k]);
      y.push_back(py[k]);
      edges.push_back({0, static_cast<int>(k + 1)});
    }
    const HalfEdgeGraph he(x, y, edges);
    std::vector<int> expected(px.size());
    for (std::size_t k = 0; k < px.size(); ++k) expected[k] = static_cast<int>(2 * k);
    std::sort(expected.begin(), expected.end(), [&](int a, int b) {
      return std::atan2(py[a / 2], px[a / 2]) < std::atan2(py[b / 2], px[b / 2]);
    });
    ASSERT_EQ(he.degree(0), static_cast<int>(px.size()));
    for (std::size_t k = 0; k < px.size(); ++k) EXPECT_EQ(he.outgoing(0)[k], expected[k]) << k;
  };
  std::vector<double> px, py;
  for (int k = 0; k < 24; ++k) {
    const double a = k * M_PI / 12;
    const double c = std::round(std::cos(a) * 1e6), s = std::round(std::sin(a) * 1e6);
    px.push_back(c);
    py.push_back(s);
  }
  check_star(px, py);
  unsigned seed = 99;
  for (int round = 0; round < 50; ++round) {
    px.clear();
    py.clear();
    for (int k = 0; k < 7; ++k) {
      seed = seed * 1103515245u + 12345u;
      const double a = -M_PI + 2 * M_PI * ((seed >> 8) & 0xffffff) / double(0x1000000);
      px.push_back(std::cos(a));
      py.push_back(std::sin(a));
    }
    check_star(px, py);
  }
}

TEST(FaceIdentity, RotationInvariantAndDiscriminating)
{
  const std::int64_t a[] = {7, 3, 9, 12}, b[] = {9, 12, 7, 3}, c[] = {7, 3, 12, 9};
  const auto ka = face_key(4, a), kb = face_key(4, b), kc = face_key(4, c);
  EXPECT_EQ(ka.origin, 3);
  EXPECT_EQ(ka.target, 9);
  EXPECT_EQ(ka.hash, kb.hash);
  EXPECT_EQ(b[kb.start], 3);
  EXPECT_NE(ka.hash, kc.hash);
  EXPECT_EQ(pair_signature(4, 9), pair_signature(9, 4));
  EXPECT_NE(pair_signature(4, 9), pair_signature(4, 10));
}

TEST(FaceStitching, OuterFaceFromScatteredPiecesAndBrokenChains)
{
  const double R = 1.0;
  const Graph g = hex_lattice(10, 8, R, 100.0, -40.0);
  const auto n = g.network();
  const HalfEdgeGraph he(g.x, g.y, n.edges);
  int outer = -1;
  for (int f = 0; f < n.faces.num_faces(); ++f)
    if (n.face_class[f] == OUTER) outer = f;
  ASSERT_GE(outer, 0);
  // records in scrambled order, with tags = 1000 - vertex index
  std::vector<OpenHalfEdge> rec;
  const int m = n.faces.size(outer);
  for (int k = 0; k < m; ++k) {
    const int h = n.faces.cycle(outer)[(k * 7) % m];
    const int u = he.origin(h), v = he.target(h), w = he.target(he.next(h));
    rec.push_back({1000 - u, 1000 - v, 1000 - w, g.x[u], g.y[u], g.x[v] - g.x[u], g.y[v] - g.y[u]});
  }
  auto faces = stitch_faces(rec);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_TRUE(faces[0].closed);
  EXPECT_FALSE(faces[0].wraps);
  EXPECT_NEAR(faces[0].geometry.area, n.geometry[outer].area, 1e-9);
  EXPECT_NEAR(faces[0].geometry.perimeter, n.geometry[outer].perimeter, 1e-9);
  // the first member is the anchor
  for (const auto &r : rec) EXPECT_LE(rec[faces[0].members[0]].origin, r.origin);
  // one record missing: the face does not close
  rec.erase(rec.begin() + 5);
  for (const auto &f : stitch_faces(rec)) EXPECT_FALSE(f.closed);
  // a cycle whose edge vectors do not sum to zero wraps around a periodic box
  std::vector<OpenHalfEdge> band = {
      {1, 2, 3, 0, 0, 1, 0}, {2, 3, 1, 1, 0, 1, 0}, {3, 1, 2, 2, 0, 1, 0}};
  auto w = stitch_faces(band);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(w[0].closed);
  EXPECT_TRUE(w[0].wraps);
}

TEST(FaceIdentity, IdsKeptForUnchangedCyclesAndFreshOnesIndependentOfHistory)
{
  const std::vector<std::int64_t> partners = {11, 20, 35};
  // fresh: slot = rank of the target among the partners
  const std::vector<FaceRecord> faces = {{11, 0xa, -1}, {20, 0xb, -1}, {35, 0xc, -1}};
  std::vector<std::int64_t> fresh, next;
  assign_face_ids(7, 12, {}, faces, partners.data(), partners.size(), fresh);
  EXPECT_EQ(fresh, (std::vector<std::int64_t>{84, 85, 86}));
  // the face at 20 changed its cycle (new hash) and an old record holds slot 1 for another
  // target: kept ids stay, the changed face gets a free slot
  const std::vector<FaceRecord> old = {{11, 0xa, 84}, {35, 0xc, 85}};
  assign_face_ids(7, 12, old, {{11, 0xa, -1}, {20, 0xd, -1}, {35, 0xc, -1}}, partners.data(),
                  partners.size(), next);
  EXPECT_EQ(next[0], 84);
  EXPECT_EQ(next[2], 85);
  EXPECT_EQ(next[1], 86); // slot 1 is taken by the kept face at 35
}
