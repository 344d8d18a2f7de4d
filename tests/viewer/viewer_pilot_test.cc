// The pilot's fixes that need no window: plot axes (round ranges mjr_figure keeps, plain tick
// labels, depth downward, heading unwrapped), how many figures fit, the keys' steps per glider,
// values snapped to zero, and the device named as the pilot chose it.
#include <cmath>
#include <memory>
#include <string>

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "sim/glider_model.h"
#include "test_util.h"
#include "viewer/keyboard_device.h"
#include "viewer/pilot_input.h"
#include "viewer/plot_axis.h"
#include "viewer/plot_vars.h"
#include "viewer/round_off.h"

namespace glider::viewer {
namespace {

using glider::testing::SourcePath;

std::vector<std::string> Labels(const PlotAxis& a) {
  std::vector<std::string> out;
  for (int k = 0; k <= a.intervals; ++k) out.push_back(TickLabel(a.lo + k * a.step(), a.decimals));
  return out;
}

TEST(PlotAxis, RoundRangesAndPlainLabels) {
  const PlotAxis depth = NiceAxis(0, 423, 2, 5);
  EXPECT_DOUBLE_EQ(depth.lo, 0);
  EXPECT_DOUBLE_EQ(depth.hi, 500);
  EXPECT_EQ(depth.intervals, 5);
  EXPECT_EQ(Labels(depth), (std::vector<std::string>{"0", "100", "200", "300", "400", "500"}));
  // the Slocum's mass position: millimetres, not "0.4"
  const PlotAxis mass = NiceAxis(0.4016, 0.4406, 0.002, 4);
  EXPECT_EQ(Labels(mass),
            (std::vector<std::string>{"0.40", "0.41", "0.42", "0.43", "0.44", "0.45"}));
  // a steady value gets its variable's narrowest span, centred
  const PlotAxis steady = NiceAxis(90, 90, 2, 4);
  EXPECT_LE(steady.lo, 89);
  EXPECT_GE(steady.hi, 91);
  EXPECT_EQ(TickLabel(-1e-12, 2), "0.00");
  EXPECT_EQ(TickLabel(-0.5, 1), "-0.5");
}

TEST(PlotAxis, EveryRangeIsKeptByMjrFigureAndHoldsItsData) {
  // mjr_figure widens a y range [a, b] to multiples of 10^floor(log10(b - a)); the figure is
  // given the axis a hundredth of a decade inside its bounds (plot_vars.cc); kept means within
  // float round-off, where a re-rounding would be a whole step of the decade off
  for (double centre : {-3000.0, -41.7, -0.3, 0.0, 0.0004, 0.4016, 7.0, 355.0, 1234.5}) {
    for (double half : {1e-5, 0.001, 0.07, 0.5, 3.0, 49.0, 260.0, 4100.0}) {
      // mjr_figure works in floats: a span below a ten-thousandth of the values is beyond it (the
      // variables' narrowest spans keep the plots above that)
      if (half < 1e-4 * std::abs(centre)) continue;
      for (int room : {2, 3, 4, 6}) {
        const double min = centre - half, max = centre + 0.7 * half;
        const PlotAxis a = NiceAxis(min, max, 1e-4, room);
        const double decade = std::pow(10.0, std::floor(std::log10(a.hi - a.lo)));
        const float lo = static_cast<float>(a.lo + 0.01 * decade);
        const float hi = static_cast<float>(a.hi - 0.01 * decade);
        const float power = std::pow(10.0f, std::floor(std::log10(hi - lo)));
        EXPECT_NEAR(std::floor(lo / power) * power, a.lo, 1e-3 * decade) << centre << " " << half;
        EXPECT_NEAR(std::ceil(hi / power) * power, a.hi, 1e-3 * decade) << centre << " " << half;
        EXPECT_LE(a.lo, min + 0.011 * decade);
        EXPECT_GE(a.hi, max - 0.011 * decade);
        EXPECT_LE(a.hi - a.lo, 20 * std::max(max - min, 1e-4));  // not mostly empty
        const std::vector<std::string> labels = Labels(a);
        for (size_t k = 0; k < labels.size(); ++k) {
          EXPECT_EQ(labels[k].find('e'), std::string::npos) << labels[k];
          if (k) {
            EXPECT_NE(labels[k], labels[k - 1]) << centre << " " << half;  // decimals enough
          }
        }
      }
    }
  }
}

TEST(PlotVars, DepthRunsDownAndHeadingIsUnwrapped) {
  auto index = [](const char* name) {
    for (int i = 0; i < kPlotVariables; ++i) {
      if (std::string(PlotVariableAt(i).name) == name) return i;
    }
    return -1;
  };
  std::deque<sim::GliderState> samples(5);
  const double depths[] = {0, 5, 10, 20, 30}, headings[] = {340, 355, 8, 20, 350};
  for (int k = 0; k < 5; ++k) {
    samples[k].depth = depths[k];
    samples[k].heading_deg = headings[k];
  }
  const PlotVariable& depth = PlotVariableAt(index("depth"));
  EXPECT_EQ(PlotValues(depth, samples, 1), (std::vector<double>{-5, -10, -20, -30}));
  EXPECT_DOUBLE_EQ(TickValue(depth, -30), 30);  // labelled as the depth it is
  const PlotVariable& heading = PlotVariableAt(index("heading"));
  const std::vector<double> h = PlotValues(heading, samples, 0);
  ASSERT_EQ(h.size(), 5u);
  EXPECT_DOUBLE_EQ(h[0], 340);
  EXPECT_NEAR(h[2], 368, 1e-9);  // through north, on upwards
  EXPECT_NEAR(h[4], 350, 1e-9);  // and back
  EXPECT_NEAR(TickValue(heading, 368), 8, 1e-9);
  EXPECT_NEAR(TickValue(heading, -10), 350, 1e-9);
}

TEST(PlotVars, FiguresStayReadable) {
  EXPECT_EQ(FiguresThatFit(464), 4);  // the plot area at 1280x800
  EXPECT_EQ(FiguresThatFit(224), 2);  // with a mission's lines: depth and pitch
  EXPECT_EQ(FiguresThatFit(40), 1);   // one however small
  for (int h : {224, 464, 580, 1000}) EXPECT_GE((h - 36) / FiguresThatFit(h), kMinFigureHeight);
}

TEST(RoundOff, TinyValuesAreZero) {
  EXPECT_EQ(SnapZero(-1.15e-17, 0.54), 0.0);
  EXPECT_EQ(SnapZero(0.0027, 0.54), 0.0027);
  EXPECT_EQ(PrintedZero(-0.004, 2), 0.0);
  EXPECT_EQ(PrintedZero(-0.006, 2), -0.006);
}

class KeyStepsTest : public glider::testing::MujocoTest {
 protected:
  KeySteps StepsOf(const char* glider) {
    std::string error;
    model_ = sim::LoadModel(SourcePath(std::string("models/") + glider + "/" + glider + ".xml"),
                            &error);
    EXPECT_TRUE(model_) << error;
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    g_ = *sim::GliderModel::Find(model_.get(), &error);
    return KeyStepsFor(model_.get(), data_.get(), g_);
  }
  // the mass travel of one press, m
  double MassPress(const KeySteps& s) const {
    return s[1] / 2 * (model_->actuator_ctrlrange[2 * g_.mass_x + 1] -
                       model_->actuator_ctrlrange[2 * g_.mass_x]);
  }
  sim::ModelPtr model_;
  sim::DataPtr data_;
  sim::GliderModel g_;
};

TEST_F(KeyStepsTest, AKeyTiltsEveryGliderAlike) {
  // the Slocum keeps the 2 mm a press its README recipe was written for
  const KeySteps slocum = StepsOf("slocum_paper");
  EXPECT_NEAR(MassPress(slocum), 0.002, 0.0001);
  EXPECT_DOUBLE_EQ(slocum[0], kDefaultKeySteps[0]);  // the bladder: 5 % of its range
  // the Seaglider, twice as quick to pitch per millimetre (its centre of buoyancy 2 mm over
  // its centre of gravity, the Slocum's 2.9 mm; 10 kg moving, not 9), moves about half as far
  const KeySteps seaglider = StepsOf("seaglider");
  EXPECT_NEAR(MassPress(seaglider), 0.00103, 0.0001);
  EXPECT_LT(seaglider[1], 0.5 * slocum[1]);
  const KeySteps seawing = StepsOf("seawing");
  EXPECT_GT(MassPress(seawing), 0.0018);
  EXPECT_LT(MassPress(seawing), 0.0021);
}

// a connected device that stands still
class StillDevice : public haptics::InputDevice {
 public:
  std::string Name() const override { return "falcon"; }
  std::vector<std::string> AxisNames() const override { return {"x", "y", "z"}; }
  std::vector<std::string> ButtonNames() const override { return {}; }
  void Poll() override {}
  const haptics::DeviceState& State() const override { return state; }
  haptics::DeviceState state;
};

TEST(PilotInputName, TheDeviceIsNamedAsThePilotChoseIt) {
  auto device = std::make_unique<StillDevice>();
  StillDevice* raw = device.get();
  raw->state.connected = true;
  PilotInput input(std::move(device), haptics::AxisMapping::Defaults("falcon"), "falcon-emulator");
  EXPECT_EQ(input.Status(), "falcon-emulator");
  EXPECT_EQ(input.DeviceName(), "falcon-emulator");
  EXPECT_EQ(input.DeviceState(), "connected");
  raw->state.connected = false;
  raw->state.status = "unplugged";
  EXPECT_EQ(input.Status(), "falcon-emulator not connected (unplugged): keyboard");
  // without a name given, the driver's own
  PilotInput plain(std::make_unique<StillDevice>(), haptics::AxisMapping::Defaults("falcon"));
  EXPECT_EQ(plain.DeviceName(), "falcon");
  EXPECT_EQ(PilotInput(nullptr, haptics::AxisMapping::Defaults("keyboard")).Status(), "keyboard");
}

TEST_F(KeyStepsTest, KeysThereAndBackLeaveAnExactZero) {
  StepsOf("seaglider");
  PilotInput input(nullptr, haptics::AxisMapping::Defaults("keyboard"));
  input.keyboard().set_steps(KeyStepsFor(model_.get(), data_.get(), g_));
  data_->ctrl[g_.mass_x] = 0;
  data_->ctrl[g_.bladder] = 0;
  for (int key : {GLFW_KEY_UP, GLFW_KEY_DOWN, GLFW_KEY_PAGE_DOWN, GLFW_KEY_PAGE_UP}) {
    for (int i = 0; i < 7; ++i) {
      input.keyboard().OnKey(key);
      input.Update(model_.get(), data_.get(), 0.016, false);
    }
  }
  // a slider shows "0", not "-1.15e-17"
  EXPECT_EQ(data_->ctrl[g_.mass_x], 0.0);
  EXPECT_EQ(data_->ctrl[g_.bladder], 0.0);
}

}  // namespace
}  // namespace glider::viewer
