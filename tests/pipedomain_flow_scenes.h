// Scenes for the seepage tests (test helper): a hexagonal column with straight side walls.
#ifndef PIPEDOMAIN_TEST_FLOW_SCENES_H
#define PIPEDOMAIN_TEST_FLOW_SCENES_H

#include "domain_scenes.h"
#include "fix_pipedomain.h"

#include "disk_packing.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

// Equal disks of radius R in ncol columns along y (x = sqrt(3) R i, y = 2 R j + (i % 2) R):
// the side walls are straight bond chains, as an exact linear field needs (doc/theory.md 6).
inline void write_hex_columns(const std::string &path, int ncol, int nrow, double R)
{
  std::vector<pipedomain::Disk> disks;
  for (int i = 0; i < ncol; ++i)
    for (int j = 0; j < nrow; ++j)
      disks.push_back({std::sqrt(3.0) * R * i, 2 * R * j + (i % 2) * R, R, 1});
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
  for (int d = 0; d < net->num_domains(); ++d)
    mine.insert(mine.end(), {static_cast<double>(net->dom_id[d]), p[d]});
  int me = 0; // split domains (the same on every rank) from the first
  MPI_Comm_rank(comm, &me);
  for (int s = 0; s < net->num_splits() && me == 0; ++s)
    mine.insert(mine.end(), {static_cast<double>(net->splits[s].id), p[net->num_domains() + s]});
  const std::vector<double> all = gather_rows(mine, comm);
  std::vector<DomainPressure> rows;
  for (std::size_t k = 0; k < all.size(); k += 2) rows.push_back({all[k], all[k + 1]});
  std::sort(rows.begin(), rows.end());
  return rows;
}

// ---- the serial flow scenes of the fix tests ----
namespace flow_scene {

inline std::string file_text(const std::string &path)
{
  std::string text;
  if (std::FILE *f = std::fopen(path.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  return text;
}

inline std::string tmp(const std::string &name)
{
  static std::string dir;
  if (dir.empty()) {
    char buf[] = "/tmp/pipedomain_flow_XXXXXX";
    dir = mkdtemp(buf);
  }
  return dir + "/" + name;
}

constexpr double R = 0.0125, A0 = 1e-5, MU = 0.8, P0 = 1e6; // MU prints exactly

inline std::vector<std::string> flow_model(const std::string &data, const std::string &fix_args,
                                           const std::vector<std::string> &regions)
{
  auto s = data_scene(data, "f f p", 0.15);
  s.insert(s.end(), regions.begin(), regions.end());
  auto m = bonded_model();
  s.insert(s.end(), m.begin(), m.end());
  s.push_back("compute net all pipedomain/polygon");
  s.push_back("fix flow all pipedomain net mu " + std::to_string(MU) + " aperture 1e-5 1e6 0 " +
              fix_args);
  s.push_back("thermo_style custom step f_flow[*]");
  s.push_back("thermo 100");
  return s;
}

inline std::vector<std::string> column_regions()
{
  return {"region top block INF INF 0.57 INF INF INF units box",
          "region bot block INF INF INF 0.03 INF INF units box"};
}

inline std::string random_column()
{
  const std::string path = tmp("column.data");
  pipedomain::PackingSpec s;
  s.xhi = 0.2;
  s.yhi = 0.6;
  s.seed = 2;
  pipedomain::write_lammps_data(path, s, pipedomain::pack_disks(s), 2500.0, "flow test");
  return path;
}

} // namespace flow_scene

#endif
