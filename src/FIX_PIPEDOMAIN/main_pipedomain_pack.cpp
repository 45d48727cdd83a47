/* pipedomain_pack: writes a dense polydisperse 2D disk packing as a LAMMPS data file.
   See doc/pipedomain_pack.rst. */

#include "disk_packing.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pipedomain;

static const char *usage =
    "usage: pipedomain_pack -o FILE [options]\n"
    "  --box XLO XHI YLO YHI      rectangle to fill (default 0 1 0 2)\n"
    "  --radius RMIN RMAX         radii uniform in [RMIN, RMAX] (default 0.01 0.015)\n"
    "  --seed N                   random seed (default 1)\n"
    "  --density RHO              density written to the data file (default 2500)\n"
    "  --type T                   atom type of ordinary disks (default 1)\n"
    "  --hole X Y R               circular hole left empty (repeatable)\n"
    "  --polygon T X1 Y1 X2 Y2 X3 Y3 [...] ;   disks centred inside get type T\n"
    "  --ring T X Y RIN ROUT      disks centred in the annulus get type T\n"
    "  --porosity N TOL           fail unless |porosity - N| <= TOL\n"
    "  --no-fill                  no gap filling with smaller radii (exactly uniform radii)\n";

static double num(char **argv, int &i, int argc)
{
  if (++i >= argc) throw std::invalid_argument(std::string("missing value after ") + argv[i - 1]);
  char *end = nullptr;
  const double v = std::strtod(argv[i], &end);
  if (*end || end == argv[i]) throw std::invalid_argument(std::string("not a number: ") + argv[i]);
  if (!std::isfinite(v))
    throw std::invalid_argument(std::string("not a finite number: ") + argv[i]);
  return v;
}

static long whole(char **argv, int &i, int argc, long lo)
{
  const double v = num(argv, i, argc);
  if (v != std::floor(v) || v < lo || v > 2147483647.0)
    throw std::invalid_argument(std::string("not a whole number >= ") + std::to_string(lo) + ": " +
                                argv[i]);
  return static_cast<long>(v);
}

int main(int argc, char **argv)
{
  PackingSpec spec;
  spec.xlo = 0;
  spec.xhi = 1;
  spec.ylo = 0;
  spec.yhi = 2;
  std::string out;
  double density = 2500.0, target = -1.0, target_tol = 0.0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-o") {
        if (++i >= argc) throw std::invalid_argument("missing file after -o");
        out = argv[i];
      } else if (a == "--box") {
        spec.xlo = num(argv, i, argc);
        spec.xhi = num(argv, i, argc);
        spec.ylo = num(argv, i, argc);
        spec.yhi = num(argv, i, argc);
      } else if (a == "--radius") {
        spec.rmin = num(argv, i, argc);
        spec.rmax = num(argv, i, argc);
      } else if (a == "--seed") {
        spec.seed = static_cast<std::uint64_t>(whole(argv, i, argc, 0));
      } else if (a == "--density") {
        density = num(argv, i, argc);
        if (!(density > 0.0)) throw std::invalid_argument("density must be > 0");
      } else if (a == "--type") {
        spec.base_type = static_cast<int>(whole(argv, i, argc, 1));
      } else if (a == "--hole") {
        CircularHole h;
        h.x = num(argv, i, argc);
        h.y = num(argv, i, argc);
        h.r = num(argv, i, argc);
        spec.holes.push_back(h);
      } else if (a == "--polygon") {
        Zone z;
        z.type = static_cast<int>(whole(argv, i, argc, 1));
        while (i + 1 < argc && std::string(argv[i + 1]) != ";")
          z.polygon.push_back(num(argv, i, argc));
        if (i + 1 < argc) ++i; // the closing ';'
        if (z.polygon.size() < 6) throw std::invalid_argument("--polygon needs 3 or more vertices");
        spec.zones.push_back(z);
      } else if (a == "--ring") {
        Zone z;
        z.type = static_cast<int>(whole(argv, i, argc, 1));
        z.cx = num(argv, i, argc);
        z.cy = num(argv, i, argc);
        z.r_in = num(argv, i, argc);
        z.r_out = num(argv, i, argc);
        spec.zones.push_back(z);
      } else if (a == "--porosity") {
        target = num(argv, i, argc);
        target_tol = num(argv, i, argc);
      } else if (a == "--no-fill") {
        spec.fill_gaps = false;
      } else if (a == "-h" || a == "--help") {
        std::fputs(usage, stdout);
        return 0;
      } else {
        throw std::invalid_argument("unknown option " + a);
      }
    }
    if (out.empty()) throw std::invalid_argument("no output file (-o FILE)");

    const std::string bad = spec.validate();
    if (!bad.empty()) throw std::invalid_argument(bad);
    // a large packing takes a while: say what is coming
    if (spec.disk_bound() > 1e6)
      std::printf("pipedomain_pack: packing %g x %g with radii %g-%g (up to %.3g disks)...\n",
                  spec.xhi - spec.xlo, spec.yhi - spec.ylo, spec.rmin, spec.rmax,
                  spec.disk_bound());
    PackingStats st;
    const auto disks = pack_disks(spec, &st);
    std::ostringstream note;
    note << "pipedomain_pack seed " << spec.seed << " radii " << spec.rmin << "-" << spec.rmax
         << " porosity " << st.porosity;
    write_lammps_data(out, spec, disks, density, note.str());
    std::printf("pipedomain_pack: %zu disks, porosity %.4f, mean coordination %.3f, %.3f s -> %s\n",
                disks.size(), st.porosity, st.mean_coordination, st.seconds, out.c_str());
    if (target >= 0.0 && std::fabs(st.porosity - target) > target_tol) {
      std::fprintf(stderr, "pipedomain_pack: porosity %.4f is outside %.4f +- %.4f\n", st.porosity,
                   target, target_tol);
      return 3;
    }
  } catch (const std::exception &e) {
    std::fprintf(stderr, "pipedomain_pack: %s\n%s", e.what(), usage);
    return 2;
  }
  return 0;
}
