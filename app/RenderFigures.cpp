#include "app/RenderFigures.hpp"

#include <filesystem>

#include "common/Error.hpp"
#include "io/Hdf5.hpp"

namespace bedshear::app {

namespace fs = std::filesystem;

namespace {
struct Layer {
  const char* name;
  const char* label;
  render::Rgb colour;
};
// The analysis' layers (core/analysis, "contact-angle distributions by layer").
const Layer k_layers[] = {{"creep", "creep", {0.85f, 0.15f, 0.12f}},
                          {"bedload_bottom", "bedload bottom", {0.55f, 0.25f, 0.75f}},
                          {"bedload_middle", "bedload middle", {0.15f, 0.40f, 0.90f}},
                          {"bedload_top", "bedload top", {0.15f, 0.65f, 0.25f}}};

h5::File open(const std::string& file) {
  try {
    return h5::File::open(file);
  } catch (const IoError& e) {
    throw InputError(file, e.what(), "run `bedshear analyze RUN` first, or give --analysis DIR");
  }
}
}  // namespace

std::string analysis_file(const std::string& analysis) {
  const fs::path p =
      fs::is_directory(analysis) ? fs::path(analysis) / "analysis.h5" : fs::path(analysis);
  if (!fs::exists(p))
    throw InputError("--analysis " + analysis, "no analysis output " + p.string(),
                     "run `bedshear analyze RUN` first (it writes RUN/analysis/analysis.h5), "
                     "or give --analysis DIR");
  return p.string();
}

std::vector<render::MarkGroup> tracked_marks(const std::string& file) {
  const h5::File f = open(file);
  std::vector<render::MarkGroup> marks;
  try {
    for (const Layer& l : k_layers) {
      const std::string ids = std::string("tracked/") + l.name + "/id";
      if (!f.exists(ids)) continue;
      std::vector<std::int64_t> v = f.read_int(ids);
      if (!v.empty()) marks.push_back({l.label, l.colour, std::move(v)});
    }
  } catch (const IoError& e) {
    throw InputError(file, e.what(), "analyse the run again with this bedshear");
  }
  if (marks.empty())
    throw InputError(file, "no tracked grains in any layer (tracked/*/id)",
                     "analyse a run with large grains (bedshear analyze --tracked N, N > 0)");
  return marks;
}

std::vector<render::Rose> contact_roses(const std::string& file) {
  const h5::File f = open(file);
  std::vector<render::Rose> roses;
  try {
    if (!f.exists("contact_angles/angle"))
      throw InputError(file, "no contact-angle distributions (contact_angles/angle)",
                       "analyse a run with grain-grain contacts around large grains");
    const std::vector<double> angle = f.read_real("contact_angles/angle");
    for (const Layer& l : k_layers) {
      const std::string name = std::string("contact_angles/") + l.name;
      if (f.exists(name)) roses.push_back({l.label, l.colour, angle, f.read_real(name)});
    }
  } catch (const IoError& e) {
    throw InputError(file, e.what(), "analyse the run again with this bedshear");
  }
  if (roses.empty()) throw InputError(file, "no layer in contact_angles", "analyse the run again");
  return roses;
}

}  // namespace bedshear::app
