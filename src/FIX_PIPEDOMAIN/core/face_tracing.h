/* FIX_PIPEDOMAIN core: faces of a planar graph by walking half-edges.

   A walk only trusts the rotation at a vertex whose edges are all known ("complete"); in
   a domain decomposition that is a vertex well inside the ghost shell. A walk that reaches
   an incomplete vertex stops and its face is "open": it cannot be closed from the data at
   hand and must be resolved with the other ranks (face_stitching.h). With every vertex
   complete (a serial graph) every face closes. */

#ifndef PIPEDOMAIN_FACE_TRACING_H
#define PIPEDOMAIN_FACE_TRACING_H

#include "planar_graph.h"

#include <vector>

namespace pipedomain {

struct TracedFaces {
  std::vector<int> face_of;    // per half-edge: its face, -1 when no walk reached it
  std::vector<int> first;      // CSR offsets per face into half_edges
  std::vector<int> half_edges; // in walk order; a closed face is a cycle
  std::vector<char> closed;    // per face
  int num_faces() const { return static_cast<int>(closed.size()); }
  int size(int f) const { return first[f + 1] - first[f]; }
  const int *cycle(int f) const { return half_edges.data() + first[f]; }
};

// Walk the face of every outgoing half-edge of every vertex with seed set. complete and
// seed are per vertex; pass empty vectors for "all vertices".
TracedFaces trace_faces(const HalfEdgeGraph &g, const std::vector<char> &complete = {},
                        const std::vector<char> &seed = {});

// Face of half-edge h, walking it now if no walk has reached it yet (faces on the far side
// of a rank's own faces are only traced when asked for).
int trace_face_from(TracedFaces &t, const HalfEdgeGraph &g, const std::vector<char> &complete,
                    int h);

} // namespace pipedomain

#endif
