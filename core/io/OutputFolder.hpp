#pragma once
// One run per output folder. The folder is locked (flock on <folder>/.lock) while a run writes
// into it, so two runs at once cannot mix their files; the lock goes with the process, so a
// killed run leaves no stale lock. A folder that holds another run's output is refused unless
// the run replaces it (--overwrite) or continues it (--restart).
#include <string>
#include <vector>

namespace bedshear {

enum class FolderUse { fresh, overwrite, restart };

class OutputFolder {
 public:
  // Creates `folder`, takes its lock and checks or clears its content as `use` says. Throws
  // InputError at `where` (e.g. "scene.toml: [output] key 'folder'") for "" and "/", a folder
  // that cannot be written, one that another run holds, or (fresh) holds another run's output.
  OutputFolder(const std::string& folder, const std::string& where, FolderUse use);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return folder_; }

 private:
  struct Descriptor {  // closed (and the lock released) however construction ends
    int fd = -1;
    ~Descriptor();
  };
  std::string folder_;
  Descriptor lock_;
};

// The files of a run's output found in `folder` (snapshots, run.xmf, timeseries.h5 and
// checkpoint.h5; not the temporaries, which the next write truncates), relative to it, sorted.
std::vector<std::string> run_files(const std::string& folder);

}  // namespace bedshear
