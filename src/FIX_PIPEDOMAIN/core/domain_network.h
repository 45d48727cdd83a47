/* FIX_PIPEDOMAIN core: the whole pipe-domain network of one graph held in memory (serial
   use: unit tests and tools). It runs the build pipeline of each MPI rank
   (network_build.h) on the whole graph, then labels every edge with the faces on its sides.

   Pipe: a kept edge with different faces on its two sides, at least one a domain. It is a
   boundary pipe when the other side is a void. An edge with the same face on both sides
   (a dangling particle, a bridge) carries no flow. */

#ifndef PIPEDOMAIN_DOMAIN_NETWORK_H
#define PIPEDOMAIN_DOMAIN_NETWORK_H

#include "face_classification.h"
#include "face_tracing.h"
#include "planar_graph.h"
#include "polygon_geometry.h"

#include <vector>

namespace pipedomain {

struct DomainNetwork {
  PlanarityReport planarity;
  std::vector<int> edge_index;  // kept edge -> input edge
  std::vector<GraphEdge> edges; // kept edges
  TracedFaces faces;            // over the kept edges; all closed
  std::vector<PolygonGeometry> geometry;
  std::vector<FaceClass> face_class;
  std::vector<int> left, right; // per kept edge: face left of u->v and left of v->u
  int components = 0;           // connected components, isolated vertices included
  int domains = 0, cavities = 0, outer = 0, pipes = 0, boundary_pipes = 0;
  int inner_edges = 0; // edges with the same domain on both sides
};

DomainNetwork build_domain_network(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<GraphEdge> &edges,
                                   const std::vector<EdgeRank> &rank, const VoidRule &rule);

} // namespace pipedomain

#endif
