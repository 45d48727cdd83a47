#include "planar_graph.h"

#include "group_by_key.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace pipedomain {

namespace {

  double orient(double ax, double ay, double bx, double by, double cx, double cy)
  {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  }

  int sign(double v)
  {
    return (v > 0.0) - (v < 0.0);
  }

  // c on the closed segment a-b, given that a, b, c are collinear
  bool on_segment(double ax, double ay, double bx, double by, double cx, double cy)
  {
    return std::min(ax, bx) <= cx && cx <= std::max(ax, bx) && std::min(ay, by) <= cy &&
           cy <= std::max(ay, by);
  }

  // Two edges from one vertex along (dxb, dyb) and (dxd, dyd), of squared lengths lb2 and
  // ld2: their clearance min(L1, L2) sin(angle / 2) bounded from below (by at least 0.7 of
  // it), squared, into clear2 where that is smaller: cross^2 / (4 max(L1, L2)^2) for an acute
  // angle (sin(a / 2) >= sin(a) / 2), min(L1, L2)^2 / 2 otherwise. Both tests are made
  // without a branch (whether the angle is acute is random from pair to pair) and one branch,
  // nearly never taken, lowers clear2: the particles' own pairs are far from the margin.
  void lower_turn_clearance(double dxb, double dyb, double lb2, double dxd, double dyd, double ld2,
                            double &clear2)
  {
    const bool obtuse = dxb * dxd + dyb * dyd <= 0.0;
    const double half_shorter = 0.5 * std::min(lb2, ld2);
    const double cross = dxb * dyd - dyb * dxd, four = 4.0 * std::max(lb2, ld2);
    const bool lower_obtuse = half_shorter < clear2, lower_acute = cross * cross < four * clear2;
    if ((obtuse & lower_obtuse) | (!obtuse & lower_acute))
      clear2 = obtuse ? half_shorter : cross * cross / four;
  }

  // two edges from one vertex conflict where they overlap: the same direction, exactly
  bool overlap_from(double dxb, double dyb, double dxd, double dyd)
  {
    return dxb * dyd - dyb * dxd == 0.0 && dxb * dxd + dyb * dyd > 0.0;
  }

  // The four orientations of two edges a-b and c-d: of c and d against a-b, of a and b
  // against c-d. The conflict test and the distance's bound both read them.
  struct PairOrientation {
    double o1, o2, o3, o4;
  };

  PairOrientation orientations(const std::vector<double> &x, const std::vector<double> &y,
                               const GraphEdge &e, const GraphEdge &f)
  {
    const int a = e.u, b = e.v, c = f.u, d = f.v;
    return {orient(x[a], y[a], x[b], y[b], x[c], y[c]), orient(x[a], y[a], x[b], y[b], x[d], y[d]),
            orient(x[c], y[c], x[d], y[d], x[a], y[a]), orient(x[c], y[c], x[d], y[d], x[b], y[b])};
  }

  // two edges without a shared vertex conflict where they cross or touch
  bool conflict(const std::vector<double> &x, const std::vector<double> &y, const GraphEdge &e,
                const GraphEdge &f, const PairOrientation &o)
  {
    const int a = e.u, b = e.v, c = f.u, d = f.v;
    const int s1 = sign(o.o1), s2 = sign(o.o2), s3 = sign(o.o3), s4 = sign(o.o4);
    if (s1 * s2 < 0 && s3 * s4 < 0) return true;
    if (s1 == 0 && on_segment(x[a], y[a], x[b], y[b], x[c], y[c])) return true;
    if (s2 == 0 && on_segment(x[a], y[a], x[b], y[b], x[d], y[d])) return true;
    if (s3 == 0 && on_segment(x[c], y[c], x[d], y[d], x[a], y[a])) return true;
    if (s4 == 0 && on_segment(x[c], y[c], x[d], y[d], x[b], y[b])) return true;
    return false;
  }

