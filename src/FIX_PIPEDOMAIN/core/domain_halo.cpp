#include "domain_halo.h"

#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace pipedomain {

namespace {
  constexpr int TAG_IDS = 7301, TAG_VALUES = 7302;
} // namespace

DomainHalo::DomainHalo(MPI_Comm comm_in, const std::vector<std::int64_t> &owned_ids,
                       const std::vector<std::int64_t> &wanted_ids,
                       const std::vector<int> &wanted_owner) :
    comm(comm_in)
{
  int nprocs = 1;
  MPI_Comm_size(comm, &nprocs);
  // what this rank asks of each owner, in a fixed order (by owner, then as listed)
  std::map<int, std::vector<int>> asked; // owner -> wanted slots
  for (std::size_t w = 0; w < wanted_ids.size(); ++w)
    asked[wanted_owner[w]].push_back(static_cast<int>(w));
  std::vector<int> ask_count(nprocs, 0), asked_of_me(nprocs, 0);
  for (const auto &a : asked) ask_count[a.first] = static_cast<int>(a.second.size());
  // the one collective of the build: how many values each rank asks of each other rank
  MPI_Alltoall(ask_count.data(), 1, MPI_INT, asked_of_me.data(), 1, MPI_INT, comm);

  std::vector<int> peer_ranks;
  for (int p = 0; p < nprocs; ++p)
    if (ask_count[p] > 0 || asked_of_me[p] > 0) peer_ranks.push_back(p);
  int nsend = 0;
  for (int p : peer_ranks) {
    Peer peer{p, nsend, asked_of_me[p], static_cast<int>(recv_slot.size()), ask_count[p]};
    nsend += asked_of_me[p];
    if (ask_count[p] > 0) recv_slot.insert(recv_slot.end(), asked[p].begin(), asked[p].end());
    peers.push_back(peer);
  }

  // the ids themselves, once: each owner learns which of its domains each peer reads
  std::vector<long long> ask_ids(recv_slot.size()), ids_of_me(nsend);
  for (std::size_t r = 0; r < recv_slot.size(); ++r) ask_ids[r] = wanted_ids[recv_slot[r]];
  requests.clear();
  for (const Peer &peer : peers) {
    requests.emplace_back();
    MPI_Irecv(ids_of_me.data() + peer.send_first, peer.send_count, MPI_LONG_LONG, peer.rank,
              TAG_IDS, comm, &requests.back());
    requests.emplace_back();
    MPI_Isend(ask_ids.data() + peer.recv_first, peer.recv_count, MPI_LONG_LONG, peer.rank, TAG_IDS,
              comm, &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);

  // where each id asked of this rank is (no map where nobody asks: one rank, or no rank
  // boundary crosses a pipe)
  std::unordered_map<std::int64_t, int> local_of;
  if (nsend > 0)
    for (std::size_t d = 0; d < owned_ids.size(); ++d) local_of[owned_ids[d]] = static_cast<int>(d);
  send_index.resize(nsend);
  for (int s = 0; s < nsend; ++s) {
    auto it = local_of.find(ids_of_me[s]);
    if (it == local_of.end())
      throw std::runtime_error("domain halo: a neighbouring rank reads domain " +
                               std::to_string(ids_of_me[s]) + ", which its owner does not hold");
    send_index[s] = it->second;
  }
  send_buf.resize(nsend);
  recv_buf.resize(recv_slot.size());
}

void DomainHalo::exchange(const double *owned, double *wanted) const
{
  for (std::size_t s = 0; s < send_index.size(); ++s) send_buf[s] = owned[send_index[s]];
  requests.clear();
  for (const Peer &peer : peers) {
    if (peer.recv_count > 0) {
      requests.emplace_back();
      MPI_Irecv(recv_buf.data() + peer.recv_first, peer.recv_count, MPI_DOUBLE, peer.rank,
                TAG_VALUES, comm, &requests.back());
    }
    if (peer.send_count > 0) {
      requests.emplace_back();
      MPI_Isend(send_buf.data() + peer.send_first, peer.send_count, MPI_DOUBLE, peer.rank,
                TAG_VALUES, comm, &requests.back());
    }
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t r = 0; r < recv_slot.size(); ++r) wanted[recv_slot[r]] = recv_buf[r];
}

} // namespace pipedomain
