// The core network build (core/network_build.h) on 1, 2 and 4 ranks, without LAMMPS: a random
// packing with a cavity cut into slabs, one per rank, each with a ghost shell. Every rank's
// domains must be exactly the serial build's (ids, vertex cycles, faces across), each domain
// on one rank only, and the voids and counts the same everywhere.
#include "contact_search.h"
#include "disk_packing.h"
#include "network_build.h"
#include "rank_exchange_mpi.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

using namespace pipedomain;

namespace {

struct Packing {
  std::vector<double> x, y, r;
  std::vector<GraphEdge> edges; // between disk indices (= tags)
  double edge_max = 0.0;
};

Packing packing(double hole = 0.12)
{
  PackingSpec s;
  s.xhi = 1.2;
  s.yhi = 0.6;
  s.rmin = 0.02;
  s.rmax = 0.03;
  s.seed = 7;
  s.holes.push_back({0.6, 0.3, hole});
  Packing p;
  for (const Disk &d : pack_disks(s)) {
    p.x.push_back(d.x);
    p.y.push_back(d.y);
    p.r.push_back(d.r);
  }
  for (auto e :
       find_close_pairs(static_cast<int>(p.x.size()), p.x.data(), p.y.data(), p.r.data(), 1e-6)) {
    p.edges.push_back({e.first, e.second});
    p.edge_max = std::max(p.edge_max,
                          std::hypot(p.x[e.second] - p.x[e.first], p.y[e.second] - p.y[e.first]));
  }
  return p;
}

// The part of the packing a rank holds: disks with x in [lo, hi) are seeds, those within
// shell of the slab ghosts; a vertex is complete where every edge that could cross one of its
// edges is held too (two edge lengths inside the shell's edge).
RankGraph rank_graph(const Packing &p, double lo, double hi, double shell)
{
  RankGraph g;
  std::vector<int> vertex_of(p.x.size(), -1);
  const double margin = 2.0 * p.edge_max;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (p.x[i] < lo - shell || p.x[i] >= hi + shell) continue;
    vertex_of[i] = g.num_vertices();
    g.tag.push_back(static_cast<std::int64_t>(i));
    g.x.push_back(p.x[i]);
    g.y.push_back(p.y[i]);
    g.seed.push_back(p.x[i] >= lo && p.x[i] < hi);
    g.complete.push_back(p.x[i] >= lo - shell + margin && p.x[i] < hi + shell - margin);
  }
  std::vector<std::vector<std::int64_t>> partners(g.num_vertices());
  for (const auto &e : p.edges) {
    const int u = vertex_of[e.u], v = vertex_of[e.v];
    if (u >= 0) partners[u].push_back(e.v);
    if (v >= 0) partners[v].push_back(e.u);
    if (u < 0 || v < 0) continue;
    g.edges.push_back({u, v});
    g.edge_type.push_back(1);
    const double d = std::hypot(p.x[e.v] - p.x[e.u], p.y[e.v] - p.y[e.u]);
    g.rank.push_back({d / (p.r[e.u] + p.r[e.v]), pair_signature(e.u, e.v)});
  }
  g.partner_first.assign(1, 0);
  for (int v = 0; v < g.num_vertices(); ++v) {
    if (g.seed[v]) {
      std::sort(partners[v].begin(), partners[v].end());
      g.partners.insert(g.partners.end(), partners[v].begin(), partners[v].end());
    }
    g.partner_first.push_back(static_cast<int>(g.partners.size()));
  }
  return g;
}

