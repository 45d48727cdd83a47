// The domain halo (core/domain_halo.h) on 1, 2 and 4 ranks: every rank reads the domains of
// its two ring neighbours and gets exactly their owners' values, on every exchange.
#include "domain_halo.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

using pipedomain::DomainHalo;

namespace {
int rank_of(MPI_Comm c)
{
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}
int size_of(MPI_Comm c)
{
  int n = 1;
  MPI_Comm_size(c, &n);
  return n;
}
constexpr int PER_RANK = 7;
std::int64_t id_on(int rank, int j)
{
  return 1000 * rank + 3 * j + 1;
} // not contiguous
} // namespace

TEST(DomainHalo, RingNeighboursReadTheirOwnersValuesOnEveryExchange)
{
  const int me = rank_of(MPI_COMM_WORLD), np = size_of(MPI_COMM_WORLD);
  std::vector<std::int64_t> owned(PER_RANK);
  for (int j = 0; j < PER_RANK; ++j) owned[j] = id_on(me, PER_RANK - 1 - j); // any order
  // the upper half of the left neighbour, the lower half of the right one (on one rank both
  // are this rank: a halo to itself, as a periodic box gives)
  std::vector<std::int64_t> wanted;
  std::vector<int> owner;
  const int left = (me + np - 1) % np, right = (me + 1) % np;
  for (int j = PER_RANK / 2; j < PER_RANK; ++j)
    wanted.push_back(id_on(left, j)), owner.push_back(left);
  if (right != left || np == 1)
    for (int j = 0; j < PER_RANK / 2; ++j)
      wanted.push_back(id_on(right, j)), owner.push_back(right);
  const DomainHalo halo(MPI_COMM_WORLD, owned, wanted, owner);
  EXPECT_EQ(halo.num_wanted(), static_cast<int>(wanted.size()));
  EXPECT_LE(halo.num_neighbours(), 2);
  std::int64_t sent = halo.values_sent(), sent_all = 0, wanted_all = 0,
               wanted_here = halo.num_wanted();
  MPI_Allreduce(&sent, &sent_all, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  MPI_Allreduce(&wanted_here, &wanted_all, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(sent_all, wanted_all); // every value sent is read once, nothing more goes out
  for (int round = 0; round < 3; ++round) {
    std::vector<double> value(PER_RANK), got(wanted.size(), -1.0);
    for (int j = 0; j < PER_RANK; ++j) value[j] = 0.5 * static_cast<double>(owned[j]) + round;
    halo.exchange(value.data(), got.data());
    for (std::size_t w = 0; w < wanted.size(); ++w)
      EXPECT_EQ(got[w], 0.5 * static_cast<double>(wanted[w]) + round) << "domain " << wanted[w];
  }
}

TEST(DomainHalo, AskingForADomainItsOwnerLacksIsAnErrorNamingIt)
{
  const int me = rank_of(MPI_COMM_WORLD);
  const std::vector<std::int64_t> owned = {id_on(me, 0)};
  const std::vector<std::int64_t> wanted = {424242};
  const std::vector<int> owner = {me};
  try {
    DomainHalo halo(MPI_COMM_WORLD, owned, wanted, owner);
    FAIL() << "no error";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("424242"), std::string::npos) << e.what();
  }
}

TEST(DomainHalo, ARankWithoutRemoteDomainsTakesPartAndExchangesNothing)
{
  const DomainHalo halo(MPI_COMM_WORLD, {}, {}, {});
  EXPECT_EQ(halo.num_wanted(), 0);
  EXPECT_EQ(halo.num_neighbours(), 0);
  halo.exchange(nullptr, nullptr);
}
