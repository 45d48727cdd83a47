#include "planar_graph.h"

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

  bool conflict(const std::vector<double> &x, const std::vector<double> &y, const GraphEdge &e,
                const GraphEdge &f)
  {
    int a = e.u, b = e.v, c = f.u, d = f.v;
    const bool shared = a == c || a == d || b == c || b == d;
    if (shared) {
      // put the shared vertex first in both
      if (b == c || b == d) std::swap(a, b);
      if (d == a) std::swap(c, d);
      if (orient(x[a], y[a], x[b], y[b], x[d], y[d]) != 0.0) return false;
      return (x[b] - x[a]) * (x[d] - x[a]) + (y[b] - y[a]) * (y[d] - y[a]) > 0.0;
    }
    const int o1 = sign(orient(x[a], y[a], x[b], y[b], x[c], y[c]));
    const int o2 = sign(orient(x[a], y[a], x[b], y[b], x[d], y[d]));
    const int o3 = sign(orient(x[c], y[c], x[d], y[d], x[a], y[a]));
    const int o4 = sign(orient(x[c], y[c], x[d], y[d], x[b], y[b]));
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    if (o1 == 0 && on_segment(x[a], y[a], x[b], y[b], x[c], y[c])) return true;
    if (o2 == 0 && on_segment(x[a], y[a], x[b], y[b], x[d], y[d])) return true;
    if (o3 == 0 && on_segment(x[c], y[c], x[d], y[d], x[a], y[a])) return true;
    if (o4 == 0 && on_segment(x[c], y[c], x[d], y[d], x[b], y[b])) return true;
    return false;
  }

} // namespace

