/* FIX_PIPEDOMAIN core: the collectives of the network build (network_build.h) over an MPI
   communicator. Called only at rebuilds, never on the per-step path. */

#ifndef PIPEDOMAIN_RANK_EXCHANGE_MPI_H
#define PIPEDOMAIN_RANK_EXCHANGE_MPI_H

#include "network_build.h"

#include <mpi.h>

namespace pipedomain {

// every rank's values concatenated in rank order on rank 0 (empty elsewhere); collective.
// For what one rank writes or assembles (VTK files, the split domains' rows).
std::vector<double> gather_on_root(MPI_Comm comm, const std::vector<double> &mine);

class MpiExchange : public RankExchange {
 public:
  explicit MpiExchange(MPI_Comm comm) : comm(comm) {}
  void sum(double *v, int n) override;
  void max(std::int64_t *v, int n) override;
  std::vector<OpenHalfEdge> gather(const std::vector<OpenHalfEdge> &mine) override;

 private:
  MPI_Comm comm;
};

} // namespace pipedomain

#endif
