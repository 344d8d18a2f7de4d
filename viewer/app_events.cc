// Mouse, keyboard and input-script events: the panel gets what is over it, the views and
// the pilot input the rest.
#include "viewer/app.h"

#include <algorithm>
#include <cmath>

namespace glider::viewer {

static void UpdateMouseRect() {
  mjuiState& st = app->uistate;
  st.mouserect = mjr_findRect(static_cast<int>(std::lround(st.x)), static_cast<int>(std::lround(st.y)),
                              st.nrect - 1, st.rect + 1) + 1;
}

static void HandleAction(PanelAction action) {
  switch (action) {
    case PanelAction::kStep: ++app->steps_requested; break;
    case PanelAction::kReset: app->reset = true; break;
    case PanelAction::kRestart: app->restart = true; break;
    case PanelAction::kCurrentChanged: PanelToCurrent(); break;
    // the panel's set points are the pilot's: in a mission they take over
    case PanelAction::kControlChanged: SetManual(true); break;
    case PanelAction::kManualChanged:
      app->session->SetManual(app->ui.values().manual);  // the radio set the value itself
      app->ui.values().manual = app->session->manual();
      break;
    case PanelAction::kPlanMode: PlanModeChanged(); break;
    case PanelAction::kFlyPlan: FlyPlan(); break;
    case PanelAction::kSavePlan: SavePlan(); break;
    case PanelAction::kLoadPlan: LoadPlan(); break;
    case PanelAction::kClearPlan:
      app->plan.Clear();
      app->plan_selected = -1;
      break;
    default: break;
  }
}

void HandleKey(int key) {
  PanelValues& v = app->ui.values();
  // Enter, Esc or Space close the error box; R closes it and resets (after a failed flight)
  if (!app->error_box.empty()) {
    if (key == GLFW_KEY_ENTER || key == GLFW_KEY_ESCAPE || key == GLFW_KEY_SPACE ||
        key == GLFW_KEY_R) {
      app->error_box.clear();
    }
    if (key != GLFW_KEY_R) return;
  }
  if (PlanKey(key)) return;  // while planning, before the keyboard's actuator keys
  if (app->input && app->input->keyboard().OnKey(key)) return;
  switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(app->window, 1); break;
    case GLFW_KEY_SPACE: v.run = !v.run; break;
    case GLFW_KEY_S: ++app->steps_requested; v.run = 0; break;
    case GLFW_KEY_R: app->reset = true; break;
    case GLFW_KEY_M: SetManual(false); break;  // a mission flies again
    case GLFW_KEY_F: app->plan_fit = true; break;  // the top view out to the whole route
    case GLFW_KEY_TAB: app->ui.set_hidden(!app->ui.hidden()); break;
    case GLFW_KEY_0: v.view = 0; break;
    case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4:
      v.view = key - GLFW_KEY_0;
      break;
    case GLFW_KEY_F12: app->screenshot = true; break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: v.speed_log2 = std::min(10, v.speed_log2 + 1); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: v.speed_log2 = std::max(0, v.speed_log2 - 1); break;
    default: return;
  }
  // the radio, slider and select follow once this frame's events are done: redrawing the whole
  // panel for every key (thousands in one scripted frame) cost 10 ms and GL memory each
  app->ui_stale = true;
}

// (x, y): framebuffer pixels, bottom-up
void HandleButton(bool press, double x, double y) {
  mjuiState& st = app->uistate;
  st.dx = x - st.x;
  st.dy = y - st.y;
  st.x = x;
  st.y = y;
  st.left = press;
  st.button = mjBUTTON_LEFT;
  UpdateMouseRect();
  if (press) {
    st.type = mjEVENT_PRESS;
    st.doubleclick = 0;
    st.buttontime = glfwGetTime();
    st.dragrect = st.mouserect;
    st.dragbutton = mjBUTTON_LEFT;
    // a click closes the error box; over the panel it also works the control it is on (Reset,
    // Restart), over the views it does nothing else
    if (!app->error_box.empty()) {
      app->error_box.clear();
      if (!app->ui.OwnsMouse(&st)) {
        st.dragrect = 0;
        return;
      }
    }
  } else {
    st.type = mjEVENT_RELEASE;
  }
  if (app->ui.OwnsMouse(&st)) {
    HandleAction(app->ui.Event(&st, &app->con));
  } else if (press ? PlanPress(x, y) : PlanRelease()) {
    // the automatic mode took it: a waypoint placed, taken or let go on the map
  } else if (press) {
    app->pick = true;
    app->pick_x = x;
    app->pick_y = y;
  }
  if (!press) st.dragrect = st.dragbutton = 0;
}

