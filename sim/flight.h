// A flight: one glider flown through a schedule, step by step, with the pitch autopilot. The
// runner, the Python package (through sim/c_api.h) and the viewer all fly with this class.
#ifndef GLIDER_SIM_FLIGHT_H_
#define GLIDER_SIM_FLIGHT_H_

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/current_ramp.h"
#include "sim/glider_model.h"
#include "sim/pitch_controller.h"
#include "sim/schedule.h"

namespace glider::sim {

// initial conditions and overrides (all optional: the model's own values otherwise)
struct FlightOptions {
  std::optional<double> dt;           // timestep, s
  std::optional<double> current_mps;  // V_c, m/s (paper form, eq. 11)
  double current_alpha_deg = 0;       // alpha_c, deg
  double current_beta_deg = 0;        // beta_c, deg
  std::optional<double> depth0;       // initial CB depth, m
  std::optional<double> heading_deg;  // initial compass heading, deg
  std::optional<double> east0, north0;  // initial horizontal position of the hull, m (ENU)
  bool start_at_rest = false;         // start at rest over ground, not drifting with the water
  double current_ramp_s = 30;         // s a change of the current's target takes (linear; 0:
                                      // at once): a pilot sees a new current within half a
                                      // minute, and 0.3 m/s accelerates the water 0.01 m/s^2;
                                      // a schedule's current that changes every step lags its
                                      // values by about this much
  PitchGains pitch;                   // autopilot gains
  bool enforce_max_timestep = true;   // refuse timesteps beyond the model's max_timestep (the
                                      // benchmarks that measure that limit switch it off)
  bool surface_limit_near_surface = false;  // in a scene whose only limit is the sea surface's
                                      // heave (no seabed), fly dt in open water and the scene's
                                      // limit only within kSurfaceBand of the surface (missions)
};

// the start of every message of a flight that failed in the simulation (rather than on its
// input): MuJoCo's errors, divergence, the crush depth
constexpr const char* kSimulationFailed = "the simulation failed";
inline bool IsSimulationFailure(const std::string& message) {
  return message.compare(0, std::char_traits<char>::length(kSimulationFailed),
                         kSimulationFailed) == 0;
}

// live set points (the flight software, Python, a pilot's program): each one that is set flies
// instead of the schedule's column for it, until it is cleared
struct SetPoints {
  std::optional<double> pitch_deg;   // closed-loop pitch through the movable mass, deg
  std::optional<double> rrx_m;       // open-loop movable-mass position r_rx, m (pitch_deg wins)
  std::optional<double> bladder_cc;  // bladder displaced-volume change, cc (+ is lighter)
  std::optional<double> gamma_deg;   // movable-mass roll, deg
  std::optional<double> rudder_deg;  // rudder, deg
};

// m of depth within which the sea surface's timestep limit applies (surface_limit_near_surface):
// the hull, up to 1.8 m long, pierces the surface at pitches up to 60 deg above 1.6 m
constexpr double kSurfaceBand = 3;

class Flight {
 public:
  // checks the schedule against the model (columns it can fly, values in range); null and a
  // message naming the file, line and column on error. m and d stay owned by the caller.
  static std::unique_ptr<Flight> Create(mjModel* m, mjData* d, std::optional<Schedule> schedule,
                                        const FlightOptions& options, std::string* error);

