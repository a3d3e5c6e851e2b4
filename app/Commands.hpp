#pragma once
// Subcommands of the `bedshear` executable. Each returns the process exit status.
#include <string>
#include <vector>

namespace bedshear::app {

struct RunArgs {
  std::string scene;
  std::string restart;  // checkpoint to continue from
  std::string output;   // overrides [output] folder
  double end_time = 0;  // overrides [run] end_time when > 0
  bool quiet = false;
};
int run(const RunArgs& args);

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

}  // namespace bedshear::app
