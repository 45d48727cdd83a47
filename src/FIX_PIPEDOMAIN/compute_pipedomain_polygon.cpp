#include "compute_pipedomain_polygon.h"

#include "bond_load_source.h"
#include "fix_pipedomain_polygon_state.h"

#include "contact_search.h"
#include "face_identity.h"
#include "face_stitching.h"
#include "face_tracing.h"
#include "planar_graph.h"
#include "polygon_geometry.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <unordered_map>

using namespace LAMMPS_NS;
using namespace pipedomain;
using State = FixPipedomainPolygonState;

namespace {

constexpr int RECORD_DOUBLES = 7;        // an OpenHalfEdge as doubles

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

}    // namespace

ComputePipedomainPolygon::ComputePipedomainPolygon(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), maxslot(12), maxlength(2.0), contacts(0), contact_tol(1e-3),
    state(nullptr), state_id(nullptr), built(false), rebuild_requested(false), last_neigh(-1),
    signature(0), edge_max(0.0), comm_mode(COMM_STORED), nmax_lists(0), stored(nullptr),
    full(nullptr), nrows_local(0), local_rows(nullptr), maxrows_local(0)
{
  if (domain->dimension != 2) error->all(FLERR, "Compute pipedomain/polygon requires a 2d simulation");
  if (!atom->molecular || atom->bond_per_atom <= 0)
    error->all(FLERR, "Compute pipedomain/polygon requires an atom style with bonds");
  if (!atom->radius_flag) error->all(FLERR, "Compute pipedomain/polygon requires atom attribute radius");
  if (domain->triclinic) error->all(FLERR, "Compute pipedomain/polygon does not support triclinic boxes");

  int iarg = 3;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Compute pipedomain/polygon keyword {} needs a value", kw);
    const char *val = arg[iarg + 1];
    if (kw == "void/vertices") {
      rule.max_vertices = utils::inumeric(FLERR, val, false, lmp);
      if (rule.max_vertices < 3) error->all(FLERR, "Compute pipedomain/polygon void/vertices must be >= 3");
    } else if (kw == "void/area") {
      rule.max_area = utils::numeric(FLERR, val, false, lmp);
      if (rule.max_area <= 0.0) error->all(FLERR, "Compute pipedomain/polygon void/area must be > 0");
    } else if (kw == "maxlength") {
      maxlength = utils::numeric(FLERR, val, false, lmp);
      if (maxlength < 1.0) error->all(FLERR, "Compute pipedomain/polygon maxlength must be >= 1");
    } else if (kw == "contacts") {
      if (strcmp(val, "yes") == 0) contacts = 1;
      else if (strcmp(val, "no") == 0) contacts = 0;
      else error->all(FLERR, "Compute pipedomain/polygon contacts must be yes or no");
    } else if (kw == "tol") {
      contact_tol = utils::numeric(FLERR, val, false, lmp);
      if (contact_tol < 0.0 || contact_tol >= 1.0)
        error->all(FLERR, "Compute pipedomain/polygon tol must be in [0, 1)");
    } else if (kw == "maxpipes") {
      maxslot = utils::inumeric(FLERR, val, false, lmp);
      if (maxslot < 3) error->all(FLERR, "Compute pipedomain/polygon maxpipes must be >= 3");
    } else {
      error->all(FLERR, "Unknown compute pipedomain/polygon keyword: {}", kw);
    }
    iarg += 2;
  }

  vector_flag = 1;
  size_vector = NOUTPUT;
  extvector = 0;
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = 6;
  comm_forward = std::max(1 + 2 * maxslot, maxslot * static_cast<int>(State::NFIELD));
  vector = global;
  std::fill(global, global + NOUTPUT, 0.0);

  // the face records live on the atoms; a fix of the same ID after read_restart gets them back
  state_id = utils::strdup(std::string(id) + "_FACES");
  if (modify->find_fix(state_id) < 0)
    modify->add_fix(fmt::format("{} all PIPEDOMAIN/POLYGON/STATE {}", state_id, maxslot));
  state = dynamic_cast<State *>(modify->fix[modify->find_fix(state_id)]);
  if (!state || state->slots() != maxslot)
    error->all(FLERR, "Compute pipedomain/polygon: fix {} exists with another layout", state_id);
}

ComputePipedomainPolygon::~ComputePipedomainPolygon()
{
  if (modify && state_id && modify->find_fix(state_id) >= 0) modify->delete_fix(state_id);
  delete[] state_id;
  memory->destroy(stored);
  memory->destroy(full);
  memory->destroy(local_rows);
}

