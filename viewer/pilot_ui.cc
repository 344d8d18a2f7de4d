#include "viewer/pilot_ui.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "viewer/round_off.h"
#include "viewer/text_fit.h"

namespace glider::viewer {

namespace {

mjuiDef Def(int type, const char* name, int state, void* data, const std::string& other) {
  mjuiDef d{};
  d.type = type;
  std::snprintf(d.name, sizeof(d.name), "%s", name);
  d.state = state;
  d.pdata = data;
  std::snprintf(d.other, sizeof(d.other), "%s", other.c_str());
  return d;
}

// returns the section's index
int AddSection(mjUI* ui, const char* name, std::vector<mjuiDef> items) {
  const int index = ui->nsect;
  std::vector<mjuiDef> defs;
  defs.push_back(Def(mjITEM_SECTION, name, mjSECT_OPEN, nullptr, ""));  // no shortcut key
  defs.insert(defs.end(), items.begin(), items.end());
  defs.push_back(Def(mjITEM_END, "", 0, nullptr, ""));
  mjui_add(ui, defs.data());
  return index;
}

// mjui takes list texts of 1 to mjMAXUINAME - 2 chars: longer ones are cut with an ellipsis
// (the views' status line shows the whole text)
std::string Fit(const std::string& text) {
  constexpr size_t kMax = mjMAXUINAME - 2;
  if (text.empty()) return "-";
  return text.size() <= kMax ? text : text.substr(0, kMax - 3) + "...";
}

// a slider's "min max divisions"
std::string Range(double lo, double hi, int divisions = 200) {
  char buf[80];
  std::snprintf(buf, sizeof(buf), "%.6g %.6g %d", lo, hi, divisions);
  return buf;
}

// a spacing of the theme in the context's pixels (mjui's SCL)
int Px(int spacing, const mjrContext* con) {
  return static_cast<int>(spacing * con->fontScale / 100.0);
}

// names mjui draws in the label column left of the item (ui_main.c: radio and later types, and
// statics, when named)
bool NameInLabelColumn(const mjuiItem& it) {
  return it.name[0] && (it.type >= mjITEM_RADIO || it.type == mjITEM_STATIC);
}

bool IsCheckOrButton(const mjuiItem& it) {
  return it.type == mjITEM_BUTTON || it.type == mjITEM_CHECKINT || it.type == mjITEM_CHECKBYTE;
}

bool HasOptions(const mjuiItem& it) {
  return it.type == mjITEM_SELECT || it.type == mjITEM_RADIO || it.type == mjITEM_STATIC;
}

// who sets the target, then the water acting: "schedule: 0.120 m/s 180 / 0 deg" (V_c,
// alpha_c / beta_c); one line, so that the panel's sections fit a 1280x800 window
std::string CurrentText(const sim::CurrentSetPoint& c, CurrentReadout::Source s) {
  const char* who = s == CurrentReadout::Source::kSchedule    ? "schedule"
                    : s == CurrentReadout::Source::kOceanFile ? "file+sliders"
                                                              : "sliders";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%s: %.3f m/s %.0f / %.0f deg", who, SnapZero(c.mps, 1),
                SnapZero(c.alpha_deg, 360), SnapZero(c.beta_deg, 360));
  return buf;
}

}  // namespace

PilotUi::PilotUi() : ui_(new mjUI()) {}
PilotUi::~PilotUi() = default;

int PilotUi::width() const { return hidden_ ? 0 : ui_->width; }

