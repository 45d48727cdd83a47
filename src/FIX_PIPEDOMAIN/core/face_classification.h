/* FIX_PIPEDOMAIN core: which faces are pore domains and which are voids.

   A random packing at porosity ~0.18 has pores of up to ~30 vertices; a tunnel cut into it
   is a face of ~100 or more, and the sample's outer boundary is the clockwise face of its
   component. Voids keep their edges as boundary pipes: the flow model connects them to a
   prescribed pressure instead of giving them a pressure of their own. */

#ifndef PIPEDOMAIN_FACE_CLASSIFICATION_H
#define PIPEDOMAIN_FACE_CLASSIFICATION_H

#include <limits>

namespace pipedomain {

enum FaceClass { DOMAIN = 1, CAVITY = 2, OUTER = 3 };

struct VoidRule {
  int max_vertices = 60;                                     // a domain has at most this many
  double max_area = std::numeric_limits<double>::infinity(); // and at most this area
};

// n: vertex visits of the cycle (a dangling particle inside a pore counts at both passes).
// Zero-area cycles (the outside of a tree of bonds) count as outer faces; the tolerance is
// relative to perimeter^2, i.e. to round-off of the shoelace sum.
inline FaceClass classify_face(int n, double area, double perimeter, const VoidRule &rule)
{
  if (area <= 1e-12 * perimeter * perimeter) return OUTER;
  if (n > rule.max_vertices || area > rule.max_area) return CAVITY;
  return DOMAIN;
}

} // namespace pipedomain

#endif
