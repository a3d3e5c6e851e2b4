#pragma once
// Subcommands of the `bedshear` executable. Each returns the process exit status.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/AnalysisOptions.hpp"

namespace bedshear::app {

struct RunArgs {
  std::string scene;
  std::string restart;             // checkpoint to continue from
  std::string output;              // overrides [output] folder
  std::optional<double> end_time;  // overrides [run] end_time
  bool overwrite = false;          // replace another run's output in the folder
  bool quiet = false;
};
int run(const RunArgs& args);

struct EstimateArgs {
  std::string scene;
  std::optional<double> end_time;   // overrides [run] end_time
  std::optional<long long> grains;  // instead of building the scene's grains (a from_snapshot
                                    // file that a workflow has not made yet)
  bool json = false;
};
int estimate(const EstimateArgs& args);

struct RenderArgs {
  std::string input;        // a run's output folder, or one snapshot file
  long long snapshot = -1;  // index into the folder's snapshots; negative counts from the end
  bool frames = false;      // one image per snapshot (movie frames) instead of one picture
  std::string out;          // image file (or frames folder); default under <folder>/images
  std::vector<std::pair<std::string, std::string>> options;  // render keys as given
  bool tracked = false;  // mark the analysis' tracked grains by layer (the paper's Fig. 7)
  bool roses = false;    // the analysis' contact-angle roses above the picture (Fig. 8)
  std::string analysis;  // the run's analysis folder or file; default <folder>/analysis
};
int render(const RenderArgs& args);

struct VerifyArgs {
  std::vector<std::string> cases;  // empty: all
  bool quick = false;
  bool list = false;
  std::string report_dir = "out/verification";
};
int verify(const VerifyArgs& args);

struct InfoArgs {
  std::string format = "text";  // text | markdown
  std::string effect;           // one effect, "" for all
};
int info(const InfoArgs& args);

struct AnalyzeArgs {
  std::string folder;  // a run's output folder
  std::string out;     // default <folder>/analysis
  std::string scene;   // the run's scene, when its checkpoint.h5 is gone
  analysis::AnalysisOptions options;
  bool plots = true;
  bool quiet = false;
};
int analyze(const AnalyzeArgs& args);

struct ImportArgs {
  std::vector<std::string> atoms;     // LIGGGHTS `dump custom` files
  std::vector<std::string> contacts;  // `dump local` files of compute pair/gran/local
  std::string contact_keywords;       // that compute's keywords, space separated ("": default)
  std::string out;                    // the run folder written
  std::string scene;                  // species, dt and (dry) densities and gravity
  std::string species;                // names of atom types 1, 2, ... (without --scene)
  std::optional<double> dt;           // s
  bool overwrite = false;
};
int import_dumps(const ImportArgs& args);

struct GciArgs {
  std::vector<double> h;    // representative cell sizes, fine to coarse
  std::vector<double> phi;  // the quantity on each mesh, in the same order
  double safety_factor = 1.25;
  bool json = false;
};
int gci(const GciArgs& args);

struct ExportArgs {
  std::string scene;  // a DEM-only scene
  std::string out;    // folder of the deck
};
int export_liggghts(const ExportArgs& args);

}  // namespace bedshear::app
