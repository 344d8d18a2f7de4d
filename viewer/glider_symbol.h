// The glider as a symbol that stays visible at any scale in the plan and side views: an arrow a
// fixed number of pixels long just ahead of the glider, pointing where its nose points in the view's
// plane (heading in plan, pitch in the side view), drawn in front of the model.
#ifndef GLIDER_VIEWER_GLIDER_SYMBOL_H_
#define GLIDER_VIEWER_GLIDER_SYMBOL_H_

#include <mujoco/mujoco.h>

namespace glider::viewer {

inline constexpr float kSymbolRgba[4] = {1.0f, 0.1f, 0.85f, 1};  // magenta: nothing else is

// at world point p with the nose along world direction nose, for cam (orthographic) at
// metres_per_pixel, lifted this far towards the camera (an orthographic view does not move it
// on screen, and the hull and the water then do not cover it); a dot when the nose points at
// the camera
void AddGliderSymbol(const mjvGLCamera& cam, const double p[3], const double nose[3],
                     double metres_per_pixel, double lift, mjvScene* scn);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_GLIDER_SYMBOL_H_
