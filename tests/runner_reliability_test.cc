// glider-run against what fuzzing and extreme runs found (issue "Reliability"): MuJoCo errors,
// special output files, non-finite physics, step-count overflow, bad model timesteps, two runs on
// one output, MuJoCo's log file, timesteps past a model's accuracy limit and the crush depth.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_util.h"
#include "test_util.h"

namespace glider::testing {
namespace {

CliResult RunCli(const std::string& args) { return RunCommand(GLIDER_RUN_BIN, args); }

const std::string kSlocum = SourcePath("models/slocum_paper/slocum_paper.xml");
const std::string kSeabed = SourcePath("models/scenes/slocum_paper_seafloor_flat.xml");

// the data rows of a run CSV (header dropped), each checked to have every column
std::vector<std::vector<std::string>> Rows(const std::string& path) {
  auto rows = ReadCsv(ReadFile(path));
  EXPECT_FALSE(rows.empty()) << path;
  if (rows.empty()) return rows;
  const size_t n = rows[0].size();
  rows.erase(rows.begin());
  for (const auto& r : rows) EXPECT_EQ(r.size(), n) << path;
  return rows;
}

// the Slocum with one substitution, written into the temp dir
std::string SlocumWith(const std::string& name, const std::string& from, const std::string& to) {
  return Write(name, ReplaceOnce(ReadFile(kSlocum), from, to));
}

mode_t Type(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

TEST(RunnerReliability, StartingInsideTheSeabedIsAnInputError) {
  // 1 m into the seabed: all 14 contacts at once overflowed the old 32 KB arena at t = 0; with
  // room for them the seabed would throw the glider out at tens of m/s
  const std::string out = TempDir() + "/rammed.csv";
  const CliResult r = RunCli(kSeabed + " --depth0 31 --duration 20 --out " + out + " --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("inside geom 'seabed'"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(out));
}

TEST(RunnerReliability, HeavyLandingsFlyOnAtEveryTimestep) {
  // dives onto the seabed at the timesteps the scene allows (4 of 32 such landings at dt 0.25
  // ended with MuJoCo out of memory)
  const std::string out = TempDir() + "/landing.csv";
  const std::string sched = Write("land.csv", "t,mb_kg,pitch_deg\n0,0.27,-35\n");
  for (const std::string dt : {"0.01", "0.05", "0.1"}) {
    for (const std::string heading : {"0", "123"}) {
      const CliResult r = RunCli(kSeabed + " --schedule " + sched + " --depth0 25 --heading " +
                                 heading + " --dt " + dt + " --duration 300 --out " + out +
                                 " --log-interval 10 --quiet");
      ASSERT_EQ(r.status, 0) << dt << ": " << r.err;
      const auto rows = Rows(out);
      ASSERT_EQ(rows.size(), 31u);
      EXPECT_GT(std::stod(rows.back()[3]), 28.8) << dt;  // resting on the seabed (30 m) on its
      // wings and nose, not through it
      EXPECT_LT(std::stod(rows.back()[3]), 30) << dt;
    }
  }
  // beyond the seabed's own limit (0.1 s: landings diverged at 0.25 s) a flight is refused
  const CliResult r = RunCli(kSeabed + " --dt 0.25 --duration 10 --out " + out + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("larger than this scene's limit, 0.1 s"), std::string::npos) << r.err;
}

TEST(RunnerReliability, DroppedContactsStopTheFlight) {
  // twelve coincident seabed planes in a 16 KB arena: the landing's 36 contacts do not fit.
  // MuJoCo 4 drops them with a warning (3.x raised an error) and the hull would sink through the
  // seabed; the flight must stop there instead, as for an error
  std::string planes;
  for (int i = 0; i < 12; ++i) {
    planes += "<geom name='bed" + std::to_string(i) + "' type='plane' size='200 200 0.1' "
              "pos='0 0 -3' condim='3'/>";
  }
  const std::string scene = Write(
      "slocum_twelve_beds.xml", "<mujoco><include file='" +
                                    SourcePath("models/slocum_paper/slocum_paper.xml") +
                                    "'/><worldbody>" + planes +
                                    "</worldbody><size memory='16K'/></mujoco>");
  const std::string sched = Write("dive.csv", "t,pitch_deg,bladder_cc\n0,-35,-270\n");
  const std::string out = TempDir() + "/dropped.csv";
  const CliResult r = RunCli(scene + " --schedule " + sched + " --duration 60 --out " + out +
                             " --quiet");
  EXPECT_EQ(r.status, 1) << r.err;
  // (3.x ran out of arena memory here instead)
  EXPECT_TRUE(r.err.find("dropped contacts or constraints") != std::string::npos ||
              (mj_version() < 4000000 && r.err.find("out of memory") != std::string::npos))
      << r.err;
  EXPECT_NE(r.err.find("<size memory> is too small"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(out));
  EXPECT_TRUE(Exists(out + ".partial"));
}

TEST(RunnerReliability, MujocoErrorIsExitOneNamingTheTime) {
  // an arena far too small for a landing: MuJoCo's error must come back, not end the process
  // with its own message; the rows flown are kept
  const std::string scene = ReadFile(kSeabed);
  const std::string glider = SlocumWith("slocum_tiny_arena.xml", "memory=\"256K\"",
                                        "memory=\"4K\"");
  const std::string tiny = Write(
      "seabed_tiny_arena.xml",
      ReplaceOnce(ReplaceOnce(scene, "\"../slocum_paper/slocum_paper.xml", "\"" + glider),
                  "file=\"env/", "file=\"" + SourcePath("models/scenes/env/")));
  const std::string sched = Write("heavy.csv", "t,mb_kg,pitch_deg\n0,0.27,-35\n");
  const std::string out = TempDir() + "/oom.csv";
  const CliResult r = RunCli(tiny + " --schedule " + sched + " --depth0 28 --duration 200 --out " +
                             out + " --quiet");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("the simulation failed at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out of memory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<size memory> is too small"), std::string::npos) << r.err;
  EXPECT_FALSE(Exists(out));
  EXPECT_TRUE(Exists(out + ".partial"));
}

TEST(RunnerReliability, SpecialOutputFilesAreWrittenNotReplaced) {
  // a character device (the machine's /dev/null, made here) stays one
  const std::string dev = TempDir() + "/fake_null";
  unlink(dev.c_str());
  ASSERT_EQ(mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "needs root";
  CliResult r = RunCli(kSlocum + " --duration 2 --out " + dev + " --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Type(dev), static_cast<mode_t>(S_IFCHR));
  // a FIFO gets the rows, in order, and stays a FIFO
  const std::string fifo = TempDir() + "/pipe";
  unlink(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string copy = TempDir() + "/from_pipe.csv";
  r = RunCli(kSlocum + " --duration 3 --out " + fifo + " --quiet & cat " + fifo + " > " + copy +
             "; wait");
  EXPECT_EQ(Type(fifo), static_cast<mode_t>(S_IFIFO));
  EXPECT_EQ(Rows(copy).size(), 4u);
  // a symlink is followed on purpose: its target gets the rows, the link stays
  const std::string target = TempDir() + "/target.csv", link = TempDir() + "/link.csv";
  unlink(link.c_str());
  unlink(target.c_str());
  ASSERT_EQ(symlink(target.c_str(), link.c_str()), 0);
  r = RunCli(kSlocum + " --duration 2 --out " + link + " --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Type(link), static_cast<mode_t>(S_IFLNK));
  EXPECT_EQ(Rows(target).size(), 3u);
  // a directory is refused, and left alone
  r = RunCli(kSlocum + " --duration 2 --out " + TempDir() + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(RunnerReliability, TwoRunsOnOneOutputDoNotMix) {
  const std::string out = TempDir() + "/shared.csv";
  const std::string a = "--duration 200 --current 0.1,0,0 --out " + out + " --quiet";
  const std::string b = "--duration 100 --out " + out + " --quiet";
  const std::string both = kSlocum + " " + a + " & " + GLIDER_RUN_BIN + " " + kSlocum + " " + b +
                           " & wait";
  const CliResult r = RunCli(both);
  EXPECT_EQ(r.status, 0) << r.err;
  // one run's file whole, the other's gone: 201 or 101 rows, each complete
  const auto rows = Rows(out);
  EXPECT_TRUE(rows.size() == 201 || rows.size() == 101) << rows.size();
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(std::stod(rows[i][0]), i) << i;
}

TEST(RunnerReliability, NonFinitePhysicsIsAnError) {
  const std::string out = TempDir() + "/never.csv";
  struct Case { std::string args, message; };
  const std::vector<Case> cases = {
      {kSlocum + " --current 1e300,0,0", "current intensity 1e+300 m/s is out of range"},
      {SlocumWith("wind_nan.xml", "wind=\"0 0 0\"", "wind=\"nan 0 0\""),
       "<option wind> (the current) is nan m/s"},
      {SlocumWith("wind_fast.xml", "wind=\"0 0 0\"", "wind=\"30 0 0\""),
       "<option wind> (the current) is 30 m/s"},
      {SlocumWith("volume_huge.xml", "key=\"volume\" value=\"0.057\"",
                  "key=\"volume\" value=\"1e308\""),
       "config key 'volume': value '1e308' is out of range"},
      {SlocumWith("rudder_huge.xml", "key=\"rudder_area\" value=\"0.015\"",
                  "key=\"rudder_area\" value=\"1e308\""),
       "config key 'rudder_area': value '1e308' is out of range"},
  };
  for (const Case& c : cases) {
    const CliResult r = RunCli(c.args + " --duration 3 --out " + out + " --quiet");
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << " -> " << r.err;
    EXPECT_FALSE(Exists(out));
  }
}

TEST(RunnerReliability, StepCountsThatOverflowAreRefused) {
  const std::string out = TempDir() + "/never.csv";
  const std::string far = Write("far.csv", "t,pitch_deg\n0,0\n1e19,0\n");
  struct Case { std::string args, message; };
  const std::vector<Case> cases = {
      {"--duration 1e19", "duration 1e+19 s at timestep 0.01 s is 1e+21 steps"},
      {"--schedule " + far, "(the duration is the schedule's last t: give --duration)"},
      {"--dt 1e-300 --duration 10", "steps: at most 1e+10 in one run"},
  };
  for (const Case& c : cases) {
    const CliResult r = RunCli(kSlocum + " " + c.args + " --out " + out + " --quiet");
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << " -> " << r.err;
    EXPECT_FALSE(Exists(out));
  }
  // a log interval past the end: the first and the last row only (it logged every step)
  const std::string two = TempDir() + "/two_rows.csv";
  const CliResult r = RunCli(kSlocum + " --duration 5 --log-interval 1e300 --out " + two +
                             " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = Rows(two);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(std::stod(rows[1][0]), 5);
}

TEST(RunnerReliability, TheModelsOwnTimestepIsChecked) {
  const std::string out = TempDir() + "/never.csv";
  for (const std::string bad : {"0", "-0.01", "nan", "5"}) {
    const std::string model = SlocumWith("dt_" + bad + ".xml", "timestep=\"0.01\"",
                                         "timestep=\"" + bad + "\"");
    const CliResult r = RunCli(model + " --duration 3 --out " + out + " --quiet");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("<option timestep=\"" + bad.substr(0, 3)), std::string::npos)
        << bad << ": " << r.err;
    EXPECT_FALSE(Exists(out));
  }
}

TEST(RunnerReliability, TimestepsPastTheAccuracyLimitAreRefused) {
  // dt 0.3-0.4 flew the paper cycle to 60 m instead of 76.6 m, and said nothing
  const std::string out = TempDir() + "/never.csv";
  for (const std::string dt : {"0.3", "0.4"}) {
    const CliResult r = RunCli(kSlocum + " --dt " + dt + " --duration 10 --out " + out +
                               " --quiet");
    EXPECT_EQ(r.status, 2) << dt;
    EXPECT_NE(r.err.find("larger than this glider's accuracy limit, 0.25 s"), std::string::npos)
        << r.err;
    EXPECT_FALSE(Exists(out));
  }
  EXPECT_EQ(RunCli(kSlocum + " --dt 0.25 --duration 10 --out " + out + " --quiet").status, 0);
}

TEST(RunnerReliability, TheCrushDepthEndsTheFlight) {
  // full heavy for a day reached 44,858 m; the shallow Slocum's hull fails at 300 m
  const std::string sched = Write("sink.csv", "t,mb_kg,pitch_deg\n0,0.27,-80\n");
  const std::string out = TempDir() + "/sink.csv.out";
  const CliResult r = RunCli(kSlocum + " --schedule " + sched + " --duration 86400 --dt 0.25 " +
                             "--log-interval 60 --out " + out + " --quiet");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("passed its crush depth of 300 m"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the simulation failed at t = "), std::string::npos) << r.err;
  const auto rows = Rows(out + ".partial");
  ASSERT_FALSE(rows.empty());
  EXPECT_LT(std::stod(rows.back()[3]), 301);  // depth column: it never got much further
  // and a start below it is refused outright
  EXPECT_EQ(RunCli(kSlocum + " --depth0 400 --duration 1 --quiet").status, 2);
}

TEST(RunnerReliability, HowOftenRowsAreLoggedDoesNotChangeTheFlight) {
  // reading the state recomputes the sensors; the m_b schedule once read them back and flew
  // 4 cm differently over the paper cycle when every step was logged
  const std::string sched = SourcePath("missions/paper_cycle.csv");
  const std::string sparse = TempDir() + "/sparse.csv", dense = TempDir() + "/dense.csv";
  ASSERT_EQ(RunCli(kSlocum + " --schedule " + sched + " --log-interval 600 --out " + sparse +
                   " --quiet").status, 0);
  ASSERT_EQ(RunCli(kSlocum + " --schedule " + sched + " --log-interval 0.01 --out " + dense +
                   " --quiet").status, 0);
  const auto a = Rows(sparse), b = Rows(dense);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 60001u);
  EXPECT_EQ(a.back(), b.back());  // the same numbers, to the last digit
}

TEST(RunnerReliability, MujocoWarningsGoToStderrNotALogFile) {
  // MuJoCo's own fluid model switched on: the plugin warns while the model loads
  const std::string model = SlocumWith("fluid_on.xml", "density=\"0\" viscosity=\"0\"",
                                       "density=\"1000\" viscosity=\"0\"");
  const std::string dir = TempDir() + "/cwd";
  mkdir(dir.c_str(), 0755);
  const CliResult r = RunCommand("cd " + dir + " && " + GLIDER_RUN_BIN,
                                 model + " --duration 1 --out run.csv --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("glider-run: MuJoCo warning: glider.hydro: opt.density"),
            std::string::npos) << r.err;
  EXPECT_FALSE(Exists(dir + "/MUJOCO_LOG.TXT"));
}

}  // namespace
}  // namespace glider::testing
