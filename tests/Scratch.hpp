#pragma once
// Scratch paths of one test process (name_pid under the temporary directory, so that tests run
// in parallel never share one), removed when the process exits. Set BEDSHEAR_KEEP_SCRATCH=1 to
// keep them for a look after a failure.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>

namespace bedshear::test {

class ScratchPaths {
 public:
  ScratchPaths() = default;
  ScratchPaths(const ScratchPaths&) = delete;
  ScratchPaths& operator=(const ScratchPaths&) = delete;
  ~ScratchPaths() {
    if (std::getenv("BEDSHEAR_KEEP_SCRATCH")) return;
    std::error_code ec;  // a path still mounted or already gone is left as it is
    for (const auto& p : paths_) std::filesystem::remove_all(p, ec);
  }
  std::filesystem::path add(const std::string& name) {
    const auto p =
        std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    paths_.insert(p);
    return p;
  }

 private:
  std::set<std::filesystem::path> paths_;
};

// The process's one registry (a function-local static: destroyed after the tests ran).
inline std::filesystem::path scratch_path(const std::string& name) {
  static ScratchPaths paths;
  return paths.add(name);
}

}  // namespace bedshear::test
