// Axis mapping: the file format and its errors, the arithmetic (dead zone, inversion, rates,
// clamping), AxisFor as the inverse of a position binding, Check, and the shipped files.
#include "haptics/axis_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

AxisMapping MustParse(const std::string& text) {
  std::string error;
  auto m = AxisMapping::Parse(text, "test.map", &error);
  EXPECT_TRUE(m.has_value()) << error;
  return m ? *m : AxisMapping();
}

std::string ParseError(const std::string& text) {
  std::string error;
  auto m = AxisMapping::Parse(text, "bad.map", &error);
  EXPECT_FALSE(m.has_value()) << text;
  return error;
}

DeviceState Axes(std::vector<double> axes) {
  DeviceState s;
  s.connected = true;
  s.axes = std::move(axes);
  return s;
}

TEST(AxisMapping, ParsesAGoodFile) {
  const AxisMapping m = MustParse(
      "# a comment\n"
      "device falcon\n"
      "\n"
      "axis z bladder position range=-0.5,1 dead_zone=0.1 invert  # trailing comment\n"
      "axis x mass_roll rate rate=0.3\n"
      "feedback enabled spring=3 damping=0.1 contact=0.25 max=5\n");
  EXPECT_EQ(m.device(), "falcon");
  ASSERT_EQ(m.bindings().size(), 2u);
  const AxisBinding& b = m.bindings()[0];
  EXPECT_EQ(b.axis, "z");
  EXPECT_EQ(b.actuator, "bladder");
  EXPECT_EQ(b.mode, AxisMode::kPosition);
  EXPECT_EQ(b.lo, -0.5);
  EXPECT_EQ(b.hi, 1.0);
  EXPECT_EQ(b.dead_zone, 0.1);
  EXPECT_TRUE(b.invert);
  EXPECT_EQ(b.line, 4);
  const AxisBinding& r = m.bindings()[1];
  EXPECT_EQ(r.mode, AxisMode::kRate);
  EXPECT_EQ(r.rate, 0.3);
  EXPECT_EQ(r.dead_zone, 0.05);  // the default
  EXPECT_FALSE(r.invert);
  EXPECT_TRUE(m.feedback.enabled);
  EXPECT_EQ(m.feedback.spring_n, 3.0);
  EXPECT_EQ(m.feedback.damping, 0.1);
  EXPECT_EQ(m.feedback.contact_gain, 0.25);
  EXPECT_EQ(m.feedback.max_force_n, 5.0);
}

TEST(AxisMapping, EmptyTextIsAnEmptyMapping) {
  const AxisMapping m = MustParse("# nothing\n\n");
  EXPECT_TRUE(m.bindings().empty());
  EXPECT_EQ(m.device(), "");
  EXPECT_FALSE(m.feedback.enabled);
}

