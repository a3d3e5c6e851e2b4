#include "interop/LiggghtsImport.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "common/Error.hpp"
#include "io/Hdf5.hpp"
#include "io/OutputFolder.hpp"
#include "io/SnapshotWriter.hpp"
#include "io/Xdmf.hpp"

namespace bedshear {

namespace fs = std::filesystem;

namespace {

// Every frame of the files, by timestep; a timestep twice is refused.
std::map<long long, DumpFrame> frames_by_step(const std::vector<std::string>& files,
                                              const std::string& what) {
  std::map<long long, DumpFrame> by_step;
  for (const auto& file : files)
    for (DumpFrame& f : read_dump_file(file)) {
      const auto it = by_step.find(f.step);
      if (it != by_step.end())
        throw InputError(fmt::format("{}:{}", f.file, f.line),
                         fmt::format("timestep {} of the {} is also at {}:{}", f.step, what,
                                     it->second.file, it->second.line),
                         "give each frame once (one file per dump, or the files of one run)");
      by_step.emplace(f.step, std::move(f));
    }
  return by_step;
}

void write_frame(const ImportedFrame& fr, const std::string& path) {
  h5::AtomicFile af(path);
  h5::File& f = af.file();
  const Snapshot& s = fr.snapshot;
  write_snapshot_layout(f, s, !s.contacts.i.empty() || !fr.force_contact_grains.empty());
  if (!s.grains.force_contact.empty())
    f.attribute("grains/force_contact", "doc", "F_c = f - m g (dry run)");
  write_force_part(f, "grains/force", fr.force, "LIGGGHTS's f: the total force on the grain");
  write_force_part(f, "grains/force_gravity", fr.force_gravity,
                   "m g (dry run: from the species' density)");
  write_force_part(f, "grains/force_contact_grains", fr.force_contact_grains,
                   "the sum of the grain's pair contacts of the local dump");
  write_force_part(f, "grains/force_contact_walls", fr.force_contact_walls,
                   "F_c less the pair contacts: the walls' (dry run)");
  af.commit();
}

}  // namespace

ImportSettings import_settings(const Scene& scene, const EffectRegistry& registry) {
  ImportSettings s;
  for (const Species& sp : scene.species) {
    s.species.push_back(sp.name);
    s.density.push_back(scene.materials[static_cast<std::size_t>(sp.material)].density);
  }
  s.dt = scene.run.dt;
  s.dry = true;
  for (const auto& e : scene.effects) {
    if (e.name == "gravity") s.gravity = e.params.vector3("g");
    const EffectEntry* entry = registry.find(e.name);
    const bool probe = entry && entry->probe;
    if (!probe && e.name != "gravity" && e.name != "contacts" && e.name != "walls") s.dry = false;
  }
  return s;
}

ImportReport import_liggghts(const ImportRequest& req) {
  if (req.atom_files.empty())
    throw InputError("import", "no atoms dump given", "give the `dump custom` files of the run");
  if (!(req.settings.dt > 0))
    throw InputError("--dt", "the time step is not known (the dumps hold timesteps only)",
                     "give --dt SECONDS, or --scene SCENE.toml with its [run] dt");
  if (req.settings.dry && req.settings.density.size() != req.settings.species.size())
    throw Error("import: one density per species is needed for a dry run");
  const auto atoms = frames_by_step(req.atom_files, "atoms dumps");
  const auto contacts = frames_by_step(req.contact_files, "contact dumps");
  if (!req.contact_files.empty()) {
    for (const auto& [step, f] : contacts)
      if (!atoms.count(step))
        throw InputError(fmt::format("{}:{}", f.file, f.line),
                         fmt::format("the contacts of timestep {} have no atoms frame (the atoms "
                                     "dumps hold timesteps {} to {})",
                                     step, atoms.begin()->first, atoms.rbegin()->first),
                         "dump atoms and contacts at the same steps (one `every` for both)");
    for (const auto& [step, f] : atoms)
      if (!contacts.count(step))
        throw InputError(fmt::format("{}:{}", f.file, f.line),
                         fmt::format("the atoms of timestep {} have no contacts frame", step),
                         "dump atoms and contacts at the same steps, or import without contacts");
  }
  // Read and check every frame before anything is written.
  std::vector<ImportedFrame> frames;
  ImportReport report;
  for (const auto& [step, f] : atoms) {
    const auto c = contacts.find(step);
    frames.push_back(import_frame(f, c == contacts.end() ? nullptr : &c->second, req.settings));
    for (const auto& n : frames.back().notes)
      if (std::find(report.notes.begin(), report.notes.end(), n) == report.notes.end())
        report.notes.push_back(n);
  }
  const OutputFolder folder(req.folder, "--out",
                            req.overwrite ? FolderUse::overwrite : FolderUse::fresh);
  std::vector<XdmfSnapshot> index;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string path =
        (fs::path(req.folder) / "snapshots" / fmt::format("{:06d}.h5", k)).string();
    write_frame(frames[k], path);
    index.push_back(
        {frames[k].snapshot.time, static_cast<int>(k), frames[k].snapshot.grains.id.size()});
  }
  write_xdmf_file((fs::path(req.folder) / "run.xmf").string(), index, nullptr);
  report.snapshots = frames.size();
  report.grains = frames.front().snapshot.grains.id.size();
  report.contacts = frames.front().snapshot.contacts.i.size();
  report.first_time = frames.front().snapshot.time;
  report.last_time = frames.back().snapshot.time;
  return report;
}

}  // namespace bedshear
