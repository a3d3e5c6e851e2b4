// `bedshear export-liggghts`: a LIGGGHTS deck of a DEM-only scene (library: core/interop).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "app/Commands.hpp"
#include "effects/Registry.hpp"
#include "interop/LiggghtsDeck.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::app {

int export_liggghts(const ExportArgs& args) {
  const EffectRegistry registry = builtin_effects();
  const Scene scene = read_scene(args.scene, registry);
  const LiggghtsDeck d = bedshear::export_liggghts(scene, registry, args.out);
  const std::filesystem::path dir(args.out);
  std::cout << fmt::format(
      "wrote {} and {} ({} grains, {} steps, dumps every {} steps)\n"
      "run:    cd {} && liggghts -in {}\n"
      "import: bedshear import {}/atoms_*.dump --contacts {}/contacts_*.dump --scene {} --out "
      "RUN_FOLDER\n",
      (dir / d.deck).string(), (dir / d.data).string(), d.grains, d.steps, d.dump_every, args.out,
      d.deck, args.out, args.out, args.scene);
  return 0;
}

}  // namespace bedshear::app
