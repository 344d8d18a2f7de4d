// Helpers the fuzz targets share: parsers that read files get the input through a scratch file
// in a directory of their own, and a violated property is a crash libFuzzer records.
#ifndef GLIDER_FUZZ_FUZZ_UTIL_H_
#define GLIDER_FUZZ_FUZZ_UTIL_H_

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace glider::fuzz {

// a fresh directory for this process, removed at exit: under $GLIDER_FUZZ_TMPDIR, else
// /dev/shm, else $TMPDIR or /tmp
const std::string& ScratchDir();

// writes the bytes to ScratchDir()/name (replacing it) and returns the path
std::string WriteScratch(const std::string& name, const uint8_t* data, size_t size);

// the input as a string (NUL bytes kept)
inline std::string AsText(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// whether `s` starts with `prefix`
inline bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace glider::fuzz

// a property the parser promises: abort (a crash for libFuzzer) with the condition and the
// line when it does not hold
#define FUZZ_CHECK(cond)                                                             \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      std::fprintf(stderr, "%s:%d: FUZZ_CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                  \
    }                                                                                \
  } while (0)

#endif  // GLIDER_FUZZ_FUZZ_UTIL_H_
