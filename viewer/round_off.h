// Values the viewer shows and sets: what is within round-off of zero is zero, so a slider that
// came back to the middle reads 0, not -1.15e-17.
#ifndef GLIDER_VIEWER_ROUND_OFF_H_
#define GLIDER_VIEWER_ROUND_OFF_H_

#include <cmath>

namespace glider::viewer {

// v, or 0 when |v| is below a billionth of `scale` (the range it moves in)
inline double SnapZero(double v, double scale) {
  return std::abs(v) < 1e-9 * std::abs(scale) ? 0.0 : v;
}

// v, or 0 when it prints as zero with this many decimals: "0.00", never "-0.00"
inline double PrintedZero(double v, int decimals) {
  return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
}

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_ROUND_OFF_H_
