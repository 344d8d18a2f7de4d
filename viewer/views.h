// The pilot viewer's four views of the glider (after the paper's Figure 9) and their layout.
#ifndef GLIDER_VIEWER_VIEWS_H_
#define GLIDER_VIEWER_VIEWS_H_

#include <string>

#include <mujoco/mujoco.h>

namespace glider::viewer {

// the views
enum class View { kIsometric = 0, kTop, kSideXZ, kPlanXY, kCount };

// which vertical plane the xz view shows: the track's (the glider moving to the right), or a
// fixed one with east or north to the right
enum class XzPlane { kAlongTrack = 0, kEast, kNorth };
// "along-track", "east", "north"
const char* XzPlaneName(XzPlane p);

// its name, drawn in its corner; the xz view's says which plane (right_deg: the compass
// direction to its right, for along-track)
std::string ViewName(View v, XzPlane plane = XzPlane::kEast, double right_deg = 90);

// points cam at the hull for view v (orthographic for the plan and side views); the xz view
// looks across the vertical plane whose rightward direction is right_deg (compass, from north)
void SetupCamera(View v, int hull_body, mjvCamera* cam, double right_deg = 90);

// the rectangle of view v inside the views' area: all of it, or a 2x2 quad (all = true)
mjrRect ViewRect(View v, bool all, const mjrRect& area);

// metres per pixel at the tracked point of a view rendered with cam into a rect this tall
double MetresPerPixel(const mjvGLCamera& cam, double distance, int rect_height);

// the camera's right axis, forward x up
void CameraRight(const mjvGLCamera& cam, double right[3]);

// orthographic views: a world point's window pixel (x right, y up, continuous) in rect, and the
// world point at a pixel on the plane through the camera's focus (distance ahead of it)
void WorldToPixel(const mjvGLCamera& cam, const mjrRect& rect, const double p[3], double px[2]);
void PixelToWorld(const mjvGLCamera& cam, const mjrRect& rect, double x, double y,
                  double distance, double p[3]);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_VIEWS_H_