// the right button: the mouse stick, over the views
void HandleRightButton(bool press, double x, double y) {
  if (!app->input) return;
  if (!press) {
    app->input->mouse().Release();
  } else if (x >= app->ui.width()) {
    app->input->mouse().Press(x, y);
  }
}

void HandleMove(double x, double y) {
  mjuiState& st = app->uistate;
  if (app->input && app->input->mouse().held()) app->input->mouse().Move(x, y);
  if (!st.left) return;
  st.dx = x - st.x;
  st.dy = y - st.y;
  st.x = x;
  st.y = y;
  st.type = mjEVENT_MOVE;
  UpdateMouseRect();
  if (app->ui.OwnsMouse(&st)) {
    HandleAction(app->ui.Event(&st, &app->con));
  } else {
    PlanMove(x, y);
  }
}

void HandleScroll(double x, double y, double dy) {
  mjuiState& st = app->uistate;
  st.x = x;
  st.y = y;
  st.sx = 0;
  st.sy = dy;
  st.type = mjEVENT_SCROLL;
  UpdateMouseRect();
  if (st.mouserect == 1 && !app->ui.hidden()) {
    app->ui.Event(&st, &app->con);
    return;
  }
  for (int v = 0; v < kViews; ++v) {
    const mjrRect& r = app->view_rect[v];
    if (app->view_drawn[v] && x >= r.left && x < r.left + r.width && y >= r.bottom &&
        y < r.bottom + r.height) {
      // a notch zooms 20 %; the top view goes out far enough to see the whole map
      app->zoom[v] = std::clamp(app->zoom[v] * std::pow(0.8, dy), 0.05, 2e5);
    }
  }
}

// GLFW gives screen coordinates, top-down; the framebuffer may be denser
static void CursorToFramebuffer(double* x, double* y) {
  int fw, fh, ww, wh;
  glfwGetFramebufferSize(app->window, &fw, &fh);
  glfwGetWindowSize(app->window, &ww, &wh);
  *x *= static_cast<double>(fw) / std::max(1, ww);
  *y = fh - *y * static_cast<double>(fh) / std::max(1, wh);
}

static void OnKey(GLFWwindow*, int key, int, int action, int) {
  if (action != GLFW_RELEASE) HandleKey(key);
}
static void OnButton(GLFWwindow* w, int button, int action, int) {
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  CursorToFramebuffer(&x, &y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) HandleButton(action == GLFW_PRESS, x, y);
  if (button == GLFW_MOUSE_BUTTON_RIGHT) HandleRightButton(action == GLFW_PRESS, x, y);
}
static void OnMove(GLFWwindow*, double x, double y) {
  CursorToFramebuffer(&x, &y);
  HandleMove(x, y);
}
static void OnScroll(GLFWwindow* w, double, double dy) {
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  CursorToFramebuffer(&x, &y);
  HandleScroll(x, y, dy);
}

void InstallCallbacks(GLFWwindow* window) {
  glfwSetKeyCallback(window, OnKey);
  glfwSetMouseButtonCallback(window, OnButton);
  glfwSetCursorPosCallback(window, OnMove);
  glfwSetScrollCallback(window, OnScroll);
}

// script events use top-left window pixels (as screenshots show them)
void RunScriptEvent(const ScriptEvent& e, int height) {
  const double y = height - e.y;
  switch (e.type) {
    case ScriptEvent::Type::kKey: HandleKey(e.key); break;
    case ScriptEvent::Type::kClick:
      HandleButton(true, e.x, y);
      HandleButton(false, e.x, y);
      break;
    case ScriptEvent::Type::kDrag:
      HandleButton(true, e.x, y);
      HandleMove(e.x2, height - e.y2);
      HandleButton(false, e.x2, height - e.y2);
      break;
    case ScriptEvent::Type::kRightPress: HandleRightButton(true, e.x, y); break;
    case ScriptEvent::Type::kMove: HandleMove(e.x, y); break;
    case ScriptEvent::Type::kRightRelease: HandleRightButton(false, 0, 0); break;
    case ScriptEvent::Type::kScroll: HandleScroll(e.x, y, e.dy); break;
    case ScriptEvent::Type::kLayout: app->layout_path = e.path; break;
    case ScriptEvent::Type::kScreenshot:
      app->screenshot = true;
      app->screenshot_path = e.path;
      break;
  }
}

// -- drawing

}  // namespace glider::viewer
