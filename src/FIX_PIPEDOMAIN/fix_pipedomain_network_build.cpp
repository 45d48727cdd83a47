// The rebuild of the network on this rank: the glue around the core pipeline
// (core/network_build.h). Here: which atoms and pipes this rank holds (owned and ghost), which
// vertices see all edges near them, the face records on the atoms, and the copy of the
// pipeline's flat arrays with local atom indices. See doc/pipedomain_network.md.
#include "fix_pipedomain_network.h"
#include "lammps_compat.h"

#include "fix_pipedomain_polygon_state.h"

#include "group_by_key.h"
#include "network_build.h"
#include "rank_exchange_mpi.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "neighbor.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace pipedomain;
using State = FixPipedomainPolygonState;

namespace {

double hash_as_double(std::uint64_t h)
{
  double d;
  std::memcpy(&d, &h, sizeof(d));
  return d;
}

std::uint64_t double_as_hash(double d)
{
  std::uint64_t h;
  std::memcpy(&h, &d, sizeof(h));
  return h;
}

} // namespace

// The face records live in the per-atom rows of the state fix (restartable, and sent to the
// ghosts by forward communication). An atom's records fill its first slots; the first empty
// one (id 0) ends them.
class FixPipedomainNetwork::AtomFaceRecords : public FaceRecordStore {
 public:
  explicit AtomFaceRecords(FixPipedomainNetwork &fix) : fix(fix) {}

  // From a copy of all owners' records, made at the first call in one pass over the rows: the
  // build asks for them one anchor at a time between other work, and each row (some hundred
  // bytes from the next) would be a miss from memory of its own; in one pass the misses overlap.
  void previous(std::int64_t tag, std::vector<FaceRecord> &out) override
  {
    if (!copied) copy_owned_records();
    const int i = fix.atom->map(static_cast<tagint>(tag)); // a seed: an owned atom
    out.assign(fix.record_copy.begin() + fix.record_copy_first[i],
               fix.record_copy.begin() + fix.record_copy_first[i + 1]);
  }

  // the owners' rows: the new records written over the old, the old ones left cleared; one
  // visit per row (rows are some hundred bytes apart: each visit is a miss from memory). The
  // ghosts' rows are then replaced by the owners' (forward communication).
  void replace(const AnchoredFaceLists &faces) override
  {
    const int nlocal = fix.atom->nlocal;
    std::vector<int> &list_of = fix.record_list_of;
    list_of.assign(nlocal, -1);
    for (std::size_t n = 0; n < faces.size(); ++n)
      list_of[fix.atom->map(static_cast<tagint>(faces.tag[n]))] = static_cast<int>(n);
    for (int i = 0; i < nlocal; ++i) {
      double *row = fix.state->row(i);
      const int used = fix.state->used_slots(i), n = list_of[i];
      const int now = n < 0 ? 0 : faces.first[n + 1] - faces.first[n];
      for (int k = 0; k < now; ++k) {
        const AnchoredFace &a = faces.faces[faces.first[n] + k];
        double *r = row + k * State::NFIELD;
        r[State::ID] = static_cast<double>(a.id + 1);
        r[State::TARGET] = static_cast<double>(a.target);
        r[State::HASH] = hash_as_double(a.hash);
        r[State::CLASS] = a.cls;
      }
      if (used > now) std::fill(row + now * State::NFIELD, row + used * State::NFIELD, 0.0);
    }
    fix.comm_mode = COMM_RECORDS;
    compat::forward_comm(fix.comm, &fix);
  }

  std::int64_t id_of(std::int64_t origin, std::int64_t target) const override
  {
    const int a = fix.atom->map(static_cast<tagint>(origin));
    if (a < 0) return -1;
    const double *row = fix.state->row(a);
    for (int k = 0, n = fix.state->used_slots(a); k < n; ++k) {
      const double *r = row + k * State::NFIELD;
      if (static_cast<std::int64_t>(r[State::TARGET]) == target)
        return static_cast<std::int64_t>(r[State::ID]) - 1;
    }
    return -1;
  }

 private:
  FixPipedomainNetwork &fix;
  bool copied = false;

  void copy_owned_records()
  {
    const int nlocal = fix.atom->nlocal;
    std::vector<FaceRecord> &copy = fix.record_copy;
    std::vector<int> &first = fix.record_copy_first;
    copy.clear();
    first.resize(nlocal + 1);
    first[0] = 0;
    for (int i = 0; i < nlocal; ++i) {
      append_records(i, copy);
      first[i + 1] = static_cast<int>(copy.size());
    }
    copied = true;
  }

