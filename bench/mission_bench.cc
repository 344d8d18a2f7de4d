// Whole-mission benchmarks, printed as one JSON object: accuracy against timestep, real-time
// factors of the paper's cycle and of a 30-day mission, Monte Carlo throughput on 1..N threads,
// and memory per simulated glider. scripts/run-benchmarks.sh turns it into docs/benchmarks.md.
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_models.h"
#include "reference/steady_glide.h"
#include "sim/flight.h"
#include "sim/run.h"

namespace glider::bench {
namespace {

constexpr double kDeg = M_PI / 180;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

sim::Schedule ParseOrDie(const std::string& text) {
  std::string error;
  auto s = sim::Schedule::Parse(text, "bench", &error);
  if (!s) {
    std::fprintf(stderr, "bench: %s\n", error.c_str());
    std::exit(2);
  }
  return *s;
}

sim::Schedule PaperCycle() {
  return ParseOrDie("t,pitch_deg,mb_kg\n0,0,0\n50,0,0\n150,-35,0.27\n250,-35,0.27\n"
                    "350,35,-0.27\n450,35,-0.27\n550,0,0\n600,0,0\n");
}

// yos between the surface and about 200 m for `days`: 100 s transitions, 300 s glides
sim::Schedule YoMission(double days) {
  std::ostringstream s;
  s << "t,pitch_deg,mb_kg\n0,0,0\n";
  double t = 0;
  while (t < days * 86400) {
    s << t + 100 << ",-35,0.27\n" << t + 400 << ",-35,0.27\n";
    s << t + 500 << ",35,-0.27\n" << t + 800 << ",35,-0.27\n";
    t += 800;
  }
  return ParseOrDie(s.str());
}

struct Track {
  std::vector<sim::GliderState> states;  // one per logged interval
  bool ok = true;
  std::string error;
  double wall = 0;
};

// flies a schedule with the pitch autopilot, logging once per `log` seconds. The benchmarks
// measure the accuracy limit itself, so the model's max_timestep is not enforced here.
Track Fly(mjModel* m, const sim::Schedule& schedule, double dt, double duration, double log) {
  Track tr;
  sim::DataPtr d(mj_makeData(m));
  sim::FlightOptions options;
  options.dt = dt;
  options.heading_deg = 0;
  options.enforce_max_timestep = false;
  auto f = sim::Flight::Create(m, d.get(), schedule, options, &tr.error);
  if (!f) {
    std::fprintf(stderr, "bench: %s\n", tr.error.c_str());
    std::exit(2);
  }
  const long steps = std::lround(duration / dt), every = std::max(1L, std::lround(log / dt));
  const auto start = Clock::now();
  tr.states.push_back(f->State());
  for (long i = 1; i <= steps && tr.ok; ++i) {
    tr.ok = f->Step(&tr.error);
    if (i % every == 0) tr.states.push_back(f->State());
  }
  tr.wall = Seconds(start);
  return tr;
}

Track Fly(const sim::Schedule& schedule, double dt, double duration, double log) {
  static sim::ModelPtr m = LoadSlocumVariant(Water::kPlugin);
  return Fly(m.get(), schedule, dt, duration, log);
}

// a glider of models/ and a cycle it can fly within its own actuator ranges: the paper's cycle
// (level, dive, climb, level) at its own pitch and m_b set points, its times stretched by
// `scale` where the drives need longer (the Seaglider's pump moves 1.35 cc/s)
struct GliderCycle {
  const char* name;  // models/<name>/<name>.xml
  double pitch_deg;  // dive pitch; the climb flies +pitch_deg
  double mb_kg;      // dive m_b; the climb flies -mb_kg
  double scale;      // 1: the paper's 600 s
};

constexpr GliderCycle kGliders[] = {
    {"slocum_paper", 35, 0.27, 1},        // the paper's cycle itself
    {"slocum_calibrated", 25, 0.23, 1},   // the sea data's pitch; pump +-0.239 kg at 1025
    {"seaglider", 20, 0.15, 2.5},         // the basestation law's published 150 g, 20 deg
    {"seawing", 35, 0.25, 1}};            // Zhang's spiral pitch; bladder +-0.3 kg

std::string ModelPath(const GliderCycle& g) {
  return std::string("models/") + g.name + "/" + g.name + ".xml";
}

std::string Row(double t, double pitch, double mb) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%g,%g,%g\n", t, pitch, mb);
  return buf;
}

sim::Schedule Cycle(const GliderCycle& g) {
  const double k = g.scale, p = g.pitch_deg, b = g.mb_kg;
  return ParseOrDie("t,pitch_deg,mb_kg\n" + Row(0, 0, 0) + Row(50 * k, 0, 0) + Row(150 * k, -p, b) +
                    Row(250 * k, -p, b) + Row(350 * k, p, -b) + Row(450 * k, p, -b) +
                    Row(550 * k, 0, 0) + Row(600 * k, 0, 0));
}

// the dive held: a transition, then 400 s (times the scale) at the dive set points
sim::Schedule Hold(const GliderCycle& g) {
  return ParseOrDie("t,pitch_deg,mb_kg\n" + Row(0, 0, 0) + Row(100 * g.scale, -g.pitch_deg, g.mb_kg) +
                    Row(500 * g.scale, -g.pitch_deg, g.mb_kg));
}

// speed, alpha and glide angle of a steady glide against the same glide flown at a fine step
double SteadyError(const sim::GliderState& s, const sim::GliderState& f) {
  return std::max({std::fabs(s.speed / f.speed - 1), std::fabs(s.alpha_deg / f.alpha_deg - 1),
                   std::fabs((s.pitch_deg - s.alpha_deg) / (f.pitch_deg - f.alpha_deg) - 1)});
}

constexpr double kTimesteps[] = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.275, 0.3,
                                 0.4,   0.5,  0.6,  0.75, 1.0};

