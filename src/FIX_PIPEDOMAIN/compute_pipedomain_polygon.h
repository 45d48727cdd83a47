/* -*- c++ -*- ----------------------------------------------------------
   FIX_PIPEDOMAIN: compute pipedomain/polygon

   The pipe-domain network of the bond graph of a group: domains (pore polygons through
   particle centres), voids (cavities, the outer boundary, faces around the periodic box)
   and the pipes between them. Each rank keeps the domains anchored on its atoms, as flat
   arrays a flow update or a sparse solver can use directly:

     domain d:  id, area, centroid, perimeter; vertices first[d] .. first[d+1]-1
     side k:    the pipe from vertex k to vertex k+1 of its domain: the face on its other
                side (a domain id, or a void id with void flag set), pipe type

   The topology is rebuilt only when the set of pipes changes (checked on re-neighbouring
   steps with one global sum); otherwise vertices are re-mapped by tag and the geometry
   follows the particles. See doc/compute_pipedomain_polygon.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(pipedomain/polygon,ComputePipedomainPolygon);
// clang-format on
#else

#ifndef LMP_COMPUTE_PIPEDOMAIN_POLYGON_H
#define LMP_COMPUTE_PIPEDOMAIN_POLYGON_H

#include "compute.h"

#include "face_classification.h"

#include <cstdint>
#include <vector>

namespace LAMMPS_NS {

class ComputePipedomainPolygon : public Compute {
 public:
  static constexpr int CONTACT_PIPE = -1;    // side_type of a never-bonded contact pipe
  enum Output { DOMAINS, VOIDS, PIPES, BOUNDARY_PIPES, DROPPED, DOMAIN_AREA, CAVITY_AREA,
                OUTER_AREA, REBUILDS, LARGEST_DOMAIN, SMALLEST_VOID, INNER_EDGES, NOUTPUT };

  ComputePipedomainPolygon(class LAMMPS *, int, char **);
  ~ComputePipedomainPolygon() override;
  void init() override;
  void compute_vector() override;
  void compute_local() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // Bring the network up to date (every consumer calls this first): rebuild if the pipes
  // changed, re-map after re-neighbouring, recompute the areas of the owned domains, and
  // with full also their centroids and perimeters.
  void sync_network(bool full = false);
  // ask for a rebuild at the next update (a flow model that opened a pipe)
  void request_rebuild() { rebuild_requested = true; }

  // ---- the network on this rank (valid after update()) ----
  struct Void {
    std::int64_t id;
    int face_class;
    bool wraps;                  // goes around a periodic box: area and centroid undefined
    double area, cx, cy, perimeter;
    std::vector<double> x, y;    // vertex cycle (positions at the last rebuild)
  };
  int num_domains() const { return static_cast<int>(dom_id.size()); }
  int max_pipes() const { return maxslot; }
  std::vector<std::int64_t> dom_id;
  std::vector<double> dom_area, dom_cx, dom_cy, dom_perimeter;
  std::vector<int> dom_first;              // CSR offsets into the per-side arrays
  std::vector<std::int64_t> side_tag;      // vertex tag (origin of the side's pipe)
  std::vector<int> side_atom;              // its local index (the image closest along the cycle)
  std::vector<std::int64_t> side_other;    // id of the face across the pipe
  std::vector<char> side_void;             // 1 if that face is a void
  std::vector<int> side_type;              // pipe material: bond type (original type of a broken
                                           // or turned-off bond), CONTACT_PIPE for a contact
  std::vector<Void> voids;                 // all voids, the same on every rank
  // void corners of this rank (the void half-edge prev -> corner leaves an owned atom):
  // a corner particle between two void pipes, where a void pressure pushes it (Eq. 1)
  int num_corners() const { return static_cast<int>(corner_void.size()); }
  std::vector<std::int64_t> corner_tag;    // 3 per corner: prev, corner, next
  std::vector<int> corner_atom;            // 3 per corner, local indices
  std::vector<int> corner_void;            // index into voids
  double global[NOUTPUT];

 private:
  enum CommMode { COMM_STORED, COMM_FULL, COMM_RECORDS };
  pipedomain::VoidRule rule;
  int maxslot;               // pipes per atom
  double maxlength;          // a bond longer than maxlength * (R1 + R2) is no pipe
  int contacts;              // never-bonded touching pairs are pipes too
  double contact_tol;
  class FixPipedomainPolygonState *state;
  char *state_id;

  bool built, rebuild_requested;
  std::vector<double> dom_ref;    // first vertex of each domain at the last re-map (x, y)
  bigint last_neigh;         // neighbor->ncalls at the last re-map (-1: check at next use)
  std::uint64_t signature;   // of the pipe set at the last rebuild
  double edge_max;           // longest pipe at the last rebuild

  int comm_mode;
  int nmax_lists;
  double **stored, **full;   // [nmax][1 + 2 maxslot]: count, then (tag, type) pairs

  int nrows_local;
  double **local_rows;
  int maxrows_local;

  void rebuild();
  void remap();
  void geometry(bool full);
  std::uint64_t pipe_signature();
  void grow_lists();
  void fill_stored_lists();
  void fill_full_lists();
  bool include_bond(int i, int j) const;
  int material_type(int i, int m) const;
  bool within_reach(int i, int j) const;
  std::vector<std::pair<int, int>> local_contacts(const std::vector<int> &vertices) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
