#pragma once
// Frames for movies: one picture per snapshot in a time range, named frame_000000.png ... in
// order, then encoded to video.mp4 (H.264) when ffmpeg is on PATH. The snapshots come from a
// callback, so this library never opens the run's file itself.
#include <functional>
#include <string>
#include <vector>

#include "io/Snapshot.hpp"
#include "render/RenderOptions.hpp"

namespace bedshear::render {

struct FramesResult {
  std::vector<std::string> frames;  // paths written, in order
  std::string video;                // path of the video; empty when none was made
  std::string message;              // what happened to the video, for the user
};

// Renders every snapshot load(0) ... load(count - 1) whose time lies in
// [o.t_begin, o.t_end] into `out_dir` (created if missing). With force_max = 0 the first
// frame's force scale is kept for all frames so colours mean the same force throughout.
// `progress` (optional) is told each frame written.
FramesResult render_frames(std::size_t count, const std::function<Snapshot(std::size_t)>& load,
                           const RenderOptions& o, const std::string& out_dir,
                           const std::function<void(const std::string&)>& progress = {});

// Path of an executable `name` on PATH, or "" when there is none.
std::string find_on_path(const std::string& name);

}  // namespace bedshear::render