void ComputePipedomainPolygon::init()
{
  const int ifix = modify->find_fix(state_id);
  if (ifix < 0) error->all(FLERR, "Compute pipedomain/polygon lost its fix {}", state_id);
  state = dynamic_cast<State *>(modify->fix[ifix]);
  // Neighbor::init() restarts its build counter, and commands between runs (delete_bonds,
  // displace_atoms, create_bonds) change bonds or re-sort atoms: check at the next use
  last_neigh = -1;
  if (force->newton_bond == 0 && comm->me == 0)
    error->warning(FLERR, "Compute pipedomain/polygon: bonds stored twice (newton_bond off) are "
                          "merged; the network is the same");
}

/* ---------------------------------------------------------------------- */

bool ComputePipedomainPolygon::include_bond(int i, int j) const
{
  const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
  const double reach = maxlength * (atom->radius[i] + atom->radius[j]);
  return dx * dx + dy * dy <= reach * reach;
}

// two vertices of a domain are neighbours along its cycle: no farther apart than the
// longest pipe at the last rebuild, plus what the skin lets them move since
bool ComputePipedomainPolygon::within_reach(int i, int j) const
{
  const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
  const double reach = edge_max + neighbor->skin;
  return dx * dx + dy * dy <= reach * reach;
}

void ComputePipedomainPolygon::grow_lists()
{
  if (atom->nmax <= nmax_lists) return;
  nmax_lists = atom->nmax;
  memory->destroy(stored);
  memory->destroy(full);
  memory->create(stored, nmax_lists, 1 + 2 * maxslot, "pipedomain/polygon:stored");
  memory->create(full, nmax_lists, 1 + 2 * maxslot, "pipedomain/polygon:full");
}

// The pipe's material: the bond's type, also once it broke (type 0; bond_style parallel
// keeps the original in its record) or was turned off (negative type).
int ComputePipedomainPolygon::material_type(int i, int m) const
{
  const int type = atom->bond_type[i][m];
  if (type < 0) return -type;
  if (type > 0) return type;
  const auto *src = dynamic_cast<const BondLoadSource *>(force->bond);
  return src ? src->original_type(i, m) : 0;
}

// Bonds as stored by the owner of each atom (newton_bond: one end only), sent to ghosts.
// Only the owner decides which bonds are pipes, so every rank sees the same pipe set.
void ComputePipedomainPolygon::fill_stored_lists()
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    double *list = stored[i];
    int n = 0;
    if (atom->mask[i] & groupbit) {
      for (int m = 0; m < atom->num_bond[i]; ++m) {
        const tagint p = atom->bond_atom[i][m];
        const int j = domain->closest_image(i, atom->map(p));
        if (j < 0 || !(atom->mask[j] & groupbit) || !include_bond(i, j)) continue;
        if (n == maxslot)
          error->one(FLERR, "Compute pipedomain/polygon: atom {} has more than {} pipes; raise maxpipes",
                     atom->tag[i], maxslot);
        list[1 + 2 * n] = ubuf(p).d;
        list[2 + 2 * n] = material_type(i, m);
        ++n;
      }
    }
    list[0] = n;
  }
  comm_mode = COMM_STORED;
  comm->forward_comm_compute(this);
}

// Each owner collects the bonds stored on its partners (owned or ghost), then sends the
// complete list to its ghosts: afterwards every local atom knows all of its pipes.
void ComputePipedomainPolygon::fill_full_lists()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nlocal; ++i) std::memcpy(full[i], stored[i], sizeof(double) * (1 + 2 * maxslot));
  for (int s = 0; s < nall; ++s) {
    if (!(atom->mask[s] & groupbit)) continue;
    const int n = static_cast<int>(stored[s][0]);
    for (int k = 0; k < n; ++k) {
      const tagint p = static_cast<tagint>(ubuf(stored[s][1 + 2 * k]).i);
      const int j = domain->closest_image(s, atom->map(p));
      if (j < 0 || j >= nlocal || j == s) continue;
      if (!include_bond(s, j)) continue;    // another image of s
      double *list = full[j];
      const int nj = static_cast<int>(list[0]);
      bool seen = false;
      for (int q = 0; q < nj && !seen; ++q) seen = ubuf(list[1 + 2 * q]).i == atom->tag[s];
      if (seen) continue;
      if (nj == maxslot)
        error->one(FLERR, "Compute pipedomain/polygon: atom {} has more than {} pipes; raise maxpipes",
                   atom->tag[j], maxslot);
      list[1 + 2 * nj] = ubuf(atom->tag[s]).d;
      list[2 + 2 * nj] = stored[s][2 + 2 * k];
      list[0] = nj + 1;
    }
  }
  comm_mode = COMM_FULL;
  comm->forward_comm_compute(this);
}

