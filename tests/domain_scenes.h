// Bonded disk scenes for the pipe-domain network tests (test helper).
#ifndef PIPEDOMAIN_TEST_DOMAIN_SCENES_H
#define PIPEDOMAIN_TEST_DOMAIN_SCENES_H

#include "compute_pipedomain_polygon.h"
#include "lammps_session.h"

#include "modify.h"

#include <mpi.h>

#include <algorithm>
#include <string>
#include <vector>

// The model part every scene shares: parallel bonds on touching disks, no contact forces.
inline std::vector<std::string> bonded_model(double tol = 1e-6)
{
  return {"mass * 1.0",
          "set type * density/disc 2500",
          "pair_style zero 0.03",
          "pair_coeff * *",
          "bond_style parallel",
          "bond_coeff 1 20e9 2.5 1 1 2e8 1e8 80",
          "create_bonds/contact all btype 1 tol " + std::to_string(tol),
          "special_bonds lj/coul 1 1 1",
          "compute bp all bond/parallel"};
}

// The same with bond harmonic, which (unlike bond_style parallel) also runs with newton_bond
// off, where every bond is stored on both of its atoms
inline std::vector<std::string> harmonic_bonded_model(double tol = 1e-6)
{
  std::vector<std::string> m = bonded_model(tol);
  m.erase(std::remove_if(m.begin(), m.end(),
                         [](const std::string &c) {
                           return c.rfind("bond_", 0) == 0 || c.rfind("compute bp", 0) == 0;
                         }),
          m.end());
  const auto at = std::find_if(m.begin(), m.end(), [](const std::string &c) {
    return c.rfind("create_bonds", 0) == 0;
  });
  m.insert(at, {"bond_style harmonic", "bond_coeff 1 1e6 0.02"});
  return m;
}

// A scene's commands with another newton setting ("on", "on off": bonds stored twice)
inline std::vector<std::string> with_newton(std::vector<std::string> scene, const std::string &n)
{
  std::replace(scene.begin(), scene.end(), std::string("newton on"), "newton " + n);
  return scene;
}

inline std::vector<std::string> header(const std::string &boundary, double cutoff)
{
  return {"units si",
          "dimension 2",
          "boundary " + boundary,
          "atom_style hybrid sphere bond",
          "newton on",
          "comm_modify vel yes cutoff " + std::to_string(cutoff)};
}

// Equal disks of radius R = 0.01 on LAMMPS's 2D hex lattice (rows along x, touching):
// nx disks per row, 2 ny rows.
inline std::vector<std::string> hex_scene(int nx, int ny, const std::string &boundary = "f f p",
                                          double cutoff = 0.1)
{
  auto s = header(boundary, cutoff);
  s.insert(s.end(),
           {"lattice hex 0.02",
            "region box block 0 " + std::to_string(nx) + " 0 " + std::to_string(ny) + " -0.5 0.5",
            "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 40",
            "create_atoms 1 region box", "set type 1 diameter 0.02"});
  return s;
}

inline std::vector<std::string>
data_scene(const std::string &data, const std::string &boundary = "f f p", double cutoff = 0.15)
{
  auto s = header(boundary, cutoff);
  s.push_back("read_data " + data +
              " extra/bond/types 1 extra/bond/per/atom 10 extra/special/per/atom 40");
  return s;
}

// Delete the bonds inside a box: the faces there merge (a topology change).
inline std::vector<std::string> cut_bonds(double x0, double x1, double y0, double y1)
{
  return {"region cut block " + std::to_string(x0) + " " + std::to_string(x1) + " " +
              std::to_string(y0) + " " + std::to_string(y1) + " INF INF units box",
          "group cut region cut", "delete_bonds cut multi remove", "run 0"};
}

// A session continued from a restart file, with the network compute defined again.
inline std::vector<std::string> restarted_scene(const std::string &restart)
{
  return {"comm_modify vel yes cutoff 0.15",
          "read_restart " + restart,
          "pair_style zero 0.03",
          "pair_coeff * *",
          "compute net all pipedomain/polygon",
          "thermo_style custom step c_net[1]",
          "run 0"};
}

inline LAMMPS_NS::FixPipedomainNetwork *network(LammpsSession &s, const std::string &id = "net")
{
  auto *m = s.lmp->modify;
  return dynamic_cast<LAMMPS_NS::ComputePipedomainPolygon *>(m->compute[m->find_compute(id)])
      ->network();
}

struct DomainRow {
  double id, area, cx, cy, n;
  bool operator<(const DomainRow &o) const { return id < o.id; }
};

// Rows of ncol doubles from every rank, concatenated in rank order, on every rank.
inline std::vector<double> gather_rows(const std::vector<double> &mine, MPI_Comm comm)
{
  int n = static_cast<int>(mine.size()), np;
  MPI_Comm_size(comm, &np);
  std::vector<int> counts(np), displs(np, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int p = 1; p < np; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 comm);
  return all;
}

// Every domain of the network, from all ranks, sorted by id (on every rank); the split ones
// (the same on every rank) from the first.
inline std::vector<DomainRow> all_domains(LAMMPS_NS::FixPipedomainNetwork *net, MPI_Comm comm)
{
  net->geometry(true);
  std::vector<double> mine;
  for (int d = 0; d < net->num_domains(); ++d)
    mine.insert(mine.end(),
                {static_cast<double>(net->dom_id[d]), net->dom_area[d], net->dom_cx[d],
                 net->dom_cy[d], static_cast<double>(net->dom_first[d + 1] - net->dom_first[d])});
  int me = 0;
  MPI_Comm_rank(comm, &me);
  for (int s = 0; s < net->num_splits() && me == 0; ++s)
    mine.insert(mine.end(),
                {static_cast<double>(net->splits[s].id), net->split_area[s], net->split_cx[s],
                 net->split_cy[s], static_cast<double>(net->splits[s].x.size())});
  const std::vector<double> all = gather_rows(mine, comm);
  std::vector<DomainRow> rows;
  for (std::size_t k = 0; k < all.size(); k += 5)
    rows.push_back({all[k], all[k + 1], all[k + 2], all[k + 3], all[k + 4]});
  std::sort(rows.begin(), rows.end());
  return rows;
}

#endif
