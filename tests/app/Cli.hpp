#pragma once
// Running the `bedshear` executable from tests: scratch paths, scene files, exit status and
// output of one command.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/Scratch.hpp"

namespace bedshear::test {

namespace fs = std::filesystem;

inline const std::string kBin = BEDSHEAR_BINARY;

// The whole text of a file ("" when it cannot be read).
inline std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Scratch paths of this test process: ctest runs the tests of this file in parallel.
inline fs::path scratch(const std::string& name) {
  return scratch_path(name);
}

struct Result {
  int status;
  std::string out;
};

inline Result run(const std::string& args) {
  const fs::path log = scratch("bedshear_cli_log.txt");
  const int rc = std::system((kBin + " " + args + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

inline fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path dir = scratch("bedshear_cli");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

inline std::string scene(const std::string& out, const std::string& material_extra = "",
                         double dt = 1e-6, double end = 2e-4) {
  return "[domain]\nsize = [0.01, 0.01, 0.02]\n[[materials]]\nname = \"glass\"\n" + material_extra +
         "\n[[grains]]\nspecies = \"s\"\nmaterial = \"glass\"\n"
         "positions = [[0.005, 0.005, 0.0016], [0.005, 0.005, 0.0047]]\ndiameters = [3e-3]\n"
         "[effects.gravity]\n[effects.contacts]\n[effects.walls]\n[run]\ndt = " +
         std::to_string(dt) + "\ncoupling_interval = 10\nend_time = " + std::to_string(end) +
         "\n[output]\nfolder = \"" + out + "\"\nsnapshot_interval = 1e-4\n";
}

// `bedshear run scene --quiet` in the background, until stop() kills it.
class Background {
 public:
  explicit Background(const fs::path& scene) : pid_(fork()) {
    if (pid_ == 0) {
      const std::string path = scene.string();
      execl(kBin.c_str(), kBin.c_str(), "run", path.c_str(), "--quiet", nullptr);
      _exit(127);
    }
  }
  ~Background() { stop(); }
  bool started() const { return pid_ > 0; }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_;
};

}  // namespace bedshear::test
