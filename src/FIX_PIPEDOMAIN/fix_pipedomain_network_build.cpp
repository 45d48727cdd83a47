// The rebuild of the network, as a pipeline of phases over this rank's atoms (owned and
// ghost): the pipes among them, which vertices see all edges near them, the planar graph and
// its faces, the faces no rank closes alone (voids, and domains too big for the ghost shell)
// stitched from every rank's open half-edges, stable ids from the anchors' records, and the
// owned domains as flat arrays. See doc/pipedomain_network.md.
#include "fix_pipedomain_network.h"

#include "fix_pipedomain_polygon_state.h"

#include "face_stitching.h"
#include "polygon_geometry.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "neighbor.h"
#include "utils.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace pipedomain;
using State = FixPipedomainPolygonState;

namespace {

constexpr int RECORD_DOUBLES = 7; // an OpenHalfEdge as doubles

std::uint64_t pair_key(std::int64_t a, std::int64_t b)
{
  return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint32_t>(b);
}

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

void FixPipedomainNetwork::rebuild()
{
  grow_lists();
  bigint nbonds_here = 0, nbonds = 0;
  fill_stored_lists();
  for (int i = 0; i < atom->nlocal; ++i) nbonds_here += static_cast<int>(stored[i][0]);
  MPI_Allreduce(&nbonds_here, &nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nbonds == 0 && !contacts)
    error->all(FLERR, "Compute pipedomain/polygon: group {} has no bonds", group->names[igroup]);
  fill_full_lists();

  LocalGraph g = collect_edges();
  mark_incomplete_near_shell(g);
  LocalFaces lf = planar_faces(g);
  std::vector<FaceKey> void_keys;
  const auto void_of_half_edge = stitch_voids(lf, g, void_keys);
  std::vector<OwnedFace> owned = assign_ids(lf, g, void_keys);
  fill_domain_arrays(lf, g, owned, void_of_half_edge);

  ++topology;
  ++mapping;
  signature = pipe_signature();
  if (comm->me == 0 && topology == 1)
    utils::logmesg(lmp,
                   "Pipe-domain network of compute {}: {} domains (largest {} vertices), {} voids "
                   "(smallest cavity {} vertices, void/vertices {}), {} pipes, {} boundary pipes, "
                   "{} crossing pipes dropped\n",
                   compute_id, static_cast<bigint>(global[DOMAINS]),
                   static_cast<bigint>(global[LARGEST_DOMAIN]), voids.size(),
                   static_cast<bigint>(global[SMALLEST_VOID]), rule.max_vertices,
                   static_cast<bigint>(global[PIPES]), static_cast<bigint>(global[BOUNDARY_PIPES]),
                   static_cast<bigint>(global[DROPPED]));
}

// Every atom of the group this rank holds, owned or ghost, and the pipes among them: bonds
// from the complete lists (a vertex whose partner is out of reach here is incomplete) and,
// with contacts, the touching pairs.
FixPipedomainNetwork::LocalGraph FixPipedomainNetwork::collect_edges()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **x = atom->x;
  LocalGraph g;
  g.vertex_of.assign(nall, -1);
  for (int i = 0; i < nall; ++i)
    if (atom->mask[i] & groupbit) {
      g.vertex_of[i] = static_cast<int>(g.vertices.size());
      g.vertices.push_back(i);
    }
  const int nv = static_cast<int>(g.vertices.size());
  g.vx.resize(nv);
  g.vy.resize(nv);
  g.complete.assign(nv, 1);
  g.seed.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const int i = g.vertices[v];
    g.vx[v] = x[i][0];
    g.vy[v] = x[i][1];
    g.seed[v] = i < nlocal;
    const int n = static_cast<int>(full[i][0]);
    for (int k = 0; k < n; ++k) {
      const int j =
          domain->closest_image(i, atom->map(static_cast<tagint>(ubuf(full[i][1 + 2 * k]).i)));
      // the partner's image next to i may be beyond the shell, leaving one across the box
      if (j < 0 || g.vertex_of[j] < 0 || !include_bond(i, j)) {
        g.complete[v] = 0;
        continue;
      }
      if (i < j) {
        g.edges.push_back({v, g.vertex_of[j]});
        g.edge_type.push_back(static_cast<int>(full[i][2 + 2 * k]));
      }
    }
  }
  if (contacts)
    for (const auto &p : local_contacts(g.vertices)) {
      g.edges.push_back({p.first, p.second});
      g.edge_type.push_back(CONTACT_PIPE);
    }
  double lmax_here = 0.0;
  for (const auto &e : g.edges)
    lmax_here = std::max(lmax_here, std::hypot(g.vx[e.v] - g.vx[e.u], g.vy[e.v] - g.vy[e.u]));
  MPI_Allreduce(&lmax_here, &edge_max, 1, MPI_DOUBLE, MPI_MAX, world);
  return g;
}