TEST(AxisMapping, ErrorsNameTheFileLineAndProblem) {
  EXPECT_EQ(ParseError("device falcon\naxes z bladder position\n"),
            "bad.map:2: unknown keyword 'axes' (expected device, axis or feedback)");
  EXPECT_EQ(ParseError("axis z bladder position dead_zone=abc\n"),
            "bad.map:1: bad number 'abc' for dead_zone");
  EXPECT_EQ(ParseError("axis z bladder position dead_zone=nan\n"),
            "bad.map:1: bad number 'nan' for dead_zone");
  EXPECT_EQ(ParseError("axis z bladder rate rate=inf\n"), "bad.map:1: bad number 'inf' for rate");
  EXPECT_EQ(ParseError("axis z bladder position range=-1,nan\n"),
            "bad.map:1: bad range '-1,nan' (expected range=LO,HI, finite numbers)");
  EXPECT_EQ(ParseError("axis z bladder position dead_zone=1\n"),
            "bad.map:1: dead_zone 1 must be in [0, 1)");
  EXPECT_EQ(ParseError("axis z bladder position dead_zone=-0.1\n"),
            "bad.map:1: dead_zone -0.1 must be in [0, 1)");
  EXPECT_EQ(ParseError("axis z bladder position\n# x\naxis y bladder rate\n"),
            "bad.map:3: actuator 'bladder' is already bound on line 1");
  EXPECT_EQ(ParseError("axis z bladder sideways\n"),
            "bad.map:1: unknown mode 'sideways' (expected position or rate)");
  EXPECT_EQ(ParseError("axis z bladder\n"),
            "bad.map:1: axis needs AXIS ACTUATOR MODE [options] (MODE: position or rate)");
  EXPECT_EQ(ParseError("axis z bladder position speed=2\n"),
            "bad.map:1: unknown axis option 'speed=2' (expected range=LO,HI, dead_zone=X, "
            "rate=X or invert)");
  EXPECT_EQ(ParseError("axis z bladder position rate=0.3\n"),
            "bad.map:1: rate= is for rate bindings (a position binding takes range=)");
  EXPECT_EQ(ParseError("axis z bladder rate range=-1,1\n"),
            "bad.map:1: range= is for position bindings (a rate binding takes rate=)");
  EXPECT_EQ(ParseError("axis z bladder rate rate=0\n"),
            "bad.map:1: rate 0 must be > 0 (fraction of the range per second)");
  EXPECT_EQ(ParseError("axis z bladder position range=1,1\n"),
            "bad.map:1: range 1,1 must lie in [-1, 1] with LO != HI (fractions of the actuator's "
            "ctrlrange)");
  EXPECT_EQ(ParseError("device joystick\n"),
            "bad.map:1: unknown device 'joystick' (expected falcon, gamepad, spacemouse or "
            "keyboard)");
  EXPECT_EQ(ParseError("device falcon\ndevice gamepad\n"),
            "bad.map:2: second device line (the first is line 1)");
  EXPECT_EQ(ParseError("feedback enabled spring=x\n"), "bad.map:1: bad number 'x' for spring");
  EXPECT_EQ(ParseError("feedback max=20\n"), "bad.map:1: max 20 N is above the Falcon's safe 8 N");
  EXPECT_EQ(ParseError("feedback contact=-1\n"), "bad.map:1: contact -1 must be >= 0");
  EXPECT_EQ(ParseError("feedback loud\n"),
            "bad.map:1: unknown feedback option 'loud' (expected enabled, disabled, spring=N, "
            "damping=X, contact=X or max=N)");
}

TEST(AxisMapping, MissingFile) {
  std::string error;
  EXPECT_FALSE(AxisMapping::Load("/nonexistent/dir/x.map", &error).has_value());
  EXPECT_EQ(error, "/nonexistent/dir/x.map: cannot open");
}

TEST(AxisMapping, PositionDeadZoneAndInvert) {
  const AxisMapping m = MustParse(
      "axis a bladder position dead_zone=0.2\n"
      "axis b mass_x position dead_zone=0.2 invert\n"
      "axis c rudder position range=0,1 dead_zone=0\n");
  const std::vector<std::string> names = {"a", "b", "c"};
  std::map<std::string, double> c;
  m.Apply(names, Axes({0.1, 0.1, -1.0}), 0.01, &c);
  EXPECT_EQ(c["bladder"], 0.0);  // inside the dead zone
  EXPECT_EQ(c["mass_x"], 0.0);
  EXPECT_EQ(c["rudder"], 0.0);   // range 0..1: axis -1 gives 0
  m.Apply(names, Axes({0.6, 0.6, 1.0}), 0.01, &c);
  EXPECT_NEAR(c["bladder"], 0.5, 1e-12);  // (0.6 - 0.2) / 0.8
  EXPECT_NEAR(c["mass_x"], -0.5, 1e-12);
  EXPECT_NEAR(c["rudder"], 1.0, 1e-12);
  m.Apply(names, Axes({1.0, -1.0, 0.0}), 0.01, &c);
  EXPECT_NEAR(c["bladder"], 1.0, 1e-12);  // full deflection still reaches the end
  EXPECT_NEAR(c["mass_x"], 1.0, 1e-12);
  EXPECT_NEAR(c["rudder"], 0.5, 1e-12);
  // beyond [-1, 1] and NaN
  m.Apply(names, Axes({7.0, kNaN, 0.0}), 0.01, &c);
  EXPECT_EQ(c["bladder"], 1.0);
  EXPECT_NEAR(c["mass_x"], 1.0, 1e-12);  // left as it was
}