void PilotUi::Build(const mjModel* m, mjData* d, const sim::GliderModel& g,
                    const ModelCatalog& catalog, bool mission, PlanSettings* plan,
                    mjrContext* con) {
  m_ = m;
  d_ = d;
  mjUI* ui = ui_.get();
  std::memset(ui, 0, sizeof(mjUI));
  ui->spacing = mjui_themeSpacing(0);
  ui->color = mjui_themeColor(0);
  ui->rectid = 1;
  ui->auxid = 0;

  AddSection(ui, "Simulation",
             {Def(mjITEM_RADIO, "", 1, &values_.run, "Pause\nRun"),
              Def(mjITEM_BUTTON, "Step", 1, nullptr, ""),
              Def(mjITEM_BUTTON, "Reset", 1, nullptr, ""),
              Def(mjITEM_SLIDERINT, "Speed 2^k", 1, &values_.speed_log2, "0 10"),
              Def(mjITEM_SELECT, "Views", 1, &values_.view,
                  "All four\nIsometric\nTop\nXZ plane\nXY plane"),
              Def(mjITEM_SELECT, "XZ plane", 1, &values_.xz_plane, "Along-track\nEast\nNorth")});
  // who flies a mission: the flight software, or the pilot (any input takes over, M gives back)
  mission_sect_ = -1;
  if (mission) {
    mission_sect_ = AddSection(ui, "Mission",
                               {Def(mjITEM_RADIO, "", 1, &values_.manual, "Mission\nManual"),
                                Def(mjITEM_STATIC, "Take over", 1, nullptr,
                                    "any input\nM: mission")});
  }

  // the automatic mode: waypoints clicked on the map, the yo and surfacings, then fly
  plan_sect_ = AddSection(ui, "Plan",
      {Def(mjITEM_RADIO, "Map click", 1, &values_.plan_click, "Off\nRoute\nStart"),
       Def(mjITEM_SLIDERNUM, "Dive to (m)", 1, &plan->dive_depth_m, "5 1000"),
       Def(mjITEM_SLIDERNUM, "Climb to (m)", 1, &plan->climb_depth_m, "0 100"),
       Def(mjITEM_SLIDERNUM, "Altitude (m)", 1, &plan->dive_altitude_m, "0 100"),
       Def(mjITEM_SLIDERNUM, "Surface (h)", 1, &plan->surface_every_h, "0 12"),
       Def(mjITEM_CHECKINT, "Up at waypts", 1, &plan->surface_at_waypoints, ""),
       Def(mjITEM_CHECKINT, "Aim off current", 1, &plan->current_correction, ""),
       Def(mjITEM_SLIDERNUM, "Capture (m)", 1, &plan->capture_radius_m, "10 1000"),
       Def(mjITEM_BUTTON, "Fly plan", 1, nullptr, ""),
       Def(mjITEM_BUTTON, "Save plan", 1, nullptr, ""),
       Def(mjITEM_BUTTON, "Load plan", 1, nullptr, ""),
       Def(mjITEM_BUTTON, "Clear waypoints", 1, nullptr, "")});
  ui->sect[plan_sect_].state = mjSECT_CLOSED;  // opened by a click on its title

  auto lines = [](const std::vector<std::string>& names) {
    std::string text;
    for (size_t i = 0; i < names.size() && i < mjMAXUIMULTI; ++i) {
      text += (i ? "\n" : "") + Fit(names[i]);
    }
    return text.empty() ? std::string("(none found)") : text;
  };
  AddSection(ui, "Model",
             {Def(mjITEM_SELECT, "Glider", catalog.gliders.empty() ? 0 : 1, &values_.glider,
                  lines(catalog.gliders)),
              Def(mjITEM_SELECT, "Scene", 1, &values_.scene, lines(catalog.scenes)),
              Def(mjITEM_BUTTON, "Restart", 1, nullptr, "")});

  // set points straight into d->ctrl, in the model's units, within ctrlrange
  std::vector<mjuiDef> controls;
  const struct { int id; const char* label; } actuators[] = {
      {g.bladder, "Bladder (L)"}, {g.mass_x, "Mass x (m)"}, {g.mass_roll, "Mass roll (rad)"},
      {g.rudder, "Rudder (rad)"}};
  for (const auto& a : actuators) {
    if (a.id < 0) continue;
    controls.push_back(Def(mjITEM_SLIDERNUM, a.label, 1, d->ctrl + a.id,
                           Range(m->actuator_ctrlrange[2 * a.id],
                                 m->actuator_ctrlrange[2 * a.id + 1])));
  }
  controls_sect_ = AddSection(ui, "Controls", controls);

  // the target in the paper's form: V_c in 0.01 m/s, the angles in whole degrees round the
  // circle (alpha_c = 180 deg is the paper's current from astern); then the water acting
  current_sect_ = AddSection(ui, "Current",
             {Def(mjITEM_SLIDERNUM, "Speed (m/s)", 1, &values_.current[0], Range(0, 1, 100)),
              Def(mjITEM_SLIDERNUM, "alpha_c (deg)", 1, &values_.current[1],
                  Range(-180, 180, 360)),
              Def(mjITEM_SLIDERNUM, "beta_c (deg)", 1, &values_.current[2],
                  Range(-180, 180, 360)),
              Def(mjITEM_STATIC, "", 1, nullptr, "-")});
  current_source_ = CurrentReadout::Source::kPanel;
  shown_target_ = {values_.current[0], values_.current[1], values_.current[2]};

  // before the plots: the device's state stays on screen with every plot listed
  input_sect_ = AddSection(ui, "Input", {Def(mjITEM_STATIC, "", 1, nullptr, "-"),
                           Def(mjITEM_CHECKINT, "Force feedback", 1, &values_.feedback, "")});

  std::vector<mjuiDef> plots;
  for (int i = 0; i < kPlotVariables; ++i) {
    plots.push_back(Def(mjITEM_CHECKINT, PlotVariableAt(i).name, 1, &values_.plot[i], ""));
  }
  AddSection(ui, "Plot", plots);

  FitSpacing(con);
  mjui_resize(ui, con);
  mjr_addAux(ui->auxid, ui->width, ui->maxheight, ui->spacing.samples, con);
  cut_ = FindCut(con);
  shown_ctrl_.assign(d->ctrl, d->ctrl + m->nu);
}

