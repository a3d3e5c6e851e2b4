#pragma once
// The render library in one include: options, images, PNG, single pictures and movie frames.
#include "render/Frames.hpp"
#include "render/Image.hpp"
#include "render/Png.hpp"
#include "render/RenderOptions.hpp"
#include "render/Renderer.hpp"