  // squared distance from p to the segment a-b (of nonzero length)
  double point_segment2(double px, double py, double ax, double ay, double bx, double by)
  {
    const double ex = bx - ax, ey = by - ay;
    const double t = std::clamp(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    const double dx = px - ax - t * ex, dy = py - ay - t * ey;
    return dx * dx + dy * dy;
  }

  // The squared distance between two segments that do not meet, where it is below below2;
  // otherwise any value of at least below2. First the bound from their lines: where c and d
  // lie on one side of the line through a and b, the segment c-d is at least the nearer one's
  // distance from that line, min(|o1|, |o2|) / |ab| (and likewise the other way); one of the
  // two holds for segments that do not meet. The bound is compared squared and multiplied out
  // (le2, lf2: the squared lengths), without a division. Only pairs nearer than that take the
  // exact distance: the least of their ends' distances to the other segment.
  double segment_distance2(const std::vector<double> &x, const std::vector<double> &y,
                           const GraphEdge &e, double le2, const GraphEdge &f, double lf2,
                           const PairOrientation &o, double below2)
  {
    if (o.o1 * o.o2 > 0.0) {
      const double m = std::min(std::fabs(o.o1), std::fabs(o.o2));
      if (m * m >= below2 * le2) return below2;
    }
    if (o.o3 * o.o4 > 0.0) {
      const double m = std::min(std::fabs(o.o3), std::fabs(o.o4));
      if (m * m >= below2 * lf2) return below2;
    }
    const int a = e.u, b = e.v, c = f.u, d = f.v;
    return std::min(std::min(point_segment2(x[a], y[a], x[c], y[c], x[d], y[d]),
                             point_segment2(x[b], y[b], x[c], y[c], x[d], y[d])),
                    std::min(point_segment2(x[c], y[c], x[a], y[a], x[b], y[b]),
                             point_segment2(x[d], y[d], x[a], y[a], x[b], y[b])));
  }

  // Loops and zero-length edges; they take no part in the tests
  void drop_degenerate(const std::vector<double> &x, const std::vector<double> &y,
                       const std::vector<GraphEdge> &edges, PlanarityReport &rep)
  {
    for (std::size_t k = 0; k < edges.size(); ++k) {
      const auto &e = edges[k];
      if (e.u == e.v || (x[e.u] == x[e.v] && y[e.u] == y[e.v])) {
        rep.kept[k] = 0;
        rep.reason[k] = PlanarityReport::DEGENERATE;
        ++rep.degenerate;
      }
    }
  }

  // A grid of square cells no smaller than the longest edge: an edge's bounding box covers at
  // most 2 x 2 of them, and any edge it meets shares one.
  struct CellGrid {
    double cell = 0.0, xmin = INFINITY, ymin = INFINITY;
    // v >= lo (lo is the minimum): truncation is the floor, without a call to floor()
    std::uint64_t of(double v, double lo) const
    {
      return static_cast<std::uint64_t>((v - lo) / cell);
    }
  };

  // Per live edge its bounding box (x lo, x hi, y lo, y hi): two edges can meet only where
  // their boxes overlap.
  // With a margin h the boxes grow by h on every side: pairs whose grown boxes do not meet are
  // more than 2 h apart (the clearance needs the distance of every pair nearer than that).
  void bounding_boxes(const std::vector<double> &x, const std::vector<double> &y,
                      const std::vector<GraphEdge> &edges, double h, PlanarityBuffers &buf)
  {
    buf.box.resize(4 * edges.size());
    for (int k : buf.live) {
      const auto &e = edges[k];
      double *b = &buf.box[4 * k];
      b[0] = std::min(x[e.u], x[e.v]) - h;
      b[1] = std::max(x[e.u], x[e.v]) + h;
      b[2] = std::min(y[e.u], y[e.v]) - h;
      b[3] = std::max(y[e.u], y[e.v]) + h;
    }
  }

  // The entries of the edges whose boxes cover each cell, grouped by cell: cell c's key is
  // cell_key[c] and its entries entry[cell_first[c]] .. entry[cell_first[c + 1] - 1], in the
  // order of the live list. A counting sort where the grid is not much larger than the
  // entries, a sort of the (cell, edge) pairs otherwise (two clusters far apart).
  void cell_lists(const std::vector<double> &x, const std::vector<double> &y,
                  const std::vector<GraphEdge> &edges, CellGrid &grid, PlanarityBuffers &buf)
  {
    const std::vector<int> &live = buf.live;
    const std::vector<double> &box = buf.box;
    // any cell size gives the same pairs (each tested in one cell); the longest edge keeps
    // every box within 2 x 2 cells
    double longest2 = 0.0;
    for (int k : live) {
      const auto &e = edges[k];
      const double dx = x[e.v] - x[e.u], dy = y[e.v] - y[e.u];
      longest2 = std::max(longest2, dx * dx + dy * dy);
      grid.xmin = std::min(grid.xmin, box[4 * k]);
      grid.ymin = std::min(grid.ymin, box[4 * k + 2]);
    }
    grid.cell = std::sqrt(longest2);
    // per live edge its cells' range (x lo, x hi, y lo, y hi), and the grid's extent
    std::vector<std::uint32_t> &range = buf.range;
    range.resize(4 * live.size());
    std::uint64_t ncx = 1, ncy = 1;
    std::size_t nentries = 0;
    for (std::size_t n = 0; n < live.size(); ++n) {
      const double *b = &box[4 * live[n]];
      std::uint32_t *r = &range[4 * n];
      r[0] = static_cast<std::uint32_t>(grid.of(b[0], grid.xmin));
      r[1] = static_cast<std::uint32_t>(grid.of(b[1], grid.xmin));
      r[2] = static_cast<std::uint32_t>(grid.of(b[2], grid.ymin));
      r[3] = static_cast<std::uint32_t>(grid.of(b[3], grid.ymin));
      ncx = std::max<std::uint64_t>(ncx, r[1] + 1);
      ncy = std::max<std::uint64_t>(ncy, r[3] + 1);
      nentries += static_cast<std::size_t>(r[1] - r[0] + 1) * (r[3] - r[2] + 1);
    }
    auto for_cells = [&](std::size_t n, auto &&visit) {
      const std::uint32_t *r = &range[4 * n];
      for (std::uint64_t cx = r[0]; cx <= r[1]; ++cx)
        for (std::uint64_t cy = r[2]; cy <= r[3]; ++cy) visit(cx, cy);
    };
    // live edge n's entry, written field by field in place: an entry built on the stack and
    // copied waited, per cell, for its narrower stores to reach the copy's one wide load
    auto fill_entry = [&](std::size_t n, PlanarityBuffers::CellEntry &c) {
      const int k = live[n];
      for (int q = 0; q < 4; ++q) c.box[q] = static_cast<float>(box[4 * k + q]);
      c.cx = range[4 * n];
      c.cy = range[4 * n + 2];
      c.edge = k;
      c.u = edges[k].u;
      c.v = edges[k].v;
    };
    buf.cell_key.clear();
    buf.cell_first.clear();
    buf.entry.resize(nentries);
    // the product in double: the extents over the cell size may be large
    if (static_cast<double>(ncx) * static_cast<double>(ncy) > 4.0 * nentries + 1024.0) {
      auto &order = buf.sorted; // (cell, live index)
      order.clear();
      order.reserve(nentries);
      for (std::size_t n = 0; n < live.size(); ++n)
        for_cells(n, [&](std::uint64_t cx, std::uint64_t cy) {
          order.emplace_back((cx << 32) | cy, n);
        });
      std::sort(order.begin(), order.end());
      for (std::size_t q = 0; q < order.size(); ++q) {
        if (q == 0 || order[q].first != order[q - 1].first) {
          buf.cell_key.push_back(order[q].first);
          buf.cell_first.push_back(static_cast<int>(q));
        }
        fill_entry(order[q].second, buf.entry[q]);
      }
      buf.cell_first.push_back(static_cast<int>(order.size()));
      return;
    }
    std::vector<int> &at = buf.at;
    at.assign(ncx * ncy + 1, 0);
    for (std::size_t n = 0; n < live.size(); ++n)
      for_cells(n, [&](std::uint64_t cx, std::uint64_t cy) {
        ++at[cx * ncy + cy + 1];
      });
    for (std::size_t c = 1; c < at.size(); ++c) at[c] += at[c - 1];
    for (std::uint64_t cx = 0, c = 0; cx < ncx; ++cx) // c = cx * ncy + cy, without a division
      for (std::uint64_t cy = 0; cy < ncy; ++cy, ++c)
        if (at[c + 1] > at[c]) {
          buf.cell_key.push_back((cx << 32) | cy);
          buf.cell_first.push_back(at[c]);
        }
    buf.cell_first.push_back(static_cast<int>(nentries));
    for (std::size_t n = 0; n < live.size(); ++n)
      for_cells(n, [&](std::uint64_t cx, std::uint64_t cy) {
        fill_entry(n, buf.entry[at[cx * ncy + cy]++]);
      });
  }

  // Every pair of live edges sharing a vertex, tested at that vertex, the lower edge index
  // first as in a cell. These are nearly all the pairs whose boxes overlap, and here they read
  // a vertex's few edges once. Two edges with both ends shared are duplicates: the better
  // ranked stays (of equal rank the lower index), the other is marked in buf.duplicate and
  // dropped as such. A duplicate's conflicts decide nothing its better copy does not: it has
  // the same geometry and no better rank.
  // With clear2 (not null): *clear2 lowered to the square of a bound below min(L1, L2)
  // sin(angle / 2) of every pair (an edge turns by at most asin(2 d / L) when its ends move by
  // at most d, so two edges from a vertex cannot come to point the same way while 2 d is below
  // that); buf.length2 holds the edges' squared lengths.
  void shared_vertex_tests(const std::vector<double> &x, const std::vector<double> &y,
                           const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank,
                           PlanarityBuffers &buf, double *clear2)
  {
    const int nv = static_cast<int>(x.size());
    std::vector<int> &first = buf.first, &at = buf.order;
    std::vector<char> &loses = buf.loses, &duplicate = buf.duplicate;
    group_by_key(
        nv,
        [&](auto &&emit) {
          for (int k : buf.live) {
            emit(edges[k].u, k);
            emit(edges[k].v, k);
          }
        },
        first, buf.fill, at);
    std::vector<double> &dx = buf.star_dx, &dy = buf.star_dy;
    std::vector<int> &other = buf.star_other;
    auto worse = [&](int e, int f) { // of two edges the one that goes
      return rank[e] < rank[f] || (!(rank[f] < rank[e]) && e < f) ? f : e;
    };
    for (int a = 0; a < nv; ++a) {
      const int n = first[a + 1] - first[a];
      if (n < 2) continue;
      const int *e = at.data() + first[a];
      dx.resize(std::max<std::size_t>(dx.size(), n));
      dy.resize(std::max<std::size_t>(dy.size(), n));
      other.resize(std::max<std::size_t>(other.size(), n));
      for (int i = 0; i < n; ++i) {
        const int b = edges[e[i]].u == a ? edges[e[i]].v : edges[e[i]].u;
        other[i] = b;
        dx[i] = x[b] - x[a];
        dy[i] = y[b] - y[a];
      }
      const double *len2 = buf.length2.data(); // per edge, where a clearance is measured
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          if (other[i] == other[j]) {
            duplicate[worse(e[i], e[j])] = 1;
            continue;
          }
          if (clear2)
            lower_turn_clearance(dx[i], dy[i], len2[e[i]], dx[j], dy[j], len2[e[j]], *clear2);
          if (!overlap_from(dx[i], dy[i], dx[j], dy[j])) continue;
          loses[rank[e[i]] < rank[e[j]] ? e[j] : e[i]] = 1;
        }
    }
  }

