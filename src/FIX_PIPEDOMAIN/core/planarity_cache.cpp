#include "planarity_cache.h"

#include <algorithm>

namespace pipedomain {

namespace {
  std::pair<std::int64_t, std::int64_t> ordered(std::int64_t a, std::int64_t b)
  {
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  }
} // namespace

// The vertices first (in the full test's order, or found by tag), then the edges: a
// subsequence of the full test's where the order is the same (the graph's edges come in the
// order of its vertices' bond lists, from which a broken bond is removed), else found by tags
// (LAMMPS reorders a bond list where it deletes a bond, and its atoms where it sorts them).
bool PlanarityCache::holds_for(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                               const std::vector<double> &y, const std::vector<GraphEdge> &edges)
{
  if (clearance_ <= 0.0) return false;
  if (tag == tag_) {
    for (std::size_t v = 0; v < tag.size(); ++v)
      if (!near(v, v, x, y)) return false;
    return edges_in_order(edges) || edges_by_tag(tag, edges);
  }
  return vertices_by_tag(tag, x, y) && edges_by_tag(tag, edges);
}

// vertex v now within REACH C of vertex `then` of the full test (any two edges then moved
// apart or together by at most 0.9 C); NaN positions fail
bool PlanarityCache::near(std::size_t v, std::size_t then, const std::vector<double> &x,
                          const std::vector<double> &y) const
{
  const double dx = x[v] - x_[then], dy = y[v] - y_[then];
  const double reach = REACH * clearance_;
  return dx * dx + dy * dy <= reach * reach;
}

bool PlanarityCache::edges_in_order(const std::vector<GraphEdge> &edges) const
{
  std::size_t j = 0;
  for (const GraphEdge &e : edges) {
    while (j < edges_.size() && (edges_[j].u != e.u || edges_[j].v != e.v)) ++j;
    if (j == edges_.size()) return false;
    ++j;
  }
  return true;
}

// The full test's vertices and edges by tag, made when first needed. A tag held twice (a
// periodic image) leaves them unusable: a pair of tags would not say which edge it was.
bool PlanarityCache::index_by_tag()
{
  if (!by_tag_.empty() || tag_.empty()) return unique_tags_;
  by_tag_.resize(tag_.size());
  for (std::size_t v = 0; v < tag_.size(); ++v) by_tag_[v] = {tag_[v], static_cast<int>(v)};
  std::sort(by_tag_.begin(), by_tag_.end());
  for (std::size_t n = 1; n < by_tag_.size(); ++n)
    unique_tags_ = unique_tags_ && by_tag_[n].first != by_tag_[n - 1].first;
  tag_pairs_.resize(edges_.size());
  for (std::size_t e = 0; e < edges_.size(); ++e)
    tag_pairs_[e] = ordered(tag_[edges_[e].u], tag_[edges_[e].v]);
  std::sort(tag_pairs_.begin(), tag_pairs_.end());
  return unique_tags_;
}

// each vertex a vertex of the full test, near where it was (a second image of one is far)
bool PlanarityCache::vertices_by_tag(const std::vector<std::int64_t> &tag,
                                     const std::vector<double> &x, const std::vector<double> &y)
{
  if (!index_by_tag()) return false;
  for (std::size_t v = 0; v < tag.size(); ++v) {
    auto it = std::lower_bound(by_tag_.begin(), by_tag_.end(), std::make_pair(tag[v], -1));
    if (it == by_tag_.end() || it->first != tag[v] || !near(v, it->second, x, y)) return false;
  }
  return true;
}

// each edge one of the full test's, and none twice (a duplicate the full test would drop)
bool PlanarityCache::edges_by_tag(const std::vector<std::int64_t> &tag,
                                  const std::vector<GraphEdge> &edges)
{
  if (!index_by_tag()) return false;
  seen_.assign(tag_pairs_.size(), 0);
  for (const GraphEdge &e : edges) {
    const auto pair = ordered(tag[e.u], tag[e.v]);
    auto it = std::lower_bound(tag_pairs_.begin(), tag_pairs_.end(), pair);
    if (it == tag_pairs_.end() || *it != pair || seen_[it - tag_pairs_.begin()]) return false;
    seen_[it - tag_pairs_.begin()] = 1;
  }
  return true;
}

void PlanarityCache::remember(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                              const std::vector<double> &y, const std::vector<GraphEdge> &edges,
                              double clearance)
{
  clearance_ = clearance;
  by_tag_.clear();
  tag_pairs_.clear();
  unique_tags_ = true;
  if (clearance <= 0.0) return;
  tag_ = tag;
  x_ = x;
  y_ = y;
  edges_ = edges;
}

std::size_t PlanarityCache::bytes() const
{
  return tag_.capacity() * sizeof(std::int64_t) + (x_.capacity() + y_.capacity()) * sizeof(double) +
         edges_.capacity() * sizeof(GraphEdge) +
         by_tag_.capacity() * sizeof(std::pair<std::int64_t, int>) +
         tag_pairs_.capacity() * sizeof(std::pair<std::int64_t, std::int64_t>) + seen_.capacity();
}

PlanarityReport all_edges_kept(std::size_t n)
{
  PlanarityReport rep;
  rep.kept.assign(n, 1);
  rep.reason.assign(n, PlanarityReport::KEPT);
  return rep;
}

} // namespace pipedomain
