/* FIX_PIPEDOMAIN core: the build of the pipe-domain network, one code path for a whole graph
   in memory and for one MPI rank's part of it.

   A rank sees its own vertices (seeds) and a shell of ghost vertices around them. The build
   is a pipeline of phases over that graph:

     planar faces  crossing pipes dropped (planar_graph.h), faces traced from the seeds
                   (face_tracing.h), the closed ones classified (face_classification.h)
     voids         faces no rank closes alone, and the closed non-domains, stitched from
                   every rank's open half-edges (face_stitching.h): the same voids everywhere;
                   a stitched face that classifies as a domain is a split domain (below)
     ids           stable ids from the anchors' records of the last build (face_identity.h)
     arrays        the domains anchored on seeds as flat arrays, CSR over their sides, with
                   the face across each side; the void corners; the global counts

   Everything that crosses ranks goes through two interfaces: RankExchange (collectives) and
   FaceRecordStore (the per-vertex records of the last build, visible on the ranks that hold
   the vertex). The serial build (domain_network.h) runs the same pipeline with a graph whose
   vertices are all seeds and complete, SerialExchange and MemoryFaceRecords. */

#ifndef PIPEDOMAIN_NETWORK_BUILD_H
#define PIPEDOMAIN_NETWORK_BUILD_H

#include "face_classification.h"
#include "face_identity.h"
#include "face_stitching.h"
#include "face_tracing.h"
#include "planar_graph.h"
#include "planarity_cache.h"
#include "polygon_geometry.h"

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace pipedomain {

constexpr int CONTACT_PIPE = -1; // edge type of a never-bonded contact pipe

// One rank's graph: its seeds (owned vertices) and ghosts, and the pipes among them.
struct RankGraph {
  std::vector<std::int64_t> tag; // per vertex: global id (images of one vertex share it)
  std::vector<double> x, y;
  std::vector<char> complete; // every edge near the vertex is here
  std::vector<char> seed;     // owned here: faces are traced and anchored from seeds only
  std::vector<GraphEdge> edges;
  std::vector<int> edge_type; // bond type, or CONTACT_PIPE
  std::vector<EdgeRank> rank; // which of two crossing edges stays
  // per seed: the sorted tags of all its bond partners (CSR), so that fresh ids do not
  // depend on which pipes a rank sees
  std::vector<int> partner_first;
  std::vector<std::int64_t> partners;
  int num_vertices() const { return static_cast<int>(tag.size()); }
};

// What error messages say about the ghost shell (a serial graph has none: cutoff infinite)
struct ShellLimits {
  double cutoff = 0.0, skin = 0.0, edge_max = 0.0;
};

// A build that cannot finish. all_ranks: every rank found it (a collective error).
struct NetworkBuildError : std::runtime_error {
  NetworkBuildError(const std::string &what, bool all) : std::runtime_error(what), all_ranks(all) {}
  bool all_ranks;
};

// The collectives of the build; every rank calls each in the same order.
class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual void sum(double *v, int n) = 0;
  virtual void max(std::int64_t *v, int n) = 0;
  // every rank's records, in rank order
  virtual std::vector<OpenHalfEdge> gather(const std::vector<OpenHalfEdge> &mine) = 0;
};

class SerialExchange : public RankExchange {
 public:
  void sum(double *, int) override {}
  void max(std::int64_t *, int) override {}
  std::vector<OpenHalfEdge> gather(const std::vector<OpenHalfEdge> &mine) override { return mine; }
};

// A face anchored at a vertex, as remembered until the next build.
struct AnchoredFace {
  std::int64_t target; // tag of the anchor half-edge's target
  std::uint64_t hash;  // of the cycle
  std::int64_t id;
  FaceClass cls;
};

// The faces each seed anchors, flat: the seeds' tags (in vertex order; a seed not named
// anchors none) and, for the n-th, faces[first[n]] .. faces[first[n + 1] - 1].
struct AnchoredFaceLists {
  std::vector<std::int64_t> tag;
  std::vector<int> first{0};
  std::vector<AnchoredFace> faces;
  std::size_t size() const { return tag.size(); }
};

class FaceRecordStore {
 public:
  virtual ~FaceRecordStore() = default;
  // the faces the seed with this tag anchored at the last build, into out (a buffer the
  // caller reuses)
  virtual void previous(std::int64_t tag, std::vector<FaceRecord> &out) = 0;
  // this build's faces of every seed, afterwards visible on every rank that holds the
  // vertex. Collective.
  virtual void replace(const AnchoredFaceLists &faces) = 0;
  // the id of the face anchored at (origin, target) as held here after replace; -1: unknown
  virtual std::int64_t id_of(std::int64_t origin, std::int64_t target) const = 0;
};

