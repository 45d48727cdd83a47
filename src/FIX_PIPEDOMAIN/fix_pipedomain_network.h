/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: the pipe-domain network of a compute pipedomain/polygon.

   Internal fix (style PIPEDOMAIN/NETWORK, created by the compute, which is its read-only
   view for output). It owns the network of the bond graph of a group: domains (pore
   polygons through particle centres), voids (cavities, the outer boundary, faces around the
   periodic box) and the pipes between them. Each rank keeps the domains anchored on its
   atoms, as flat arrays a flow update or a sparse solver can use directly:

     domain d:  id, area, centroid, perimeter; vertices first[d] .. first[d+1]-1
     side k:    the pipe from vertex k to vertex k+1 of its domain: the face on its other
                side (a domain id, or a void id with void flag set), pipe type

   The network changes only where LAMMPS re-neighbours: at setup_post_neighbor and
   post_neighbor it is rebuilt if the set of pipes changed (one global sum) and otherwise
   re-mapped (vertices found again by tag). Version numbers tell consumers what changed:
   topology (a rebuild: new domain arrays), mapping (a re-map: local atom indices may have
   changed) and vertices (the owned domains' vertex indices did change). Geometry
   (areas, centroids) follows the particles and is recomputed on request.
   See doc/compute_pipedomain_polygon.rst and doc/pipedomain_network.md.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(PIPEDOMAIN/NETWORK,FixPipedomainNetwork);
// clang-format on
#else

#ifndef LMP_FIX_PIPEDOMAIN_NETWORK_H
#define LMP_FIX_PIPEDOMAIN_NETWORK_H

#include "fix.h"

#include "atom.h"
#include "domain.h"
#include "network_build.h"

#include <cstdint>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// A consumer whose per-domain state a rebuild carries over by domain id (fix pipedomain's
// pressure tables), told just before each rebuild: then the old network still names its
// domains' vertices, and the atoms are where the new network will find them. A re-map
// (most re-neighbourings) keeps the domains and tells nobody.
class RebuildWatcher {
 public:
  virtual void before_rebuild() = 0;

 protected:
  // never deleted through this interface: watchers are LAMMPS fixes (whose destructors may
  // throw in LAMMPS 2025, which a virtual one here would forbid)
  ~RebuildWatcher() = default;
};

class FixPipedomainNetwork : public Fix {
 public:
  static constexpr int CONTACT_PIPE = pipedomain::CONTACT_PIPE; // side_type of a contact pipe
  static constexpr int MAX_PIPES = 64;                          // the largest maxpipes
  enum Output {
    DOMAINS,
    VOIDS,
    PIPES,
    BOUNDARY_PIPES,
    DROPPED,
    DOMAIN_AREA,
    CAVITY_AREA,
    OUTER_AREA,
    REBUILDS,
    LARGEST_DOMAIN,
    SMALLEST_VOID,
    INNER_EDGES,
    SPLIT_DOMAINS,
    PLANARITY_TESTS,
    NOUTPUT
  };

  // args: ID group PIPEDOMAIN/NETWORK compute-ID [compute keywords]
  FixPipedomainNetwork(class LAMMPS *, int, char **);
  ~FixPipedomainNetwork() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void min_post_neighbor() override { post_neighbor(); }
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // what changed since a consumer last looked: a rebuild (new domain arrays and ids) bumps
  // all three numbers, a re-map (same domains, new local atom indices) the mapping, and the
  // vertices where it moved one
  bigint topology_version() const { return topology; }
  bigint mapping_version() const { return mapping; }
  // bumped where a rebuild or re-map changed any local index in side_atom of the owned
  // domains (most re-maps of one rank find every vertex where it was: LAMMPS moves atoms to
  // new indices when it sorts them and when they cross to another rank)
  bigint vertex_version() const { return vertices; }
  bool built() const { return topology > 0; }
  // areas of the owned domains from the current positions; with full also their centroids
  // and perimeters
  void geometry(bool full);
  // for benchmarks: a full rebuild now, of an unchanged pipe set (collective); what a rebuild
  // adds to the re-neighbouring step, which computes the pipe signature either way. With
  // planarity_in_full, the planarity test is not carried over from the last build.
  void rebuild_now(bool planarity_in_full = false)
  {
    if (planarity_in_full) build_buffers.planarity_cache.forget();
    rebuild();
  }
  // the fix with this ID (a RebuildWatcher) is told before every rebuild; kept by ID, so the
  // fix and the network may be deleted in either order
  void watch_rebuilds(const std::string &fix_id);

  // ---- the network on this rank ----
  using Void = pipedomain::VoidFace;
  int num_domains() const { return static_cast<int>(dom_id.size()); }
  int max_pipes() const { return maxslot; }
  std::vector<std::int64_t> dom_id;
  std::vector<double> dom_area, dom_cx, dom_cy, dom_perimeter;
  std::vector<int> dom_first;         // CSR offsets into the per-side arrays
  std::vector<std::int64_t> side_tag; // vertex tag (origin of the side's pipe)
  // its local index (the image closest along the cycle); after the last side (split sides
  // included), the other end of each split side's pipe (split_end)
  std::vector<int> side_atom;
  std::vector<std::int64_t> side_other; // id of the face across the pipe
  std::vector<char> side_void;          // 1 if that face is a void
  std::vector<int> side_type;           // pipe material: bond type (original type of a broken
                                        // or turned-off bond), CONTACT_PIPE for a contact
  std::vector<int> side_split;          // the split domain across (index into splits), or -1
  std::vector<Void> voids;              // all voids, the same on every rank
  // void corners of this rank (the void half-edge prev -> corner leaves an owned atom):
  // a corner particle between two void pipes, where a void pressure pushes it (Eq. 1)
  int num_corners() const { return static_cast<int>(corner_void.size()); }
  std::vector<std::int64_t> corner_tag; // 3 per corner: prev, corner, next
  std::vector<int> corner_atom;         // 3 per corner, local indices
  std::vector<int> corner_void;         // index into voids

  // ---- split domains: domains no rank holds whole (a crack's merged pores, larger than the
  // ghost shell; doc/pipedomain_network.md). The same list on every rank, with the cycle at
  // the last rebuild; their geometry, summed over the ranks by geometry(), likewise. This
  // rank has the sides of split s that leave its atoms: split_first[s] .. split_first[s+1]-1
  // of the side arrays (after the owned domains' sides, from dom_first[num_domains()]); the
  // other end of side k's pipe is side_atom[split_end(k)]. Every side of a split domain is
  // on one rank only.
  int num_splits() const { return static_cast<int>(splits.size()); }
  std::vector<Void> splits;
  std::vector<int> split_first;
  int num_sides() const { return split_first.empty() ? 0 : split_first.back(); }
  int split_end(int k) const { return k + num_sides() - split_first.front(); }
  std::vector<double> split_area, split_cx, split_cy, split_perimeter;
  // split corners: like the void corners (3 atoms each), and the split they belong to
  int num_split_corners() const { return static_cast<int>(split_corner_split.size()); }
  std::vector<std::int64_t> split_corner_tag;
  std::vector<int> split_corner_atom;
  std::vector<int> split_corner_split;
  // what an error says of them: the largest one, and the ghost cutoff that holds all whole
  std::string largest_split(const std::vector<Void> &list) const;
  double cutoff_for_splits(const std::vector<Void> &list) const;
  double global[NOUTPUT];

 private:
  template <bool FULL> void shoelace();
  void split_geometry(bool full);
  void no_periodic_splits(const pipedomain::RankNetwork &rn) const;
  static double span_of(const Void &sp);
  bool remap_corners(const std::vector<std::int64_t> &tags, std::vector<int> &atoms) const;
  bool remap_split_sides();
  std::vector<double> split_ref; // per split side: its atom's position at the last re-map
  enum CommMode { COMM_STORED, COMM_DEGREE, COMM_RECORDS };
  std::string compute_id; // the compute users name in their input (and in our errors)
  pipedomain::VoidRule rule;
  int maxslot;      // pipes per atom
  double maxlength; // a bond longer than maxlength * (R1 + R2) is no pipe
  int contacts;     // never-bonded touching pairs are pipes too
  double contact_tol;
  class FixPipedomainPolygonState *state;
  std::string state_id;

  bigint topology, mapping, vertices; // versions (see topology_version() and the others)
  std::vector<double> dom_ref;        // first vertex of each domain at the last re-map (x, y)
  std::uint64_t signature;            // of the pipe set at the last rebuild (setup_post_neighbor)
  double edge_max;                    // longest pipe at the last rebuild
  double cutmin_all;                  // smallest ghost cutoff over the ranks at the last rebuild

  pipedomain::NetworkBuildBuffers build_buffers; // kept from one rebuild to the next
  std::vector<std::string> watchers;             // fix IDs told before a rebuild
  void tell_watchers();

  int comm_mode;
  int nmax_lists;
  double **stored; // [nmax][1 + 2 maxslot]: count, then (tag, type) pairs
  // per atom (owned, then ghost): how many partners its owner found (forward-communicated)
  std::vector<double> degree;
  // the bond edges' ends grouped by vertex, each with the partner's tag; kept between rebuilds
  std::vector<int> end_first, end_fill;
  std::vector<std::int64_t> end_tag;
  // the face records at a rebuild: the owners' old ones copied (CSR by atom), and per owned
  // atom its list among the new ones
  std::vector<pipedomain::FaceRecord> record_copy;
  std::vector<int> record_copy_first, record_list_of;

  // ---- the rebuild (fix_pipedomain_network_build.cpp): the glue around the core pipeline ----
  // the group's atoms this rank holds, owned or ghost, as the pipeline's graph
  struct LocalGraph {
    std::vector<int> vertices, vertex_of; // vertex -> atom, atom -> vertex (-1: none)
    pipedomain::RankGraph graph;
    std::vector<double> length; // per edge of the graph
    double longest = 0.0;       // of them
  };
  class AtomFaceRecords;
  void rebuild();
  LocalGraph collect_edges();
  void bond_edges(LocalGraph &lg);
  void partners_and_completeness(LocalGraph &lg);
  bool reduce_limits(const LocalGraph &lg, bool bonds_here);
  bool has_neighbour(int d, int side) const;
  void mark_incomplete_near_shell(LocalGraph &g);
  void rank_edges(LocalGraph &g);
  void take(pipedomain::RankNetwork &&rn, const LocalGraph &g);

  void remap();
  std::uint64_t pipe_signature();
  void grow_lists();
  bigint fill_stored_lists(); // the number of pipes stored on owned atoms
  bool include_bond(int i, int j) const;
  int partner_image(int i, tagint partner) const;
  int material_type(int i, int m) const;
  void too_many_pipes(int i) const; // the error: atom i has more than maxpipes
  bool within_reach(int i, int j) const;
  std::vector<std::pair<int, int>> local_contacts(const std::vector<int> &vertices) const;
};

// The two tests every bond passes at a rebuild (twice: the stored lists and the graph),
// inline for that reason.

// The image of the atom with this tag nearest to atom i, -1 if none is here: LAMMPS's
// closest_image, whose loop over the images is skipped where there is one only (most atoms)
inline int FixPipedomainNetwork::partner_image(int i, tagint partner) const
{
  const int j = atom->map(partner);
  return j < 0 || atom->sametag[j] < 0 ? j : domain->closest_image(i, j);
}

inline bool FixPipedomainNetwork::include_bond(int i, int j) const
{
  const double dx = atom->x[j][0] - atom->x[i][0], dy = atom->x[j][1] - atom->x[i][1];
  const double reach = maxlength * (atom->radius[i] + atom->radius[j]);
  return dx * dx + dy * dy <= reach * reach;
}

} // namespace LAMMPS_NS

#endif
#endif
