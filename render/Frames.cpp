#include "render/Frames.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "common/Error.hpp"
#include "render/DrawList.hpp"
#include "render/Png.hpp"
#include "render/Renderer.hpp"

namespace bedshear::render {

namespace fs = std::filesystem;

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string p(path);
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const fs::path cand = fs::path(p.substr(start, end - start)) / name;
    if (end > start && ::access(cand.c_str(), X_OK) == 0 && fs::is_regular_file(cand))
      return cand.string();
    start = end + 1;
  }
  return "";
}

namespace {
// Runs argv[0] with arguments, without a shell; returns its exit status (-1 if it did not run).
int run(const std::vector<std::string>& argv) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    ::execv(a[0], a.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

FramesResult render_frames(std::size_t count, const std::function<Snapshot(std::size_t)>& load,
                           const RenderOptions& o, const std::string& out_dir,
                           const std::function<void(const std::string&)>& progress) {
  validate(o);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw IoError(out_dir + ": cannot create the frame folder: " + ec.message());
  FramesResult res;
  Renderer renderer;
  RenderOptions opt = o;
  for (std::size_t index = 0; index < count; ++index) {
    const Snapshot s = load(index);
    if (s.time < o.t_begin || s.time > o.t_end) continue;
    if (opt.force_max <= 0 && !s.contacts.i.empty()) opt.force_max = force_scale(s, opt).top;
    const std::string file =
        (fs::path(out_dir) / fmt::format("frame_{:06d}.png", res.frames.size())).string();
    write_png(renderer.render(s, opt), file);
    res.frames.push_back(file);
    if (progress) progress(file);
  }
  if (res.frames.empty()) {
    res.message = fmt::format("no snapshot lies in [{}, {}] s: no frames", o.t_begin, o.t_end);
    return res;
  }
  if (!o.video) {
    res.message = "video off (video = false)";
    return res;
  }
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    res.message = "ffmpeg is not on PATH: frames written, no video (apt-get install ffmpeg)";
    return res;
  }
  const std::string video = (fs::path(out_dir) / "video.mp4").string();
  const int rc =
      run({ffmpeg, "-y", "-loglevel", "error", "-framerate", std::to_string(o.fps), "-i",
           (fs::path(out_dir) / "frame_%06d.png").string(), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
           "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", video});
  if (rc == 0) {
    res.video = video;
    res.message = fmt::format("{} frames encoded to {}", res.frames.size(), video);
  } else {
    res.message = fmt::format("ffmpeg failed (exit {}): frames written, no video", rc);
  }
  return res;
}

}  // namespace bedshear::render
