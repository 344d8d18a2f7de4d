#include "viewer/marks.h"

#include <cmath>

namespace glider::viewer {

void NavigationMarks::Track(const sim::GliderState& s) {
  if (started_) {
    travelled_ += std::sqrt(std::pow(s.east - last_.east, 2) + std::pow(s.north - last_.north, 2) +
                            std::pow(s.depth - last_.depth, 2));
  }
  if (!started_ || travelled_ >= spacing_) {
    marks_.push_back(s);
    travelled_ = 0;
  }
  started_ = true;
  last_ = s;
}

void NavigationMarks::Draw(double radius, mjvScene* scn) const {
  const float red[4] = {0.9f, 0.05f, 0.05f, 1}, green[4] = {0.1f, 0.9f, 0.1f, 1};
  const mjtNum extent[3] = {radius, radius, radius};
  for (int i = 0; i < size() && scn->ngeom < scn->maxgeom; ++i) {
    const mjtNum pos[3] = {marks_[i].east, marks_[i].north, -marks_[i].depth};
    mjvGeom* g = scn->geoms + scn->ngeom++;
    mjv_initGeom(g, mjGEOM_SPHERE, extent, pos, nullptr, i == selected_ ? green : red);
    g->category = mjCAT_DECOR;
  }
}

bool ProjectToWindow(const mjvGLCamera& cam, const mjrRect& rect, const mjtNum p[3], double* x,
                     double* y) {
  // camera axes: forward, up, and right = forward x up
  const double f[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  const double u[3] = {cam.up[0], cam.up[1], cam.up[2]};
  const double r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                       f[0] * u[1] - f[1] * u[0]};
  const double d[3] = {p[0] - cam.pos[0], p[1] - cam.pos[1], p[2] - cam.pos[2]};
  const double xc = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
  const double yc = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
  const double zc = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
  double X = xc, Y = yc;
  if (!cam.orthographic) {
    if (zc <= 0) return false;
    X = xc * cam.frustum_near / zc;
    Y = yc * cam.frustum_near / zc;
  }
  const double half_h = 0.5 * (cam.frustum_top - cam.frustum_bottom);
  const double half_w = half_h * rect.width / static_cast<double>(rect.height);
  const double xn = (X - cam.frustum_center) / half_w;
  const double yn = (Y - 0.5 * (cam.frustum_top + cam.frustum_bottom)) / half_h;
  *x = rect.left + 0.5 * (xn + 1) * rect.width;
  *y = rect.bottom + 0.5 * (yn + 1) * rect.height;
  return true;
}

bool UnprojectOrtho(const mjvGLCamera& cam, const mjrRect& rect, double x, double y,
                    mjtNum p[3]) {
  if (!cam.orthographic || rect.width <= 0 || rect.height <= 0) return false;
  const double f[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  const double u[3] = {cam.up[0], cam.up[1], cam.up[2]};
  const double r[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                       f[0] * u[1] - f[1] * u[0]};
  const double half_h = 0.5 * (cam.frustum_top - cam.frustum_bottom);
  const double half_w = half_h * rect.width / static_cast<double>(rect.height);
  const double xn = 2 * (x - rect.left) / rect.width - 1;
  const double yn = 2 * (y - rect.bottom) / rect.height - 1;
  const double xc = cam.frustum_center + xn * half_w;
  const double yc = 0.5 * (cam.frustum_top + cam.frustum_bottom) + yn * half_h;
  for (int i = 0; i < 3; ++i) p[i] = cam.pos[i] + xc * r[i] + yc * u[i];
  return true;
}

bool NavigationMarks::Pick(const mjvGLCamera& cam, const mjrRect& rect, double x, double y,
                           double tolerance) {
  int best = -1;
  double best_d = tolerance;
  for (int i = 0; i < size(); ++i) {
    const mjtNum pos[3] = {marks_[i].east, marks_[i].north, -marks_[i].depth};
    double px, py;
    if (!ProjectToWindow(cam, rect, pos, &px, &py)) continue;
    const double dist = std::hypot(px - x, py - y);
    if (dist < best_d) {
      best_d = dist;
      best = i;
    }
  }
  if (best >= 0) selected_ = best;
  return best >= 0;
}

}  // namespace glider::viewer
