#include "io/CheckpointManifest.hpp"

#include <fmt/format.h>

#include <charconv>
#include <map>
#include <string>
#include <vector>

#include "common/Error.hpp"

namespace bedshear {

namespace {
constexpr const char* kManifest = "manifest";
}  // namespace

void write_manifest(h5::File& f) {
  std::vector<std::string> manifest;
  for (const auto& [name, n] : f.datasets()) manifest.push_back(fmt::format("{} {}", name, n));
  f.write_strings(kManifest, manifest);
}

void check_manifest(const h5::File& f) {
  if (!f.exists(kManifest)) return;
  std::map<std::string, std::size_t> listed;
  for (const std::string& entry : f.read_strings(kManifest)) {
    const std::size_t space = entry.rfind(' ');
    std::size_t n = 0;
    const char* end = entry.data() + entry.size();
    if (space == std::string::npos || std::from_chars(entry.data() + space + 1, end, n).ptr != end)
      throw IoError(
          fmt::format("its manifest entry '{}' is not a dataset name and a length", entry));
    listed[entry.substr(0, space)] = n;
  }
  std::map<std::string, std::size_t> held;
  for (const auto& [name, n] : f.datasets())
    if (name != kManifest) held[name] = n;
  for (const auto& [name, n] : listed) {
    const auto it = held.find(name);
    if (it == held.end())
      throw IoError(fmt::format("dataset {} is missing (its manifest lists it)", name));
    if (it->second != n)
      throw IoError(
          fmt::format("dataset {} holds {} values, its manifest {}", name, it->second, n));
  }
  for (const auto& [name, n] : held)
    if (!listed.contains(name))
      throw IoError(fmt::format("dataset {} is not in its manifest", name));
}

}  // namespace bedshear
