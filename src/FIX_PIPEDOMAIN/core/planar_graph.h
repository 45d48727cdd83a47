/* FIX_PIPEDOMAIN core: the planar graph of particle centres and pipes (bonds, optionally
   contacts) as a rotation system of half-edges, and the rule that keeps it planar.

   Half-edges: edge k is 2k (u -> v) and 2k+1 (v -> u). Around each vertex the outgoing
   half-edges are sorted counter-clockwise by angle; the face to the left of u -> v
   continues with the half-edge that follows v -> u clockwise around v. Bounded faces are
   then counter-clockwise cycles, the outer face of each component a clockwise one, and a
   dangling edge is walked out and back inside the face around it. */

#ifndef PIPEDOMAIN_PLANAR_GRAPH_H
#define PIPEDOMAIN_PLANAR_GRAPH_H

#include "cell_pairs.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace pipedomain {

struct GraphEdge {
  int u, v;
};

// Total order on edges for the planarity rule: lower rank wins a conflict. Callers use
// (d / (R1 + R2), global pair key), so the closer contact survives and every MPI rank that
// sees both edges makes the same choice.
struct EdgeRank {
  double priority;
  std::uint64_t key;
  bool operator<(const EdgeRank &o) const
  {
    return priority < o.priority || (priority == o.priority && key < o.key);
  }
};

struct PlanarityReport {
  enum Reason { KEPT = 0, DUPLICATE, DEGENERATE, CONFLICT };
  std::vector<char> kept;   // per input edge
  std::vector<char> reason; // per input edge: why it was dropped
  int duplicates = 0;       // same vertex pair again (the first of equal rank is kept)
  int degenerate = 0;       // zero length or a loop
  int conflicts = 0;        // dropped because they cross or overlap a better-ranked edge
  // asked for with a margin h > 0, where no edge was dropped: a distance C <= 2 h such that
  // no edge is dropped either while every vertex stays within C / 2 of where it is now: the
  // least of 2 h, the distances between edges without a shared vertex, the lengths, and per
  // pair at a vertex a bound below the shorter length times the sine of half their angle
  // (planarity_cache.h); 0 otherwise
  double clearance = 0.0;
};

// The working arrays of make_planar (tens of bytes per edge). A caller that builds again and
// again (a network rebuilt during a run) keeps one, so that each build reuses memory already
// in the process instead of having fresh pages faulted in and zeroed (doc/speed.md, ninth
// change: on the development machine that took 80 ms of a 90 ms planarity test).
struct PlanarityBuffers {
  // one entry of a cell's list, with what the pair test reads (core/cell_pairs.h); in cell
  // order, a cell's pairs read one run of memory
  using CellEntry = pipedomain::CellEntry;
  // the shared-vertex tests: the live edges at each vertex; one vertex's edges at a time
  // (the other end, the direction); duplicates found there
  std::vector<int> first, order, fill;
  std::vector<double> star_dx, star_dy;
  std::vector<int> star_other;
  std::vector<char> duplicate;
  std::vector<int> live;                                     // edges left for the pair test
  std::vector<double> box;                                   // per edge: x lo, x hi, y lo, y hi
  std::vector<std::uint32_t> range;                          // per live edge: its cells' range
  std::vector<int> at;                                       // counting sort over the grid's cells
  std::vector<std::pair<std::uint64_t, std::size_t>> sorted; // (cell, live edge): sparse grids
  std::vector<std::uint64_t> cell_key;                       // the occupied cells, in order
  std::vector<int> cell_first;                               // CSR into entry
  std::vector<CellEntry> entry;
  CellLanes lanes; // the cell whose pairs are filtered, field by field
  std::vector<char> loses;
  std::vector<double> length2; // per edge its squared length, where a clearance is measured
  std::size_t bytes() const;
};

// Which edges to keep. Two edges conflict when they cross, touch away from a shared end, or
// overlap along a common direction from a shared end. Rule: an edge is dropped when it
// conflicts with any edge of better rank (kept or not). The rule is local, so it gives the
// same answer on every rank whose ghost shell holds all edges near the edge in question;
// it can drop a little more than a maximal planar subset would. Cost O(E) on a cell grid.
PlanarityReport make_planar(const std::vector<double> &x, const std::vector<double> &y,
                            const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank,
                            PlanarityBuffers &buffers, double margin = 0.0);
// the same with buffers of its own (one build)
PlanarityReport make_planar(const std::vector<double> &x, const std::vector<double> &y,
                            const std::vector<GraphEdge> &edges, const std::vector<EdgeRank> &rank);

class HalfEdgeGraph {
 public:
  HalfEdgeGraph(const std::vector<double> &x, const std::vector<double> &y,
                const std::vector<GraphEdge> &edges);

  int num_vertices() const { return static_cast<int>(first_.size()) - 1; }
  int num_half_edges() const { return static_cast<int>(target_.size()); }
  int origin(int h) const { return target_[h ^ 1]; }
  int target(int h) const { return target_[h]; }
  static int twin(int h) { return h ^ 1; }
  static int edge(int h) { return h >> 1; }
  int degree(int v) const { return first_[v + 1] - first_[v]; }
  // outgoing half-edges of v, counter-clockwise
  const int *outgoing(int v) const { return rotation_.data() + first_[v]; }
  // successor of h on the face to its left: the half-edge before its twin in the rotation
  // at its target, found once when the rotations are sorted (a face walk is a chain of these
  // lookups; one load per step instead of four dependent ones)
  int next(int h) const { return next_[h]; }

 private:
  std::vector<int> target_;   // per half-edge
  std::vector<int> first_;    // CSR offsets per vertex into rotation_
  std::vector<int> rotation_; // outgoing half-edges, sorted by angle per vertex
  std::vector<int> next_;     // per half-edge its successor on the face to its left
};

} // namespace pipedomain

#endif
