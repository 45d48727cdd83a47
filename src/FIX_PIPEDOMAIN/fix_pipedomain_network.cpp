// The network fix: keywords, re-neighbouring hooks, re-mapping, geometry and the bond lists
// the rebuild reads. The rebuild itself is in fix_pipedomain_network_build.cpp.
#include "fix_pipedomain_network.h"
#include "lammps_compat.h"

#include "bond_load_source.h"
#include "fix_pipedomain_polygon_state.h"
#include "input_reader.h"

#include "contact_search.h"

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
#include "utils.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace pipedomain;
using State = FixPipedomainPolygonState;

FixPipedomainNetwork::FixPipedomainNetwork(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), maxslot(12), maxlength(2.0), contacts(0), contact_tol(1e-3),
    state(nullptr), topology(0), mapping(0), vertices(0), signature(0), edge_max(0.0),
    cutmin_all(INFINITY), comm_mode(COMM_STORED), nmax_lists(0), stored(nullptr)
{
  if (narg < 4)
    error->all(
        FLERR,
        "Illegal fix PIPEDOMAIN/NETWORK command (internal: made by compute pipedomain/polygon)");
  compute_id = arg[3];
  if (domain->dimension != 2)
    error->all(FLERR, "Compute pipedomain/polygon requires a 2d simulation");
  if (!atom->molecular || atom->bond_per_atom <= 0)
    error->all(FLERR, "Compute pipedomain/polygon requires an atom style with bonds");
  if (!atom->radius_flag)
    error->all(FLERR, "Compute pipedomain/polygon requires atom attribute radius");
  if (domain->triclinic)
    error->all(FLERR, "Compute pipedomain/polygon does not support triclinic boxes");

  // every keyword takes one value; each checked as it is read (input_reader.h)
  InputReader in(lmp, "Compute pipedomain/polygon", narg, arg, 4);
  while (!in.done()) {
    const std::string kw = in.keyword();
    in.need(1);
    if (kw == "void/vertices")
      rule.max_vertices = in.integer("void/vertices", 3, INT_MAX);
    else if (kw == "void/area")
      rule.max_area = in.positive("void/area");
    else if (kw == "maxlength")
      maxlength = in.real("maxlength", 1.0, 1e3);
    else if (kw == "contacts")
      contacts = in.choice("contacts", {"yes", "no"}) == "yes";
    else if (kw == "tol")
      contact_tol = in.real("tol", 0.0, 0.999);
    // more pipes than this on one disk is no packing; the per-atom records grow with it
    else if (kw == "maxpipes")
      maxslot = in.integer("maxpipes", 3, MAX_PIPES);
    else
      in.unknown_keyword();
  }

  comm_forward = std::max(1 + 2 * maxslot, 1 + maxslot * static_cast<int>(State::NFIELD));
  std::fill(global, global + NOUTPUT, 0.0);
}

// The face records live on the atoms, in a fix of their own: a fix of the same ID after
// read_restart gets them back. Made here, not in the constructor: add_fix must not nest.
void FixPipedomainNetwork::post_constructor()
{
  state_id = compute_id + "_FACES";
  if (modify->find_fix(state_id) < 0)
    modify->add_fix(fmt::format("{} all PIPEDOMAIN/POLYGON/STATE {}", state_id, maxslot));
  state = dynamic_cast<State *>(modify->fix[modify->find_fix(state_id)]);
  if (!state || state->slots() != maxslot)
    error->all(FLERR, "Compute pipedomain/polygon: fix {} exists with another layout", state_id);
}

FixPipedomainNetwork::~FixPipedomainNetwork()
{
  if (modify && !state_id.empty() && modify->find_fix(state_id) >= 0) modify->delete_fix(state_id);
  memory->destroy(stored);
}

int FixPipedomainNetwork::setmask()
{
  return POST_NEIGHBOR | MIN_POST_NEIGHBOR;
}

void FixPipedomainNetwork::init()
{
  const int ifix = modify->find_fix(state_id);
  if (ifix < 0) error->all(FLERR, "Compute pipedomain/polygon lost its fix {}", state_id);
  state = dynamic_cast<State *>(modify->fix[ifix]);
  if (force->newton_bond == 0 && comm->me == 0)
    error->warning(FLERR, "Compute pipedomain/polygon: bonds stored twice (newton_bond off) are "
                          "merged; the network is the same");
}

