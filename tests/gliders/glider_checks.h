// Helpers for the tests of the glider models: the model's own numbers as a reference::Params,
// flights through schedule text, the spiral's turn rate, and the added-mass residual the model
// states (for the lag spectral radius of sim/added_mass_margin.h).
#ifndef GLIDER_TESTS_GLIDERS_GLIDER_CHECKS_H_
#define GLIDER_TESTS_GLIDERS_GLIDER_CHECKS_H_

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "reference/zhang_reference.h"
#include "sim/flight.h"
#include "sim/glider_model.h"
#include "sim/lateral_kick.h"
#include "sim/model_params.h"
#include "sim/schedule.h"
#include "test_util.h"

namespace glider::testing {

constexpr double kDegree = M_PI / 180;

using sim::ConfigNumbers;
using sim::MovableMassBody;

// one number of a config key (NaN and a test failure if it is not exactly one number)
inline double ConfigNumber(const mjModel* m, int instance, const char* key) {
  const std::vector<double> v = ConfigNumbers(m, instance, key);
  EXPECT_EQ(v.size(), 1u) << "config key " << key;
  return v.size() == 1 ? v[0] : std::nan("");
}

// the model's own parameters in the reference model's form (sim/model_params.h; fails the
// test if the model lacks them)
inline reference::Params ParamsFromModel(const mjModel* m, const sim::GliderModel& g) {
  std::string error;
  const std::optional<reference::Params> p = sim::ParamsFromModel(m, g, &error);
  EXPECT_TRUE(p) << error;
  return p ? *p : reference::Params{};
}

// a flight of model m through schedule text (fails the test and returns null on error)
inline std::unique_ptr<sim::Flight> MakeFlight(mjModel* m, mjData* d, const std::string& csv,
                                               const sim::FlightOptions& options = {}) {
  std::string error;
  std::optional<sim::Schedule> s = sim::Schedule::Parse(csv, "schedule", &error);
  EXPECT_TRUE(s) << error;
  if (!s) return nullptr;
  std::unique_ptr<sim::Flight> f = sim::Flight::Create(m, d, std::move(s), options, &error);
  EXPECT_TRUE(f) << error;
  return f;
}

// flies until time t_end (s); `each` sees the state after every `every`-th step when given.
// False (and a test failure) if the flight diverged.
inline bool FlyTo(sim::Flight* f, const mjData* d, double t_end,
                  const std::function<void(const sim::GliderState&)>& each = nullptr,
                  int every = 1) {
  std::string error;
  for (long step = 1; d->time < t_end - 1e-9; ++step) {
    if (!f->Step(&error)) {
      ADD_FAILURE() << error;
      return false;
    }
    if (each && step % every == 0) each(f->State());
  }
  return true;
}

// averages of a steady spiral over a window, with the turn rate from the heading
struct SpiralMeasure {
  int n = 0;
  double pitch = 0, roll = 0, alpha = 0, beta = 0, speed = 0, rrx = 0, gamma = 0;
  double horizontal_speed = 0;  // m/s, over ground (no current)
  double t0 = 0, t1 = 0, heading0 = 0, heading_unwrapped = 0, last_heading = 0;

  void Add(const sim::GliderState& s) {
    if (n == 0) {
      t0 = s.t;
      heading0 = heading_unwrapped = last_heading = s.heading_deg;
    } else {
      heading_unwrapped += std::remainder(s.heading_deg - last_heading, 360.0);
      last_heading = s.heading_deg;
    }
    t1 = s.t;
    ++n;
    pitch += s.pitch_deg; roll += s.roll_deg; alpha += s.alpha_deg; beta += s.beta_deg;
    speed += s.speed; rrx += s.rrx_m; gamma += s.gamma_deg;
    horizontal_speed += std::hypot(s.v_north, s.v_east);
  }
  void Finish() {
    for (double* v : {&pitch, &roll, &alpha, &beta, &speed, &rrx, &gamma, &horizontal_speed}) {
      *v /= n;
    }
  }
  // heading rate, rad/s (> 0: clockwise seen from above, towards starboard)
  double turn_rate() const { return (heading_unwrapped - heading0) * kDegree / (t1 - t0); }
  double radius() const { return horizontal_speed / std::fabs(turn_rate()); }
};

// the residual of M_A fed back (FRD, about the CB) as the model states it: M_A from the config
// minus the welded share of the added-mass body, worked out apart from the plugin's own
inline Eigen::Matrix<double, 6, 6> ModelResidual(const mjModel* m, const sim::GliderModel& g) {
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  const reference::Params p = ParamsFromModel(m, g);
  Mat6 M_res = reference::added_mass(p);
  const char* welded_name = mj_getPluginConfig(m, g.instance, "added_mass_body");
  const int welded = welded_name ? mj_name2id(m, mjOBJ_BODY, welded_name) : -1;
  if (welded >= 0) {
    const double* J = m->body_inertia + 3 * welded;
    for (int i = 0; i < 3; ++i) {
      M_res(i, i) -= m->body_mass[welded];
      M_res(3 + i, 3 + i) -= J[i];
    }
  }
  return M_res;
}

// wings-level glide with the pitch autopilot, then the water-relative velocity turned to 3 deg of
// sideslip (same speed and alpha); returns the decay rate of |beta| (1/s, from its peaks over
// 10-20 s and 30-40 s) and the heading change after 300 s (deg)
struct SlipResponse {
  double decay_rate = 0;
  double max_beta_after_30s = 0;  // deg
  double final_beta = 0;          // |beta| after 300 s, deg
  double heading_change = 0;      // deg, > 0 to starboard: the nose swings into the flow
};

inline SlipResponse KickSideslip(mjModel* m, mjData* d, const sim::GliderModel& g,
                                 double pitch_deg, double mb) {
  char csv[200];
  std::snprintf(csv, sizeof(csv), "t,pitch_deg,mb_kg\n0,0,0\n100,%g,%g\n", pitch_deg, mb);
  std::unique_ptr<sim::Flight> f = MakeFlight(m, d, csv);
  if (!f) return {};
  FlyTo(f.get(), d, 600);
  mj_forward(m, d);
  sim::KickLateral(m, d, g, 3 * kDegree, 0);
  const double heading0 = f->State().heading_deg;
  SlipResponse r;
  double peak1 = 0, peak3 = 0;
  FlyTo(f.get(), d, 900, [&](const sim::GliderState& s) {
    const double t = s.t - 600, beta = std::fabs(s.beta_deg);
    if (t >= 10 && t < 20) peak1 = std::max(peak1, beta);
    if (t >= 30 && t < 40) peak3 = std::max(peak3, beta);
    if (t >= 30) r.max_beta_after_30s = std::max(r.max_beta_after_30s, beta);
    r.final_beta = beta;
  }, 10);
  r.decay_rate = std::log(peak1 / peak3) / 20;
  r.heading_change = std::remainder(f->State().heading_deg - heading0, 360.0);
  return r;
}

}  // namespace glider::testing

#endif  // GLIDER_TESTS_GLIDERS_GLIDER_CHECKS_H_
