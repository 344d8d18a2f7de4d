#include "viewer/water_view.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "viewer/views.h"

namespace glider::viewer {

namespace {
constexpr float kSurfaceWater[3] = {0.24f, 0.56f, 0.60f};  // blue-green, sunlit
constexpr float kDeepWater[3] = {0.02f, 0.05f, 0.16f};     // 200 m and below
constexpr float kAir[3] = {0.62f, 0.74f, 0.84f};
constexpr double kDeep = 200;

// a box's orientation from its axes (mjvGeom::mat is row-major, the axes its columns)
void Orient(const double x[3], const double y[3], const double z[3], float mat[9]) {
  for (int i = 0; i < 3; ++i) {
    mat[3 * i] = static_cast<float>(x[i]);
    mat[3 * i + 1] = static_cast<float>(y[i]);
    mat[3 * i + 2] = static_cast<float>(z[i]);
  }
}

void Right(const mjvGLCamera& cam, double r[3]) {
  const float *f = cam.forward, *u = cam.up;
  r[0] = f[1] * u[2] - f[2] * u[1];
  r[1] = f[2] * u[0] - f[0] * u[2];
  r[2] = f[0] * u[1] - f[1] * u[0];
}
}  // namespace

double BackdropDistance(double focus, double zoom_distance, bool side) {
  // a side view's bands stand behind the glider as far as the view is zoomed out; a plan
  // view's lie deep enough for a seabed under the glider to show
  return focus + (side ? zoom_distance : std::max(zoom_distance, 1500.0));
}

WaterLook WaterAt(double depth_m) {
  WaterLook w;
  if (depth_m < 0) {
    std::copy(kAir, kAir + 3, w.rgb);
    w.visibility_m = 2000;
    return w;
  }
  // light falls off fast in the first tens of metres: a square root spreads the colour there
  const double t = std::sqrt(std::min(depth_m, kDeep) / kDeep);
  for (int i = 0; i < 3; ++i) {
    w.rgb[i] = static_cast<float>(kSurfaceWater[i] + t * (kDeepWater[i] - kSurfaceWater[i]));
  }
  w.visibility_m = 60 - 35 * t;  // 60 m in sunlit water, 25 m in the dark
  return w;
}

bool SurfaceHeight(const mjModel* m, const mjData* d, double* z) {
  const int id = mj_name2id(m, mjOBJ_GEOM, "sea_surface");
  if (id < 0) return false;
  *z = d->geom_xpos[3 * id + 2];
  return true;
}

void SetWaterFog(const WaterLook& look, bool on, mjvScene* scn) {
  scn->flags[mjRND_FOG] = on;
  if (!on) return;
  const float rgba[4] = {look.rgb[0], look.rgb[1], look.rgb[2], 1};
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, static_cast<float>(0.08 * look.visibility_m));
  glFogf(GL_FOG_END, static_cast<float>(look.visibility_m));
  glFogfv(GL_FOG_COLOR, rgba);
}

mjvGeom* AddDecor(int type, const float rgba[4], mjvScene* scn) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, type, nullptr, nullptr, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->emission = 1;  // its own colour whatever the lights (they add a little)
  g->specular = 0;
  g->shininess = 0;
  g->reflectance = 0;
  return g;
}