  template <class T> std::size_t capacity_bytes(const std::vector<T> &v)
  {
    return v.capacity() * sizeof(T);
  }

} // namespace

std::size_t PlanarityBuffers::bytes() const
{
  return capacity_bytes(first) + capacity_bytes(order) + capacity_bytes(fill) +
         capacity_bytes(star_dx) + capacity_bytes(star_dy) + capacity_bytes(star_other) +
         capacity_bytes(duplicate) + capacity_bytes(live) + capacity_bytes(box) +
         capacity_bytes(range) + capacity_bytes(at) + capacity_bytes(sorted) +
         capacity_bytes(cell_key) + capacity_bytes(cell_first) + capacity_bytes(entry) +
         capacity_bytes(loses) + capacity_bytes(length2) + lanes.bytes();
}

PlanarityReport make_planar(const std::vector<double> &x, const std::vector<double> &y,
                            const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank)
{
  PlanarityBuffers buffers;
  return make_planar(x, y, edges, rank, buffers);
}

PlanarityReport make_planar(const std::vector<double> &x, const std::vector<double> &y,
                            const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank,
                            PlanarityBuffers &buf, double margin)
{
  const int ne = static_cast<int>(edges.size());
  PlanarityReport rep;
  rep.kept.assign(ne, 1);
  rep.reason.assign(ne, PlanarityReport::KEPT);
  drop_degenerate(x, y, edges, rep);
  buf.live.clear();
  for (int k = 0; k < ne; ++k)
    if (rep.kept[k]) buf.live.push_back(k);
  // the clearance, where asked for and nothing was dropped as degenerate, measured squared
  // (no square root per edge or pair): 2 h at most, and the least length
  const bool measure = margin > 0.0 && rep.degenerate == 0;
  double clear2 = 4.0 * margin * margin;
  if (measure) {
    buf.length2.resize(ne);
    for (int k : buf.live) {
      const GraphEdge &e = edges[k];
      const double dx = x[e.v] - x[e.u], dy = y[e.v] - y[e.u];
      buf.length2[k] = dx * dx + dy * dy;
      clear2 = std::min(clear2, buf.length2[k]);
    }
  }
  auto finish = [&] { // (a clearance only where every edge is kept)
    const bool all_kept = rep.duplicates == 0 && rep.conflicts == 0;
    rep.clearance = measure && all_kept ? std::sqrt(clear2) : 0.0;
  };
  if (buf.live.size() < 2) {
    finish();
    return rep;
  }
  // an edge loses if it conflicts with a better-ranked one: the set does not depend on the
  // order of the tests. Pairs with a shared vertex are tested at that vertex (duplicates
  // found there leave the live list), the others once each whose boxes overlap, in the cell
  // of the overlap's lower-left corner.
  std::vector<char> &loses = buf.loses;
  loses.assign(ne, 0);
  buf.duplicate.assign(ne, 0);
  shared_vertex_tests(x, y, edges, rank, buf, measure ? &clear2 : nullptr);
  for (int k : buf.live)
    if (buf.duplicate[k]) {
      rep.kept[k] = 0;
      rep.reason[k] = PlanarityReport::DUPLICATE;
      ++rep.duplicates;
    }
  buf.live.erase(std::remove_if(buf.live.begin(), buf.live.end(),
                                [&](int k) {
                                  return buf.duplicate[k] != 0;
                                }),
                 buf.live.end());
  if (buf.live.size() < 2) {
    finish();
    return rep;
  }
  bounding_boxes(x, y, edges, measure ? margin : 0.0, buf);
  CellGrid grid;
  cell_lists(x, y, edges, grid, buf);
  for (std::size_t c = 0; c < buf.cell_key.size(); ++c) {
    const std::uint32_t cx = static_cast<std::uint32_t>(buf.cell_key[c] >> 32),
                        cy = static_cast<std::uint32_t>(buf.cell_key[c]);
    const PlanarityBuffers::CellEntry *g0 = buf.entry.data() + buf.cell_first[c],
                                      *g1 = buf.entry.data() + buf.cell_first[c + 1];
    for_candidate_pairs(g0, g1, cx, cy, buf.lanes, [&](int i, int j) {
      const int e = g0[i].edge, f = g0[j].edge;
      if (loses[e] && loses[f]) return;
      const PairOrientation o = orientations(x, y, edges[e], edges[f]);
      if (!conflict(x, y, edges[e], edges[f], o)) {
        if (measure)
          clear2 = std::min(clear2, segment_distance2(x, y, edges[e], buf.length2[e], edges[f],
                                                      buf.length2[f], o, clear2));
        return;
      }
      loses[rank[e] < rank[f] ? f : e] = 1;
    });
  }
  for (int k : buf.live)
    if (loses[k]) {
      rep.kept[k] = 0;
      rep.reason[k] = PlanarityReport::CONFLICT;
      ++rep.conflicts;
    }
  finish();
  return rep;
}

