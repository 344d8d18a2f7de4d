// Why an open-water yo timetable drifts: the real-time benchmark's 30-day yos (100 s transitions,
// 300 s glides, pitch -35/+35 deg, m_b +-0.27 kg, the paper's Slocum) climb a little more per
// cycle than they dive. This flies some cycles and splits each into its four phases (transition
// at the top, dive, transition at the bottom, climb), at several timesteps, with the constant
// pitch moment K_M0 switched off, and with the independent reference integration
// (reference/zhang_reference.h, RK4) driven by the mass position and m_b the MuJoCo flight
// recorded. Prints one JSON object.
//
//   glider-drift-bench [CYCLES]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_models.h"
#include "reference/zhang_reference.h"
#include "sim/flight.h"

namespace glider::bench {
namespace {

constexpr double kTransition = 100, kGlide = 300, kPeriod = 2 * (kTransition + kGlide);

std::string YoSchedule(int cycles) {
  std::ostringstream s;
  s << "t,pitch_deg,mb_kg\n0,0,0\n";
  for (int k = 0; k < cycles; ++k) {
    const double t = k * kPeriod;
    s << t + 100 << ",-35,0.27\n" << t + 400 << ",-35,0.27\n";
    s << t + 500 << ",35,-0.27\n" << t + 800 << ",35,-0.27\n";
  }
  return s.str();
}

sim::ModelPtr Slocum(bool with_km0) {
  const std::string xml = SlocumXml();
  return CompileXml(with_km0 ? xml : Replace(xml, "<config key=\"K_M0\" value=\"0.28\"/>",
                                             "<config key=\"K_M0\" value=\"0\"/>"));
}

// a flight sampled every `sample` s: time, depth, pitch, vertical speed, m_b, r_rx
struct Sample { double t, depth, pitch_deg, v_down, mb_kg, rrx_m; };

// the four phases of each cycle, averaged over cycles 1..N-1 (cycle 0 starts from level)
struct Phases {
  double top = 0, dive = 0, bottom = 0, climb = 0;  // depth change, m (+ deeper)
  double dive_pitch = 0, climb_pitch = 0;           // mean pitch in the glides, deg
  double dive_w = 0, climb_w = 0;                   // mean v_down in the last 200 s of each glide
  double dive_mb = 0, climb_mb = 0;                 // mean m_b in the glides, kg
  double first_range[2] = {0, 0}, last_range[2] = {0, 0};
  double drift() const { return top + dive + bottom + climb; }
};

Phases Split(const std::vector<Sample>& s, double sample, int cycles) {
  auto at = [&](double t) { return s[std::min(s.size() - 1, size_t(std::lround(t / sample)))]; };
  Phases p;
  int n = 0;
  for (int k = 1; k < cycles; ++k, ++n) {
    const double t0 = k * kPeriod;
    p.top += at(t0 + 100).depth - at(t0).depth;
    p.dive += at(t0 + 400).depth - at(t0 + 100).depth;
    p.bottom += at(t0 + 500).depth - at(t0 + 400).depth;
    p.climb += at(t0 + 800).depth - at(t0 + 500).depth;
    double dp = 0, cp = 0, dw = 0, cw = 0, dm = 0, cm = 0;
    int np = 0, nw = 0;
    for (double t = 0; t < 300; t += sample, ++np) {
      dp += at(t0 + 100 + t).pitch_deg, cp += at(t0 + 500 + t).pitch_deg;
      dm += at(t0 + 100 + t).mb_kg, cm += at(t0 + 500 + t).mb_kg;
      if (t >= 100) dw += at(t0 + 100 + t).v_down, cw += at(t0 + 500 + t).v_down, ++nw;
    }
    p.dive_pitch += dp / np, p.climb_pitch += cp / np;
    p.dive_w += dw / nw, p.climb_w += cw / nw;
    p.dive_mb += dm / np, p.climb_mb += cm / np;
  }
  for (double* x : {&p.top, &p.dive, &p.bottom, &p.climb, &p.dive_pitch, &p.climb_pitch, &p.dive_w,
                    &p.climb_w, &p.dive_mb, &p.climb_mb}) {
    *x /= n;
  }
  auto range = [&](int k, double* r) {
    r[0] = 1e300, r[1] = -1e300;
    for (double t = k * kPeriod; t <= (k + 1) * kPeriod; t += sample) {
      r[0] = std::min(r[0], at(t).depth), r[1] = std::max(r[1], at(t).depth);
    }
  };
  range(0, p.first_range);
  range(cycles - 1, p.last_range);
  return p;
}

std::vector<Sample> FlyMujoco(mjModel* m, double dt, int cycles, double sample) {
  sim::DataPtr d(mj_makeData(m));
  std::string error;
  std::optional<sim::Schedule> schedule = sim::Schedule::Parse(YoSchedule(cycles), "yo", &error);
  sim::FlightOptions options;
  options.dt = dt;
  options.heading_deg = 0;
  options.enforce_max_timestep = false;
  std::unique_ptr<sim::Flight> f;
  if (schedule) f = sim::Flight::Create(m, d.get(), *schedule, options, &error);
  if (!f) {
    std::fprintf(stderr, "bench: %s\n", error.c_str());
    std::exit(2);
  }
  std::vector<Sample> out;
  const long steps = std::lround(cycles * kPeriod / dt), every = std::max(1L, std::lround(sample / dt));
  auto record = [&] {
    const sim::GliderState s = f->State();
    out.push_back({s.t, s.depth, s.pitch_deg, s.v_down, s.mb_kg, s.rrx_m});
  };
  record();
  for (long i = 1; i <= steps; ++i) {
    if (!f->Step(&error)) {
      std::fprintf(stderr, "bench: %s\n", error.c_str());
      std::exit(1);
    }
    if (i % every == 0) record();
  }
  return out;
}

// the reference integration driven by a recorded flight's r_rx and m_b (linear in between)
std::vector<Sample> FlyReference(const std::vector<Sample>& inputs, double input_dt, bool with_km0,
                                 double dt, double sample) {
  reference::Params p;
  if (!with_km0) p.K_M0 = 0;
  const reference::InputFn u = [&](double t) {
    const double x = std::clamp(t / input_dt, 0.0, double(inputs.size() - 1));
    const size_t i = std::min(inputs.size() - 2, size_t(x));
    const double s = x - i;
    reference::Inputs in;
    in.r_rx = inputs[i].rrx_m + s * (inputs[i + 1].rrx_m - inputs[i].rrx_m);
    in.m_b = inputs[i].mb_kg + s * (inputs[i + 1].mb_kg - inputs[i].mb_kg);
    return in;
  };
  std::vector<Sample> out;
  const long every = std::max(1L, std::lround(sample / dt));
  long i = 0;
  reference::integrate(p, reference::State{}, u, reference::Vec3::Zero(), 0, inputs.back().t, dt,
                       reference::Method::kRk4, [&](double t, const reference::State& x) {
                         if (i++ % every) return;
                         const reference::Vec3 v = reference::R_EB(x.euler) * x.V;
                         const reference::Inputs in = u(t);
                         out.push_back({t, x.b.z(), x.euler.y() * 180 / M_PI, v.z(), in.m_b, in.r_rx});
                       });
  return out;
}

std::string Json(const char* label, double dt, const Phases& p) {
  char buf[900];
  std::snprintf(buf, sizeof(buf),
                "{\"run\": \"%s\", \"dt\": %g, \"drift_per_cycle_m\": %.4f, \"top_transition_m\": %.4f, "
                "\"dive_glide_m\": %.4f, \"bottom_transition_m\": %.4f, \"climb_glide_m\": %.4f, "
                "\"dive_pitch_deg\": %.4f, \"climb_pitch_deg\": %.4f, \"dive_w_mps\": %.6f, "
                "\"climb_w_mps\": %.6f, \"dive_mb_kg\": %.5f, \"climb_mb_kg\": %.5f, "
                "\"first_cycle_depth_m\": [%.2f, %.2f], \"last_cycle_depth_m\": [%.2f, %.2f]}",
                label, dt, p.drift(), p.top, p.dive, p.bottom, p.climb, p.dive_pitch, p.climb_pitch,
                p.dive_w, p.climb_w, p.dive_mb, p.climb_mb, p.first_range[0], p.first_range[1],
                p.last_range[0], p.last_range[1]);
  return buf;
}

}  // namespace
}  // namespace glider::bench

