// A mission flown: the flight software (sensors, navigation, behaviours, energy, heading
// autopilot) on top of a Flight, at its own control cycle while the physics keeps its timestep.
// It sets the same live set points a program or a pilot sets (Flight::SetSetPoints), so a front
// end can take over by hand and give control back. glider-run, the Python package and the viewer
// fly missions through this class.
#ifndef GLIDER_SIM_MISSION_MISSION_FLIGHT_H_
#define GLIDER_SIM_MISSION_MISSION_FLIGHT_H_

#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/flight.h"
#include "sim/mission/altimeter.h"
#include "sim/mission/behaviors.h"
#include "sim/mission/energy.h"
#include "sim/mission/heading_servo.h"
#include "sim/mission/mission.h"
#include "sim/mission/navigation.h"

namespace glider::sim::mission {

// what the flight software believes and does, as of its last control cycle
struct MissionState {
  std::string behavior;    // in control of the vertical: yo, dive_to, climb_to, surface, abort
  Mode mode = Mode::kDive;
  int waypoint = -1;       // the waypoint ahead (-1: no goto)
  double lat = 0, lon = 0;            // truth, degrees
  EastNorth dr;                       // believed position, m
  double dr_lat = 0, dr_lon = 0;      // the same, degrees
  EastNorth dac;                      // depth-averaged current estimate, m/s
  EastNorth water_truth;              // the true current at the glider, m/s
  double altitude = -1;               // the altimeter, m (-1: no bottom seen)
  double energy_j = 0;                // used so far
  double battery_left = 1;            // share of the capacity left
  double endurance_s = 0;             // how much longer at the mean rate so far (inf: unknown)
};

// an event with where it happened, truth and belief
struct MissionEvent {
  Event event;
  double east = 0, north = 0, depth = 0, lat = 0, lon = 0;
  EastNorth dr;
  std::string behavior;
  int waypoint = -1;
  EastNorth dac;  // the depth-averaged current estimate after it, m/s
};

class MissionFlight {
 public:
  // the model's glider flown through `mission`; null and a message on error (the mission
  // against the model: a behaviour the glider cannot fly, set points out of range)
  static std::unique_ptr<MissionFlight> Create(mjModel* m, mjData* d, const Mission& mission,
                                               const FlightOptions& options, std::string* error);

  // one physics step, with a control cycle first when one is due; false with the flight's
  // message when the simulation failed
  bool Step(std::string* error);
  // back to the start of the mission
  bool Reset(std::string* error);
  // the mission ended: completed, quit, or aborted and surfaced
  bool done() const { return stack_->done(); }
  bool aborted() const { return stack_->aborted(); }
  const std::string& abort_reason() const { return stack_->abort_reason(); }

  // pilot control: while on, the flight software keeps its navigation and energy account but
  // leaves the actuators to the front end; off, it takes them back at the next cycle
  void SetManual(bool manual);
  bool manual() const { return manual_; }

  Flight& flight() { return *flight_; }
  const Flight& flight() const { return *flight_; }
  const Mission& mission() const { return mission_; }
  const MissionState& state() const { return state_; }
  const Battery& battery() const { return battery_; }
  // every event so far, in order
  const std::vector<MissionEvent>& events() const { return events_; }
  // the extra run-CSV columns of a mission and their values now
  static const std::vector<std::string>& Columns();
  std::vector<std::string> Row() const;
  // what the dead reckoning's flight model is (for the run's messages)
  const std::string& flight_model() const { return flight_model_what_; }

 private:
  MissionFlight() = default;
  void Cycle();  // the flight software's control cycle
  struct Sample {
    double t, depth, pitch, heading, altitude;
  };
  Sample Sense(const GliderState& truth);  // with noise and lag

  Mission mission_;
  FlightOptions options_;
  std::unique_ptr<Flight> flight_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::unique_ptr<BehaviorStack> stack_;
  std::unique_ptr<Navigator> nav_;
  FlightModel flight_model_;
  std::string flight_model_what_;
  Altimeter altimeter_;
  Battery battery_;
  EnergyModel energy_model_;
  Limits limits_;
  HeadingGains heading_gains_;
  bool manual_ = false;
  EastNorth start_;
  double t0_ = 0, next_cycle_ = 0;
  std::mt19937 rng_;
  std::deque<Sample> history_;
  Sample last_{};
  bool has_last_ = false;
  double nominal_speed_ = 0;  // the usual horizontal speed under water, m/s
  // actuator positions at the last cycle, for the energy account
  double last_bladder_l_ = 0, last_rrx_ = 0, last_turn_ = 0;
  double mass_rate_ = 1, turn_rate_ = 1;  // the drives' rates (slewmax), m/s and rad/s
  int turn_actuator_ = -1;                // rudder or mass_roll
  Command command_;
  MissionState state_;
  std::vector<MissionEvent> events_;
};

}  // namespace glider::sim::mission

#endif  // GLIDER_SIM_MISSION_MISSION_FLIGHT_H_
