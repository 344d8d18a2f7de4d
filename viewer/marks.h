// Navigation marks (the paper's Figure 11): equidistant points along the flown track that keep
// the state recorded there; a click on one selects it.
#ifndef GLIDER_VIEWER_MARKS_H_
#define GLIDER_VIEWER_MARKS_H_

#include <vector>

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"

namespace glider::viewer {

class NavigationMarks {
 public:
  explicit NavigationMarks(double spacing) : spacing_(spacing) {}
  // adds a mark when the track has gone `spacing` metres since the last one
  void Track(const sim::GliderState& s);
  // draws the marks (red, the selected one green) into a scene; radius in metres
  void Draw(double radius, mjvScene* scn) const;
  // selects the mark nearest to window pixel (x, y) (bottom-up) within `tolerance` pixels, for
  // a view rendered with camera `cam` into `rect`; returns whether one was hit
  bool Pick(const mjvGLCamera& cam, const mjrRect& rect, double x, double y, double tolerance);
  // the selected mark's state, or null
  const sim::GliderState* selected() const {
    return selected_ >= 0 ? &marks_[selected_] : nullptr;
  }
  double spacing() const { return spacing_; }
  // how many marks there are
  int size() const { return static_cast<int>(marks_.size()); }

 private:
  double spacing_;
  double travelled_ = 0;
  std::vector<sim::GliderState> marks_;
  sim::GliderState last_;
  bool started_ = false;
  int selected_ = -1;
};

// window pixel (bottom-up) of a world point seen by camera `cam` in `rect`; false if behind it
bool ProjectToWindow(const mjvGLCamera& cam, const mjrRect& rect, const mjtNum p[3], double* x,
                     double* y);
// the inverse for an orthographic camera: the world point under window pixel (x, y) (bottom-up)
// on the camera's plane through its focus; false for a perspective camera
bool UnprojectOrtho(const mjvGLCamera& cam, const mjrRect& rect, double x, double y,
                    mjtNum p[3]);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_MARKS_H_
