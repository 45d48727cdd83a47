/* FIX_PIPEDOMAIN core: closing faces that no single MPI rank can trace.

   Every rank contributes the half-edges leaving its own vertices that lie on faces it could
   not close (or closed and found to be voids), each with the target of its successor on the
   face. A half-edge is owned by exactly one rank, so the union holds each such half-edge
   once; chaining (origin, target) -> (target, next_target) closes the faces. The result is
   the same on every rank given the same records, in any order. Positions are accumulated
   from edge vectors, so a face crossing a periodic boundary is traced in one image, and a
   face that wraps around the box (net displacement) is reported as such. */

#ifndef PIPEDOMAIN_FACE_STITCHING_H
#define PIPEDOMAIN_FACE_STITCHING_H

#include "polygon_geometry.h"

#include <cstdint>
#include <vector>

namespace pipedomain {

struct OpenHalfEdge {
  std::int64_t origin, target, next_target;
  double x, y;   // origin position (any periodic image)
  double dx, dy; // target - origin, minimum image
};

struct StitchedFace {
  std::vector<int> members; // indices into the sorted records, in cycle order
  bool closed = false;      // false: the chain breaks (a record is missing)
  bool wraps = false;       // closed, but the edge vectors do not sum to zero
  PolygonGeometry geometry; // valid when closed
};

// Sorts records by (origin, target), then returns the faces; a closed face starts at its
// anchor (smallest (origin, target)).
std::vector<StitchedFace> stitch_faces(std::vector<OpenHalfEdge> &records);

} // namespace pipedomain

#endif
