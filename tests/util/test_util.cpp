// Path checks of every reader and writer: non-regular outputs refused (FIFOs, devices,
// directories, symlinks to them), outputs that are inputs refused by identity, folders checked,
// sizes capped and lines bounded so that huge or lying files fail at once.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/OutputFile.h"

using ompl_deform::util::InputFile;
using ompl_deform::util::IoError;
using ompl_deform::util::OutputFile;
namespace fs = std::filesystem;

namespace {

/** A fresh temporary folder, removed with its contents at the end of the test. */
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("ompl_deform_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

void spit(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(OutputFile, RefusesFifoDirectoryAndSymlinksToThem) {
  TempDir d;
  const std::string fifo = d / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf([&] { OutputFile::checkTarget(fifo); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(errorOf([&] { OutputFile::checkTarget(d.path.string()); }).find("is a directory"),
            std::string::npos);
  const std::string link = d / "link";
  fs::create_symlink(fifo, link);
  EXPECT_NE(errorOf([&] { OutputFile::check(link); }).find("is a FIFO"), std::string::npos);
  const std::string dangling = d / "dangling";
  fs::create_symlink(d / "nowhere", dangling);
  EXPECT_NE(errorOf([&] { OutputFile::checkTarget(dangling); }).find("dangling"),
            std::string::npos);
  // Regular files and absent paths are fine.
  spit(d / "regular", "x");
  EXPECT_EQ(errorOf([&] { OutputFile::check(d / "regular"); }), "");
  EXPECT_EQ(errorOf([&] { OutputFile::check(d / "new"); }), "");
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(OutputFile, RefusesDevNullAndLeavesIt) {
  const std::string msg = errorOf([] { OutputFile::check("/dev/null"); });
  EXPECT_NE(msg.find("/dev/null: output exists and is a character device"), std::string::npos)
      << msg;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFile, ChecksTheFolderBeforeAnyWork) {
  TempDir d;
  EXPECT_NE(errorOf([&] { OutputFile::check(d / "nodir/x.log"); }).find("does not exist"),
            std::string::npos);
  spit(d / "file", "x");
  EXPECT_NE(errorOf([&] { OutputFile::check(d / "file/x"); }).find("is not a folder"),
            std::string::npos);
  if (::geteuid() != 0) {  // root may write anywhere
    fs::create_directories(d / "ro");
    fs::permissions(d / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_NE(errorOf([&] { OutputFile::check(d / "ro/x"); }).find("not writable"),
              std::string::npos);
    fs::permissions(d / "ro", fs::perms::owner_all);
  }
  EXPECT_EQ(errorOf([&] { OutputFile::check("relative_in_cwd.txt"); }), "");
}

TEST(OutputFile, OutputThatIsAnInputIsRefusedByIdentity) {
  TempDir d;
  const std::string data = d / "data.ds";
  spit(data, "rows");
  // The same file under other names: ./ prefix, a symlink and a hard link.
  const std::string dotted = (d.path / "." / "data.ds").string();
  const std::string sym = d / "sym.ds", hard = d / "hard.ds";
  fs::create_symlink(data, sym);
  fs::create_hard_link(data, hard);
  for (const std::string& out : {data, dotted, sym, hard}) {
    const std::string msg = errorOf([&] {
      OutputFile::checkAll({{"--out", out}}, {{"--data", data}});
    });
    EXPECT_NE(msg.find("--out: " + out + " is the input --data"), std::string::npos) << msg;
  }
  EXPECT_TRUE(OutputFile::sameFile(sym, hard));
  EXPECT_FALSE(OutputFile::sameFile(data, d / "other"));
  EXPECT_EQ(errorOf([&] {
              OutputFile::checkAll({{"--out", d / "model.gpm"}}, {{"--data", data}});
            }),
            "");
  // Two outputs naming one file.
  const std::string msg = errorOf([&] {
    OutputFile::checkAll({{"--svg", d / "x"}, {"--csv", (d.path / "." / "x").string()}}, {});
  });
  EXPECT_NE(msg.find("is also the output --svg"), std::string::npos) << msg;
  // Empty (option not given) entries are skipped.
  EXPECT_EQ(errorOf([&] { OutputFile::checkAll({{"--svg", ""}}, {{"--data", ""}}); }), "");
}

TEST(InputFile, RefusesFifoAndFilesOverTheCapWithoutReading) {
  TempDir d;
  const std::string fifo = d / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf([&] {
              InputFile::readAll(fifo, 100, "scene file");
            }).find("scene file is not a regular file"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              InputFile::checkedSize(d.path.string(), 100, "scene file");
            }).find("is a directory"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              InputFile::checkedSize(d / "missing", 100, "scene file");
            }).find("cannot open scene file"),
            std::string::npos);
  // A sparse file of 3 GiB: refused from its size alone.
  const std::string huge = d / "huge";
  spit(huge, "");
  ASSERT_EQ(::truncate(huge.c_str(), 3ll << 30), 0);
  const std::string msg =
      errorOf([&] { InputFile::readAll(huge, InputFile::kMaxConfigBytes, "scene file"); });
  EXPECT_NE(msg.find("scene file is 3221225472 bytes, larger than the limit of 16777216"),
            std::string::npos)
      << msg;
  spit(d / "small", "abc");
  EXPECT_EQ(InputFile::readAll(d / "small", 3, "x"), "abc");
  EXPECT_NE(errorOf([&] { InputFile::readAll(d / "small", 2, "x"); }).find("larger than"),
            std::string::npos);
}

TEST(InputFile, GetLineStopsAtTheCap) {
  std::istringstream in("ab\ncdefgh\n\nlast");
  std::string line;
  EXPECT_EQ(InputFile::getLine(in, line, 4), InputFile::Line::Ok);
  EXPECT_EQ(line, "ab");
  EXPECT_EQ(InputFile::getLine(in, line, 4), InputFile::Line::TooLong);  // "cdefgh"
  std::istringstream in2("\nlast");
  EXPECT_EQ(InputFile::getLine(in2, line, 4), InputFile::Line::Ok);
  EXPECT_EQ(line, "");
  EXPECT_EQ(InputFile::getLine(in2, line, 4), InputFile::Line::Ok);
  EXPECT_EQ(line, "last");
  EXPECT_EQ(InputFile::getLine(in2, line, 4), InputFile::Line::End);
  // Lines longer than the internal chunk (64 KiB), with NUL bytes, and CR kept.
  const std::string longLine = std::string(200000, 'x') + std::string(3, '\0') + "\r";
  std::istringstream in3(longLine + "\n" + longLine + "\nz");
  EXPECT_EQ(InputFile::getLine(in3, line, 300000), InputFile::Line::Ok);
  EXPECT_EQ(line, longLine);
  EXPECT_EQ(InputFile::getLine(in3, line, 100000), InputFile::Line::TooLong);
}

TEST(InputFile, FitsHasNoOverflow) {
  EXPECT_TRUE(InputFile::fits(10, 10, 100));
  EXPECT_FALSE(InputFile::fits(11, 10, 100));
  EXPECT_FALSE(InputFile::fits(~0ull, 16, ~0ull));  // count * size would wrap
  EXPECT_TRUE(InputFile::fits(0, 16, 0));
}
