// docksim render — 2D overlays drawn in pixel coordinates: the background gradient (first), and
// on top of the 3D scene the current arrow, the polyline start/end markers, the points, the
// scale bar and the annotations (title, time stamp, banner, legend, axis triad). Overlay
// positions come from to_pixel(), the same projection project() reports. Text is FreeType's
// (text_raster.h), rasterised at the buffer's resolution so supersampling smooths it too.
#pragma once

#include "camera.h"
#include "docksim/render.h"
#include "overlay_prims.h"

namespace docksim::render_detail {

// Vertical gradient over the whole buffer (samples x output size); depth untouched.
void draw_background(const RenderScene& scene, const ViewSetup& view, int samples);

// Everything above, no depth test, no fog. `kind` names the view for the annotations.
void draw_overlays(const RenderScene& scene, const ViewSetup& view, CameraDef::Kind kind, int samples,
                   TextPainter& text);

}  // namespace docksim::render_detail
