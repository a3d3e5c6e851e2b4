#pragma once
// Small helpers shared by the DEM effects: appending rows to a snapshot dataset that another effect
// may have started (the contact list gathers grain-grain and grain-wall contacts). Vec3 arrays to
// and from the flat arrays of checkpoints: common/Flatten.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "common/Flatten.hpp"
#include "common/Vec3.hpp"
#include "sim/Archive.hpp"

namespace bedshear {

template <class T>
std::vector<std::int64_t> to_int64(const std::vector<T>& v) {
  return std::vector<std::int64_t>(v.begin(), v.end());
}

// The dataset `name` in `out`, created with `unit`, `doc` and `columns` if absent.
inline Dataset& dataset(std::vector<Dataset>& out, const std::string& name, const std::string& unit,
                        std::size_t columns, const std::string& doc) {
  for (Dataset& d : out)
    if (d.name == name) return d;
  out.push_back({name, unit, {}, {0, columns}, doc});
  return out.back();
}

inline void append_row(Dataset& d, const Vec3& v) {
  d.data.insert(d.data.end(), {v.x, v.y, v.z});
  ++d.shape[0];
}
inline void append_row(Dataset& d, double v) {
  d.data.push_back(v);
  ++d.shape[0];
}

}  // namespace bedshear
