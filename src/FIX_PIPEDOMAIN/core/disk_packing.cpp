#include "disk_packing.h"
#include "contact_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <queue>
#include <random>
#include <stdexcept>

namespace pipedomain {

namespace {

  constexpr double kTouchTol = 1e-9; // relative slack on "touching" and "no overlap"

  // Uniform cell grid over the box holding disk indices, cell size 2 rmax.
  class DiskGrid {
   public:
    DiskGrid(const PackingSpec &s) :
        xlo_(s.xlo), ylo_(s.ylo), cell_(2.0 * s.rmax),
        nx_(std::max(1, static_cast<int>(std::ceil((s.xhi - s.xlo) / cell_)))),
        ny_(std::max(1, static_cast<int>(std::ceil((s.yhi - s.ylo) / cell_)))),
        cells_(static_cast<size_t>(nx_) * ny_)
    {
    }
    void insert(int id, double x, double y) { cells_[index(cx(x), cy(y))].push_back(id); }
    // Calls f(id) for disks in cells overlapping the square of half-width reach around (x, y).
    template <class F> void for_near(double x, double y, double reach, F &&f) const
    {
      const int x0 = std::max(0, cx(x - reach)), x1 = std::min(nx_ - 1, cx(x + reach));
      const int y0 = std::max(0, cy(y - reach)), y1 = std::min(ny_ - 1, cy(y + reach));
      for (int j = y0; j <= y1; ++j)
        for (int i = x0; i <= x1; ++i)
          for (int id : cells_[index(i, j)]) f(id);
    }

   private:
    int cx(double x) const
    {
      return std::min(nx_ - 1, std::max(0, static_cast<int>(std::floor((x - xlo_) / cell_))));
    }
    int cy(double y) const
    {
      return std::min(ny_ - 1, std::max(0, static_cast<int>(std::floor((y - ylo_) / cell_))));
    }
    size_t index(int i, int j) const { return static_cast<size_t>(j) * nx_ + i; }
    double xlo_, ylo_, cell_;
    int nx_, ny_;
    std::vector<std::vector<int>> cells_;
  };

  struct Point {
    double x, y;
  };

  // Centres at distance da from a and db from b (two circles intersected).
  int circle_circle(Point a, double da, Point b, double db, Point out[2])
  {
    const double ex = b.x - a.x, ey = b.y - a.y, dd = std::sqrt(ex * ex + ey * ey);
    if (dd <= 0.0 || dd > da + db || dd < std::fabs(da - db)) return 0;
    const double along = (da * da - db * db + dd * dd) / (2.0 * dd);
    const double h = std::sqrt(std::max(0.0, da * da - along * along));
    const double ux = ex / dd, uy = ey / dd;
    out[0] = {a.x + along * ux - h * uy, a.y + along * uy + h * ux};
    out[1] = {a.x + along * ux + h * uy, a.y + along * uy - h * ux};
    return 2;
  }

