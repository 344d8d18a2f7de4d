// Flies an installed glider for 60 s with the installed sim library and prints its depth: the
// plugin and the model are found from the install tree, not from this program's folder.
#include <cstdio>
#include <string>

#include "sim/flight.h"
#include "sim/install_layout.h"

int main(int argc, char** argv) {
  const std::string model = glider::sim::DataPath(argc > 1 ? argv[1]
                                                          : "models/slocum_paper/slocum_paper.xml");
  std::string error;
  glider::sim::ModelPtr m = glider::sim::LoadModel(model, &error);
  if (!m) {
    std::fprintf(stderr, "consumer: %s\n", error.c_str());
    return 2;
  }
  glider::sim::DataPtr d(mj_makeData(m.get()));
  auto schedule = glider::sim::Schedule::Parse("t,pitch_deg,mb_kg\n0,-20,0.2\n", "inline", &error);
  auto flight = schedule ? glider::sim::Flight::Create(m.get(), d.get(), std::move(*schedule), {},
                                                       &error)
                         : nullptr;
  if (!flight) {
    std::fprintf(stderr, "consumer: %s\n", error.c_str());
    return 2;
  }
  while (d->time < 60) {
    if (!flight->Step(&error)) {
      std::fprintf(stderr, "consumer: %s\n", error.c_str());
      return 1;
    }
  }
  std::printf("prefix %s\ndepth %.3f\n", glider::sim::InstallPrefix().c_str(),
              flight->State().depth);
  return 0;
}