// Records every rank can read (what forward communication gives the LAMMPS build)
class SharedRecords : public FaceRecordStore {
 public:
  void previous(std::int64_t, std::vector<FaceRecord> &out) override { out.clear(); }
  void replace(const AnchoredFaceLists &faces) override
  {
    std::vector<std::int64_t> mine; // anchor, target, id
    for (std::size_t n = 0; n < faces.size(); ++n)
      for (int k = faces.first[n]; k < faces.first[n + 1]; ++k)
        mine.insert(mine.end(), {faces.tag[n], faces.faces[k].target, faces.faces[k].id});
    int np = 1, n = static_cast<int>(mine.size());
    MPI_Comm_size(MPI_COMM_WORLD, &np);
    std::vector<int> counts(np), displs(np, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int r = 1; r < np; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    std::vector<std::int64_t> all(displs.back() + counts.back());
    MPI_Allgatherv(mine.data(), n, MPI_INT64_T, all.data(), counts.data(), displs.data(),
                   MPI_INT64_T, MPI_COMM_WORLD);
    for (std::size_t k = 0; k < all.size(); k += 3) id[{all[k], all[k + 1]}] = all[k + 2];
  }
  std::int64_t id_of(std::int64_t origin, std::int64_t target) const override
  {
    auto it = id.find({origin, target});
    return it == id.end() ? -1 : it->second;
  }

 private:
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> id;
};

struct DomainRecord {
  std::vector<std::int64_t> tags, other;
  std::vector<char> is_void;
};

std::map<std::int64_t, DomainRecord> domains_of(const RankNetwork &n)
{
  std::map<std::int64_t, DomainRecord> out;
  for (int d = 0; d < n.num_domains(); ++d) {
    DomainRecord &r = out[n.dom_id[d]];
    for (int k = n.dom_first[d]; k < n.dom_first[d + 1]; ++k) {
      r.tags.push_back(n.side_tag[k]);
      r.other.push_back(n.side_other[k]);
      r.is_void.push_back(n.side_void[k]);
    }
  }
  return out;
}

// Every rank's values, in rank order
template <class T> std::vector<T> all_ranks(const std::vector<T> &mine, MPI_Datatype type)
{
  int np = 1, n = static_cast<int>(mine.size());
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  std::vector<int> counts(np), displs(np, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < np; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<T> all(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, type, all.data(), counts.data(), displs.data(), type,
                 MPI_COMM_WORLD);
  return all;
}

// each domain of a rank is the serial build's: vertices, faces across and their kinds
void expect_serial_domains(const std::map<std::int64_t, DomainRecord> &mine,
                           const std::map<std::int64_t, DomainRecord> &ref)
{
  for (const auto &[id, d] : mine) {
    auto it = ref.find(id);
    ASSERT_NE(it, ref.end()) << "domain " << id << " is not in the serial build";
    EXPECT_EQ(d.tags, it->second.tags);
    EXPECT_EQ(d.other, it->second.other);
    EXPECT_EQ(d.is_void, it->second.is_void);
  }
}

} // namespace

TEST(NetworkBuild, RankSlabsGiveTheSerialNetwork)
{
  int me = 0, np = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  const Packing p = packing();
  NetworkBuildParams params;
  params.rule.max_area = 0.01; // the cavity (0.045 m^2) is a void, every pore a domain
  params.shell = {0.3, 0.0, p.edge_max};

  SerialExchange serial;
  MemoryFaceRecords memory;
  const RankNetwork whole =
      build_rank_network(rank_graph(p, -1.0, 2.0, 0.0), params, serial, memory);
  ASSERT_GT(whole.counts.domains, 200);
  ASSERT_EQ(whole.voids.size(), 2u); // the cavity and the outer boundary

  const double w = 1.2 / np;
  MpiExchange mpi(MPI_COMM_WORLD);
  SharedRecords shared;
  // the last slab takes the right edge too
  const RankGraph g = rank_graph(p, me * w, me == np - 1 ? 2.0 : (me + 1) * w, 0.3);
  const RankNetwork part = build_rank_network(g, params, mpi, shared);

  // counts and voids: the same on every rank as in the serial build
  EXPECT_EQ(part.counts.domains, whole.counts.domains);
  EXPECT_EQ(part.counts.pipes, whole.counts.pipes);
  EXPECT_EQ(part.counts.boundary_pipes, whole.counts.boundary_pipes);
  EXPECT_EQ(part.counts.inner_edges, whole.counts.inner_edges);
  EXPECT_EQ(part.counts.dropped, whole.counts.dropped);
  EXPECT_EQ(part.counts.largest_domain, whole.counts.largest_domain);
  EXPECT_EQ(part.counts.smallest_void, whole.counts.smallest_void);
  EXPECT_NEAR(part.counts.cavity_area, whole.counts.cavity_area, 1e-12);
  ASSERT_EQ(part.voids.size(), whole.voids.size());
  for (std::size_t v = 0; v < whole.voids.size(); ++v) {
    EXPECT_EQ(part.voids[v].id, whole.voids[v].id);
    EXPECT_EQ(part.voids[v].x.size(), whole.voids[v].x.size());
  }

  // every domain here is the serial one, vertex for vertex and face across for face across
  const auto ref = domains_of(whole);
  const auto mine = domains_of(part);
  expect_serial_domains(mine, ref);
  // and each one is on exactly one rank
  std::vector<std::int64_t> ids;
  for (const auto &kv : mine) ids.push_back(kv.first);
  const std::vector<std::int64_t> all = all_ranks(ids, MPI_INT64_T);
  EXPECT_EQ(std::set<std::int64_t>(all.begin(), all.end()).size(), ref.size());
  EXPECT_EQ(all.size(), ref.size());
}

// The network of the ranks is the serial one: counts and voids; every ordinary domain the
// serial build's, each on one rank; every split domain a serial domain, the union of its
// sides over the ranks the serial domain's sides, each once, with the faces across, and a
// corner for each of its vertices. Returns the number of split domains.
int expect_serial_network(const RankNetwork &part, const RankNetwork &whole)
{
  EXPECT_EQ(part.counts.domains, whole.counts.domains);
  EXPECT_EQ(part.counts.pipes, whole.counts.pipes);
  EXPECT_EQ(part.counts.boundary_pipes, whole.counts.boundary_pipes);
  EXPECT_EQ(part.counts.inner_edges, whole.counts.inner_edges);
  EXPECT_EQ(part.counts.largest_domain, whole.counts.largest_domain);
  EXPECT_EQ(part.voids.size(), whole.voids.size());
  for (std::size_t v = 0; v < part.voids.size() && v < whole.voids.size(); ++v)
    EXPECT_EQ(part.voids[v].id, whole.voids[v].id);
  const auto ref = domains_of(whole);
  const auto mine = domains_of(part);
  expect_serial_domains(mine, ref);
  for (int k = 0; k < part.dom_first.back(); ++k) {
    if (part.side_split[k] >= 0) {
      EXPECT_EQ(part.side_other[k], part.splits[part.side_split[k]].id);
    }
  }
  std::vector<std::int64_t> ids;
  for (const auto &kv : mine) ids.push_back(kv.first);
  for (const auto &sp : part.splits) ids.push_back(sp.id); // the same on every rank
  const std::vector<std::int64_t> all_ids = all_ranks(ids, MPI_INT64_T);
  const std::set<std::int64_t> distinct(all_ids.begin(), all_ids.end());
  EXPECT_EQ(distinct.size(), ref.size());
  int np = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  // each ordinary domain on one rank, the split ones on all
  EXPECT_EQ(all_ids.size(), ref.size() + (np - 1) * part.splits.size());

  // (split, tag, other, void) per split side here, from every rank
  std::vector<std::int64_t> sides;
  for (int s = 0; s < part.num_splits(); ++s)
    for (int k = part.split_first[s]; k < part.split_first[s + 1]; ++k)
      sides.insert(sides.end(), {s, part.side_tag[k], part.side_other[k], part.side_void[k]});
  const std::vector<std::int64_t> all = all_ranks(sides, MPI_INT64_T);
  std::vector<int> corners(part.num_splits(), 0);
  for (int c : part.split_corner_split) ++corners[c];
  MPI_Allreduce(MPI_IN_PLACE, corners.data(), part.num_splits(), MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  for (int s = 0; s < part.num_splits(); ++s) {
    auto it = ref.find(part.splits[s].id);
    EXPECT_NE(it, ref.end()) << "split " << part.splits[s].id << " is no serial domain";
    if (it == ref.end()) continue;
    const DomainRecord &d = it->second;
    EXPECT_EQ(part.splits[s].x.size(), d.tags.size());
    std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> got; // by tag: other, void
    std::size_t count = 0;
    for (std::size_t k = 0; k < all.size(); k += 4)
      if (all[k] == s) got[all[k + 1]] = {all[k + 2], all[k + 3]}, ++count;
    EXPECT_EQ(count, d.tags.size());
    EXPECT_EQ(got.size(), d.tags.size()); // each vertex of the cycle once
    for (std::size_t k = 0; k < d.tags.size(); ++k) {
      auto g = got.find(d.tags[k]);
      EXPECT_NE(g, got.end());
      if (g == got.end()) continue;
      EXPECT_EQ(g->second.first, d.other[k]) << "across the side from " << d.tags[k];
      EXPECT_EQ(g->second.second, d.is_void[k]);
    }
    EXPECT_EQ(corners[s], static_cast<int>(d.tags.size()));
  }
  return part.num_splits();
}

RankNetwork slab_network(const Packing &p, const NetworkBuildParams &params, double shift)
{
  int me = 0, np = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  const double w = 1.2 / np;
  const double lo = me == 0 ? -1.0 : me * w + shift, hi = me == np - 1 ? 2.0 : (me + 1) * w + shift;
  MpiExchange mpi(MPI_COMM_WORLD);
  SharedRecords shared;
  return build_rank_network(rank_graph(p, lo, hi, params.shell.cutoff), params, mpi, shared);
}

// A cavity of 0.4 m as a domain (vertex limit raised), in a ghost shell of 0.3 m: no rank
// holds it whole, and it must come out as one split domain, the serial build's. Slab
// borders shifted by `shift`: at -0.1 the rank right of the cavity's left edge holds all of
// it and closes it as a domain, which the ranks that cannot must overrule (a second stitch).
void expect_split_cavity(double shift)
{
  int np = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  const Packing p = packing(0.2);
  NetworkBuildParams params;
  params.rule.max_vertices = 1000;
  params.shell = {0.3, 0.0, p.edge_max};
  SerialExchange serial;
  MemoryFaceRecords memory;
  const RankNetwork whole =
      build_rank_network(rank_graph(p, -1.0, 2.0, 0.0), params, serial, memory);
  ASSERT_EQ(whole.voids.size(), 1u); // the outer boundary; the cavity is a domain
  EXPECT_EQ(whole.num_splits(), 0);  // one rank holds every face
  EXPECT_EQ(expect_serial_network(slab_network(p, params, shift), whole), np > 1 ? 1 : 0);
}

TEST(NetworkBuild, DomainBiggerThanTheShellIsOneSplitDomain)
{
  expect_split_cavity(0.0);
}

TEST(NetworkBuild, SplitDomainClosedByOneRankIsSplitEverywhere)
{
  expect_split_cavity(-0.1);
}

// A shell of 0.2 m (3.3 pipe lengths): ordinary pores beside a rank's domains reach beyond
// what it can close. Each rank asks for them, and they come out as split domains; the
// network is still the serial one.
TEST(NetworkBuild, PoresBeyondAThinShellAreSplit)
{
  int np = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &np);
  const Packing p = packing();
  NetworkBuildParams params;
  params.rule.max_area = 0.01; // the cavity is a void
  params.shell = {0.2, 0.0, p.edge_max};
  SerialExchange serial;
  MemoryFaceRecords memory;
  const RankNetwork whole =
      build_rank_network(rank_graph(p, -1.0, 2.0, 0.0), params, serial, memory);
  const int splits = expect_serial_network(slab_network(p, params, 0.0), whole);
  if (np > 1) { EXPECT_GT(splits, 0); }
  RecordProperty("split_domains", splits);
}
