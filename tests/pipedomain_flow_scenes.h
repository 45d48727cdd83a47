// Scenes for the seepage tests (test helper): a hexagonal column with straight side walls.
#ifndef PIPEDOMAIN_TEST_FLOW_SCENES_H
#define PIPEDOMAIN_TEST_FLOW_SCENES_H

#include "domain_scenes.h"
#include "fix_pipedomain.h"

#include "disk_packing.h"

#include <cmath>
#include <string>

// Equal disks of radius R in ncol columns along y (x = sqrt(3) R i, y = 2 R j + (i % 2) R):
// the side walls are straight bond chains, as an exact linear field needs (method-notes 6).
inline void write_hex_columns(const std::string &path, int ncol, int nrow, double R)
{
  std::vector<pipedomain::Disk> disks;
  for (int i = 0; i < ncol; ++i)
    for (int j = 0; j < nrow; ++j) disks.push_back({std::sqrt(3.0) * R * i, 2 * R * j + (i % 2) * R, R, 1});
  pipedomain::PackingSpec spec;
  spec.xlo = -2 * R;
  spec.xhi = std::sqrt(3.0) * R * (ncol - 1) + 2 * R;
  spec.ylo = -2 * R;
  spec.yhi = 2 * R * nrow + 2 * R;
  pipedomain::write_lammps_data(path, spec, disks, 2500.0, "hex columns");
}

inline LAMMPS_NS::FixPipedomain *flow_fix(LammpsSession &s, const std::string &id = "flow")
{
  auto *m = s.lmp->modify;
  return dynamic_cast<LAMMPS_NS::FixPipedomain *>(m->fix[m->find_fix(id)]);
}

struct DomainPressure {
  double id, p;
  bool operator<(const DomainPressure &o) const { return id < o.id; }
};

// (id, pressure) of every domain from all ranks, sorted by id
inline std::vector<DomainPressure> all_pressures(LammpsSession &s, MPI_Comm comm)
{
  auto *net = network(s);
  const auto &p = flow_fix(s)->domain_pressures();
  std::vector<double> mine;
  for (int d = 0; d < net->num_domains(); ++d) mine.insert(mine.end(), {static_cast<double>(net->dom_id[d]), p[d]});
  const std::vector<double> all = gather_rows(mine, comm);
  std::vector<DomainPressure> rows;
  for (std::size_t k = 0; k < all.size(); k += 2) rows.push_back({all[k], all[k + 1]});
  std::sort(rows.begin(), rows.end());
  return rows;
}

#endif
