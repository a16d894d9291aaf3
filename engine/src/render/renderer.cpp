// docksim render — Renderer, render(), project(). A frame:
//   check sizes → fit the view → bind a (samples x size) buffer → background → 3D scene →
//   overlays → glFinish → box-filter down by samples and flip to top-row-first.
#include <GL/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "camera.h"
#include "docksim/render.h"
#include "osmesa_context.h"
#include "overlay_draw.h"
#include "scene_draw.h"
#include "overlay_prims.h"

namespace docksim {

using render_detail::OsmesaContext;
using render_detail::ViewSetup;

struct Renderer::Impl {
  OsmesaContext context;
  render_detail::TextPainter text{render_detail::default_font_file()};  // the font, loaded once
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

int Renderer::max_size_px() const { return impl_->context.max_size_px(); }

Image Renderer::render(const RenderScene& scene, const CameraDef& camera) {
  Image out;
  render(scene, camera, out);
  return out;
}

namespace {

// Largest supersampling factor <= requested whose buffer fits the driver and ~64 Mpx.
int effective_samples(const CameraDef& cam, int max_px) {
  if (cam.width > max_px || cam.height > max_px)
    throw std::invalid_argument("render: image size " + std::to_string(cam.width) + "x" +
                                std::to_string(cam.height) + " px exceeds the OSMesa maximum " +
                                std::to_string(max_px) + " px");
  int s = cam.samples;
  auto fits = [&](int k) {
    const long long w = 1LL * cam.width * k, h = 1LL * cam.height * k;
    return w <= max_px && h <= max_px && w * h <= 8192LL * 8192;
  };
  while (s > 1 && !fits(s)) --s;
  return s;
}

void reset_gl_state(int width, int height) {
  glViewport(0, 0, width, height);  // OSMesa sets it only on the first bind of a context
  for (GLenum cap : {GL_FOG, GL_LIGHTING, GL_BLEND, GL_POLYGON_OFFSET_FILL, GL_CULL_FACE,
                     GL_DEPTH_TEST, GL_DITHER, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH, GL_LINE_STIPPLE})
    glDisable(cap);
  glDepthMask(GL_TRUE);
  glLineWidth(1.f);
  glClearDepth(1.0);
  glClearColor(0, 0, 0, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
}

// Box filter of S x S buffer pixels per output pixel, rows flipped to top first. S is a template
// parameter so the inner loops unroll and vectorise.
template <int S>
void downsample(const std::vector<std::uint8_t>& src, Image& out) {
  const int W = out.width, H = out.height, Ws = W * S, Hs = H * S;
  out.rgba.resize(std::size_t(W) * H * 4);
  std::vector<std::uint16_t> sum(std::size_t(W) * 4);  // <= 16 x 255
  for (int r = 0; r < H; ++r) {
    std::uint8_t* dst = &out.rgba[std::size_t(r) * W * 4];
    if constexpr (S == 1) {
      std::copy_n(&src[std::size_t(Hs - 1 - r) * Ws * 4], std::size_t(W) * 4, dst);
    } else {
      std::fill(sum.begin(), sum.end(), std::uint16_t(0));
      for (int j = 0; j < S; ++j) {
        const std::uint8_t* row = &src[std::size_t(Hs - 1 - (r * S + j)) * Ws * 4];
        for (int c = 0; c < W; ++c)
          for (int i = 0; i < S; ++i)
            for (int ch = 0; ch < 4; ++ch) sum[c * 4 + ch] += row[(c * S + i) * 4 + ch];
      }
      for (std::size_t k = 0; k < sum.size(); ++k)
        dst[k] = std::uint8_t((sum[k] + S * S / 2) / (S * S));
    }
    for (int c = 0; c < W; ++c) dst[c * 4 + 3] = 255;  // opaque image
  }
}

void downsample(const std::vector<std::uint8_t>& src, int s, Image& out) {
  switch (s) {
    case 1:
      return downsample<1>(src, out);
    case 2:
      return downsample<2>(src, out);
    case 3:
      return downsample<3>(src, out);
    default:
      return downsample<4>(src, out);
  }
}

}  // namespace

void Renderer::render(const RenderScene& scene, const CameraDef& camera, Image& out) {
  const ViewSetup view = render_detail::make_view(scene, camera);  // checks the camera
  const int s = effective_samples(camera, impl_->context.max_size_px());
  impl_->context.make_current(camera.width * s, camera.height * s);
  reset_gl_state(camera.width * s, camera.height * s);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  render_detail::draw_background(scene, view, s);
  render_detail::draw_scene_3d(scene, camera, view, s);
  render_detail::draw_overlays(scene, view, camera.kind, s, impl_->text);
  glFinish();
  out.width = camera.width;
  out.height = camera.height;
  downsample(impl_->context.pixels(), s, out);
}

Image render(const RenderScene& scene, const CameraDef& camera) {
  render_detail::check_camera(camera);  // before paying for a context
  Renderer renderer;
  return renderer.render(scene, camera);
}

Eigen::AlignedBox3d content_bounds(const RenderScene& scene) { return render_detail::scene_bounds(scene); }

Eigen::Vector2d project(const RenderScene& scene, const CameraDef& camera,
                        const Eigen::Vector3d& p_W) {
  return render_detail::to_pixel(render_detail::make_view(scene, camera), p_W);
}

}  // namespace docksim
