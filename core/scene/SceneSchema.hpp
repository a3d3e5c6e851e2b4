#pragma once
// The schema of the scene file's own sections ([domain], [[materials]], [[grains]], [run],
// [output]). Effects bring their own schemas through the registry.
#include <vector>

#include "common/Schema.hpp"

namespace bedshear {

SectionSchema domain_schema();
SectionSchema material_schema();
SectionSchema grains_schema();
SectionSchema run_schema();
SectionSchema output_schema();
SectionSchema trajectories_schema();
std::vector<SectionSchema> scene_sections();  // all of the above, in file order

}  // namespace bedshear
