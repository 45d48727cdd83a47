/* FIX_PIPEDOMAIN core: a stable counting sort, the grouping the network build does again and
   again (edges by vertex, half-edges by origin, faces by anchor, bonds by atom). */

#ifndef PIPEDOMAIN_GROUP_BY_KEY_H
#define PIPEDOMAIN_GROUP_BY_KEY_H

#include <vector>

namespace pipedomain {

// Items grouped by a key in 0 .. nkeys - 1, each group in the order the items come: group k is
// out[first[k]] .. out[first[k + 1] - 1]. for_each(emit) calls emit(key, item) for every item,
// the same way both times it is called (once to count, once to place). fill is scratch. The
// vectors are the caller's, so that a rebuild can keep them from one build to the next.
template <class Item, class ForEach>
void group_by_key(int nkeys, ForEach &&for_each, std::vector<int> &first, std::vector<int> &fill,
                  std::vector<Item> &out)
{
  first.assign(nkeys + 1, 0);
  for_each([&](int key, const Item &) {
    ++first[key + 1];
  });
  for (int k = 0; k < nkeys; ++k) first[k + 1] += first[k];
  out.resize(first[nkeys]);
  fill.assign(first.begin(), first.end() - 1);
  for_each([&](int key, const Item &item) {
    out[fill[key]++] = item;
  });
}

} // namespace pipedomain

#endif