void AddWaterDecor(const mjvGLCamera& cam, const mjrRect& rect, double focus_distance,
                   double zoom_distance, double fovy_deg, double surface_z, mjvScene* scn) {
  double right[3], up[3] = {cam.up[0], cam.up[1], cam.up[2]},
                   fwd[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  Right(cam, right);
  const bool have_surface = std::isfinite(surface_z);
  const double aspect = static_cast<double>(rect.width) / std::max(1, rect.height);
  if (!cam.orthographic) {
    // a wall beyond the fog's end facing the camera: all fog, the water's colour
    const double depth = have_surface ? surface_z - cam.pos[2] : -cam.pos[2];
    const WaterLook look = WaterAt(depth);
    const double at = 1.3 * look.visibility_m;
    const double half_h = at * std::tan(0.5 * fovy_deg * M_PI / 180) * 1.5;
    const float rgba[4] = {look.rgb[0], look.rgb[1], look.rgb[2], 1};
    if (mjvGeom* g = AddDecor(mjGEOM_BOX, rgba, scn)) {
      for (int i = 0; i < 3; ++i) g->pos[i] = static_cast<float>(cam.pos[i] + at * fwd[i]);
      g->size[0] = static_cast<float>(half_h * aspect);
      g->size[1] = static_cast<float>(half_h);
      g->size[2] = 0.05f;
      Orient(right, up, fwd, g->mat);
    }
    if (have_surface) {
      // the surface as a sheet under the plane (a plane is not drawn from below): silvery from
      // underneath, the sea's blue from above
      const bool below = cam.pos[2] < surface_z;
      const float silver[4] = {0.78f, 0.88f, 0.92f, 0.85f}, sea[4] = {0.1f, 0.3f, 0.42f, 0.6f};
      if (mjvGeom* g = AddDecor(mjGEOM_BOX, below ? silver : sea, scn)) {
        g->pos[0] = cam.pos[0];
        g->pos[1] = cam.pos[1];
        g->pos[2] = static_cast<float>(surface_z - 0.03);
        g->size[0] = g->size[1] = static_cast<float>(2 * at);
        g->size[2] = 0.01f;
        if (!below) g->emission = 0.3f;
      }
    }
    return;
  }
  // orthographic: bands of the water's colour by depth behind the focus, a pixel line at the
  // surface; plan views look down at a single band (the water at the glider's depth)
  const double height = cam.frustum_top - cam.frustum_bottom;
  const bool side = std::fabs(fwd[2]) < 0.5;
  const double behind = BackdropDistance(focus_distance, zoom_distance, side);
  const int bands = side ? 32 : 1;
  for (int b = 0; b < bands; ++b) {
    const double y0 = rect.bottom + rect.height * static_cast<double>(b) / bands,
                 y1 = rect.bottom + rect.height * static_cast<double>(b + 1) / bands;
    double p[3];
    PixelToWorld(cam, rect, rect.left + 0.5 * rect.width, 0.5 * (y0 + y1), behind, p);
    const double z = side ? p[2] : cam.pos[2] + focus_distance * fwd[2];  // plan: the focus's
    WaterLook look = WaterAt(have_surface ? surface_z - z : -z);
    // emission plus the lights brighten it: aim a little darker
    const float rgba[4] = {0.7f * look.rgb[0], 0.7f * look.rgb[1], 0.7f * look.rgb[2], 1};
    mjvGeom* g = AddDecor(mjGEOM_BOX, rgba, scn);
    if (!g) return;
    for (int i = 0; i < 3; ++i) g->pos[i] = static_cast<float>(p[i]);
    g->size[0] = static_cast<float>(0.6 * height * aspect + 1);
    g->size[1] = static_cast<float>(0.5 * height / bands * 1.02);
    g->size[2] = 0.05f;
    Orient(right, up, fwd, g->mat);
  }
  if (side && have_surface) {
    const float silver[4] = {0.85f, 0.93f, 0.97f, 1};
    if (mjvGeom* g = AddDecor(mjGEOM_BOX, silver, scn)) {
      double p[3];
      PixelToWorld(cam, rect, rect.left + 0.5 * rect.width, rect.bottom, focus_distance, p);
      for (int i = 0; i < 3; ++i) g->pos[i] = static_cast<float>(p[i]);
      g->pos[2] = static_cast<float>(surface_z);
      g->size[0] = static_cast<float>(0.6 * height * aspect + 1);
      g->size[1] = static_cast<float>(1.0 * height / std::max(1, rect.height));  // 2 px tall
      g->size[2] = 0.05f;
      Orient(right, up, fwd, g->mat);
    }
  }
}

}  // namespace glider::viewer
