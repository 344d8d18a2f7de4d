// The variables a pilot can plot over time (the paper's Figure 10 and more), each read from the
// pilot-facing state, and the figures that draw the selected ones.
#ifndef GLIDER_VIEWER_PLOT_VARS_H_
#define GLIDER_VIEWER_PLOT_VARS_H_

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"
#include "viewer/plot_axis.h"

namespace glider::viewer {

struct PlotVariable {
  // how the y axis runs: up, down (depth, as the xz view shows it), or a compass angle
  // (unwrapped from the first sample shown, so a turn through north is no sawtooth; labelled
  // 0 to 360)
  enum class Axis { kUp, kDown, kCompass };
  const char* name;   // as the plot menu shows it
  const char* unit;
  double (*read)(const sim::GliderState&);
  double min_span;    // the narrowest y range shown: a steady value is a flat line, not noise
  Axis axis;
};

// depth, pitch, roll, heading, speed, alpha, beta, m_b, bladder, mass position, gamma, rudder
constexpr int kPlotVariables = 12;
const PlotVariable& PlotVariableAt(int i);

// the y values a figure draws for samples[first..]: depth negated (so it grows downward),
// a compass angle unwrapped
std::vector<double> PlotValues(const PlotVariable& v, const std::deque<sim::GliderState>& samples,
                               size_t first);
// the value a tick at y stands for (what its label shows)
double TickValue(const PlotVariable& v, double y);

// one sample a simulated second, the newest last, at most `capacity` (the plots show the last
// mjMAXLINEPNT)
class PlotHistory {
 public:
  explicit PlotHistory(size_t capacity = 1000) : capacity_(capacity) {}
  // adds s if a second has passed since the last sample (or time went back: a reset)
  void Add(const sim::GliderState& s);
  const std::deque<sim::GliderState>& samples() const { return samples_; }
  void Clear() { samples_.clear(); }

 private:
  size_t capacity_;
  std::deque<sim::GliderState> samples_;
};

// a figure as drawn: which variable, where (window pixels, bottom-up), its y axis as plotted,
// and the labels of its top and bottom ticks
struct PlotFigure {
  int variable;
  mjrRect rect;
  PlotAxis axis;
  std::string top_label, bottom_label;
};

// figures are at least this tall (title, curve and tick labels readable); more selected than
// fit are left out, the last in menu order first, and named under the plots: a pilot glancing
// at the plots in flight should not have to page through them
constexpr int kMinFigureHeight = 90;
// how many figures fit a plot area this tall
int FiguresThatFit(int height);

// draws one figure per selected variable (as many as fit), stacked top to bottom in rect;
// returns them, and the selected ones left out in `left_out`
std::vector<PlotFigure> DrawPlots(const PlotHistory& history, const int selected[kPlotVariables],
                                  const mjrRect& rect, const mjrContext* con,
                                  std::vector<int>* left_out);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PLOT_VARS_H_
