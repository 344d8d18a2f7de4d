// One flight in the viewer: the model and data, the schedule, mission or replay it follows, its
// log, its track and marks. The model chooser's Restart builds a new session; Reset puts
// this one back to its initial conditions. A mission flies through sim::mission::MissionFlight,
// which owns the session's sim::Flight: stepping and logging are the same either way.
#ifndef GLIDER_VIEWER_SESSION_H_
#define GLIDER_VIEWER_SESSION_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/flight.h"
#include "sim/glider_model.h"
#include "sim/mission/mission_flight.h"
#include "sim/output_file.h"
#include "sim/run_log.h"
#include "viewer/geo_map.h"
#include "viewer/marks.h"
#include "viewer/plot_vars.h"

namespace glider::viewer {

struct ViewerOptions;
struct MapInfo;

// the map under the top view, where it lies, and the geom group that shows it
struct MapPlacement {
  const MapInfo* map = nullptr;  // none
  GeoOrigin origin{0, 0};
  double z_m = -2000;            // below any glider and seafloor we fly
  int group = 5;
};

class Session {
 public:
  // loads the model (with the map, if any) and the schedule or replay, or flies `mission` (not
  // null: its origin already agreed with the map's, mission_view.h); null with a message
  static std::unique_ptr<Session> Create(const std::string& model_path,
                                         const ViewerOptions& options, const MapPlacement& map,
                                         const sim::mission::Mission* mission,
                                         std::string* error);
  ~Session();

  // advances `steps` steps (or the replay clock by as much; a mission stops at its end unless
  // the pilot flies); false with a message naming the
  // simulated time if MuJoCo failed or the flight diverged. The session then stays failed: its
  // state, track, marks and plots stay as they were last recorded, the log ends (its rows kept as
  // "<log>.partial", as glider-run keeps them) and Advance fails again until Reset.
  bool Advance(int steps, std::string* error);
  // why the flight failed ("" while it flies)
  const std::string& failure() const { return failure_; }
  // back to the initial conditions; the track, marks and plots start again; false with a
  // message (the session then failed) if MuJoCo failed at the initial state
  bool Reset(std::string* error);
  // a new target for the current (the panel's set point): the flight ramps to it over its
  // current_ramp_s; false with a message on a bad set point
  bool SetCurrent(const sim::CurrentSetPoint& c, std::string* error) {
    return flight_->SetCurrent(c.mps, c.alpha_deg, c.beta_deg, error);
  }
  // where the current is going (after Reset: the initial current)
  const sim::CurrentSetPoint& current_target() const { return flight_->current_target(); }
  // the flight flown (the water at the glider, who sets the current)
  const sim::Flight& flight() const { return *flight_; }
  // after Advance: the pilot's state now, recorded in the track, marks and plots
  const sim::GliderState& state() const { return state_; }
  // ends the log (committing what was flown); false with a message if it cannot be written
  bool CloseLog(std::string* error);
  bool logging() const { return log_open_; }

  mjModel* model() const { return m_.get(); }
  mjData* data() const { return d_.get(); }
  const sim::GliderModel& glider() const { return g_; }
  const std::string& model_path() const { return path_; }
  bool scheduled() const { return scheduled_; }
  bool replaying() const { return !replay_.empty(); }
  // the mission flown, or null
  const sim::mission::MissionFlight* mission() const { return mission_.get(); }
  // the mission ended (completed, quit, or aborted and surfaced): it steps no more, unless by hand
  bool mission_over() const { return mission_ && mission_->done(); }
  // manual takeover of a mission: on, the pilot's actuator commands (d->ctrl as the pilot input
  // and the panel set them) fly as the Flight's live set points (sim::Flight::SetSetPoints, as
  // the flight software's do) while the flight software keeps navigating and counting energy;
  // off, it takes the actuators back at its next control cycle. Nothing without a mission.
  void SetManual(bool manual);
  bool manual() const { return mission_ && mission_->manual(); }
  NavigationMarks& marks() { return marks_; }
  // one state a simulated second: the plots' data
  const PlotHistory& history() const { return history_; }
  // the tracks the views draw, a point every kTrackInterval simulated seconds from the start
  // (the oldest half thinned out beyond kTrackPoints): where the glider went, and a mission's
  // believed track (its dead reckoning, at the glider's true depth)
  struct TrackPoint { double east, north, depth; };
  static constexpr double kTrackInterval = 2;
  static constexpr size_t kTrackPoints = 40000;
  const std::vector<TrackPoint>& track() const { return track_; }
  const std::vector<TrackPoint>& belief_track() const { return belief_track_; }

 private:
  Session() : marks_(25) {}
  void Record();
  bool LogDue();          // a row is due after this step
  void WriteRow();        // the state now (and the mission's columns) to the log
  void WriteEvents();     // the mission's events not yet written
  bool PilotSetPoints(std::string* error);  // manual: d->ctrl as the Flight's set points
  // the flight failed: keeps why (with where the log's rows are), false
  bool Fail(const std::string& why, std::string* error);

  std::string path_;
  sim::ModelPtr m_;
  sim::DataPtr d_;
  sim::GliderModel g_;
  std::unique_ptr<sim::Flight> own_flight_;  // with or without a schedule
  std::unique_ptr<sim::mission::MissionFlight> mission_;  // or a mission, with its flight
  sim::Flight* flight_ = nullptr;            // the one flown
  bool scheduled_ = false;
  std::vector<sim::GliderState> replay_;
  sim::RunLog log_;
  bool log_open_ = false;
  long log_every_ = 1, steps_done_ = 0;
  double next_log_ = 0;
  bool logged_end_ = false;    // the row at the mission's end is written        // a mission logs by time (its timestep changes near the surface)
  sim::OutputFile events_;     // a mission's events beside the log
  size_t events_written_ = 0;
  sim::GliderState state_;
  std::string failure_;
  NavigationMarks marks_;
  PlotHistory history_{5000};
  std::vector<TrackPoint> track_, belief_track_;
  double last_track_t_ = 0;
};


// the events file beside a log: RUN.csv -> RUN.events.csv ("" for none or standard output)
std::string EventsBeside(const std::string& log_path);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_SESSION_H_
