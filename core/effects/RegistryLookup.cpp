#include "effects/Registry.hpp"

namespace bedshear {

const EffectEntry* EffectRegistry::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.schema.name == name) return &e;
  return nullptr;
}

std::vector<std::string> EffectRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& e : entries_) n.push_back(e.schema.name);
  return n;
}

}  // namespace bedshear