TEST(AxisMapping, RateIntegratesOverDtAndClamps) {
  const AxisMapping m = MustParse("axis y bladder rate rate=0.25 dead_zone=0\n");
  std::map<std::string, double> c;
  m.Apply({"y"}, Axes({1.0}), 0.1, &c);  // missing command starts at 0
  EXPECT_NEAR(c["bladder"], 0.05, 1e-12);  // 0.25 of the 2-wide range per second
  for (int i = 0; i < 10; ++i) m.Apply({"y"}, Axes({-0.5}), 0.1, &c);
  EXPECT_NEAR(c["bladder"], 0.05 - 0.25, 1e-12);
  m.Apply({"y"}, Axes({0.0}), 10.0, &c);  // centred: holds
  EXPECT_NEAR(c["bladder"], -0.2, 1e-12);
  m.Apply({"y"}, Axes({1.0}), 100.0, &c);
  EXPECT_EQ(c["bladder"], 1.0);
  m.Apply({"y"}, Axes({-1.0}), 100.0, &c);
  EXPECT_EQ(c["bladder"], -1.0);
  m.Apply({"y"}, Axes({1.0}), kNaN, &c);  // a bad dt does not move it
  EXPECT_EQ(c["bladder"], -1.0);
  m.Apply({"y"}, Axes({kNaN}), 1.0, &c);
  EXPECT_EQ(c["bladder"], -1.0);
}

TEST(AxisMapping, UnknownOrMissingAxesLeaveCommands) {
  const AxisMapping m = MustParse("axis q bladder position\naxis y mass_x position\n");
  std::map<std::string, double> c = {{"bladder", 0.3}, {"mass_x", 0.4}};
  m.Apply({"x", "y"}, Axes({0.0}), 0.01, &c);  // q is not a device axis, y has no value
  EXPECT_EQ(c["bladder"], 0.3);
  EXPECT_EQ(c["mass_x"], 0.4);
}

TEST(AxisMapping, AxisForInvertsPositionBindings) {
  const AxisMapping m = MustParse(
      "axis a bladder position dead_zone=0.1\n"
      "axis b mass_x position range=-0.5,1 dead_zone=0.2 invert\n"
      "axis c mass_roll rate\n");
  const std::vector<std::string> names = {"a", "b", "c"};
  for (double a : {-1.0, -0.7, -0.3, 0.25, 0.5, 1.0}) {
    for (double b : {-1.0, -0.6, 0.4, 0.9}) {
      std::map<std::string, double> c;
      m.Apply(names, Axes({a, b, 0.0}), 0.01, &c);
      ASSERT_TRUE(m.AxisFor("a", c).has_value());
      EXPECT_NEAR(*m.AxisFor("a", c), a, 1e-12);
      EXPECT_NEAR(*m.AxisFor("b", c), b, 1e-12);
      // and applying the returned axis gives the command back
      std::map<std::string, double> again;
      m.Apply(names, Axes({*m.AxisFor("a", c), *m.AxisFor("b", c), 0.0}), 0.01, &again);
      EXPECT_NEAR(again["bladder"], c["bladder"], 1e-12);
      EXPECT_NEAR(again["mass_x"], c["mass_x"], 1e-12);
    }
  }
  std::map<std::string, double> c = {{"bladder", 0.0}, {"mass_roll", 0.2}};
  EXPECT_EQ(*m.AxisFor("a", c), 0.0);
  EXPECT_FALSE(m.AxisFor("c", c).has_value());  // rate
  EXPECT_FALSE(m.AxisFor("z", c).has_value());  // unbound
  EXPECT_FALSE(m.AxisFor("b", c).has_value());  // no mass_x command
  c["bladder"] = 5.0;  // out of range: the end of the axis
  EXPECT_EQ(*m.AxisFor("a", c), 1.0);
}

TEST(AxisMapping, CheckNamesMissingAxesAndActuators) {
  const AxisMapping m = MustParse("axis z bladder position\n\naxis w rudder rate\n");
  std::string error;
  EXPECT_TRUE(m.Check({"x", "y", "z", "w"}, {"bladder", "rudder"}, &error)) << error;
  EXPECT_EQ(error, "");
  EXPECT_FALSE(m.Check({"x", "y", "z"}, {"bladder", "mass_x"}, &error));
  EXPECT_EQ(error,
            "test.map:3: axis 'w' is not on this device (its axes: x, y, z)\n"
            "test.map:3: actuator 'rudder' is not in the model (its actuators: bladder, mass_x)");
}