void PilotUi::FitSpacing(const mjrContext* con) {
  mjUI* ui = ui_.get();
  const mjuiThemeSpacing base = mjui_themeSpacing(0);
  // spacing is in unscaled pixels, text widths in the context's
  const double scale = con->fontScale / 100.0;
  const int pad = 2 * Px(base.texthor, con) + 1;  // a text shows while narrower than its room
  int label = 0, content = 0, column = 0, radio = 0;
  for (int s = 0; s < ui->nsect; ++s) {
    for (int i = 0; i < ui->sect[s].nitem; ++i) {
      const mjuiItem& it = ui->sect[s].item[i];
      const int name = TextWidth(it.name, con) + pad;
      if (NameInLabelColumn(it)) label = std::max(label, name);
      if (IsCheckOrButton(it)) column = std::max(column, name);
      if (!HasOptions(it)) continue;
      for (int k = 0; k < it.multi.nelem; ++k) {
        const int w = TextWidth(it.multi.name[k], con) + pad;
        if (it.type == mjITEM_RADIO) {
          radio = std::max(radio, 2 * w);  // two to a row
        } else {
          content = std::max(content, w);
        }
      }
    }
  }
  auto unscaled = [&](int px) { return static_cast<int>(std::ceil(px / scale)); };
  ui->spacing.label = std::max(base.label, unscaled(label));
  // everything right of the section's edges: section gaps, the scroll bar, the item sides
  const int frame = 2 * base.section + base.scroll + 2 * base.itemside;
  const int total = std::max({base.total, unscaled(content) + ui->spacing.label + frame,
                              2 * unscaled(column) + base.itemmid + frame,
                              unscaled(radio) + frame});
  ui->spacing.total = std::min(total, kMaxUiWidth);
}

std::vector<std::string> PilotUi::FindCut(const mjrContext* con) const {
  // the rooms mjui_render gives each text (ui_main.c); a text shows whole while narrower
  const mjUI* ui = ui_.get();
  const int texthor = Px(ui->spacing.texthor, con);
  const int label_room = Px(ui->spacing.label, con) - 2 * texthor;
  std::vector<std::string> cut;
  auto check = [&](const mjuiSection& sect, const char* text, int room) {
    if (TextWidth(text, con) >= room) cut.push_back(std::string(sect.name) + ":" + text);
  };
  for (int s = 0; s < ui->nsect; ++s) {
    const mjuiSection& sect = ui->sect[s];
    const int column_room = (sect.rtitle.width - 2 * Px(ui->spacing.itemside, con) -
                             Px(ui->spacing.itemmid, con)) / 2 - 2 * texthor;
    check(sect, sect.name, sect.rtitle.width - 2 * texthor);
    for (int i = 0; i < sect.nitem; ++i) {
      const mjuiItem& it = sect.item[i];
      if (NameInLabelColumn(it)) check(sect, it.name, label_room);
      if (it.type == mjITEM_BUTTON) check(sect, it.name, it.rect.width);
      if (it.type == mjITEM_CHECKINT || it.type == mjITEM_CHECKBYTE) {
        check(sect, it.name, column_room);
      }
      if (!HasOptions(it)) continue;
      const int room = (it.type == mjITEM_RADIO ? it.rect.width / 2 : it.rect.width) - 2 * texthor;
      for (int k = 0; k < it.multi.nelem; ++k) check(sect, it.multi.name[k], room);
    }
  }
  return cut;
}

void PilotUi::Layout(mjuiState* state, int window_width, int window_height) {
  state->nrect = 3;
  state->rect[0] = {0, 0, window_width, window_height};
  state->rect[1] = {0, 0, width(), window_height};
  state->rect[2] = {width(), 0, window_width - width(), window_height};
}

PanelAction PilotUi::Event(mjuiState* state, mjrContext* con) {
  if (hidden_) return PanelAction::kNone;
  mjuiItem* it = mjui_event(ui_.get(), state, con);
  if (!it) return PanelAction::kNone;
  if (it->type == mjITEM_SLIDERNUM) {
    // mjui's lo * (1 - x) + hi * x leaves round-off where the value should be 0
    mjtNum* v = static_cast<mjtNum*>(it->pdata);
    *v = SnapZero(*v, it->slider.range[1] - it->slider.range[0]);
  }
  if (it->type == mjITEM_BUTTON) {
    if (!std::strcmp(it->name, "Step")) return PanelAction::kStep;
    if (!std::strcmp(it->name, "Reset")) return PanelAction::kReset;
    if (!std::strcmp(it->name, "Restart")) return PanelAction::kRestart;
    if (!std::strcmp(it->name, "Fly plan")) return PanelAction::kFlyPlan;
    if (!std::strcmp(it->name, "Save plan")) return PanelAction::kSavePlan;
    if (!std::strcmp(it->name, "Load plan")) return PanelAction::kLoadPlan;
    if (!std::strcmp(it->name, "Clear waypoints")) return PanelAction::kClearPlan;
  }
  if (it->sectionid == plan_sect_ && it->type == mjITEM_RADIO) return PanelAction::kPlanMode;
  if (it->sectionid == current_sect_) return PanelAction::kCurrentChanged;
  if (it->sectionid == mission_sect_ && it->type == mjITEM_RADIO) {
    return PanelAction::kManualChanged;
  }
  if (it->sectionid == controls_sect_) {
    shown_ctrl_.assign(d_->ctrl, d_->ctrl + m_->nu);
    return PanelAction::kControlChanged;
  }
  return PanelAction::kNone;
}

