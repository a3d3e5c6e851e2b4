#pragma once
// The render library in one include: options, images, PNG, single pictures, marked
// grains, contact-angle roses and movie frames.
#include "render/AngleRose.hpp"
#include "render/Frames.hpp"
#include "render/Image.hpp"
#include "render/Marks.hpp"
#include "render/Png.hpp"
#include "render/RenderOptions.hpp"
#include "render/Renderer.hpp"
