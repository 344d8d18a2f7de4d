#include "viewer/views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glider::viewer {

const char* XzPlaneName(XzPlane p) {
  switch (p) {
    case XzPlane::kAlongTrack: return "along-track";
    case XzPlane::kNorth: return "north";
    default: return "east";
  }
}

std::string ViewName(View v, XzPlane plane, double right_deg) {
  switch (v) {
    case View::kIsometric: return "isometric";
    case View::kTop: return "top (north up)";
    case View::kSideXZ: {
      if (plane == XzPlane::kEast) return "xz plane (east right, depth down)";
      if (plane == XzPlane::kNorth) return "xz plane (north right, depth down)";
      char name[80];
      std::snprintf(name, sizeof(name), "xz plane (track, %03.0f deg right, depth down)",
                    std::fmod(std::fmod(right_deg, 360) + 360, 360));
      return name;
    }
    case View::kPlanXY: return "xy plane (north up, east right)";
    default: return "";
  }
}

void SetupCamera(View v, int hull_body, mjvCamera* cam, double right_deg) {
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
    case View::kSideXZ:  // looking horizontally, right_deg to the right: azimuth 90 looks north
      cam->distance = 120;
      cam->azimuth = 180 - right_deg;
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

void CameraRight(const mjvGLCamera& cam, double right[3]) {
  const float* f = cam.forward;
  const float* u = cam.up;
  right[0] = f[1] * u[2] - f[2] * u[1];
  right[1] = f[2] * u[0] - f[0] * u[2];
  right[2] = f[0] * u[1] - f[1] * u[0];
}

namespace {
// the camera's right axis, and the view's half width in metres
void Frame(const mjvGLCamera& cam, const mjrRect& rect, double right[3], double* half_width) {
  CameraRight(cam, right);
  // as mjr_render sizes the frustum to the viewport's aspect
  *half_width = cam.frustum_width ? cam.frustum_width
                                  : 0.5 * rect.width / std::max(1, rect.height) *
                                        (cam.frustum_top - cam.frustum_bottom);
}
}  // namespace

void WorldToPixel(const mjvGLCamera& cam, const mjrRect& rect, const double p[3], double px[2]) {
  double right[3], hw;
  Frame(cam, rect, right, &hw);
  double x = 0, y = 0;
  for (int i = 0; i < 3; ++i) {
    x += (p[i] - cam.pos[i]) * right[i];
    y += (p[i] - cam.pos[i]) * cam.up[i];
  }
  px[0] = rect.left + (x - cam.frustum_center + hw) / (2 * hw) * rect.width;
  px[1] = rect.bottom + (y - cam.frustum_bottom) / (cam.frustum_top - cam.frustum_bottom) *
                            rect.height;
}

void PixelToWorld(const mjvGLCamera& cam, const mjrRect& rect, double x, double y,
                  double distance, double p[3]) {
  double right[3], hw;
  Frame(cam, rect, right, &hw);
  const double rx = cam.frustum_center - hw + (x - rect.left) / std::max(1, rect.width) * 2 * hw;
  const double uy = cam.frustum_bottom + (y - rect.bottom) / std::max(1, rect.height) *
                                             (cam.frustum_top - cam.frustum_bottom);
  for (int i = 0; i < 3; ++i) {
    p[i] = cam.pos[i] + rx * right[i] + uy * cam.up[i] + distance * cam.forward[i];
  }
}

}  // namespace glider::viewer
