#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "app/Commands.hpp"
#include "app/RenderFigures.hpp"
#include "common/Error.hpp"
#include "io/Snapshot.hpp"
#include "render/Render.hpp"
#include "scene/TomlValidate.hpp"

namespace bedshear::app {

namespace fs = std::filesystem;

namespace {

// The --key value pairs as TOML lines; strings are quoted for the user.
std::string as_toml(const std::vector<std::pair<std::string, std::string>>& given) {
  const SectionSchema schema = render::options_schema();
  std::string text;
  for (const auto& [key, value] : given) {
    const ParamSpec* spec = schema.find(key);
    const bool quote = spec && (spec->kind == Kind::Choice || spec->kind == Kind::Text) &&
                       (value.empty() || value.front() != '"');
    text += key + " = " + (quote ? "\"" + value + "\"" : value) + "\n";
  }
  return text;
}

// A damaged or crafted snapshot is the user's input: exit status 2, naming file and dataset.
Snapshot read_input(const std::string& file) {
  try {
    return read_snapshot(file);
  } catch (const IoError& e) {
    throw InputError(file, e.what(), "render another snapshot, or the run's folder");
  }
}

}  // namespace

int render(const RenderArgs& args) {
  const render::RenderOptions opt = render::options_from(parse_params_text(
      as_toml(args.options), render::options_schema(), "render option", "command line"));
  render::validate(opt);

  std::vector<std::string> files;
  std::string folder = args.input;
  if (fs::is_directory(args.input)) {
    files = list_snapshots(args.input);
    if (files.empty())
      throw InputError(args.input, "no snapshots in this output folder",
                       "give a run's output folder (with snapshots/) or one snapshot file");
  } else if (fs::exists(args.input)) {
    files = {args.input};
    folder = fs::path(args.input).parent_path().parent_path().string();
  } else {
    throw InputError(args.input, "no such file or folder",
                     "give a run's output folder or a snapshot");
  }
  const std::string view = render::view_name(opt.view);
  std::vector<render::MarkGroup> marks;
  std::vector<render::Rose> roses;
  if (args.tracked || args.roses) {
    if (args.frames)
      throw InputError("--frames", "--tracked and --roses make single pictures",
                       "drop --frames, or render the frames without them");
    const std::string file = analysis_file(
        args.analysis.empty() ? (fs::path(folder) / "analysis").string() : args.analysis);
    if (args.tracked) marks = tracked_marks(file);
    if (args.roses) roses = contact_roses(file);
  }

  if (args.frames) {
    const std::string dir =
        args.out.empty() ? (fs::path(folder) / "frames" / view).string() : args.out;
    const auto result = render::render_frames(
        files.size(), [&](std::size_t i) { return read_input(files[i]); }, opt, dir,
        [](const std::string& f) { std::cerr << "bedshear: wrote " << f << "\n"; });
    std::cout << fmt::format("{} frames in {}\n{}\n", result.frames.size(), dir, result.message);
    return 0;
  }

  long long k =
      args.snapshot < 0 ? static_cast<long long>(files.size()) + args.snapshot : args.snapshot;
  if (k < 0 || k >= static_cast<long long>(files.size()))
    throw InputError("--snapshot " + std::to_string(args.snapshot),
                     fmt::format("there are {} snapshots", files.size()),
                     fmt::format("choose 0 .. {} (or -1 for the last)", files.size() - 1));
  const Snapshot snap = read_input(files[static_cast<std::size_t>(k)]);
  const std::string out =
      args.out.empty() ? (fs::path(folder) / "images" /
                          fmt::format("{}_{}.png", view,
                                      fs::path(files[static_cast<std::size_t>(k)]).stem().string()))
                             .string()
                       : args.out;
  if (!fs::path(out).parent_path().empty()) fs::create_directories(fs::path(out).parent_path());
  render::Image img = render::render_snapshot(snap, opt, marks);
  if (!roses.empty()) img = render::with_roses(img, roses, opt);
  render::write_png(img, out);
  std::cout << fmt::format("wrote {} ({} x {}, t = {:g} s, {} grains, {} contacts)\n", out,
                           img.width, img.height, snap.time, snap.grains.id.size(),
                           snap.contacts.i.size());
  return 0;
}

}  // namespace bedshear::app
