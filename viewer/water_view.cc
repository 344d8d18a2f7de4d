#include "viewer/water_view.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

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
}  // namespace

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

void LetLightThroughSurface(const mjModel* m, mjvScene* scn) {
#if mjVERSION_HEADER >= 4000000
  const int id = mj_name2id(m, mjOBJ_GEOM, "sea_surface");
  if (id < 0) return;
  for (int i = 0; i < scn->ngeom; ++i) {
    mjvGeom& g = scn->geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid == id) g.castshadow = 0;
  }
#else  // MuJoCo 3's scene geoms have no shadow switch: the surface's shadow stays
  (void)m, (void)scn;
#endif
}

void SetWaterFog(const WaterLook& look, bool on, mjvScene* scn) {
  scn->flags[mjRND_FOG] = on;
  if (!on) return;
  const float rgba[4] = {look.rgb[0], look.rgb[1], look.rgb[2], 1};
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, static_cast<float>(0.2 * look.visibility_m));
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
                   double surface_z, mjvScene* scn) {
  if (!std::isfinite(surface_z)) return;
  double right[3], up[3] = {cam.up[0], cam.up[1], cam.up[2]},
                   fwd[3] = {cam.forward[0], cam.forward[1], cam.forward[2]};
  CameraRight(cam, right);
  const double height = cam.frustum_top - cam.frustum_bottom;
  const double aspect = static_cast<double>(rect.width) / std::max(1, rect.height);
  if (!cam.orthographic) {
    // the surface as an opaque sheet just under the plane (MuJoCo draws a plane's back at a
    // third of its alpha: nearly nothing):
    // silvery from underneath, the sea's blue from above; out to where the fog hides it
    const bool below = cam.pos[2] < surface_z;
    const double reach = 2 * WaterAt(below ? surface_z - cam.pos[2] : 0).visibility_m;
    const float silver[4] = {0.62f, 0.72f, 0.76f, 1}, sea[4] = {0.08f, 0.24f, 0.33f, 1};
    if (mjvGeom* g = AddDecor(mjGEOM_BOX, below ? silver : sea, scn)) {
      g->pos[0] = cam.pos[0];
      g->pos[1] = cam.pos[1];
      g->pos[2] = static_cast<float>(surface_z - 0.03);
      g->size[0] = g->size[1] = static_cast<float>(reach);
      g->size[2] = 0.01f;
      g->emission = below ? 0.6f : 0.2f;
    }
    return;
  }
  // a side view sees the surface edge-on: a bright line two pixels tall
  if (std::fabs(fwd[2]) > 0.5) return;
  const float silver[4] = {0.85f, 0.93f, 0.97f, 1};
  if (mjvGeom* g = AddDecor(mjGEOM_BOX, silver, scn)) {
    double p[3];
    PixelToWorld(cam, rect, rect.left + 0.5 * rect.width, rect.bottom, focus_distance, p);
    for (int i = 0; i < 3; ++i) g->pos[i] = static_cast<float>(p[i]);
    g->pos[2] = static_cast<float>(surface_z);
    g->size[0] = static_cast<float>(0.6 * height * aspect + 1);
    g->size[1] = static_cast<float>(1.0 * height / std::max(1, rect.height));
    g->size[2] = 0.05f;
    Orient(right, up, fwd, g->mat);
  }
}

void FillWaterBackground(const mjvGLCamera& cam, const mjrRect& rect, double surface_z,
                         double plan_depth) {
  const bool have_surface = std::isfinite(surface_z);
  auto depth_at = [&](double z) { return have_surface ? surface_z - z : -z; };
  // one colour for a perspective or plan view, strips of the colour by depth for a side view
  std::vector<std::pair<double, WaterLook>> rows;  // (y from -1 to 1, the water there)
  const bool side = cam.orthographic && std::fabs(cam.forward[2]) < 0.5;
  if (!side) {
    const double d = cam.orthographic ? plan_depth : depth_at(cam.pos[2]);
    rows = {{-1, WaterAt(d)}, {1, WaterAt(d)}};
  } else {
    constexpr int kStrips = 24;
    for (int i = 0; i <= kStrips; ++i) {
      const double y = rect.bottom + rect.height * static_cast<double>(i) / kStrips;
      double p[3];
      PixelToWorld(cam, rect, rect.left, y, 0, p);
      rows.push_back({-1 + 2.0 * i / kStrips, WaterAt(depth_at(p[2]))});
    }
    // a sharp edge at the surface between the air and the water
    if (have_surface) {
      double px[2];
      const double at[3] = {cam.pos[0], cam.pos[1], surface_z};
      WorldToPixel(cam, rect, at, px);
      const double y = -1 + 2 * (px[1] - rect.bottom) / std::max(1, rect.height);
      if (y > -1 && y < 1) {
        std::vector<std::pair<double, WaterLook>> split;
        for (const auto& r : rows) {
          if (r.first < y) split.push_back(r);
        }
        split.push_back({y, WaterAt(0)});
        split.push_back({y, WaterAt(-1)});
        for (const auto& r : rows) {
          if (r.first > y) split.push_back(r);
        }
        rows = split;
      }
    }
  }
  // where nothing was drawn the depth buffer is still cleared (0: MuJoCo's far, reversed z): a
  // quad forced to depth 0 passes MuJoCo's GEQUAL test there only
  glPushAttrib(GL_ENABLE_BIT | GL_DEPTH_BUFFER_BIT | GL_VIEWPORT_BIT | GL_CURRENT_BIT |
               GL_LIGHTING_BIT);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glViewport(rect.left, rect.bottom, rect.width, rect.height);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GEQUAL);
  glDepthMask(GL_FALSE);
  glDepthRange(0, 0);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP);
  for (const auto& [y, look] : rows) {
    glColor3fv(look.rgb);
    glVertex3f(-1, static_cast<float>(y), 0);
    glVertex3f(1, static_cast<float>(y), 0);
  }
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopAttrib();
}

}  // namespace glider::viewer
