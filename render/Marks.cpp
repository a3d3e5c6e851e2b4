#include "render/Marks.hpp"

#include <fmt/format.h>

#include <unordered_map>

#include "common/Error.hpp"

namespace bedshear::render {

std::vector<int> mark_index(const GrainsSnapshot& g, const std::vector<MarkGroup>& marks) {
  std::vector<int> out(g.id.size(), -1);
  if (marks.empty()) return out;
  std::unordered_map<std::int64_t, std::size_t> where;
  for (std::size_t k = 0; k < g.id.size(); ++k) where.emplace(g.id[k], k);
  for (std::size_t m = 0; m < marks.size(); ++m)
    for (std::int64_t id : marks[m].ids) {
      auto it = where.find(id);
      if (it == where.end())
        throw InputError("marked grain " + std::to_string(id),
                         fmt::format("no grain with this id in the snapshot ({} group '{}')",
                                     marks[m].ids.size(), marks[m].label),
                         "mark grains of this run (its analysis' tracked grains, or ids from "
                         "the snapshot's grains/id dataset)");
      if (out[it->second] < 0) out[it->second] = static_cast<int>(m);
    }
  return out;
}

}  // namespace bedshear::render