  // Centres at distance da from a on the line x = c (vertical) or y = c (horizontal).
  int circle_line(Point a, double da, bool vertical, double c, Point out[2])
  {
    const double off = vertical ? c - a.x : c - a.y;
    if (std::fabs(off) > da) return 0;
    const double h = std::sqrt(da * da - off * off);
    if (vertical) {
      out[0] = {c, a.y + h};
      out[1] = {c, a.y - h};
    } else {
      out[0] = {a.x + h, c};
      out[1] = {a.x - h, c};
    }
    return 2;
  }

} // namespace

bool Zone::contains(double x, double y) const
{
  if (polygon.empty()) {
    const double d = std::hypot(x - cx, y - cy);
    return d >= r_in && d < r_out;
  }
  bool inside = false;
  const size_t n = polygon.size() / 2;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = polygon[2 * i], yi = polygon[2 * i + 1];
    const double xj = polygon[2 * j], yj = polygon[2 * j + 1];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

double PackingSpec::disk_bound() const
{
  return (xhi - xlo) * (yhi - ylo) / (M_PI * rmin * rmin);
}

std::string PackingSpec::validate() const
{
  for (double v : {xlo, xhi, ylo, yhi})
    if (!std::isfinite(v)) return "box bounds must be finite numbers";
  if (!std::isfinite(rmin) || !std::isfinite(rmax)) return "radii must be finite numbers";
  if (!(xhi > xlo) || !(yhi > ylo)) return "box must have xhi > xlo and yhi > ylo";
  if (!(rmin > 0.0) || !(rmax >= rmin)) return "radii must satisfy 0 < rmin <= rmax";
  if (2.0 * rmax > std::min(xhi - xlo, yhi - ylo)) return "box is narrower than one disk";
  // gap filling goes down to rmin: the box could take up to this many disks
  if (disk_bound() > MAX_DISKS)
    return "the box holds up to " + std::to_string(static_cast<long long>(disk_bound())) +
           " disks of radius rmin, more than " + std::to_string(static_cast<long long>(MAX_DISKS)) +
           ": raise rmin or pack a smaller box";
  for (std::size_t k = 0; k < holes.size(); ++k) {
    const auto &h = holes[k];
    if (!std::isfinite(h.x) || !std::isfinite(h.y) || !std::isfinite(h.r))
      return "hole values must be finite numbers";
    if (!(h.r > 0.0)) return "hole radius must be > 0";
    // the porosity counts the box minus the holes: a hole must lie in the box, apart from the
    // others
    if (h.x - h.r < xlo || h.x + h.r > xhi || h.y - h.r < ylo || h.y + h.r > yhi)
      return "hole " + std::to_string(k + 1) + " reaches outside the box";
    for (std::size_t q = 0; q < k; ++q)
      if (std::hypot(h.x - holes[q].x, h.y - holes[q].y) < h.r + holes[q].r)
        return "holes " + std::to_string(q + 1) + " and " + std::to_string(k + 1) + " overlap";
  }
  for (const auto &z : zones) {
    if (z.type < 1) return "zone type must be >= 1";
    if (z.polygon.empty() && !(z.r_out > z.r_in)) return "ring zone needs r_out > r_in";
    if (!z.polygon.empty() && (z.polygon.size() % 2 || z.polygon.size() < 6))
      return "polygon zone needs at least 3 vertices";
  }
  if (base_type < 1) return "base type must be >= 1";
  return {};
}

std::vector<Disk> pack_disks(const PackingSpec &s, PackingStats *stats)
{
  const std::string bad = s.validate();
  if (!bad.empty()) throw std::invalid_argument(bad);
  const auto t0 = std::chrono::steady_clock::now();

  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> radius(s.rmin, s.rmax);
  std::vector<Disk> disks;
  DiskGrid grid(s);

  auto fits = [&](double x, double y, double r) {
    const double slack = kTouchTol * r;
    if (x - r < s.xlo - slack || x + r > s.xhi + slack) return false;
    if (y - r < s.ylo - slack || y + r > s.yhi + slack) return false;
    for (const auto &h : s.holes) {
      const double reach = (h.r + r) * (1.0 - kTouchTol);
      if ((x - h.x) * (x - h.x) + (y - h.y) * (y - h.y) < reach * reach) return false;
    }
    bool ok = true;
    grid.for_near(x, y, r + s.rmax, [&](int id) {
      const Disk &o = disks[id];
      const double reach = (o.r + r) * (1.0 - kTouchTol);
      if ((x - o.x) * (x - o.x) + (y - o.y) * (y - o.y) < reach * reach) ok = false;
    });
    return ok;
  };

  // Seed on the bottom wall, mid-width (or at the left corner if a hole is in the way).
  Point seed{0.5 * (s.xlo + s.xhi), s.ylo};
  {
    double r = radius(rng);
    seed.y = s.ylo + r;
    if (!fits(seed.x, seed.y, r)) seed = {s.xlo + r, s.ylo + r};
    if (!fits(seed.x, seed.y, r)) throw std::invalid_argument("no room for the first disk");
    disks.push_back({seed.x, seed.y, r, s.base_type});
    grid.insert(0, seed.x, seed.y);
    // a second disk touching the first, so that "touch two" has something to start from
    const double r2 = radius(rng);
    for (double ang = 0.0; ang < 2.0 * M_PI; ang += M_PI / 8.0) {
      const double x = seed.x + (r + r2) * std::cos(ang), y = seed.y + (r + r2) * std::sin(ang);
      if (fits(x, y, r2)) {
        disks.push_back({x, y, r2, s.base_type});
        grid.insert(1, x, y);
        break;
      }
    }
  }
  // Growth order: lowest spot first, like deposition; x breaks ties. Denser than radial
  // growth from a centre seed against walls (0.187 vs 0.190 on the paper's column).
  const double width = s.xhi - s.xlo;
  auto priority = [&](Point p) {
    return (p.y - s.ylo) + 1e-3 * s.rmin * (p.x - s.xlo) / width;
  };

  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
  for (int i = 0; i < static_cast<int>(disks.size()); ++i)
    front.push({priority({disks[i].x, disks[i].y}), i});

  // Best spot for a disk of radius rr touching disk a and one more object; false if none.
  auto best_spot = [&](int a, double rr, Point &best, double &best_key) {
    const Disk A = disks[a];
    const Point pa{A.x, A.y};
    const double da = A.r + rr;
    bool found = false;
    auto consider = [&](const Point *c, int nc) {
      for (int k = 0; k < nc; ++k)
        if ((!found || priority(c[k]) < best_key) && fits(c[k].x, c[k].y, rr)) {
          found = true;
          best = c[k];
          best_key = priority(c[k]);
        }
    };
    Point c[2];
    grid.for_near(A.x, A.y, da + rr + s.rmax, [&](int b) {
      if (b == a) return;
      consider(c, circle_circle(pa, da, {disks[b].x, disks[b].y}, disks[b].r + rr, c));
    });
    for (const auto &h : s.holes) consider(c, circle_circle(pa, da, {h.x, h.y}, h.r + rr, c));
    consider(c, circle_line(pa, da, true, s.xlo + rr, c));
    consider(c, circle_line(pa, da, true, s.xhi - rr, c));
    consider(c, circle_line(pa, da, false, s.ylo + rr, c));
    consider(c, circle_line(pa, da, false, s.yhi - rr, c));
    return found;
  };

  double r = radius(rng);
  while (!front.empty()) {
    const int a = front.top().second;
    Point spot{0, 0};
    double key = 0, placed_r = r;
    if (!best_spot(a, r, spot, key)) {
      // Gap filling: the drawn radius does not fit next to A; if the smallest does, place
      // the largest radius in [rmin, r) that fits (bisection), else retire A for good.
      if (!(s.fill_gaps && r > s.rmin && best_spot(a, s.rmin, spot, key))) {
        front.pop();
        continue;
      }
      double lo = s.rmin, hi = r;
      for (int it = 0; it < 12; ++it) {
        const double mid = 0.5 * (lo + hi);
        Point p;
        double pd2;
        if (best_spot(a, mid, p, pd2)) {
          lo = mid;
          spot = p;
          key = pd2;
        } else {
          hi = mid;
        }
      }
      placed_r = lo;
    }
    const int id = static_cast<int>(disks.size());
    disks.push_back({spot.x, spot.y, placed_r, s.base_type});
    grid.insert(id, spot.x, spot.y);
    front.push({key, id});
    if (placed_r == r) r = radius(rng);
  }

  for (auto &d : disks)
    for (const auto &z : s.zones)
      if (z.contains(d.x, d.y)) d.type = z.type;

  if (stats) {
    *stats = packing_stats(s, disks);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return disks;
}

PackingStats packing_stats(const PackingSpec &s, const std::vector<Disk> &disks)
{
  PackingStats st;
  double area = (s.xhi - s.xlo) * (s.yhi - s.ylo), solid = 0.0;
  for (const auto &h : s.holes) area -= M_PI * h.r * h.r;
  std::vector<double> x, y, r;
  for (const auto &d : disks) {
    solid += M_PI * d.r * d.r;
    x.push_back(d.x);
    y.push_back(d.y);
    r.push_back(d.r);
  }
  st.porosity = 1.0 - solid / area;
  const auto pairs =
      find_close_pairs(static_cast<int>(disks.size()), x.data(), y.data(), r.data(), kTouchTol);
  st.mean_coordination = disks.empty() ? 0.0 : 2.0 * pairs.size() / disks.size();
  return st;
}

void write_lammps_data(const std::string &path, const PackingSpec &s,
                       const std::vector<Disk> &disks, double density, const std::string &note)
{
  FILE *fp = std::fopen(path.c_str(), "w");
  if (!fp) throw std::runtime_error("cannot open " + path + " for writing");
  int ntypes = s.base_type;
  for (const auto &d : disks) ntypes = std::max(ntypes, d.type);
  std::fprintf(
      fp,
      "LAMMPS data file: %s (read_data FILE extra/bond/types NTYPES extra/bond/per/atom 10 "
      "extra/special/per/atom 40)\n\n",
      note.c_str());
  std::fprintf(fp, "%zu atoms\n%d atom types\n\n", disks.size(), ntypes);
  std::fprintf(fp, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\n", s.xlo, s.xhi,
               s.ylo, s.yhi);
  std::fprintf(fp, "Atoms # hybrid\n\n");
  for (size_t i = 0; i < disks.size(); ++i)
    std::fprintf(fp, "%zu %d %.17g %.17g 0 %.17g %.17g 0\n", i + 1, disks[i].type, disks[i].x,
                 disks[i].y, 2.0 * disks[i].r, density);
  std::fclose(fp);
}

} // namespace pipedomain