// A vertex is complete when all edges near it are here: its partners, and every edge that
// could cross one of its edges (within two pipe lengths), allowing for drift within the skin.
// The ghost shell must hold that margin.
void FixPipedomainNetwork::mark_incomplete_near_shell(LocalGraph &g)
{
  const double margin = 2.0 * edge_max + neighbor->skin;
  const int nv = static_cast<int>(g.vertices.size());
  double cutmin = INFINITY;
  for (int d = 0; d < 2; ++d) {
    const bool lo = domain->periodicity[d] || comm->myloc[d] > 0;
    const bool hi = domain->periodicity[d] || comm->myloc[d] < comm->procgrid[d] - 1;
    if (lo || hi) cutmin = std::min(cutmin, comm->cutghost[d]);
    for (int v = 0; v < nv; ++v) {
      const double p = d == 0 ? g.vx[v] : g.vy[v];
      if ((lo && p < domain->sublo[d] - comm->cutghost[d] + margin) ||
          (hi && p > domain->subhi[d] + comm->cutghost[d] - margin))
        g.complete[v] = 0;
    }
  }
  MPI_Allreduce(&cutmin, &cutmin_all, 1, MPI_DOUBLE, MPI_MIN, world);
  if (std::isfinite(cutmin_all) && cutmin_all < 3.0 * edge_max + neighbor->skin)
    error->all(FLERR,
               "Compute pipedomain/polygon: ghost cutoff {:.6g} is too small for pipes up to "
               "{:.6g} long; use comm_modify cutoff {:.6g} or more",
               cutmin_all, edge_max, 3.0 * edge_max + 2.0 * neighbor->skin);
}

// Crossing pipes dropped (bonds before contacts, then the closer pair), the planar graph of
// the rest and the faces traced from the owned vertices.
FixPipedomainNetwork::LocalFaces FixPipedomainNetwork::planar_faces(const LocalGraph &g)
{
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  std::vector<EdgeRank> ranks(g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int u = g.edges[e].u, v = g.edges[e].v, i = g.vertices[u], j = g.vertices[v];
    const double d = std::hypot(g.vx[v] - g.vx[u], g.vy[v] - g.vy[u]);
    ranks[e].priority = d / (radius[i] + radius[j]) + (g.edge_type[e] == CONTACT_PIPE ? 10.0 : 0.0);
    ranks[e].key = pair_signature(tag[i], tag[j]);
  }
  const PlanarityReport planar = make_planar(g.vx, g.vy, g.edges, ranks);
  LocalFaces lf;
  double dropped_here = 0.0;
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (planar.kept[e]) {
      lf.kept.push_back(g.edges[e]);
      lf.kept_type.push_back(g.edge_type[e]);
    } else if (planar.reason[e] == PlanarityReport::CONFLICT) {
      // count each once: on the rank owning the edge's smaller tag
      const int i = g.vertices[g.edges[e].u], j = g.vertices[g.edges[e].v];
      if ((tag[i] < tag[j] ? i : j) < atom->nlocal) dropped_here += 1.0;
    }
  }
  MPI_Allreduce(&dropped_here, &global[DROPPED], 1, MPI_DOUBLE, MPI_SUM, world);
  lf.graph.emplace(g.vx, g.vy, lf.kept);
  lf.faces = trace_faces(*lf.graph, g.complete, g.seed);
  return lf;
}

