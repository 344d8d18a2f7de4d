#include "viewer/glider_symbol.h"

#include <cmath>

#include "viewer/water_view.h"

namespace glider::viewer {

void AddGliderSymbol(const mjvGLCamera& cam, const double p[3], const double nose[3],
                     double metres_per_pixel, double lift, mjvScene* scn) {
  constexpr double kLengthPx = 44, kWidthPx = 8;
  // the nose in the view's plane: drop its component along the line of sight
  double f[3] = {cam.forward[0], cam.forward[1], cam.forward[2]}, dir[3];
  const double along = nose[0] * f[0] + nose[1] * f[1] + nose[2] * f[2];
  for (int i = 0; i < 3; ++i) dir[i] = nose[i] - along * f[i];
  const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  const double len = kLengthPx * metres_per_pixel, width = kWidthPx * metres_per_pixel;
  double from[3], to[3];
  for (int i = 0; i < 3; ++i) {
    const double d = n > 0.2 ? dir[i] / n : 0;
    // ahead of the glider: the track and its marks behind it stay in sight
    from[i] = p[i] - lift * f[i] + 0.2 * len * d;
    to[i] = p[i] - lift * f[i] + 1.2 * len * d;
  }
  mjvGeom* g = AddDecor(n > 0.2 ? mjGEOM_ARROW : mjGEOM_SPHERE, kSymbolRgba, scn);
  if (!g) return;
  g->emission = 0.4f;  // the lights add the rest: magenta stays magenta
  if (n > 0.2) {
    mjv_connector(g, mjGEOM_ARROW, width, from, to);
  } else {
    for (int i = 0; i < 3; ++i) {
      g->pos[i] = static_cast<float>(from[i]);
      g->size[i] = static_cast<float>(width);
    }
  }
}

}  // namespace glider::viewer
