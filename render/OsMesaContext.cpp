#include "render/OsMesaContext.hpp"

#include <GL/osmesa.h>

#include "common/Error.hpp"

namespace bedshear::render {

struct OsMesaContext::Handle {
  OSMesaContext ctx = nullptr;
};

OsMesaContext::OsMesaContext(int width, int height) : ctx_(std::make_unique<Handle>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  ctx_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_->ctx)
    throw Error(
        "OSMesa could not create an OpenGL 4.5 core context\n  remedy: install Mesa's "
        "libosmesa6 (Debian 12 gives 4.5 core on llvmpipe)");
  make_current(width, height);
}

OsMesaContext::~OsMesaContext() {
  if (ctx_->ctx) OSMesaDestroyContext(ctx_->ctx);
}

void OsMesaContext::make_current(int width, int height) {
  if (width != width_ || height != height_) {
    buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
    width_ = width;
    height_ = height;
  }
  if (!OSMesaMakeCurrent(ctx_->ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    throw Error("OSMesa could not make its context current on a " + std::to_string(width) + " x " +
                std::to_string(height) + " buffer");
}

}  // namespace bedshear::render
