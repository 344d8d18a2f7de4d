// The pilot viewer's four views of the glider (after the paper's Figure 9) and their layout.
#ifndef GLIDER_VIEWER_VIEWS_H_
#define GLIDER_VIEWER_VIEWS_H_

#include <mujoco/mujoco.h>

namespace glider::viewer {

// the views
enum class View { kIsometric = 0, kTop, kSideXZ, kPlanXY, kCount };

// its name, drawn in its corner
const char* ViewName(View v);

// points cam at the hull for view v (orthographic for the plan and side views)
void SetupCamera(View v, int hull_body, mjvCamera* cam);

// the rectangle of view v inside the views' area: all of it, or a 2x2 quad (all = true)
mjrRect ViewRect(View v, bool all, const mjrRect& area);

// metres per pixel at the tracked point of a view rendered with cam into a rect this tall
double MetresPerPixel(const mjvGLCamera& cam, double distance, int rect_height);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_VIEWS_H_