// a face closed here: its key (anchor, cycle hash) and class, computed once
const FixPipedomainNetwork::ClosedFace &
FixPipedomainNetwork::closed_face(LocalFaces &lf, const LocalGraph &g, int f)
{
  auto it = lf.closed.find(f);
  if (it != lf.closed.end()) return it->second;
  const int n = lf.faces.size(f);
  std::vector<std::int64_t> cyc(n);
  std::vector<double> px(n), py(n);
  for (int k = 0; k < n; ++k) {
    const int v = lf.graph->origin(lf.faces.cycle(f)[k]);
    cyc[k] = atom->tag[g.vertices[v]];
    px[k] = g.vx[v];
    py[k] = g.vy[v];
  }
  const PolygonGeometry geo = polygon_geometry(n, px.data(), py.data());
  const ClosedFace c{face_key(n, cyc.data()), classify_face(n, geo.area, geo.perimeter, rule)};
  return lf.closed.emplace(f, c).first->second;
}

// The faces no rank can close alone are voids (cavities, the outer boundary, faces around a
// periodic box): every rank sends its open half-edges, and all stitch the same cycles. A
// stitched face that classifies as a domain did not fit the ghost shell: an error with the
// cutoff it needs. Returns the void of each of its half-edges (by tag pair); fills the void
// corners of this rank's atoms and the key of each void.
std::unordered_map<std::uint64_t, int>
FixPipedomainNetwork::stitch_voids(LocalFaces &lf, const LocalGraph &g,
                                   std::vector<FaceKey> &void_keys)
{
  auto vtag = [&](int v) {
    return static_cast<std::int64_t>(atom->tag[g.vertices[v]]);
  };
  const HalfEdgeGraph &graph = *lf.graph;
  std::vector<double> mine;
  std::vector<CornerCandidate> candidates;
  const int nv = static_cast<int>(g.vertices.size());
  for (int v = 0; v < nv; ++v) {
    if (!g.seed[v]) continue;
    const int *out = graph.outgoing(v);
    for (int k = 0; k < graph.degree(v); ++k) {
      const int h = out[k], f = lf.faces.face_of[h];
      if (lf.faces.closed[f] && closed_face(lf, g, f).cls == DOMAIN) continue;
      const int t = graph.target(h);
      if (!g.complete[t])
        error->one(FLERR,
                   "Compute pipedomain/polygon: pipe partner of atom {} beyond the ghost shell",
                   vtag(v));
      const int w = graph.target(graph.next(h));
      const double rec[RECORD_DOUBLES] = {ubuf(vtag(v)).d,  ubuf(vtag(t)).d, ubuf(vtag(w)).d,
                                          g.vx[v],          g.vy[v],         g.vx[t] - g.vx[v],
                                          g.vy[t] - g.vy[v]};
      mine.insert(mine.end(), rec, rec + RECORD_DOUBLES);
      candidates.push_back({v, t, w});
    }
  }
  int nmine = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> every(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, every.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
  std::vector<OpenHalfEdge> open(every.size() / RECORD_DOUBLES);
  for (std::size_t r = 0; r < open.size(); ++r) {
    const double *p = every.data() + RECORD_DOUBLES * r;
    open[r] = {ubuf(p[0]).i, ubuf(p[1]).i, ubuf(p[2]).i, p[3], p[4], p[5], p[6]};
  }

  std::unordered_map<std::uint64_t, int> void_of_half_edge;
  voids.clear();
  void_keys.clear();
  for (const auto &s : stitch_faces(open)) {
    const int n = static_cast<int>(s.members.size());
    const FaceClass cls = !s.closed ? DOMAIN
                          : s.wraps ? OUTER
                                    : classify_face(n, s.geometry.area, s.geometry.perimeter, rule);
    if (cls == DOMAIN) shell_too_small(s, open);
    std::vector<std::int64_t> tags(n);
    Void vd;
    vd.face_class = cls;
    double px = open[s.members.front()].x, py = open[s.members.front()].y;
    for (int k = 0; k < n; ++k) {
      const OpenHalfEdge &r = open[s.members[k]];
      tags[k] = r.origin;
      void_of_half_edge[pair_key(r.origin, r.target)] = static_cast<int>(voids.size());
      vd.x.push_back(px);
      vd.y.push_back(py);
      px += r.dx;
      py += r.dy;
    }
    vd.id = -1;
    vd.wraps = s.wraps;
    vd.area = s.geometry.area;
    vd.cx = s.geometry.cx;
    vd.cy = s.geometry.cy;
    vd.perimeter = s.geometry.perimeter;
    void_keys.push_back(face_key(n, tags.data()));
    voids.push_back(std::move(vd));
  }

  corner_tag.clear();
  corner_atom.clear();
  corner_void.clear();
  for (const auto &cr : candidates) {
    auto it = void_of_half_edge.find(pair_key(vtag(cr.prev), vtag(cr.corner)));
    if (it == void_of_half_edge.end()) continue;
    corner_tag.insert(corner_tag.end(), {vtag(cr.prev), vtag(cr.corner), vtag(cr.next)});
    corner_atom.insert(corner_atom.end(),
                       {g.vertices[cr.prev], g.vertices[cr.corner], g.vertices[cr.next]});
    corner_void.push_back(it->second);
  }
  return void_of_half_edge;
}

// A face some rank could not close is either a void or too big for the ghost shell; a broken
// chain means another rank closed it as a domain: the shell is too small there too. The error
// says what cutoff would do.
void FixPipedomainNetwork::shell_too_small(const StitchedFace &s,
                                           const std::vector<OpenHalfEdge> &open)
{
  const OpenHalfEdge &first = open[s.members.front()];
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY, px = first.x,
         py = first.y;
  for (int m : s.members) {
    xlo = std::min(xlo, px);
    xhi = std::max(xhi, px);
    ylo = std::min(ylo, py);
    yhi = std::max(yhi, py);
    px += open[m].dx;
    py += open[m].dy;
  }
  const double span = std::hypot(xhi - xlo, yhi - ylo);
  // a broken chain is only a piece of the face: its span says little, double the shell
  const double need =
      std::max(span + 3.0 * edge_max + 2.0 * neighbor->skin, s.closed ? 0.0 : 2.0 * cutmin_all);
  error->all(FLERR,
             "Compute pipedomain/polygon: a domain of {}{} vertices near atom {} spans {}{:.6g}, "
             "more than the ghost shell (cutoff {:.6g}) can hold; use comm_modify cutoff {:.6g} or "
             "more, or lower void/vertices",
             s.closed ? "" : "at least ", s.members.size(), first.origin,
             s.closed ? "" : "at least ", span, cutmin_all, need);
}

// Ids kept from the anchor's records while a face's cycle is unchanged (face_identity.h):
// every owned atom rewrites its records, the records go to the ghosts, and every void gets
// the id its anchor's rank gave it. Returns the owned domains in the memory order of their
// anchors (LAMMPS sorts atoms spatially: the per-step loops then walk the atom arrays nearly
// in order).
std::vector<FixPipedomainNetwork::OwnedFace>
FixPipedomainNetwork::assign_ids(LocalFaces &lf, const LocalGraph &g,
                                 const std::vector<FaceKey> &void_keys)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  tagint *tag = atom->tag;
  std::unordered_map<int, std::vector<OwnedFace>> by_anchor; // anchor atom -> its faces
  std::unordered_map<std::uint64_t, char> seen_key;
  for (int f = 0; f < lf.faces.num_faces(); ++f) {
    if (!lf.faces.closed[f]) continue;
    const ClosedFace &c = closed_face(lf, g, f);
    if (c.cls != DOMAIN) continue;
    const int a = atom->map(static_cast<tagint>(c.key.origin));
    if (a < 0 || a >= nlocal) continue;
    if (!seen_key.emplace(pair_key(c.key.origin, c.key.target), 1).second) continue;
    by_anchor[a].push_back({f, -1, c.key, c.cls, -1});
  }
  for (std::size_t vi = 0; vi < voids.size(); ++vi) {
    const int a = atom->map(static_cast<tagint>(void_keys[vi].origin));
    if (a >= 0 && a < nlocal)
      by_anchor[a].push_back({-1, static_cast<int>(vi), void_keys[vi],
                              static_cast<FaceClass>(voids[vi].face_class), -1});
  }
  const int ns = maxslot, width = ns * State::NFIELD;
  std::vector<double> old(width);
  std::vector<std::int64_t> void_id(voids.size(), -1);
  std::vector<OwnedFace> owned;
  for (int i = 0; i < nlocal; ++i) {
    double *row = state->row(i);
    auto it = by_anchor.find(i);
    std::memcpy(old.data(), row, sizeof(double) * width);
    std::memset(row, 0, sizeof(double) * width);
    if (it == by_anchor.end()) continue;
    auto &list = it->second;
    std::sort(list.begin(), list.end(), [](const OwnedFace &p, const OwnedFace &q) {
      return p.key.target < q.key.target;
    });
    if (static_cast<int>(list.size()) > ns)
      error->one(FLERR,
                 "Compute pipedomain/polygon: atom {} anchors more than {} faces; raise maxpipes",
                 tag[i], ns);
    std::vector<FaceRecord> previous, now;
    for (int k = 0; k < ns; ++k) {
      const double *r = old.data() + k * State::NFIELD;
      if (r[State::ID] > 0.0)
        previous.push_back({static_cast<std::int64_t>(r[State::TARGET]),
                            double_as_hash(r[State::HASH]),
                            static_cast<std::int64_t>(r[State::ID]) - 1});
    }
    for (const auto &o : list) now.push_back({o.key.target, o.key.hash, -1});
    std::vector<std::int64_t> partners;
    for (int q = 0; q < static_cast<int>(full[i][0]); ++q)
      partners.push_back(ubuf(full[i][1 + 2 * q]).i);
    std::sort(partners.begin(), partners.end());
    const auto ids = assign_face_ids(tag[i], ns, previous, now, partners);
    for (std::size_t k = 0; k < list.size(); ++k) {
      list[k].id = ids[k];
      double *r = row + k * State::NFIELD;
      r[State::ID] = static_cast<double>(list[k].id + 1);
      r[State::TARGET] = static_cast<double>(list[k].key.target);
      r[State::HASH] = hash_as_double(list[k].key.hash);
      r[State::CLASS] = list[k].cls;
      if (list[k].void_index >= 0)
        void_id[list[k].void_index] = list[k].id;
      else
        owned.push_back(list[k]);
    }
  }
  for (int i = nlocal; i < nall; ++i) std::memset(state->row(i), 0, sizeof(double) * width);
  comm_mode = COMM_RECORDS;
  comm->forward_comm_fix(this);
  if (!voids.empty()) {
    std::vector<long long> mine_id(void_id.begin(), void_id.end()), all_id(voids.size());
    MPI_Allreduce(mine_id.data(), all_id.data(), static_cast<int>(voids.size()), MPI_LONG_LONG,
                  MPI_MAX, world);
    for (std::size_t v = 0; v < voids.size(); ++v) voids[v].id = all_id[v];
  }
  std::sort(owned.begin(), owned.end(), [&](const OwnedFace &p, const OwnedFace &q) {
    const int ap = atom->map(static_cast<tagint>(p.key.origin)),
              aq = atom->map(static_cast<tagint>(q.key.origin));
    return ap < aq || (ap == aq && p.id < q.id);
  });
  return owned;
}

