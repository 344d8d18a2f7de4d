// HydroConfig::FromModel (plugin/mujoco/config.h) the way a user reaches it: the fuzzed text,
// one "KEY VALUE" per line, becomes the <config> elements of the paper's Slocum
// (models/slocum_paper/slocum_paper.xml, its body and actuators unchanged), and MuJoCo compiles
// that with the glider.hydro plugin registered (plugin/mujoco/register.cc is linked in, so the
// plugin is the same code the shared library registers, instrumented). A compile error with a
// message is fine; a model that compiles gets mjData and one step. Any crash, abort or
// sanitizer report is a finding. Key names are in plugin_config.dict (-dict=).
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <mujoco/mujoco.h>

#include "fuzz/fuzz_util.h"

namespace {

std::string template_head, template_tail;  // the Slocum around its <instance> contents

void Quiet(const char*) {}  // MuJoCo would write MUJOCO_LOG.TXT into the working directory

void Fatal(const char* msg) {
  std::fprintf(stderr, "MuJoCo error outside the compiler: %s\n", msg);
  std::abort();
}

// the value as an XML attribute (quoted, escaped; a NUL would end the document early)
std::string Attribute(const std::string& v) {
  std::string out;
  for (char c : v) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\0': out += ' '; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mju_user_warning = Quiet;
  mju_user_error = Fatal;
  std::ifstream in(std::string(GLIDER_SOURCE_DIR) + "/models/slocum_paper/slocum_paper.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  const std::string open = "<instance name=\"slocum_hydro\">";
  const size_t a = xml.find(open), b = xml.find("</instance>");
  FUZZ_CHECK(a != std::string::npos && b != std::string::npos && a < b);
  template_head = xml.substr(0, a + open.size()) + "\n";
  template_tail = xml.substr(b);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string config;
  std::istringstream lines(glider::fuzz::AsText(data, size));
  int count = 0;
  for (std::string line; std::getline(lines, line) && count < 64; ++count) {
    const size_t space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    config += "<config key=\"" + Attribute(key) + "\" value=\"" + Attribute(value) + "\"/>\n";
  }
  const std::string xml = template_head + config + template_tail;
  char buf[1024] = "";
  mjSpec* spec = mj_parseXMLString(xml.c_str(), nullptr, buf, sizeof(buf));
  if (!spec) {
    FUZZ_CHECK(buf[0] != '\0');  // a parse failure says why
    return 0;
  }
  mjModel* m = mj_compile(spec, nullptr);
  if (!m) {
    FUZZ_CHECK(std::strlen(mjs_getError(spec)) > 0);  // as does a rejected config
    mj_deleteSpec(spec);
    return 0;
  }
  mjData* d = mj_makeData(m);
  FUZZ_CHECK(d);
  mj_forward(m, d);
  mj_step(m, d);
  mj_deleteData(d);
  mj_deleteModel(m);
  mj_deleteSpec(spec);
  return 0;
}
