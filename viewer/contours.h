// Depth contours of a height grid by marching squares: plain numbers in, line segments out.
#ifndef GLIDER_VIEWER_CONTOURS_H_
#define GLIDER_VIEWER_CONTOURS_H_

#include <cstddef>
#include <vector>

namespace glider::viewer {

struct ContourSegment {
  double x0, y0, x1, y1;  // m, the grid's frame
  double level;
};

// a grid of values, row-major from the south-west node (x0, y0): node (r, c) at
// (x0 + c dx, y0 + r dy)
struct ValueGrid {
  int nrow = 0, ncol = 0;
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  std::vector<double> v;
  double at(int r, int c) const { return v[static_cast<size_t>(r) * ncol + c]; }
};

// round levels (1, 2 or 5 x 10^k apart) inside (lo, hi), no more than about max_levels
std::vector<double> ContourLevels(double lo, double hi, int max_levels);

// the segments where the grid crosses each level (saddles split by the cell's mean); a node
// exactly at a level counts as above it, so no segment is doubled
std::vector<ContourSegment> ContourLines(const ValueGrid& g, const std::vector<double>& levels);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_CONTOURS_H_
