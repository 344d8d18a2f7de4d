// Turns over the whole actuator range (issue 12): every glider's rudder, or its roll mass, stepped
// in a steady dive and climb gives a steady turn, never a stall or a spin, at a rate that grows
// with the command; the calibrated Slocum turns as the recorded comet Slocum did.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "glider_checks.h"
#include "tests/test_util.h"

namespace glider::testing {
namespace {

struct TurnCase {
  const char* name;
  const char* path;
  const char* column;     // rudder_deg, or gamma_deg for a glider that turns by roll
  double pitch_deg;       // the dive's pitch (the climb flies minus it)
  double mb_kg;           // the dive's net buoyancy (the climb flies minus it)
  double t_end;           // s: long enough to settle, short of the crush depth in the dive
};

void PrintTo(const TurnCase& c, std::ostream* os) { *os << c.name; }

// a steady turn, measured over the last 200 s of a flight
struct Turn {
  double rate_deg_s = 0;            // heading rate, deg/s (> 0: to starboard)
  double rate_first = 0, rate_second = 0;  // the same over each half of the window
  double max_alpha_deg = 0;         // |alpha| at most, from the command on
  double min_speed = 1e9;           // through the water, from the command on
  double straight_speed = 0;        // before the command
  double roll_deg = 0;              // mean over the window
};

double Slope(const std::vector<double>& t, const std::vector<double>& y, size_t a, size_t b) {
  Eigen::MatrixXd A(b - a, 2);
  Eigen::VectorXd Y(b - a);
  for (size_t i = a; i < b; ++i) {
    A(i - a, 0) = t[i];
    A(i - a, 1) = 1;
    Y(i - a) = y[i];
  }
  return A.colPivHouseholderQr().solve(Y)(0);
}

class TurningTest : public MujocoTest, public ::testing::WithParamInterface<TurnCase> {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    std::string error;
    m_ = sim::LoadModel(SourcePath(GetParam().path), &error);
    ASSERT_TRUE(m_) << error;
    d_.reset(mj_makeData(m_.get()));
  }

  // straight to the glide over 100 s, held to 300 s, then the command stepped in over 60 s
  Turn Fly(double sign, double command, double t_end) {
    const TurnCase& c = GetParam();
    const double pitch = sign * c.pitch_deg, mb = sign * c.mb_kg;
    char csv[300];
    std::snprintf(csv, sizeof(csv), "t,pitch_deg,mb_kg,%s\n0,0,0,0\n100,%g,%g,0\n300,%g,%g,0\n"
                  "360,%g,%g,%.17g\n", c.column, pitch, mb, pitch, mb, pitch, mb, command);
    sim::FlightOptions o;
    o.dt = 0.1;
    std::unique_ptr<sim::Flight> f = MakeFlight(m_.get(), d_.get(), csv, o);
    Turn turn;
    if (!f) return turn;
    std::vector<double> t, heading;
    double straight_sum = 0, roll_sum = 0;
    int straight_n = 0;
    double unwrapped = 0, last = std::nan("");
    EXPECT_TRUE(FlyTo(f.get(), d_.get(), t_end, [&](const sim::GliderState& s) {
      if (s.t > 250 && s.t <= 300) {
        straight_sum += s.speed;
        ++straight_n;
      }
      if (s.t > 300) {
        turn.max_alpha_deg = std::max(turn.max_alpha_deg, std::fabs(s.alpha_deg));
        turn.min_speed = std::min(turn.min_speed, s.speed);
      }
      if (s.t > t_end - 200) {
        unwrapped += std::isnan(last) ? 0 : std::remainder(s.heading_deg - last, 360.0);
        last = s.heading_deg;
        t.push_back(s.t);
        heading.push_back(unwrapped);
        roll_sum += s.roll_deg;
      }
    }, 10));
    turn.straight_speed = straight_sum / std::max(1, straight_n);
    if (t.size() < 10) return turn;
    turn.roll_deg = roll_sum / t.size();
    turn.rate_deg_s = Slope(t, heading, 0, t.size());
    turn.rate_first = Slope(t, heading, 0, t.size() / 2);
    turn.rate_second = Slope(t, heading, t.size() / 2, t.size());
    return turn;
  }

  // the command's range from the actuator (deg)
  double MaxCommand() const {
    std::string error;
    const auto g = sim::GliderModel::Find(m_.get(), &error);
    EXPECT_TRUE(g) << error;
    const int act = std::string(GetParam().column) == "rudder_deg" ? g->rudder : g->mass_roll;
    EXPECT_GE(act, 0);
    // as the schedule check converts it, so that the full range passes
    return act < 0 ? 0 : m_->actuator_ctrlrange[2 * act + 1] * (1 / (M_PI / 180));
  }

