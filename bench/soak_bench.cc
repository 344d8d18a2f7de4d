// Soak benchmark: long missions (30 days by default) of every glider in every scene it has, each
// flown at its model's own max_timestep (the limit the sim library enforces), in a child process
// of its own so that its peak resident memory is its own. Every step is checked: the flight
// never fails, and no position, velocity, actuator activation or logged state is ever NaN or
// infinite. Prints one JSON object; scripts/run-benchmarks.sh puts it into docs/benchmarks.md.
//
//   glider-soak-bench [DAYS] [FILTER] [DT]
// FILTER: only the cases whose "scene/glider" contains it ("" for all); DT: fly every case at
// this timestep instead, the limit not enforced (to find where a scene's limit lies)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_models.h"
#include "sim/flight.h"

namespace glider::bench {
namespace {

using Clock = std::chrono::steady_clock;

// a glider's yo set points (the accuracy benchmark's cycles, bench/mission_bench.cc)
struct Glider {
  const char* name;
  double pitch_deg;  // dive pitch; the climb flies +pitch_deg
  double mb_kg;      // dive m_b; the climb flies -mb_kg
  double scale;      // times stretched for slow drives (the Seaglider's pump)
  bool scenes;       // has contact geometry and a hull shape (scene files in models/scenes/)
};

constexpr Glider kGliders[] = {{"slocum_paper", 35, 0.27, 1, true},
                               {"slocum_calibrated", 25, 0.23, 1, true},
                               {"seaglider", 20, 0.15, 2.5, true},
                               {"seawing", 35, 0.25, 1, false}};

// what a mission does in its scene
enum class Scene { kOpen, kFlat, kSlope, kSurface };
const char* SceneName(Scene s) {
  switch (s) {
    case Scene::kOpen: return "open water";
    case Scene::kFlat: return "flat seabed";
    case Scene::kSlope: return "sloped seabed";
    case Scene::kSurface: return "surface";
  }
  return "";
}
const char* SceneKey(Scene s) {
  switch (s) {
    case Scene::kOpen: return "open";
    case Scene::kFlat: return "seafloor_flat";
    case Scene::kSlope: return "seafloor_slope";
    case Scene::kSurface: return "surface";
  }
  return "";
}

// a timetable of yos: transitions of `transition` s, dives held `dive` s, climbs held `climb` s
struct Yo {
  double transition, dive, climb;
  double period() const { return 2 * transition + dive + climb; }
};

// open water: the real-time benchmark's yos (surface to about 200 m for the Slocum); on a
// seabed 30 m down: dives long enough to land every time, short climbs (the glider rises about
// 20 m off the bed and comes back down); at the surface: climbs long enough to break the surface
// every time (the glider floats until the next dive)
Yo YoFor(Scene s, const Glider& g) {
  const double k = g.scale;
  switch (s) {
    case Scene::kOpen: return {100 * k, 300 * k, 300 * k};
    case Scene::kFlat:
    case Scene::kSlope: return {100 * k, 150 * k, 30 * k};
    case Scene::kSurface: return {100 * k, 300 * k, 400 * k};
  }
  return {};
}

std::string Schedule(const Glider& g, const Yo& yo, double days) {
  std::ostringstream s;
  s.precision(12);
  s << "t,pitch_deg,mb_kg\n0,0,0\n";
  const double p = g.pitch_deg, b = g.mb_kg;
  for (double t = 0; t < days * 86400; t += yo.period()) {
    s << t + yo.transition << "," << -p << "," << b << "\n";
    s << t + yo.transition + yo.dive << "," << -p << "," << b << "\n";
    s << t + 2 * yo.transition + yo.dive << "," << p << "," << -b << "\n";
    if (yo.climb > 0) s << t + 2 * yo.transition + yo.dive + yo.climb << "," << p << "," << -b << "\n";
  }
  return s.str();
}

long ResidentKb() {
  long pages = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

bool Finite(const sim::GliderState& s) {
  const double v[] = {s.t, s.east, s.north, s.depth, s.roll_deg, s.pitch_deg, s.heading_deg,
                      s.u, s.v, s.w, s.speed, s.alpha_deg, s.beta_deg, s.v_north, s.v_east,
                      s.v_down, s.mb_kg, s.bladder_cc, s.rrx_m, s.gamma_deg, s.rudder_deg};
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// a number for JSON, null when there is none
std::string Num(double x) {
  if (!std::isfinite(x) || std::fabs(x) > 1e12) return "null";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.2f", x);
  return buf;
}

std::string Escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (c == '\n' || c == '\t') ? ' ' : c;
  }
  return out;
}

// flies one case in this (child) process; returns its JSON fields (without braces)
std::string FlyCase(Scene scene, const Glider& g, double days, double dt_override) {
  const std::string path = scene == Scene::kOpen
                               ? std::string("models/") + g.name + "/" + g.name + ".xml"
                               : std::string("models/scenes/") + g.name + "_" + SceneKey(scene) + ".xml";
  sim::ModelPtr m = LoadRepoModel(path);
  sim::DataPtr d(mj_makeData(m.get()));
  std::string error;
  const std::optional<sim::GliderModel> gm = sim::GliderModel::Find(m.get(), &error);
  const Yo yo = YoFor(scene, g);
  std::optional<sim::Schedule> schedule =
      sim::Schedule::Parse(Schedule(g, yo, days), "soak", &error);
  sim::FlightOptions options;
  options.dt = gm ? gm->timestep_limit() : 0;  // at the glider's (or scene's) limit, enforced
  if (dt_override > 0) {  // measuring where a scene's limit lies
    options.dt = dt_override;
    options.enforce_max_timestep = false;
  }
  options.heading_deg = scene == Scene::kSlope ? 90 : 0;  // along the slope's contour
  if (scene == Scene::kFlat || scene == Scene::kSlope) options.depth0 = 20;
  std::unique_ptr<sim::Flight> f;
  if (gm && schedule) f = sim::Flight::Create(m.get(), d.get(), *schedule, options, &error);
  char buf[2000];
  if (!f) {
    std::snprintf(buf, sizeof(buf), "\"model\": \"%s\", \"dt\": 0, \"ok\": false, \"finite\": true, "
                  "\"outcome\": \"%s\"", path.c_str(), Escaped(error).c_str());
    return buf;
  }
  const double dt = m->opt.timestep;
  const long steps = std::lround(days * 86400 / dt), per_day = std::lround(86400 / dt);
  const long log_every = std::max(1L, std::lround(60 / dt));
  const long cycles = static_cast<long>(days * 86400 / yo.period());
  double min_depth = 1e300, max_depth = -1e300;
  double first[2] = {1e300, -1e300}, last[2] = {1e300, -1e300};  // depth range of a cycle
  long rss_day1 = 0;
  bool ok = true, finite = true;
  double failed_at = -1;
  const auto start = Clock::now();
  for (long i = 1; i <= steps && ok && finite; ++i) {
    ok = f->Step(&error);
    if (!ok) {
      failed_at = d->time;
      break;
    }
    for (int k = 0; finite && k < m->nq; ++k) finite = std::isfinite(d->qpos[k]);
    for (int k = 0; finite && k < m->nv; ++k) finite = std::isfinite(d->qvel[k]);
    for (int k = 0; finite && k < m->na; ++k) finite = std::isfinite(d->act[k]);
    if (i % log_every == 0 || i == steps) {
      const sim::GliderState s = f->State();
      if (!Finite(s)) {
        finite = false;
        error = "a non-finite state at t = " + std::to_string(s.t) + " s";
        failed_at = s.t;
        break;
      }
      min_depth = std::min(min_depth, s.depth);
      max_depth = std::max(max_depth, s.depth);
      const long cycle = static_cast<long>(s.t / yo.period());
      double* r = cycle == 0 ? first : cycle == cycles - 1 ? last : nullptr;
      if (r) r[0] = std::min(r[0], s.depth), r[1] = std::max(r[1], s.depth);
    }
    if (i == per_day) rss_day1 = ResidentKb();
  }
  if (ok && !finite && failed_at < 0) {
    failed_at = d->time;
    error = "a non-finite position, velocity or activation at t = " + std::to_string(d->time) + " s";
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const long rss_end = ResidentKb();
  std::snprintf(buf, sizeof(buf),
                "\"model\": \"%s\", \"dt\": %g, \"ok\": %s, \"finite\": %s, \"simulated_days\": %.4f, "
                "\"wall_s\": %.2f, \"cycle_s\": %g, \"cycles\": %ld, \"min_depth_m\": %s, "
                "\"max_depth_m\": %s, \"first_cycle_depth_m\": [%s, %s], "
                "\"last_cycle_depth_m\": [%s, %s], \"rss_growth_after_day1_kb\": %ld, "
                "\"failed_at_s\": %g, \"outcome\": \"%s\"",
                path.c_str(), dt, ok ? "true" : "false", finite ? "true" : "false",
                d->time / 86400, wall, yo.period(), cycles, Num(min_depth).c_str(),
                Num(max_depth).c_str(), Num(first[0]).c_str(), Num(first[1]).c_str(),
                Num(last[0]).c_str(), Num(last[1]).c_str(), rss_day1 > 0 ? rss_end - rss_day1 : 0, failed_at,
                ok && finite ? "ok" : Escaped(error).c_str());
  return buf;
}

}  // namespace
}  // namespace glider::bench

int main(int argc, char** argv) {
  using namespace glider::bench;
  const double days = argc > 1 ? std::atof(argv[1]) : 30;
  const std::string filter = argc > 2 ? argv[2] : "";
  const double dt_override = argc > 3 ? std::atof(argv[3]) : 0;  // 0: each glider's limit
  if (!(days > 0 && days <= 365)) {
    std::fprintf(stderr, "usage: glider-soak-bench [DAYS in (0, 365]] [FILTER] [DT]\n");
    return 2;
  }
  std::printf("{\"days\": %g, \"runs\": [", days);
  bool first = true;
  for (Scene scene : {Scene::kOpen, Scene::kFlat, Scene::kSlope, Scene::kSurface}) {
    for (const Glider& g : kGliders) {
      if (scene != Scene::kOpen && !g.scenes) continue;  // no contact geometry, no hull shape
      const std::string key = std::string(SceneKey(scene)) + "/" + g.name;
      if (key.find(filter) == std::string::npos) continue;
      // each scene at its own limit (env files carry scene_max_timestep), or at DT
      for (double dt : {dt_override}) {
      int fds[2];
      if (pipe(fds) != 0) return 1;
      std::fflush(stdout);
      const pid_t pid = fork();
      if (pid == 0) {
        close(fds[0]);
        const std::string out = FlyCase(scene, g, days, dt);
        const ssize_t n = write(fds[1], out.data(), out.size());
        _exit(n == static_cast<ssize_t>(out.size()) ? 0 : 1);
      }
      close(fds[1]);
      std::string out;
      char buf[4096];
      for (ssize_t n; (n = read(fds[0], buf, sizeof(buf))) > 0;) out.append(buf, n);
      close(fds[0]);
      int status = 0;
      rusage usage{};
      wait4(pid, &status, 0, &usage);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || out.empty()) {
        char why[200];
        std::snprintf(why, sizeof(why), "\"ok\": false, \"finite\": false, \"outcome\": \"the "
                      "process ended with status %d\"", status);
        out = why;
      }
      std::printf("%s\n  {\"scene\": \"%s\", \"glider\": \"%s\", %s, \"peak_rss_mb\": %.1f}",
                  first ? "" : ",", SceneName(scene), g.name, out.c_str(),
                  usage.ru_maxrss / 1024.0);
      std::fflush(stdout);
      first = false;
      }
    }
  }
  std::printf("]}\n");
  return 0;
}
