/* FIX_PIPEDOMAIN core: the domain halo, a point-to-point exchange of per-domain values
   between the ranks whose domains share pipes.

   Each rank owns some domains and reads, across its pipes, the values of some domains of
   other ranks (its "wanted" list: domain id and owner rank). The halo is built once per
   network rebuild: one count exchange and one message per neighbouring rank tell every owner
   which of its domains each neighbour reads. Every exchange after that sends, to each
   neighbour only, the values of exactly those domains, in an order both sides agreed on at
   the build: no per-atom tables, no ids on the wire, no global collective.

   Used by every pressure solver: the explicit update after each sub-step, the implicit one
   for its row numbers, anchoring flags, diagonals and pressures. */

#ifndef PIPEDOMAIN_DOMAIN_HALO_H
#define PIPEDOMAIN_DOMAIN_HALO_H

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace pipedomain {

class DomainHalo {
 public:
  DomainHalo() = default;
  // owned_ids[d]: id of owned domain d; wanted_ids / wanted_owner: the remote domains this
  // rank reads, each once. Collective over comm. Throws std::runtime_error naming the id if
  // a neighbour asks for a domain its owner does not hold.
  DomainHalo(MPI_Comm comm, const std::vector<std::int64_t> &owned_ids,
             const std::vector<std::int64_t> &wanted_ids, const std::vector<int> &wanted_owner);

  // wanted[w] = owned[d] of the owner of wanted_ids[w]; collective over the neighbours
  void exchange(const double *owned, double *wanted) const;

  int num_wanted() const { return static_cast<int>(recv_slot.size()); }
  int num_neighbours() const { return static_cast<int>(peers.size()); }
  std::int64_t values_sent() const { return static_cast<std::int64_t>(send_index.size()); }

 private:
  struct Peer {
    int rank;
    int send_first, send_count; // into send_index
    int recv_first, recv_count; // into recv_slot
  };
  MPI_Comm comm = MPI_COMM_NULL;
  std::vector<Peer> peers;
  std::vector<int> send_index; // owned domain of each value sent, grouped by peer
  std::vector<int> recv_slot;  // wanted slot of each value received, grouped by peer
  mutable std::vector<double> send_buf, recv_buf;
  mutable std::vector<MPI_Request> requests;
};

} // namespace pipedomain

#endif