bool PilotUi::SetLine(int sect, int item, int line, const std::string& text,
                      const mjrContext* con) {
  mjuiItem& it = ui_->sect[sect].item[item];
  const int room = it.rect.width - 2 * Px(ui_->spacing.texthor, con);
  const std::string shown = ClipText(text.empty() ? "-" : text, room, con);
  if (shown == it.multi.name[line]) return false;
  std::snprintf(it.multi.name[line], sizeof(it.multi.name[line]), "%s", shown.c_str());
  return true;
}

void PilotUi::Refresh(const mjuiState* state, mjrContext* con, const std::string& device_name,
                      const std::string& device_state, const CurrentReadout& current) {
  // the sliders follow set points that the keyboard, a device or a schedule moved
  bool moved = false;
  for (int i = 0; i < m_->nu; ++i) moved |= shown_ctrl_[i] != d_->ctrl[i];
  if (moved) {
    shown_ctrl_.assign(d_->ctrl, d_->ctrl + m_->nu);
    mjui_update(controls_sect_, -1, ui_.get(), state, con);
  }
  // the current's target as the flight has it (a schedule sets it), what acts, who sets it; a
  // schedule's current locks the sliders: it would set its own again at its next change
  bool current_changed = false;
  if (current.target != shown_target_) {
    shown_target_ = current.target;
    values_.current[0] = current.target.mps;
    values_.current[1] = current.target.alpha_deg;
    values_.current[2] = current.target.beta_deg;
    current_changed = true;
  }
  if (current.source != current_source_) {
    current_source_ = current.source;
    const int enabled = current.source != CurrentReadout::Source::kSchedule;
    for (int k = 0; k < 3; ++k) ui_->sect[current_sect_].item[k].state = enabled;
    current_changed = true;
  }
  current_changed |= SetLine(current_sect_, 3, 0, CurrentText(current.acting, current.source),
                             con);
  if (current_changed) mjui_update(current_sect_, -1, ui_.get(), state, con);
  // the device and its state on one line (the status line over the views has all of it)
  const bool device_changed =
      SetLine(input_sect_, 0, 0,
              device_state.empty() || device_state == device_name ? device_name
                                                                   : device_name + ": " + device_state,
              con);
  if (device_changed) mjui_update(input_sect_, 0, ui_.get(), state, con);
}

void PilotUi::Render(const mjuiState* state, mjrContext* con) {
  if (!hidden_) mjui_render(ui_.get(), state, con);
}

void PilotUi::Update(const mjuiState* state, mjrContext* con) {
  mjui_update(-1, -1, ui_.get(), state, con);
}

bool PilotUi::OwnsMouse(const mjuiState* state) const {
  return !hidden_ && (state->mouserect == 1 || state->dragrect == 1);
}

std::vector<std::pair<std::string, mjrRect>> PilotUi::ItemRects(int window_height) const {
  // mjui lays its sections out top-down in a buffer ui->height tall, shown from the top of the
  // panel's rectangle less the scroll
  std::vector<std::pair<std::string, mjrRect>> out;
  auto to_window = [&](const mjrRect& r) {
    const int top_from_ui_top = ui_->height - (r.bottom + r.height) - ui_->scroll;
    return mjrRect{r.left, top_from_ui_top, r.width, r.height};
  };
  (void)window_height;
  for (int s = 0; s < ui_->nsect; ++s) {
    const mjuiSection& sect = ui_->sect[s];
    out.push_back({std::string("section:") + sect.name, to_window(sect.rtitle)});
    if (sect.state == mjSECT_CLOSED) continue;
    for (int i = 0; i < sect.nitem; ++i) {
      const mjuiItem& item = sect.item[i];
      std::string name = item.name;
      if (item.type == mjITEM_RADIO) name = "radio:" + std::to_string(s);
      out.push_back({std::string(sect.name) + ":" + name, to_window(item.rect)});
    }
  }
  return out;
}

}  // namespace glider::viewer
