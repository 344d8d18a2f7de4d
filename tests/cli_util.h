// Running glider-run from the outside in tests: a temp dir, files in it, the command's exit
// status and output, and the run CSV read back.
#ifndef GLIDER_TESTS_CLI_UTIL_H_
#define GLIDER_TESTS_CLI_UTIL_H_

#include <string>
#include <vector>

namespace glider::testing {

struct CliResult {
  int status;  // exit status, -1 if killed by a signal
  std::string out, err;
};

// one temporary directory per test process
std::string TempDir();
// runs `binary args` through the shell, capturing standard output and error
CliResult RunCommand(const std::string& binary, const std::string& args);
// whether something (a file, a link's target) can be opened at path
bool Exists(const std::string& path);
// writes text to TempDir()/name and returns its path
std::string Write(const std::string& name, const std::string& text);
// splits CSV text into rows of cells
std::vector<std::vector<std::string>> ReadCsv(const std::string& text);

}  // namespace glider::testing

#endif  // GLIDER_TESTS_CLI_UTIL_H_
