// An output file that a reader never sees half-written and that never replaces anything but a
// regular file. A regular file (or a new one) is written to a temporary with a unique name beside
// it and renamed into place on Commit, so two writers of one path never mix their rows. A symbolic
// link is followed: its target is replaced and the link itself kept. A FIFO, character device or
// socket (say /dev/null, or a pipe to another program) is written directly: renaming over it would
// replace the device node itself. "-" is standard output.
#ifndef GLIDER_SIM_OUTPUT_FILE_H_
#define GLIDER_SIM_OUTPUT_FILE_H_

#include <cstdio>
#include <string>

namespace glider::sim {

class OutputFile {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() { Discard(); }

  // opens for writing; false with a message naming the path on failure
  bool Open(const std::string& path, std::string* error);
  // the stream to write to (null when not open)
  std::FILE* get() const { return file_; }
  bool is_open() const { return file_ != nullptr; }
  // completes the file (flush, and the rename into place for a regular file); false with a
  // message on any write, flush or rename failure, and then nothing of it is left behind
  bool Commit(std::string* error);
  // after a runtime failure: closes and keeps what was written under "<path>.partial" (a regular
  // target only; a device or pipe already has it); returns where the rows are
  std::string KeepPartial();
  // closes and removes the temporary (after an input error); the target is untouched
  void Discard();

  // writes a whole text to path in one go (Open, write, Commit)
  static bool WriteAll(const std::string& path, const std::string& text, std::string* error);

 private:
  enum class Kind { kNone, kStdout, kDirect, kTemporary };
  std::FILE* file_ = nullptr;
  Kind kind_ = Kind::kNone;
  std::string path_;    // what the user named
  std::string target_;  // what gets replaced (the link's target for a symlink)
  std::string temp_;    // the temporary for a regular target
};

}  // namespace glider::sim

#endif  // GLIDER_SIM_OUTPUT_FILE_H_
