// docksim render — 2D overlays drawn in pixel coordinates: the background gradient (first), and
// on top of the 3D scene the current arrow, the polyline start/end markers and the scale bar.
// Overlay positions come from to_pixel(), the same projection project() reports.
#pragma once

#include "camera.h"
#include "docksim/render.h"

namespace docksim::render_detail {

// Vertical gradient over the whole buffer (samples x output size); depth untouched.
void draw_background(const RenderScene& scene, const ViewSetup& view, int samples);

// Arrow, markers, scale bar; no depth test, no fog.
void draw_overlays(const RenderScene& scene, const ViewSetup& view, int samples);

}  // namespace docksim::render_detail
