#include "viewer/views.h"

#include <algorithm>

namespace glider::viewer {

const char* ViewName(View v) {
  switch (v) {
    case View::kIsometric: return "isometric";
    case View::kTop: return "top (north up)";
    case View::kSideXZ: return "xz plane (east right, depth down)";
    case View::kPlanXY: return "xy plane (north up, east right)";
    default: return "";
  }
}

void SetupCamera(View v, int hull_body, mjvCamera* cam) {
  cam->type = mjCAMERA_TRACKING;
  cam->trackbodyid = hull_body;
  cam->orthographic = v == View::kIsometric ? 0 : 1;
  switch (v) {
    case View::kIsometric:
      cam->distance = 5;
      cam->azimuth = 135;
      cam->elevation = -25;
      break;
    case View::kTop:  // close over the glider, looking down, north up
      cam->distance = 8;
      cam->azimuth = 90;
      cam->elevation = -90;
      break;
    case View::kSideXZ:  // MuJoCo's x (east) and z: looking north, east to the right
      cam->distance = 120;
      cam->azimuth = 90;
      cam->elevation = 0;
      break;
    case View::kPlanXY:  // wide plan for the track
      cam->distance = 400;
      cam->azimuth = 90;
      cam->elevation = -90;
      break;
    default:
      break;
  }
}

mjrRect ViewRect(View v, bool all, const mjrRect& area) {
  if (!all) return area;
  const int i = static_cast<int>(v);
  const int hw = area.width / 2, hh = area.height / 2;
  // isometric top left, top view top right, xz bottom left, xy bottom right
  return {area.left + (i % 2) * hw, area.bottom + (i < 2 ? hh : 0), hw, hh};
}

double MetresPerPixel(const mjvGLCamera& cam, double distance, int rect_height) {
  const double frustum = cam.frustum_top - cam.frustum_bottom;
  // orthographic: the frustum is the view's height; perspective: scale it out to the distance
  const double height = cam.orthographic ? frustum : frustum * distance / cam.frustum_near;
  return height / std::max(1, rect_height);
}

}  // namespace glider::viewer
