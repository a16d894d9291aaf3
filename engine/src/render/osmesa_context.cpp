// docksim render — OSMesa context. See osmesa_context.h.
#include "osmesa_context.h"

#include <GL/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace docksim::render_detail {

OsmesaContext::OsmesaContext() {
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_) throw std::runtime_error("render: OSMesaCreateContextExt failed (no off-screen GL)");
  // The maximum is a property of the driver; query it with a 1x1 buffer current.
  make_current(1, 1);
  GLint w = 0, h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &h);
  GLint vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  max_size_px_ = std::min({w, h, vp[0], vp[1]});
  if (max_size_px_ <= 0) max_size_px_ = 4096;  // conservative if the driver does not say
}

OsmesaContext::~OsmesaContext() {
  if (ctx_) OSMesaDestroyContext(ctx_);
}

void OsmesaContext::make_current(int width, int height) {
  const std::size_t bytes = std::size_t(width) * height * 4;
  if (buffer_.size() != bytes) buffer_.assign(bytes, 0);
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("render: OSMesaMakeCurrent failed for a " + std::to_string(width) +
                             "x" + std::to_string(height) + " buffer");
}

}  // namespace docksim::render_detail
