// The seabed in the views: its height under any point (the scene's `seabed` plane or the
// bathymetry height field --ocean adds), its profile under the xz view's plane (seen edge-on a
// plane is a line), and depth contours of a bathymetry on the plan views.
#ifndef GLIDER_VIEWER_SEABED_VIEW_H_
#define GLIDER_VIEWER_SEABED_VIEW_H_

#include <optional>
#include <vector>

#include <mujoco/mujoco.h>

#include "viewer/contours.h"

namespace glider::viewer {

class SeabedView {
 public:
  // finds the model's `seabed` geom (none: nothing is drawn); a height field's depth contours
  // are traced once, here, below the surface at surface_z
  SeabedView(const mjModel* m, double surface_z);
  bool present() const { return geom_ >= 0; }
  // the seabed's height at (x, y), world m; nullopt off its extent
  std::optional<double> HeightAt(const mjModel* m, const mjData* d, double x, double y) const;
  // side views: sand from the seabed down to the view's bottom edge, in the plane through the
  // camera's focus (just behind it, so the glider stays in front)
  void AddProfile(const mjModel* m, const mjData* d, const mjvGLCamera& cam, const mjrRect& rect,
                  double focus_distance, mjvScene* scn) const;
  // plan views: the contours inside the view as lines width_m wide, coloured by depth, at
  // height z (between the camera and the seabed); how many segments were drawn
  int AddContours(const mjvGLCamera& cam, const mjrRect& rect, double width_m, double z,
                  mjvScene* scn) const;
  const std::vector<double>& contour_depths() const { return depths_; }  // positive down
  double contour_step() const { return depths_.size() > 1 ? depths_[1] - depths_[0] : 0; }

 private:
  int geom_ = -1;
  std::vector<ContourSegment> contours_;  // world x, y; level = depth
  std::vector<double> depths_;
  double min_depth_ = 0, max_depth_ = 0;
};

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_SEABED_VIEW_H_