// The owned domains as flat arrays (CSR over their sides), with the face across each pipe:
// a void (by the half-edge), or a domain whose id its anchor's records give.
void FixPipedomainNetwork::fill_domain_arrays(
    LocalFaces &lf, const LocalGraph &g, std::vector<OwnedFace> &owned,
    const std::unordered_map<std::uint64_t, int> &void_of_half_edge)
{
  const HalfEdgeGraph &graph = *lf.graph;
  const int ns = maxslot;
  auto vtag = [&](int v) {
    return static_cast<std::int64_t>(atom->tag[g.vertices[v]]);
  };
  auto id_of_face = [&](int f) -> std::int64_t {
    if (!lf.faces.closed[f]) return -1;
    const ClosedFace &c = closed_face(lf, g, f);
    const int a = atom->map(static_cast<tagint>(c.key.origin));
    if (a < 0) return -1;
    const double *row = state->row(a);
    for (int k = 0; k < ns; ++k) {
      const double *r = row + k * State::NFIELD;
      if (r[State::ID] > 0.0 && static_cast<std::int64_t>(r[State::TARGET]) == c.key.target)
        return static_cast<std::int64_t>(r[State::ID]) - 1;
    }
    return -1;
  };
  dom_id.clear();
  dom_first.assign(1, 0);
  side_tag.clear();
  side_atom.clear();
  side_other.clear();
  side_void.clear();
  side_type.clear();
  double pipes_here = 0.0, boundary_here = 0.0, inner_here = 0.0;
  int largest_here = 0;
  for (const OwnedFace &o : owned) {
    const int f = o.face, n = lf.faces.size(f);
    dom_id.push_back(o.id);
    largest_here = std::max(largest_here, n);
    for (int k = 0; k < n; ++k) {
      const int h = lf.faces.cycle(f)[(o.key.start + k) % n];
      const int u = graph.origin(h), t = graph.target(h);
      side_tag.push_back(vtag(u));
      side_atom.push_back(g.vertices[u]);
      side_type.push_back(lf.kept_type[HalfEdgeGraph::edge(h)]);
      auto vit = void_of_half_edge.find(pair_key(vtag(t), vtag(u)));
      if (vit != void_of_half_edge.end()) {
        side_void.push_back(1);
        side_other.push_back(voids[vit->second].id);
        pipes_here += 1.0;
        boundary_here += 1.0;
        continue;
      }
      const int across = trace_face_from(lf.faces, graph, g.complete, HalfEdgeGraph::twin(h));
      const std::int64_t other = id_of_face(across);
      if (other < 0)
        error->one(FLERR,
                   "Compute pipedomain/polygon: the face beside domain {} at atom {} is not "
                   "resolved here (ghost cutoff {:.6g}); raise comm_modify cutoff",
                   o.id, vtag(u), cutmin_all);
      side_void.push_back(0);
      side_other.push_back(other);
      if (other == o.id)
        inner_here += 0.5;
      else if (other > o.id)
        pipes_here += 1.0;
    }
    dom_first.push_back(static_cast<int>(side_tag.size()));
  }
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
  count_globals(pipes_here, boundary_here, inner_here, largest_here);
}

