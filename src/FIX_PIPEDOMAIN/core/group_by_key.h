/* FIX_PIPEDOMAIN core: a stable counting sort, the grouping the network build does again and
   again (edges by vertex, half-edges by origin, faces by anchor, bonds by atom, corners by
   atom). */

#ifndef PIPEDOMAIN_GROUP_BY_KEY_H
#define PIPEDOMAIN_GROUP_BY_KEY_H

#include <vector>

namespace pipedomain {

// The two passes of the grouping. Items have keys in 0 .. nkeys - 1; for_each(emit) calls
// emit(key, item) for every item, the same way both times it is called. count_groups sets
// first (group k will be positions first[k] .. first[k + 1] - 1) and fill (scratch: the next
// free position of each group); place_groups calls place(position, item) for every item, each
// group's items in the order they come.
template <class ForEach>
void count_groups(int nkeys, ForEach &&for_each, std::vector<int> &first, std::vector<int> &fill)
{
  first.assign(nkeys + 1, 0);
  for_each([&](int key, const auto &) {
    ++first[key + 1];
  });
  for (int k = 0; k < nkeys; ++k) first[k + 1] += first[k];
  fill.assign(first.begin(), first.end() - 1);
}

template <class ForEach, class Place>
void place_groups(ForEach &&for_each, std::vector<int> &fill, Place &&place)
{
  for_each([&](int key, const auto &item) {
    place(fill[key]++, item);
  });
}

// Both passes into one array: group k is out[first[k]] .. out[first[k + 1] - 1]. The vectors
// are the caller's, so that a rebuild can keep them from one build to the next.
template <class Item, class ForEach>
void group_by_key(int nkeys, ForEach &&for_each, std::vector<int> &first, std::vector<int> &fill,
                  std::vector<Item> &out)
{
  count_groups(nkeys, for_each, first, fill);
  out.resize(first[nkeys]);
  place_groups(for_each, fill, [&](int position, const Item &item) {
    out[position] = item;
  });
}

} // namespace pipedomain

#endif
