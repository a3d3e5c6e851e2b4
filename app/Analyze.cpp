#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "analysis/AnalysisOutput.hpp"
#include "analysis/BedAnalysis.hpp"
#include "app/Commands.hpp"
#include "common/Error.hpp"
#include "effects/Registry.hpp"
#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"
#include "scene/SceneReader.hpp"

namespace bedshear::app {

namespace fs = std::filesystem;

namespace {

// The run's scene: --scene, else the one its checkpoint keeps (every run writes one at its end).
Scene run_scene(const AnalyzeArgs& args, const EffectRegistry& registry) {
  if (!args.scene.empty()) return read_scene(args.scene, registry);
  const std::string cp = (fs::path(args.folder) / "checkpoint.h5").string();
  if (!fs::exists(cp))
    throw InputError(args.folder,
                     "no checkpoint.h5, so the run's scene (liquid, grains) is unknown",
                     "give the scene the run was made with: --scene SCENE.toml");
  std::vector<std::string> text;
  try {
    text = h5::File::open(cp).read_strings("scene");
  } catch (const IoError& e) {
    throw InputError(cp, e.what(), "give the run's scene with --scene SCENE.toml");
  }
  if (text.size() != 1)
    throw InputError(cp, "dataset scene does not hold one text", "give --scene SCENE.toml");
  return parse_scene(text[0], cp + " (its scene)", registry);
}

const EffectConfig* effect(const Scene& s, const std::string& name) {
  for (const auto& e : s.effects)
    if (e.name == name) return &e;
  return nullptr;
}

analysis::RunPhysics physics_of(const Scene& s, const std::string& folder) {
  const EffectConfig* fluid = effect(s, "fluid");
  if (!fluid)
    throw InputError(folder, "the run has no liquid ([effects.fluid] is not in its scene)",
                     "analyze is for a bed sheared by a liquid: run a scene with [effects.fluid] "
                     "and the coupling effects (drag, pressure_gradient, ...)");
  if (!effect(s, "contacts"))
    throw InputError(folder,
                     "the run has no grain contacts ([effects.contacts] is not in its scene)",
                     "analyze needs the contact network: run a scene with [effects.contacts]");
  analysis::RunPhysics p;
  p.fluid_density = fluid->params.real("density");
  p.viscosity = fluid->params.real("viscosity");
  if (const EffectConfig* g = effect(s, "gravity")) p.gravity = norm(g->params.vector3("g"));
  for (const Species& sp : s.species)
    p.species_density.push_back(s.materials[static_cast<std::size_t>(sp.material)].density);
  p.periodic_x = s.domain.periodic[0];
  p.lid = s.domain.lid;
  p.lid_schedule = s.domain.lid_schedule;
  // The lid's measured stress, when the run's time series has it.
  const std::string ts = (fs::path(folder) / "timeseries.h5").string();
  if (fs::exists(ts)) {
    try {
      const h5::File f = h5::File::open(ts);
      if (f.exists("timeseries/wall_force/lid/liquid_x")) {
        p.lid_force_time = f.read_real("timeseries/time", 1);
        p.lid_force_x = f.read_real("timeseries/wall_force/lid/liquid_x", 1);
      }
    } catch (const IoError& e) {
      throw InputError(ts, e.what(), "remove the damaged timeseries.h5 to analyse the snapshots");
    }
    if (p.lid_force_time.size() != p.lid_force_x.size())
      throw InputError(ts, "timeseries/time and wall_force/lid/liquid_x differ in length",
                       "remove the damaged timeseries.h5 to analyse the snapshots");
  }
  return p;
}

// A damaged snapshot is the user's input: exit status 2, naming file and dataset.
Snapshot read_input(const std::string& file) {
  try {
    return read_snapshot(file);
  } catch (const IoError& e) {
    throw InputError(file, e.what(), "remove the damaged snapshot or narrow --from/--to");
  }
}

// The plots: scripts/plot_analysis.py with a python3 that has matplotlib and h5py.
void plot(const std::string& out, bool quiet) {
  const std::string script = fs::path(BEDSHEAR_SCRIPTS_DIR) / "plot_analysis.py";
  std::string python;
  for (const char* p : {"/usr/bin/python3", "python3"}) {
    const std::string probe = fmt::format("{} -c 'import matplotlib, h5py' > /dev/null 2>&1", p);
    if (std::system(probe.c_str()) == 0) {
      python = p;
      break;
    }
  }
  if (python.empty() || !fs::exists(script)) {
    std::cout << fmt::format(
        "no plots: {} (install Debian's python3-matplotlib and python3-h5py, then run "
        "python3 scripts/plot_analysis.py {})\n",
        python.empty() ? "no python3 with matplotlib and h5py found" : script + " is missing", out);
    return;
  }
  const std::string cmd =
      fmt::format("{} '{}' '{}'{}", python, script, out, quiet ? " > /dev/null" : "");
  if (std::system(cmd.c_str()) != 0)
    std::cout << "plots: " << script << " failed (the analysis files are written)\n";
}

}  // namespace

int analyze(const AnalyzeArgs& args) {
  if (!fs::is_directory(args.folder))
    throw InputError(args.folder, fs::exists(args.folder) ? "not a folder" : "no such folder",
                     "give a run's output folder (the [output] folder of its scene)");
  const std::vector<std::string> files = list_snapshots(args.folder);
  if (files.empty())
    throw InputError(args.folder, "no snapshots in this folder (snapshots/NNNNNN.h5)",
                     "give the output folder of a run that wrote snapshots");
  analysis::validate(args.options);
  const EffectRegistry registry = builtin_effects();
  const Scene scene = run_scene(args, registry);
  const analysis::RunPhysics physics = physics_of(scene, args.folder);

  std::vector<std::string> window;
  double t_first = 0, t_last = 0;
  for (std::size_t k = 0; k < files.size(); ++k) {
    double t = 0;
    try {
      t = read_snapshot_time(files[k]);
    } catch (const IoError& e) {
      throw InputError(files[k], e.what(), "remove the damaged snapshot");
    }
    if (k == 0) t_first = t;
    t_last = t;
    if (t >= args.options.from && t <= args.options.to) window.push_back(files[k]);
  }
  if (window.empty())
    throw InputError("--from/--to",
                     fmt::format("no snapshot in [{:g}, {:g}] s; the run's {} snapshots span "
                                 "{:g} to {:g} s",
                                 args.options.from, args.options.to, files.size(), t_first, t_last),
                     "choose a window inside the run's times");

  const bool terminal = isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  auto progress = [&](std::size_t done, std::size_t count) {
    if (args.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (!terminal && done < count && now - last < std::chrono::seconds(2)) return;
    last = now;
    const double s = std::chrono::duration<double>(now - start).count();
    std::cerr << fmt::format("{}analyze: snapshot {} of {}, {:.1f} s, {:.0f} s left{}",
                             terminal ? "\r" : "", done, count, s,
                             s / static_cast<double>(done) * static_cast<double>(count - done),
                             terminal && done < count ? "" : "\n");
  };
  const analysis::BedAnalysis a = analysis::analyze_bed(
      window.size(), [&](std::size_t k) { return read_input(window[k]); }, physics, args.options,
      progress);
  const std::string out =
      args.out.empty() ? (fs::path(args.folder) / "analysis").string() : args.out;
  for (const auto& f : analysis::write_analysis(a, args.options, out, args.folder))
    std::cout << "wrote " << f << "\n";
  for (const auto& n : a.notes) std::cout << "note: " << n << "\n";
  std::cout.flush();  // before the plot script writes to the same stream
  if (args.plots) plot(out, args.quiet);
  return 0;
}

}  // namespace bedshear::app