void FixPipedomainNetwork::count_globals(double pipes_here, double boundary_here, double inner_here,
                                         int largest_here)
{
  double sums[4] = {static_cast<double>(num_domains()), pipes_here, boundary_here, inner_here},
         all[4];
  MPI_Allreduce(sums, all, 4, MPI_DOUBLE, MPI_SUM, world);
  global[DOMAINS] = all[0];
  global[PIPES] = all[1];
  global[BOUNDARY_PIPES] = all[2];
  global[INNER_EDGES] = all[3];
  int largest = 0;
  MPI_Allreduce(&largest_here, &largest, 1, MPI_INT, MPI_MAX, world);
  global[LARGEST_DOMAIN] = largest;
  global[VOIDS] = static_cast<double>(voids.size());
  global[CAVITY_AREA] = global[OUTER_AREA] = 0.0;
  int smallest = INT_MAX;
  for (const auto &v : voids) {
    if (v.face_class == CAVITY) {
      global[CAVITY_AREA] += v.area;
      smallest = std::min(smallest, static_cast<int>(v.x.size()));
    } else if (!v.wraps) {
      global[OUTER_AREA] += -v.area;
    }
  }
  global[SMALLEST_VOID] = smallest == INT_MAX ? 0 : smallest;
  global[REBUILDS] += 1.0;
}
