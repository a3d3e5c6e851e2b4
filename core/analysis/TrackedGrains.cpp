#include "analysis/TrackedGrains.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace bedshear::analysis {

void TrackedGrains::add(const Snapshot& s, const ContactEnds& ends) {
  const auto& g = s.grains;
  if (times_.empty())
    for (std::size_t i = 0; i < g.id.size(); ++i)
      if (g.species[i] == species_) ids_.push_back(g.id[i]);
  std::unordered_map<std::int64_t, std::size_t> row;
  row.reserve(g.id.size());
  for (std::size_t i = 0; i < g.id.size(); ++i) row.emplace(g.id[i], i);
  times_.push_back(s.time);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::int64_t id : ids_) {
    const auto it = row.find(id);
    z_.push_back(it == row.end() ? nan : g.position[it->second].z);
    n_.push_back(it == row.end() ? nan : ends.per_grain[it->second]);
  }
}

std::vector<std::size_t> TrackedGrains::choose(double z0, double z1, int count) const {
  const std::size_t n = ids_.size(), last = times_.empty() ? 0 : times_.size() - 1;
  std::vector<std::size_t> in;
  for (std::size_t c = 0; c < n && !times_.empty(); ++c)
    if (z_[c] >= z0 && z_[c] < z1 && std::isfinite(z_[last * n + c])) in.push_back(c);
  auto rise = [&](std::size_t c) { return z_[last * n + c] - z_[c]; };
  std::sort(in.begin(), in.end(), [&](std::size_t a, std::size_t b) {
    return rise(a) != rise(b) ? rise(a) > rise(b) : ids_[a] < ids_[b];
  });
  if (in.size() > static_cast<std::size_t>(std::max(0, count)))
    in.resize(static_cast<std::size_t>(count));
  return in;
}

}  // namespace bedshear::analysis
