// A temporary folder made by rank 0 and known to every rank (test helper).
#ifndef PIPEDOMAIN_TEST_MPI_WORKDIR_H
#define PIPEDOMAIN_TEST_MPI_WORKDIR_H

#include "disk_packing.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>

inline int world_rank()
{
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

inline std::string mpi_workdir()
{
  static std::string dir;
  if (dir.empty()) {
    char buf[64] = "/tmp/pipedomain_mpi_XXXXXX";
    if (world_rank() == 0 && !mkdtemp(buf)) std::perror("mkdtemp");
    MPI_Bcast(buf, sizeof(buf), MPI_CHAR, 0, MPI_COMM_WORLD);
    dir = buf;
  }
  return dir;
}

// A w x h packing of the default radii written by rank 0 into the work folder, for all ranks.
inline std::string shared_packing(const std::string &name, double w, double h, int seed)
{
  const std::string path = mpi_workdir() + "/" + name;
  if (world_rank() == 0) {
    pipedomain::PackingSpec s;
    s.xhi = w;
    s.yhi = h;
    s.seed = seed;
    pipedomain::write_lammps_data(path, s, pipedomain::pack_disks(s), 2500.0, name);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

#endif
