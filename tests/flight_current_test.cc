// The current in a Flight: the glider starts drifting with the water (or at rest over ground when
// asked), a schedule's current is the water's from t = 0, and every change of the current's
// target ramps opt.wind linearly over current_ramp_s.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "sim/current_ramp.h"
#include "sim/flight.h"
#include "test_util.h"

namespace glider::testing {
namespace {

using physics::Vec3;

Vec3 Wind(const mjModel* m) { return {m->opt.wind[0], m->opt.wind[1], m->opt.wind[2]}; }

// a Slocum and its flight (the fixture keeps model and data alive)
class FlightCurrent : public ::testing::Test {
 protected:
  sim::Flight& Fly(const sim::FlightOptions& options, const std::string& schedule = "") {
    m_ = LoadSlocum();
    d_.reset(mj_makeData(m_.get()));
    std::string error;
    std::optional<sim::Schedule> s;
    if (!schedule.empty()) {
      s = sim::Schedule::Parse(schedule, "current.csv", &error);
      EXPECT_TRUE(s) << error;
    }
    flight_ = sim::Flight::Create(m_.get(), d_.get(), s, options, &error);
    EXPECT_TRUE(flight_) << error;
    return *flight_;
  }
  // steps until data time t (to the step)
  void StepTo(double t) {
    std::string error;
    while (d_->time < t - 1e-9) ASSERT_TRUE(flight_->Step(&error)) << error;
  }
  Vec3 HullVelocity() const {
    const mjtNum* v = d_->qvel + flight_->glider().hull_dof;
    return {v[0], v[1], v[2]};
  }
  Vec3 HullAngularVelocity() const {
    const mjtNum* v = d_->qvel + flight_->glider().hull_dof + 3;
    return {v[0], v[1], v[2]};
  }

