#include "viewer/view_axes.h"

#include <algorithm>
#include <cmath>

#include "viewer/geo_map.h"
#include "viewer/views.h"

namespace glider::viewer {

double NiceStepAtLeast(double x) {
  if (!(x > 0) || !std::isfinite(x)) return 0;
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    // a hair of slack: 0.3 / 0.1 must not round to 2.9999 and skip the 5
    if (m * decade >= x * (1 - 1e-9)) return m * decade;
  }
  return 10 * decade;
}

std::vector<double> TickValues(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0) || !(hi >= lo) || (hi - lo) / step > 1000) return out;
  for (double k = std::ceil(lo / step); k * step <= hi; ++k) {
    out.push_back(k * step == 0 ? 0 : k * step);  // no "-0 m"
  }
  return out;
}

std::string FormatTick(double metres) {
  if (std::fabs(metres) < 1e-9) return "0 m";
  return (metres < 0 ? "-" : "") + FormatDistance(std::fabs(metres));
}

namespace {
double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// ticks of the world coordinate along dir as a pixel goes from a to b (the same other pixel)
std::vector<Tick> Along(const mjvGLCamera& cam, const mjrRect& rect, const double dir[3],
                        double sign, bool horizontal, int min_px) {
  const int n = horizontal ? rect.width : rect.height;
  const int start = horizontal ? rect.left : rect.bottom;
  double p0[3], p1[3];
  const double cx = rect.left + 0.5 * rect.width, cy = rect.bottom + 0.5 * rect.height;
  PixelToWorld(cam, rect, horizontal ? start : cx, horizontal ? cy : start, 0, p0);
  PixelToWorld(cam, rect, horizontal ? start + n : cx, horizontal ? cy : start + n, 0, p1);
  const double c0 = sign * Dot(p0, dir), c1 = sign * Dot(p1, dir);
  const double per_px = (c1 - c0) / std::max(1, n);
  std::vector<Tick> out;
  if (!(std::fabs(per_px) > 0)) return out;
  const double step = NiceStepAtLeast(std::fabs(per_px) * min_px);
  for (double v : TickValues(std::min(c0, c1), std::max(c0, c1), step)) {
    out.push_back({FormatTick(v), start + static_cast<int>(std::lround((v - c0) / per_px))});
  }
  return out;
}
}  // namespace

ViewTicks ComputeTicks(const mjvGLCamera& cam, const mjrRect& rect, const AxisFrame& axes,
                       int min_px) {
  return {Along(cam, rect, axes.right, 1, true, min_px),
          Along(cam, rect, axes.up, axes.up_sign, false, min_px / 2)};
}

void DrawTicks(const mjrRect& rect, const ViewTicks& ticks, const mjrContext* con) {
  constexpr int kCharPx = 8;  // mjFONT_NORMAL at 100 %
  // the scale bar and its label take the bottom-left quarter's strip
  const int bar_end = rect.left + 12 + std::max(20, rect.width / 4) + 70;
  for (const Tick& t : ticks.horizontal) {
    mjr_rectangle({t.pixel, rect.bottom, 1, 8}, 1, 1, 1, 0.8f);
    const int w = kCharPx * static_cast<int>(t.label.size()) + 12;
    if (t.pixel - w / 2 < bar_end || t.pixel + w / 2 > rect.left + rect.width) continue;
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {t.pixel - w / 2, rect.bottom + 4, w + 20, 30},
                t.label.c_str(), nullptr, con);
  }
  for (const Tick& t : ticks.vertical) {
    mjr_rectangle({rect.left, t.pixel, 8, 1}, 1, 1, 1, 0.8f);
    if (t.pixel < rect.bottom + 45 || t.pixel > rect.bottom + rect.height - 40) continue;
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {rect.left + 6, t.pixel - 14, 120, 30},
                t.label.c_str(), nullptr, con);
  }
}

}  // namespace glider::viewer
