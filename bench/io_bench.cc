// Pilot-input benchmark, printed as JSON: how fast our Falcon driver's I/O loop turns (command
// out, encoder frame back, forward kinematics, force in) against the emulated Falcon, which
// answers like the device (its 1 ms latency timer included). The target is about 1 kHz.
// Usage: glider-io-bench [SECONDS]   (default 3)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "haptics/falcon_device.h"

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  if (!(seconds > 0)) {
    std::fprintf(stderr, "usage: glider-io-bench [SECONDS > 0]\n");
    return 2;
  }
  std::string error;
  haptics::falcon::FalconOptions options;
  auto falcon = haptics::falcon::FalconDevice::OpenEmulated("", options, &error);
  if (!falcon) {
    std::fprintf(stderr, "glider-io-bench: %s\n", error.c_str());
    return 1;
  }
  // the viewer's load: a force every frame (60 Hz) while the loop runs
  std::vector<double> rates;
  const auto start = std::chrono::steady_clock::now();
  const auto first = falcon->Stats();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
         seconds) {
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
    falcon->Poll();
    falcon->SetForce({0.5, 1.0, -0.5});
    rates.push_back(falcon->MeasuredLoopHz());
  }
  const auto last = falcon->Stats();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                             .count();
  double lo = 1e9, hi = 0;
  for (size_t i = rates.size() / 4; i < rates.size(); ++i) {  // after the first quarter
    lo = std::min(lo, rates[i]);
    hi = std::max(hi, rates[i]);
  }
  std::printf("{\"seconds\": %.3f, \"cycles\": %llu, \"replies\": %llu, \"missed\": %llu, "
              "\"loop_hz\": %.1f, \"loop_hz_min\": %.1f, \"loop_hz_max\": %.1f, "
              "\"connected\": %s}\n",
              elapsed, static_cast<unsigned long long>(last.cycles - first.cycles),
              static_cast<unsigned long long>(last.replies - first.replies),
              static_cast<unsigned long long>(last.missed - first.missed),
              (last.replies - first.replies) / elapsed, lo, hi,
              falcon->State().connected ? "true" : "false");
  return 0;
}
