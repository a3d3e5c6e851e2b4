#pragma once
// What `bedshear render --tracked` and `--roses` take from a run's analysis (analysis.h5 of
// `bedshear analyze`): the tracked large grains by starting layer as marked groups (the paper's
// Fig. 7) and the contact-angle distributions of the same layers as roses (its Fig. 8). Colours
// by layer as in the paper's Fig. 7: creep red, bedload bottom violet, middle blue, top green.
#include <string>
#include <vector>

#include "render/AngleRose.hpp"
#include "render/Marks.hpp"

namespace bedshear::app {

// The analysis file of a run: ANALYSIS/analysis.h5 when `analysis` is a folder. Throws
// InputError naming it when it does not exist.
std::string analysis_file(const std::string& analysis);

// The layers that hold tracked grains; InputError when none does.
std::vector<render::MarkGroup> tracked_marks(const std::string& file);

// One rose per layer of contact_angles; InputError when the analysis has none.
std::vector<render::Rose> contact_roses(const std::string& file);

}  // namespace bedshear::app
