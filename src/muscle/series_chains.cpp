#include "muscle/series_chains.hpp"

#include <unordered_map>

namespace myofem::muscle {

std::vector<int> series_chains(const std::vector<std::pair<int, int>>& segments) {
  std::unordered_map<int, std::vector<int>> touching;  // node -> segments that end there
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    touching[segments[s].first].push_back(s);
    touching[segments[s].second].push_back(s);
  }
  std::vector<int> chain(segments.size(), -1);
  int num_chains = 0;
  // from `node`, reached by `from`, follow the chain while the node joins exactly two segments
  auto extend = [&](int from, int node, int id) {
    for (;;) {
      const auto& here = touching.at(node);
      if (here.size() != 2) return;
      const int next = here[0] == from ? here[1] : here[0];
      if (chain[next] >= 0) return;  // a closed loop, back at its start
      chain[next] = id;
      node = segments[next].first == node ? segments[next].second : segments[next].first;
      from = next;
    }
  };
  // chains are numbered by their first segment; sweeping in order
  for (int s = 0; s < static_cast<int>(segments.size()); ++s) {
    if (chain[s] >= 0) continue;
    const int id = num_chains++;
    chain[s] = id;
    extend(s, segments[s].second, id);
    extend(s, segments[s].first, id);
  }
  return chain;
}

}  // namespace myofem::muscle
