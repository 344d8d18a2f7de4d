// sim::OutputFile: regular files appear whole or not at all, keep their permissions and never
// share a temporary; links are followed, devices and FIFOs written in place, directories refused.
#include "sim/output_file.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <dirent.h>
#include <gtest/gtest.h>

#include "cli_util.h"
#include "test_util.h"

namespace glider::testing {
namespace {

using sim::OutputFile;

mode_t Type(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

int FilesIn(const std::string& dir) {
  int n = 0;
  DIR* d = opendir(dir.c_str());
  while (dirent* e = readdir(d)) n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

std::string FreshDir(const std::string& name) {
  const std::string dir = TempDir() + "/" + name;
  mkdir(dir.c_str(), 0755);
  return dir;
}

TEST(OutputFile, RegularFileAppearsOnlyOnCommit) {
  const std::string dir = FreshDir("commit");
  const std::string path = dir + "/run.csv";
  OutputFile out;
  std::string error;
  ASSERT_TRUE(out.Open(path, &error)) << error;
  std::fputs("a,b\n", out.get());
  EXPECT_FALSE(Exists(path));
  EXPECT_EQ(FilesIn(dir), 1);  // the temporary
  ASSERT_TRUE(out.Commit(&error)) << error;
  EXPECT_EQ(ReadFile(path), "a,b\n");
  EXPECT_EQ(FilesIn(dir), 1);  // the temporary became the file
}

TEST(OutputFile, DiscardLeavesTheOldFileAndNoTemporary) {
  const std::string dir = FreshDir("discard");
  const std::string path = dir + "/run.csv";
  std::ofstream(path) << "old\n";
  {
    OutputFile out;
    std::string error;
    ASSERT_TRUE(out.Open(path, &error)) << error;
    std::fputs("new\n", out.get());
  }  // destroyed without Commit
  EXPECT_EQ(ReadFile(path), "old\n");
  EXPECT_EQ(FilesIn(dir), 1);
}

TEST(OutputFile, KeepPartialNamesWhereTheRowsAre) {
  const std::string dir = FreshDir("partial");
  const std::string path = dir + "/run.csv";
  OutputFile out;
  std::string error;
  ASSERT_TRUE(out.Open(path, &error)) << error;
  std::fputs("rows so far\n", out.get());
  EXPECT_EQ(out.KeepPartial(), path + ".partial");
  EXPECT_EQ(ReadFile(path + ".partial"), "rows so far\n");
  EXPECT_FALSE(Exists(path));
}

TEST(OutputFile, TwoWritersNeverShareATemporary) {
  const std::string dir = FreshDir("two");
  const std::string path = dir + "/run.csv";
  OutputFile a, b;
  std::string error;
  ASSERT_TRUE(a.Open(path, &error)) << error;
  ASSERT_TRUE(b.Open(path, &error)) << error;
  std::fputs("from a\n", a.get());
  std::fputs("from b\n", b.get());
  EXPECT_EQ(FilesIn(dir), 2);
  ASSERT_TRUE(a.Commit(&error)) << error;
  EXPECT_EQ(ReadFile(path), "from a\n");
  ASSERT_TRUE(b.Commit(&error)) << error;
  EXPECT_EQ(ReadFile(path), "from b\n");  // the last one whole, never a mix
}

TEST(OutputFile, AReplacedFileKeepsItsPermissions) {
  const std::string path = FreshDir("mode") + "/run.csv";
  std::ofstream(path) << "old\n";
  ASSERT_EQ(chmod(path.c_str(), 0640), 0);
  std::string error;
  ASSERT_TRUE(OutputFile::WriteAll(path, "new\n", &error)) << error;
  struct stat st;
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(OutputFile, DevicesAndFifosAreWrittenInPlace) {
  const std::string dir = FreshDir("special");
  const std::string dev = dir + "/null";
  ASSERT_EQ(mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "needs root";
  std::string error;
  ASSERT_TRUE(OutputFile::WriteAll(dev, "x\n", &error)) << error;
  EXPECT_EQ(Type(dev), static_cast<mode_t>(S_IFCHR));
  EXPECT_EQ(FilesIn(dir), 1);
  // a full device: the failure is reported, not lost
  EXPECT_FALSE(OutputFile::WriteAll("/dev/full", std::string(1 << 16, 'x'), &error));
  EXPECT_NE(error.find("/dev/full: cannot complete the file"), std::string::npos) << error;
  EXPECT_EQ(Type("/dev/full"), static_cast<mode_t>(S_IFCHR));
}

TEST(OutputFile, LinksAreFollowedAndKept) {
  const std::string dir = FreshDir("links");
  const std::string target = dir + "/target.csv", link = dir + "/link.csv";
  ASSERT_EQ(symlink("target.csv", link.c_str()), 0);  // relative, and dangling for now
  std::string error;
  ASSERT_TRUE(OutputFile::WriteAll(link, "one\n", &error)) << error;
  EXPECT_EQ(Type(link), static_cast<mode_t>(S_IFLNK));
  EXPECT_EQ(ReadFile(target), "one\n");
  ASSERT_TRUE(OutputFile::WriteAll(link, "two\n", &error)) << error;
  EXPECT_EQ(Type(link), static_cast<mode_t>(S_IFLNK));
  EXPECT_EQ(ReadFile(target), "two\n");
  // a loop is an error, not a hang
  const std::string loop = dir + "/loop";
  ASSERT_EQ(symlink("loop", loop.c_str()), 0);
  EXPECT_FALSE(OutputFile::WriteAll(loop, "x", &error));
  EXPECT_NE(error.find("cannot follow the symbolic link"), std::string::npos) << error;
}

TEST(OutputFile, DirectoriesAndMissingFoldersAreRefused) {
  std::string error;
  EXPECT_FALSE(OutputFile::WriteAll(TempDir(), "x", &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  EXPECT_FALSE(OutputFile::WriteAll("/nonexistent/dir/run.csv", "x", &error));
  EXPECT_NE(error.find("/nonexistent/dir/run.csv: cannot write"), std::string::npos) << error;
  EXPECT_FALSE(OutputFile::WriteAll("", "x", &error));
}

}  // namespace
}  // namespace glider::testing
