#include "rank_exchange_mpi.h"

#include <type_traits>

namespace pipedomain {

void MpiExchange::sum(double *v, int n)
{
  MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, comm);
}

void MpiExchange::max(std::int64_t *v, int n)
{
  MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_INT64_T, MPI_MAX, comm);
}

// The open half-edges of the voids: a few per boundary particle, gathered once per rebuild.
// Records travel as bytes (tags and positions together, copied exactly).
std::vector<OpenHalfEdge> MpiExchange::gather(const std::vector<OpenHalfEdge> &mine)
{
  static_assert(std::is_trivially_copyable_v<OpenHalfEdge>);
  int nprocs = 1;
  MPI_Comm_size(comm, &nprocs);
  const int record = static_cast<int>(sizeof(OpenHalfEdge));
  int nmine = static_cast<int>(mine.size()) * record;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int p = 1; p < nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<OpenHalfEdge> every((displs.back() + counts.back()) / record);
  MPI_Allgatherv(mine.data(), nmine, MPI_BYTE, every.data(), counts.data(), displs.data(), MPI_BYTE,
                 comm);
  return every;
}

std::vector<double> gather_on_root(MPI_Comm comm, const std::vector<double> &mine)
{
  int me = 0, np = 1, n = static_cast<int>(mine.size());
  MPI_Comm_rank(comm, &me);
  MPI_Comm_size(comm, &np);
  std::vector<int> counts(np), displs(np, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  std::vector<double> all;
  if (me == 0) {
    for (int p = 1; p < np; ++p) displs[p] = displs[p - 1] + counts[p - 1];
    all.resize(displs.back() + counts.back());
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              comm);
  return all;
}

} // namespace pipedomain