HalfEdgeGraph::HalfEdgeGraph(const std::vector<double> &x, const std::vector<double> &y,
                             const std::vector<GraphEdge> &edges)
{
  const int nv = static_cast<int>(x.size());
  const int nh = 2 * static_cast<int>(edges.size());
  target_.resize(nh);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    target_[2 * k] = edges[k].v;
    target_[2 * k + 1] = edges[k].u;
  }
  std::vector<int> fill;
  group_by_key( // the half-edges by origin
      nv,
      [&](auto &&emit) {
        for (int h = 0; h < nh; ++h) emit(target_[h ^ 1], h);
      },
      first_, fill, rotation_);
  // each vertex's half-edges by angle in (-pi, pi], in atan2's order but without it: by the
  // class of the direction (-pi; below the x axis; along +x; above; pi), then within the
  // open half-planes counter-clockwise (cross product); equal angles by index. One vertex's
  // few half-edges at a time, their directions at hand while they are sorted.
  struct Direction {
    double dx, dy;
    int cls, h;
  };
  auto before = [](const Direction &a, const Direction &b) {
    if (a.cls != b.cls) return a.cls < b.cls;
    const double cross = a.cls == 1 || a.cls == 3 ? a.dx * b.dy - a.dy * b.dx : 0.0;
    return cross > 0.0 || (cross == 0.0 && a.h < b.h);
  };
  next_.resize(nh);
  std::vector<Direction> star;
  for (int u = 0; u < nv; ++u) {
    const int b = first_[u], n = first_[u + 1] - b;
    star.resize(n);
    for (int k = 0; k < n; ++k) {
      Direction &d = star[k];
      d.h = rotation_[b + k];
      d.dx = x[target_[d.h]] - x[u];
      d.dy = y[target_[d.h]] - y[u];
      if (d.dy < 0.0)
        d.cls = 1;
      else if (d.dy > 0.0)
        d.cls = 3;
      else if (d.dx > 0.0)
        d.cls = 2; // atan2 gives +0 or -0, which compare equal
      else
        d.cls = std::signbit(d.dy) ? 0 : 4; // -pi or pi
    }
    // insertion sort: a vertex has a few half-edges (about four in a packing), where
    // std::sort's calls cost more than the moves; the order is total (ties by index), so any
    // sort gives the same rotation
    for (int k = 1; k < n; ++k) {
      const Direction d = star[k];
      int j = k;
      for (; j > 0 && before(d, star[j - 1]); --j) star[j] = star[j - 1];
      star[j] = d;
    }
    // the twin of the k-th half-edge out of u comes into u; the face to its left goes on
    // with the half-edge before the k-th (the last one before the first)
    for (int k = 0; k < n; ++k) {
      rotation_[b + k] = star[k].h;
      next_[star[k].h ^ 1] = star[k > 0 ? k - 1 : n - 1].h;
    }
  }
}

} // namespace pipedomain