  // back to the initial conditions (keyframe 0 if the model has one, then the options); false
  // with MuJoCo's message if MuJoCo failed
  bool Reset(std::string* error = nullptr);
  // applies the schedule at the current time and advances one step; false with a message
  // naming the simulated time if MuJoCo failed, the state diverged or the glider passed its
  // crush depth. A failed flight stays failed (and its data as it was) until Reset.
  bool Step(std::string* error);
  // why the flight failed, "" while it has not
  const std::string& failure() const { return failed_; }
  // the pilot's state now
  GliderState State() const;
  // a new target for the current (paper form, V_c 0 to 10 m/s): the current ramps to it from
  // its present value over current_ramp_s; false with a message on a bad set point. A
  // schedule's current columns set the target again whenever their value changes.
  bool SetCurrent(double mps, double alpha_deg, double beta_deg, std::string* error);
  // live set points from now on (all of them: an unset one hands its actuator back to the
  // schedule); false with a message naming the set point when one is out of the model's range,
  // not finite, or for an actuator the model has not (then nothing changes)
  bool SetSetPoints(const SetPoints& s, std::string* error);
  const SetPoints& set_points() const { return live_; }
  // the current's target (where the ramp goes; the present current is in opt.wind)
  const CurrentSetPoint& current_target() const { return current_target_; }
  // the schedule has current columns: it sets the target whenever their value changes
  bool HasScheduledCurrent() const;
  // the glider's parts in the model
  const GliderModel& glider() const { return glider_; }
  // the model's timestep, s (near the surface it may be the scene's smaller one, see
  // surface_limit_near_surface; base_timestep() is the open-water one)
  double timestep() const { return m_->opt.timestep; }
  double base_timestep() const { return base_dt_; }
  // simulated time now, s
  double time() const { return d_->time; }
  // end time of the schedule (0 without one)
  double schedule_end() const { return schedule_ ? schedule_->end_time() : 0; }
  // true when the model's glider flies through an ocean file (plugin key ocean_file)
  bool has_ocean() const { return has_ocean_; }
  // the virtual CTD the run CSV adds with an ocean file: the water's velocity at the glider
  // (world east, north, up, m/s; the file's plus any uniform current) and the file's
  // temperature (degC), salinity and density (kg/m^3), empty where the file has none
  static const std::vector<std::string>& OceanColumns();
  // the water's velocity at the glider now, world east, north, up (opt.wind, plus an ocean
  // file's); MuJoCo's positions must be up to date
  std::array<double, 3> WaterVelocity() const;
  std::vector<std::string> OceanRow() const;

 private:
  Flight(mjModel* m, mjData* d) : m_(m), d_(d) {}
  // the options and the model's own options against what physics allows
  static bool CheckOptions(const mjModel* m, const GliderModel& g, const FlightOptions& o,
                           std::string* error);
  bool CheckRanges(std::string* error) const;
  bool CheckClearStart(std::string* error) const;  // no deep overlap with the scene at t = 0
  double LocalDensity() const;              // water density at the CB (plugin sensor), kg/m^3
  double NetBuoyancyAtZeroBladder() const;  // from the sensors of the last forward pass, kg
  void ApplySchedule();
  CurrentSetPoint ScheduledCurrent(double t) const;  // the schedule's current at t
  // someone else wrote opt.wind since the flight did (MuJoCo's tools edit it live): that value
  // is the current from now on, at once, and the model's own for a Reset
  void AdoptOutsideCurrent();
  void SetTarget(const CurrentSetPoint& c);  // a new target from now on
  void WriteCurrentAt(double t);             // opt.wind from the ramp at time t

  mjModel* m_;
  mjData* d_;
  GliderModel glider_;
  std::optional<Schedule> schedule_;
  SetPoints live_;
  FlightOptions options_;
  PitchController pitch_;
  double base_dt_ = 0;             // the timestep in open water, s
  bool surface_band_ = false;      // the timestep drops to the scene's near the surface
  double BladderActivation() const;  // the bladder's activation now, L (0 without one)
  // mb_at_zero_ and the density from the sensors, computed with the bladder at `act`
  void CacheSensedBuoyancy(double act);
  double mb_at_zero_ = 0;       // net buoyancy with the bladder at zero, kg
  double density_at_forward_ = 1025;  // water density at the CB then, kg/m^3
  double speed_at_forward_ = 0;       // speed through the water then (the autopilot's gains), m/s
  double depth_at_forward_ = 0;       // the CB's depth then (the surface band's timestep), m
  double act_at_forward_ = 0;   // bladder activation when the step's sensors were computed, L
  std::string failed_;          // why the flight failed, "" while it flies
  bool has_ocean_ = false;      // the plugin reads an ocean file
  CurrentRamp current_;             // the current's target and the ramp to it
  CurrentSetPoint current_target_;  // the target as it was set
  CurrentSetPoint scheduled_current_;  // the schedule's current when it last set the target
  physics::Vec3 model_wind_;        // the model's own current (opt.wind not written by us), ENU
  physics::Vec3 wind_written_;      // what the flight last wrote into opt.wind
};

}  // namespace glider::sim

#endif  // GLIDER_SIM_FLIGHT_H_
