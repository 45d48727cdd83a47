// The planarity test alone (make_planar, core; a benchmark, not a test): the bonded packing
// of bench_polygon (8 m x 8 m, radii 0.01-0.015 m, seed 3; ~108,000 disks), its disks in
// the order of spatial bins as LAMMPS sorts its atoms, its edges the touching pairs ranked
// as the network ranks them (distance over the sum of the radii). Prints the median of 15
// tests without a margin (nothing measured) and with the network's margin (a 16th of the
// longest edge: the clearance measured for the carry-over), with what they found.
//   bench_planarity [width height]
#include "contact_search.h"
#include "disk_packing.h"
#include "planar_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace pipedomain;

int main(int argc, char **argv)
{
  PackingSpec spec;
  spec.xhi = argc > 2 ? std::atof(argv[1]) : 8.0;
  spec.yhi = argc > 2 ? std::atof(argv[2]) : 8.0;
  spec.seed = 3;
  std::vector<Disk> disks = pack_disks(spec);
  const double bin = 0.02; // about LAMMPS's sort bin for these radii
  std::sort(disks.begin(), disks.end(), [&](const Disk &a, const Disk &b) {
    const long ay = std::lround(std::floor(a.y / bin)), by = std::lround(std::floor(b.y / bin));
    return ay < by || (ay == by && std::floor(a.x / bin) < std::floor(b.x / bin));
  });
  const int n = static_cast<int>(disks.size());
  std::vector<double> x(n), y(n), r(n);
  for (int i = 0; i < n; ++i) {
    x[i] = disks[i].x;
    y[i] = disks[i].y;
    r[i] = disks[i].r;
  }
  std::vector<GraphEdge> edges;
  std::vector<EdgeRank> rank;
  double longest = 0.0;
  for (const auto &p : find_close_pairs(n, x.data(), y.data(), r.data(), 1e-6)) {
    const double d = std::hypot(x[p.second] - x[p.first], y[p.second] - y[p.first]);
    longest = std::max(longest, d);
    edges.push_back({p.first, p.second});
    rank.push_back({d / (r[p.first] + r[p.second]), (static_cast<std::uint64_t>(p.first) << 32) |
                                                        static_cast<std::uint64_t>(p.second)});
  }
  std::printf("disks %d  edges %zu  longest edge %.4g m\n", n, edges.size(), longest);
  PlanarityBuffers buffers;
  for (const double margin : {0.0, longest / 16.0}) {
    std::vector<double> seconds;
    PlanarityReport report;
    for (int k = 0; k < 15; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      report = make_planar(x, y, edges, rank, buffers, margin);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(seconds.begin(), seconds.end());
    std::printf("margin %.4g m: median of 15 %.2f ms (fastest %.2f)  dropped %d  clearance "
                "%.4g m\n",
                margin, 1e3 * seconds[7], 1e3 * seconds[0], report.conflicts + report.duplicates,
                report.clearance);
  }
  return 0;
}
