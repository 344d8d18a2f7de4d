#include "viewer/contours.h"

#include <cmath>

#include "viewer/view_axes.h"

namespace glider::viewer {

std::vector<double> ContourLevels(double lo, double hi, int max_levels) {
  if (!(hi > lo) || max_levels < 1) return {};
  const double step = NiceStepAtLeast((hi - lo) / max_levels);
  std::vector<double> out;
  for (double v : TickValues(lo, hi, step)) {
    if (v > lo && v < hi) out.push_back(v);
  }
  return out;
}

std::vector<ContourSegment> ContourLines(const ValueGrid& g, const std::vector<double>& levels) {
  std::vector<ContourSegment> out;
  for (int r = 0; r + 1 < g.nrow; ++r) {
    for (int c = 0; c + 1 < g.ncol; ++c) {
      // corners counter-clockwise from the south-west; edge k joins corner k and k + 1
      const double v[4] = {g.at(r, c), g.at(r, c + 1), g.at(r + 1, c + 1), g.at(r + 1, c)};
      const double x[4] = {g.x0 + c * g.dx, g.x0 + (c + 1) * g.dx, g.x0 + (c + 1) * g.dx,
                           g.x0 + c * g.dx};
      const double y[4] = {g.y0 + r * g.dy, g.y0 + r * g.dy, g.y0 + (r + 1) * g.dy,
                           g.y0 + (r + 1) * g.dy};
      if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) &&
            std::isfinite(v[3]))) {
        continue;
      }
      for (double level : levels) {
        double px[4], py[4];
        int n = 0;
        for (int k = 0; k < 4; ++k) {
          const int j = (k + 1) % 4;
          const bool a = v[k] >= level, b = v[j] >= level;
          if (a == b) continue;
          const double t = (level - v[k]) / (v[j] - v[k]);
          px[n] = x[k] + t * (x[j] - x[k]);
          py[n] = y[k] + t * (y[j] - y[k]);
          ++n;
        }
        if (n == 2) {
          out.push_back({px[0], py[0], px[1], py[1], level});
        } else if (n == 4) {
          // a saddle: corner 0 joins the centre when they are on the same side, and the lines
          // then cut off corners 1 and 3; else they cut off corners 0 and 2
          const double mean = 0.25 * (v[0] + v[1] + v[2] + v[3]);
          const bool joined = (mean >= level) == (v[0] >= level);
          if (joined) {
            out.push_back({px[0], py[0], px[1], py[1], level});
            out.push_back({px[2], py[2], px[3], py[3], level});
          } else {
            out.push_back({px[3], py[3], px[0], py[0], level});
            out.push_back({px[1], py[1], px[2], py[2], level});
          }
        }
      }
    }
  }
  return out;
}

}  // namespace glider::viewer
