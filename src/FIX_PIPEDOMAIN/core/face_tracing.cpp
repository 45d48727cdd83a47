#include "face_tracing.h"

namespace pipedomain {

int trace_face_from(TracedFaces &t, const HalfEdgeGraph &g, const std::vector<char> &complete,
                    int h0)
{
  if (t.face_of[h0] >= 0) return t.face_of[h0];
  const int f = t.num_faces();
  bool closed = false;
  int h = h0;
  while (true) {
    t.face_of[h] = f;
    t.half_edges.push_back(h);
    if (!complete.empty() && !complete[g.target(h)]) break;
    h = g.next(h);
    if (h == h0) {
      closed = true;
      break;
    }
    // an earlier open walk already went on from here
    if (t.face_of[h] >= 0) break;
  }
  t.closed.push_back(closed);
  t.first.push_back(static_cast<int>(t.half_edges.size()));
  return f;
}

TracedFaces trace_faces(const HalfEdgeGraph &g, const std::vector<char> &complete,
                        const std::vector<char> &seed)
{
  TracedFaces t;
  t.face_of.assign(g.num_half_edges(), -1);
  // every half-edge is traced at most once; a planar graph of n vertices has about m - n faces
  t.half_edges.reserve(g.num_half_edges());
  t.first.reserve(g.num_half_edges() / 2 + 2);
  t.closed.reserve(g.num_half_edges() / 2 + 1);
  t.first.push_back(0);
  for (int s = 0; s < g.num_vertices(); ++s) {
    if (!seed.empty() && !seed[s]) continue;
    const int *out = g.outgoing(s);
    for (int k = 0; k < g.degree(s); ++k) trace_face_from(t, g, complete, out[k]);
  }
  return t;
}

} // namespace pipedomain
