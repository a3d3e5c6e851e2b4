#pragma once
// `bedshear import`: a LIGGGHTS run's text dumps into a run folder of bedshear's snapshot layout
// (snapshots/NNNNNN.h5 and run.xmf, docs/output.md), which `bedshear analyze` and `render` read.
#include <string>
#include <vector>

#include "effects/Registry.hpp"
#include "interop/LiggghtsFrame.hpp"
#include "scene/Scene.hpp"

namespace bedshear {

struct ImportRequest {
  std::vector<std::string> atom_files;     // `dump custom` files, one or more frames each
  std::vector<std::string> contact_files;  // `dump local` files of compute pair/gran/local
  ImportSettings settings;
  std::string folder;      // the run folder written
  bool overwrite = false;  // replace another run's output in the folder
};

struct ImportReport {
  std::size_t snapshots = 0;
  std::size_t grains = 0;    // of the first frame
  std::size_t contacts = 0;  // of the first frame
  double first_time = 0, last_time = 0;
  std::vector<std::string> notes;  // each different note of the frames, once
};

// What a scene knows that the dumps do not: the species of atom type k + 1 (export-liggghts's
// numbering), dt, and for a dry scene (no effect but gravity, contacts and walls) the densities
// and gravity that split f into m g and the contact forces.
ImportSettings import_settings(const Scene& scene, const EffectRegistry& registry);

// Frames are taken in timestep order over all files; a timestep given twice, a contacts frame
// without its atoms frame (or the other way round, when contacts are given) is an InputError
// naming both files and lines. Nothing is written before every frame has been read and checked.
ImportReport import_liggghts(const ImportRequest& request);

}  // namespace bedshear
