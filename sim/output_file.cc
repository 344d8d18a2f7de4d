#include "sim/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <random>

namespace glider::sim {
namespace {

std::string Errno() { return std::strerror(errno); }

// a fresh temporary beside target, created exclusively (so no two writers share one)
int CreateTemporary(const std::string& target, std::string* name) {
  std::random_device entropy;
  std::mt19937_64 rng((static_cast<uint64_t>(entropy()) << 32) ^ entropy() ^ getpid());
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof(suffix), ".%012llx.partial",
                  static_cast<unsigned long long>(rng() & 0xffffffffffffULL));
    *name = target + suffix;
    const int fd = open(name->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

// follows symbolic links on purpose (a dangling one too, as a shell's redirection does): the
// link's target gets the data and the link itself stays
bool FollowLinks(const std::string& path, std::string* target) {
  std::string p = path;
  struct stat st;
  for (int hops = 0; lstat(p.c_str(), &st) == 0 && S_ISLNK(st.st_mode); ++hops) {
    if (hops == 40) {
      errno = ELOOP;
      return false;
    }
    char buf[PATH_MAX];
    const ssize_t n = readlink(p.c_str(), buf, sizeof(buf) - 1);
    if (n < 0) return false;
    const std::string link(buf, n);
    const size_t slash = p.rfind('/');
    p = link[0] == '/' || slash == std::string::npos ? link : p.substr(0, slash + 1) + link;
  }
  *target = p;
  return true;
}

}  // namespace

bool OutputFile::Open(const std::string& path, std::string* error) {
  Discard();
  path_ = target_ = path;
  if (path == "-") {
    file_ = stdout;
    kind_ = Kind::kStdout;
    return true;
  }
  if (path.empty()) {
    *error = "empty output file name";
    return false;
  }
  struct stat st;
  if (!FollowLinks(path, &target_)) {
    *error = path + ": cannot follow the symbolic link: " + Errno();
    return false;
  }
  const bool exists = stat(target_.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) {
    *error = path + ": cannot write: " + Errno();
    return false;
  }
  if (exists && S_ISDIR(st.st_mode)) {
    *error = path + ": is a directory";
    return false;
  }
  if (exists && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))) {
    // a pipe or a device cannot be renamed over and must not be replaced: write into it
    file_ = std::fopen(target_.c_str(), "w");
    if (!file_) {
      *error = path + ": cannot write: " + Errno();
      return false;
    }
    kind_ = Kind::kDirect;
    return true;
  }
  if (exists && !S_ISREG(st.st_mode)) {
    *error = path + ": not a regular file, pipe or character device: refusing to write there";
    return false;
  }
  const int fd = CreateTemporary(target_, &temp_);
  if (fd < 0) {
    *error = path + ": cannot write: " + Errno();
    return false;
  }
  // a replaced file keeps its permissions
  if (exists) (void)fchmod(fd, st.st_mode & 07777);
  file_ = fdopen(fd, "w");
  if (!file_) {
    *error = path + ": cannot write: " + Errno();
    close(fd);
    std::remove(temp_.c_str());
    return false;
  }
  kind_ = Kind::kTemporary;
  return true;
}

bool OutputFile::Commit(std::string* error) {
  if (!file_) {
    *error = path_ + ": not open";
    return false;
  }
  const Kind kind = kind_;
  std::FILE* f = file_;
  file_ = nullptr;
  kind_ = Kind::kNone;
  bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  int saved = errno;
  if (kind == Kind::kStdout) {
    if (!ok) *error = "standard output: cannot write: " + std::string(std::strerror(saved));
    return ok;
  }
  if (ok && kind == Kind::kTemporary && fsync(fileno(f)) != 0) {
    ok = false;
    saved = errno;
  }
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    saved = errno;
  }
  if (ok && kind == Kind::kTemporary && std::rename(temp_.c_str(), target_.c_str()) != 0) {
    ok = false;
    saved = errno;
  }
  if (!ok) {
    *error = path_ + ": cannot complete the file: " + std::strerror(saved);
    if (kind == Kind::kTemporary) std::remove(temp_.c_str());
  }
  temp_.clear();
  return ok;
}

std::string OutputFile::KeepPartial() {
  if (!file_) return path_;
  const Kind kind = kind_;
  if (kind != Kind::kStdout) std::fclose(file_);
  else std::fflush(file_);
  file_ = nullptr;
  kind_ = Kind::kNone;
  if (kind != Kind::kTemporary) return path_;
  // a deterministic name to look for, unless something other than a regular file holds it
  const std::string kept = target_ + ".partial";
  struct stat st;
  const bool free = lstat(kept.c_str(), &st) != 0 || S_ISREG(st.st_mode);
  std::string where = temp_;
  if (free && std::rename(temp_.c_str(), kept.c_str()) == 0) where = kept;
  temp_.clear();
  return where;
}

void OutputFile::Discard() {
  if (file_ && kind_ != Kind::kStdout) std::fclose(file_);
  if (kind_ == Kind::kTemporary) std::remove(temp_.c_str());
  file_ = nullptr;
  kind_ = Kind::kNone;
  temp_.clear();
}

bool OutputFile::WriteAll(const std::string& path, const std::string& text, std::string* error) {
  OutputFile out;
  if (!out.Open(path, error)) return false;
  std::fwrite(text.data(), 1, text.size(), out.get());
  return out.Commit(error);
}

}  // namespace glider::sim
