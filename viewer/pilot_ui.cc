#include "viewer/pilot_ui.h"

#include <cmath>
#include <cstdio>
#include <cstring>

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

std::string Range(double lo, double hi) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g %.6g", lo, hi);
  return buf;
}

}  // namespace

PilotUi::PilotUi() : ui_(new mjUI()) {}
PilotUi::~PilotUi() = default;

int PilotUi::width() const { return hidden_ ? 0 : ui_->width; }

void PilotUi::Build(const mjModel* m, mjData* d, const sim::GliderModel& g,
                    const ModelCatalog& catalog, const std::string& device_status,
                    bool mission, mjrContext* con) {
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

  current_sect_ = AddSection(ui, "Current",
             {Def(mjITEM_SLIDERNUM, "Speed (m/s)", 1, &values_.current[0], "0 1"),
              Def(mjITEM_SLIDERNUM, "alpha_c (deg)", 1, &values_.current[1], "-90 90"),
              Def(mjITEM_SLIDERNUM, "beta_c (deg)", 1, &values_.current[2], "-180 180")});

  std::vector<mjuiDef> plots;
  for (int i = 0; i < kPlotVariables; ++i) {
    plots.push_back(Def(mjITEM_CHECKINT, PlotVariableAt(i).name, 1, &values_.plot[i], ""));
  }
  AddSection(ui, "Plot", plots);

  std::snprintf(status_, sizeof(status_), "%s", Fit(device_status).c_str());
  input_sect_ = AddSection(ui, "Input", {Def(mjITEM_STATIC, "Device", 1, nullptr, status_),
                           Def(mjITEM_CHECKINT, "Force feedback", 1, &values_.feedback, "")});

  mjui_resize(ui, con);
  mjr_addAux(ui->auxid, ui->width, ui->maxheight, ui->spacing.samples, con);
  shown_ctrl_.assign(d->ctrl, d->ctrl + m->nu);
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
  if (it->type == mjITEM_BUTTON) {
    if (!std::strcmp(it->name, "Step")) return PanelAction::kStep;
    if (!std::strcmp(it->name, "Reset")) return PanelAction::kReset;
    if (!std::strcmp(it->name, "Restart")) return PanelAction::kRestart;
  }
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

void PilotUi::Refresh(const mjuiState* state, mjrContext* con, const std::string& device_status) {
  // the sliders follow set points that the keyboard, a device or a schedule moved
  bool moved = false;
  for (int i = 0; i < m_->nu; ++i) moved |= shown_ctrl_[i] != d_->ctrl[i];
  if (moved) {
    shown_ctrl_.assign(d_->ctrl, d_->ctrl + m_->nu);
    mjui_update(controls_sect_, -1, ui_.get(), state, con);
  }
  mjuiItem& status = ui_->sect[input_sect_].item[0];
  const std::string text = Fit(device_status);
  if (text != status.multi.name[0]) {
    std::snprintf(status.multi.name[0], sizeof(status.multi.name[0]), "%s", text.c_str());
    mjui_update(input_sect_, 0, ui_.get(), state, con);
  }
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