PlanarityReport make_planar(const std::vector<double> &x, const std::vector<double> &y,
                            const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank)
{
  const int ne = static_cast<int>(edges.size());
  PlanarityReport rep;
  rep.kept.assign(ne, 1);
  rep.reason.assign(ne, PlanarityReport::KEPT);

  // loops, zero length, then duplicates (best rank of each vertex pair survives): edges
  // bucketed by their smaller vertex, each bucket (a vertex's few edges) sorted by the other
  const int nv = static_cast<int>(x.size());
  std::vector<int> first(nv + 1, 0);
  for (int k = 0; k < ne; ++k) {
    const auto &e = edges[k];
    if (e.u == e.v || (x[e.u] == x[e.v] && y[e.u] == y[e.v])) {
      rep.kept[k] = 0;
      rep.reason[k] = PlanarityReport::DEGENERATE;
      ++rep.degenerate;
    } else {
      ++first[std::min(e.u, e.v) + 1];
    }
  }
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<int> order(first[nv]), fill(first.begin(), first.end() - 1);
  for (int k = 0; k < ne; ++k)
    if (rep.kept[k]) order[fill[std::min(edges[k].u, edges[k].v)]++] = k;
  auto other = [&](int k) {
    return std::max(edges[k].u, edges[k].v);
  };
  for (int v = 0; v < nv; ++v) {
    const auto b = order.begin() + first[v], e = order.begin() + first[v + 1];
    std::sort(b, e, [&](int p, int q) {
      if (other(p) != other(q)) return other(p) < other(q);
      if (rank[p] < rank[q] || rank[q] < rank[p]) return rank[p] < rank[q];
      return p < q; // of equal rank the first is kept
    });
    for (auto it = b + (b == e ? 0 : 1); it < e; ++it)
      if (other(*it) == other(*(it - 1))) {
        rep.kept[*it] = 0;
        rep.reason[*it] = PlanarityReport::DUPLICATE;
        ++rep.duplicates;
      }
  }

  // conflicts on a grid of cells no smaller than the longest edge: an edge's bounding box
  // covers at most 2 x 2 cells, and any edge it meets shares one of them
  std::vector<int> live;
  double lmax = 0.0, xmin = 0.0, ymin = 0.0;
  for (int k = 0; k < ne; ++k) {
    if (!rep.kept[k]) continue;
    const auto &e = edges[k];
    lmax = std::max(lmax, std::hypot(x[e.v] - x[e.u], y[e.v] - y[e.u]));
    const double ex = std::min(x[e.u], x[e.v]), ey = std::min(y[e.u], y[e.v]);
    if (live.empty() || ex < xmin) xmin = ex;
    if (live.empty() || ey < ymin) ymin = ey;
    live.push_back(k);
  }
  if (live.size() < 2) return rep;
  const double cell = lmax;
  auto cell_of = [&](double v, double lo) {
    return static_cast<std::int64_t>(std::floor((v - lo) / cell));
  };
  // (cell, edge) entries grouped by cell: each group is a list to test pairwise. A counting
  // sort over the cells where the grid is not much larger than the entries, a sort otherwise.
  std::vector<std::pair<std::uint64_t, int>> entries;
  entries.reserve(2 * live.size());
  std::int64_t ncx = 1, ncy = 1;
  for (int k : live) {
    const auto &e = edges[k];
    const auto cx0 = cell_of(std::min(x[e.u], x[e.v]), xmin),
               cx1 = cell_of(std::max(x[e.u], x[e.v]), xmin);
    const auto cy0 = cell_of(std::min(y[e.u], y[e.v]), ymin),
               cy1 = cell_of(std::max(y[e.u], y[e.v]), ymin);
    ncx = std::max(ncx, cx1 + 1);
    ncy = std::max(ncy, cy1 + 1);
    for (auto cx = cx0; cx <= cx1; ++cx)
      for (auto cy = cy0; cy <= cy1; ++cy)
        entries.emplace_back(
            (static_cast<std::uint64_t>(cx) << 32) | static_cast<std::uint64_t>(cy), k);
  }
  const auto dense = [&](std::uint64_t key) {
    return static_cast<std::size_t>((key >> 32) * static_cast<std::uint64_t>(ncy) +
                                    (key & 0xffffffffu));
  };
  if (ncx * ncy <= 4 * static_cast<std::int64_t>(entries.size()) + 1024) {
    std::vector<std::size_t> at(static_cast<std::size_t>(ncx * ncy) + 1, 0);
    for (const auto &en : entries) ++at[dense(en.first) + 1];
    for (std::size_t c = 1; c < at.size(); ++c) at[c] += at[c - 1];
    std::vector<std::pair<std::uint64_t, int>> grouped(entries.size());
    for (const auto &en : entries) grouped[at[dense(en.first)]++] = en;
    entries.swap(grouped);
  } else {
    std::sort(entries.begin(), entries.end());
  }
  // an edge loses if it conflicts with a better-ranked one: the set does not depend on the
  // order of the tests
  std::vector<char> loses(ne, 0);
  for (std::size_t first = 0, last = 0; first < entries.size(); first = last) {
    while (last < entries.size() && entries[last].first == entries[first].first) ++last;
    for (std::size_t p = first; p < last; ++p)
      for (std::size_t q = p + 1; q < last; ++q) {
        const int e = entries[p].second, f = entries[q].second;
        if (loses[e] && loses[f]) continue;
        if (!conflict(x, y, edges[e], edges[f])) continue;
        loses[rank[e] < rank[f] ? f : e] = 1;
      }
  }
  for (int k : live)
    if (loses[k]) {
      rep.kept[k] = 0;
      rep.reason[k] = PlanarityReport::CONFLICT;
      ++rep.conflicts;
    }
  return rep;
}

HalfEdgeGraph::HalfEdgeGraph(const std::vector<double> &x, const std::vector<double> &y,
                             const std::vector<GraphEdge> &edges)
{
  const int nv = static_cast<int>(x.size());
  const int nh = 2 * static_cast<int>(edges.size());
  target_.resize(nh);
  first_.assign(nv + 1, 0);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    target_[2 * k] = edges[k].v;
    target_[2 * k + 1] = edges[k].u;
    ++first_[edges[k].u + 1];
    ++first_[edges[k].v + 1];
  }
  for (int v = 0; v < nv; ++v) first_[v + 1] += first_[v];
  rotation_.resize(nh);
  std::vector<int> fill(first_.begin(), first_.end() - 1);
  for (int h = 0; h < nh; ++h) rotation_[fill[target_[h ^ 1]]++] = h;
  std::vector<double> angle(nh);
  for (int h = 0; h < nh; ++h) {
    const int u = target_[h ^ 1], v = target_[h];
    angle[h] = std::atan2(y[v] - y[u], x[v] - x[u]);
  }
  slot_.resize(nh);
  for (int v = 0; v < nv; ++v) {
    std::sort(rotation_.begin() + first_[v], rotation_.begin() + first_[v + 1], [&](int a, int b) {
      return angle[a] < angle[b] || (angle[a] == angle[b] && a < b);
    });
    for (int s = first_[v]; s < first_[v + 1]; ++s) slot_[rotation_[s]] = s - first_[v];
  }
}

} // namespace pipedomain
