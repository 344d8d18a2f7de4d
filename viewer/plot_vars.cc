#include "viewer/plot_vars.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/text_fit.h"

namespace glider::viewer {

namespace {

using S = sim::GliderState;
using A = PlotVariable::Axis;
const PlotVariable kVariables[kPlotVariables] = {
    {"depth", "m", [](const S& s) { return s.depth; }, 2, A::kDown},
    {"pitch", "deg", [](const S& s) { return s.pitch_deg; }, 2, A::kUp},
    {"roll", "deg", [](const S& s) { return s.roll_deg; }, 2, A::kUp},
    {"heading", "deg", [](const S& s) { return s.heading_deg; }, 2, A::kCompass},
    {"speed", "m/s", [](const S& s) { return s.speed; }, 0.02, A::kUp},
    {"alpha", "deg", [](const S& s) { return s.alpha_deg; }, 1, A::kUp},
    {"beta", "deg", [](const S& s) { return s.beta_deg; }, 1, A::kUp},
    {"m_b", "kg", [](const S& s) { return s.mb_kg; }, 0.02, A::kUp},
    {"bladder", "cc", [](const S& s) { return s.bladder_cc; }, 20, A::kUp},
    {"mass position", "m", [](const S& s) { return s.rrx_m; }, 0.002, A::kUp},
    {"gamma", "deg", [](const S& s) { return s.gamma_deg; }, 2, A::kUp},
    {"rudder", "deg", [](const S& s) { return s.rudder_deg; }, 2, A::kUp},
};

double Wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0 ? w + 360 : w;
}

// the bottom figure also carries the time axis labels: their room below it
constexpr int kAxisRoom = 36;
// the line naming the plots left out
constexpr int kNoteRoom = 22;
// pixels between grid lines at the least (labels do not touch)
constexpr int kMinGridPx = 22;

}  // namespace

const PlotVariable& PlotVariableAt(int i) { return kVariables[i]; }

std::vector<double> PlotValues(const PlotVariable& v, const std::deque<sim::GliderState>& samples,
                               size_t first) {
  std::vector<double> y;
  for (size_t k = first; k < samples.size(); ++k) {
    const double x = v.read(samples[k]);
    switch (v.axis) {
      case A::kUp: y.push_back(x); break;
      case A::kDown: y.push_back(-x); break;
      case A::kCompass:
        // each step the short way round from the last: a turn through north stays continuous
        y.push_back(y.empty() ? Wrap360(x) : y.back() + std::remainder(x - y.back(), 360.0));
        break;
    }
  }
  return y;
}

double TickValue(const PlotVariable& v, double y) {
  switch (v.axis) {
    case A::kDown: return -y;
    case A::kCompass: return Wrap360(y);
    default: return y;
  }
}

void PlotHistory::Add(const sim::GliderState& s) {
  if (!samples_.empty() && s.t < samples_.back().t) samples_.clear();  // a reset or restart
  if (!samples_.empty() && s.t < samples_.back().t + 1) return;
  samples_.push_back(s);
  while (samples_.size() > capacity_) samples_.pop_front();
}

int FiguresThatFit(int height) { return std::max(1, (height - kAxisRoom) / kMinFigureHeight); }