  void append_records(int i, std::vector<FaceRecord> &out) const
  {
    const double *row = fix.state->row(i);
    for (int k = 0, n = fix.state->used_slots(i); k < n; ++k) {
      const double *r = row + k * State::NFIELD;
      out.push_back({static_cast<std::int64_t>(r[State::TARGET]), double_as_hash(r[State::HASH]),
                     static_cast<std::int64_t>(r[State::ID]) - 1});
    }
  }
};

void FixPipedomainNetwork::watch_rebuilds(const std::string &fix_id)
{
  if (std::find(watchers.begin(), watchers.end(), fix_id) == watchers.end())
    watchers.push_back(fix_id);
}

// every rank rebuilds at once, so a watcher may communicate; a watcher deleted since (or an
// ID taken by another style) is forgotten
void FixPipedomainNetwork::tell_watchers()
{
  for (std::size_t w = 0; w < watchers.size();) {
    const int ifix = modify->find_fix(watchers[w].c_str());
    auto *watcher = ifix < 0 ? nullptr : dynamic_cast<RebuildWatcher *>(modify->fix[ifix]);
    if (!watcher) {
      watchers.erase(watchers.begin() + static_cast<std::ptrdiff_t>(w));
      continue;
    }
    watcher->before_rebuild();
    ++w;
  }
}

void FixPipedomainNetwork::rebuild()
{
  tell_watchers();
  grow_lists();
  const bool bonds_here = fill_stored_lists() > 0;
  LocalGraph g = collect_edges();
  if (!reduce_limits(g, bonds_here) && !contacts)
    error->all(FLERR, "Compute pipedomain/polygon: group {} has no bonds", group->names[igroup]);
  mark_incomplete_near_shell(g);
  rank_edges(g);
  NetworkBuildParams params;
  params.rule = rule;
  params.slots = maxslot;
  params.shell = {cutmin_all, neighbor->skin, edge_max};
  // the planarity test's margin (planarity_cache.h): a 16th of the longest pipe, so that its
  // answer is carried over while no particle has moved more than 0.45 of an 8th of it (less
  // where pipes are nearer each other). A wider margin carries it over more often (the 20 MPa
  // tunnel: 220 of 415 rebuilds with a 16th, 194 with a 32nd) and makes each full test slower
  // (the test alone 1.4 times one without a margin on the packing of bench_planarity; a full
  // rebuild 2-4 % faster with a 32nd; doc/speed.md, nineteenth to twenty-first changes)
  params.planarity_margin = edge_max / 16.0;
  MpiExchange exchange(world);
  AtomFaceRecords records(*this);
  try {
    take(build_rank_network(g.graph, params, exchange, records, build_buffers), g);
  } catch (const NetworkBuildError &e) {
    const std::string what = std::string("Compute pipedomain/polygon: ") + e.what();
    if (e.all_ranks) error->all(FLERR, what);
    error->one(FLERR, what);
  }

  ++topology;
  ++mapping;
  ++vertices;
  if (comm->me == 0 && topology == 1)
    utils::logmesg(lmp,
                   "Pipe-domain network of compute {}: {} domains (largest {} vertices), {} voids "
                   "(smallest cavity {} vertices, void/vertices {}), {} pipes, {} boundary pipes, "
                   "{} crossing pipes dropped{}\n",
                   compute_id, static_cast<bigint>(global[DOMAINS]),
                   static_cast<bigint>(global[LARGEST_DOMAIN]), voids.size(),
                   static_cast<bigint>(global[SMALLEST_VOID]), rule.max_vertices,
                   static_cast<bigint>(global[PIPES]), static_cast<bigint>(global[BOUNDARY_PIPES]),
                   static_cast<bigint>(global[DROPPED]),
                   splits.empty() ? ""
                                  : fmt::format("; {} domains split over ranks", splits.size()));
}

