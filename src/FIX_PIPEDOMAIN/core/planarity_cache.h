/* FIX_PIPEDOMAIN core: the planarity test's answer carried from one network build to the next
   while it cannot have changed.

   A rebuild during a run follows a change of the pipe set (a bond broke), when the particles
   have moved little since the last build, and the planarity test (make_planar, about a third
   of a rebuild) keeps every edge again. Where the last full test dropped nothing and measured
   its clearance C (planar_graph.h), a graph whose vertices are each within REACH C (0.45 C)
   of where they were and whose edges were all tested then (pipes that broke are gone, none is
   new) keeps every edge too: moving every vertex by less than C / 2 keeps any two edges
   apart and turns none by half its angle to another, so none crosses, touches or overlaps
   another; at 0.45 C the edges stay at least C / 10 apart, far above round-off in the
   orientation tests. The check is a pass over
   the vertices and one over the edges; its answer is the one the full test gives, not an
   approximation of it. Vertices are matched by tag: where LAMMPS has reordered its atoms
   (sorting, migration, a new ghost list) through a search in the tags of the full test. */

#ifndef PIPEDOMAIN_PLANARITY_CACHE_H
#define PIPEDOMAIN_PLANARITY_CACHE_H

#include "planar_graph.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace pipedomain {

class PlanarityCache {
 public:
  static constexpr double REACH = 0.45; // how far a vertex may have moved, in clearances
  // the full test of the graph remembered last keeps every edge of this graph as well
  bool holds_for(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                 const std::vector<double> &y, const std::vector<GraphEdge> &edges);
  // after a full test: its graph, kept only where it measured a clearance
  void remember(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                const std::vector<double> &y, const std::vector<GraphEdge> &edges,
                double clearance);
  // the next build tests in full
  void forget() { clearance_ = 0.0; }
  std::size_t bytes() const;

 private:
  // the graph of the full test, in its order
  std::vector<std::int64_t> tag_;
  std::vector<double> x_, y_;
  std::vector<GraphEdge> edges_;
  double clearance_ = 0.0;
  // the same by tag, made when first asked for in another order: (tag, vertex), and the
  // edges as sorted pairs of tags
  std::vector<std::pair<std::int64_t, int>> by_tag_;
  std::vector<std::pair<std::int64_t, std::int64_t>> tag_pairs_;
  bool unique_tags_ = true; // no particle twice in the full test's graph
  std::vector<char> seen_;  // scratch: the full test's edges found again

  bool near(std::size_t v, std::size_t then, const std::vector<double> &x,
            const std::vector<double> &y) const;
  bool edges_in_order(const std::vector<GraphEdge> &edges) const;
  bool index_by_tag();
  bool vertices_by_tag(const std::vector<std::int64_t> &tag, const std::vector<double> &x,
                       const std::vector<double> &y);
  bool edges_by_tag(const std::vector<std::int64_t> &tag, const std::vector<GraphEdge> &edges);
};

// The report of a test that keeps all n edges (what PlanarityCache::holds_for promises).
PlanarityReport all_edges_kept(std::size_t n);

} // namespace pipedomain

#endif