// Atoms were exchanged and ghosts rebuilt: the network is rebuilt if its pipes changed (bonds
// broke or formed, contacts opened, commands between runs) and re-mapped otherwise.
void FixPipedomainNetwork::setup_post_neighbor()
{
  const std::uint64_t now = pipe_signature();
  if (!built() || now != signature) {
    rebuild();
    signature = now;
  } else {
    remap();
  }
}

void FixPipedomainNetwork::post_neighbor()
{
  setup_post_neighbor();
}

/* ---------------------------------------------------------------------- */

// two vertices of a domain are neighbours along its cycle: no farther apart than the
// longest pipe at the last rebuild, plus what the skin lets them move since
bool FixPipedomainNetwork::within_reach(int i, int j) const
{
  const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
  const double reach = edge_max + neighbor->skin;
  return dx * dx + dy * dy <= reach * reach;
}

void FixPipedomainNetwork::grow_lists()
{
  if (atom->nmax <= nmax_lists) return;
  nmax_lists = atom->nmax;
  memory->destroy(stored);
  memory->create(stored, nmax_lists, 1 + 2 * maxslot, "pipedomain/polygon:stored");
}

// The pipe's material: the bond's type, also once it broke (type 0; bond_style parallel
// keeps the original in its record) or was turned off (negative type).
int FixPipedomainNetwork::material_type(int i, int m) const
{
  const int type = atom->bond_type[i][m];
  if (type < 0) return -type;
  if (type > 0) return type;
  const auto *src = dynamic_cast<const BondLoadSource *>(force->bond);
  return src ? src->original_type(i, m) : 0;
}

void FixPipedomainNetwork::too_many_pipes(int i) const
{
  error->one(FLERR, "Compute pipedomain/polygon: atom {} has more than {} pipes; raise maxpipes",
             atom->tag[i], maxslot);
}

// Bonds as stored by the owner of each atom (newton_bond: one end only), sent to ghosts.
// Only the owner decides which bonds are pipes, so every rank sees the same pipe set.
bigint FixPipedomainNetwork::fill_stored_lists()
{
  const int nlocal = atom->nlocal;
  bigint all = 0;
  for (int i = 0; i < nlocal; ++i) {
    double *list = stored[i];
    int n = 0;
    if (atom->mask[i] & groupbit) {
      for (int m = 0; m < atom->num_bond[i]; ++m) {
        const tagint p = atom->bond_atom[i][m];
        const int j = partner_image(i, p);
        if (j < 0 || !(atom->mask[j] & groupbit) || !include_bond(i, j)) continue;
        if (n == maxslot) too_many_pipes(i); // the row has maxslot slots
        list[1 + 2 * n] = ubuf(p).d;
        list[2 + 2 * n] = material_type(i, m);
        ++n;
      }
    }
    list[0] = n;
    all += n;
  }
  comm_mode = COMM_STORED;
  compat::forward_comm(comm, this);
  return all;
}

std::vector<std::pair<int, int>>
FixPipedomainNetwork::local_contacts(const std::vector<int> &vertices) const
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
std::uint64_t FixPipedomainNetwork::pipe_signature()
{
  const int nlocal = atom->nlocal;
  std::uint64_t sig = 0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    sig += pair_signature(atom->tag[i], -1);
    for (int m = 0; m < atom->num_bond[i]; ++m) {
      const int j = partner_image(i, atom->bond_atom[i][m]);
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

// After re-neighbouring the domains stay on their rank; their vertices are found again by
// tag. A vertex that left this rank's atoms (large drift, load balancing) forces a rebuild,
// which hands the domain to the rank that owns its anchor atom now.
void FixPipedomainNetwork::remap()
{
  ++mapping;
  int missing = 0, moved = 0;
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
      moved |= side_atom[k] != img;
      side_atom[k] = prev = img;
    }
    if (!missing) {
      dom_ref[2 * d] = atom->x[side_atom[dom_first[d]]][0];
      dom_ref[2 * d + 1] = atom->x[side_atom[dom_first[d]]][1];
    }
  }
  if (!missing)
    missing = !remap_corners(corner_tag, corner_atom) ||
              !remap_corners(split_corner_tag, split_corner_atom) || !remap_split_sides();
  int any = 0;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    rebuild();
  else if (moved)
    ++vertices;
}