std::vector<std::pair<int, int>> ComputePipedomainPolygon::local_contacts(const std::vector<int> &vertices) const
{
  const int nv = static_cast<int>(vertices.size());
  std::vector<double> x(nv), y(nv), r(nv);
  for (int v = 0; v < nv; ++v) {
    x[v] = atom->x[vertices[v]][0];
    y[v] = atom->x[vertices[v]][1];
    r[v] = atom->radius[vertices[v]];
  }
  return find_close_pairs(nv, x.data(), y.data(), r.data(), contact_tol);
}

// Order-independent signature of the pipe set and of the group's atoms: equal sums mean the
// network is unchanged and no rebuild is needed.
std::uint64_t ComputePipedomainPolygon::pipe_signature()
{
  const int nlocal = atom->nlocal;
  std::uint64_t sig = 0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    sig += pair_signature(atom->tag[i], -1);
    for (int m = 0; m < atom->num_bond[i]; ++m) {
      const int j = domain->closest_image(i, atom->map(atom->bond_atom[i][m]));
      if (j < 0 || !(atom->mask[j] & groupbit) || !include_bond(i, j)) continue;
      sig += pair_signature(atom->tag[i], atom->bond_atom[i][m]);
    }
  }
  if (contacts) {
    std::vector<int> vertices;
    for (int i = 0; i < nlocal + atom->nghost; ++i)
      if (atom->mask[i] & groupbit) vertices.push_back(i);
    for (const auto &p : local_contacts(vertices)) {
      const int i = vertices[p.first], j = vertices[p.second];
      const int lo = atom->tag[i] < atom->tag[j] ? i : j;
      if (lo < nlocal) sig += 3 * pair_signature(atom->tag[i], atom->tag[j]);
    }
  }
  std::uint64_t all = 0;
  MPI_Allreduce(&sig, &all, 1, MPI_UINT64_T, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void ComputePipedomainPolygon::sync_network(bool full)
{
  if (!built || rebuild_requested) {
    rebuild();
  } else if (neighbor->ncalls != last_neigh) {
    const std::uint64_t now = pipe_signature();
    if (now != signature) rebuild();
    else remap();
  }
  geometry(full);
}

// After re-neighbouring the domains stay on their rank; their vertices are found again by
// tag. A vertex that left this rank's atoms (large drift, load balancing) forces a rebuild,
// which hands the domain to the rank that owns its anchor atom now.
void ComputePipedomainPolygon::remap()
{
  last_neigh = neighbor->ncalls;
  int missing = 0;
  const int nd = num_domains();
  for (int d = 0; d < nd && !missing; ++d) {
    // the first vertex: the image nearest to where it was at the last re-map
    const double c[3] = {dom_ref[2 * d], dom_ref[2 * d + 1], 0.0};
    int prev = -1;
    for (int k = dom_first[d]; k < dom_first[d + 1]; ++k) {
      const int j = atom->map(static_cast<tagint>(side_tag[k]));
      const int img = prev < 0 ? domain->closest_image(c, j) : domain->closest_image(prev, j);
      // the image next to the previous vertex may be absent (beyond the ghost shell), and
      // the closest one left is then across the box
      if (img < 0 || (prev >= 0 && !within_reach(prev, img))) {
        missing = 1;
        break;
      }
      side_atom[k] = prev = img;
    }
    if (!missing) {
      dom_ref[2 * d] = atom->x[side_atom[dom_first[d]]][0];
      dom_ref[2 * d + 1] = atom->x[side_atom[dom_first[d]]][1];
    }
  }
  // void corners: the corner by tag (the prev atom is owned here), its neighbours next to it
  for (int cn = 0; cn < num_corners() && !missing; ++cn) {
    const int prev = atom->map(static_cast<tagint>(corner_tag[3 * cn]));
    const int mid = prev < 0 ? -1 : domain->closest_image(prev, atom->map(static_cast<tagint>(corner_tag[3 * cn + 1])));
    const int next = mid < 0 ? -1 : domain->closest_image(mid, atom->map(static_cast<tagint>(corner_tag[3 * cn + 2])));
    if (next < 0 || !within_reach(prev, mid) || !within_reach(mid, next)) {
      missing = 1;
      break;
    }
    corner_atom[3 * cn] = prev;
    corner_atom[3 * cn + 1] = mid;
    corner_atom[3 * cn + 2] = next;
  }
  int any = 0;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) rebuild();
}

