#pragma once
// Small helpers shared by the DEM effects: Vec3 arrays to and from the flat arrays of checkpoints,
// and appending rows to a snapshot dataset that another effect may have started (the contact
// list gathers grain-grain and grain-wall contacts).
#include <cstdint>
#include <string>
#include <vector>

#include "common/Vec3.hpp"
#include "sim/Archive.hpp"

namespace bedshear {

inline std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& a : v) out.insert(out.end(), {a.x, a.y, a.z});
  return out;
}

inline std::vector<Vec3> unflatten(const std::vector<double>& f) {
  std::vector<Vec3> v(f.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return v;
}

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
