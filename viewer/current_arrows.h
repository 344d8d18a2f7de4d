// The current on the map: the water's velocity at the glider's depth on a grid around it, as
// the plugin computes it (the uniform current opt.wind, plus an ocean file's, read through the
// same plugin config and ocean library, so nothing of the file's reading is repeated here).
#ifndef GLIDER_VIEWER_CURRENT_ARROWS_H_
#define GLIDER_VIEWER_CURRENT_ARROWS_H_

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "plugin/ocean/ocean_field.h"

namespace glider::viewer {

// one arrow: where (world east, north) and the water's horizontal velocity there (m/s)
struct CurrentArrow {
  double east, north;
  double v_east, v_north;
};

class CurrentField {
 public:
  // the plugin instance's ocean file, if its config names one (a config it cannot open leaves
  // the uniform current alone; the flight itself reports that)
  CurrentField(const mjModel* m, int instance);
  bool has_file() const { return probe_.active(); }
  // the water's velocity (east, north, up) at a point and depth now
  void Sample(const mjModel* m, const mjData* d, double east, double north, double depth,
              double out[3]);

 private:
  ocean::OceanProbe probe_;
  double origin_[2] = {0, 0};
  double start_ = 0;
};

// arrows on an n x n grid spacing_m apart centred on (east, north), at depth
std::vector<CurrentArrow> CurrentGrid(CurrentField* field, const mjModel* m, const mjData* d,
                                      double east, double north, double depth, double spacing_m,
                                      int n);

// an arrow's ends at height z, centred on its grid point, metres_per_mps long per m/s
void ArrowEnds(const CurrentArrow& a, double z, double metres_per_mps, double from[3],
               double to[3]);

// draws them as decor arrows at height z, metres_per_mps long per m/s (none for still water)
void AddCurrentArrows(const std::vector<CurrentArrow>& arrows, double z, double metres_per_mps,
                      double width_m, mjvScene* scn);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_CURRENT_ARROWS_H_
