#include "face_identity.h"

#include <algorithm>
#include <utility>

namespace pipedomain {

namespace {
  std::uint64_t mix(std::uint64_t z)
  {
    // splitmix64 finaliser: every input bit reaches every output bit
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
} // namespace

FaceKey face_key(int n, const std::int64_t *tags)
{
  FaceKey key;
  if (n <= 0) return key;
  key.origin = tags[0];
  key.target = tags[1 % n];
  for (int k = 1; k < n; ++k) {
    const std::int64_t o = tags[k], t = tags[(k + 1) % n];
    if (o < key.origin || (o == key.origin && t < key.target)) {
      key.start = k;
      key.origin = o;
      key.target = t;
    }
  }
  std::uint64_t h = mix(static_cast<std::uint64_t>(n));
  for (int k = 0; k < n; ++k) h = mix(h ^ static_cast<std::uint64_t>(tags[(key.start + k) % n]));
  key.hash = h;
  return key;
}

void assign_face_ids(std::int64_t anchor, int slots, const std::vector<FaceRecord> &old,
                     const std::vector<FaceRecord> &faces, const std::int64_t *sorted_partners,
                     std::size_t npartners, std::vector<std::int64_t> &ids)
{
  ids.assign(faces.size(), -1);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (const auto &r : old)
      if (r.id >= 0 && r.target == faces[f].target && r.hash == faces[f].hash) {
        ids[f] = r.id;
        break;
      }
  // a slot is taken when an id given so far (kept, or fresh) ends in it; an atom anchors a
  // handful of faces, so the scan is shorter than a table of slots would be to clear
  auto taken = [&](int s) {
    for (std::int64_t id : ids)
      if (id >= 0 && id % slots == s) return true;
    return false;
  };
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (ids[f] >= 0) continue;
    const auto pos =
        std::lower_bound(sorted_partners, sorted_partners + npartners, faces[f].target);
    int s = static_cast<int>(pos - sorted_partners) % slots;
    while (taken(s)) s = (s + 1) % slots;
    ids[f] = anchor * slots + s;
  }
}

std::uint64_t pair_signature(std::int64_t a, std::int64_t b)
{
  if (a > b) std::swap(a, b);
  return mix(mix(static_cast<std::uint64_t>(a)) ^ static_cast<std::uint64_t>(b));
}

} // namespace pipedomain
