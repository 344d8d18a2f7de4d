#include "viewer/input_script.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <fstream>
#include <map>
#include <limits>
#include <sstream>

namespace glider::viewer {

int KeyCode(const std::string& name) {
  static const std::map<std::string, int> kNamed = {
      {"UP", GLFW_KEY_UP}, {"DOWN", GLFW_KEY_DOWN}, {"LEFT", GLFW_KEY_LEFT},
      {"RIGHT", GLFW_KEY_RIGHT}, {"PAGE_UP", GLFW_KEY_PAGE_UP}, {"PAGE_DOWN", GLFW_KEY_PAGE_DOWN},
      {"SPACE", GLFW_KEY_SPACE}, {"ENTER", GLFW_KEY_ENTER}, {"ESCAPE", GLFW_KEY_ESCAPE},
      {"TAB", GLFW_KEY_TAB}, {"COMMA", GLFW_KEY_COMMA}, {"PERIOD", GLFW_KEY_PERIOD},
      {"EQUAL", GLFW_KEY_EQUAL}, {"MINUS", GLFW_KEY_MINUS}, {"HOME", GLFW_KEY_HOME},
      {"END", GLFW_KEY_END}, {"BACKSPACE", GLFW_KEY_BACKSPACE}, {"DELETE", GLFW_KEY_DELETE},
      {"LEFT_BRACKET", GLFW_KEY_LEFT_BRACKET}, {"RIGHT_BRACKET", GLFW_KEY_RIGHT_BRACKET}};
  if (name.size() == 1 && std::isalnum(static_cast<unsigned char>(name[0]))) {
    return std::toupper(static_cast<unsigned char>(name[0]));  // GLFW letters and digits are ASCII
  }
  if (auto it = kNamed.find(name); it != kNamed.end()) return it->second;
  if (name.size() >= 2 && name[0] == 'F') {
    const int n = std::atoi(name.c_str() + 1);
    if (n >= 1 && n <= 12 && name == "F" + std::to_string(n)) return GLFW_KEY_F1 + n - 1;
  }
  return 0;
}

std::optional<std::vector<ScriptEvent>> LoadInputScript(const std::string& path,
                                                        std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open input script";
    return std::nullopt;
  }
  std::vector<ScriptEvent> events;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string frame_word, verb;
    if (!(words >> frame_word)) continue;  // blank or comment
    auto fail = [&](const std::string& what) {
      *error = path + ":" + std::to_string(number) + ": " + what;
      return std::nullopt;
    };
    ScriptEvent e;
    char* end = nullptr;
    const long frame = std::strtol(frame_word.c_str(), &end, 10);
    if (*end != '\0' || frame < 0 || frame > std::numeric_limits<int>::max()) {
      return fail("frame must be a whole number from 0 to " +
                  std::to_string(std::numeric_limits<int>::max()) + ", not '" + frame_word + "'");
    }
    e.frame = static_cast<int>(frame);
    if (!(words >> verb)) return fail("missing event after the frame");
    auto number_arg = [&](double* v) {
      std::string w;
      if (!(words >> w)) return false;
      *v = std::strtod(w.c_str(), &end);
      return *end == '\0' && std::isfinite(*v);
    };
    if (verb == "key") {
      std::string name;
      words >> name;
      e.type = ScriptEvent::Type::kKey;
      e.key = KeyCode(name);
      if (e.key == 0) return fail("unknown key '" + name + "'");
    } else if (verb == "click") {
      e.type = ScriptEvent::Type::kClick;
      if (!number_arg(&e.x) || !number_arg(&e.y)) return fail("click needs X Y (pixels)");
    } else if (verb == "drag") {
      e.type = ScriptEvent::Type::kDrag;
      if (!number_arg(&e.x) || !number_arg(&e.y) || !number_arg(&e.x2) || !number_arg(&e.y2)) {
        return fail("drag needs X1 Y1 X2 Y2 (pixels)");
      }
    } else if (verb == "rpress" || verb == "move") {
      e.type = verb == "move" ? ScriptEvent::Type::kMove : ScriptEvent::Type::kRightPress;
      if (!number_arg(&e.x) || !number_arg(&e.y)) return fail(verb + " needs X Y (pixels)");
    } else if (verb == "rrelease") {
      e.type = ScriptEvent::Type::kRightRelease;
    } else if (verb == "scroll") {
      e.type = ScriptEvent::Type::kScroll;
      if (!number_arg(&e.x) || !number_arg(&e.y) || !number_arg(&e.dy)) {
        return fail("scroll needs X Y DY");
      }
    } else if (verb == "screenshot") {
      e.type = ScriptEvent::Type::kScreenshot;
      if (!(words >> e.path)) return fail("screenshot needs a file name");
    } else if (verb == "layout") {
      e.type = ScriptEvent::Type::kLayout;
      if (!(words >> e.path)) return fail("layout needs a file name");
    } else {
      return fail("unknown event '" + verb + "' (key, click, drag, rpress, move, rrelease, scroll, screenshot or layout)");
    }
    std::string extra;
    if (words >> extra) return fail("unexpected '" + extra + "' at the end of the line");
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
  return events;
}

}  // namespace glider::viewer