// Every atom of the group this rank holds, owned or ghost, and the pipes among them: the bonds
// of every atom's stored list and, with contacts, the touching pairs. Each owned atom's sorted
// partner tags go along.
FixPipedomainNetwork::LocalGraph FixPipedomainNetwork::collect_edges()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **x = atom->x;
  LocalGraph lg;
  RankGraph &g = lg.graph;
  lg.vertex_of.assign(nall, -1);
  for (int i = 0; i < nall; ++i)
    if (atom->mask[i] & groupbit) {
      lg.vertex_of[i] = static_cast<int>(lg.vertices.size());
      lg.vertices.push_back(i);
    }
  const int nv = static_cast<int>(lg.vertices.size());
  g.tag.resize(nv);
  g.x.resize(nv);
  g.y.resize(nv);
  g.complete.assign(nv, 1);
  g.seed.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const int i = lg.vertices[v];
    g.tag[v] = atom->tag[i];
    g.x[v] = x[i][0];
    g.y[v] = x[i][1];
    g.seed[v] = i < nlocal;
  }
  bond_edges(lg);
  partners_and_completeness(lg);
  if (contacts)
    for (const auto &p : local_contacts(lg.vertices)) {
      g.edges.push_back({p.first, p.second});
      g.edge_type.push_back(CONTACT_PIPE);
    }
  lg.length.resize(g.edges.size());
  for (std::size_t k = 0; k < g.edges.size(); ++k) {
    const GraphEdge &e = g.edges[k];
    const double dx = g.x[e.v] - g.x[e.u], dy = g.y[e.v] - g.y[e.u];
    lg.length[k] = std::sqrt(dx * dx + dy * dy); // not hypot: ~15 ns a call, no overflow here
    lg.longest = std::max(lg.longest, lg.length[k]);
  }
  return lg;
}

// The limits of the build over all ranks, in one reduction (each collective of the rebuild
// waits for the slowest rank): the longest pipe, the smallest ghost cutoff towards a
// neighbour, and whether any atom stores a pipe (returned).
bool FixPipedomainNetwork::reduce_limits(const LocalGraph &lg, bool bonds_here)
{
  double cutmin = INFINITY;
  for (int d = 0; d < 2; ++d)
    if (has_neighbour(d, 0) || has_neighbour(d, 1)) cutmin = std::min(cutmin, comm->cutghost[d]);
  const double mine[3] = {lg.longest, -cutmin, bonds_here ? 1.0 : 0.0};
  double all[3];
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_MAX, world);
  edge_max = all[0];
  cutmin_all = -all[1];
  return all[2] > 0.0;
}

// a subdomain face with atoms beyond it (a neighbour rank or a periodic image): side 0 low
bool FixPipedomainNetwork::has_neighbour(int d, int side) const
{
  return domain->periodicity[d] ||
         (side == 0 ? comm->myloc[d] > 0 : comm->myloc[d] < comm->procgrid[d] - 1);
}

// A bond is stored on one of its atoms (on both without newton_bond: the planarity rule drops
// the second copy as a duplicate). Every image of that atom held here gives the edge to the
// partner's image next to it; the stored lists passed the same tests on the owner, so only an
// image missing here (beyond the shell) drops one, and the count below sees it.
void FixPipedomainNetwork::bond_edges(LocalGraph &lg)
{
  RankGraph &g = lg.graph;
  std::size_t entries = 0;
  for (int i : lg.vertices) entries += static_cast<std::size_t>(stored[i][0]);
  g.edges.reserve(entries);
  g.edge_type.reserve(entries);
  for (int v = 0; v < g.num_vertices(); ++v) {
    const int i = lg.vertices[v];
    const double *row = stored[i];
    for (int k = 0, n = static_cast<int>(row[0]); k < n; ++k) {
      const int j = partner_image(i, static_cast<tagint>(ubuf(row[1 + 2 * k]).i));
      if (j < 0 || lg.vertex_of[j] < 0 || !include_bond(i, j)) continue;
      const int w = lg.vertex_of[j];
      g.edges.push_back({std::min(v, w), std::max(v, w)});
      g.edge_type.push_back(static_cast<int>(row[2 + 2 * k]));
    }
  }
}

