#include "viewer/seabed_view.h"

#include <algorithm>
#include <cmath>

#include "viewer/views.h"
#include "viewer/water_view.h"

namespace glider::viewer {

namespace {
constexpr int kMaxContourNodes = 256;  // per side: a coarser grid keeps the segments few
}

SeabedView::SeabedView(const mjModel* m, double surface_z) {
  geom_ = mj_name2id(m, mjOBJ_GEOM, "seabed");
  if (geom_ < 0 || m->geom_type[geom_] != mjGEOM_HFIELD) return;
  // the height field as laid out (sim/bathymetry_spec.h): unrotated, nodes from -size to
  // +size, elevation pos_z + data * size[2]
  const int h = m->geom_dataid[geom_];
  const int nrow = m->hfield_nrow[h], ncol = m->hfield_ncol[h];
  const mjtNum* size = m->hfield_size + 4 * h;
  const mjtNum* pos = m->geom_pos + 3 * geom_;
  const float* data = m->hfield_data + m->hfield_adr[h];
  const int stride = std::max(1, std::max(nrow, ncol) / kMaxContourNodes);
  ValueGrid g;
  g.nrow = (nrow - 1) / stride + 1;
  g.ncol = (ncol - 1) / stride + 1;
  g.dx = 2 * size[0] / std::max(1, ncol - 1) * stride;
  g.dy = 2 * size[1] / std::max(1, nrow - 1) * stride;
  g.x0 = pos[0] - size[0];
  g.y0 = pos[1] - size[1];
  g.v.resize(static_cast<size_t>(g.nrow) * g.ncol);
  for (int r = 0; r < g.nrow; ++r) {
    for (int c = 0; c < g.ncol; ++c) {
      const double z = pos[2] + data[r * stride * ncol + c * stride] * size[2];
      g.v[static_cast<size_t>(r) * g.ncol + c] = surface_z - z;  // depth
    }
  }
  const auto [lo, hi] = std::minmax_element(g.v.begin(), g.v.end());
  min_depth_ = *lo;
  max_depth_ = *hi;
  depths_ = ContourLevels(std::max(0.0, min_depth_), max_depth_, 12);
  contours_ = ContourLines(g, depths_);
}

std::optional<double> SeabedView::HeightAt(const mjModel* m, const mjData* d, double x,
                                           double y) const {
  if (geom_ < 0) return std::nullopt;
  const mjtNum* p = d->geom_xpos + 3 * geom_;
  const mjtNum* R = d->geom_xmat + 9 * geom_;
  if (m->geom_type[geom_] == mjGEOM_PLANE) {
    // through p with normal R's third column
    const double nx = R[2], ny = R[5], nz = R[8];
    if (std::fabs(nz) < 1e-6) return std::nullopt;
    return p[2] - (nx * (x - p[0]) + ny * (y - p[1])) / nz;
  }
  if (m->geom_type[geom_] != mjGEOM_HFIELD) return std::nullopt;
  const int h = m->geom_dataid[geom_];
  const int nrow = m->hfield_nrow[h], ncol = m->hfield_ncol[h];
  const mjtNum* size = m->hfield_size + 4 * h;
  const double u = (x - p[0] + size[0]) / (2 * size[0]) * (ncol - 1);
  const double v = (y - p[1] + size[1]) / (2 * size[1]) * (nrow - 1);
  if (!(u >= 0 && v >= 0 && u <= ncol - 1 && v <= nrow - 1)) return std::nullopt;
  const int c = std::min(static_cast<int>(u), ncol - 2), r = std::min(static_cast<int>(v), nrow - 2);
  const double fu = u - c, fv = v - r;
  const float* data = m->hfield_data + m->hfield_adr[h];
  auto at = [&](int rr, int cc) { return static_cast<double>(data[rr * ncol + cc]); };
  const double e = (1 - fv) * ((1 - fu) * at(r, c) + fu * at(r, c + 1)) +
                   fv * ((1 - fu) * at(r + 1, c) + fu * at(r + 1, c + 1));
  return p[2] + e * size[2];
}

void SeabedView::AddProfile(const mjModel* m, const mjData* d, const mjvGLCamera& cam,
                            const mjrRect& rect, double focus_distance, mjvScene* scn) const {
  if (geom_ < 0) return;
  constexpr int kColumns = 64;
  const float sand[4] = {0.45f, 0.38f, 0.24f, 1};
  const double mpp = (cam.frustum_top - cam.frustum_bottom) / std::max(1, rect.height);
  double bottom[3];
  PixelToWorld(cam, rect, rect.left, rect.bottom, focus_distance, bottom);
  const double col_px = static_cast<double>(rect.width) / kColumns;
  for (int i = 0; i < kColumns; ++i) {
    double p[3];
    PixelToWorld(cam, rect, rect.left + (i + 0.5) * col_px, rect.bottom, focus_distance + 0.5, p);
    const std::optional<double> z = HeightAt(m, d, p[0], p[1]);
    if (!z || *z <= bottom[2]) continue;
    mjvGeom* g = AddDecor(mjGEOM_BOX, sand, scn);
    if (!g) return;
    // a column as wide as its share of the view, from the seabed to the bottom edge
    const double half_h = 0.5 * (*z - bottom[2]);
    g->pos[0] = static_cast<float>(p[0]);
    g->pos[1] = static_cast<float>(p[1]);
    g->pos[2] = static_cast<float>(bottom[2] + half_h);
    double right[3];
    CameraRight(cam, right);
    g->size[0] = static_cast<float>(0.5 * col_px * mpp * 1.05);
    g->size[1] = 0.05f;
    g->size[2] = static_cast<float>(half_h);
    // x along the view's right, z up
    const double n = std::max(1e-9, std::hypot(right[0], right[1]));
    const float cx = static_cast<float>(right[0] / n), cy = static_cast<float>(right[1] / n);
    const float mat[9] = {cx, -cy, 0, cy, cx, 0, 0, 0, 1};
    std::copy(mat, mat + 9, g->mat);
  }
}

int SeabedView::AddContours(const mjvGLCamera& cam, const mjrRect& rect, double width_m,
                            double z, mjvScene* scn) const {
  if (contours_.empty()) return 0;
  double lo[3], hi[3];
  PixelToWorld(cam, rect, rect.left, rect.bottom, 0, lo);
  PixelToWorld(cam, rect, rect.left + rect.width, rect.bottom + rect.height, 0, hi);
  const double xmin = std::min(lo[0], hi[0]), xmax = std::max(lo[0], hi[0]),
               ymin = std::min(lo[1], hi[1]), ymax = std::max(lo[1], hi[1]);
  int n = 0;
  const double span = std::max(1e-9, max_depth_ - std::max(0.0, min_depth_));
  for (const ContourSegment& s : contours_) {
    if (std::max(s.x0, s.x1) < xmin || std::min(s.x0, s.x1) > xmax ||
        std::max(s.y0, s.y1) < ymin || std::min(s.y0, s.y1) > ymax) {
      continue;
    }
    // shallow yellow to deep magenta
    const float t = static_cast<float>((s.level - std::max(0.0, min_depth_)) / span);
    const float rgba[4] = {1.0f, 0.9f - 0.7f * t, 0.35f + 0.45f * t, 1};
    mjvGeom* g = AddDecor(mjGEOM_LINE, rgba, scn);
    if (!g) break;
    const mjtNum a[3] = {s.x0, s.y0, z}, b[3] = {s.x1, s.y1, z};
    mjv_connector(g, mjGEOM_LINE, width_m, a, b);
    ++n;
  }
  return n;
}

}  // namespace glider::viewer
