// The viewer's control panel, built on MuJoCo's UI toolkit (mjui): simulation (run/pause, step,
// reset, speed, views), the model chooser with Restart, the actuator set points, the ocean
// current, the plotted variables and the input device. Every section folds with a click on its
// title. Edits take effect at once, while the simulation runs.
#ifndef GLIDER_VIEWER_PILOT_UI_H_
#define GLIDER_VIEWER_PILOT_UI_H_

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/glider_model.h"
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
};

// what a click on the panel asks for
enum class PanelAction { kNone, kStep, kReset, kRestart, kCurrentChanged, kControlChanged,
                         kManualChanged };

class PilotUi {
 public:
  PilotUi();
  ~PilotUi();

  // (re)builds the sections for this model and data (after a start or a Restart); with a
  // mission, a Mission section (who flies: Mission / Manual)
  void Build(const mjModel* m, mjData* d, const sim::GliderModel& g,
             const ModelCatalog& catalog, const std::string& device_status, bool mission,
             mjrContext* con);
  PanelValues& values() { return values_; }
  int width() const;
  bool hidden() const { return hidden_; }
  void set_hidden(bool h) { hidden_ = h; }

  // places the panel at the window's left edge (window size in framebuffer pixels)
  void Layout(mjuiState* state, int window_width, int window_height);
  // routes an event to the panel; returns what it asks for
  PanelAction Event(mjuiState* state, mjrContext* con);
  // redraws the values that change under the panel (set points driven by a schedule, status)
  void Refresh(const mjuiState* state, mjrContext* con, const std::string& device_status);
  void Render(const mjuiState* state, mjrContext* con);
  // redraws every item from the values it shows (after keys changed them)
  void Update(const mjuiState* state, mjrContext* con);
  // true while the panel owns the keyboard (never: it has no text fields) or the mouse
  bool OwnsMouse(const mjuiState* state) const;

  // window rectangles (top-left origin) of every section title and item, as "name" -> rect,
  // for --ui-layout; the panel must have been rendered once
  std::vector<std::pair<std::string, mjrRect>> ItemRects(int window_height) const;

 private:
  std::unique_ptr<mjUI> ui_;
  PanelValues values_;
  bool hidden_ = false;
  const mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<double> shown_ctrl_;
  int controls_sect_ = -1, current_sect_ = -1, input_sect_ = -1, mission_sect_ = -1;
  char status_[mjMAXUINAME * 2] = "";
};

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_PILOT_UI_H_
