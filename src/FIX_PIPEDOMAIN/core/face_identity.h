/* FIX_PIPEDOMAIN core: the identity of a face from the global ids of its vertex cycle.

   The anchor of a face is its half-edge with the smallest (tag of origin, tag of target);
   a directed half-edge bounds exactly one face, so (anchor origin, anchor target) names the
   face wherever it is traced, and the hash of the cycle read from the anchor tells whether
   a face with that name is still the same polygon. */

#ifndef PIPEDOMAIN_FACE_IDENTITY_H
#define PIPEDOMAIN_FACE_IDENTITY_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pipedomain {

struct FaceKey {
  int start = 0;           // index in the cycle of the anchor half-edge
  std::int64_t origin = 0; // tag of the anchor's origin (the face's smallest tag)
  std::int64_t target = 0; // tag of the anchor's target
  std::uint64_t hash = 0;  // of the whole cycle, read from the anchor
};

// tags[k] is the origin of half-edge k of a cycle of n half-edges (target: tags[k+1 mod n]).
FaceKey face_key(int n, const std::int64_t *tags);

// A face an atom anchored before: the target after the anchor, the cycle hash, its id.
struct FaceRecord {
  std::int64_t target;
  std::uint64_t hash;
  std::int64_t id;
};

// Ids of the faces anchored at one atom (tag anchor), given as (target, hash) pairs.
// - A face keeps the id of the old record with the same target and hash.
// - A new face gets anchor * slots + s. Here s is the rank of its target among the
//   anchor's partners (sorted tags), or the next free slot. So a fresh build gives the same
//   ids on any number of ranks.
// Needs faces.size() <= slots (an atom anchors at most one face per pipe). The partners are
// npartners sorted tags; ids gets one id per face (a buffer the caller reuses: a rebuild
// calls this once per anchor).
void assign_face_ids(std::int64_t anchor, int slots, const std::vector<FaceRecord> &old,
                     const std::vector<FaceRecord> &faces, const std::int64_t *sorted_partners,
                     std::size_t npartners, std::vector<std::int64_t> &ids);

// Order-independent signature of a set of undirected pairs: sum of a mixed hash of each
// pair, modulo 2^64, so partial sums from MPI ranks add up to the same value in any order.
std::uint64_t pair_signature(std::int64_t a, std::int64_t b);

} // namespace pipedomain

#endif
