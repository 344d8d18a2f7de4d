// glider-check (sim/model_check.h): every shipped glider passes every check; a model broken in
// one way fails the check for that way and not the others; bad input is exit 2 with no output.
#include <cstdio>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cli_util.h"
#include "sim/check_table.h"
#include "sim/model_check.h"
#include "test_util.h"

namespace glider::testing {
namespace {

// the flights at 0.1 s (within every glider's max_timestep): steady states and stability do not
// depend on the step, and the suite stays fast
sim::CheckOptions Fast() {
  sim::CheckOptions o;
  o.dt = 0.1;
  return o;
}

CliResult RunCheck(const std::string& args) { return RunCommand(GLIDER_CHECK_BIN, args); }

// the checks (1-6) whose rows failed
std::set<int> FailedChecks(const sim::CheckReport& r) {
  std::set<int> out;
  for (const sim::CheckRow& row : r.rows) {
    if (!row.pass) out.insert(row.check);
  }
  return out;
}

// the value of the derived number whose name starts with `name` ("" and a failure if none)
std::string Derived(const sim::CheckReport& r, const std::string& name) {
  for (const sim::DerivedNumber& n : r.derived) {
    if (n.name.compare(0, name.size(), name) == 0) return n.value;
  }
  ADD_FAILURE() << "no derived number " << name;
  return "";
}

sim::CheckReport CheckXml(const std::string& xml) {
  std::string error;
  sim::ModelPtr m = LoadXmlString(xml, &error);
  EXPECT_TRUE(m) << error;
  if (!m) return {};
  sim::DataPtr d(mj_makeData(m.get()));
  const std::optional<sim::CheckReport> r = sim::CheckModel(m.get(), d.get(), "variant", Fast(),
                                                            &error);
  EXPECT_TRUE(r) << error;
  if (!r) return {};
  std::fputs(sim::CheckTable(*r).c_str(), stdout);
  return *r;
}

const std::string kTemplate = "models/template/glider_template.xml";

// the template with one text replaced, checked
sim::CheckReport CheckTemplateWith(const std::string& from, const std::string& to) {
  return CheckXml(ReplaceOnce(ReadFile(SourcePath(kTemplate)), from, to));
}

class ShippedGlider : public MujocoTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ShippedGlider, PassesEveryCheckAtItsOwnTimestep) {
  // as glider-check flies them by default (about 3.5 s each)
  std::string error;
  const std::optional<sim::CheckReport> r = sim::CheckModelFile(SourcePath(GetParam()), {},
                                                                &error);
  ASSERT_TRUE(r) << error;
  std::fputs(sim::CheckTable(*r).c_str(), stdout);
  std::set<int> checks;
  for (const sim::CheckRow& row : r->rows) {
    checks.insert(row.check);
    EXPECT_TRUE(row.pass) << row.name << ": " << row.measured << " (limit " << row.limit << ")";
  }
  EXPECT_EQ(checks, (std::set<int>{1, 2, 3, 4, 5, 6}));  // every check ran
  EXPECT_TRUE(r->passed());
  EXPECT_GE(r->derived.size(), 5u);
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedGlider,
                         ::testing::Values("models/slocum_paper/slocum_paper.xml",
                                           "models/slocum_calibrated/slocum_calibrated.xml",
                                           "models/seaglider/seaglider.xml",
                                           "models/seawing/seawing.xml", kTemplate.c_str()));

class BrokenGlider : public MujocoTest {};

TEST_F(BrokenGlider, BallastOffFailsTheAtRestCheckOnly) {
  // 0.1 L too much volume: 0.1 kg light at zero bladder (inside the pump's 0.27 kg)
  const sim::CheckReport r =
      CheckTemplateWith("key=\"volume\" value=\"0.057\"",
                        "key=\"volume\" value=\"0.0571\"");
  ASSERT_FALSE(r.rows.empty());
  EXPECT_FALSE(r.passed());
  bool named = false;
  for (const sim::CheckRow& row : r.rows) {
    if (row.name == "at rest: net buoyancy at zero bladder") {
      named = true;
      EXPECT_FALSE(row.pass);
      EXPECT_NE(row.measured.find("-0.1000 kg (light"), std::string::npos) << row.measured;
    }
  }
  EXPECT_TRUE(named);
  // the flights trim m_b from the sensed value, so only the rest check fails (rising, it
  // also pitches)
  EXPECT_EQ(FailedChecks(r), std::set<int>{2});
  // and the derived neutral volume is the one to write back
  EXPECT_EQ(Derived(r, "neutral volume").find("0.057 m^3"), 0u) << Derived(r, "neutral volume");
}

TEST_F(BrokenGlider, MassOffItsNeutralPlaceFailsTheStaticPitch) {
  // the battery 3 cm forward of r_rx0: the glider settles nose down
  const sim::CheckReport r =
      CheckTemplateWith("<body name=\"movable_mass\" pos=\"0.4016 0 0\">",
                        "<body name=\"movable_mass\" pos=\"0.4316 0 0\">");
  for (const sim::CheckRow& row : r.rows) {
    if (row.name.find("static pitch") != std::string::npos) {
      EXPECT_FALSE(row.pass) << row.measured;
    }
    if (row.name.find("static roll") != std::string::npos) {
      EXPECT_TRUE(row.pass) << row.measured;
    }
    if (row.check == 3) {
      EXPECT_TRUE(row.pass) << row.name;
    }
  }
  const std::string neutral = Derived(r, "neutral mass position");
  EXPECT_EQ(neutral.find("0.40160 m"), 0u) << neutral;
}

TEST_F(BrokenGlider, SmallWeldedShareFailsTheAddedMassMargin) {
  // 15 kg welded instead of 37.5: the plugin still accepts it (radius 0.77 < 0.85) and it
  // flies, but without the margin
  const sim::CheckReport r =
      CheckTemplateWith("mass=\"37.5\" diaginertia=\"0.4 0.5 0.7\"",
                        "mass=\"15\" diaginertia=\"0.4 0.5 0.7\"");
  ASSERT_FALSE(r.rows.empty());
  EXPECT_EQ(FailedChecks(r), std::set<int>{3});
  // the share to put there instead
  const std::string share = Derived(r, "welded added-mass share");
  EXPECT_EQ(share.find("mass 37.5 kg"), 0u) << share;
  EXPECT_NE(share.find("model: 15 kg"), std::string::npos) << share;
}

TEST_F(BrokenGlider, LateralSignsFailTheirChecks) {
  // the paper's printed K_beta sign, a side force into the sideslip: the rudder turns the
  // glider the wrong way, and fast, while the straight glides stay as they were
  const sim::CheckReport wrong_side =
      CheckTemplateWith("\"K_beta\" value=\"-43.2\"", "\"K_beta\" value=\"43.2\"");
  EXPECT_EQ(FailedChecks(wrong_side), std::set<int>{6});
  // a yaw moment turning the nose out of the flow: a kicked sideslip grows (and the straight
  // glide itself does not hold)
  const sim::CheckReport unstable =
      CheckTemplateWith("\"K_MY\" value=\"79\"", "\"K_MY\" value=\"-79\"");
  EXPECT_TRUE(FailedChecks(unstable).count(5));
  EXPECT_FALSE(FailedChecks(unstable).count(2));
  EXPECT_FALSE(FailedChecks(unstable).count(3));
}

TEST(GliderCheckCli, PassingModelExitsZeroWithTheTableAndJson) {
  const std::string json = TempDir() + "/slocum_check.json";
  const CliResult r = RunCheck(SourcePath("models/slocum_paper/slocum_paper.xml") +
                               " --dt 0.1 --json " + json);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos);
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos);
  EXPECT_NE(r.out.find("checks passed"), std::string::npos);
  ASSERT_TRUE(Exists(json));
  const std::string text = ReadFile(json);
  EXPECT_NE(text.find("\"passed\": true"), std::string::npos);
  EXPECT_NE(text.find("\"check\": 6"), std::string::npos);
}

