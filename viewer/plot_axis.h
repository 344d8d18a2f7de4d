// The y axis of a plot: a range that holds the data with round bounds, split into round steps,
// and tick labels with as many decimals as the step needs (never "4e+02").
#ifndef GLIDER_VIEWER_PLOT_AXIS_H_
#define GLIDER_VIEWER_PLOT_AXIS_H_

#include <string>

namespace glider::viewer {

struct PlotAxis {
  double lo = 0, hi = 1;  // the range shown
  int intervals = 1;      // grid steps between lo and hi (mjvFigure gridsize[1] - 1)
  int decimals = 0;       // the tick labels' decimals
  double step() const { return (hi - lo) / intervals; }
};

// a range holding [min, max] (at least min_span wide) whose bounds are multiples of the decade of
// its span, the rounding mjr_figure applies itself, so the figure keeps it as it is; split into
// about max_intervals (>= 2) steps of 1, 2 or 5 times a power of ten
constexpr double kMinSpanFloor = 1e-6;
PlotAxis NiceAxis(double min, double max, double min_span, int max_intervals);

// a tick label: the value with the axis' decimals, and "0" rather than "-0"
std::string TickLabel(double value, int decimals);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PLOT_AXIS_H_
