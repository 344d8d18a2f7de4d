// Writing a mission in the project's format (missions/README.md, "Mission files"): the viewer
// saves the mission a pilot planned on the map, and any mission read from a .toml or a Slocum
// .mi converts to one. ParseMission of the text gives back the same mission (every number is
// written in the shortest form that reads back exactly).
#ifndef GLIDER_SIM_MISSION_MISSION_WRITER_H_
#define GLIDER_SIM_MISSION_MISSION_WRITER_H_

#include <string>

#include "sim/mission/mission.h"

namespace glider::sim::mission {

// the mission as TOML, headed by `comment` (each line prefixed with "# "; may be empty)
std::string FormatMission(const Mission& m, const std::string& comment = "");

}  // namespace glider::sim::mission

#endif  // GLIDER_SIM_MISSION_MISSION_WRITER_H_
