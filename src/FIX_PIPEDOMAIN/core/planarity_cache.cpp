#include "planarity_cache.h"

#include <algorithm>

namespace pipedomain {

bool PlanarityCache::holds_for(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                               const std::vector<double> &y, const std::vector<GraphEdge> &edges)
{
  if (clearance_ <= 0.0) return false;
  return tag == tag_ ? same_order(x, y, edges) : any_order(tag, x, y, edges);
}

// vertex v now within C / 4 of vertex `then` of the full test (any two vertices then moved
// apart or together by at most C / 2); NaN positions fail
bool PlanarityCache::near(std::size_t v, std::size_t then, const std::vector<double> &x,
                          const std::vector<double> &y) const
{
  const double dx = x[v] - x_[then], dy = y[v] - y_[then];
  return dx * dx + dy * dy <= 0.0625 * clearance_ * clearance_;
}

// The vertices in the order of the full test: the edges must be a subsequence of its edges
// (the graph's edges come in the order of its vertices' bond lists, from which a broken bond
// is removed; a list reordered takes the other path's answer, false, and a full test).
bool PlanarityCache::same_order(const std::vector<double> &x, const std::vector<double> &y,
                                const std::vector<GraphEdge> &edges) const
{
  for (std::size_t v = 0; v < tag_.size(); ++v)
    if (!near(v, v, x, y)) return false;
  std::size_t j = 0;
  for (const GraphEdge &e : edges) {
    while (j < edges_.size() && (edges_[j].u != e.u || edges_[j].v != e.v)) ++j;
    if (j == edges_.size()) return false;
    ++j;
  }
  return true;
}

// Vertices in another order (LAMMPS sorted or exchanged its atoms): each found by its tag,
// each edge by its pair of tags
bool PlanarityCache::any_order(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                               const std::vector<double> &y, const std::vector<GraphEdge> &edges)
{
  auto ordered = [](std::int64_t a, std::int64_t b) {
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  };
  if (by_tag_.empty() && !tag_.empty()) {
    by_tag_.resize(tag_.size());
    for (std::size_t v = 0; v < tag_.size(); ++v) by_tag_[v] = {tag_[v], static_cast<int>(v)};
    std::sort(by_tag_.begin(), by_tag_.end());
    tag_pairs_.resize(edges_.size());
    for (std::size_t e = 0; e < edges_.size(); ++e)
      tag_pairs_[e] = ordered(tag_[edges_[e].u], tag_[edges_[e].v]);
    std::sort(tag_pairs_.begin(), tag_pairs_.end());
    for (std::size_t n = 1; n < by_tag_.size(); ++n)
      unique_tags_ = unique_tags_ && by_tag_[n].first != by_tag_[n - 1].first;
  }
  // two images of one particle (periodic): a pair of tags does not say which edge it was
  if (!unique_tags_) return false;
  for (std::size_t v = 0; v < tag.size(); ++v) {
    auto it = std::lower_bound(by_tag_.begin(), by_tag_.end(), std::make_pair(tag[v], -1));
    // a vertex the full test did not have, or a second image of one (its position is far)
    if (it == by_tag_.end() || it->first != tag[v] || !near(v, it->second, x, y)) return false;
  }
  // each edge one of the full test's, and none twice (a duplicate the full test would drop)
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
