/* FIX_PIPEDOMAIN core: which faces are pore domains and which are voids.

   A random packing at porosity ~0.18 has pores of up to ~30 vertices; a tunnel cut into it
   is a face of ~100 or more, and the sample's outer boundary is the clockwise face of its
   component. Voids keep their edges as boundary pipes: the flow model connects them to a
   prescribed pressure instead of giving them a pressure of their own. */

#ifndef PIPEDOMAIN_FACE_CLASSIFICATION_H
#define PIPEDOMAIN_FACE_CLASSIFICATION_H

#include "polygon_geometry.h"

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
// A face that is not flat: a cavity by its vertex visits or its area, a domain otherwise.
inline FaceClass classify_by_size(int n, double area, const VoidRule &rule)
{
  return n > rule.max_vertices || area > rule.max_area ? CAVITY : DOMAIN;
}

inline FaceClass classify_face(int n, double area, double perimeter, const VoidRule &rule)
{
  if (area <= 1e-12 * perimeter * perimeter) return OUTER;
  return classify_by_size(n, area, rule);
}

// classify_face of the polygon's own area and perimeter, from its vertices: the area and the
// perimeter's bound (polygon_area) settle every face but a nearly flat one, which gets its
// perimeter. The bound is at least the perimeter, to within hypot's last bit: the factor 2
// covers that.
inline FaceClass classify_polygon(int n, const double *x, const double *y, const VoidRule &rule)
{
  const PolygonArea a = polygon_area(n, x, y);
  if (a.area > 2e-12 * a.perimeter_bound * a.perimeter_bound)
    return classify_by_size(n, a.area, rule);
  const PolygonGeometry g = polygon_geometry(n, x, y);
  return classify_face(n, g.area, g.perimeter, rule);
}

} // namespace pipedomain

#endif