// accuracy of one glider's cycle and steady dive at each timestep, against 1 ms runs of the same
// model (for the paper's Slocum the steady glide is also checked against the analytic balance)
std::string AccuracyCurve(const GliderCycle& g, double* best_dt) {
  sim::ModelPtr m = LoadRepoModel(ModelPath(g));
  const sim::Schedule cycle = Cycle(g), hold = Hold(g);
  const double cycle_s = 600 * g.scale, hold_s = 500 * g.scale;
  const Track fine = Fly(m.get(), cycle, 0.001, cycle_s, 1);
  const Track fine_hold = Fly(m.get(), hold, 0.001, hold_s, hold_s);
  if (!fine.ok || !fine_hold.ok) {
    std::fprintf(stderr, "bench: %s: the 1 ms reference run failed: %s%s\n", g.name,
                 fine.error.c_str(), fine_hold.error.c_str());
    std::exit(1);
  }
  const sim::GliderState& steady = fine_hold.states.back();
  double path = 0, max_depth = 0;
  for (size_t i = 1; i < fine.states.size(); ++i) {
    const auto &a = fine.states[i], &b = fine.states[i - 1];
    path += std::hypot(std::hypot(a.north - b.north, a.east - b.east), a.depth - b.depth);
    max_depth = std::max(max_depth, a.depth);
  }
  const bool analytic = std::string(g.name) == "slocum_paper";
  const reference::Params p;
  std::ostringstream out;
  char buf[600];
  std::snprintf(buf, sizeof(buf),
                "{\"model\": \"%s\", \"pitch_deg\": %g, \"mb_kg\": %g, \"cycle_s\": %g, "
                "\"path_m\": %.1f, \"max_depth_m\": %.2f, \"steady_speed_mps\": %.4f, "
                "\"steady_alpha_deg\": %.4f, \"rows\": [",
                g.name, g.pitch_deg, g.mb_kg, cycle_s, path, max_depth, steady.speed,
                steady.alpha_deg);
  out << buf;
  *best_dt = 0;
  bool all_passed = true;
  for (double dt : kTimesteps) {
    const Track t = Fly(m.get(), cycle, dt, cycle_s, 1);
    double pos = 0, speed = 0, depth = 0;
    for (size_t i = 1; t.ok && i < t.states.size() && i < fine.states.size(); ++i) {
      const auto& a = t.states[i];
      const auto& b = fine.states[i];
      pos = std::max(pos, std::hypot(std::hypot(a.north - b.north, a.east - b.east), a.depth - b.depth));
      speed = std::max(speed, std::fabs(a.speed - b.speed));
      depth = std::max(depth, a.depth);
    }
    double glide = 1;
    const Track h = Fly(m.get(), hold, dt, hold_s, hold_s);
    if (t.ok && h.ok) {
      const auto& s = h.states.back();
      glide = SteadyError(s, steady);
      if (analytic) {
        const reference::SteadyGlide e = reference::steady_glide(p, s.pitch_deg * kDeg, s.mb_kg);
        glide = std::max({glide, std::fabs(s.speed / e.V - 1), std::fabs(s.alpha_deg * kDeg / e.alpha - 1),
                          std::fabs((s.pitch_deg - s.alpha_deg) * kDeg / e.xi - 1)});
      }
    }
    const bool stable = t.ok && h.ok && std::isfinite(pos) && std::isfinite(glide);
    const double pos_rel = stable ? pos / path : 1, speed_rel = stable ? speed / steady.speed : 1;
    // the criterion: the steady glide within 0.5 % of the fine step's (and of the analytic
    // balance where there is one), and the cycle's track within 0.5 % of its length (a coarse
    // step can settle on another branch in the ramps); the limit is the largest timestep up to
    // which every timestep passes
    const bool passed = stable && glide < 0.005 && pos_rel < 0.005;
    all_passed = all_passed && passed;
    if (all_passed) *best_dt = dt;
    std::snprintf(buf, sizeof(buf),
                  "%s{\"dt\": %g, \"stable\": %s, \"passed\": %s, \"steady_glide_rel_error\": %.3e, "
                  "\"cycle_position_error_m\": %.4f, \"cycle_position_rel_error\": %.3e, "
                  "\"cycle_speed_rel_error\": %.3e, \"max_depth_m\": %.2f}",
                  dt == kTimesteps[0] ? "" : ", ", dt, stable ? "true" : "false",
                  passed ? "true" : "false", glide, stable ? pos : -1, pos_rel, speed_rel,
                  stable ? depth : -1);
    out << buf;
  }
  std::string error;
  const std::optional<sim::GliderModel> gm = sim::GliderModel::Find(m.get(), &error);
  std::snprintf(buf, sizeof(buf), "], \"best_dt\": %g, \"max_timestep\": %g}", *best_dt,
                gm ? gm->max_timestep : 0);
  out << buf;
  return out.str();
}