// same device, bindings (in any order: Apply does not depend on it) and feedback
void ExpectSame(const AxisMapping& a, const AxisMapping& b) {
  EXPECT_EQ(a.device(), b.device());
  auto by_actuator = [](const AxisMapping& m) {
    std::vector<AxisBinding> v = m.bindings();
    std::sort(v.begin(), v.end(),
              [](const AxisBinding& x, const AxisBinding& y) { return x.actuator < y.actuator; });
    return v;
  };
  const auto ba = by_actuator(a), bb = by_actuator(b);
  ASSERT_EQ(ba.size(), bb.size());
  for (size_t i = 0; i < ba.size(); ++i) {
    const AxisBinding &x = ba[i], &y = bb[i];
    SCOPED_TRACE(x.actuator);
    EXPECT_EQ(x.axis, y.axis);
    EXPECT_EQ(x.actuator, y.actuator);
    EXPECT_EQ(x.mode, y.mode);
    EXPECT_EQ(x.lo, y.lo);
    EXPECT_EQ(x.hi, y.hi);
    EXPECT_EQ(x.dead_zone, y.dead_zone);
    EXPECT_EQ(x.invert, y.invert);
    EXPECT_EQ(x.rate, y.rate);
  }
  EXPECT_EQ(a.feedback.enabled, b.feedback.enabled);
  EXPECT_EQ(a.feedback.spring_n, b.feedback.spring_n);
  EXPECT_EQ(a.feedback.damping, b.feedback.damping);
  EXPECT_EQ(a.feedback.contact_gain, b.feedback.contact_gain);
  EXPECT_EQ(a.feedback.max_force_n, b.feedback.max_force_n);
}

TEST(AxisMapping, ShippedFilesEqualTheDefaults) {
  for (const std::string kind : {"falcon", "gamepad", "spacemouse"}) {
    SCOPED_TRACE(kind);
    std::string error;
    const auto file =
        AxisMapping::Load(std::string(GLIDER_SOURCE_DIR) + "/haptics/mappings/" + kind + ".map",
                          &error);
    ASSERT_TRUE(file.has_value()) << error;
    const AxisMapping defaults = AxisMapping::Defaults(kind);
    EXPECT_EQ(file->device(), kind);
    EXPECT_FALSE(defaults.bindings().empty());
    ExpectSame(*file, defaults);
  }
}

TEST(AxisMapping, DefaultsCoverTheActuatorsOnce) {
  const std::vector<std::string> actuators = {"bladder", "mass_x", "mass_roll", "rudder"};
  const std::map<std::string, std::vector<std::string>> axes = {
      {"falcon", {"x", "y", "z"}},
      {"gamepad", {"left_x", "left_y", "right_x", "right_y", "left_trigger", "right_trigger"}},
      {"spacemouse", {"x", "y", "z", "rx", "ry", "rz"}},
      {"keyboard", {"bladder", "mass_x", "mass_roll", "rudder"}}};
  for (const auto& [kind, names] : axes) {
    SCOPED_TRACE(kind);
    const AxisMapping m = AxisMapping::Defaults(kind);
    std::string error;
    EXPECT_TRUE(m.Check(names, actuators, &error)) << error;
    EXPECT_EQ(m.device(), kind);
  }
  EXPECT_EQ(AxisMapping::Defaults("falcon").bindings().size(), 3u);
  EXPECT_EQ(AxisMapping::Defaults("gamepad").bindings().size(), 4u);
  EXPECT_TRUE(AxisMapping::Defaults("theremin").bindings().empty());
}

