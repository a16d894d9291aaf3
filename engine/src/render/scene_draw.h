// docksim render — drawing the 3D part of a scene with fixed-function OpenGL (compat profile).
//
// Order in a frame: seabed (lit, pushed back by polygon offset) and its grid, opaque meshes
// (lit, per-face normals, two-sided), workspace outline, polylines, translucent meshes (lit,
// blended, depth test on but no depth writes, all triangles sorted back to front). Lighting: a
// key and a fill light fixed to the camera, a weaker world-fixed light from above, an ambient
// term. Fog (GL_LINEAR in eye depth) tints everything but the polylines towards the
// scene's fog colour.
#pragma once

#include "camera.h"
#include "docksim/render.h"

namespace docksim::render_detail {

// Draws into the current context, whose buffer is `samples` times the output size per axis.
// Leaves the depth buffer filled; expects colour already cleared (the background drawn).
void draw_scene_3d(const RenderScene& scene, const CameraDef& camera, const ViewSetup& view,
                   int samples);

}  // namespace docksim::render_detail
