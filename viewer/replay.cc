#include "viewer/replay.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "plugin/physics/frames.h"
#include "sim/mujoco_guard.h"
#include "sim/run_log.h"

namespace glider::viewer {
namespace {

constexpr double kRad = M_PI / 180;

sim::GliderState FromRow(const std::vector<double>& v) {
  sim::GliderState s;
  double* fields[] = {&s.t, &s.east, &s.north, &s.depth, &s.roll_deg, &s.pitch_deg,
                      &s.heading_deg, &s.u, &s.v, &s.w, &s.speed, &s.alpha_deg, &s.beta_deg,
                      &s.v_north, &s.v_east, &s.v_down, &s.mb_kg, &s.bladder_cc, &s.rrx_m,
                      &s.gamma_deg, &s.rudder_deg};
  for (size_t i = 0; i < v.size() && i < std::size(fields); ++i) *fields[i] = v[i];
  return s;
}

}  // namespace

std::optional<std::vector<sim::GliderState>> LoadRunCsv(const std::string& path,
                                                        std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open run file";
    return std::nullopt;
  }
  const std::vector<std::string>& columns = sim::RunColumns();
  std::vector<sim::GliderState> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (n == 1) {
      // the contract's columns, in order (more may follow)
      for (size_t i = 0; i < columns.size(); ++i) {
        if (i >= cells.size() || cells[i] != columns[i]) {
          *error = path + ":1: not a glider-run CSV: column " + std::to_string(i + 1) +
                   " should be '" + columns[i] + "'";
          return std::nullopt;
        }
      }
      continue;
    }
    std::vector<double> v;
    for (size_t i = 0; i < columns.size(); ++i) {
      char* end = nullptr;
      const double x = i < cells.size() ? std::strtod(cells[i].c_str(), &end) : NAN;
      if (i >= cells.size() || *end != '\0' || !std::isfinite(x)) {
        *error = path + ":" + std::to_string(n) + ":" + std::to_string(i + 1) +
                 ": not a finite number";
        return std::nullopt;
      }
      // no glider state comes near it, and differences of such values stay finite
      if (std::fabs(x) > 1e12) {
        *error = path + ":" + std::to_string(n) + ":" + std::to_string(i + 1) +
                 ": out of range for a glider state (|value| <= 1e12)";
        return std::nullopt;
      }
      v.push_back(x);
    }
    if (!rows.empty() && !(v[0] > rows.back().t)) {
      *error = path + ":" + std::to_string(n) + ":1: t must increase";
      return std::nullopt;
    }
    rows.push_back(FromRow(v));
  }
  if (rows.empty()) {
    *error = path + ": no rows";
    return std::nullopt;
  }
  return rows;
}

sim::GliderState Interpolate(const std::vector<sim::GliderState>& rows, double t) {
  if (t <= rows.front().t) return rows.front();
  if (t >= rows.back().t) return rows.back();
  size_t i = 1;
  while (rows[i].t < t) ++i;
  const sim::GliderState& a = rows[i - 1];
  const sim::GliderState& b = rows[i];
  const double s = (t - a.t) / (b.t - a.t);
  auto mix = [&](double x, double y) { return x + s * (y - x); };
  auto angle = [&](double x, double y) { return x + s * std::remainder(y - x, 360.0); };
  sim::GliderState o;
  o.t = t;
  o.east = mix(a.east, b.east), o.north = mix(a.north, b.north), o.depth = mix(a.depth, b.depth);
  o.roll_deg = mix(a.roll_deg, b.roll_deg), o.pitch_deg = mix(a.pitch_deg, b.pitch_deg);
  o.heading_deg = std::fmod(angle(a.heading_deg, b.heading_deg) + 360.0, 360.0);
  o.u = mix(a.u, b.u), o.v = mix(a.v, b.v), o.w = mix(a.w, b.w), o.speed = mix(a.speed, b.speed);
  o.alpha_deg = mix(a.alpha_deg, b.alpha_deg), o.beta_deg = mix(a.beta_deg, b.beta_deg);
  o.v_north = mix(a.v_north, b.v_north), o.v_east = mix(a.v_east, b.v_east);
  o.v_down = mix(a.v_down, b.v_down), o.mb_kg = mix(a.mb_kg, b.mb_kg);
  o.bladder_cc = mix(a.bladder_cc, b.bladder_cc), o.rrx_m = mix(a.rrx_m, b.rrx_m);
  o.gamma_deg = mix(a.gamma_deg, b.gamma_deg), o.rudder_deg = mix(a.rudder_deg, b.rudder_deg);
  return o;
}

bool PoseFromState(const mjModel* m, mjData* d, const sim::GliderModel& g,
                   const sim::GliderState& s, std::string* error) {
  // R_EB from the paper's angles, then MuJoCo's FLU-in-ENU: R_WB = P R_EB T (both self-inverse)
  const physics::Mat3 R_EB =
      physics::RotationEB(s.roll_deg * kRad, s.pitch_deg * kRad, s.heading_deg * kRad);
  physics::Mat3 P;
  P << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const physics::Mat3 T = physics::Vec3(1, -1, -1).asDiagonal();
  const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor> R_WB = P * R_EB * T;
  mjtNum* qpos = d->qpos + m->jnt_qposadr[m->body_jntadr[g.hull]];
  qpos[0] = s.east;  // the hull origin is the CB in every model here
  qpos[1] = s.north;
  qpos[2] = -s.depth;
  mju_mat2Quat(qpos + 3, R_WB.data());
  if (g.mass_slide_qpos >= 0) d->qpos[g.mass_slide_qpos] = s.rrx_m - g.rrx_neutral;
  if (g.mass_hinge_qpos >= 0) d->qpos[g.mass_hinge_qpos] = s.gamma_deg * kRad;
  if (g.rudder_qpos >= 0) d->qpos[g.rudder_qpos] = s.rudder_deg * kRad;
  mju_zero(d->qvel, m->nv);
  // kinematics and the subtree centres the tracking cameras follow
  return sim::GuardedCall(mj_fwdPosition, m, d, error);
}

}  // namespace glider::viewer
