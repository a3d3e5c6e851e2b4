#include "coupling/DragLaw.hpp"

#include "common/Error.hpp"
#include "common/Suggest.hpp"
#include "coupling/DragBeetstra2007.hpp"
#include "coupling/DragDiFelice1994.hpp"
#include "coupling/DragGidaspow1994.hpp"
#include "coupling/DragKochHill2001.hpp"
#include "coupling/DragStokes.hpp"

namespace bedshear {

const std::vector<std::string>& drag_law_names() {
  static const std::vector<std::string> names{"difelice", "kochhill", "gidaspow", "beetstra",
                                              "stokes"};
  return names;
}

std::unique_ptr<DragLaw> make_drag_law(const std::string& name, const std::string& where) {
  if (name == "difelice") return std::make_unique<DragDiFelice1994>();
  if (name == "kochhill") return std::make_unique<DragKochHill2001>();
  if (name == "gidaspow") return std::make_unique<DragGidaspow1994>();
  if (name == "beetstra") return std::make_unique<DragBeetstra2007>();
  if (name == "stokes") return std::make_unique<DragStokes>();
  std::string list;
  for (const auto& n : drag_law_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(where, "unknown drag law '" + name + "'" + did_you_mean(name, drag_law_names()),
                   "choose one of " + list);
}

}  // namespace bedshear
