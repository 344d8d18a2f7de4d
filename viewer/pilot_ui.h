// The viewer's control panel, built on MuJoCo's UI toolkit (mjui): simulation (run/pause, step,
// reset, speed, views), the model chooser with Restart, the actuator set points, the ocean
// current, the input device and the plotted variables. Every section folds with a click on its
// title, and the wheel scrolls a panel taller than the window. Edits take effect at once, while
// the simulation runs. The panel is as wide as its longest name needs (up to kMaxUiWidth).
#ifndef GLIDER_VIEWER_PILOT_UI_H_
#define GLIDER_VIEWER_PILOT_UI_H_

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/current_ramp.h"
#include "sim/glider_model.h"
#include "viewer/mission_plan.h"
#include "viewer/model_catalog.h"
#include "viewer/plot_vars.h"

namespace glider::viewer {

// what the panel edits (besides d->ctrl, which its sliders edit directly)
struct PanelValues {
  int run = 1;                 // 0 paused, 1 running
  int speed_log2 = 0;          // 2^k times real time
  int view = 0;                // 0 all, 1 isometric, 2 top, 3 xz, 4 xy
  int xz_plane = 0;            // the xz view's plane: views.h XzPlane
  int glider = 0;              // model chooser: glider and scene, used at the next Restart
  int scene = 0;
  mjtNum current[3] = {0, 0, 0};  // V_c (m/s), alpha_c, beta_c (deg)
  int plot[kPlotVariables] = {1, 1};  // depth and pitch at first
  int feedback = 0;            // force feedback on the device
  int manual = 0;              // a mission: 0 the flight software flies, 1 the pilot
  int plan_click = 0;          // the automatic mode: a click on the map 0 does nothing,
                               // 1 (Route) adds a waypoint (or takes one), 2 sets the start
};

// what the Current section shows besides its target sliders: the water acting on the glider now
// (the ramp's present value, an ocean file's current at the glider) and who sets the target
struct CurrentReadout {
  sim::CurrentSetPoint target;  // where the flight ramps the uniform current (the sliders)
  sim::CurrentSetPoint acting;
  enum class Source { kPanel, kSchedule, kOceanFile } source = Source::kPanel;
};

// the widest the panel grows for its names, px at 100 % font scale
constexpr int kMaxUiWidth = 420;

// what a click on the panel asks for
enum class PanelAction { kNone, kStep, kReset, kRestart, kCurrentChanged, kControlChanged,
                         kManualChanged, kPlanMode, kFlyPlan, kSavePlan, kLoadPlan, kClearPlan };

class PilotUi {
 public:
  PilotUi();
  ~PilotUi();

  // (re)builds the sections for this model and data (after a start or a Restart); with a
  // mission, a Mission section (who flies: Mission / Manual); the Plan section edits `plan`
  void Build(const mjModel* m, mjData* d, const sim::GliderModel& g,
             const ModelCatalog& catalog, bool mission, PlanSettings* plan,
             mjrContext* con);
  PanelValues& values() { return values_; }
  int width() const;
  // the panel's content height with its sections as they are (taller than the window: it
  // scrolls)
  int height() const { return ui_->height; }
  bool hidden() const { return hidden_; }
  void set_hidden(bool h) { hidden_ = h; }

  // places the panel at the window's left edge (window size in framebuffer pixels)
  void Layout(mjuiState* state, int window_width, int window_height);
  // routes an event to the panel; returns what it asks for
  PanelAction Event(mjuiState* state, mjrContext* con);
  // redraws the values that change under the panel (set points driven by a schedule, the
  // current's target and the water acting, the device's name and state: two lines)
  void Refresh(const mjuiState* state, mjrContext* con, const std::string& device_name,
               const std::string& device_state, const CurrentReadout& current);
  void Render(const mjuiState* state, mjrContext* con);
  // redraws every item from the values it shows (after keys changed them)
  void Update(const mjuiState* state, mjrContext* con);
  // true while the panel owns the keyboard (never: it has no text fields) or the mouse
  bool OwnsMouse(const mjuiState* state) const;

  // window rectangles (top-left origin) of every section title and item, as "name" -> rect,
  // for --ui-layout; the panel must have been rendered once
  std::vector<std::pair<std::string, mjrRect>> ItemRects(int window_height) const;
  // the names and texts the panel cuts short (wider than their room in the font), as
  // "section:name"; empty when everything shows whole (dynamic lines, which are cut with "...",
  // aside)
  const std::vector<std::string>& cut() const { return cut_; }

 private:
  std::unique_ptr<mjUI> ui_;
  PanelValues values_;
  bool hidden_ = false;
  const mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  // the widths that make every name fit, then the names that still do not
  void FitSpacing(const mjrContext* con);
  std::vector<std::string> FindCut(const mjrContext* con) const;
  // a dynamic line of a static item: the text, cut with "..." to its room; true if it changed
  bool SetLine(int sect, int item, int line, const std::string& text, const mjrContext* con);

  std::vector<double> shown_ctrl_;
  int controls_sect_ = -1, current_sect_ = -1, input_sect_ = -1, mission_sect_ = -1,
      plan_sect_ = -1;
  CurrentReadout::Source current_source_ = CurrentReadout::Source::kPanel;
  sim::CurrentSetPoint shown_target_;
  std::vector<std::string> cut_;
};

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PILOT_UI_H_