double RealTimeFactor(const sim::Schedule& s, double dt, double duration, double* wall) {
  const Track t = Fly(s, dt, duration, 60);
  *wall = t.wall;
  return t.ok ? duration / t.wall : 0;
}

// Monte Carlo: the paper's cycle, open loop, with random current and buoyancy per run
struct MonteCarlo {
  std::vector<std::vector<double>> ctrl;  // per step: mass_x, mass_roll, bladder (base)
  std::vector<double> current[3];         // per run, world ENU
  std::vector<double> buoyancy_scale;     // per run
};

MonteCarlo MakeMonteCarlo(int runs, double dt) {
  MonteCarlo mc;
  const reference::Params p;
  const double r0 = 0.4016, r1 = reference::trim_mass_position(p, -35 * kDeg, 0.27) - r0,
               r2 = reference::trim_mass_position(p, 35 * kDeg, -0.27) - r0;
  const double knots_t[] = {0, 50, 150, 250, 350, 450, 550, 600};
  const double knots_r[] = {0, 0, r1, r1, r2, r2, 0, 0};
  const double knots_b[] = {0, 0, -0.27, -0.27, 0.27, 0.27, 0, 0};
  const int steps = static_cast<int>(std::lround(600 / dt));
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    int k = 1;
    while (k < 7 && t > knots_t[k]) ++k;
    const double s = (t - knots_t[k - 1]) / (knots_t[k] - knots_t[k - 1]);
    mc.ctrl.push_back({knots_r[k - 1] + s * (knots_r[k] - knots_r[k - 1]), 0,
                       knots_b[k - 1] + s * (knots_b[k] - knots_b[k - 1])});
  }
  std::mt19937 rng(2017);
  std::uniform_real_distribution<double> speed(0, 0.3), dir(0, 2 * M_PI), scale(0.8, 1.2);
  for (int r = 0; r < runs; ++r) {
    const double v = speed(rng), a = dir(rng);
    mc.current[0].push_back(v * std::cos(a));
    mc.current[1].push_back(v * std::sin(a));
    mc.current[2].push_back(0);
    mc.buoyancy_scale.push_back(scale(rng));
  }
  return mc;
}

// runs all Monte Carlo flights on n threads; returns wall seconds, checks every run is finite
double RunMonteCarlo(const MonteCarlo& mc, int threads, double dt, double* final_depth_sum) {
  sim::ModelPtr base = LoadSlocumVariant(Water::kPlugin);
  base->opt.timestep = dt;
  const int runs = static_cast<int>(mc.buoyancy_scale.size());
  std::atomic<int> next{0};
  std::vector<double> depth(runs, 0);
  const int mass_x = mj_name2id(base.get(), mjOBJ_ACTUATOR, "mass_x");
  const int mass_roll = mj_name2id(base.get(), mjOBJ_ACTUATOR, "mass_roll");
  const int bladder = mj_name2id(base.get(), mjOBJ_ACTUATOR, "bladder");
  auto worker = [&] {
    sim::ModelPtr m(mj_copyModel(nullptr, base.get()));
    sim::DataPtr d(mj_makeData(m.get()));
    for (int r = next++; r < runs; r = next++) {
      mj_resetData(m.get(), d.get());
      for (int k = 0; k < 3; ++k) m->opt.wind[k] = mc.current[k][r];
      for (const std::vector<double>& u : mc.ctrl) {
        d->ctrl[mass_x] = u[0];
        d->ctrl[mass_roll] = u[1];
        d->ctrl[bladder] = u[2] * mc.buoyancy_scale[r];
        mj_step(m.get(), d.get());
      }
      depth[r] = -d->qpos[2];
    }
  };
  const auto start = Clock::now();
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  const double wall = Seconds(start);
  *final_depth_sum = 0;
  for (double x : depth) *final_depth_sum += std::isfinite(x) ? x : NAN;
  return wall;
}