// Shoelace sums relative to each domain's first vertex (see polygon_geometry.h), straight
// from the atom arrays. Areas are what the flow update needs every step; centroids and
// perimeters only when something reads them (local output, VTK).
void ComputePipedomainPolygon::geometry(bool full)
{
  double **x = atom->x;
  const int nd = num_domains();
  const int *vat = side_atom.data();
  for (int d = 0; d < nd; ++d) {
    const int k0 = dom_first[d], k1 = dom_first[d + 1];
    const double x0 = x[vat[k0]][0], y0 = x[vat[k0]][1];
    double a2 = 0.0, sx = 0.0, sy = 0.0, per = 0.0, px = 0.0, py = 0.0;
    for (int k = k0 + 1; k <= k1; ++k) {
      const double *q = x[vat[k < k1 ? k : k0]];
      const double qx = q[0] - x0, qy = q[1] - y0;
      const double cr = px * qy - qx * py;
      a2 += cr;
      if (full) {
        sx += (px + qx) * cr;
        sy += (py + qy) * cr;
        per += std::sqrt((qx - px) * (qx - px) + (qy - py) * (qy - py));
      }
      px = qx;
      py = qy;
    }
    dom_area[d] = 0.5 * a2;
    if (full) {
      dom_cx[d] = a2 != 0.0 ? x0 + sx / (3.0 * a2) : x0;
      dom_cy[d] = a2 != 0.0 ? y0 + sy / (3.0 * a2) : y0;
      dom_perimeter[d] = per;
    }
  }
}

/* ---------------------------------------------------------------------- */

