// docksim render — an OSMesa off-screen context (Mesa llvmpipe; no display, no GPU).
//
// Created with OSMesaCreateContextExt(OSMESA_RGBA, 24 depth bits, no stencil, no accum,
// no sharing): an OpenGL 4.5 compatibility-profile context, so fixed-function lighting, fog,
// wide lines and client vertex arrays are available. The colour buffer is client memory owned
// here, bottom row first (GL convention).
#pragma once

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace docksim::render_detail {

class OsmesaContext {
 public:
  OsmesaContext();  // throws std::runtime_error
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds a width x height RGBA8 buffer (reallocated only when the size changes) and makes the
  // context current on the calling thread. Throws std::runtime_error if OSMesa refuses.
  void make_current(int width, int height);
  const std::vector<std::uint8_t>& pixels() const { return buffer_; }  // bottom row first
  int max_size_px() const { return max_size_px_; }

 private:
  OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int max_size_px_ = 0;
};

}  // namespace docksim::render_detail
