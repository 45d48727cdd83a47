#include "polygon_geometry.h"

#include <cmath>

namespace pipedomain {

namespace {
  template <class Get> PolygonGeometry geometry(std::size_t n, Get vertex)
  {
    PolygonGeometry g;
    if (n == 0) return g;
    double x0, y0;
    vertex(0, x0, y0);
    double a2 = 0.0, sx = 0.0, sy = 0.0, mx = 0.0, my = 0.0;
    double px = 0.0, py = 0.0; // vertex k relative to vertex 0
    for (std::size_t k = 0; k < n; ++k) {
      double qx, qy;
      vertex((k + 1) % n, qx, qy);
      qx -= x0;
      qy -= y0;
      const double c = px * qy - qx * py;
      a2 += c;
      sx += (px + qx) * c;
      sy += (py + qy) * c;
      mx += px;
      my += py;
      g.perimeter += std::hypot(qx - px, qy - py);
      px = qx;
      py = qy;
    }
    g.area = 0.5 * a2;
    if (a2 != 0.0) {
      g.cx = x0 + sx / (3.0 * a2);
      g.cy = y0 + sy / (3.0 * a2);
    } else {
      g.cx = x0 + mx / n;
      g.cy = y0 + my / n;
    }
    return g;
  }
} // namespace

PolygonGeometry polygon_geometry(std::size_t n, const double *x, const double *y,
                                 std::size_t stride)
{
  return geometry(n, [&](std::size_t k, double &vx, double &vy) {
    vx = x[k * stride];
    vy = y[k * stride];
  });
}

PolygonGeometry polygon_geometry_indexed(std::size_t n, const int *idx, const double *x,
                                         const double *y)
{
  return geometry(n, [&](std::size_t k, double &vx, double &vy) {
    vx = x[idx[k]];
    vy = y[idx[k]];
  });
}

PolygonArea polygon_area(std::size_t n, const double *x, const double *y)
{
  PolygonArea g;
  if (n == 0) return g;
  const double x0 = x[0], y0 = y[0];
  double a2 = 0.0, px = 0.0, py = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = k + 1 < n ? k + 1 : 0;
    const double qx = x[next] - x0, qy = y[next] - y0;
    a2 += px * qy - qx * py;
    g.perimeter_bound += std::fabs(qx - px) + std::fabs(qy - py);
    px = qx;
    py = qy;
  }
  g.area = 0.5 * a2;
  return g;
}

} // namespace pipedomain
