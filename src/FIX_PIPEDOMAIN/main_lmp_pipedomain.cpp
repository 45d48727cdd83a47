/* lmp_pipedomain: Debian's LAMMPS plus the FIX_PIPEDOMAIN styles, same command line as lmp. */

#include "pipedomain_register.h"

#include "input.h"
#include "lammps.h"

#include <mpi.h>

#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  for (int i = 1; i < argc; i++)
    if ((strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "-help") == 0) && me == 0) {
      // LAMMPS prints its own help and exits inside its constructor, before styles can be
      // added, so the package's styles are listed first.
      printf("lmp_pipedomain: LAMMPS with package FIX_PIPEDOMAIN (pipe-domain seepage in "
             "bonded-particle DEM)\n\nStyles added by FIX_PIPEDOMAIN:\n");
      for (const auto &s : pipedomain::package_styles())
        if (s.summary) printf("  %-8s %-22s %s\n", s.kind_name(), s.name, s.summary);
      printf("\n");
      fflush(stdout);
    }
  auto *lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  pipedomain::register_styles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
