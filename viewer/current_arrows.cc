#include "viewer/current_arrows.h"

#include <cmath>

#include "plugin/mujoco/config.h"
#include "plugin/physics/geo.h"
#include "viewer/water_view.h"

namespace glider::viewer {

CurrentField::CurrentField(const mjModel* m, int instance) {
  std::string error;
  const auto config = mujoco::plugin::glider::HydroConfig::FromModel(m, instance, &error);
  if (!config || config->ocean.files.empty()) return;
  // the plugin's own options: OpenShared hands this process one field per set of files
  auto field = ocean::OceanField::OpenShared(config->ocean, &error);
  if (!field) return;
  probe_ = ocean::OceanProbe(field);
  origin_[0] = config->ocean_origin[0];
  origin_[1] = config->ocean_origin[1];
  start_ = config->ocean_start;
}

void CurrentField::Sample(const mjModel* m, const mjData* d, double east, double north,
                          double depth, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = m->opt.wind[i];  // the uniform current
  if (!probe_.active()) return;
  const physics::LatLon ll = physics::LocalToLatLon({origin_[0], origin_[1]}, east, north);
  ocean::OceanSample s;
  std::string error;
  if (!probe_.Sample(start_ + d->time, depth, ll.lat_deg, ll.lon_deg, &s, &error)) return;
  for (int i = 0; i < 3; ++i) out[i] += s.current[i];
}

std::vector<CurrentArrow> CurrentGrid(CurrentField* field, const mjModel* m, const mjData* d,
                                      double east, double north, double depth, double spacing_m,
                                      int n) {
  std::vector<CurrentArrow> out;
  // on a fixed lattice: arrows stay put over ground as the glider moves under them
  const double e0 = std::round(east / spacing_m) * spacing_m,
               n0 = std::round(north / spacing_m) * spacing_m;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double e = e0 + (j - 0.5 * (n - 1)) * spacing_m,
                   no = n0 + (i - 0.5 * (n - 1)) * spacing_m;
      double v[3];
      field->Sample(m, d, e, no, depth, v);
      out.push_back({e, no, v[0], v[1]});
    }
  }
  return out;
}

void ArrowEnds(const CurrentArrow& a, double z, double metres_per_mps, double from[3],
               double to[3]) {
  const double dx = 0.5 * metres_per_mps * a.v_east, dy = 0.5 * metres_per_mps * a.v_north;
  from[0] = a.east - dx, from[1] = a.north - dy, from[2] = z;
  to[0] = a.east + dx, to[1] = a.north + dy, to[2] = z;
}

void AddCurrentArrows(const std::vector<CurrentArrow>& arrows, double z, double metres_per_mps,
                      double width_m, mjvScene* scn) {
  const float rgba[4] = {0.3f, 0.95f, 1.0f, 1};
  for (const CurrentArrow& a : arrows) {
    const double len = metres_per_mps * std::hypot(a.v_east, a.v_north);
    if (len < 0.5 * width_m) continue;  // still water: no arrow
    mjvGeom* g = AddDecor(mjGEOM_ARROW, rgba, scn);
    if (!g) return;
    double from[3], to[3];
    ArrowEnds(a, z, metres_per_mps, from, to);
    mjv_connector(g, mjGEOM_ARROW, width_m, from, to);
  }
}

}  // namespace glider::viewer
