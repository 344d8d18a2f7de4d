#include "viewer/plot_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace glider::viewer {

namespace {

// the range's bounds as multiples of p holding [min, max] (give or take a hundredth of p: a
// depth of -0.01 m at the start does not add a decade above the surface); how many p it spans
int Snap(double min, double max, double p, double* lo, double* hi) {
  *lo = std::floor(min / p + 0.01) * p;
  *hi = std::ceil(max / p - 0.01) * p;
  return static_cast<int>(std::lround((*hi - *lo) / p));
}

// decimals that show a multiple of step exactly (step 1, 2 or 5 times a power of ten)
int DecimalsFor(double step) {
  return std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
}

}  // namespace

PlotAxis NiceAxis(double min, double max, double min_span, int max_intervals) {
  if (!std::isfinite(min) || !std::isfinite(max)) min = max = 0;
  if (min > max) std::swap(min, max);
  const double span = std::max(min_span, kMinSpanFloor);
  if (max - min < span) {
    const double centre = (min + max) / 2;
    min = centre - span / 2;
    max = centre + span / 2;
  }
  // mjr_figure widens a y range to multiples of the decade of its span: choose one it keeps,
  // 1 to 8 decades wide (7 becomes 8, 9 the next decade: neither splits into round steps)
  double p = std::pow(10.0, std::floor(std::log10(max - min)));
  PlotAxis a;
  int k = Snap(min, max, p, &a.lo, &a.hi);
  if (k == 7) {
    a.hi += p;
    k = 8;
  }
  while (k >= 9) {
    p *= 10;
    k = Snap(min, max, p, &a.lo, &a.hi);
  }
  // steps of 0.1, 0.2, 0.5, 1, 2 or 5 decades that divide the span: as many as the figure has
  // room for, give or take (fewer on a tie), and never a single one when more are possible
  const double steps[] = {0.1, 0.2, 0.5, 1, 2, 5};
  const int room = std::max(2, max_intervals);
  int best = 0, best_score = 0;
  double best_step = k;
  for (double s : steps) {
    const double n = k / s;
    const int m = static_cast<int>(std::lround(n));
    if (m < 2 || std::abs(n - m) > 1e-9) continue;  // the step does not divide the span
    const int score = 2 * std::abs(m - room) + (m > room);
    if (!best || score < best_score) {
      best = m;
      best_score = score;
      best_step = s;
    }
  }
  a.intervals = best ? best : 1;
  a.decimals = DecimalsFor(std::min(best_step, 1.0) * p);
  return a;
}

std::string TickLabel(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  // a value that rounds to zero is "0", whatever side of it the round-off fell
  if (buf[0] == '-' && std::strspn(buf + 1, "0.") == std::strlen(buf + 1)) {
    return std::string(buf + 1);
  }
  return buf;
}

}  // namespace glider::viewer
