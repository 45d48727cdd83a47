#include "domain_anchoring.h"

namespace pipedomain {

int spread_anchoring(int n, const int *first, const int *other_local, std::vector<char> &anchored)
{
  std::vector<int> stack;
  for (int d = 0; d < n; ++d)
    if (anchored[d]) stack.push_back(d);
  int added = 0;
  while (!stack.empty()) {
    const int d = stack.back();
    stack.pop_back();
    for (int k = first[d]; k < first[d + 1]; ++k) {
      const int o = other_local[k];
      if (o < 0 || anchored[o]) continue;
      anchored[o] = 1;
      ++added;
      stack.push_back(o);
    }
  }
  return added;
}

} // namespace pipedomain
