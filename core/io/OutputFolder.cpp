#include "io/OutputFolder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "common/Error.hpp"
#include "io/RunOutput.hpp"

namespace bedshear {

namespace fs = std::filesystem;

namespace {

bool is_run_file(const std::string& name) {
  return name == "run.xmf" || name == "timeseries.h5" || name == "checkpoint.h5";
}

}  // namespace

std::vector<std::string> run_files(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (is_run_file(e.path().filename().string())) out.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(fs::path(folder) / "snapshots", ec)) {
    const std::string n = e.path().filename().string();
    if (n.ends_with(".h5")) out.push_back("snapshots/" + n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

OutputFolder::OutputFolder(const std::string& folder, const std::string& where, FolderUse use)
    : folder_(folder) {
  std::error_code ec;
  const fs::path full = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (folder.empty() || full == full.root_path())
    throw InputError(where, fmt::format("'{}' is not a folder a run may write into", folder),
                     "name a folder of its own, e.g. folder = \"out/my_run\"");
  prepare_output_folder(folder, where);
  const std::string lock = (fs::path(folder) / ".lock").string();
  lock_.fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_.fd < 0)
    throw InputError(where, "cannot create the lock file '" + lock + "'",
                     "choose a writable folder");
  if (::flock(lock_.fd, LOCK_EX | LOCK_NB) != 0)
    throw InputError(where, "another run is writing into '" + folder + "'",
                     "wait for it to end, or choose another folder");
  const auto files = run_files(folder);
  if (files.empty() || use == FolderUse::restart) return;
  if (use == FolderUse::fresh)
    throw InputError(where,
                     fmt::format("'{}' holds the output of another run ({} files, e.g. {})", folder,
                                 files.size(), files.front()),
                     "choose another folder, pass --overwrite to replace that output, or "
                     "--restart its checkpoint.h5 to continue it");
  for (const auto& f : files) fs::remove(fs::path(folder) / f, ec);
}

OutputFolder::Descriptor::~Descriptor() {
  if (fd >= 0) ::close(fd);
}

}  // namespace bedshear
