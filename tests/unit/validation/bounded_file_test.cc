// Bounded file reads: a device that never ends, a FIFO, a directory and a file over the limit are
// refused with the kind and the path; a file within the limit is read whole.
#include "idl/validation/bounded_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace pmesh::validation {
namespace {

namespace fs = std::filesystem;

class BoundedFileTest : public ::testing::Test {
 protected:
  BoundedFileTest() {
    dir_ = fs::temp_directory_path() / ("pmesh_bounded_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  ~BoundedFileTest() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  std::string error_of(const std::string& path, std::size_t limit = 1024) {
    try {
      read_bounded_file(path, limit, "world file");
    } catch (const FileLimitError& e) {
      return e.what();
    }
    return {};
  }

  fs::path dir_;
};

TEST_F(BoundedFileTest, ReadsAFileWithinTheLimit) {
  const std::string p = write("ok.yaml", "name: x\n");
  EXPECT_EQ(read_bounded_file(p, 8, "world file"), "name: x\n");
}

TEST_F(BoundedFileTest, RefusesAFileOverTheLimit) {
  const std::string p = write("big.yaml", std::string(2000, 'a'));
  const std::string e = error_of(p, 1024);
  EXPECT_NE(e.find("world file " + p), std::string::npos) << e;
  EXPECT_NE(e.find("limit of 1024 bytes"), std::string::npos) << e;
}

TEST_F(BoundedFileTest, RefusesADeviceThatNeverEnds) {
  const std::string e = error_of("/dev/zero");
  EXPECT_NE(e.find("/dev/zero: not a regular file"), std::string::npos) << e;
}

TEST_F(BoundedFileTest, RefusesAFifoWithoutBlocking) {
  const std::string p = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  EXPECT_NE(error_of(p).find("not a regular file"), std::string::npos);
}

TEST_F(BoundedFileTest, RefusesADirectoryAndAMissingFile) {
  EXPECT_NE(error_of(dir_.string()).find("not a regular file"), std::string::npos);
  EXPECT_NE(error_of((dir_ / "missing").string()).find("No such file"), std::string::npos);
}

}  // namespace
}  // namespace pmesh::validation