// Per vertex the distinct tags of its bond partners here. An owned atom sees all of its
// partners (they are nearer than the ghost shell is deep): these are its partners, sorted for
// fresh face ids, and their number is its degree, which its ghost copies receive by forward
// communication. A ghost with fewer partners here is incomplete.
void FixPipedomainNetwork::partners_and_completeness(LocalGraph &lg)
{
  RankGraph &g = lg.graph;
  const int nv = g.num_vertices();
  group_by_key(
      nv,
      [&](auto &&emit) {
        for (const GraphEdge &e : g.edges) {
          emit(e.u, g.tag[e.v]);
          emit(e.v, g.tag[e.u]);
        }
      },
      end_first, end_fill, end_tag);
  degree.resize(atom->nlocal + atom->nghost);
  g.partners.clear();
  g.partners.reserve(end_tag.size());
  g.partner_first.assign(1, 0);
  for (int v = 0; v < nv; ++v) {
    const auto b = end_tag.begin() + end_first[v];
    std::sort(b, end_tag.begin() + end_first[v + 1]);
    const auto e = std::unique(b, end_tag.begin() + end_first[v + 1]);
    const int i = lg.vertices[v], n = static_cast<int>(e - b);
    end_fill[v] = n; // the count here, for the ghosts below
    if (g.seed[v]) {
      if (n > maxslot) too_many_pipes(i); // its stored and its partners' bonds together
      g.partners.insert(g.partners.end(), b, e);
      degree[i] = n;
    }
    g.partner_first.push_back(static_cast<int>(g.partners.size()));
  }
  comm_mode = COMM_DEGREE;
  compat::forward_comm(comm, this);
  for (int v = 0; v < nv; ++v)
    if (!g.seed[v] && end_fill[v] != static_cast<int>(degree[lg.vertices[v]])) g.complete[v] = 0;
}

// A vertex is complete when all edges near it are here: its partners, and every edge that
// could cross one of its edges (within two pipe lengths), allowing for drift within the skin.
// The ghost shell must hold that margin.
void FixPipedomainNetwork::mark_incomplete_near_shell(LocalGraph &lg)
{
  RankGraph &g = lg.graph;
  const double margin = 2.0 * edge_max + neighbor->skin;
  const int nv = g.num_vertices();
  for (int d = 0; d < 2; ++d) {
    const bool lo = has_neighbour(d, 0), hi = has_neighbour(d, 1);
    for (int v = 0; v < nv; ++v) {
      const double p = d == 0 ? g.x[v] : g.y[v];
      if ((lo && p < domain->sublo[d] - comm->cutghost[d] + margin) ||
          (hi && p > domain->subhi[d] + comm->cutghost[d] - margin))
        g.complete[v] = 0;
    }
  }
  if (std::isfinite(cutmin_all) && cutmin_all < 3.0 * edge_max + neighbor->skin)
    error->all(FLERR,
               "Compute pipedomain/polygon: ghost cutoff {:.6g} is too small for pipes up to "
               "{:.6g} long; use comm_modify cutoff {:.6g} or more",
               cutmin_all, edge_max, 3.0 * edge_max + 2.0 * neighbor->skin);
}

// Of two crossing pipes the bond stays before a contact, then the closer pair (relative to
// the radii), then the smaller pair signature: every rank seeing both decides alike.
void FixPipedomainNetwork::rank_edges(LocalGraph &lg)
{
  RankGraph &g = lg.graph;
  g.rank.resize(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int u = g.edges[e].u, v = g.edges[e].v;
    const double radii = atom->radius[lg.vertices[u]] + atom->radius[lg.vertices[v]];
    g.rank[e].priority = lg.length[e] / radii + (g.edge_type[e] == CONTACT_PIPE ? 10.0 : 0.0);
    g.rank[e].key = pair_signature(g.tag[u], g.tag[v]);
  }
}

// The pipeline's network with local atom indices in place of vertices.
// A split domain's sides are summed with the positions its ranks hold; in a box periodic in x
// or y they would need each atom's image along the cycle, which is not kept: such a domain
// (split over ranks, or over the periodic images on one rank) is an error that says which
// ghost cutoff holds it whole.
void FixPipedomainNetwork::no_periodic_splits(const RankNetwork &rn) const
{
  if (rn.splits.empty() || (!domain->xperiodic && !domain->yperiodic)) return;
  error->all(FLERR,
             "Compute pipedomain/polygon: {}; a domain split over ranks or periodic images "
             "needs a box that is not periodic in x or y; use comm_modify cutoff {:.6g} or more",
             largest_split(rn.splits), cutoff_for_splits(rn.splits));
}

// The ghost cutoff that holds every split domain whole: its span, the shell's margin of three
// pipe lengths and the skin on both sides
double FixPipedomainNetwork::cutoff_for_splits(const std::vector<Void> &list) const
{
  double need = 0.0;
  for (const Void &sp : list) need = std::max(need, span_of(sp));
  return need + 3.0 * edge_max + 2.0 * neighbor->skin;
}