long RssKb() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace
}  // namespace glider::bench

int main(int argc, char** argv) {
  using namespace glider::bench;
  // the coarsest timesteps are meant to fail; their MuJoCo warnings are expected, not news
  mju_user_warning = [](const char*) {};
  const int runs = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double mission_days = argc > 2 ? std::atof(argv[2]) : 30;
  // the accuracy limit of every glider; the paper's Slocum's sets the timestep of the runs below
  double best_dt = 0;
  std::string curve = "[";
  for (const GliderCycle& g : kGliders) {
    double dt = 0;
    curve += (curve.size() > 1 ? ",\n  " : "") + AccuracyCurve(g, &dt);
    if (std::string(g.name) == "slocum_paper") best_dt = dt;
  }
  curve += "]";
  if (best_dt <= 0) best_dt = 0.01;
  if (argc > 3 && std::string(argv[3]) == "--accuracy-only") {
    std::printf("{\"accuracy\": %s,\n \"best_dt\": %g}\n", curve.c_str(), best_dt);
    return 0;
  }

  double cycle_wall = 0;
  const double cycle_rtf = RealTimeFactor(PaperCycle(), best_dt, 600, &cycle_wall);
  double mission_wall = 0;
  const double mission_rtf =
      RealTimeFactor(YoMission(mission_days), best_dt, mission_days * 86400, &mission_wall);

  const double mc_dt = 0.1;
  const MonteCarlo mc = MakeMonteCarlo(runs, mc_dt);
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  std::ostringstream scaling;
  double wall1 = 0, depth1 = 0;
  for (int n = 1; n <= cores; ++n) {
    double depth = 0;
    const double wall = RunMonteCarlo(mc, n, mc_dt, &depth);
    if (n == 1) wall1 = wall, depth1 = depth;
    char buf[200];
    std::snprintf(buf, sizeof(buf), "%s{\"threads\": %d, \"wall_s\": %.3f, \"runs_per_s\": %.2f, "
                  "\"efficiency\": %.3f, \"same_results\": %s}", n == 1 ? "" : ", ", n, wall,
                  runs / wall, wall1 / (n * wall), depth == depth1 ? "true" : "false");
    scaling << buf;
  }

  // memory: one model shared, one mjData per glider
  glider::sim::ModelPtr m = LoadSlocumVariant(Water::kPlugin);
  const long rss0 = RssKb();
  std::vector<glider::sim::DataPtr> gliders;
  for (int i = 0; i < 1000; ++i) gliders.emplace_back(mj_makeData(m.get()));
  for (auto& d : gliders) mj_step(m.get(), d.get());
  const long rss1 = RssKb();

  std::printf("{\"accuracy\": %s,\n \"best_dt\": %g,\n \"paper_cycle\": {\"dt\": %g, \"wall_s\": %.4f, "
              "\"real_time_factor\": %.0f},\n \"mission\": {\"days\": %g, \"dt\": %g, \"wall_s\": %.2f, "
              "\"real_time_factor\": %.0f},\n \"monte_carlo\": {\"runs\": %d, \"sim_s_per_run\": 600, "
              "\"dt\": %g, \"scaling\": [%s]},\n \"memory\": {\"mjdata_bytes\": %zu, \"arena_bytes\": "
              "%zu, \"model_bytes\": %zu, \"rss_per_glider_kb\": %.1f}}\n",
              curve.c_str(), best_dt, best_dt, cycle_wall, cycle_rtf, mission_days, best_dt,
              mission_wall, mission_rtf, runs, mc_dt, scaling.str().c_str(),
              static_cast<size_t>(gliders[0]->nbuffer), static_cast<size_t>(gliders[0]->narena),
              static_cast<size_t>(m->nbuffer), (rss1 - rss0) / 1000.0);
  return 0;
}
