// docksim render — the annotations of a picture (RenderAnnotations): title, subtitle and the view
// direction at the top left, time stamp and banner at the top right, the legend box at the bottom
// right, the x/y/z axis triad at the bottom left above the scale bar.
#pragma once

#include "camera.h"
#include "docksim/render.h"
#include "overlay_prims.h"

namespace docksim::render_detail {

// [output px] distance of the overlays from the image edges.
double scale_bar_margin(const ViewSetup& view);

// "top view: looking down (+z), north up" and the like.
const char* view_caption(CameraDef::Kind kind);

void draw_annotations(const RenderAnnotations& a, const ViewSetup& view, CameraDef::Kind kind,
                      bool scale_bar_drawn, int samples, TextPainter& text);

}  // namespace docksim::render_detail
