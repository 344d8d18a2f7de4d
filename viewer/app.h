// The pilot viewer's state and the parts of its frame: one App, reached by GLFW's callbacks
// through `app`. app_events.cc turns mouse, keys and script events into actions; app_draw.cc
// draws the views, the panel and the layout dump; app_setup.cc builds the panel and the
// rendering for a session and restarts with another model; main.cc parses the command line and
// runs the frame loop.
#ifndef GLIDER_VIEWER_APP_H_
#define GLIDER_VIEWER_APP_H_

#include <GLFW/glfw3.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <mujoco/mujoco.h>

#include "viewer/current_arrows.h"
#include "viewer/geo_map.h"
#include "viewer/input_script.h"
#include "viewer/map_inset.h"
#include "viewer/mission_plan.h"
#include "viewer/mission_view.h"
#include "viewer/model_catalog.h"
#include "viewer/options.h"
#include "viewer/pilot_input.h"
#include "viewer/pilot_ui.h"
#include "viewer/seabed_view.h"
#include "viewer/session.h"
#include "viewer/view_axes.h"
#include "viewer/views.h"

namespace glider::viewer {

constexpr int kViews = static_cast<int>(View::kCount);
constexpr int kPanelWidth = 320;  // the state, mark and plot panel on the right
constexpr int kMapGroup = 5;      // geom group of the map: drawn in the top view only
constexpr int kBannerHeight = 30; // who flies a mission, at the top of the side panel

struct App {
  ViewerOptions options;
  std::unique_ptr<Session> session;
  ModelCatalog catalog;
  PilotUi ui;
  std::unique_ptr<PilotInput> input;
  std::optional<MapInfo> map;
  std::optional<sim::mission::Mission> mission;  // --mission, its origin agreed with the map's
  std::vector<WaypointMark> waypoints;           // its waypoints in the local frame
  bool mission_was_over = false;                 // the frame loop paused at its end
  MissionPlan plan;                // the automatic mode's: from --mission, or empty at the origin
  int plan_selected = -1;          // the waypoint clicked last (Delete, [ and ] act on it)
  bool plan_dragging = false;      // it follows the pointer while the button is down
  bool plan_fit = false;           // the top view zooms to the plan after this frame
  GeoOrigin origin{0, 0};
  bool have_origin = false;
  MapPlacement placement;
  GLFWwindow* window = nullptr;
  mjuiState uistate{};
  mjvScene scn;
  mjvOption vopt;
  mjrContext con;
  double zoom[kViews] = {1, 1, 1, 1};
  mjvGLCamera view_camera[kViews];
  mjrRect view_rect[kViews];
  bool view_drawn[kViews] = {};
  std::unique_ptr<MapInset> inset;  // locator map in the top view
  std::string error_box;          // shown over the views until dismissed
  bool screenshot = false;
  std::string screenshot_path;
  std::string layout_path;         // the layout is written after this frame is drawn
  bool pick = false;              // a click in the views waits for the marks
  double pick_x = 0, pick_y = 0;  // framebuffer pixels, bottom-up
  int steps_requested = 0;        // single steps from the panel or the S key
  bool reset = false, restart = false;
  bool ui_stale = false;          // the panel shows values changed since: redraw it once
  std::vector<PlotFigure> plots;  // the figures drawn last frame, and the selected left out
  std::vector<int> plots_left_out;
  // the ocean on screen (app_draw.cc), made for the session's model when it first draws
  const mjModel* ocean_model = nullptr;
  std::unique_ptr<SeabedView> seabed;
  std::unique_ptr<CurrentField> current;
  double xz_right_deg = 90;        // the xz view's rightward compass direction
  ViewTicks ticks[kViews];         // the axes' labels as last drawn
  double glider_px[kViews][2] = {};  // the glider's window pixel in each view (bottom-up)
  std::vector<std::array<double, 4>> arrow_px;  // the current arrows in the top view, pixels
  int contour_segments = 0;        // drawn in the plan views, last frame
};

// the viewer of this process
inline App* app = nullptr;

// -- app_setup.cc
void CurrentToPanel();  // the current panel from the flight's current target
void PanelToCurrent();  // the flight's current target from the current panel (it ramps)
std::string DeviceStatus();
// the water acting on the glider, the current's target and who sets it
CurrentReadout PanelCurrent();
// the panel's lines that change under it: set points, the current, the device
void RefreshPanel();
void BuildUi();
void MakeRendering();   // scene, GL context, inset and panel for the session's model
void Restart();         // a new session from the model chooser (the old one stays on failure)
void InstallSession(std::unique_ptr<Session> next);  // flies `next` from now on (Restart, Fly)
// a mission's control: the pilot (manual) or the flight software; the panel follows
void SetManual(bool manual);

// -- app_events.cc: (x, y) are framebuffer pixels, bottom-up
void HandleKey(int key);
void HandleButton(bool press, double x, double y);
void HandleRightButton(bool press, double x, double y);
void HandleMove(double x, double y);
void HandleScroll(double x, double y, double dy);
void InstallCallbacks(GLFWwindow* window);
void RunScriptEvent(const ScriptEvent& e, int height);

// -- app_plan.cc: the automatic mode (on the top view's map, with the Plan panel)
void InitPlan();          // the plan of --mission, else an empty one about the origin
// a press, move or release of the left button over the views: true if the plan took it
bool PlanPress(double x, double y);
bool PlanMove(double x, double y);
bool PlanRelease();
bool PlanKey(int key);    // Delete/Backspace removes the selected waypoint, [ and ] reorder it
void PlanModeChanged();   // the Plan panel's click mode: the map in the top view, fitted
void FlyPlan();           // the plan flown as a mission (in the glider's sea-surface scene)
void SavePlan();          // to --plan FILE, in the project's mission format
void LoadPlan();          // from --plan FILE (.toml or .mi)
void FitPlanIfDue();      // after a frame: the top view zoomed to the plan, if asked
// the route, waypoints, believed track, fixes and currents, `px` metres to a pixel
void AddPlanGeoms(View view, double px, mjvScene* scn);
void DrawPlanLabels(View view, const mjrRect& rect);         // waypoint numbers, the start
std::string PlanJson(int h);  // the plan and the top view's scale, for the layout JSON

// -- app_draw.cc
void DrawViews(const mjrRect& area);
void DrawPanel(const mjrRect& panel, const mjrRect& views);
mjrRect BannerRect(const mjrRect& panel);  // where the mission's banner is in the side panel
std::string LayoutJson(int w, int h);  // where every view and control is, for tests and tools
// the layout JSON and the window as a PNG; false with a message naming the path
bool WriteLayout(const std::string& path, int w, int h, std::string* error);
bool SaveScreenshot(const std::string& path, int w, int h, std::string* error);

}  // namespace glider::viewer

#endif  // GLIDER_VIEWER_APP_H_
