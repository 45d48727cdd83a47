#include "face_stitching.h"

#include <algorithm>
#include <cmath>

namespace pipedomain {

std::vector<StitchedFace> stitch_faces(std::vector<OpenHalfEdge> &rec)
{
  auto less = [](const OpenHalfEdge &a, const OpenHalfEdge &b) {
    return a.origin < b.origin || (a.origin == b.origin && a.target < b.target);
  };
  std::sort(rec.begin(), rec.end(), less);
  auto find = [&](std::int64_t o, std::int64_t t) {
    OpenHalfEdge probe{o, t, 0, 0, 0, 0, 0};
    auto it = std::lower_bound(rec.begin(), rec.end(), probe, less);
    if (it == rec.end() || it->origin != o || it->target != t) return -1;
    return static_cast<int>(it - rec.begin());
  };
  const int n = static_cast<int>(rec.size());
  std::vector<char> seen(n, 0);
  std::vector<StitchedFace> faces;
  for (int s = 0; s < n; ++s) {
    if (seen[s]) continue;
    StitchedFace f;
    int k = s;
    while (true) {
      seen[k] = 1;
      f.members.push_back(k);
      const int nx = find(rec[k].target, rec[k].next_target);
      if (nx == s) {
        f.closed = true;
        break;
      }
      if (nx < 0 || seen[nx]) break;
      k = nx;
    }
    if (f.closed) {
      const int m = static_cast<int>(f.members.size());
      std::vector<double> px(m), py(m);
      double sx = rec[s].x, sy = rec[s].y, scale = 0.0;
      for (int j = 0; j < m; ++j) {
        px[j] = sx;
        py[j] = sy;
        sx += rec[f.members[j]].dx;
        sy += rec[f.members[j]].dy;
        scale += std::fabs(rec[f.members[j]].dx) + std::fabs(rec[f.members[j]].dy);
      }
      f.wraps = std::fabs(sx - rec[s].x) + std::fabs(sy - rec[s].y) > 1e-9 * scale;
      f.geometry = polygon_geometry(m, px.data(), py.data());
    }
    faces.push_back(std::move(f));
  }
  return faces;
}

} // namespace pipedomain
