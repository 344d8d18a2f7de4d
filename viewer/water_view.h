// The water in the views: its colour and visibility by depth (light blue-green at the surface,
// dark blue from 200 m), as fog and a backdrop in the isometric view and as a band of water
// colour by depth behind the xz view; the sea surface seen from below (silvery) or above.
// All of it is decor in the mjvScene and GL fog state: the model and its physics are untouched.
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

// the fog of the water around the camera for the next mjr_render (GL state: mjr_makeContext
// sets it once from the model, so every view sets its own)
void SetWaterFog(const WaterLook& look, bool on, mjvScene* scn);

// decor for one view, after mjv_updateScene: a backdrop beyond the fog (perspective) or bands
// of water colour by depth behind the focus (orthographic; the focus focus_distance ahead of
// cam, the view zoomed out to zoom_distance), and the sea surface as a sheet (seen from below:
// silvery) or, looked at edge-on, a bright line. surface_z: NaN for none.
void AddWaterDecor(const mjvGLCamera& cam, const mjrRect& rect, double focus_distance,
                   double zoom_distance, double fovy_deg, double surface_z, mjvScene* scn);

// how far from an orthographic camera (its focus this far ahead) its backdrop lies, for a view
// zoomed out to zoom_distance (the far plane must reach past it)
double BackdropDistance(double focus, double zoom_distance, bool side);

// a decor geom at the end of the scene (null when it is full), unlit-looking: emission
mjvGeom* AddDecor(int type, const float rgba[4], mjvScene* scn);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_WATER_VIEW_H_
