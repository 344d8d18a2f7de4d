#include "viewer/plot_vars.h"

#include <cstdio>

namespace glider::viewer {

namespace {

using S = sim::GliderState;
const PlotVariable kVariables[kPlotVariables] = {
    {"depth", "m", [](const S& s) { return s.depth; }},
    {"pitch", "deg", [](const S& s) { return s.pitch_deg; }},
    {"roll", "deg", [](const S& s) { return s.roll_deg; }},
    {"heading", "deg", [](const S& s) { return s.heading_deg; }},
    {"speed", "m/s", [](const S& s) { return s.speed; }},
    {"alpha", "deg", [](const S& s) { return s.alpha_deg; }},
    {"beta", "deg", [](const S& s) { return s.beta_deg; }},
    {"m_b", "kg", [](const S& s) { return s.mb_kg; }},
    {"bladder", "cc", [](const S& s) { return s.bladder_cc; }},
    {"mass position", "m", [](const S& s) { return s.rrx_m; }},
    {"gamma", "deg", [](const S& s) { return s.gamma_deg; }},
    {"rudder", "deg", [](const S& s) { return s.rudder_deg; }},
};

}  // namespace

const PlotVariable& PlotVariableAt(int i) { return kVariables[i]; }

void PlotHistory::Add(const sim::GliderState& s) {
  if (!samples_.empty() && s.t < samples_.back().t) samples_.clear();  // a reset or restart
  if (!samples_.empty() && s.t < samples_.back().t + 1) return;
  samples_.push_back(s);
  while (samples_.size() > capacity_) samples_.pop_front();
}

void DrawPlots(const PlotHistory& history, const int selected[kPlotVariables], const mjrRect& rect,
               const mjrContext* con) {
  int count = 0;
  for (int i = 0; i < kPlotVariables; ++i) count += selected[i] != 0;
  if (count == 0 || rect.height < 20) return;
  // the bottom figure also carries the time axis labels: give it their room on top
  constexpr int kAxisRoom = 36;
  const int h = (rect.height - kAxisRoom) / count;
  // mjvFigure is large: keep one and refill it for each variable
  static mjvFigure fig;
  int slot = 0;
  const auto& samples = history.samples();
  const int n = static_cast<int>(std::min<size_t>(samples.size(), mjMAXLINEPNT));
  const size_t first = samples.size() - n;
  for (int i = 0; i < kPlotVariables; ++i) {
    if (!selected[i]) continue;
    const PlotVariable& v = kVariables[i];
    mjv_defaultFigure(&fig);
    std::snprintf(fig.title, sizeof(fig.title), "%s (%s)", v.name, v.unit);
    // time labels under the last figure only: the others keep their height for the curve
    const bool bottom = slot == count - 1;
    std::snprintf(fig.xlabel, sizeof(fig.xlabel), "%s", bottom ? "time (s)" : "");
    fig.flg_ticklabel[0] = bottom;
    fig.gridsize[1] = 3;
    fig.flg_extend = 1;
    fig.figurergba[3] = 0.6f;
    fig.linergb[0][0] = 1.0f;
    fig.linergb[0][1] = 0.25f + 0.06f * i;
    fig.linergb[0][2] = 0.2f;
    fig.linepnt[0] = n;
    for (int k = 0; k < n; ++k) {
      fig.linedata[0][2 * k] = static_cast<float>(samples[first + k].t);
      fig.linedata[0][2 * k + 1] = static_cast<float>(v.read(samples[first + k]));
    }
    const int top = rect.bottom + rect.height - slot * h;
    const int height = bottom ? top - rect.bottom : h;
    mjr_figure({rect.left, top - height, rect.width, height}, &fig, con);
    ++slot;
  }
}

}  // namespace glider::viewer