// Records by tag in memory: a serial build, or a test.
class MemoryFaceRecords : public FaceRecordStore {
 public:
  void previous(std::int64_t tag, std::vector<FaceRecord> &out) override;
  void replace(const AnchoredFaceLists &faces) override;
  std::int64_t id_of(std::int64_t origin, std::int64_t target) const override;

 private:
  std::unordered_map<std::int64_t, std::vector<AnchoredFace>> by_tag;
};

// A face stitched from every rank's half-edges: a void, or a split domain.
struct VoidFace {
  std::int64_t id;
  int face_class;
  bool wraps; // goes around a periodic box: area and centroid undefined
  double area, cx, cy, perimeter;
  std::vector<double> x, y; // vertex cycle (positions at the build)
};

struct NetworkCounts { // over all ranks; domains include the split ones
  double domains = 0, pipes = 0, boundary_pipes = 0, inner_edges = 0, dropped = 0;
  int largest_domain = 0, smallest_void = 0;
  double cavity_area = 0, outer_area = 0;
  bool planarity_in_full = false; // some rank tested planarity in full (not carried over)
};

struct RankNetwork {
  // the planar graph of this rank and its faces
  PlanarityReport planarity;
  std::vector<int> kept_index; // kept edge -> input edge
  std::vector<GraphEdge> kept; // kept edges
  std::vector<int> kept_type;  // their types
  std::optional<HalfEdgeGraph> graph;
  TracedFaces faces;
  std::vector<char> face_class; // per traced face: its class if closed, 0 if open
  // per traced face, valid if closed; only with NetworkBuildParams::face_geometry
  std::vector<PolygonGeometry> face_geometry;
  // the domains anchored on this rank's seeds, in the order of their anchors
  std::vector<std::int64_t> dom_id;
  std::vector<int> dom_first;           // CSR offsets into the side arrays
  std::vector<int> side_vertex;         // origin vertex of the side's pipe
  std::vector<std::int64_t> side_tag;   // its tag
  std::vector<std::int64_t> side_other; // id of the face across
  std::vector<char> side_void;          // 1 if that face is a void
  std::vector<int> side_type;           // pipe type
  std::vector<int> side_split;          // the split domain across (index into splits), or -1
  std::vector<VoidFace> voids;          // all voids, the same on every rank
  // Split domains: domains no rank holds whole, stitched like the voids (a crack's merged
  // pores, larger than the ghost shell). The same list on every rank. Each rank keeps the
  // sides that leave its seeds, after the owned domains' sides in the side arrays: those of
  // split s are split_first[s] .. split_first[s + 1] - 1, and split_next[j] is the target
  // vertex of the j-th of them (the pipe's other end). Every side of a split domain is on
  // exactly one rank; the flow model sums over the ranks what a domain sums over its sides.
  std::vector<VoidFace> splits;
  std::vector<int> split_first; // size splits + 1, from dom_first.back()
  std::vector<int> split_next;
  // split corners: like the void corners, 3 vertices each, and the split they belong to
  std::vector<int> split_corner_vertex;
  std::vector<int> split_corner_split;
  // void corners: the void half-edge prev -> corner leaves a seed (3 vertices per corner)
  std::vector<int> corner_vertex;
  std::vector<int> corner_void;
  NetworkCounts counts;
  int num_domains() const { return static_cast<int>(dom_id.size()); }
  int num_splits() const { return static_cast<int>(splits.size()); }
};

struct NetworkBuildParams {
  VoidRule rule;
  int slots = 12; // faces one vertex may anchor (the per-atom record slots)
  ShellLimits shell;
  // keep every closed face's area, centroid and perimeter (the serial network shows them);
  // without, a face's class is found from its area and a bound on its perimeter
  bool face_geometry = false;
  // how far the particles may move between builds before the planarity test is done again
  // in full (planarity_cache.h): its clearance is measured up to 2 x this; 0: every build
  // tests in full
  double planarity_margin = 0.0;
};

// The working arrays of a build that a caller rebuilding during a run keeps from one build to
// the next (see PlanarityBuffers: memory reused, not faulted in afresh).
struct NetworkBuildBuffers {
  PlanarityBuffers planarity;
  PlanarityCache planarity_cache; // the last full test's graph and clearance
  std::size_t bytes() const { return planarity.bytes() + planarity_cache.bytes(); }
};

RankNetwork build_rank_network(const RankGraph &g, const NetworkBuildParams &params,
                               RankExchange &exchange, FaceRecordStore &records,
                               NetworkBuildBuffers &buffers);
// the same with buffers of its own (one build)
RankNetwork build_rank_network(const RankGraph &g, const NetworkBuildParams &params,
                               RankExchange &exchange, FaceRecordStore &records);

} // namespace pipedomain

#endif
