// The variables a pilot can plot over time (the paper's Figure 10 and more), each read from the
// pilot-facing state, and the figures that draw the selected ones.
#ifndef GLIDER_VIEWER_PLOT_VARS_H_
#define GLIDER_VIEWER_PLOT_VARS_H_

#include <deque>
#include <utility>

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"

namespace glider::viewer {

struct PlotVariable {
  const char* name;   // as the plot menu shows it
  const char* unit;
  double (*read)(const sim::GliderState&);
};

// depth, pitch, roll, heading, speed, alpha, beta, m_b, bladder, mass position, gamma, rudder
constexpr int kPlotVariables = 12;
const PlotVariable& PlotVariableAt(int i);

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

// draws one figure per selected variable, stacked top to bottom in rect
void DrawPlots(const PlotHistory& history, const int selected[kPlotVariables], const mjrRect& rect,
               const mjrContext* con);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PLOT_VARS_H_
