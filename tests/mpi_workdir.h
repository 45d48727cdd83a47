// A temporary folder made by rank 0 and known to every rank (test helper).
#ifndef PIPEDOMAIN_TEST_MPI_WORKDIR_H
#define PIPEDOMAIN_TEST_MPI_WORKDIR_H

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

#endif
