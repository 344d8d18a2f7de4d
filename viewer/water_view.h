// The water in the views: its colour and visibility by depth (light blue-green at the surface,
// dark blue from 200 m), as fog and the background in the isometric view and as the colour by
// depth behind the xz view; the sea surface seen from below (silvery) or above. All of it is
// decor in the mjvScene and GL state (fog, the background's fill): the model and its physics
// are untouched.
#ifndef GLIDER_VIEWER_WATER_VIEW_H_
#define GLIDER_VIEWER_WATER_VIEW_H_

#include <mujoco/mujoco.h>

namespace glider::viewer {

struct WaterLook {
  float rgb[3];
  double visibility_m;  // where the fog has hidden everything
};

// the water seen from depth_m (m, down; above the surface: the air, clear)
WaterLook WaterAt(double depth_m);

// the scene's sea surface height, if it has a `sea_surface` geom
bool SurfaceHeight(const mjModel* m, const mjData* d, double* z);

// the sea surface plane lets the sunlight through: it casts no shadow in this scene (decor
// casts none anyway); the model keeps its geom as it is. MuJoCo 4 only (3.x has no per-geom
// switch)
void LetLightThroughSurface(const mjModel* m, mjvScene* scn);

// the fog of the water around the camera for the next mjr_render (GL state: mjr_makeContext
// sets it once from the model, so every view sets its own)
void SetWaterFog(const WaterLook& look, bool on, mjvScene* scn);

// the sea surface's decor for one view, after mjv_updateScene: a sheet under the surface
// plane (seen from below: silvery; MuJoCo draws a plane's back nearly transparent) or, in a side view
// (the camera's focus focus_distance ahead of it), a bright line two pixels tall. surface_z:
// NaN for none (then nothing).
void AddWaterDecor(const mjvGLCamera& cam, const mjrRect& rect, double focus_distance,
                   double surface_z, mjvScene* scn);

// after mjr_render: the pixels nothing was drawn on take the water's colour, exactly: the
// camera's depth (perspective: the fog's colour, so fogged geoms melt into it), plan_depth
// (plan views), or the depth at each height (side views, with the air above the surface)
void FillWaterBackground(const mjvGLCamera& cam, const mjrRect& rect, double surface_z,
                         double plan_depth);

// a decor geom at the end of the scene (null when it is full), unlit-looking: emission
mjvGeom* AddDecor(int type, const float rgba[4], mjvScene* scn);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_WATER_VIEW_H_
