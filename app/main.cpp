// bedshear: run scenes, verify the models, print the parameter reference.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <iostream>
#include <limits>

#include "app/Commands.hpp"
#include "common/Error.hpp"
#include "render/RenderOptions.hpp"

int main(int argc, char** argv) {
  using namespace bedshear;
  CLI::App cli{"bedshear: CFD-DEM of granular beds sheared by a viscous liquid"};
  cli.require_subcommand(1);

  app::RunArgs ra;
  auto* run = cli.add_subcommand("run", "run a scene: HDF5 snapshots, time series, checkpoints");
  run->add_option("scene", ra.scene, "scene file (TOML)")->required();
  run->add_option("--restart", ra.restart, "continue from this checkpoint (of the same scene)");
  run->add_option("--output", ra.output, "output folder (instead of [output] folder)");
  double end_time = 0;
  run->add_option("--end-time", end_time, "simulated end time in s (instead of [run] end_time)");
  run->add_flag("--overwrite", ra.overwrite,
                "replace the output of another run in the output folder (else it is refused)");
  run->add_flag("--quiet", ra.quiet, "no progress reports");

  app::EstimateArgs ea;
  auto* estimate = cli.add_subcommand(
      "estimate",
      "the cost model's wall time and peak memory of a scene's run (docs/campaigns.md)");
  estimate->add_option("scene", ea.scene, "scene file (TOML)")->required();
  double estimate_end = 0;
  estimate->add_option("--end-time", estimate_end,
                       "simulated end time in s (instead of [run] end_time)");
  long long estimate_grains = 0;
  estimate->add_option("--grains", estimate_grains,
                       "number of grains (instead of building them: a from_snapshot not made yet)");
  estimate->add_flag("--json", ea.json, "one JSON object (for a workflow's resources)");

  app::RenderArgs rna;
  auto* render = cli.add_subcommand("render", "off-screen PNG images of a run's snapshots");
  render->add_option("input", rna.input, "a run's output folder, or one snapshot file")->required();
  render->add_option("--snapshot", rna.snapshot, "which snapshot (0 = first, -1 = last)")
      ->capture_default_str();
  render->add_flag("--frames", rna.frames, "one image per snapshot in [t_begin, t_end] (movies)");
  render->add_option("--out", rna.out, "image file, or folder for --frames");
  render->add_flag("--tracked", rna.tracked,
                   "mark the tracked grains of the run's analysis by starting layer (Fig. 7)");
  render->add_flag("--roses", rna.roses,
                   "contact-angle roses of the analysis' layers above the picture (Fig. 8)");
  render->add_option("--analysis", rna.analysis,
                     "the analysis output for --tracked and --roses (default FOLDER/analysis)");
  // Every render key of the schema is an option; values are validated by the same schema.
  const SectionSchema render_keys = render::options_schema();
  std::vector<std::string> render_values(render_keys.params.size());
  for (std::size_t i = 0; i < render_keys.params.size(); ++i) {
    const ParamSpec& p = render_keys.params[i];
    render->add_option("--" + p.key, render_values[i],
                       p.doc + (p.unit.empty() || p.unit == "-" ? "" : " [" + p.unit + "]"));
  }

  app::VerifyArgs va;
  auto* verify = cli.add_subcommand("verify", "run the verification suite and write its report");
  verify->add_option("--case", va.cases, "run only these cases (see --list)");
  verify->add_flag("--quick", va.quick, "fewer resolutions: what the test suite runs");
  verify->add_flag("--list", va.list, "list the cases and exit");
  verify->add_option("--report", va.report_dir, "folder for report.md and results.json")
      ->capture_default_str();

  app::AnalyzeArgs aa;
  auto* analyze = cli.add_subcommand(
      "analyze", "the paper's bed analysis of a run: profiles, z_s, z_c, z_f, segregation, theta");
  analyze->add_option("run_folder", aa.folder, "a run's output folder")->required();
  analysis::AnalysisOptions& ao = aa.options;
  analyze->add_option("--from", ao.from, "first snapshot time of the window [s]");
  analyze->add_option("--to", ao.to, "last snapshot time of the window [s]");
  analyze->add_option("--out", aa.out, "output folder (default RUN_FOLDER/analysis)");
  analyze->add_option("--scene", aa.scene, "the run's scene (default: the one in checkpoint.h5)");
  analyze->add_option("--bin-width", ao.bin_width, "z bin width [d]")->capture_default_str();
  analyze->add_option("--contact-ratio", ao.contact_ratio, "V_s/(A_cont d) of P_p")
      ->capture_default_str();
  analyze
      ->add_option("--saturation-window", ao.saturation_window,
                   "running mean of <phi> giving phi_sat [d]")
      ->capture_default_str();
  analyze->add_option("--kink-points", ao.kink_points, "least bins per log-linear fit of z_c")
      ->capture_default_str();
  analyze
      ->add_option("--creep-from", ao.creep_from,
                   "bottom of the kink fits and of the creep reference of z_f, above the floor "
                   "[d]")
      ->capture_default_str();
  analyze
      ->add_option("--force-threshold", ao.force_threshold,
                   "z_f: relative departure of <|F_fp|> from its creep value")
      ->capture_default_str();
  analyze->add_option("--surface-band", ao.surface_band, "band about z_s giving u_surf [d]")
      ->capture_default_str();
  analyze->add_option("--tail", ao.tail, "last fraction of the window for the final <C_l>")
      ->capture_default_str();
  analyze->add_option("--blocks", ao.blocks, "contiguous blocks for derived error bars")
      ->capture_default_str();
  analyze->add_option("--min-blocks", ao.min_blocks, "least blocks of a blocking level")
      ->capture_default_str();
  analyze->add_option("--tracked", ao.tracked, "large grains followed per starting layer")
      ->capture_default_str();
  analyze->add_option("--angle-bins", ao.angle_bins, "contact-angle bins over 360 deg")
      ->capture_default_str();
  analyze->add_option("--theta-critical", ao.theta_critical, "theta_c")->capture_default_str();
  analyze->add_option("--large-species", ao.large_species,
                      "species of C_l (default: the larger mean diameter)");
  bool no_plots = false;
  analyze->add_flag("--no-plots", no_plots, "do not call scripts/plot_analysis.py");
  analyze->add_flag("--quiet", aa.quiet, "no progress reports");

  app::ImportArgs ima;
  auto* import = cli.add_subcommand(
      "import", "LIGGGHTS dumps (atoms, pair contacts) into a run folder for analyze and render");
  import->add_option("atoms", ima.atoms, "`dump custom` files of the atoms")->required();
  import->add_option("--out", ima.out, "the run folder to write")->required();
  import->add_option("--contacts", ima.contacts, "`dump local` files of compute pair/gran/local");
  import->add_option("--contact-keywords", ima.contact_keywords,
                     "keywords of that compute, e.g. \"pos id force_normal force_tangential "
                     "contactPoint\" (the default: what export-liggghts writes)");
  import->add_option("--scene", ima.scene, "the run's scene: species, dt, densities, gravity");
  import->add_option("--species", ima.species, "names of atom types 1, 2, ... (comma separated)");
  double import_dt = 0;
  import->add_option("--dt", import_dt, "the run's time step [s] (time = timestep x dt)");
  import->add_flag("--overwrite", ima.overwrite, "replace another run's output in the folder");

  app::ExportArgs xa;
  auto* export_lig = cli.add_subcommand(
      "export-liggghts", "a LIGGGHTS deck (and data file of the grains) of a DEM-only scene");
  export_lig->add_option("scene", xa.scene, "scene file (TOML) without liquid")->required();
  export_lig->add_option("--out", xa.out, "folder of the deck")->required();

  app::GciArgs ga;
  auto* gci = cli.add_subcommand(
      "gci", "the Grid Convergence Index of a quantity on three meshes (Celik et al. 2008)");
  gci->add_option("--h", ga.h, "representative cell sizes (V/N)^(1/dim), fine to coarse")
      ->expected(3)
      ->required();
  gci->add_option("--phi", ga.phi, "the quantity on the three meshes, fine to coarse")
      ->expected(3)
      ->required();
  gci->add_option("--safety-factor", ga.safety_factor, "Fs of the GCI")->capture_default_str();
  gci->add_flag("--json", ga.json, "one JSON object (for scripts)");

  app::InfoArgs ia;
  auto* info =
      cli.add_subcommand("info", "list every effect and scene key with unit, default, bounds");
  info->add_option("--format", ia.format, "text or markdown")
      ->check(CLI::IsMember({"text", "markdown"}))
      ->capture_default_str();
  info->add_option("effect", ia.effect, "show only this effect or section");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (*run) {
      if (run->count("--end-time") > 0) ra.end_time = end_time;
      return app::run(ra);
    }
    if (*estimate) {
      if (estimate->count("--end-time") > 0) ea.end_time = estimate_end;
      if (estimate->count("--grains") > 0) ea.grains = estimate_grains;
      return app::estimate(ea);
    }
    if (*render) {
      for (std::size_t i = 0; i < render_keys.params.size(); ++i)
        if (render->count("--" + render_keys.params[i].key) > 0)
          rna.options.emplace_back(render_keys.params[i].key, render_values[i]);
      return app::render(rna);
    }
    if (*analyze) {
      aa.plots = !no_plots;
      return app::analyze(aa);
    }
    if (*import) {
      if (import->count("--dt") > 0) ima.dt = import_dt;
      return app::import_dumps(ima);
    }
    if (*export_lig) return app::export_liggghts(xa);
    if (*verify) return app::verify(va);
    if (*info) return app::info(ia);
    if (*gci) return app::gci(ga);
  } catch (const InputError& e) {
    std::cerr << "bedshear: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bedshear: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
