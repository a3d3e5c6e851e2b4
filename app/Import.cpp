// `bedshear import`: LIGGGHTS dumps into a run folder (library: core/interop).
#include <fmt/format.h>

#include <iostream>
#include <sstream>

#include "app/Commands.hpp"
#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "interop/LiggghtsImport.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::app {

namespace {

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string w; std::getline(in, w, by);)
    if (!w.empty()) out.push_back(w);
  return out;
}

}  // namespace

int import_dumps(const ImportArgs& args) {
  ImportRequest req;
  req.atom_files = args.atoms;
  req.contact_files = args.contacts;
  req.folder = args.out;
  req.overwrite = args.overwrite;
  ImportSettings& s = req.settings;
  if (!args.contact_keywords.empty()) s.contact_keywords = split(args.contact_keywords, ' ');
  s.dt = args.dt.value_or(0.0);
  if (!args.scene.empty()) {
    const EffectRegistry registry = builtin_effects();
    const std::vector<std::string> keywords = s.contact_keywords;
    s = import_settings(read_scene(args.scene, registry), registry);
    s.contact_keywords = keywords;
    if (args.dt) s.dt = *args.dt;
  }
  if (!args.species.empty()) {
    if (!args.scene.empty())
      throw InputError("--species", "given with --scene, which names the species",
                       "give one of --species and --scene");
    s.species = split(args.species, ',');
  }
  if (s.species.empty())
    throw InputError("--species", "the species of the atom types are not named",
                     "give --species NAME,NAME,... (atom type 1 first) or --scene SCENE.toml");
  const ImportReport r = import_liggghts(req);
  std::cout << fmt::format(
      "imported {} snapshots ({:g} to {:g} s) into {}: {} grains, {} grain-grain contacts in the "
      "first\n",
      r.snapshots, r.first_time, r.last_time, args.out, r.grains, r.contacts);
  for (const auto& n : r.notes) std::cout << "note: " << n << "\n";
  if (!s.dry)
    std::cout << "note: not a dry scene (or no --scene): grains/force_contact and force_gravity "
                 "are not written\n";
  return 0;
}

}  // namespace bedshear::app