std::vector<PlotFigure> DrawPlots(const PlotHistory& history, const int selected[kPlotVariables],
                                  const mjrRect& rect, const mjrContext* con,
                                  std::vector<int>* left_out) {
  std::vector<PlotFigure> figures;
  left_out->clear();
  std::vector<int> chosen;
  for (int i = 0; i < kPlotVariables; ++i) {
    if (selected[i]) chosen.push_back(i);
  }
  if (chosen.empty() || rect.height < 20) return figures;
  mjrRect area = rect;
  if (static_cast<int>(chosen.size()) > FiguresThatFit(area.height)) {
    area.bottom += kNoteRoom;
    area.height -= kNoteRoom;
    const size_t fit = FiguresThatFit(area.height);
    left_out->assign(chosen.begin() + fit, chosen.end());
    chosen.resize(fit);
    std::string note = "room for " + std::to_string(fit) + ", not shown:";
    for (size_t k = 0; k < left_out->size(); ++k) {
      note += std::string(k ? ", " : " ") + kVariables[(*left_out)[k]].name;
    }
    note = ClipText(note, rect.width - 20, con);  // the overlay's padding
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {rect.left, rect.bottom, rect.width, kNoteRoom},
                note.c_str(), nullptr, con);
  }
  const int count = static_cast<int>(chosen.size());
  const int h = (area.height - kAxisRoom) / count;
  const int pad = con->charHeight / 2;  // mjr_figure's padding
  // mjvFigure is large: keep one and refill it for each variable
  static mjvFigure fig;
  const auto& samples = history.samples();
  const int n = static_cast<int>(std::min<size_t>(samples.size(), mjMAXLINEPNT));
  const size_t first = samples.size() - n;
  for (int slot = 0; slot < count; ++slot) {
    const int i = chosen[slot];
    const PlotVariable& v = kVariables[i];
    const std::vector<double> y = PlotValues(v, samples, first);
    mjv_defaultFigure(&fig);
    std::snprintf(fig.title, sizeof(fig.title), "%s (%s)", v.name, v.unit);
    // time labels under the last figure only: the others keep their height for the curve
    const bool bottom = slot == count - 1;
    std::snprintf(fig.xlabel, sizeof(fig.xlabel), "%s", bottom ? "time (s)" : "");
    std::snprintf(fig.xformat, sizeof(fig.xformat), "%%.0f");
    fig.flg_ticklabel[0] = bottom;
    fig.figurergba[3] = 0.6f;
    fig.linergb[0][0] = 1.0f;
    fig.linergb[0][1] = 0.25f + 0.06f * i;
    fig.linergb[0][2] = 0.2f;
    fig.linepnt[0] = n;
    double lo = 0, hi = 0;
    for (int k = 0; k < n; ++k) {
      fig.linedata[0][2 * k] = static_cast<float>(samples[first + k].t);
      fig.linedata[0][2 * k + 1] = static_cast<float>(y[k]);
      lo = k ? std::min(lo, y[k]) : y[k];
      hi = k ? std::max(hi, y[k]) : y[k];
    }
    const int top = area.bottom + area.height - slot * h;
    const mjrRect r = {area.left, bottom ? area.bottom : top - h, area.width,
                       bottom ? top - area.bottom : h};
    const PlotAxis axis =
        NiceAxis(lo, hi, v.min_span, std::max(2, (h - 2 * con->charHeight) / kMinGridPx));
    // the range a hundredth of a decade inside its bounds: mjr_figure's own rounding (to the
    // decade of the span, in floats) then lands on them, never a decade beyond
    const double decade = std::pow(10.0, std::floor(std::log10(axis.hi - axis.lo)));
    fig.range[1][0] = static_cast<float>(axis.lo + 0.01 * decade);
    fig.range[1][1] = static_cast<float>(axis.hi - 0.01 * decade);
    fig.flg_extend = 0;
    fig.range[0][0] = fig.range[0][1] = 0;  // time: the samples' own span
    fig.gridsize[1] = axis.intervals + 1;
    // mjr_figure formats its ticks with printf and cannot flip or wrap them: it draws blanks
    // as wide as ours, and the labels go on top
    std::vector<std::string> labels;
    std::string widest;
    for (int k = 0; k <= axis.intervals; ++k) {
      labels.push_back(TickLabel(TickValue(v, axis.lo + k * axis.step()), axis.decimals));
      if (TextWidth(labels.back(), con) > TextWidth(widest, con)) widest = labels.back();
    }
    std::snprintf(fig.yformat, sizeof(fig.yformat), " ");
    std::snprintf(fig.minwidth, sizeof(fig.minwidth), "%s", widest.c_str());
    mjr_figure(r, &fig, con);
    const int right = fig.xaxispixel[0] - pad;
    for (int k = 0; k <= axis.intervals; ++k) {
      const int w = TextWidth(labels[k], con);
      const int at = fig.yaxispixel[0] +
                     (fig.yaxispixel[1] - fig.yaxispixel[0]) * k / axis.intervals;
      mjr_label({right - w, at - con->charHeight / 2, w, con->charHeight}, mjFONT_NORMAL,
                labels[k].c_str(), 0, 0, 0, 0, fig.textrgb[0], fig.textrgb[1], fig.textrgb[2],
                con);
    }
    figures.push_back({i, r, axis, labels.back(), labels.front()});
  }
  return figures;
}

}  // namespace glider::viewer
