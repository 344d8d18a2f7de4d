// One flight in the viewer: the model and data, the schedule or replay it follows, its log, its
// track and marks. The model chooser's Restart builds a new session; Reset puts
// this one back to its initial conditions.
#ifndef GLIDER_VIEWER_SESSION_H_
#define GLIDER_VIEWER_SESSION_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/flight.h"
#include "sim/glider_model.h"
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
  // loads the model (with the map, if any) and the schedule or replay; null with a message
  static std::unique_ptr<Session> Create(const std::string& model_path,
                                         const ViewerOptions& options, const MapPlacement& map,
                                         std::string* error);
  ~Session();

  // advances `steps` steps (or the replay clock by as much); false with a message naming the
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
  NavigationMarks& marks() { return marks_; }
  // one state a simulated second: the track the views draw and the plots' data
  const PlotHistory& history() const { return history_; }

 private:
  Session() : marks_(25) {}
  void Record();
  // the flight failed: keeps why (with where the log's rows are), false
  bool Fail(const std::string& why, std::string* error);

  std::string path_;
  sim::ModelPtr m_;
  sim::DataPtr d_;
  sim::GliderModel g_;
  std::unique_ptr<sim::Flight> flight_;  // with or without a schedule
  bool scheduled_ = false;
  std::vector<sim::GliderState> replay_;
  sim::RunLog log_;
  bool log_open_ = false;
  long log_every_ = 1, steps_done_ = 0;
  sim::GliderState state_;
  std::string failure_;
  NavigationMarks marks_;
  PlotHistory history_{5000};
};


}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_SESSION_H_