// Corners (void or split): the corner by tag next to the prev atom, which is owned here at
// the rebuild; the next atom next to the corner. False if one is not within reach.
bool FixPipedomainNetwork::remap_corners(const std::vector<std::int64_t> &tags,
                                         std::vector<int> &atoms) const
{
  for (std::size_t c = 0; c < tags.size(); c += 3) {
    const int prev = atom->map(static_cast<tagint>(tags[c]));
    const int mid =
        prev < 0 ? -1 : domain->closest_image(prev, atom->map(static_cast<tagint>(tags[c + 1])));
    const int next =
        mid < 0 ? -1 : domain->closest_image(mid, atom->map(static_cast<tagint>(tags[c + 2])));
    if (next < 0 || !within_reach(prev, mid) || !within_reach(mid, next)) return false;
    atoms[c] = prev;
    atoms[c + 1] = mid;
    atoms[c + 2] = next;
  }
  return true;
}

// Split sides: the origin nearest to where it was at the last re-map, the other end next to it
bool FixPipedomainNetwork::remap_split_sides()
{
  const int k0 = split_first.empty() ? 0 : split_first.front();
  for (int k = k0; k < num_sides(); ++k) {
    double *ref = split_ref.data() + 2 * (k - k0);
    const double c[3] = {ref[0], ref[1], 0.0};
    const int u = domain->closest_image(c, atom->map(static_cast<tagint>(side_tag[k])));
    const int e = split_end(k);
    const int v = u < 0 ? -1
                        : domain->closest_image(u, atom->map(static_cast<tagint>(side_tag[e])));
    if (v < 0 || !within_reach(u, v)) return false;
    side_atom[k] = u;
    side_atom[e] = v;
    ref[0] = atom->x[u][0];
    ref[1] = atom->x[u][1];
  }
  return true;
}

// Shoelace sums relative to each domain's first vertex (see polygon_geometry.h), straight
// from the atom arrays. Areas are what the flow update needs every step; centroids and
// perimeters only when something reads them (local output, VTK).
void FixPipedomainNetwork::geometry(bool full)
{
  if (full)
    shoelace<true>();
  else
    shoelace<false>();
  if (!splits.empty()) split_geometry(full);
}

// The split domains' shoelace sums: each rank's sides' terms about the cycle's first vertex
// at the rebuild (a point every rank knows), summed over the ranks. Collective.
void FixPipedomainNetwork::split_geometry(bool full)
{
  double **x = atom->x;
  const int ns = num_splits(), nfield = full ? 4 : 1;
  std::vector<double> sums(static_cast<std::size_t>(nfield) * ns, 0.0), all(sums.size());
  for (int s = 0; s < ns; ++s) {
    const double x0 = splits[s].x.front(), y0 = splits[s].y.front();
    double *sum = sums.data() + nfield * s;
    for (int k = split_first[s]; k < split_first[s + 1]; ++k) {
      const int e = split_end(k);
      const double *p = x[side_atom[k]], *q = x[side_atom[e]];
      const double px = p[0] - x0, py = p[1] - y0, qx = q[0] - x0, qy = q[1] - y0;
      const double cr = px * qy - qx * py;
      sum[0] += cr;
      if (full) {
        sum[1] += (px + qx) * cr;
        sum[2] += (py + qy) * cr;
        sum[3] += std::sqrt((qx - px) * (qx - px) + (qy - py) * (qy - py));
      }
    }
  }
  MPI_Allreduce(sums.data(), all.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, world);
  for (int s = 0; s < ns; ++s) {
    const double *sum = all.data() + nfield * s;
    const double x0 = splits[s].x.front(), y0 = splits[s].y.front();
    split_area[s] = 0.5 * sum[0];
    if (full) {
      split_cx[s] = sum[0] != 0.0 ? x0 + sum[1] / (3.0 * sum[0]) : x0;
      split_cy[s] = sum[0] != 0.0 ? y0 + sum[2] / (3.0 * sum[0]) : y0;
      split_perimeter[s] = sum[3];
    }
  }
}

