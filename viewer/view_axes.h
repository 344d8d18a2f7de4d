// Tick labels along the edges of the xz and xy views: depth (down) or north up the left edge,
// distance along the bottom, at round steps (1, 2 or 5 x 10^k m) that follow the zoom.
#ifndef GLIDER_VIEWER_VIEW_AXES_H_
#define GLIDER_VIEWER_VIEW_AXES_H_

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace glider::viewer {

// the smallest 1, 2 or 5 x 10^k not below x (x > 0); 0 for bad input
double NiceStepAtLeast(double x);

// the multiples of step in [lo, hi]
std::vector<double> TickValues(double lo, double hi, double step);

// a tick's label: "400 m", "1.2 km", "-50 m" (FormatDistance's, signed)
std::string FormatTick(double metres);

// one tick drawn: its label and where (window pixels, bottom-up, along the edge)
struct Tick {
  std::string label;
  int pixel;
};
struct ViewTicks {
  std::vector<Tick> horizontal, vertical;
};

// an orthographic view's world axes on screen: the world direction to the right whose
// coordinate the bottom edge labels, the one up the left edge, and the sign that turns the
// vertical coordinate into the label's (-1: depth, z down)
struct AxisFrame {
  double right[3];
  double up[3];
  double up_sign = 1;
};

// ticks for rect seen by cam (orthographic), at least min_px apart
ViewTicks ComputeTicks(const mjvGLCamera& cam, const mjrRect& rect, const AxisFrame& axes,
                       int min_px = 90);
// draws them: marks on the bottom and left edges with their labels, clear of the view's name
// (top left) and scale bar (bottom left)
void DrawTicks(const mjrRect& rect, const ViewTicks& ticks, const mjrContext* con);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_VIEW_AXES_H_
