#include "viewer/overlays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/geo_map.h"
#include "viewer/round_off.h"

namespace glider::viewer {

namespace {
// what is printed with so many decimals, without a "-0.00" (round_off.h)
double Tidy(double v, int decimals) { return PrintedZero(v, decimals); }
}  // namespace

void StateText(const sim::GliderState& s, const std::optional<LatLonText>& where,
               std::string* titles, std::string* values) {
  char buf[640];
  *titles = "time\ndepth\nnorth / east\nlat / lon\npitch / roll\nheading\nspeed (water)\n"
            "alpha / beta\nm_b\nbladder\nmass r_rx / roll\nrudder\nu v w (water)\n"
            "ground N E D";
  char latlon[64] = "-";
  if (where) {
    std::snprintf(latlon, sizeof(latlon), "%.5f %c / %.5f %c", std::fabs(where->lat_deg),
                  where->lat_deg >= 0 ? 'N' : 'S', std::fabs(where->lon_deg),
                  where->lon_deg >= 0 ? 'E' : 'W');
  }
  std::snprintf(buf, sizeof(buf),
                "%.1f s\n%.2f m\n%.1f / %.1f m\n%s\n%.2f / %.2f deg\n%.1f deg\n%.3f m/s\n"
                "%.2f / %.2f deg\n%+.3f kg\n%+.0f cc\n%.4f m / %.1f deg\n%.1f deg\n"
                "%.3f %.3f %.3f\n%.3f %.3f %.3f",
                s.t, Tidy(s.depth, 2), Tidy(s.north, 1), Tidy(s.east, 1), latlon,
                Tidy(s.pitch_deg, 2), Tidy(s.roll_deg, 2), Tidy(s.heading_deg, 1),
                Tidy(s.speed, 3), Tidy(s.alpha_deg, 2), Tidy(s.beta_deg, 2), Tidy(s.mb_kg, 3),
                Tidy(s.bladder_cc, 0), Tidy(s.rrx_m, 4), Tidy(s.gamma_deg, 1),
                Tidy(s.rudder_deg, 1), Tidy(s.u, 3), Tidy(s.v, 3), Tidy(s.w, 3),
                Tidy(s.v_north, 3), Tidy(s.v_east, 3), Tidy(s.v_down, 3));
  *values = buf;
}

void MarkText(const sim::GliderState& s, std::string* titles, std::string* values) {
  char buf[256];
  *titles = "selected mark\ntime\ndepth\nnorth / east\npitch / roll\nheading\nspeed\n"
            "alpha / beta\nm_b";
  std::snprintf(buf, sizeof(buf), "\n%.1f s\n%.2f m\n%.1f / %.1f m\n%.2f / %.2f deg\n%.1f deg\n"
                "%.3f m/s\n%.2f / %.2f deg\n%+.3f kg", s.t, Tidy(s.depth, 2),
                Tidy(s.north, 1), Tidy(s.east, 1), Tidy(s.pitch_deg, 2), Tidy(s.roll_deg, 2),
                Tidy(s.heading_deg, 1), Tidy(s.speed, 3), Tidy(s.alpha_deg, 2),
                Tidy(s.beta_deg, 2), Tidy(s.mb_kg, 3));
  *values = buf;
}

void DrawScaleBar(const mjrRect& rect, double metres_per_pixel, const mjrContext* con) {
  if (!(metres_per_pixel > 0) || !std::isfinite(metres_per_pixel)) return;
  const int max_px = std::max(20, rect.width / 4);
  const double length = NiceScaleLength(metres_per_pixel, max_px);
  const int px = static_cast<int>(std::lround(length / metres_per_pixel));
  const int x = rect.left + 12, y = rect.bottom + 10;
  mjr_rectangle({x, y, px, 3}, 1, 1, 1, 0.9f);
  mjr_rectangle({x, y, 2, 9}, 1, 1, 1, 0.9f);
  mjr_rectangle({x + px - 2, y, 2, 9}, 1, 1, 1, 0.9f);
  const std::string label = FormatDistance(length);
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, {x + px + 2, y - 8, 160, 30}, label.c_str(),
              nullptr, con);
}

void DrawErrorBox(const mjrRect& rect, const std::string& message, const mjrContext* con) {
  const int w = std::min(rect.width - 40, 640), h = std::min(rect.height - 40, 160);
  const mjrRect box = {rect.left + (rect.width - w) / 2, rect.bottom + (rect.height - h) / 2, w, h};
  mjr_rectangle({box.left - 3, box.bottom - 3, box.width + 6, box.height + 6}, 0.8f, 0.1f, 0.1f, 1);
  mjr_rectangle(box, 0.15f, 0.05f, 0.05f, 1);
  const std::string text = message + "\n\n(Enter, Esc or a click closes this)";
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, box, "error", text.c_str(), con);
}

}  // namespace glider::viewer