  sim::ModelPtr m_;
  sim::DataPtr d_;
};

TEST_P(TurningTest, SteadyTurnsGrowingWithTheCommandOverTheWholeRange) {
  const double max = MaxCommand();
  ASSERT_GT(max, 0);
  for (double sign : {1.0, -1.0}) {
    double last_rate = 0;
    for (double share : {0.1, 0.25, 0.5, 0.75, 1.0}) {
      const double command = share * max;
      const Turn turn = Fly(sign, command, GetParam().t_end);
      std::printf("%s %s, %s %.1f: turn %.3f deg/s (halves %.3f, %.3f), roll %.2f deg, "
                  "|alpha| <= %.2f deg, speed >= %.3f m/s (straight %.3f)\n", GetParam().name,
                  sign > 0 ? "dive" : "climb", GetParam().column, command, turn.rate_deg_s,
                  turn.rate_first, turn.rate_second, turn.roll_deg, turn.max_alpha_deg,
                  turn.min_speed, turn.straight_speed);
      EXPECT_LE(turn.max_alpha_deg, 10) << command;
      EXPECT_GE(turn.min_speed, 0.6 * turn.straight_speed) << command;
      // steady: the two halves of the window turn alike
      EXPECT_NEAR(turn.rate_first, turn.rate_second, 0.05 * std::fabs(turn.rate_deg_s) + 1e-3)
          << command;
      // to one side, and faster with a larger command
      EXPECT_GT(std::fabs(turn.rate_deg_s), std::fabs(last_rate)) << command;
      if (last_rate != 0) {
        EXPECT_GT(turn.rate_deg_s * last_rate, 0) << command;
      }
      last_rate = turn.rate_deg_s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Gliders, TurningTest,
    ::testing::Values(
        TurnCase{"slocum_paper", "models/slocum_paper/slocum_paper.xml", "rudder_deg", -26, 0.2,
                 750},
        TurnCase{"slocum_calibrated", "models/slocum_calibrated/slocum_calibrated.xml",
                 "rudder_deg", -26, 0.2, 900},
        TurnCase{"template", "models/template/glider_template.xml", "rudder_deg", -26, 0.2, 750},
        TurnCase{"seaglider", "models/seaglider/seaglider.xml", "gamma_deg", -20, 0.15, 1200},
        TurnCase{"seawing", "models/seawing/seawing.xml", "gamma_deg", -35, 0.3, 900}),
    [](const ::testing::TestParamInfo<TurnCase>& i) { return std::string(i.param.name); });

// the comet Slocum's recorded turns (../shared/data/slocum_comet_2016/csv/comet_eng.csv, 8-35 m,
// heading rate of the unwrapped m_heading between samples about 4 s apart, signed by m_fin):
// |fin| 4-6 deg (median 5.1 deg) turned at a median 0.231 deg/s, |fin| 9-11.5 deg (median
// 9.8 deg) at 0.536 deg/s, with the roll at its 3.7 deg trim throughout
class CometTurnTest : public MujocoTest {};

TEST_F(CometTurnTest, CalibratedSlocumTurnsAsTheRecordedSlocumWithin30Percent) {
  std::string error;
  sim::ModelPtr m = sim::LoadModel(SourcePath("models/slocum_calibrated/slocum_calibrated.xml"),
                                   &error);
  ASSERT_TRUE(m) << error;
  sim::DataPtr d(mj_makeData(m.get()));
  struct Recorded { double fin_deg, rate_deg_s; };
  for (const Recorded& r : {Recorded{5.1, 0.231}, Recorded{9.8, 0.536}}) {
    // comet's glide: about 26 deg of pitch with the pump near its limit
    char csv[200];
    std::snprintf(csv, sizeof(csv), "t,pitch_deg,mb_kg,rudder_deg\n0,0,0,0\n100,-26,0.2,0\n"
                  "300,-26,0.2,0\n360,-26,0.2,%g\n", r.fin_deg);
    sim::FlightOptions o;
    o.dt = 0.1;
    std::unique_ptr<sim::Flight> f = MakeFlight(m.get(), d.get(), csv, o);
    ASSERT_TRUE(f);
    double h0 = 0, h1 = 0, roll = 0;
    ASSERT_TRUE(FlyTo(f.get(), d.get(), 700));
    h0 = f->State().heading_deg;
    ASSERT_TRUE(FlyTo(f.get(), d.get(), 900));
    h1 = f->State().heading_deg;
    roll = f->State().roll_deg;
    const double rate = std::remainder(h1 - h0, 360.0) / 200;
    std::printf("fin %.1f deg: model %.3f deg/s, comet %.3f deg/s (%+.0f %%), roll %.2f deg\n",
                r.fin_deg, rate, r.rate_deg_s, 100 * (rate / r.rate_deg_s - 1), roll);
    EXPECT_NEAR(rate, r.rate_deg_s, 0.3 * r.rate_deg_s);
    EXPECT_LT(std::fabs(roll), 3);  // a flat turn: comet's roll stayed at its trim
  }
}

}  // namespace
}  // namespace glider::testing