TEST(AxisMapping, KeyboardDefaultsPassCommandsThrough) {
  const AxisMapping m = AxisMapping::Defaults("keyboard");
  const std::vector<std::string> names = {"bladder", "mass_x", "mass_roll", "rudder"};
  std::map<std::string, double> c;
  m.Apply(names, Axes({0.01, -0.3, 0.7, -1.0}), 0.01, &c);
  EXPECT_NEAR(c["bladder"], 0.01, 1e-12);  // no dead zone eats a small key step
  EXPECT_NEAR(c["mass_x"], -0.3, 1e-12);
  EXPECT_NEAR(c["mass_roll"], 0.7, 1e-12);
  EXPECT_NEAR(c["rudder"], -1.0, 1e-12);
}

TEST(AxisMapping, FalconDefaultSigns) {
  // grip up: lighter; pushed in (z smaller): mass forward; right: mass to port (roll right)
  const AxisMapping m = AxisMapping::Defaults("falcon");
  std::map<std::string, double> c;
  m.Apply({"x", "y", "z"}, Axes({0.5, 0.5, -0.5}), 0.01, &c);
  EXPECT_GT(c["bladder"], 0.0);
  EXPECT_GT(c["mass_x"], 0.0);
  EXPECT_LT(c["mass_roll"], 0.0);
}

TEST(AxisMapping, GamepadAndSpaceMouseDefaultSigns) {
  // gamepad: left stick pulled back (+y) and right (+x); right stick pulled back and right
  const AxisMapping pad = AxisMapping::Defaults("gamepad");
  std::map<std::string, double> c;
  pad.Apply({"left_x", "left_y", "right_x", "right_y"}, Axes({1, 1, 1, 1}), 1.0, &c);
  EXPECT_LT(c["mass_x"], 0.0);     // nose up
  EXPECT_LT(c["mass_roll"], 0.0);  // roll to starboard
  EXPECT_GT(c["rudder"], 0.0);     // turn to starboard
  EXPECT_GT(c["bladder"], 0.0);    // lighter
  // SpaceMouse (libspnav: z away from the user): pushed away, lifted, tilted right (rz > 0),
  // twisted clockwise from above (ry < 0)
  const AxisMapping mouse = AxisMapping::Defaults("spacemouse");
  c.clear();
  mouse.Apply({"x", "y", "z", "rx", "ry", "rz"}, Axes({0, 1, 1, 0, -1, 1}), 1.0, &c);
  EXPECT_GT(c["mass_x"], 0.0);     // nose down
  EXPECT_GT(c["bladder"], 0.0);    // lighter
  EXPECT_LT(c["mass_roll"], 0.0);  // roll to starboard
  EXPECT_GT(c["rudder"], 0.0);     // turn to starboard
}

TEST(AxisMapping, FormatParsesBack) {
  for (const std::string kind : {"falcon", "gamepad", "spacemouse", "keyboard"}) {
    const AxisMapping m = AxisMapping::Defaults(kind);
    ExpectSame(MustParse(FormatMapping(m)), m);
  }
}

// found by fuzz/axis_mapping_fuzzer: 15 digits printed dead_zone 0.9999999999999999 as "1",
// which the parser rejects; every number must print back to itself exactly
TEST(AxisMapping, FormatKeepsEveryDigit) {
  const AxisMapping m = MustParse(
      "axis x mass_x position range=-0.30000000000000004,0.7 dead_zone=0.9999999999999999\n"
      "axis y bladder rate rate=0.12345678901234567 dead_zone=0\n"
      "feedback spring=1.0000000000000002 max=3.9999999999999996\n");
  const std::string text = FormatMapping(m);
  std::string error;
  const auto back = AxisMapping::Parse(text, "formatted.map", &error);
  ASSERT_TRUE(back.has_value()) << error << "\n" << text;
  ASSERT_EQ(back->bindings().size(), 2u);
  EXPECT_EQ(back->bindings()[0].dead_zone, 0.9999999999999999);
  EXPECT_EQ(back->bindings()[0].lo, -0.30000000000000004);
  EXPECT_EQ(back->bindings()[1].rate, 0.12345678901234567);
  EXPECT_EQ(back->feedback.spring_n, 1.0000000000000002);
  EXPECT_EQ(back->feedback.max_force_n, 3.9999999999999996);
  EXPECT_EQ(FormatMapping(*back), text);
  // the short form where it is exact
  EXPECT_NE(text.find("range=-0.30000000000000004,0.7 "), std::string::npos) << text;
}

}  // namespace
}  // namespace haptics