int main(int argc, char** argv) {
  using namespace glider::bench;
  mju_user_warning = [](const char*) {};
  const int cycles = argc > 1 ? std::max(3, std::atoi(argv[1])) : 20;
  const double sample = 0.05;  // s; also the recorded inputs' spacing for the reference
  std::vector<std::string> rows;
  glider::sim::ModelPtr m = Slocum(true), flat = Slocum(false);
  std::vector<Sample> recorded, recorded_flat;
  // the state is read once a second, as glider-run logs it; at dt 0.05 also after every step
  // (the reference's inputs), which reads the sensors between steps
  for (double dt : {0.05, 0.1, 0.25}) {
    rows.push_back(Json("MuJoCo (plugin, pitch autopilot)", dt,
                        Split(FlyMujoco(m.get(), dt, cycles, 1), 1, cycles)));
  }
  recorded = FlyMujoco(m.get(), 0.05, cycles, sample);
  rows.push_back(Json("MuJoCo, the state read after every step", 0.05, Split(recorded, sample, cycles)));
  recorded_flat = FlyMujoco(flat.get(), 0.05, cycles, sample);
  rows.push_back(Json("MuJoCo, K_M0 = 0", 0.05, Split(recorded_flat, sample, cycles)));
  for (double dt : {0.05, 0.01}) {
    rows.push_back(Json("reference RK4, MuJoCo's r_rx(t) and m_b(t)", dt,
                        Split(FlyReference(recorded, sample, true, dt, sample), sample, cycles)));
  }
  rows.push_back(Json("reference RK4, K_M0 = 0, its r_rx(t) and m_b(t)", 0.05,
                      Split(FlyReference(recorded_flat, sample, false, 0.05, sample), sample, cycles)));
  std::printf("{\"cycles\": %d, \"cycle_s\": %g, \"runs\": [", cycles, kPeriod);
  for (size_t i = 0; i < rows.size(); ++i) std::printf("%s\n  %s", i ? "," : "", rows[i].c_str());
  std::printf("]}\n");
  return 0;
}
