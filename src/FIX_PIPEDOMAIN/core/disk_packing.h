/* FIX_PIPEDOMAIN core: dense polydisperse 2D disk packings for bonded specimens.

   Constructive "touch two" placement: every new disk touches two existing objects (disks,
   box walls or hole rims) and overlaps nothing. Growth starts on the bottom wall and always
   fills the lowest free spot next, like a deposition, which keeps the packing compact. The result
   has zero overlap (no locked-in stress) and every contact exactly closed, so bonding with a tiny
   tolerance leaves no gap for Eq. 4 to turn into spurious aperture. */

#ifndef PIPEDOMAIN_DISK_PACKING_H
#define PIPEDOMAIN_DISK_PACKING_H

#include <cstdint>
#include <string>
#include <vector>

namespace pipedomain {

struct Disk {
  double x, y, r;
  int type;
};

struct CircularHole {
  double x, y, r;
};

// Disks whose centre lies inside the zone get its atom type (later zones win).
struct Zone {
  int type = 1;
  std::vector<double> polygon; // x0 y0 x1 y1 ... (simple polygon), or empty for a ring
  double cx = 0, cy = 0, r_in = 0, r_out = 0; // annulus r_in <= |x - c| < r_out
  bool contains(double x, double y) const;
};

struct PackingSpec {
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  double rmin = 0.01, rmax = 0.015; // radii uniform in [rmin, rmax]
  std::uint64_t seed = 1;
  std::vector<CircularHole> holes;
  std::vector<Zone> zones;
  int base_type = 1;
  // Fill gaps the drawn radius misses with the largest radius in [rmin, r) that fits: denser
  // near walls and holes, at the price of extra small disks (reported by PackingStats).
  bool fill_gaps = true;
  static constexpr double MAX_DISKS = 5e7; // ~10 GiB of data file: beyond a laptop's run
  // an error message, or empty
  std::string validate() const;
  // the most disks of radius rmin the box could take (area / (pi rmin^2))
  double disk_bound() const;
};

struct PackingStats {
  double porosity = 0;          // 1 - disk area / (box area - hole area)
  double mean_coordination = 0; // touching neighbours per disk (relative gap <= 1e-9)
  double seconds = 0;
};

std::vector<Disk> pack_disks(const PackingSpec &spec, PackingStats *stats = nullptr);

// Porosity and coordination of a packing within the spec's box and holes.
PackingStats packing_stats(const PackingSpec &spec, const std::vector<Disk> &disks);

// LAMMPS data file for atom_style hybrid sphere bond (columns: id type x y z diameter
// density molecule). read_data gives 3D masses: decks follow with set ... density/disc.
void write_lammps_data(const std::string &path, const PackingSpec &spec,
                       const std::vector<Disk> &disks, double density, const std::string &note);

} // namespace pipedomain

#endif