std::string FixPipedomainNetwork::largest_split(const std::vector<Void> &list) const
{
  const Void *big = &list.front();
  for (const Void &sp : list)
    if (span_of(sp) > span_of(*big)) big = &sp;
  return fmt::format("a domain of {} vertices spans {:.6g} m, more than the ghost shell (cutoff "
                     "{:.6g}) holds",
                     big->x.size(), span_of(*big), cutmin_all);
}

double FixPipedomainNetwork::span_of(const Void &sp)
{
  const auto [xlo, xhi] = std::minmax_element(sp.x.begin(), sp.x.end());
  const auto [ylo, yhi] = std::minmax_element(sp.y.begin(), sp.y.end());
  return std::hypot(*xhi - *xlo, *yhi - *ylo);
}

void FixPipedomainNetwork::take(RankNetwork &&rn, const LocalGraph &lg)
{
  dom_id = std::move(rn.dom_id);
  dom_first = std::move(rn.dom_first);
  side_tag = std::move(rn.side_tag);
  side_other = std::move(rn.side_other);
  side_void = std::move(rn.side_void);
  side_type = std::move(rn.side_type);
  side_split = std::move(rn.side_split);
  // the sides' atoms, then the split sides' other ends
  const std::size_t nside = rn.side_vertex.size();
  side_atom.resize(nside + rn.split_next.size());
  for (std::size_t k = 0; k < nside; ++k) side_atom[k] = lg.vertices[rn.side_vertex[k]];
  for (std::size_t j = 0; j < rn.split_next.size(); ++j) {
    side_atom[nside + j] = lg.vertices[rn.split_next[j]];
    side_tag.push_back(lg.graph.tag[rn.split_next[j]]);
  }
  voids = std::move(rn.voids);
  auto corner_atoms = [&](const std::vector<int> &vertex, std::vector<int> &atoms,
                          std::vector<std::int64_t> &tags) {
    atoms.resize(vertex.size());
    tags.resize(vertex.size());
    for (std::size_t k = 0; k < vertex.size(); ++k) {
      atoms[k] = lg.vertices[vertex[k]];
      tags[k] = lg.graph.tag[vertex[k]];
    }
  };
  corner_atoms(rn.corner_vertex, corner_atom, corner_tag);
  corner_void = std::move(rn.corner_void);
  no_periodic_splits(rn);
  splits = std::move(rn.splits);
  split_first = std::move(rn.split_first);
  corner_atoms(rn.split_corner_vertex, split_corner_atom, split_corner_tag);
  split_corner_split = std::move(rn.split_corner_split);
  const int nss = num_sides() - split_first.front();
  split_ref.resize(2 * nss);
  for (int j = 0; j < nss; ++j)
    for (int c = 0; c < 2; ++c)
      split_ref[2 * j + c] = atom->x[side_atom[split_first.front() + j]][c];
  split_area.assign(num_splits(), 0.0);
  split_cx.assign(num_splits(), 0.0);
  split_cy.assign(num_splits(), 0.0);
  split_perimeter.assign(num_splits(), 0.0);

  const int nd = num_domains();
  dom_area.assign(nd, 0.0);
  dom_cx.assign(nd, 0.0);
  dom_cy.assign(nd, 0.0);
  dom_perimeter.assign(nd, 0.0);
  dom_ref.resize(2 * nd);
  for (int d = 0; d < nd; ++d) {
    dom_ref[2 * d] = atom->x[side_atom[dom_first[d]]][0];
    dom_ref[2 * d + 1] = atom->x[side_atom[dom_first[d]]][1];
  }
  const NetworkCounts &c = rn.counts;
  global[DOMAINS] = c.domains;
  global[PIPES] = c.pipes;
  global[BOUNDARY_PIPES] = c.boundary_pipes;
  global[INNER_EDGES] = c.inner_edges;
  global[SPLIT_DOMAINS] = static_cast<double>(splits.size());
  global[DROPPED] = c.dropped;
  global[LARGEST_DOMAIN] = c.largest_domain;
  global[VOIDS] = static_cast<double>(voids.size());
  global[CAVITY_AREA] = c.cavity_area;
  global[OUTER_AREA] = c.outer_area;
  global[SMALLEST_VOID] = c.smallest_void;
  global[REBUILDS] += 1.0;
  if (c.planarity_in_full) global[PLANARITY_TESTS] += 1.0;
}
