#pragma once
// Sample tables behind ColourMap (64 RGB samples each, sRGB in [0, 1]).
namespace bedshear::render {
extern const float k_viridis[64][3];
extern const float k_magma[64][3];
extern const float k_inferno[64][3];
extern const float k_plasma[64][3];
extern const float k_cividis[64][3];
}  // namespace bedshear::render
