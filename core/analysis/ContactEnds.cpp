#include "analysis/ContactEnds.hpp"

#include <unordered_map>

namespace bedshear::analysis {

ContactEnds contact_ends(const Snapshot& s) {
  const auto& id = s.grains.id;
  const std::size_t n = id.size();
  // Runs number their grains 0 .. N-1 in row order; other files go through a map.
  bool dense = true;
  for (std::size_t r = 0; r < n && dense; ++r) dense = id[r] == static_cast<std::int64_t>(r);
  std::unordered_map<std::int64_t, int> rows;
  if (!dense)
    for (std::size_t r = 0; r < n; ++r) rows.emplace(id[r], static_cast<int>(r));
  auto row = [&](std::int64_t g) { return dense ? static_cast<int>(g) : rows.at(g); };

  ContactEnds e;
  const auto& c = s.contacts;
  e.row_i.resize(c.i.size());
  e.row_j.resize(c.i.size());
  e.per_grain.assign(n, 0);
  for (std::size_t k = 0; k < c.i.size(); ++k) {
    e.row_i[k] = row(c.i[k]);
    e.row_j[k] = c.j[k] < 0 ? -1 : row(c.j[k]);
    if (e.row_j[k] < 0) continue;
    ++e.per_grain[static_cast<std::size_t>(e.row_i[k])];
    ++e.per_grain[static_cast<std::size_t>(e.row_j[k])];
  }
  return e;
}

}  // namespace bedshear::analysis