  sim::ModelPtr m_;
  sim::DataPtr d_;
  std::unique_ptr<sim::Flight> flight_;
};

sim::FlightOptions WithCurrent(double mps, double alpha_deg, double beta_deg) {
  sim::FlightOptions o;
  o.current_mps = mps;
  o.current_alpha_deg = alpha_deg;
  o.current_beta_deg = beta_deg;
  return o;
}

TEST_F(FlightCurrent, StartsDriftingWithTheWater) {
  sim::Flight& f = Fly(WithCurrent(0.2, 0, 90));  // 0.2 m/s towards the east
  EXPECT_NEAR(m_->opt.wind[0], 0.2, 1e-15);
  EXPECT_EQ(HullVelocity(), Wind(m_.get()));
  EXPECT_EQ(HullAngularVelocity(), Vec3::Zero());
  for (int i = 0; i < m_->nv; ++i) {
    if (i < f.glider().hull_dof || i >= f.glider().hull_dof + 3) {
      EXPECT_EQ(d_->qvel[i], 0) << i;
    }
  }
  // through the water it is at rest
  EXPECT_NEAR(f.State().speed, 0, 1e-12);
  // and so again after a reset
  StepTo(5);
  std::string error;
  ASSERT_TRUE(f.Reset(&error)) << error;
  EXPECT_EQ(HullVelocity(), Wind(m_.get()));
}

TEST_F(FlightCurrent, StartsAtRestOverGroundWhenAsked) {
  sim::FlightOptions o = WithCurrent(0.2, 0, 90);
  o.start_at_rest = true;
  sim::Flight& f = Fly(o);
  EXPECT_NEAR(m_->opt.wind[0], 0.2, 1e-15);
  EXPECT_EQ(HullVelocity(), Vec3::Zero());
  EXPECT_NEAR(f.State().speed, 0.2, 1e-12);  // the water flows past it
}

TEST_F(FlightCurrent, ScheduleCurrentIsTheWatersFromTheStart) {
  // the option's current is not the schedule's: the schedule wins at t = 0, before any step
  sim::Flight& f = Fly(WithCurrent(0.05, 0, 0),
                       "t,current_mps,current_alpha_deg,current_beta_deg\n0,0.12,180,0\n"
                       "100,0.12,180,0\n");
  EXPECT_NEAR(m_->opt.wind[1], -0.12, 1e-15);  // towards the south
  EXPECT_NEAR(m_->opt.wind[0], 0, 1e-15);
  EXPECT_EQ(HullVelocity(), Wind(m_.get()));
  EXPECT_EQ(f.current_target(), (sim::CurrentSetPoint{0.12, 180, 0}));
  // a constant schedule current never ramps: the first steps keep it
  const Vec3 start = Wind(m_.get());
  StepTo(1);
  EXPECT_EQ(Wind(m_.get()), start);
}

TEST_F(FlightCurrent, RampIsLinearAndEndsOnTheTarget) {
  sim::FlightOptions o;
  o.current_ramp_s = 10;
  sim::Flight& f = Fly(o);
  std::string error;
  ASSERT_TRUE(f.SetCurrent(0.3, 0, 90, &error)) << error;  // east
  EXPECT_EQ(f.current_target(), (sim::CurrentSetPoint{0.3, 0, 90}));
  EXPECT_EQ(Wind(m_.get()), Vec3::Zero());  // it starts where the water is
  for (double t : {2.5, 5.0, 7.5}) {
    StepTo(t);
    EXPECT_NEAR(m_->opt.wind[0], 0.3 * d_->time / 10, 1e-12) << t;
    EXPECT_NEAR(m_->opt.wind[1], 0, 1e-15) << t;
  }
  StepTo(10);
  EXPECT_NEAR(m_->opt.wind[0], 0.3, 1e-12);
  StepTo(12);
  EXPECT_EQ(Wind(m_.get()), sim::CurrentEnu({0.3, 0, 90}));  // and stays there
}

TEST_F(FlightCurrent, NewTargetMidRampStartsFromThePresentValue) {
  sim::FlightOptions o;
  o.current_ramp_s = 10;
  sim::Flight& f = Fly(o);
  std::string error;
  ASSERT_TRUE(f.SetCurrent(0.3, 0, 90, &error)) << error;  // east
  StepTo(5);
  const Vec3 present = Wind(m_.get());
  EXPECT_NEAR(present[0], 0.15, 1e-12);
  ASSERT_TRUE(f.SetCurrent(0.2, 0, 0, &error)) << error;  // north
  EXPECT_EQ(Wind(m_.get()), present);                      // no jump
  const double t0 = d_->time;
  StepTo(t0 + 5);
  const Vec3 north(0, 0.2, 0);
  const Vec3 expected = present + (north - present) * ((d_->time - t0) / 10);
  EXPECT_NEAR((Wind(m_.get()) - expected).norm(), 0, 1e-12);
  StepTo(t0 + 10);
  EXPECT_NEAR((Wind(m_.get()) - north).norm(), 0, 1e-12);
}

TEST_F(FlightCurrent, RampZeroIsImmediate) {
  sim::FlightOptions o;
  o.current_ramp_s = 0;
  sim::Flight& f = Fly(o);
  StepTo(1);
  std::string error;
  ASSERT_TRUE(f.SetCurrent(0.3, 0, 90, &error)) << error;
  EXPECT_EQ(Wind(m_.get()), sim::CurrentEnu({0.3, 0, 90}));
  StepTo(1.01);
  EXPECT_EQ(Wind(m_.get()), sim::CurrentEnu({0.3, 0, 90}));
}

TEST_F(FlightCurrent, ResetGoesBackToTheInitialCurrentAtOnce) {
  sim::Flight& f = Fly(WithCurrent(0.1, 0, 0));
  std::string error;
  ASSERT_TRUE(f.SetCurrent(0.4, 0, 90, &error)) << error;
  StepTo(3);
  ASSERT_TRUE(f.Reset(&error)) << error;
  EXPECT_EQ(f.current_target(), (sim::CurrentSetPoint{0.1, 0, 0}));
  EXPECT_EQ(Wind(m_.get()), sim::CurrentEnu({0.1, 0, 0}));
  EXPECT_EQ(HullVelocity(), Wind(m_.get()));
}

TEST_F(FlightCurrent, BadSetPointsAreRefusedAndChangeNothing) {
  sim::Flight& f = Fly(WithCurrent(0.1, 0, 0));
  const Vec3 before = Wind(m_.get());
  struct Case { double mps, alpha, beta; const char* message; };
  const Case cases[] = {
      {-0.1, 0, 0, "current intensity -0.1 m/s is out of range: ocean currents are 0 to 10"},
      {10.5, 0, 0, "current intensity 10.5 m/s is out of range"},
      {NAN, 0, 0, "current intensity nan m/s is out of range"},
      {0.1, INFINITY, 0, "current angles must be finite"},
      {0.1, 0, NAN, "current angles must be finite"},
  };
  for (const Case& c : cases) {
    std::string error;
    EXPECT_FALSE(f.SetCurrent(c.mps, c.alpha, c.beta, &error)) << c.message;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
  }
  EXPECT_EQ(f.current_target(), (sim::CurrentSetPoint{0.1, 0, 0}));
  EXPECT_EQ(Wind(m_.get()), before);
}

TEST(FlightCurrentOptions, BadRampIsRefused) {
  sim::ModelPtr m = LoadSlocum();
  sim::DataPtr d(mj_makeData(m.get()));
  for (double ramp : {-1.0, static_cast<double>(NAN), static_cast<double>(INFINITY)}) {
    sim::FlightOptions o;
    o.current_ramp_s = ramp;
    std::string error;
    EXPECT_FALSE(sim::Flight::Create(m.get(), d.get(), std::nullopt, o, &error)) << ramp;
    EXPECT_NE(error.find("must be a finite number of seconds >= 0"), std::string::npos) << error;
  }
}

TEST_F(FlightCurrent, ScheduleCurrentThatChangesEveryStepLagsByTheRampTime) {
  // V_c climbs 0.003 m/s each second: each step retargets from the present value, a first-order
  // lag of time constant T = 30 s, so after a while the water is about T behind the schedule
  sim::Flight& f = Fly({}, "t,current_mps,current_beta_deg\n0,0,90\n100,0.3,90\n");
  (void)f;
  StepTo(100);
  const double T = 30, rate = 0.003;
  const double lagged = rate * (100 - T * (1 - std::exp(-100 / T)));  // the lag's exact answer
  EXPECT_NEAR(m_->opt.wind[0], lagged, 0.01 * lagged);
  EXPECT_NEAR(m_->opt.wind[0], rate * (100 - T), 0.05 * rate * (100 - T));
}

TEST_F(FlightCurrent, OptWindWrittenFromOutsideIsTheCurrentAtOnce) {
  // MuJoCo's tools (and Python users) edit opt.wind live: the flight keeps what they wrote
  sim::Flight& f = Fly({});
  StepTo(1);
  m_->opt.wind[1] = 0.25;
  StepTo(2);
  EXPECT_EQ(Wind(m_.get()), Vec3(0, 0.25, 0));
  EXPECT_NEAR(f.current_target().mps, 0.25, 1e-15);
  // and it is the model's own current for a reset (no --current given)
  std::string error;
  ASSERT_TRUE(f.Reset(&error)) << error;
  EXPECT_EQ(Wind(m_.get()), Vec3(0, 0.25, 0));
  EXPECT_EQ(HullVelocity(), Vec3(0, 0.25, 0));
}

TEST(CurrentSetPoint, PaperFormAndWorldVectorAgree) {
  // eq. 11: alpha_c = 180 deg, beta_c = 0 is towards the south; beta_c = 90 deg towards the east
  EXPECT_NEAR((sim::CurrentEnu({0.12, 180, 0}) - Vec3(0, -0.12, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((sim::CurrentEnu({0.3, 0, 90}) - Vec3(0.3, 0, 0)).norm(), 0, 1e-15);
  const sim::CurrentSetPoint c = sim::CurrentSetPointOf(Vec3(0.1, 0.2, -0.05));
  EXPECT_NEAR((sim::CurrentEnu(c) - Vec3(0.1, 0.2, -0.05)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace glider::testing
