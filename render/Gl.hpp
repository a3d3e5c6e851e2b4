#pragma once
// OpenGL 4.5 core declarations. libOSMesa exports every core entry point itself, so the
// prototypes of glcorearb.h link against it directly: no loader library is needed.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
