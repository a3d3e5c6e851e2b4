#include <fmt/format.h>

#include <iostream>

#include "app/Commands.hpp"
#include "common/Error.hpp"
#include "common/Suggest.hpp"
#include "effects/Registry.hpp"

namespace bedshear::app {

namespace {
void print_section(const SectionSchema& s, const std::string& format, const std::string& heading) {
  if (format == "markdown") {
    std::cout << fmt::format("### `{}`\n\n{}\n\n", heading, s.doc);
    if (!s.requires_effects.empty()) {
      std::cout << "Requires:";
      for (const auto& r : s.requires_effects) std::cout << " `" << r << "`";
      std::cout << "\n\n";
    }
    if (s.params.empty()) {
      std::cout << "No parameters.\n\n";
      return;
    }
    std::cout << "| key | type | unit | default | bounds | description |\n"
                 "|---|---|---|---|---|---|\n";
    for (const auto& p : s.params)
      std::cout << fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", p.key, kind_name(p.kind),
                               p.unit.empty() ? "1" : p.unit,
                               p.default_value ? "`" + format_value(*p.default_value) + "`"
                                               : "required",
                               format_bounds(p), p.doc);
    std::cout << "\n";
    return;
  }
  std::cout << fmt::format("[{}]  {}\n", heading, s.doc);
  for (const auto& p : s.params)
    std::cout << fmt::format("  {:<22} {:<13} {:<8} default {:<16} {:<18} {}\n", p.key,
                             kind_name(p.kind), p.unit.empty() ? "1" : p.unit,
                             p.default_value ? format_value(*p.default_value) : "(required)",
                             format_bounds(p), p.doc);
  std::cout << "\n";
}
}  // namespace

int info(const InfoArgs& args) {
  const EffectRegistry reg = builtin_effects();
  if (!args.effect.empty()) {
    const EffectEntry* e = reg.find(args.effect);
    if (!e)
      throw InputError("effect '" + args.effect + "'",
                       "no such effect" + did_you_mean(args.effect, reg.names()),
                       "run 'bedshear info' for the list");
    print_section(e->schema, args.format, "effects." + e->schema.name);
    return 0;
  }
  if (args.format == "markdown") std::cout << "## Effects\n\n";
  for (const auto& e : reg.entries()) print_section(e.schema, args.format, "effects." + e.schema.name);
  return 0;
}

}  // namespace bedshear::app