// the sums of geometry(); without centroids and perimeters (FULL false) the per-step loop
// is the area's alone
template <bool FULL> void FixPipedomainNetwork::shoelace()
{
  // atom->x is one block of 3 doubles per atom (memory->create): indexing the block saves the
  // load of a row pointer per side, at random
  const double *xb = atom->nmax > 0 ? atom->x[0] : nullptr;
  const int nd = num_domains();
  const int *vat = side_atom.data();
  for (int d = 0; d < nd; ++d) {
    const int k0 = dom_first[d], k1 = dom_first[d + 1];
    const double x0 = xb[3 * vat[k0]], y0 = xb[3 * vat[k0] + 1];
    double a2 = 0.0, sx = 0.0, sy = 0.0, per = 0.0, px = 0.0, py = 0.0;
    for (int k = k0 + 1; k <= k1; ++k) {
      const double *q = xb + 3 * vat[k < k1 ? k : k0];
      const double qx = q[0] - x0, qy = q[1] - y0;
      const double cr = px * qy - qx * py;
      a2 += cr;
      if (FULL) {
        sx += (px + qx) * cr;
        sy += (py + qy) * cr;
        per += std::sqrt((qx - px) * (qx - px) + (qy - py) * (qy - py));
      }
      px = qx;
      py = qy;
    }
    dom_area[d] = 0.5 * a2;
    if (FULL) {
      dom_cx[d] = a2 != 0.0 ? x0 + sx / (3.0 * a2) : x0;
      dom_cy[d] = a2 != 0.0 ? y0 + sy / (3.0 * a2) : y0;
      dom_perimeter[d] = per;
    }
  }
}

/* ---------------------------------------------------------------------- */

int FixPipedomainNetwork::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                            int * /*pbc*/)
{
  int m = 0;
  if (comm_mode == COMM_RECORDS) { // the number of records, then the records
    for (int k = 0; k < n; ++k) {
      const int used = state->used_slots(list[k]);
      buf[m++] = used;
      std::memcpy(buf + m, state->row(list[k]), sizeof(double) * used * State::NFIELD);
      m += used * State::NFIELD;
    }
    return m;
  }
  if (comm_mode == COMM_DEGREE) {
    for (int k = 0; k < n; ++k) buf[m++] = degree[list[k]];
    return m;
  }
  // a pipe list: its count and that many (tag, type) pairs, not the whole row
  for (int k = 0; k < n; ++k) {
    const double *row = stored[list[k]];
    const int len = 1 + 2 * static_cast<int>(row[0]);
    std::memcpy(buf + m, row, sizeof(double) * len);
    m += len;
  }
  return m;
}

void FixPipedomainNetwork::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_RECORDS) {
    for (int i = first; i < first + n; ++i) {
      const int used = static_cast<int>(buf[m++]);
      double *row = state->row(i);
      std::memcpy(row, buf + m, sizeof(double) * used * State::NFIELD);
      m += used * State::NFIELD;
      if (used < state->slots()) row[used * State::NFIELD + State::ID] = 0.0; // ends the list
    }
    return;
  }
  if (comm_mode == COMM_DEGREE) {
    for (int i = first; i < first + n; ++i) degree[i] = buf[m++];
    return;
  }
  for (int i = first; i < first + n; ++i) {
    const int len = 1 + 2 * static_cast<int>(buf[m]);
    std::memcpy(stored[i], buf + m, sizeof(double) * len);
    m += len;
  }
}

double FixPipedomainNetwork::memory_usage()
{
  double bytes = 1.0 * nmax_lists * (1 + 2 * maxslot) * sizeof(double);
  bytes += degree.capacity() * sizeof(double) + end_tag.capacity() * sizeof(std::int64_t) +
           (end_first.capacity() + end_fill.capacity() + record_list_of.capacity() +
            record_copy_first.capacity()) *
               sizeof(int) +
           record_copy.capacity() * sizeof(pipedomain::FaceRecord);
  bytes += side_tag.size() * (2 * sizeof(std::int64_t) + sizeof(int) * 2 + 1);
  bytes += dom_id.size() * (sizeof(std::int64_t) + 4 * sizeof(double) + sizeof(int));
  bytes += build_buffers.bytes(); // the rebuild's working arrays, kept between rebuilds
  return bytes;
}
