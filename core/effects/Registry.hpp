#pragma once
// Every effect a scene can name, with its schema and how to build it. The list itself is
// builtin_effects() in Registry.cpp: adding an effect is one new file plus one line there.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/Params.hpp"
#include "common/Schema.hpp"
#include "sim/Effect.hpp"

namespace bedshear {

struct EffectEntry {
  SectionSchema schema;
  std::function<std::unique_ptr<Effect>(const Params&, System&)> make;
  // A probe ([probes.NAME]): it only measures, and runs after every effect of the scene.
  bool probe = false;
};

class EffectRegistry {
 public:
  // E provides `static SectionSchema schema()` and a constructor E(const Params&, System&).
  template <class E>
  void add(bool probe = false) {
    entries_.push_back({E::schema(),
                        [](const Params& p, System& s) -> std::unique_ptr<Effect> {
                          return std::make_unique<E>(p, s);
                        },
                        probe});
  }
  template <class P>
  void add_probe() {
    add<P>(true);
  }
  const EffectEntry* find(const std::string& name) const;
  std::vector<std::string> names() const;
  const std::vector<EffectEntry>& entries() const { return entries_; }

 private:
  std::vector<EffectEntry> entries_;
};

EffectRegistry builtin_effects();

}  // namespace bedshear
