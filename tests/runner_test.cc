// glider-run from the outside: usage errors and exit codes, input errors that leave no output,
// the output's columns and units, and a runtime failure reported with its time.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_util.h"
#include "sim/run_log.h"
#include "test_util.h"

namespace glider::testing {
namespace {

using Result = CliResult;

Result RunCli(const std::string& args) { return RunCommand(GLIDER_RUN_BIN, args); }

const std::string kSlocum = SourcePath("models/slocum_paper/slocum_paper.xml");

TEST(Runner, HelpExplainsEveryFlag) {
  const Result r = RunCli("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* flag : {"--schedule", "--duration", "--dt", "--current", "--depth0",
                           "--heading", "--start-at-rest", "--current-ramp", "--out",
                           "--log-interval", "--quiet", "--help"}) {
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  }
}

TEST(Runner, UsageErrorsExitTwo) {
  struct Case { std::string args, message; };
  const std::vector<Case> cases = {
      {"", "no model given"},
      {kSlocum + " --bogus", "unknown option --bogus"},
      {kSlocum + " --dt abc", "--dt: 'abc' is not a number"},
      {kSlocum + " --dt 0", "--dt must be in (0, 1] s"},
      {kSlocum + " --duration -5", "--duration must be positive"},
      {kSlocum + " --current 0.1,180", "--current: '0.1,180' is not VC,ALPHA_C_DEG,BETA_C_DEG"},
      {kSlocum + " --depth0 -1", "--depth0 cannot be negative"},
      {kSlocum + " --schedule", "--schedule needs a file"},
      {kSlocum + " --current-ramp -1", "--current-ramp cannot be negative"},
      {kSlocum + " --current-ramp abc", "--current-ramp: 'abc' is not a number"},
      {kSlocum + " --current-ramp inf", "--current-ramp: 'inf' is not a number"},
      {kSlocum + " --current-ramp", "--current-ramp needs seconds"},
      {kSlocum + " --start-at-rest=yes", "unknown option --start-at-rest=yes"},
      {kSlocum + " other.xml", "unexpected argument 'other.xml'"},
      {"/nonexistent/glider.xml", "/nonexistent/glider.xml: cannot open model file"},
  };
  for (const Case& c : cases) {
    const Result r = RunCli(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << " -> " << r.err;
  }
}

TEST(Runner, InputErrorsNameFileLineColumnAndLeaveNoOutput) {
  const std::string out = TempDir() + "/never.csv";
  struct Case { std::string schedule, message; };
  const std::vector<Case> cases = {
      {"t,pitch_deg\n0,0\n10,nan\n", "bad1.csv:3:2: 'nan' is not a finite number"},
      {"t,rrx_m\n0,0.40\n10,0.50\n", "bad2.csv:3:2: rrx_m 0.5 is out of range: this model "
                                     "allows 0.3516 to 0.4516 m"},
      {"t,mb_kg\n0,0\n10,0.4\n", "bad3.csv:3:2: mb_kg 0.4 is out of range"},
      {"t,rudder_deg\n0,0\n10,30\n", "bad4.csv:3:2: rudder_deg 30 is out of range: this model "
                                      "allows -25.7831 to 25.7831 deg"},
      {"t,pitch_deg\n0,0\n10,95\n", "bad5.csv:3:2: pitch_deg 95 is out of range"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string sched = Write("bad" + std::to_string(++i) + ".csv", c.schedule);
    const Result r = RunCli(kSlocum + " --schedule " + sched + " --out " + out);
    EXPECT_EQ(r.status, 2) << c.schedule;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(Exists(out));
    EXPECT_FALSE(Exists(out + ".partial"));
  }
  // a column the model has no actuator for
  const std::string no_rudder = Write(
      "slocum_no_rudder.xml",
      ReplaceOnce(ReadFile(kSlocum), "<pid name=\"rudder\" joint=\"rudder_hinge\"", "<pid name=\"fin\" joint=\"rudder_hinge\""));
  const Result nr = RunCli(no_rudder + " --schedule " + Write("r.csv", "t,rudder_deg\n0,0\n") +
                           " --out " + out);
  EXPECT_EQ(nr.status, 2);
  EXPECT_NE(nr.err.find("r.csv:1:2: column rudder_deg needs a rudder actuator"),
            std::string::npos) << nr.err;
  EXPECT_FALSE(Exists(out));
  // an unwritable output is an input error too
  const Result r = RunCli(kSlocum + " --duration 1 --out /nonexistent/dir/run.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir/run.csv: cannot write"), std::string::npos) << r.err;
}

TEST(Runner, WritesTheContractColumnsInTheirUnits) {
  const std::string sched = Write("dive.csv", "t,pitch_deg,mb_kg\n0,0,0\n100,-35,0.27\n300,-35,0.27\n");
  const std::string out = TempDir() + "/dive_run.csv";
  const Result r = RunCli(kSlocum + " --schedule " + sched + " --out " + out +
                       " --dt 0.02 --log-interval 5 --heading 0 --depth0 10 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  const auto rows = ReadCsv(ReadFile(out));
  ASSERT_EQ(rows.size(), 1u + 300 / 5 + 1);
  EXPECT_EQ(rows[0], sim::RunColumns());
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < rows[0].size(); ++i) if (rows[0][i] == name) return i;
    ADD_FAILURE() << name;
    return size_t{0};
  };
  const auto& first = rows[1];
  const auto& last = rows.back();
  EXPECT_EQ(std::stod(first[col("t")]), 0);
  EXPECT_EQ(std::stod(last[col("t")]), 300);
  EXPECT_NEAR(std::stod(first[col("depth")]), 10, 1e-9);         // m, positive down
  EXPECT_NEAR(std::stod(first[col("heading_deg")]), 0, 1e-6);    // compass deg
  EXPECT_GT(std::stod(last[col("depth")]), 100);                  // it dived
  EXPECT_NEAR(std::stod(last[col("pitch_deg")]), -35, 0.5);       // degrees
  EXPECT_GT(std::stod(last[col("north")]), 50);                   // heading north
  EXPECT_NEAR(std::stod(last[col("mb_kg")]), 0.27, 1e-3);         // kg
  EXPECT_NEAR(std::stod(last[col("bladder_cc")]), -270, 1);       // cc (heavy: volume down)
  EXPECT_GT(std::stod(last[col("v_down")]), 0.3);                 // NED, m/s
  EXPECT_GT(std::stod(last[col("u")]), 0.5);                      // FRD, m/s
  EXPECT_NEAR(std::stod(last[col("alpha_deg")]), 1.17, 0.05);     // degrees
  EXPECT_GT(std::stod(last[col("rrx_m")]), 0.43);                 // m, forward of neutral
}

TEST(Runner, CurrentFlagAndStdout) {
  const Result r = RunCli(kSlocum + " --duration 2 --current 0.12,180,0 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = ReadCsv(r.out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], sim::RunColumns());
}

// a column of a run CSV's row, by name
double Cell(const std::vector<std::vector<std::string>>& rows, size_t row, const char* name) {
  for (size_t i = 0; i < rows[0].size(); ++i) {
    if (rows[0][i] == name && row < rows.size()) return std::stod(rows[row][i]);
  }
  ADD_FAILURE() << name << " row " << row;
  return NAN;
}

// the water's velocity (north, east, down) from a row: ground velocity less the flow through
// the water (u, v, w, FRD) turned into NED by the attitude
std::array<double, 3> WaterNed(const std::vector<std::vector<std::string>>& rows, size_t row) {
  constexpr double kDeg = M_PI / 180;
  const double phi = Cell(rows, row, "roll_deg") * kDeg, th = Cell(rows, row, "pitch_deg") * kDeg,
               psi = Cell(rows, row, "heading_deg") * kDeg;
  const double u = Cell(rows, row, "u"), v = Cell(rows, row, "v"), w = Cell(rows, row, "w");
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(th), st = std::sin(th),
               cp = std::cos(psi), sp = std::sin(psi);
  // R_NB = Rz(psi) Ry(theta) Rx(phi)
  const double n = cp * ct * u + (cp * st * sf - sp * cf) * v + (cp * st * cf + sp * sf) * w;
  const double e = sp * ct * u + (sp * st * sf + cp * cf) * v + (sp * st * cf - cp * sf) * w;
  const double d = -st * u + ct * sf * v + ct * cf * w;
  return {Cell(rows, row, "v_north") - n, Cell(rows, row, "v_east") - e,
          Cell(rows, row, "v_down") - d};
}

TEST(Runner, StartsWithTheWaterUnlessAtRest) {
  // 0.12 m/s towards the south: the first row drifts with it, or is still over ground
  auto first_row = [](const std::string& flags) {
    const Result r = RunCli(kSlocum + " --duration 1 --current 0.12,180,0 --quiet" + flags);
    EXPECT_EQ(r.status, 0) << r.err;
    return ReadCsv(r.out);
  };
  const auto drifting = first_row(""), at_rest = first_row(" --start-at-rest");
  EXPECT_NEAR(Cell(drifting, 1, "v_north"), -0.12, 1e-9);
  EXPECT_NEAR(Cell(drifting, 1, "speed"), 0, 1e-9);  // no flow through the water
  EXPECT_NEAR(Cell(at_rest, 1, "v_north"), 0, 1e-12);
  EXPECT_NEAR(Cell(at_rest, 1, "speed"), 0.12, 1e-9);
  for (const auto* rows : {&drifting, &at_rest}) EXPECT_NEAR(WaterNed(*rows, 1)[0], -0.12, 1e-9);
}

TEST(Runner, CurrentRampFlagTimesAScheduledChange) {
  // the schedule turns a 0.2 m/s eastward current on at t = 10 s: with --current-ramp 20 the
  // water is half-way at t = 20 s and there at 30 s; with 0 at once
  const std::string sched = Write("gust.csv", "t,current_mps,current_beta_deg\n0,0,90\n10,0,90\n"
                                              "10.01,0.2,90\n60,0.2,90\n");
  auto fly = [&](const std::string& flags) {
    const Result r = RunCli(kSlocum + " --schedule " + sched + " --quiet" + flags);
    EXPECT_EQ(r.status, 0) << r.err;
    return ReadCsv(r.out);
  };
  const auto ramped = fly(" --current-ramp 20"), at_once = fly(" --current-ramp 0"),
             by_default = fly("");
  ASSERT_EQ(ramped.size(), 62u);  // header, t = 0 .. 60
  std::printf("water east at 15, 20, 30 s: %.4f %.4f %.4f m/s (20 s ramp), %.4f m/s at 20 s "
              "(default), %.4f m/s at 11 s (at once)\n", WaterNed(ramped, 16)[1],
              WaterNed(ramped, 21)[1], WaterNed(ramped, 31)[1], WaterNed(by_default, 21)[1],
              WaterNed(at_once, 12)[1]);
  EXPECT_NEAR(WaterNed(ramped, 10)[1], 0, 1e-9);
  EXPECT_NEAR(WaterNed(ramped, 16)[1], 0.05, 2e-3);
  EXPECT_NEAR(WaterNed(ramped, 21)[1], 0.1, 2e-3);
  EXPECT_NEAR(WaterNed(ramped, 31)[1], 0.2, 2e-3);
  EXPECT_NEAR(WaterNed(ramped, 32)[1], 0.2, 1e-9);
  EXPECT_NEAR(WaterNed(by_default, 21)[1], 0.2 / 3, 2e-3);  // 30 s by default
  EXPECT_NEAR(WaterNed(at_once, 12)[1], 0.2, 1e-9);
}

TEST(Runner, RuntimeFailureExitsOneWithTheTime) {
  // RK4 integrates the stiff battery drive explicitly: the state runs away within a second
  const std::string xml = ReplaceOnce(ReadFile(kSlocum), "integrator=\"implicitfast\"",
                                      "integrator=\"RK4\"");
  const std::string model = Write("slocum_rk4.xml", xml);
  const std::string sched = Write("move.csv", "t,rrx_m\n0,0.4016\n10,0.4416\n");
  const std::string out = TempDir() + "/failed.csv";
  const Result r = RunCli(model + " --schedule " + sched + " --out " + out + " --quiet");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("the simulation failed at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the state diverged"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(out));              // no file that looks complete
  EXPECT_TRUE(Exists(out + ".partial"));  // but the rows flown are kept
}

}  // namespace
}  // namespace glider::testing