TEST(GliderCheckCli, FailedCheckExitsOneNamingIt) {
  const std::string path = Write("light_glider.xml",
                                 ReplaceOnce(ReadFile(SourcePath(kTemplate)),
                                             "key=\"volume\" value=\"0.057\"",
                                             "key=\"volume\" value=\"0.0571\""));
  const std::string json = TempDir() + "/light.json";
  const CliResult r = RunCheck(path + " --dt 0.1 --json " + json);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const size_t row = r.out.find("at rest: net buoyancy at zero bladder");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
  EXPECT_NE(line.find("FAIL"), std::string::npos) << line;
  EXPECT_NE(r.out.find("checks FAILED"), std::string::npos) << r.out;
  ASSERT_TRUE(Exists(json));  // the report is written, failed or not
  EXPECT_NE(ReadFile(json).find("\"passed\": false"), std::string::npos);
}

TEST(GliderCheckCli, InputErrorsExitTwoWithNoOutput) {
  const std::string no_plugin = Write("no_plugin.xml",
      "<mujoco><worldbody><body><freejoint/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  const std::string broken = Write("broken.xml", "<mujoco><worldbody><body>");
  const std::string slocum = SourcePath("models/slocum_paper/slocum_paper.xml");
  struct Case { std::string args, message; };
  for (const Case& c : {Case{"", "no model given"},
                        Case{TempDir() + "/missing.xml", "cannot open model file"},
                        Case{no_plugin, "no glider.hydro plugin"},
                        Case{broken, "broken.xml"},
                        Case{slocum + " --pitch 10", "--pitch"},
                        Case{slocum + " --pitch", "--pitch needs"},
                        Case{slocum + " --mb -1", "--mb"},
                        Case{slocum + " --mb 5", "mb_kg"},
                        Case{slocum + " --dt 0.5", "max_timestep"},
                        Case{slocum + " --frobnicate", "unknown option --frobnicate"}}) {
    const std::string json = TempDir() + "/never.json";
    const CliResult r = RunCheck(c.args + " --json " + json);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_FALSE(Exists(json)) << c.args;
  }
}

TEST(GliderCheckCli, HelpNamesEveryCheckAndOption) {
  const CliResult r = RunCheck("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"--pitch", "--mb", "--dt", "--json", "neutral", "lag spectral radius",
                           "analytic", "sideslip", "turn"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

}  // namespace
}  // namespace glider::testing
