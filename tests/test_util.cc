#include "test_util.h"

#include <fstream>

#include <sstream>

#include "sim/plugin_library.h"

namespace glider::testing {
namespace {

std::vector<std::string>& Warnings() {
  static std::vector<std::string> warnings;
  return warnings;
}

void RecordWarning(const char* msg) { Warnings().push_back(msg); }

}  // namespace

std::string SourcePath(const std::string& relative) {
  return std::string(GLIDER_SOURCE_DIR) + "/" + relative;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the text";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' found twice";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

sim::ModelPtr LoadXmlString(const std::string& xml, std::string* error) {
  if (!sim::LoadGliderPlugin(error)) return nullptr;
  mjSpec* spec = nullptr;
  char buf[1024] = "";
  spec = mj_parseXMLString(xml.c_str(), nullptr, buf, sizeof(buf));
  if (!spec) {
    *error = buf;
    return nullptr;
  }
  sim::ModelPtr m(mj_compile(spec, nullptr));
  if (!m) *error = mjs_getError(spec);
  mj_deleteSpec(spec);
  return m;
}

void MujocoTest::SetUp() {
  Warnings().clear();
  mju_user_warning = RecordWarning;
}

void MujocoTest::TearDown() {
  for (const std::string& w : Warnings()) ADD_FAILURE() << "unexpected MuJoCo warning: " << w;
  Warnings().clear();
  mju_user_warning = nullptr;
}

std::vector<std::string> MujocoTest::TakeWarnings() {
  std::vector<std::string> w;
  w.swap(Warnings());
  return w;
}

sim::ModelPtr LoadSlocum() {
  std::string error;
  sim::ModelPtr m = sim::LoadModel(SourcePath("models/slocum_paper/slocum_paper.xml"), &error);
  EXPECT_TRUE(m) << error;
  return m;
}

sim::ModelPtr LoadSlocumWithoutCrushDepth() {
  std::string error;
  const std::string xml = ReadFile(SourcePath("models/slocum_paper/slocum_paper.xml"));
  const std::string key = "<config key=\"crush_depth\" value=\"300\"/>";
  EXPECT_NE(xml.find(key), std::string::npos);
  sim::ModelPtr m = LoadXmlString(ReplaceOnce(xml, key, ""), &error);
  EXPECT_TRUE(m) << error;
  return m;
}

}  // namespace glider::testing