void ComputePipedomainPolygon::rebuild()
{
  rebuild_requested = false;
  grow_lists();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **x = atom->x;
  double *radius = atom->radius;
  tagint *tag = atom->tag;

  bigint nbonds_here = 0, nbonds = 0;
  fill_stored_lists();
  for (int i = 0; i < nlocal; ++i) nbonds_here += static_cast<int>(stored[i][0]);
  MPI_Allreduce(&nbonds_here, &nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nbonds == 0 && !contacts)
    error->all(FLERR, "Compute pipedomain/polygon: group {} has no bonds", group->names[igroup]);
  fill_full_lists();

  // ---- the local graph: every atom of the group this rank holds, owned or ghost ----
  std::vector<int> vertices, vertex_of(nall, -1);
  for (int i = 0; i < nall; ++i)
    if (atom->mask[i] & groupbit) {
      vertex_of[i] = static_cast<int>(vertices.size());
      vertices.push_back(i);
    }
  const int nv = static_cast<int>(vertices.size());
  std::vector<double> vx(nv), vy(nv);
  for (int v = 0; v < nv; ++v) {
    vx[v] = x[vertices[v]][0];
    vy[v] = x[vertices[v]][1];
  }
  std::vector<char> complete(nv, 1), seed(nv, 0);
  std::vector<GraphEdge> edges;
  std::vector<int> edge_type;
  for (int v = 0; v < nv; ++v) {
    const int i = vertices[v];
    seed[v] = i < nlocal;
    const int n = static_cast<int>(full[i][0]);
    for (int k = 0; k < n; ++k) {
      const int j = domain->closest_image(i, atom->map(static_cast<tagint>(ubuf(full[i][1 + 2 * k]).i)));
      // the partner's image next to i may be beyond the shell, leaving one across the box
      if (j < 0 || vertex_of[j] < 0 || !include_bond(i, j)) {
        complete[v] = 0;
        continue;
      }
      if (i < j) {
        edges.push_back({v, vertex_of[j]});
        edge_type.push_back(static_cast<int>(full[i][2 + 2 * k]));
      }
    }
  }
  if (contacts)
    for (const auto &p : local_contacts(vertices)) {
      edges.push_back({p.first, p.second});
      edge_type.push_back(CONTACT_PIPE);
    }
  double lmax_here = 0.0;
  std::vector<EdgeRank> ranks(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const int i = vertices[edges[e].u], j = vertices[edges[e].v];
    const double d = std::hypot(x[j][0] - x[i][0], x[j][1] - x[i][1]);
    lmax_here = std::max(lmax_here, d);
    // bonds before contacts, then the closer pair
    ranks[e].priority = d / (radius[i] + radius[j]) + (edge_type[e] == CONTACT_PIPE ? 10.0 : 0.0);
    ranks[e].key = pair_signature(tag[i], tag[j]);
  }
  MPI_Allreduce(&lmax_here, &edge_max, 1, MPI_DOUBLE, MPI_MAX, world);

  // a vertex is complete when all edges near it are here: its partners, and every edge that
  // could cross one of its edges (within two pipe lengths), allowing for drift within the skin
  const double margin = 2.0 * edge_max + neighbor->skin;
  double cutmin = INFINITY;
  for (int d = 0; d < 2; ++d) {
    const bool lo = domain->periodicity[d] || comm->myloc[d] > 0;
    const bool hi = domain->periodicity[d] || comm->myloc[d] < comm->procgrid[d] - 1;
    if (lo || hi) cutmin = std::min(cutmin, comm->cutghost[d]);
    for (int v = 0; v < nv; ++v) {
      const double p = d == 0 ? vx[v] : vy[v];
      if ((lo && p < domain->sublo[d] - comm->cutghost[d] + margin) ||
          (hi && p > domain->subhi[d] + comm->cutghost[d] - margin))
        complete[v] = 0;
    }
  }
  double cutmin_all = INFINITY;
  MPI_Allreduce(&cutmin, &cutmin_all, 1, MPI_DOUBLE, MPI_MIN, world);
  if (std::isfinite(cutmin_all) && cutmin_all < 3.0 * edge_max + neighbor->skin)
    error->all(FLERR, "Compute pipedomain/polygon: ghost cutoff {:.6g} is too small for pipes up to "
               "{:.6g} long; use comm_modify cutoff {:.6g} or more", cutmin_all, edge_max,
               3.0 * edge_max + 2.0 * neighbor->skin);

  const PlanarityReport planar = make_planar(vx, vy, edges, ranks);
  std::vector<GraphEdge> kept;
  std::vector<int> kept_type;
  double dropped_here = 0.0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (planar.kept[e]) {
      kept.push_back(edges[e]);
      kept_type.push_back(edge_type[e]);
    } else if (planar.reason[e] == PlanarityReport::CONFLICT) {
      // count each once: on the rank owning the edge's smaller tag
      const int i = vertices[edges[e].u], j = vertices[edges[e].v];
      if ((tag[i] < tag[j] ? i : j) < nlocal) dropped_here += 1.0;
    }
  }
  MPI_Allreduce(&dropped_here, &global[DROPPED], 1, MPI_DOUBLE, MPI_SUM, world);

  const HalfEdgeGraph graph(vx, vy, kept);
  TracedFaces faces = trace_faces(graph, complete, seed);
  auto vtag = [&](int v) { return static_cast<std::int64_t>(tag[vertices[v]]); };

  // ---- classify the faces closed here; one copy of each (periodic images trace twice) ----
  struct Closed {
    FaceKey key;
    FaceClass cls;
  };
  std::unordered_map<int, Closed> closed_info;
  std::vector<std::int64_t> cyc;
  auto closed_face = [&](int f) -> const Closed & {
    auto it = closed_info.find(f);
    if (it != closed_info.end()) return it->second;
    const int n = faces.size(f);
    cyc.resize(n);
    std::vector<double> px(n), py(n);
    for (int k = 0; k < n; ++k) {
      const int v = graph.origin(faces.cycle(f)[k]);
      cyc[k] = vtag(v);
      px[k] = vx[v];
      py[k] = vy[v];
    }
    const PolygonGeometry g = polygon_geometry(n, px.data(), py.data());
    Closed c{face_key(n, cyc.data()), classify_face(n, g.area, g.perimeter, rule)};
    return closed_info.emplace(f, c).first->second;
  };

  // ---- faces no rank can close alone, and voids: stitched from every rank's half-edges ----
  std::vector<double> mine;
  struct Corner {
    int prev, corner, next;    // local vertices
  };
  std::vector<Corner> corner_candidates;
  for (int v = 0; v < nv; ++v) {
    if (!seed[v]) continue;
    const int *out = graph.outgoing(v);
    for (int k = 0; k < graph.degree(v); ++k) {
      const int h = out[k], f = faces.face_of[h];
      if (faces.closed[f] && closed_face(f).cls == DOMAIN) continue;
      const int t = graph.target(h);
      if (!complete[t])
        error->one(FLERR, "Compute pipedomain/polygon: pipe partner of atom {} beyond the ghost shell",
                   vtag(v));
      const int w = graph.target(graph.next(h));
      const double rec[RECORD_DOUBLES] = {ubuf(vtag(v)).d, ubuf(vtag(t)).d, ubuf(vtag(w)).d,
                                          vx[v], vy[v], vx[t] - vx[v], vy[t] - vy[v]};
      mine.insert(mine.end(), rec, rec + RECORD_DOUBLES);
      corner_candidates.push_back({v, t, w});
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
  const std::vector<StitchedFace> stitched = stitch_faces(open);
  std::unordered_map<std::uint64_t, int> void_of_half_edge;
  std::vector<FaceKey> void_keys;
  voids.clear();
  for (const auto &s : stitched) {
    const OpenHalfEdge &first = open[s.members.front()];
    const int n = static_cast<int>(s.members.size());
    const FaceClass cls = !s.closed ? DOMAIN
        : s.wraps ? OUTER : classify_face(n, s.geometry.area, s.geometry.perimeter, rule);
    // a face some rank could not close is either a void or too big for the ghost shell; a
    // broken chain means another rank closed it as a domain: the shell is too small there too
    if (cls == DOMAIN) {
      double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY, px = first.x, py = first.y;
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
      const double need = std::max(span + 3.0 * edge_max + 2.0 * neighbor->skin, s.closed ? 0.0 : 2.0 * cutmin_all);
      error->all(FLERR, "Compute pipedomain/polygon: a domain of {}{} vertices near atom {} spans {}{:.6g}, "
                 "more than the ghost shell (cutoff {:.6g}) can hold; use comm_modify cutoff {:.6g} or "
                 "more, or lower void/vertices", s.closed ? "" : "at least ", n, first.origin,
                 s.closed ? "" : "at least ", span, cutmin_all, need);
    }
    std::vector<std::int64_t> tags(n);
    Void vd;
    vd.face_class = cls;
    double px = first.x, py = first.y;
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
  for (const auto &cr : corner_candidates) {
    auto it = void_of_half_edge.find(pair_key(vtag(cr.prev), vtag(cr.corner)));
    if (it == void_of_half_edge.end()) continue;
    corner_tag.insert(corner_tag.end(), {vtag(cr.prev), vtag(cr.corner), vtag(cr.next)});
    corner_atom.insert(corner_atom.end(), {vertices[cr.prev], vertices[cr.corner], vertices[cr.next]});
    corner_void.push_back(it->second);
  }

  // ---- ids: kept from the anchor's records while the cycle is unchanged ----
  struct Owned {
    int face;    // local face, or -1 for a void
    int void_index;
    FaceKey key;
    FaceClass cls;
    std::int64_t id;
  };
  std::unordered_map<int, std::vector<Owned>> by_anchor;    // anchor atom -> its faces
  std::unordered_map<std::uint64_t, char> seen_key;
  for (int f = 0; f < faces.num_faces(); ++f) {
    if (!faces.closed[f]) continue;
    const Closed &c = closed_face(f);
    if (c.cls != DOMAIN) continue;
    const int a = atom->map(static_cast<tagint>(c.key.origin));
    if (a < 0 || a >= nlocal) continue;
    if (!seen_key.emplace(pair_key(c.key.origin, c.key.target), 1).second) continue;
    by_anchor[a].push_back({f, -1, c.key, c.cls, -1});
  }
  for (std::size_t vi = 0; vi < voids.size(); ++vi) {
    const int a = atom->map(static_cast<tagint>(void_keys[vi].origin));
    if (a >= 0 && a < nlocal)
      by_anchor[a].push_back({-1, static_cast<int>(vi), void_keys[vi], static_cast<FaceClass>(voids[vi].face_class), -1});
  }
  const int ns = maxslot;
  std::vector<double> old(ns * State::NFIELD);
  std::vector<std::int64_t> void_id(voids.size(), -1);
  std::vector<Owned *> owned_domains;
  for (int i = 0; i < nlocal; ++i) {
    double *row = state->row(i);
    auto it = by_anchor.find(i);
    if (it == by_anchor.end()) {
      std::memset(row, 0, sizeof(double) * ns * State::NFIELD);
      continue;
    }
    std::memcpy(old.data(), row, sizeof(double) * ns * State::NFIELD);
    std::memset(row, 0, sizeof(double) * ns * State::NFIELD);
    auto &list = it->second;
    std::sort(list.begin(), list.end(), [](const Owned &p, const Owned &q) { return p.key.target < q.key.target; });
    if (static_cast<int>(list.size()) > ns)
      error->one(FLERR, "Compute pipedomain/polygon: atom {} anchors more than {} faces; raise maxpipes", tag[i], ns);
    std::vector<FaceRecord> previous, now;
    for (int k = 0; k < ns; ++k) {
      const double *r = old.data() + k * State::NFIELD;
      if (r[State::ID] > 0.0)
        previous.push_back({static_cast<std::int64_t>(r[State::TARGET]), double_as_hash(r[State::HASH]),
                            static_cast<std::int64_t>(r[State::ID]) - 1});
    }
    for (const auto &o : list) now.push_back({o.key.target, o.key.hash, -1});
    std::vector<std::int64_t> partners;
    for (int q = 0; q < static_cast<int>(full[i][0]); ++q) partners.push_back(ubuf(full[i][1 + 2 * q]).i);
    std::sort(partners.begin(), partners.end());
    const auto ids = assign_face_ids(tag[i], ns, previous, now, partners);
    for (std::size_t k = 0; k < list.size(); ++k) list[k].id = ids[k];
    for (std::size_t k = 0; k < list.size(); ++k) {
      double *r = row + k * State::NFIELD;
      r[State::ID] = static_cast<double>(list[k].id + 1);
      r[State::TARGET] = static_cast<double>(list[k].key.target);
      r[State::HASH] = hash_as_double(list[k].key.hash);
      r[State::CLASS] = list[k].cls;
      if (list[k].void_index >= 0) void_id[list[k].void_index] = list[k].id;
      else owned_domains.push_back(&list[k]);
    }
  }
  for (int i = nlocal; i < nall; ++i) std::memset(state->row(i), 0, sizeof(double) * ns * State::NFIELD);
  comm_mode = COMM_RECORDS;
  comm->forward_comm_compute(this);
  if (!voids.empty()) {
    std::vector<long long> mine_id(void_id.begin(), void_id.end()), all_id(voids.size());
    MPI_Allreduce(mine_id.data(), all_id.data(), static_cast<int>(voids.size()), MPI_LONG_LONG, MPI_MAX, world);
    for (std::size_t v = 0; v < voids.size(); ++v) voids[v].id = all_id[v];
  }

  // ---- the owned domains as flat arrays, with the face across each pipe ----
  // in the memory order of the anchors (LAMMPS sorts atoms spatially): the per-step area
  // loop then walks the atom arrays nearly in order
  std::sort(owned_domains.begin(), owned_domains.end(), [&](const Owned *p, const Owned *q) {
    return atom->map(static_cast<tagint>(p->key.origin)) < atom->map(static_cast<tagint>(q->key.origin)) ||
        (p->key.origin == q->key.origin && p->id < q->id);
  });
  dom_id.clear();
  dom_first.assign(1, 0);
  side_tag.clear();
  side_atom.clear();
  side_other.clear();
  side_void.clear();
  side_type.clear();
  auto id_of_face = [&](int f) -> std::int64_t {
    if (!faces.closed[f]) return -1;
    const Closed &c = closed_face(f);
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
  double pipes_here = 0.0, boundary_here = 0.0, inner_here = 0.0;
  int largest_here = 0;
  for (const Owned *o : owned_domains) {
    const int f = o->face, n = faces.size(f);
    dom_id.push_back(o->id);
    largest_here = std::max(largest_here, n);
    for (int k = 0; k < n; ++k) {
      const int h = faces.cycle(f)[(o->key.start + k) % n];
      const int u = graph.origin(h), t = graph.target(h);
      side_tag.push_back(vtag(u));
      side_atom.push_back(vertices[u]);
      side_type.push_back(kept_type[HalfEdgeGraph::edge(h)]);
      auto vit = void_of_half_edge.find(pair_key(vtag(t), vtag(u)));
      if (vit != void_of_half_edge.end()) {
        side_void.push_back(1);
        side_other.push_back(voids[vit->second].id);
        pipes_here += 1.0;
        boundary_here += 1.0;
        continue;
      }
      const int g = trace_face_from(faces, graph, complete, HalfEdgeGraph::twin(h));
      const std::int64_t other = id_of_face(g);
      if (other < 0)
        error->one(FLERR, "Compute pipedomain/polygon: the face beside domain {} at atom {} is not "
                   "resolved here (ghost cutoff {:.6g}); raise comm_modify cutoff", o->id, vtag(u), cutmin_all);
      side_void.push_back(0);
      side_other.push_back(other);
      if (other == o->id) inner_here += 0.5;
      else if (other > o->id) pipes_here += 1.0;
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
    dom_ref[2 * d] = x[side_atom[dom_first[d]]][0];
    dom_ref[2 * d + 1] = x[side_atom[dom_first[d]]][1];
  }

  // ---- global counts ----
  double sums[4] = {static_cast<double>(nd), pipes_here, boundary_here, inner_here}, all[4];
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

  built = true;
  signature = pipe_signature();
  last_neigh = neighbor->ncalls;
  if (comm->me == 0 && global[REBUILDS] == 1.0)
    utils::logmesg(lmp, "Pipe-domain network of compute {}: {} domains (largest {} vertices), {} voids "
                   "(smallest cavity {} vertices, void/vertices {}), {} pipes, {} boundary pipes, "
                   "{} crossing pipes dropped\n", id, static_cast<bigint>(global[DOMAINS]), largest,
                   voids.size(), static_cast<bigint>(global[SMALLEST_VOID]), rule.max_vertices,
                   static_cast<bigint>(global[PIPES]), static_cast<bigint>(global[BOUNDARY_PIPES]),
                   static_cast<bigint>(global[DROPPED]));
}

/* ---------------------------------------------------------------------- */

void ComputePipedomainPolygon::compute_vector()
{
  invoked_vector = update->ntimestep;
  sync_network();
  // the total area is output only: summed here, not on the per-step path of sync_network
  double area = 0.0;
  for (double a : dom_area) area += a;
  MPI_Allreduce(&area, &global[DOMAIN_AREA], 1, MPI_DOUBLE, MPI_SUM, world);
}

void ComputePipedomainPolygon::compute_local()
{
  invoked_local = update->ntimestep;
  sync_network(true);
  const int nd = num_domains();
  const int nv = comm->me == 0 ? static_cast<int>(voids.size()) : 0;
  nrows_local = nd + nv;
  if (nrows_local > maxrows_local) {
    maxrows_local = nrows_local;
    memory->destroy(local_rows);
    memory->create(local_rows, maxrows_local, size_local_cols, "pipedomain/polygon:local");
  }
  for (int d = 0; d < nd; ++d) {
    double *r = local_rows[d];
    r[0] = static_cast<double>(dom_id[d]);
    r[1] = dom_cx[d];
    r[2] = dom_cy[d];
    r[3] = dom_area[d];
    r[4] = dom_first[d + 1] - dom_first[d];
    r[5] = DOMAIN;
  }
  for (int v = 0; v < nv; ++v) {
    double *r = local_rows[nd + v];
    r[0] = static_cast<double>(voids[v].id);
    r[1] = voids[v].cx;
    r[2] = voids[v].cy;
    r[3] = voids[v].area;
    r[4] = static_cast<double>(voids[v].x.size());
    r[5] = voids[v].face_class;
  }
  size_local_rows = nrows_local;
  array_local = local_rows;
}

int ComputePipedomainPolygon::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  if (comm_mode == COMM_RECORDS) {
    const int w = state->width();
    for (int k = 0; k < n; ++k) {
      std::memcpy(buf + m, state->row(list[k]), sizeof(double) * w);
      m += w;
    }
    return m;
  }
  double **src = comm_mode == COMM_STORED ? stored : full;
  for (int k = 0; k < n; ++k) {
    const double *row = src[list[k]];
    const int len = 1 + 2 * maxslot;
    std::memcpy(buf + m, row, sizeof(double) * len);
    m += len;
  }
  return m;
}

void ComputePipedomainPolygon::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_RECORDS) {
    const int w = state->width();
    for (int i = first; i < first + n; ++i) {
      std::memcpy(state->row(i), buf + m, sizeof(double) * w);
      m += w;
    }
    return;
  }
  double **dst = comm_mode == COMM_STORED ? stored : full;
  const int len = 1 + 2 * maxslot;
  for (int i = first; i < first + n; ++i) {
    std::memcpy(dst[i], buf + m, sizeof(double) * len);
    m += len;
  }
}

double ComputePipedomainPolygon::memory_usage()
{
  double bytes = 2.0 * nmax_lists * (1 + 2 * maxslot) * sizeof(double);
  bytes += side_tag.size() * (2 * sizeof(std::int64_t) + sizeof(int) * 2 + 1);
  bytes += dom_id.size() * (sizeof(std::int64_t) + 4 * sizeof(double) + sizeof(int));
  return bytes;
}
