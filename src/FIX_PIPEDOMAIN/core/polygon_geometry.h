/* FIX_PIPEDOMAIN core: area, centroid and perimeter of a closed polygon given as a vertex
   cycle. Sums are taken relative to the first vertex, so a domain far from the origin keeps
   its digits (a 1e-4 m^2 pore at x = 1e3 m would otherwise lose half of them). */

#ifndef PIPEDOMAIN_POLYGON_GEOMETRY_H
#define PIPEDOMAIN_POLYGON_GEOMETRY_H

#include <cstddef>

namespace pipedomain {

struct PolygonGeometry {
  double area = 0.0;         // signed: > 0 counter-clockwise
  double cx = 0.0, cy = 0.0; // area centroid (vertex mean when the area is zero)
  double perimeter = 0.0;
};

// Vertices k = 0..n-1 at (x[k*stride], y[k*stride]); the cycle closes from n-1 back to 0.
PolygonGeometry polygon_geometry(std::size_t n, const double *x, const double *y,
                                 std::size_t stride = 1);

// Same, for vertices reached through an index list: (x[idx[k]], y[idx[k]]).
PolygonGeometry polygon_geometry_indexed(std::size_t n, const int *idx, const double *x,
                                         const double *y);

// The signed area of polygon_geometry (the same sums, equal to the bit) and a bound on the
// perimeter from above, the sum of |dx| + |dy| over the sides (at most sqrt 2 times the
// perimeter): no square root per side.
struct PolygonArea {
  double area = 0.0;
  double perimeter_bound = 0.0;
};
PolygonArea polygon_area(std::size_t n, const double *x, const double *y);

// Whether (px, py) lies inside a polygon of n vertices, by the even-odd rule; vx(k), vy(k)
// give vertex k. Each side k -> k + 1 is tested from vertex k.
template <class X, class Y> bool contains_point(int n, X vx, Y vy, double px, double py)
{
  bool inside = false;
  for (int k = 0; k < n; ++k) {
    const int j = k + 1 < n ? k + 1 : 0;
    const double ax = vx(k), ay = vy(k), cx = vx(j), cy = vy(j);
    if ((ay > py) != (cy > py) && px < ax + (py - ay) * (cx - ax) / (cy - ay)) inside = !inside;
  }
  return inside;
}

} // namespace pipedomain

#endif
