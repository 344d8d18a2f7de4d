// The screenshot writer (viewer/png_writer): a valid PNG, written through sim::OutputFile so that a
// device node or symlink given as the file stays what it is and a failed write never leaves half
// an image where the old file was.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "viewer/png_writer.h"

namespace glider::viewer {
namespace {

namespace fs = std::filesystem;

// a fresh directory for one test
fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("png_writer_test_" + name + "_" +
                                                    std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<unsigned char> Image(int w, int h) {
  std::vector<unsigned char> rgb(static_cast<size_t>(3) * w * h);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<unsigned char>(i * 7);
  return rgb;
}

TEST(PngWriter, WritesAPngWithItsSizeInTheHeader) {
  const auto rgb = Image(5, 3);
  const std::string png = EncodePng(rgb.data(), 5, 3);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(png[19], 5);  // width, big-endian
  EXPECT_EQ(png[23], 3);  // height
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  const fs::path dir = TempDir("plain");
  std::string error;
  ASSERT_TRUE(WritePng((dir / "a.png").string(), rgb.data(), 5, 3, &error)) << error;
  EXPECT_EQ(Read(dir / "a.png"), png);
  // nothing else is left beside it
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(PngWriter, ACharacterDeviceStaysADevice) {
  // we run as root in CI: a private /dev/null twin in a temp dir, never the real one
  const fs::path dir = TempDir("device");
  const fs::path node = dir / "null";
  ASSERT_EQ(mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "mknod needs root";
  const auto rgb = Image(8, 8);
  std::string error;
  EXPECT_TRUE(WritePng(node.string(), rgb.data(), 8, 8, &error)) << error;
  struct stat st;
  ASSERT_EQ(lstat(node.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  fs::remove_all(dir);
}

TEST(PngWriter, ASymlinkStaysALinkAndItsTargetGetsTheImage) {
  const fs::path dir = TempDir("link");
  std::ofstream(dir / "target.png") << "old";
  fs::create_symlink("target.png", dir / "shot.png");
  const auto rgb = Image(4, 4);
  std::string error;
  ASSERT_TRUE(WritePng((dir / "shot.png").string(), rgb.data(), 4, 4, &error)) << error;
  EXPECT_TRUE(fs::is_symlink(dir / "shot.png"));
  EXPECT_EQ(Read(dir / "target.png"), EncodePng(rgb.data(), 4, 4));
  fs::remove_all(dir);
}

TEST(PngWriter, AFailedWriteLeavesTheOldFileWhole) {
  // a file-size limit below the image's size makes every write past it fail (EFBIG), as a full
  // disk would
  const fs::path dir = TempDir("fail");
  std::ofstream(dir / "shot.png") << "the previous screenshot";
  const auto rgb = Image(64, 64);  // about 12 kB
  struct rlimit before;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
  void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = before;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  const bool ok = WritePng((dir / "shot.png").string(), rgb.data(), 64, 64, &error);
  setrlimit(RLIMIT_FSIZE, &before);
  signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find("shot.png"), std::string::npos) << error;
  EXPECT_EQ(Read(dir / "shot.png"), "the previous screenshot");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glider::viewer
